// Unit tests for powertrains/parallel.hpp with the 1998 WVU FutureCar, composed
// the way examples/vehicles/wvu_futurecar_1998.hpp composes it (thesis-model.md
// §5.3): 1584 kg, Cd 0.31, A 2.05 m², μ 0.0065, wheel radius 0.33 m; Saturn
// 1.9 L map scaled to 1.6 L, idle 800 rpm; UQM SR218N motor (ratio 1.65) on
// one shaft ahead of the thesis's 5-speed manual, final drive 3.9 (the motor
// map tops out at 225 N·m, inside 200–250); clutch slipping below 1000 rpm;
// semi-load-following control; regen limit 35 kW, none below 5 m/s; thesis
// pack 324 V / 13 Ah / 0.52 Ω; 500 W accessories; start at 70 % SoC.
// Variants: thesis (printed PAR rules, transmission loss counted once),
// default (physical rules, hysteresis schedule capped at the motor's top
// speed) and EV runs (engine never on, start full).
#include <doctest/doctest.h>

#include <boost/hana/at.hpp>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/thesis/parallel.hpp>

#include "support/vehicles.hpp"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

using namespace hevsim;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

template <class Engine, class Shift, class Controller, class Rules, class Accel = five_point_acceleration>
using futurecar = parallel<Engine, thesis_battery, manual_gearbox_5, Shift, Controller, Rules, linear_cold_start, Accel>;

template <class Accel = five_point_acceleration>
using thesis_car = futurecar<map_engine<nearest_cell>, thesis_shift, semi_load_following, thesis_parallel_rules, Accel>;
// The default variants are compositions of parts (parallel_hybrid).
template <class Accel = five_point_acceleration>
using default_car = parallel_hybrid<map_engine<linear_interp>, thesis_battery, manual_gearbox_5, hysteresis_shift,
                                    semi_load_following, linear_cold_start, Accel>;
using thesis_ev = futurecar<map_engine<nearest_cell>, thesis_shift, parallel_engine_never_on, thesis_parallel_rules>;
using default_ev = parallel_hybrid<map_engine<linear_interp>, thesis_battery, manual_gearbox_5, hysteresis_shift,
                                   parallel_engine_never_on>;

static_assert(Powertrain<thesis_car<>>);
static_assert(Powertrain<default_car<>>);
static_assert(Powertrain<thesis_ev>);
static_assert(Powertrain<default_ev>);
static_assert(Powertrain<default_car<backward_difference_acceleration>>);

vehicle_body futurecar_body() {
  vehicle_body b;
  b.mass_kg = 1584.0;
  b.drag_coefficient = 0.31;
  b.frontal_area_m2 = 2.05;
  b.rolling_coefficient = 0.0065;
  b.wheel_radius_m = 0.33;
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

struct parts {
  engine_map_data engine;
  map_motor motor;
  manual_gearbox_5 gearbox;
  thesis_shift thesis_gears;
  hysteresis_shift default_gears;
};

parts futurecar_parts() {
  const map_motor motor(io::load_motor_map(data_dir + "/maps/advisor_mc_pm32ev_uqm_sr218n.json"));
  const double tmax = motor.map_torque_max();  // 225 N·m
  thesis_shift ts;
  ts.torque_ref_Nm = tmax;
  ts.overspeed_rpm = 6000.0;
  ts.k_high = 0.8;
  ts.k_low = 0.7;
  hysteresis_shift hs;
  hs.overspeed_rpm = units::to_rpm(motor.max_speed()) / parallel_common{}.motor_ratio;
  return {scale_displacement(io::load_engine_map(data_dir + "/maps/advisor_fc_si95_saturn_1p9_dohc.json"), 1.6), motor,
          thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8), ts, hs};
}

const double idle = 800.0 * units::rpm;
const thesis_battery pack({324.0, 13.0, 0.52});

template <class Accel = five_point_acceleration>
thesis_car<Accel> make_thesis() {
  const parts p = futurecar_parts();
  return thesis_car<Accel>({"wvu_futurecar_1998", futurecar_body(), 500.0, {}, p.thesis_gears, {}, {}, {}},
                           map_engine<nearest_cell>(p.engine, {idle}), p.motor, pack, p.gearbox);
}
template <class Accel = five_point_acceleration>
default_car<Accel> make_default() {
  const parts p = futurecar_parts();
  return make_parallel_hybrid<Accel>(
      parallel_hybrid_params<hysteresis_shift>{"wvu_futurecar_1998", futurecar_body(), 500.0, {}, p.default_gears, {}, {}},
      map_engine<linear_interp>(p.engine, {idle}), p.motor, pack, p.gearbox);
}
thesis_ev make_thesis_ev() {
  const parts p = futurecar_parts();
  parallel_common common;
  common.initial_soc = 1.0;
  return thesis_ev({"wvu_futurecar_1998", futurecar_body(), 500.0, common, p.thesis_gears, {}, {}, {}},
                   map_engine<nearest_cell>(p.engine, {idle}), p.motor, pack, p.gearbox);
}
default_ev make_default_ev() {
  const parts p = futurecar_parts();
  parallel_common common;
  common.initial_soc = 1.0;
  return make_parallel_hybrid(
      parallel_hybrid_params<hysteresis_shift, parallel_engine_never_on>{"wvu_futurecar_1998", futurecar_body(), 500.0,
                                                                          common, p.default_gears, {}, {}},
      map_engine<linear_interp>(p.engine, {idle}), p.motor, pack, p.gearbox);
}

/// A thesis trace column's name in the composed default's trace.
std::string column(bool composed, const std::string& thesis_name) {
  if (!composed) return thesis_name;
  if (thesis_name == "accel_mps2" || thesis_name == "brakes_W") return "wheels." + thesis_name;
  if (thesis_name == "battery_W") return "battery.terminal_W";
  if (thesis_name == "speed_mps" || thesis_name.rfind("sink_", 0) == 0) return thesis_name;
  if (thesis_name == "motor_Nm") return "motor.torque_Nm";     // the machine on the shaft
  if (thesis_name == "motor_elec_W") return "motor.electrical_W";
  if (thesis_name == "clutch_slip_W") return "clutch.slip_W";  // the launch clutch
  return "engine." + thesis_name;
}

drive_cycle ftp_with_soak() { return hevsim_test::ftp75_with_soak(); }
drive_cycle data_cycle(const std::string& name) { return io::load_cycle(data_dir + "/cycles/" + name + ".csv"); }

/// 1 m/s² from rest to 12 m/s, one second at 12 m/s, −1 m/s² back to rest, one
/// more second at rest: V = 0, 1, …, 12, 12, 11, …, 0, 0 (27 samples, 1 s apart).
drive_cycle up_and_down() {
  drive_cycle c;
  c.name = "up_and_down";
  c.dt_s = 1.0;
  for (int v = 0; v <= 12; ++v) c.speed_mps.push_back(v);
  for (int v = 12; v >= 0; --v) c.speed_mps.push_back(v);
  c.speed_mps.push_back(0.0);
  return c;
}

// Road load of the FutureCar by hand at speed V and acceleration a (flat road):
// m·a·V + ½·1.2·0.31·2.05·V³ + 0.0065·1584·9.81·V.
double wheel_W(double v, double a) { return 1584.0 * a * v + 0.5 * 1.2 * 0.31 * 2.05 * v * v * v + 0.0065 * 1584.0 * 9.81 * v; }

constexpr double rpm_by_hand = 2.0 * 3.14159265358979323846 / 60.0;
constexpr double gear_eta[] = {0.96, 0.96, 0.96, 0.98, 0.955};  // thesis manual, gears 1–5

}  // namespace

// ---------------------------------------------------------------------------
// The clutch at launch (default rules)
// ---------------------------------------------------------------------------

TEST_CASE("parallel default rules slip the clutch at launch by the hand-computed power") {
  const auto pt = make_default<backward_difference_acceleration>();
  const drive_cycle c = up_and_down();
  auto s = pt.initial_state(c);
  (void)pt.step(s, c, 0);
  const auto o = pt.step(s, c, 1);

  // k = 1: V = 1 m/s, a = (1 − 0)/1 = 1 m/s² (backward difference).
  // P_w = 1584·1·1 + 0.38130 + 101.00376 = 1685.385 W.
  const double p_w = wheel_W(1.0, 1.0);
  CHECK(p_w == doctest::Approx(1685.385).epsilon(1e-6));
  CHECK(o.point.wheels.wheel_W == doctest::Approx(p_w).epsilon(1e-12));
  // First gear (up-shift to 2nd would turn it at 3.03·3.9·1.833 = 21.7 rad/s, below 1500 rpm).
  CHECK(boost::hana::at_c<0>(o.point.chain).gear == 1.0);
  // ω_wheel = 1/0.33 = 3.0303 rad/s; gearbox input ω_in = 3.0303·3.9·3.083 = 36.435 rad/s (348 rpm).
  const double w_in = 1.0 / 0.33 * 3.9 * 3.083;
  CHECK(boost::hana::at_c<0>(o.point.chain).input_rad_s == doctest::Approx(w_in).epsilon(1e-12));
  // Losses where they occur: final drive P_w/0.95 − P_w, gear (P_w/0.95)/0.96 − P_w/0.95.
  const double fd_in = p_w / 0.95, p_in = fd_in / 0.96;  // P_in = P_w/(0.95·0.96) = 1848.0 W
  CHECK(o.flows.sinks.final_drive == doctest::Approx(fd_in - p_w).epsilon(1e-9));
  CHECK(o.flows.sinks.gearbox == doctest::Approx(p_in - fd_in).epsilon(1e-9));
  // Clutch torque T = P_in/ω_in = 50.72 N·m; the shaft is held at 1000 rpm = 104.72 rad/s, so
  // the clutch slips T·(104.72 − 36.435) = 3463 W.
  const double w_min = 1000.0 * rpm_by_hand;
  const double t_clutch = p_in / w_in;
  const double slip = t_clutch * (w_min - w_in);
  CHECK(slip == doctest::Approx(3463.5).epsilon(1e-3));
  CHECK(boost::hana::at_c<1>(o.point.chain).slip_W == doctest::Approx(slip).epsilon(1e-9));  // the launch clutch
  CHECK(o.flows.sinks.clutch == doctest::Approx(slip).epsilon(1e-9));
  // SoC 0.70 ≥ 0.60: engine off, so the motor (at 1.65·104.72 rad/s) turns the slipping shaft
  // with T·ω_shaft = P_in + slip = 5311 W.
  CHECK(o.point.drive.engine_W == 0.0);
  const auto& motor = boost::hana::at_c<2>(o.point.chain);  // the machine on the shaft
  CHECK(motor.speed_rad_s == doctest::Approx(1.65 * w_min).epsilon(1e-12));
  CHECK(motor.torque_Nm * motor.speed_rad_s == doctest::Approx(t_clutch * w_min).epsilon(1e-9));
  CHECK(std::abs(o.flows.residual()) < 1e-9 * p_w);
}

TEST_CASE("parallel default rules record the launch slip in the trace") {
  const auto pt = make_default<backward_difference_acceleration>();
  const drive_cycle c = up_and_down();
  trace_recorder rec;
  const run_result r = simulate(pt, c, rec);
  REQUIRE(rec.rows == c.size());
  // Same hand numbers as above for row 1 (t = 1 s).
  const double p_in = wheel_W(1.0, 1.0) / (0.95 * 0.96);
  const double w_in = 1.0 / 0.33 * 3.9 * 3.083, w_min = 1000.0 * rpm_by_hand;
  const double slip = p_in / w_in * (w_min - w_in);
  CHECK(rec.at(1, "clutch.slip_W") == doctest::Approx(slip).epsilon(1e-9));
  CHECK(rec.at(1, "sink_clutch_W") == doctest::Approx(slip).epsilon(1e-9));
  CHECK(rec.at(0, "sink_clutch_W") == 0.0);  // at rest nothing crosses the clutch
  CHECK(r.ledger.sinks.clutch >= slip * c.dt_s);
  CHECK(r.ledger.relative_residual() < 1e-9);
}

// ---------------------------------------------------------------------------
// Energy balance of whole runs
// ---------------------------------------------------------------------------

TEST_CASE("parallel runs of every variant close their energy balance") {
  const std::vector<drive_cycle> cycles{ftp_with_soak(), data_cycle("hwfet"), data_cycle("us06")};
  for (const drive_cycle& c : cycles) {
    CAPTURE(c.name);
    const run_result t = simulate(make_thesis(), c);
    const run_result d = simulate(make_default(), c);
    const run_result te = simulate(make_thesis_ev(), c);
    const run_result de = simulate(make_default_ev(), c);
    // sources − sinks − Δstored ≈ 0, relative to the largest of the three.
    CHECK(t.ledger.relative_residual() < 1e-9);
    CHECK(d.ledger.relative_residual() < 1e-9);
    CHECK(te.ledger.relative_residual() < 1e-9);
    CHECK(de.ledger.relative_residual() < 1e-9);
    // The thesis variant keeps the clutch slip out of its balance (the original's side record).
    CHECK(t.ledger.sinks.clutch == 0.0);
    CHECK(te.ledger.sinks.clutch == 0.0);
    // EV runs burn nothing.
    CHECK(te.fuel_J == 0.0);
    CHECK(de.fuel_J == 0.0);
    CHECK(te.initial_soc == 1.0);
    CHECK(de.final_soc < 1.0);
  }
}

TEST_CASE("parallel default rules book clutch slip on the FTP and the thesis rules keep it aside") {
  const drive_cycle c = ftp_with_soak();
  // Default: every launch slips (gearbox input below 1000 rpm with power flowing), booked as a sink.
  const run_result d = simulate(make_default(), c);
  CHECK(d.ledger.sinks.clutch > 0.0);
  CHECK(d.ledger.relative_residual() < 1e-9);
  // Thesis: the slip is computed (point.clutch_slip_W) but not booked.
  trace_recorder rec;
  const run_result t = simulate(make_thesis(), c, rec);
  double side_record = 0.0;
  for (std::size_t k = 0; k < rec.rows; ++k) side_record += std::abs(rec.at(k, "clutch_slip_W"));
  CHECK(side_record > 0.0);
  CHECK(t.ledger.sinks.clutch == 0.0);
  CHECK(t.ledger.relative_residual() < 1e-9);
}

// ---------------------------------------------------------------------------
// No regeneration below 5 m/s
// ---------------------------------------------------------------------------

TEST_CASE("parallel variants do not regenerate below 5 m/s and brake instead") {
  const drive_cycle c = up_and_down();
  trace_recorder rt, rd;
  (void)simulate(make_thesis<backward_difference_acceleration>(), c, rt);
  (void)simulate(make_default<backward_difference_acceleration>(), c, rd);
  // Decelerating steps k = 21 … 24 run at V = 4, 3, 2, 1 m/s with a = −1 m/s²: the road
  // load is negative, P_w = −1584·V + 0.3813·V³ + 101.004·V, and below 5 m/s the brakes
  // take all of it: brakes = 1584·V − 0.3813·V³ − 101.004·V (V = 3: 4438.7 W).
  for (std::size_t k = 21; k <= 24; ++k) {
    const double v = c.speed_mps[k];
    const double braking = -wheel_W(v, -1.0);
    CAPTURE(k);
    REQUIRE(braking > 0.0);
    for (const trace_recorder* rec : {&rt, &rd}) {
      CHECK(rec->at(k, column(rec == &rd, "accel_mps2")) == -1.0);
      CHECK(rec->at(k, column(rec == &rd, "brakes_W")) == doctest::Approx(braking).epsilon(1e-9));
      CHECK(rec->at(k, column(rec == &rd, "sink_brakes_W")) == doctest::Approx(braking).epsilon(1e-9));
      // The motor is not generating: it draws (its no-load loss) or nothing.
      CHECK(rec->at(k, column(rec == &rd, "motor_elec_W")) >= 0.0);
      CHECK(rec->at(k, column(rec == &rd, "motor_Nm")) >= 0.0);
      // The battery is not charged: it delivers the accessories and any motor loss.
      CHECK(rec->at(k, column(rec == &rd, "battery_W")) > 0.0);
    }
  }
  CHECK(-wheel_W(3.0, -1.0) == doctest::Approx(4438.69).epsilon(1e-5));
  // By contrast, at 11 m/s (k = 14) the braking power −P_w = 15 805 W is regenerated:
  // the motor feeds the bus and the brakes take nothing.
  for (const trace_recorder* rec : {&rt, &rd}) {
    CHECK(rec->at(14, column(rec == &rd, "speed_mps")) == 11.0);
    CHECK(rec->at(14, column(rec == &rd, "motor_elec_W")) < 0.0);
    CHECK(rec->at(14, column(rec == &rd, "brakes_W")) == 0.0);
  }
}

// ---------------------------------------------------------------------------
// Thesis rules: the transmission loss counted once
// ---------------------------------------------------------------------------

TEST_CASE("parallel thesis rules count the transmission loss once at a launch step") {
  const auto pt = make_thesis<backward_difference_acceleration>();
  const drive_cycle c = up_and_down();
  parallel_state s = pt.initial_state(c);
  (void)pt.step(s, c, 0);
  const parallel_output o = pt.step(s, c, 1);
  // k = 1: Pt = 1685.385 W (as above), first gear held for the first 5 s (η = 0.96·0.95 = 0.912),
  // engine off at 70 % SoC: P_m = Pt + |Pt|·(1 − 0.912) = 1.088·Pt = 1833.70 W, the loss once.
  const double p_t = wheel_W(1.0, 1.0);
  CHECK(o.point.engine_mode == static_cast<double>(engine_mode::off));
  CHECK(o.point.gear == 1.0);
  CHECK(o.point.motor_Nm * o.point.motor_rad_s == doctest::Approx(p_t + p_t * (1.0 - 0.96 * 0.95)).epsilon(1e-12));
  CHECK(o.point.motor_Nm * o.point.motor_rad_s == doctest::Approx(1833.70).epsilon(1e-5));
  // Below 1000 rpm at the gearbox input the motor is held at 1000 rpm · 1.65.
  CHECK(o.point.motor_rad_s == doctest::Approx(1000.0 * rpm_by_hand * 1.65).epsilon(1e-12));
  // The balance books that loss as the gearbox's: P_m + P_engine − Pt = 0.088·Pt.
  CHECK(o.flows.sinks.gearbox == doctest::Approx(p_t * (1.0 - 0.96 * 0.95)).epsilon(1e-9));
  CHECK(o.flows.sinks.clutch == 0.0);
  CHECK(o.unbooked_clutch_slip_W > 0.0);
}

TEST_CASE("parallel thesis rules count the transmission loss once at every engine-off step of the HWFET") {
  const drive_cycle c = data_cycle("hwfet");
  trace_recorder rec;
  (void)simulate(make_thesis(), c, rec);
  int checked = 0;
  for (std::size_t k = 1; k < rec.rows; ++k) {
    const double v = rec.at(k, "speed_mps"), p_w = rec.at(k, "wheel_W");
    // Moving (ω ≥ 0.01 rad/s), engine off, and Pt equal to the road load (driving, or braking
    // above 5 m/s within the 35 kW regeneration limit).
    if (v / 0.33 < 0.01 || rec.at(k, "engine_mode") != static_cast<double>(engine_mode::off)) continue;
    if (p_w < 0.0 && (v < 5.0 || p_w < -35000.0)) continue;
    const int g = static_cast<int>(rec.at(k, "gear"));
    const double eta = gear_eta[g - 1] * 0.95;
    CAPTURE(k);
    CAPTURE(g);
    // P_m = Pt + |Pt|·(1 − η_gear·0.95).
    CHECK(rec.at(k, "motor_Nm") * rec.at(k, "motor_rad_s") ==
          doctest::Approx(p_w + std::abs(p_w) * (1.0 - eta)).epsilon(1e-9).scale(1.0));
    ++checked;
  }
  CHECK(checked > 100);
}
