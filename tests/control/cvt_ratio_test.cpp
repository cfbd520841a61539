// Unit tests for control/cvt_ratio.hpp: the thesis's CVT ratio rules
// (thesis-model.md §4.4) and the best-efficiency-line ratio policy.
//
// The rules run on the Justy push-belt CVT with the thesis's parameters
// (final drive 3.84, input gear 1.48, belt ratio 0.46–2.6), so the input
// speed is wheel · 3.84 · 1.48 · ratio = wheel · 5.6832 · ratio, and with the
// Saturn 1.9 L map's top torque row 171.6 N·m the torque threshold is
// 0.8 · 171.6 = 137.28 N·m. The best-efficiency line runs on a hand-made
// 2 × 3 engine map.
#include <doctest/doctest.h>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "support/test_support.hpp"

using namespace hevsim;
using hevsim_test::vec;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

pushbelt_cvt justy() { return pushbelt_cvt(io::load_cvt_map(data_dir + "/maps/advisor_tx_cvt50_subaru_justy_ecvt.json"), {}); }

/// The thesis's rule parameters for the Saturn map.
thesis_cvt_ratio thesis_rules() {
  thesis_cvt_ratio r;
  r.lug_rpm = 800.0;
  r.overspeed_rpm = 5000.0;
  r.k_torque = 0.8;
  r.torque_ref_Nm = 171.6;
  r.step = 0.05;
  r.hold_steps = 5;
  return r;
}

/// A state past the hold phase with the given ratio and history (newest first).
cvt_state past_hold(double ratio, std::array<double, 5> history) {
  cvt_state s;
  s.ratio = ratio;
  s.history = history;
  s.moving_steps = 10;
  return s;
}
cvt_state steady_at(double ratio) { return past_hold(ratio, {ratio, ratio, ratio, ratio, ratio}); }

constexpr double k_in = 3.84 * 1.48;  // input speed per unit ratio and wheel rad/s: 5.6832

/// Hand-made map: torque 20, 60 N·m; speed 100, 200, 300 rad/s; LHV 40 kJ/g;
/// full load 80 N·m at every speed.
///   fuel rate (g/s)  100    200    300 rad/s
///     20 N·m         0.2    0.3    0.6
///     60 N·m         0.5    0.8    1.5
engine_map_data hand_map() {
  engine_map_data d;
  d.id = "hand3";
  d.fuel = "gasoline";
  d.displacement_L = 1.0;
  d.speed_rad_s = vec({100.0, 200.0, 300.0});
  d.torque_Nm = vec({20.0, 60.0});
  d.fuel_rate_g_per_s.resize(2, 3);
  d.fuel_rate_g_per_s << 0.2, 0.3, 0.6, 0.5, 0.8, 1.5;
  d.curve_speed_rad_s = vec({100.0, 300.0});
  d.max_torque_Nm = vec({80.0, 80.0});
  d.closed_throttle_torque_Nm = vec({-10.0, -20.0});
  d.lhv_J_per_g = 40000.0;
  d.density_g_per_L = 750.0;
  return d;
}
map_engine<linear_interp> hand_engine() { return map_engine<linear_interp>(hand_map(), {100.0}); }

/// Brute force: the feasible speed of least fuel on the grid idle + (max − idle)·j/steps.
double brute_force_best_speed(const map_engine<linear_interp>& e, double power_W, int steps) {
  double best_w = std::numeric_limits<double>::quiet_NaN(), best_f = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= steps; ++j) {
    const double w = e.idle_speed() + (e.max_speed() - e.idle_speed()) * j / steps;
    if (power_W / w > e.max_torque(w)) continue;
    const double f = e.fuel(w, power_W / w).fuel_W;
    if (f < best_f) {
      best_f = f;
      best_w = w;
    }
  }
  return best_w;
}

}  // namespace

// ---------------------------------------------------------------------------
// thesis_cvt_ratio
// ---------------------------------------------------------------------------

TEST_CASE("thesis_cvt_ratio torque reference is the Saturn map's top torque row") {
  // data/maps/advisor_fc_si95_saturn_1p9_dohc.json: torque axis 15.6 … 171.6 N·m.
  const engine_map_data d = io::load_engine_map(data_dir + "/maps/advisor_fc_si95_saturn_1p9_dohc.json");
  CHECK(d.torque_Nm.maxCoeff() == doctest::Approx(171.6).epsilon(1e-12));
}

TEST_CASE("thesis_cvt_ratio holds 2.6 for the first five moving steps whatever the conditions") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  cvt_state s;
  s.ratio = 1.0;  // even a ratio set elsewhere is put back to the maximum while holding
  // Wheel 70 rad/s at 2.6 turns the input at 70·5.6832·2.6 = 1034 rad/s (9880 rpm):
  // over-speed, which would step down once the rules run.
  for (int k = 1; k <= 5; ++k) {
    CAPTURE(k);
    const double next = rules.select(cvt, s, 70.0, 10.0);
    CHECK(next == 2.6);
    CHECK(s.ratio == 2.6);
    CHECK(s.moving_steps == static_cast<std::size_t>(k));
    CHECK(s.history[0] == 2.6);
    s.ratio = next;
  }
  // Sixth moving step: the rules run; over-speed → 2.6 − 0.05.
  CHECK(rules.select(cvt, s, 70.0, 10.0) == doctest::Approx(2.55).epsilon(1e-14));
  CHECK(s.moving_steps == 6);
}

TEST_CASE("thesis_cvt_ratio lugging steps the ratio up when below the maximum") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 1.5, wheel 5 rad/s: input 5·5.6832·1.5 = 42.62 rad/s = 407 rpm < 800 → 1.5 + 0.05.
  cvt_state s = steady_at(1.5);
  CHECK(units::to_rpm(cvt.input_speed(1.5, 5.0)) == doctest::Approx(5.0 * k_in * 1.5 / units::rpm));
  CHECK(rules.select(cvt, s, 5.0, 10.0) == doctest::Approx(1.55).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio lugging at the maximum ratio falls through to down") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 2.6, wheel 5 rad/s: 5·5.6832·2.6 = 73.88 rad/s = 705.5 rpm < 800, but the ratio is
  // not below 2.6; not over-speed, the torque test needs ratio < 2.6 too, not below 0.46 → down.
  cvt_state s = steady_at(2.6);
  CHECK(rules.select(cvt, s, 5.0, 10.0) == doctest::Approx(2.55).epsilon(1e-14));
  // The same with a torque above 137.28 N·m: still down at 2.6.
  cvt_state s2 = steady_at(2.6);
  CHECK(rules.select(cvt, s2, 20.0, 150.0) == doctest::Approx(2.55).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio over-speed steps the ratio down before the torque test") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 1.5, wheel 70 rad/s: 70·5.6832·1.5 = 596.7 rad/s = 5698 rpm > 5000 → 1.5 − 0.05,
  // even with a torque of 150 N·m above 0.8·171.6 = 137.28 (over-speed is tested first).
  cvt_state s = steady_at(1.5);
  CHECK(rules.select(cvt, s, 70.0, 10.0) == doctest::Approx(1.45).epsilon(1e-14));
  cvt_state s2 = steady_at(1.5);
  CHECK(rules.select(cvt, s2, 70.0, 150.0) == doctest::Approx(1.45).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio high input torque steps the ratio up") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 1.5, wheel 20 rad/s: 20·5.6832·1.5 = 170.5 rad/s = 1628 rpm, inside 800–5000.
  // 150 N·m > 137.28 → up to 1.55; 137 N·m is not above 137.28 → the default, down to 1.45.
  cvt_state s = steady_at(1.5);
  CHECK(rules.select(cvt, s, 20.0, 150.0) == doctest::Approx(1.55).epsilon(1e-14));
  cvt_state s2 = steady_at(1.5);
  CHECK(rules.select(cvt, s2, 20.0, 137.0) == doctest::Approx(1.45).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio below the minimum ratio steps up") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 0.40 < 0.46, wheel 60 rad/s: 60·5.6832·0.40 = 136.4 rad/s = 1302 rpm (no lugging,
  // no over-speed), 50 N·m (no high torque) → 0.40 + 0.05.
  cvt_state s = steady_at(0.40);
  CHECK(rules.select(cvt, s, 60.0, 50.0) == doctest::Approx(0.45).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio otherwise steps the ratio down") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Ratio 1.5, wheel 20 rad/s (1628 rpm), 50 N·m: no rule matches → 1.5 − 0.05.
  cvt_state s = steady_at(1.5);
  CHECK(rules.select(cvt, s, 20.0, 50.0) == doctest::Approx(1.45).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio advances the history with the old ratio") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  cvt_state s = past_hold(1.3, {1.4, 1.5, 1.6, 1.7, 1.8});
  (void)rules.select(cvt, s, 20.0, 50.0);
  // Newest first: the old ratio 1.3 in front, the oldest (1.8) dropped.
  CHECK(s.history[0] == 1.3);
  CHECK(s.history[1] == 1.4);
  CHECK(s.history[2] == 1.5);
  CHECK(s.history[3] == 1.6);
  CHECK(s.history[4] == 1.7);
  CHECK(s.moving_steps == 11);
  CHECK(s.ratio == 1.3);  // select() does not store the new ratio
}

TEST_CASE("thesis_cvt_ratio doubles its step after two consecutive decreases") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // 1.50 → 1.45 → 1.40: two decreases → step 0.10; default rule (wheel 20, 50 N·m) → 1.30.
  cvt_state s = past_hold(1.40, {1.45, 1.50, 1.50, 1.50, 1.50});
  CHECK(rules.select(cvt, s, 20.0, 50.0) == doctest::Approx(1.30).epsilon(1e-14));
  // The doubled step serves whichever direction comes next: lugging (wheel 5 rad/s:
  // 5·5.6832·1.4 = 39.8 rad/s = 380 rpm) → 1.40 + 0.10.
  cvt_state up = past_hold(1.40, {1.45, 1.50, 1.50, 1.50, 1.50});
  CHECK(rules.select(cvt, up, 5.0, 50.0) == doctest::Approx(1.50).epsilon(1e-14));
  // Three decreases (1.50 → 1.45 → 1.40 → 1.35) are still only "two in a row twice"
  // short of four: h[2] = 1.50 is not below h[3] = 1.50 → step 0.10 → 1.25.
  cvt_state three = past_hold(1.35, {1.40, 1.45, 1.50, 1.50, 1.50});
  CHECK(rules.select(cvt, three, 20.0, 50.0) == doctest::Approx(1.25).epsilon(1e-14));
  // A decrease after an increase is not consecutive: 1.40 → 1.45 → 1.40, step 0.05 → 1.35.
  cvt_state broken = past_hold(1.40, {1.45, 1.40, 1.45, 1.50, 1.55});
  CHECK(rules.select(cvt, broken, 20.0, 50.0) == doctest::Approx(1.35).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio doubles its step again after four consecutive decreases") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // 1.55 → 1.50 → 1.45 → 1.40 → 1.35 → 1.30: four (indeed five) decreases → 0.20 → 1.10.
  cvt_state s = past_hold(1.30, {1.35, 1.40, 1.45, 1.50, 1.55});
  CHECK(rules.select(cvt, s, 20.0, 50.0) == doctest::Approx(1.10).epsilon(1e-14));
  // Exactly four: 1.50 → 1.45 → 1.40 → 1.35 → 1.30 with h = (1.35, 1.40, 1.45, 1.50, 1.50).
  cvt_state four = past_hold(1.30, {1.35, 1.40, 1.45, 1.50, 1.50});
  CHECK(rules.select(cvt, four, 20.0, 50.0) == doctest::Approx(1.10).epsilon(1e-14));
}

TEST_CASE("thesis_cvt_ratio driven step by step from the hold reaches the doubled steps") {
  const pushbelt_cvt cvt = justy();
  const thesis_cvt_ratio rules = thesis_rules();
  // Wheel 30 rad/s, 50 N·m: input 30·5.6832·r lies in 800–5000 rpm for r in [1.9, 2.6]
  // (3093–4233 rpm), the torque is low, so after the hold the default rule steps down:
  // 2.6 ×5 (hold), then 2.55 (0.05), 2.50 (0.05, only one decrease so far), 2.40 (0.10),
  // 2.30 (0.10: three decreases), 2.10 (0.20: four), 1.90 (0.20).
  const double expected[] = {2.6, 2.6, 2.6, 2.6, 2.6, 2.55, 2.50, 2.40, 2.30, 2.10, 1.90};
  cvt_state s;
  for (const double want : expected) {
    CAPTURE(want);
    const double next = rules.select(cvt, s, 30.0, 50.0);
    CHECK(next == doctest::Approx(want).epsilon(1e-12));
    s.ratio = next;
  }
}

// ---------------------------------------------------------------------------
// best_efficiency_ratio
// ---------------------------------------------------------------------------

TEST_CASE("best_efficiency_ratio picks the feasible engine speed of least fuel for each power") {
  const auto e = hand_engine();
  const best_efficiency_ratio line(e);  // 60 powers, 200 speed steps from idle (100) to 300 rad/s
  // Largest power on the speed grid: 80 N·m · 300 rad/s = 24 kW, tabulated at 24000·(i+1)/60.
  const auto& pw = line.line().table().x();
  REQUIRE(pw.size() == 60);
  CHECK(pw.back() == doctest::Approx(24000.0).epsilon(1e-12));
  CHECK(pw.front() == doctest::Approx(400.0).epsilon(1e-12));
  CHECK(line.line().max_power_W() == doctest::Approx(24000.0).epsilon(1e-12));
  CHECK(line.line().idle_speed() == 100.0);
  for (Eigen::Index i = 0; i < pw.size(); i += 7) {
    const double p = pw[i];
    CAPTURE(p);
    CHECK(line.line().speed_for(p) == doctest::Approx(brute_force_best_speed(e, p, 200)).epsilon(1e-12));
  }
  // 24 kW needs 80 N·m at 300 rad/s: every lower speed would need more than full load.
  CHECK(line.line().speed_for(24000.0) == doctest::Approx(300.0).epsilon(1e-12));
  // Below the first tabulated power (400 W) the line holds its first speed, never below idle.
  CHECK(line.line().speed_for(100.0) == doctest::Approx(std::max(100.0, brute_force_best_speed(e, 400.0, 200))));
}

TEST_CASE("best_efficiency_ratio finds the interior optimum of the hand map at 4 kW") {
  const auto e = hand_engine();
  const best_efficiency_ratio line(e);
  // By hand at 4 kW, fuel rate in g/s (bilinear; below 20 N·m the Willans line extends each column):
  //   100 rad/s, 40 N·m:    0.2 + (20/40)·0.3                   = 0.35
  //   150 rad/s, 26.67 N·m: 0.25 + (6.67/40)·0.4                = 0.3167
  //   195 rad/s, 20.51 N·m: 0.295 + (0.51/40)·0.49              = 0.3013
  //   200 rad/s, 20 N·m:    the grid point                      = 0.3
  //   210 rad/s, 19.05 N·m: 0.33 − (0.95/40)·0.54               = 0.3171
  //   250 rad/s, 16 N·m:    0.45 − (4/40)·0.7                   = 0.38
  //   300 rad/s, 13.33 N·m: 0.6 − (6.67/40)·0.9                 = 0.45
  // Fuel rises on both sides of the grid speed 200 rad/s (j = 100 of the 200-step grid), so
  // the line puts 4 kW (the 10th tabulated power, 400·10) at 200 rad/s and 0.3·40000 = 12 kW of fuel.
  const double w = line.line().speed_for(4000.0);
  CHECK(w == doctest::Approx(200.0).epsilon(1e-12));
  CHECK(e.fuel(200.0, 20.0).fuel_W == doctest::Approx(12000.0).epsilon(1e-12));
  CHECK(e.fuel(100.0, 40.0).fuel_W == doctest::Approx(0.35 * 40000.0).epsilon(1e-12));
  CHECK(e.fuel(250.0, 16.0).fuel_W == doctest::Approx(0.38 * 40000.0).epsilon(1e-12));
  // And no feasible grid speed beats it (brute force with the engine's own fuel()).
  for (int j = 0; j <= 200; ++j) {
    const double wj = 100.0 + 200.0 * j / 200;
    if (4000.0 / wj > 80.0) continue;
    CHECK(e.fuel(w, 4000.0 / w).fuel_W <= e.fuel(wj, 4000.0 / wj).fuel_W);
  }
}

TEST_CASE("best_efficiency_ratio puts the engine on its line through the belt ratio") {
  const auto e = hand_engine();
  const best_efficiency_ratio line(e);
  const pushbelt_cvt cvt = justy();
  // 4 kW belongs at 200 rad/s (previous test). Wheel 20 rad/s: input per unit ratio
  // 20·5.6832 = 113.664 rad/s, so the ratio is 200/113.664 = 1.75957, inside [0.46, 2.6].
  const auto c = line.select(cvt, 20.0, 4000.0);
  CHECK(c.ratio == doctest::Approx(200.0 / 113.664).epsilon(1e-12));
  CHECK_FALSE(c.limited);
  CHECK(cvt.input_speed(c.ratio, 20.0) == doctest::Approx(200.0).epsilon(1e-12));
}

TEST_CASE("best_efficiency_ratio with a driving floor holds the engine at the floor, never below it") {
  const auto e = hand_engine();
  const best_efficiency_ratio free_line(e);
  const best_efficiency_ratio floored(e, 250.0);  // rad/s: above the line's 200 rad/s at 4 kW
  const pushbelt_cvt cvt = justy();
  CHECK(floored.min_driving_speed() == 250.0);
  // 4 kW: the line wants 200 rad/s (above); the floor lifts it to 250. Wheel 20 rad/s:
  // 250/113.664 = 2.19946, inside [0.46, 2.6], and the input is at least 250 exactly.
  const auto c = floored.select(cvt, 20.0, 4000.0);
  CHECK(c.ratio == doctest::Approx(250.0 / 113.664).epsilon(1e-12));
  CHECK(cvt.input_speed(c.ratio, 20.0) >= 250.0);
  CHECK_FALSE(c.limited);
  // At 24 kW the line's 300 rad/s is above the floor: nothing changes.
  CHECK(floored.select(cvt, 40.0, 24000.0).ratio == free_line.select(cvt, 40.0, 24000.0).ratio);
  // Braking or coasting (no positive demand) the engine goes to idle as before.
  CHECK(floored.select(cvt, 20.0, 0.0).ratio == free_line.select(cvt, 20.0, 0.0).ratio);
  // Round-off never leaves the input below the floor, over many wheel speeds.
  for (int k = 1; k <= 400; ++k) {
    const double wheel = 10.0 + 0.0731 * k;
    CAPTURE(wheel);
    const auto ck = floored.select(cvt, wheel, 1000.0);
    if (!ck.limited) CHECK(cvt.input_speed(ck.ratio, wheel) >= 250.0);
  }
  CHECK_THROWS_WITH_AS((void)best_efficiency_ratio(e, -1.0),
                       doctest::Contains("best_efficiency_ratio: min_driving_speed_rad_s must be finite and >= 0, is -1"),
                       hevsim::data_error);
}

TEST_CASE("best_efficiency_ratio clamps the ratio to the belt's range and says so") {
  const auto e = hand_engine();
  const best_efficiency_ratio line(e);
  const pushbelt_cvt cvt = justy();
  SUBCASE("too slow a wheel wants more than 2.6") {
    // 4 kW at 200 rad/s; wheel 1 rad/s: 200/5.6832 = 35.2 ≫ 2.6.
    const auto c = line.select(cvt, 1.0, 4000.0);
    CHECK(c.ratio == 2.6);
    CHECK(c.limited);
  }
  SUBCASE("too fast a wheel wants less than 0.46") {
    // Wheel 200 rad/s: 200/1136.64 = 0.176 < 0.46.
    const auto c = line.select(cvt, 200.0, 4000.0);
    CHECK(c.ratio == 0.46);
    CHECK(c.limited);
  }
}

TEST_CASE("best_efficiency_ratio aims at idle speed when no power is asked") {
  const auto e = hand_engine();
  const best_efficiency_ratio line(e);
  const pushbelt_cvt cvt = justy();
  // Idle 100 rad/s at wheel 20 rad/s: ratio 100/113.664 = 0.87979.
  for (const double p : {0.0, -5000.0}) {
    CAPTURE(p);
    const auto c = line.select(cvt, 20.0, p);
    CHECK(c.ratio == doctest::Approx(100.0 / 113.664).epsilon(1e-12));
    CHECK_FALSE(c.limited);
  }
}
