// Unit tests for control/shift.hpp: the thesis's shift rules (thesis-model.md
// §4.3) on the thesis manual gearbox, and the hysteresis schedule on a small
// hand-made engine and gearbox.
#include <doctest/doctest.h>

#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/units.hpp>

#include <cmath>
#include <cstddef>
#include <limits>

#include "support/test_support.hpp"

using hevsim::hysteresis_shift;
using hevsim::shift_query;
using hevsim::thesis_shift;
using hevsim::units::from_rpm;
using hevsim::units::to_rpm;

namespace {

struct no_engine {};  // thesis_shift does not look at the engine

// Wheel speed at which gear g turns the gearbox input at `rpm`, by hand:
// ω_wheel = rpm·2π/60 / (final drive · ratio).
template <class G>
double wheel_for_rpm(const G& gb, std::size_t g, double rpm) {
  return rpm * hevsim::units::rpm / (gb.final_drive_ratio * gb.ratio[g - 1]);
}

// For the threshold tests: the input-speed reading is a rounded function of
// the wheel speed, so a threshold such as 6000 rpm may have no wheel speed
// that reads exactly 6000. These find, by single ulps from the hand value
// w0, the two adjacent wheel speeds that straddle the threshold; a strict or
// non-strict inequality is then tested on both sides of its boundary.
// (The reading is non-decreasing in the wheel speed.)
double ulp_up(double w) { return std::nextafter(w, std::numeric_limits<double>::infinity()); }
double ulp_down(double w) { return std::nextafter(w, 0.0); }

// Smallest w with rpm_of(w) >= target.
template <class F>
double smallest_reaching(F rpm_of, double target, double w0) {
  double w = w0;
  for (int i = 0; i < 1000 && rpm_of(w) < target; ++i) w = ulp_up(w);
  for (int i = 0; i < 1000 && rpm_of(ulp_down(w)) >= target; ++i) w = ulp_down(w);
  return w;
}
// Largest w with rpm_of(w) <= target.
template <class F>
double largest_within(F rpm_of, double target, double w0) {
  double w = w0;
  for (int i = 0; i < 1000 && rpm_of(w) > target; ++i) w = ulp_down(w);
  for (int i = 0; i < 1000 && rpm_of(ulp_up(w)) <= target; ++i) w = ulp_up(w);
  return w;
}

// The output power whose torque at input speed w_in is exactly `torque`
// (P / w_in == torque in floating point); NaN if none is within a few ulps.
double power_for_exact_torque(double torque, double w_in) {
  const double p0 = torque * w_in;
  double lo = p0, hi = p0;
  for (int i = 0; i < 64; ++i) {
    if (lo / w_in == torque) return lo;
    if (hi / w_in == torque) return hi;
    lo = std::nextafter(lo, 0.0);
    hi = std::nextafter(hi, std::numeric_limits<double>::infinity());
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The thesis's manual thresholds (code values): k_high 0.8, k_low 0.7 of a
// 180 N·m torque axis, over-speed 6000 rpm, lugging 800 rpm, 5 hold steps.
thesis_shift manual_rules() {
  thesis_shift s;
  s.lug_rpm = 800.0;
  s.overspeed_rpm = 6000.0;
  s.k_high = 0.8;
  s.k_low = 0.7;
  s.torque_ref_Nm = 180.0;
  s.hold_steps = 5;
  return s;
}

// A thesis_shift query in gear g at an input speed of `rpm` carrying `torque`
// N·m at the gearbox input (output power P = T·ω_in, no losses).
std::size_t thesis_select(std::size_t g, double rpm, double torque, std::size_t step = 10) {
  const auto gb = hevsim::thesis_manual_gearbox();
  const double w = wheel_for_rpm(gb, g, rpm);
  const double w_in = rpm * hevsim::units::rpm;
  return manual_rules().select(gb, no_engine{}, shift_query{g, w, torque * w_in, 0.0, 100.0, step});
}

}  // namespace

// Thresholds: high torque 0.8·180 = 144 N·m, low torque 0.7·180 = 126 N·m;
// 135 N·m is between them (hold band). Gear 3 of the manual is 4.8·1.217 = 5.8416.

TEST_CASE("thesis_shift: lugging below 800 rpm shifts down one gear") {
  CHECK(thesis_select(3, 790.0, 135.0) == 2);
  CHECK(thesis_select(5, 700.0, 135.0) == 4);
}

TEST_CASE("thesis_shift: lugging is tested before low torque") {
  CHECK(thesis_select(3, 790.0, 100.0) == 2);  // both rules match; lugging comes first
}

TEST_CASE("thesis_shift: lugging in first gear has no gear to go to") {
  CHECK(thesis_select(1, 700.0, 135.0) == 1);
}

TEST_CASE("thesis_shift: exactly 800 rpm is not lugging") {
  const auto gb = hevsim::thesis_manual_gearbox();
  auto rpm_of = [&](double w) { return to_rpm(gb.input_speed(3, w)); };
  const double w = smallest_reaching(rpm_of, 800.0, wheel_for_rpm(gb, 3, 800.0));
  CHECK(rpm_of(w) == 800.0);  // here a wheel speed reading exactly 800 rpm exists
  const double w_in = gb.input_speed(3, w);
  // rpm < 800 is false at 800: hold (135 N·m is in the dead band).
  CHECK(manual_rules().select(gb, no_engine{}, shift_query{3, w, 135.0 * w_in, 0.0, 100.0, 10}) == 3);
  // One ulp slower reads below 800 rpm: lugging.
  const double w_lo = ulp_down(w);
  REQUIRE(rpm_of(w_lo) < 800.0);
  CHECK(manual_rules().select(gb, no_engine{}, shift_query{3, w_lo, 135.0 * w_in, 0.0, 100.0, 10}) == 2);
}

TEST_CASE("thesis_shift: over-speed above 6000 rpm shifts up one gear") {
  CHECK(thesis_select(3, 6100.0, 135.0) == 4);
  CHECK(thesis_select(3, 6100.0, 150.0) == 4);  // over-speed is tested before high torque
}

TEST_CASE("thesis_shift: over-speed in top gear holds top gear") {
  CHECK(thesis_select(5, 6100.0, 135.0) == 5);
}

TEST_CASE("thesis_shift: 6000 rpm is not over-speed and one ulp above is") {
  const auto gb = hevsim::thesis_manual_gearbox();
  auto rpm_of = [&](double w) { return to_rpm(gb.input_speed(3, w)); };
  // The fastest wheel speed reading at most 6000 rpm (no double reads exactly 6000 here).
  const double w = largest_within(rpm_of, 6000.0, wheel_for_rpm(gb, 3, 6000.0));
  REQUIRE(rpm_of(w) <= 6000.0);
  REQUIRE(rpm_of(w) == doctest::Approx(6000.0).epsilon(1e-14));
  const double p = 135.0 * 6000.0 * hevsim::units::rpm;
  CHECK(manual_rules().select(gb, no_engine{}, shift_query{3, w, p, 0.0, 100.0, 10}) == 3);
  // The next wheel speed up reads above 6000 rpm: over-speed.
  const double w_hi = ulp_up(w);
  REQUIRE(rpm_of(w_hi) > 6000.0);
  CHECK(manual_rules().select(gb, no_engine{}, shift_query{3, w_hi, p, 0.0, 100.0, 10}) == 4);
}

TEST_CASE("thesis_shift: torque above 0.8 of the torque reference shifts down") {
  CHECK(thesis_select(3, 2000.0, 150.0) == 2);  // 150 > 144
  CHECK(thesis_select(1, 2000.0, 150.0) == 1);  // not below first gear
}

TEST_CASE("thesis_shift: exactly 144 N·m is not high torque") {
  const auto gb = hevsim::thesis_manual_gearbox();
  const thesis_shift s = manual_rules();
  const double w = wheel_for_rpm(gb, 3, 2000.0);
  const double w_in = gb.input_speed(3, w);
  const double threshold = s.k_high * s.torque_ref_Nm;  // 0.8·180 = 144
  CHECK(threshold == doctest::Approx(144.0));
  const double p = power_for_exact_torque(threshold, w_in);
  REQUIRE(std::isfinite(p));
  // torque > 144 is false at 144, and 144 is not below 126: hold.
  CHECK(s.select(gb, no_engine{}, shift_query{3, w, p, 0.0, 100.0, 10}) == 3);
}

TEST_CASE("thesis_shift: torque below 0.7 of the torque reference shifts up") {
  CHECK(thesis_select(3, 2000.0, 100.0) == 4);  // 100 < 126
  CHECK(thesis_select(3, 2000.0, 0.0) == 4);    // no load at all
  CHECK(thesis_select(5, 2000.0, 100.0) == 5);  // not above top gear
}

TEST_CASE("thesis_shift: exactly 126 N·m is not low torque") {
  const auto gb = hevsim::thesis_manual_gearbox();
  const thesis_shift s = manual_rules();
  const double w = wheel_for_rpm(gb, 3, 2000.0);
  const double w_in = gb.input_speed(3, w);
  const double threshold = s.k_low * s.torque_ref_Nm;  // 0.7·180 = 126
  CHECK(threshold == doctest::Approx(126.0));
  const double p = power_for_exact_torque(threshold, w_in);
  REQUIRE(std::isfinite(p));
  CHECK(s.select(gb, no_engine{}, shift_query{3, w, p, 0.0, 100.0, 10}) == 3);
}

TEST_CASE("thesis_shift: a torque between the two thresholds holds the gear") {
  CHECK(thesis_select(3, 2000.0, 135.0) == 3);
  CHECK(thesis_select(1, 2000.0, 135.0) == 1);
  CHECK(thesis_select(5, 2000.0, 135.0) == 5);
}

TEST_CASE("thesis_shift: first gear is held for steps up to 5") {
  for (std::size_t step = 0; step <= 5; ++step) {
    CAPTURE(step);
    CHECK(thesis_select(3, 790.0, 135.0, step) == 1);   // would lug down to 2 otherwise
    CHECK(thesis_select(3, 2000.0, 100.0, step) == 1);  // would shift up to 4 otherwise
  }
  CHECK(thesis_select(3, 2000.0, 100.0, 6) == 4);  // from step 6 on the rules apply
}

TEST_CASE("thesis_shift: the rules use the previous gear's input speed") {
  // At a wheel speed giving 2000 rpm in gear 3, gear 2 would turn at
  // 2000·1.833/1.217 = 3012 rpm; the rule sees 2000 rpm in gear 3.
  const auto gb = hevsim::thesis_manual_gearbox();
  const double w = wheel_for_rpm(gb, 3, 2000.0);
  CHECK(to_rpm(gb.input_speed(2, w)) == doctest::Approx(2000.0 * 1.833 / 1.217));
  // With 150 N·m at gear 3's input: one down-shift, no more.
  CHECK(manual_rules().select(gb, no_engine{}, shift_query{3, w, 150.0 * from_rpm(2000.0), 0.0, 100.0, 10}) == 2);
}

// ---------------------------------------------------------------------------
// hysteresis_shift
// ---------------------------------------------------------------------------
namespace {

// Small engine: full-load torque 100 N·m flat from 50 to 700 rad/s, idle 800 rpm.
hevsim::map_engine<hevsim::linear_interp> small_engine() {
  hevsim::engine_map_data d;
  d.id = "small";
  d.displacement_L = 1.5;
  d.speed_rad_s = hevsim_test::vec({50.0, 700.0});
  d.torque_Nm = hevsim_test::vec({10.0, 50.0});
  d.fuel_rate_g_per_s.resize(2, 2);
  d.fuel_rate_g_per_s << 0.2, 1.0, 0.6, 3.0;
  d.curve_speed_rad_s = hevsim_test::vec({50.0, 700.0});
  d.max_torque_Nm = hevsim_test::vec({100.0, 100.0});
  d.closed_throttle_torque_Nm = hevsim_test::vec({-10.0, -10.0});
  d.lhv_J_per_g = 42600.0;
  d.density_g_per_L = 740.0;
  return {d, {from_rpm(800.0)}};
}

// Three gears 3, 2, 1 with a final drive of 1; each gear 0.9, final drive 0.9:
// the driveline passes 0.81 of its input when driving.
hevsim::stepped_gearbox<3> small_gearbox() { return {{3.0, 2.0, 1.0}, {0.0, 0.0, 0.0}, {0.9, 0.9, 0.9}, 1.0, 0.9}; }

// Defaults: up at >= 1500 rpm in the next gear and <= 0.6·WOT (60 N·m);
// down below 1100 rpm or above 0.9·WOT (90 N·m); dwell 2 s; over-speed 6000 rpm.
std::size_t hyst(std::size_t gear, double wheel, double power, double since, double acc = 500.0) {
  return hysteresis_shift{}.select(small_gearbox(), small_engine(), shift_query{gear, wheel, power, acc, since, 100});
}

}  // namespace

TEST_CASE("hysteresis_shift: no up-shift during the dwell time") {
  // Gear 2 would turn at 2000 rpm (wheel = 2000 rpm / 2); light load: 500 W of
  // accessories over 209.4 rad/s = 2.39 N·m, far below 60 N·m.
  const double w = from_rpm(2000.0) / 2.0;
  CHECK(hyst(1, w, 0.0, 1.0) == 1);   // 1 s < 2 s dwell
  CHECK(hyst(1, w, 0.0, 1.99) == 1);
  CHECK(hyst(1, w, 0.0, 2.0) == 2);   // dwell over (since < dwell is false)
  CHECK(hyst(1, w, 0.0, 5.0) == 2);
}

TEST_CASE("hysteresis_shift: no up-shift when the next gear would turn below up_rpm") {
  const double w = from_rpm(1400.0) / 2.0;  // gear 2 at 1400 rpm < 1500 (gear 1 at 2100 rpm)
  CHECK(hyst(1, w, 0.0, 5.0) == 1);
}

TEST_CASE("hysteresis_shift: up-shift when the next gear reaches up_rpm and not one ulp below") {
  const auto gb = small_gearbox();
  auto rpm2 = [&](double w) { return to_rpm(gb.input_speed(2, w)); };
  // The slowest wheel speed at which gear 2 reads at least 1500 rpm.
  const double w = smallest_reaching(rpm2, 1500.0, from_rpm(1500.0) / 2.0);
  REQUIRE(rpm2(w) >= 1500.0);
  REQUIRE(rpm2(w) == doctest::Approx(1500.0).epsilon(1e-14));
  CHECK(hyst(1, w, 0.0, 5.0) == 2);  // rpm >= 1500 holds at the boundary
  REQUIRE(rpm2(ulp_down(w)) < 1500.0);
  CHECK(hyst(1, ulp_down(w), 0.0, 5.0) == 1);  // just below it, no up-shift
}

TEST_CASE("hysteresis_shift: no up-shift when the next gear would need more than k_up of full load") {
  // Gear 2 at 2000 rpm = 209.44 rad/s with 15 kW out: (15000/0.81 + 500)/209.44
  // = 19018.5/209.44 = 90.8 N·m > 0.6·100.
  const double w = from_rpm(2000.0) / 2.0;
  CHECK(hyst(1, w, 15000.0, 5.0) == 1);
  // 9 kW: (11111.1 + 500)/209.44 = 55.4 N·m ≤ 60 → up.
  CHECK(hyst(1, w, 9000.0, 5.0) == 2);
}

TEST_CASE("hysteresis_shift: down-shift below down_rpm after the dwell time") {
  const double w = from_rpm(1000.0) / 2.0;  // gear 2 at 1000 rpm < 1100
  CHECK(hyst(2, w, 0.0, 5.0) == 1);
  CHECK(hyst(2, w, 0.0, 1.0) == 2);  // 1000 rpm is above idle (800): no forced move in the dwell
  // 1200 rpm is above down_rpm; gear 3 would turn at 600 rpm < 1500: hold.
  CHECK(hyst(2, from_rpm(1200.0) / 2.0, 0.0, 5.0) == 2);
}

TEST_CASE("hysteresis_shift: down-shift when the gear needs more than k_down of full load") {
  const double w = from_rpm(2000.0) / 2.0;  // gear 2 at 2000 rpm
  // 16 kW: (16000/0.81 + 500)/209.44 = 20253/209.44 = 96.7 N·m > 90 → down.
  CHECK(hyst(2, w, 16000.0, 5.0) == 1);
  // 13 kW: (16049.4 + 500)/209.44 = 79.0 N·m ≤ 90 → hold (gear 3 at 1000 rpm is too slow).
  CHECK(hyst(2, w, 13000.0, 5.0) == 2);
}

TEST_CASE("hysteresis_shift: lugging below idle forces a down-shift even in the dwell time") {
  CHECK(hyst(2, from_rpm(700.0) / 2.0, 0.0, 0.5) == 1);  // 700 rpm < 800 rpm idle
  CHECK(hyst(1, from_rpm(700.0) / 3.0, 0.0, 0.5) == 1);  // first gear cannot go lower
}

TEST_CASE("hysteresis_shift: over-speed forces an up-shift even in the dwell time") {
  CHECK(hyst(1, from_rpm(6100.0) / 3.0, 0.0, 0.5) == 2);  // gear 1 at 6100 rpm
  CHECK(hyst(3, from_rpm(6100.0) / 1.0, 0.0, 0.5) == 3);  // top gear stays
}

TEST_CASE("hysteresis_shift: after an up-shift the down-shift rule is not met at the same wheel speed") {
  // Dead band: an up-shift leaves gear 2 at >= 1500 rpm (> 1100) needing
  // <= 0.6 of full load (< 0.9), so the same demand cannot shift back down.
  std::size_t ups = 0;
  for (double rpm2 = 1000.0; rpm2 <= 4000.0; rpm2 += 50.0) {
    const double w = from_rpm(rpm2) / 2.0;  // gear 2 at rpm2
    for (double p = -5000.0; p <= 20000.0; p += 500.0) {
      if (hyst(1, w, p, 5.0) != 2) continue;
      ++ups;
      CAPTURE(rpm2);
      CAPTURE(p);
      CHECK(hyst(2, w, p, 5.0) != 1);
    }
  }
  CHECK(ups > 100);  // the sweep did exercise the up-shift
}

// ---------------------------------------------------------------------------
// note_gear: shift and reversal bookkeeping
// ---------------------------------------------------------------------------

namespace {
/// A gearbox's two events, as the part holding it declares them.
struct shift_book {
  hevsim::part_count shifts, reversals;
  [[nodiscard]] hevsim::shift_events events() noexcept { return {shifts, reversals}; }
};
}  // namespace

TEST_CASE("note_gear: a shift that undoes one within 3 s counts as a reversal") {
  shift_book ev;
  hevsim::gear_state s;
  s.gear = 3;
  s.last_shift_direction = 1;  // the last shift was an up-shift...
  s.since_shift_s = 2.0;       // ...2 s ago
  hevsim::note_gear(s, 2, 1.0, ev.events());
  CHECK(ev.shifts.hit);
  CHECK(ev.reversals.hit);  // down after up within 3 s
  CHECK(s.gear == 2);
  CHECK(s.last_shift_direction == -1);
  CHECK(s.since_shift_s == doctest::Approx(1.0));  // reset to 0, then one step of 1 s
}

TEST_CASE("note_gear: a reversal after more than 3 s is only a shift") {
  shift_book ev;
  hevsim::gear_state s;
  s.gear = 3;
  s.last_shift_direction = 1;
  s.since_shift_s = 4.0;  // outside the 3 s window
  hevsim::note_gear(s, 2, 1.0, ev.events());
  CHECK(ev.shifts.hit);
  CHECK_FALSE(ev.reversals.hit);
}

TEST_CASE("note_gear: two shifts in the same direction are not a reversal and holding runs the timer") {
  shift_book ev;
  hevsim::gear_state s;
  s.gear = 3;
  s.last_shift_direction = 1;
  s.since_shift_s = 1.0;
  hevsim::note_gear(s, 4, 1.0, ev.events());  // up after up
  CHECK(ev.shifts.hit);
  CHECK_FALSE(ev.reversals.hit);
  shift_book hold;
  hevsim::note_gear(s, 4, 1.0, hold.events());  // no change
  CHECK_FALSE(hold.shifts.hit);
  CHECK(s.since_shift_s == doctest::Approx(2.0));  // 0 at the shift, +1, +1
  shift_book first;
  hevsim::gear_state fresh;  // no shift yet: direction 0
  hevsim::note_gear(fresh, 2, 1.0, first.events());
  CHECK(first.shifts.hit);
  CHECK_FALSE(first.reversals.hit);
}
