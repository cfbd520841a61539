// Unit tests for powertrains/conventional.hpp with the 1996 VW Passat TDI
// (thesis-model.md §8: 1474 kg, Cd 0.34, A 1.9 m², μ 0.0065, 1.9 L TDI,
// 5-speed manual), built the way examples/vehicles/thesis_conventional.hpp
// builds it: the public ADVISOR FC_CI67 map scaled to 1.9 L, idle 800 rpm,
// 500 W of accessories; thesis variant = nearest-cell map, thesis_shift with
// the code's manual thresholds, thesis rules; default variant = bilinear
// map, hysteresis_shift with over-speed at the map's top speed, physical rules.
#include <doctest/doctest.h>

#include <boost/hana/at.hpp>

#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/thesis/conventional.hpp>

#include "support/test_support.hpp"
#include "support/vehicles.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

using namespace hevsim;

namespace {

template <class G>
using thesis_conv = conventional<map_engine<nearest_cell>, G, thesis_shift, thesis_conventional_rules>;
template <class G>
using default_conv = conventional_vehicle<map_engine<linear_interp>, G, hysteresis_shift>;
using thesis_passat_t = thesis_conv<manual_gearbox_5>;
using default_passat_t = default_conv<manual_gearbox_5>;

static_assert(Powertrain<thesis_passat_t>);
static_assert(Powertrain<default_passat_t>);

const std::string tdi_path = std::string(HEVSIM_DATA_DIR) + "/maps/advisor_fc_ci67_vw_1p9_tdi.json";
const double idle = 800.0 * units::rpm;  // thesis idle speed

vehicle_body passat_body() {
  vehicle_body b;
  b.mass_kg = 1474.0;
  b.drag_coefficient = 0.34;
  b.frontal_area_m2 = 1.9;
  b.rolling_coefficient = 0.0065;
  b.wheel_radius_m = 0.33;
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

engine_map_data passat_map() { return scale_displacement(io::load_engine_map(tdi_path), 1.9); }

manual_gearbox_5 passat_gearbox(const engine_map_data& d) {
  const double tmax = d.torque_Nm.maxCoeff();
  return thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);  // 179.8 N·m → 4.8
}

thesis_passat_t thesis_passat() {
  const engine_map_data d = passat_map();
  thesis_shift s;
  s.torque_ref_Nm = d.torque_Nm.maxCoeff();
  s.overspeed_rpm = 6000.0;
  s.k_high = 0.8;
  s.k_low = 0.7;
  thesis_passat_t::params p{"vw_passat_1996", passat_body(), 500.0, s, {}, {}};
  return {p, map_engine<nearest_cell>(d, {idle}), passat_gearbox(d)};
}

default_passat_t default_passat() {
  const engine_map_data d = passat_map();
  conventional_vehicle_params<hysteresis_shift> p{"vw_passat_1996", passat_body(), 500.0, {}, {}};
  p.shift.overspeed_rpm = units::to_rpm(d.speed_rad_s[d.speed_rad_s.size() - 1]);
  return make_conventional_vehicle(p, map_engine<linear_interp>(d, {idle}), passat_gearbox(d));
}

drive_cycle ftp_with_soak() { return hevsim_test::ftp75_with_soak(); }

drive_cycle data_cycle(const std::string& name) {
  // Appended piecewise: GCC 12 warns (-Warray-bounds, a false positive) on the chained operator+.
  std::string path(HEVSIM_DATA_DIR);
  path += "/cycles/";
  path += name;
  path += ".csv";
  return io::load_cycle(path);
}

drive_cycle steady_45() { return steady_speed(45.0 * units::mph, 500.0, 1.0, "steady_45mph"); }

nlohmann::json tdi_json() {
  std::ifstream f(tdi_path);
  return nlohmann::json::parse(f);
}

template <class Out>
double step_residual(const Out& o) {
  return o.flows.residual();
}
/// The gearbox's state and signals in a composed step (the chain's first part).
template <class State>
auto& gearbox_state(State& s) {
  return boost::hana::at_c<0>(s.chain);
}
template <class Out>
const auto& gear_signals(const Out& o) {
  return boost::hana::at_c<0>(o.point.chain);
}
/// The gearbox's and the engine's books in a composed step (wheels, gearbox, engine, ...).
template <class Out>
const auto& gear_book(const Out& o) {
  return boost::hana::at_c<1>(o.parts);
}
template <class Out>
const auto& engine_book(const Out& o) {
  return boost::hana::at_c<2>(o.parts);
}

}  // namespace

// ---------------------------------------------------------------------------
// Published figure (thesis-model.md §9 item 11)
// ---------------------------------------------------------------------------

TEST_CASE("conventional: the thesis-variant Passat at a steady 45 mph gives 83.7 mpg on the public maps") {
  const run_result r = simulate(thesis_passat(), steady_45());
  CHECK(r.variant == "thesis");
  CHECK(r.mpge() == doctest::Approx(83.7).epsilon(0.3 / 83.7));  // spec §9 item 11: 83.7 with the defect
}

// ---------------------------------------------------------------------------
// Energy balance of whole runs
// ---------------------------------------------------------------------------

TEST_CASE("conventional: every thesis-variant run closes its energy balance") {
  const auto pt = thesis_passat();
  for (const drive_cycle& c : {steady_45(), ftp_with_soak(), data_cycle("hwfet"), data_cycle("us06")}) {
    CAPTURE(c.name);
    const run_result r = simulate(pt, c);
    CHECK(r.ledger.relative_residual() < 1e-9);  // sources − sinks − Δstored ≈ 0
    CHECK(r.fuel_J > 0.0);
  }
}

TEST_CASE("conventional: every default-variant run closes its energy balance") {
  const auto pt = default_passat();
  for (const drive_cycle& c : {steady_45(), ftp_with_soak(), data_cycle("hwfet"), data_cycle("us06")}) {
    CAPTURE(c.name);
    const run_result r = simulate(pt, c);
    CHECK(r.ledger.relative_residual() < 1e-9);
    CHECK(r.fuel_J > 0.0);
  }
}

TEST_CASE("conventional: the run distance is the sum of V·dt over the cycle") {
  const drive_cycle c = ftp_with_soak();
  const run_result r = simulate(default_passat(), c);
  CHECK(r.distance_m == doctest::Approx(c.distance_sum_m()).epsilon(1e-12));  // thesis §3: distance = ΣV·Δt
  CHECK(r.duration_s == doctest::Approx(2477.0));
  CHECK(r.cycle == "ftp75");
}

TEST_CASE("conventional: mpge uses each variant's mile and gallon") {
  const run_result t = simulate(thesis_passat(), steady_45());
  const run_result d = simulate(default_passat(), steady_45());
  // Thesis: 1609 m per mile and 3.6e6·0.0002928·115400 J per gallon (≈ 121.6 MJ).
  CHECK(t.mpge() == doctest::Approx((t.distance_m / 1609.0) / (t.fuel_J / (3.6e6 * 0.0002928 * 115400.0))));
  // Default: 1609.344 m per mile and EPA's 33.7 kWh per gallon.
  CHECK(d.mpge() == doctest::Approx((d.distance_m / 1609.344) / (d.fuel_J / (33.7 * 3.6e6))));
  // 500 steps of 20.1168 m/s·1 s = 10 058.4 m in both.
  CHECK(t.distance_m == doctest::Approx(500.0 * 45.0 * 0.44704));
  CHECK(d.distance_m == doctest::Approx(500.0 * 45.0 * 0.44704));
}

// ---------------------------------------------------------------------------
// One steady step of the default variant, by hand
// ---------------------------------------------------------------------------

TEST_CASE("conventional: a steady 45 mph step of the default variant books the driveline losses by hand") {
  const auto pt = default_passat();
  const drive_cycle c = steady_45();
  default_passat_t::state_type s{};
  gearbox_state(s).gear = 5;
  gearbox_state(s).since_shift_s = 1e9;
  const default_passat_t::output_type o = pt.step(s, c, 100);

  // Road load at V = 45·0.44704 = 20.1168 m/s, a = 0:
  const double v = 45.0 * 0.44704;
  const double aero = 0.5 * 1.2 * 0.34 * 1.9 * v * v * v;  // ≈ 3155.4 W
  const double rolling = 0.0065 * 1474.0 * 9.81 * v;       // ≈ 1890.8 W
  const double p_w = aero + rolling;                      // ≈ 5046.2 W
  CHECK(o.point.wheels.accel_mps2 == doctest::Approx(0.0));
  CHECK(o.point.wheels.wheel_W == doctest::Approx(p_w).epsilon(1e-9));
  CHECK(o.flows.sinks.aero == doctest::Approx(aero).epsilon(1e-12));
  CHECK(o.flows.sinks.rolling == doctest::Approx(rolling).epsilon(1e-12));

  // Gear 5 holds: 5th turns at 20.1168/0.33·4.8·0.741 = 216.8 rad/s (2070 rpm) > 1100 rpm
  // and needs ≈ 28 N·m, far below 0.9 of full load (≈ 178 N·m); there is no 6th.
  const double w_in = v / 0.33 * 4.8 * 0.741;
  CHECK(gear_signals(o).gear == 5.0);
  CHECK_FALSE(gear_book(o).shifts.hit);
  CHECK(gear_signals(o).input_rad_s == doctest::Approx(w_in).epsilon(1e-12));
  CHECK(o.point.drive.speed_rad_s == doctest::Approx(w_in).epsilon(1e-12));  // clutch engaged: above idle

  // Losses where they occur: final drive P_w/0.95 − P_w, gear (P_w/0.95)/0.955 − P_w/0.95.
  const double fd_in = p_w / 0.95;
  const double gb_in = fd_in / 0.955;
  CHECK(o.flows.sinks.final_drive == doctest::Approx(fd_in - p_w).epsilon(1e-9));  // ≈ 265.6 W
  CHECK(o.flows.sinks.gearbox == doctest::Approx(gb_in - fd_in).epsilon(1e-9));    // ≈ 250.3 W
  CHECK(o.flows.sinks.accessories == 500.0);
  CHECK(o.flows.sinks.brakes == 0.0);
  CHECK(o.flows.sinks.clutch == 0.0);
  CHECK(o.flows.sources.unserved == 0.0);

  // Crankshaft: gearbox input plus accessories; torque = that / ω_in.
  const double shaft = gb_in + 500.0;
  CHECK(o.point.drive.crank_W == doctest::Approx(shaft).epsilon(1e-9));
  CHECK(o.fuel_converter_W == doctest::Approx(shaft).epsilon(1e-9));
  CHECK(o.point.drive.torque_Nm == doctest::Approx(shaft / w_in).epsilon(1e-9));  // ≈ 27.96 N·m
  CHECK_FALSE(engine_book(o).torque_limit.hit);

  // Fuel from the engine component at that point; engine loss = fuel − crank.
  const double fuel = pt.drive().engine.fuel(w_in, shaft / w_in).fuel_W;
  CHECK(o.point.drive.fuel_W == doctest::Approx(fuel).epsilon(1e-9));
  CHECK(o.flows.sinks.fuel_converter_loss == doctest::Approx(fuel - shaft).epsilon(1e-9));
  CHECK(o.point.drive.efficiency == doctest::Approx(shaft / fuel).epsilon(1e-9));
  CHECK(o.point.drive.efficiency > 0.1);   // a diesel at 2070 rpm and light load:
  CHECK(o.point.drive.efficiency < 0.45);  // well inside physical limits
  CHECK(engine_book(o).on.hit);
  CHECK(std::abs(step_residual(o)) < 1e-9 * fuel);  // the step closes its own balance
}

TEST_CASE("conventional: the default variant shifts from 4th to 5th at a steady 45 mph") {
  const auto pt = default_passat();
  const drive_cycle c = steady_45();
  default_passat_t::state_type s{};
  gearbox_state(s).gear = 4;
  gearbox_state(s).since_shift_s = 10.0;
  const default_passat_t::output_type o = pt.step(s, c, 100);
  // 4th: 2070·0.888/0.741 = 2481 rpm, light load: no down-shift. 5th would turn at
  // 2070 rpm >= 1500 and need ≈ 28 N·m <= 0.6·178 N·m: up.
  CHECK(gear_signals(o).gear == 5.0);
  CHECK(gear_book(o).shifts.hit);
  CHECK_FALSE(gear_book(o).shift_reversals.hit);  // no earlier shift to reverse
  CHECK(gearbox_state(s).gear == 5);
  CHECK(gearbox_state(s).since_shift_s == doctest::Approx(1.0));  // reset to 0 at the shift, then one step of 1 s
  CHECK(gearbox_state(s).last_shift_direction == 1);
}

TEST_CASE("conventional: at launch below idle speed the default variant slips the clutch at idle") {
  const auto pt = default_passat();
  drive_cycle c;
  c.name = "ramp";
  c.speed_mps = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0};  // a = 1 m/s² everywhere inside
  default_passat_t::state_type s{};  // first gear
  const default_passat_t::output_type o = pt.step(s, c, 1);
  // k = 1: a = (−3·1 + 4·2 − 3)/2 = 1 m/s²; V = 1 m/s:
  // P_w = 1474·1·1 + ½·1.2·0.34·1.9·1 + 0.0065·1474·9.81·1 = 1474 + 0.3876 + 93.989 ≈ 1568.4 W.
  const double p_w = 1474.0 + 0.5 * 1.2 * 0.34 * 1.9 + 0.0065 * 1474.0 * 9.81;
  CHECK(o.point.wheels.wheel_W == doctest::Approx(p_w).epsilon(1e-12));
  // 1st: ω_in = 1/0.33·4.8·3.083 = 44.84 rad/s (428 rpm) < ω_idle = 83.78 rad/s: slip.
  // (2nd would turn at 254 rpm < 1500: no up-shift.)
  const double w_in = 1.0 / 0.33 * 4.8 * 3.083;
  const double w_idle = 800.0 * units::rpm;
  CHECK(gear_signals(o).gear == 1.0);
  CHECK(gear_signals(o).input_rad_s == doctest::Approx(w_in).epsilon(1e-12));
  CHECK(o.point.drive.speed_rad_s == doctest::Approx(w_idle).epsilon(1e-12));
  // Clutch torque carries the gearbox input torque; the slip loss is T·(ω_idle − ω_in).
  const double gb_in = p_w / 0.95 / 0.96;
  const double t_clutch = gb_in / w_in;  // ≈ 38.35 N·m
  CHECK(o.flows.sinks.clutch == doctest::Approx(t_clutch * (w_idle - w_in)).epsilon(1e-9));
  CHECK(o.flows.sinks.final_drive == doctest::Approx(p_w / 0.95 - p_w).epsilon(1e-9));
  CHECK(o.flows.sinks.gearbox == doctest::Approx(gb_in - p_w / 0.95).epsilon(1e-9));
  const double shaft = t_clutch * w_idle + 500.0;  // ≈ 3713 W
  CHECK(o.point.drive.crank_W == doctest::Approx(shaft).epsilon(1e-9));
  CHECK(o.point.drive.torque_Nm == doctest::Approx(shaft / w_idle).epsilon(1e-9));
  CHECK(o.flows.stored.kinetic == doctest::Approx(1474.0).epsilon(1e-12));  // m·a·V
  CHECK_FALSE(engine_book(o).torque_limit.hit);  // ≈ 44 N·m, well under full load
  CHECK(std::abs(step_residual(o)) < 1e-9 * o.flows.sources.fuel);
}

namespace {
// Closed-throttle torque of the TDI at ω, by hand from the JSON curve.
double closed_throttle_by_hand(double w) {
  const nlohmann::json j = tdi_json();
  const auto& sp = j.at("max_torque_speed_rad_s");
  const auto& ct = j.at("closed_throttle_torque_Nm");
  for (std::size_t i = 0; i + 1 < sp.size(); ++i) {
    const double s0 = sp[i].get<double>(), s1 = sp[i + 1].get<double>();
    if (w >= s0 && w <= s1) {
      const double c0 = ct[i].get<double>(), c1 = ct[i + 1].get<double>();
      return c0 + (w - s0) / (s1 - s0) * (c1 - c0);
    }
  }
  return std::nan("");
}
}  // namespace

TEST_CASE("conventional: in a hard overrun the default variant cuts fuel, brakes on the engine and the rest on the brakes") {
  const auto pt = default_passat();
  drive_cycle c;
  c.name = "decel";
  for (int k = 0; k <= 10; ++k) c.speed_mps.push_back(30.0 - 2.0 * k);  // −2 m/s²
  default_passat_t::state_type s{};
  gearbox_state(s).gear = 5;
  gearbox_state(s).since_shift_s = 1e9;
  const default_passat_t::output_type o = pt.step(s, c, 5);
  // k = 5: V = 20 m/s, a = −2 m/s² (exact for a linear trace):
  // P_w = 1474·(−2)·20 + ½·1.2·0.34·1.9·8000 + 0.0065·1474·9.81·20 = −58960 + 3100.8 + 1879.8 ≈ −53979 W.
  const double p_w = 1474.0 * -2.0 * 20.0 + 0.5 * 1.2 * 0.34 * 1.9 * 8000.0 + 0.0065 * 1474.0 * 9.81 * 20.0;
  CHECK(o.point.wheels.wheel_W == doctest::Approx(p_w).epsilon(1e-12));
  // 5th (top) holds: 20/0.33·4.8·0.741 = 215.6 rad/s (2059 rpm) > 1100 rpm, negative torque.
  const double w_in = 20.0 / 0.33 * 4.8 * 0.741;
  CHECK(gear_signals(o).gear == 5.0);
  CHECK(o.point.drive.speed_rad_s == doctest::Approx(w_in).epsilon(1e-12));
  // The engine can absorb −T_ct·ω plus the 500 W of accessories; T_ct(215.6) ≈ −54.0 N·m,
  // so ≈ 12.1 kW, far less than the 0.95·0.955·53 979 ≈ 48 972 W coming back through the driveline.
  const double t_ct = closed_throttle_by_hand(w_in);
  const double absorb = -t_ct * w_in + 500.0;
  const double wheel_limit = -absorb / (0.95 * 0.955);  // wheel power that just fills it
  CHECK(o.flows.sinks.brakes == doctest::Approx(wheel_limit - p_w).epsilon(1e-9));
  CHECK(o.flows.sinks.brakes == doctest::Approx(wheel_limit - p_w).epsilon(1e-9));
  CHECK(o.point.drive.torque_Nm == doctest::Approx(t_ct).epsilon(1e-9));  // motored at the closed-throttle torque
  CHECK(o.point.drive.fuel_W == 0.0);                                       // fuel cut
  CHECK(o.flows.sources.fuel == 0.0);
  // Driveline losses on the reverse flow (wheel_limit < 0): the final drive passes 0.95 of it,
  // loss = 0.95·wheel − wheel = −0.05·wheel > 0; the gear passes 0.955 of that, loss = fd_in·0.955 − fd_in > 0.
  CHECK(o.flows.sinks.final_drive == doctest::Approx(wheel_limit * 0.95 - wheel_limit).epsilon(1e-9));
  CHECK(o.flows.sinks.gearbox == doctest::Approx(wheel_limit * 0.95 * 0.955 - wheel_limit * 0.95).epsilon(1e-9));
  CHECK(o.flows.sinks.final_drive > 0.0);
  CHECK(o.flows.sinks.gearbox > 0.0);
  CHECK(std::abs(step_residual(o)) < 1e-9 * std::abs(p_w));
}

// ---------------------------------------------------------------------------
// Standstill
// ---------------------------------------------------------------------------

namespace {
// Idle fuel of the TDI at 800 rpm and 500 W of accessories, by hand from the
// JSON map: T = 500/ω_idle = 5.968 N·m lies below the lowest torque row
// (14.5 N·m), so the fuel rate follows the line through rows 0 and 1 (Willans
// extension) in each of the two speed columns around ω_idle, which is then
// interpolated in speed.
double idle_fuel_W_by_hand() {
  const nlohmann::json j = tdi_json();
  const double w = 800.0 * 2.0 * 3.14159265358979323846 / 60.0;  // 83.776 rad/s
  const double T = 500.0 / w;
  const auto& sp = j.at("speed_rad_s");
  const auto& tq = j.at("torque_Nm");
  const auto& fr = j.at("fuel_rate_g_per_s");
  const double s0 = sp[0].get<double>(), s1 = sp[1].get<double>();  // 78.54, 104.72 rad/s
  REQUIRE(s0 < w);
  REQUIRE(w < s1);
  const double t0 = tq[0].get<double>(), t1 = tq[1].get<double>();  // 14.5, 29 N·m
  REQUIRE(T < t0);
  const double ft = (T - t0) / (t1 - t0);  // negative: below the lowest row
  auto column = [&](int c) {
    const double f0 = fr[0][c].get<double>(), f1 = fr[1][c].get<double>();
    return f0 + ft * (f1 - f0);
  };
  const double fs = (w - s0) / (s1 - s0);  // ≈ 0.2
  const double rate = column(0) + fs * (column(1) - column(0));
  REQUIRE(rate > 0.0);
  return rate * j.at("fuel_lhv_J_per_g").get<double>();
}
}  // namespace

TEST_CASE("conventional: at rest with the key on the default variant burns the map's idle fuel") {
  const auto pt = default_passat();
  const drive_cycle c = steady_speed(0.0, 10.0);
  default_passat_t::state_type s{};
  const default_passat_t::output_type o = pt.step(s, c, 3);
  const double w_idle = 800.0 * units::rpm;
  CHECK(gear_signals(o).gear == 1.0);
  CHECK(o.point.drive.speed_rad_s == doctest::Approx(w_idle));
  CHECK(o.point.drive.torque_Nm == doctest::Approx(500.0 / w_idle));  // accessories only
  CHECK(o.point.drive.crank_W == doctest::Approx(500.0));
  CHECK(o.point.drive.fuel_W == doctest::Approx(idle_fuel_W_by_hand()).epsilon(1e-12));
  // And the same as the component asked directly.
  CHECK(o.point.drive.fuel_W == doctest::Approx(pt.drive().engine.fuel(w_idle, 500.0 / w_idle).fuel_W).epsilon(1e-12));
  CHECK(engine_book(o).map_extrapolated.hit);  // below the lowest torque row
  CHECK(o.flows.sinks.brakes == 0.0);
  CHECK(o.flows.sinks.gearbox == 0.0);
  CHECK(o.flows.sinks.final_drive == 0.0);
  CHECK(std::abs(step_residual(o)) < 1e-9);
}

TEST_CASE("conventional: every step of a climb beyond the engine's power is counted as torque-limited") {
  // 20 m/s up a 40 % grade asks m·g·sinθ·V of the wheels alone, more than
  // any full-load point of the map could give (highest torque times top
  // speed): every step holds the engine at full load and misses the trace,
  // and the run's counters must say so step by step.
  const engine_map_data d = passat_map();
  const double p_bound = d.max_torque_Nm.maxCoeff() * d.curve_speed_rad_s.maxCoeff();
  drive_cycle c = steady_speed(20.0, 20.0);
  c.grade.assign(c.size(), 0.4);
  const double sin_t = 0.4 / std::sqrt(1.0 + 0.4 * 0.4);
  REQUIRE(1474.0 * 9.81 * sin_t * 20.0 > p_bound);
  const run_result r = simulate(default_passat(), c);
  const limit_counter& t = hevsim_test::part_counter(r, "engine.torque_limit");
  CHECK(t.steps == c.size());
  CHECK(t.seconds == doctest::Approx(static_cast<double>(c.size()) * c.dt_s));
  CHECK(t.worst > 0.0);
  CHECK(r.counters.trace_missed.steps == c.size());
  CHECK(r.ledger.relative_residual() < 1e-9);
}

TEST_CASE("conventional: a 10 s standstill of the default variant burns 10 steps of idle fuel") {
  // The default variant books every sample k = 0..9, each for dt = 1 s.
  const run_result r = simulate(default_passat(), steady_speed(0.0, 10.0));
  CHECK(r.fuel_J == doctest::Approx(10.0 * idle_fuel_W_by_hand()).epsilon(1e-12));
  CHECK(hevsim_test::part_counter(r, "engine.on").steps == 10);
  CHECK(r.distance_m == 0.0);
  CHECK(r.ledger.sinks.accessories == doctest::Approx(5000.0));  // 500 W · 10 s
  CHECK(r.ledger.relative_residual() < 1e-9);
}

TEST_CASE("conventional: a cold 10 s standstill of the default variant scales idle fuel by the running time") {
  drive_cycle c = steady_speed(0.0, 10.0);
  c.cold_start = true;
  const run_result r = simulate(default_passat(), c);
  // Engine running time at step k is k s: factor 2 − k/240 (CSP 2, CST 240 s);
  // Σ_{k=0}^{9} (2 − k/240) = 20 − 45/240 = 19.8125.
  CHECK(r.fuel_J == doctest::Approx(19.8125 * idle_fuel_W_by_hand()).epsilon(1e-12));
}

TEST_CASE("conventional: with the key off the default variant burns no fuel") {
  drive_cycle c = steady_speed(0.0, 10.0);
  c.key_on.assign(c.size(), 0);
  const run_result r = simulate(default_passat(), c);
  CHECK(r.fuel_J == 0.0);
  CHECK(hevsim_test::part_counter(r, "engine.on").steps == 0);
  CHECK(r.ledger.sinks.accessories == 0.0);  // accessories off with the key
}

TEST_CASE("conventional: a 10 s standstill of the thesis variant burns 9 steps of its idle fuel") {
  // Thesis §5.1: the loop runs i = 2..n, so sample k = 0 books nothing. At rest
  // P_t = 500 W of accessories, no transmission loss, ω = 800 rpm, T = 5.97 N·m:
  // column 0 (800 ≤ (750+1000)/2 rpm), row 0 (5.97 ≤ (14.5+29)/2, > 5 N·m), so
  // η = eff(0,0) = 14.5·ω₀ / (ṁ₀₀·LHV); top torque 179.8 ≤ 200: no ×1.1.
  // P_f = max(3000, 500/η).
  const nlohmann::json j = tdi_json();
  const double eff00 = j["torque_Nm"][0].get<double>() * j["speed_rad_s"][0].get<double>() /
                       (j["fuel_rate_g_per_s"][0][0].get<double>() * j["fuel_lhv_J_per_g"].get<double>());
  const double p_f = std::max(3000.0, 500.0 / eff00);  // ≈ 4278 W

  const auto pt = thesis_passat();
  const drive_cycle c = steady_speed(0.0, 10.0);
  conventional_state s;
  const auto first = pt.step(s, c, 0);
  CHECK(first.flows.sources.fuel == 0.0);  // k = 0: nothing
  const auto o = pt.step(s, c, 1);
  CHECK(o.point.engine_efficiency == doctest::Approx(eff00).epsilon(1e-12));
  CHECK(o.point.fuel_W == doctest::Approx(p_f).epsilon(1e-12));

  const run_result r = simulate(pt, c);
  CHECK(r.fuel_J == doctest::Approx(9.0 * p_f).epsilon(1e-12));
  CHECK(hevsim_test::part_counter(r, "engine.on").steps == 9);
}

// ---------------------------------------------------------------------------
// Shift hunting (thesis-model.md §9 item 12)
// ---------------------------------------------------------------------------

TEST_CASE("conventional: on the FTP the default variant never reverses a shift within 3 s") {
  const run_result r = simulate(default_passat(), ftp_with_soak());
  CHECK(hevsim_test::part_counter(r, "gearbox.shifts").steps > 0);
  CHECK(hevsim_test::part_counter(r, "gearbox.shift_reversals").steps == 0);
}

TEST_CASE("conventional: on the FTP the thesis variant hunts between gears") {
  // §9 item 12: with up at < 0.7 and down at > 0.8 of the torque axis, about
  // half of all shifts reverse within a few seconds.
  const run_result r = simulate(thesis_passat(), ftp_with_soak());
  CHECK(hevsim_test::part_counter(r, "gearbox.shift_reversals").steps > 50);
}

// ---------------------------------------------------------------------------
// Recorder
// ---------------------------------------------------------------------------

TEST_CASE("conventional: the trace recorder keeps every step and its fuel adds up to the run's") {
  trace_recorder rec;
  const drive_cycle c = data_cycle("hwfet");
  const run_result r = simulate(default_passat(), c, rec);
  REQUIRE(rec.rows == c.size());
  CHECK(rec.at(0, "time_s") == 0.0);
  CHECK(rec.at(100, "time_s") == 100.0);  // dt = 1 s
  CHECK(rec.at(100, "speed_mps") == c.speed_mps[100]);
  CHECK(std::isnan(rec.at(0, "no_such_column")));
  double fuel = 0.0;
  for (std::size_t k = 0; k < rec.rows; ++k) fuel += rec.at(k, "source_fuel_W") * c.dt_s;
  CHECK(fuel == doctest::Approx(r.fuel_J).epsilon(1e-12));  // Σ P_f·dt is the ledger's fuel
}
