// Unit tests for powertrains/series.hpp with the 1997 WVU FutureCar, composed
// the way examples/vehicles/wvu_futurecar_1997.hpp composes it (thesis-model.md
// §5.2): 1800 kg, Cd 0.30, A 2.05 m², μ 0.005; Saturn 1.9 L map scaled to
// 1.6 L, idle 800 rpm; UQM SR218N motor behind 1.65; thesis 5-speed manual
// with final drive 3.9 (map top torque 225 N·m); thesis shift with the code's
// manual thresholds; 324 V / 13 Ah / 0.52 Ω pack; 500 W accessories.
// Variants: thesis (printed SER rules), default (physical rules), default
// with the 27-module Hawker pack, and EV runs (engine never on, start full).
#include <doctest/doctest.h>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/electric.hpp>
#include <hevsim/powertrains/series.hpp>
#include <hevsim/thesis/electric.hpp>
#include <hevsim/thesis/series.hpp>

#include "support/vehicles.hpp"

#include <boost/hana/at.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace hevsim;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

template <class Engine, class B, class Shift, class Controller, class Rules>
using futurecar = series<Engine, B, manual_gearbox_5, Shift, Controller, Rules>;

// As the example composes them: the thesis variant with the thesis shift rules, the default
// variants with the least-electrical-power gear choice behind the 1.65 motor ratio, and the EV
// runs as battery_electric (the series powertrain with no engine and engine_never_on).
using thesis_car = futurecar<map_engine<nearest_cell>, thesis_battery, thesis_shift, thermostat, thesis_series_rules>;
// The default variants are compositions of parts (series_hybrid, electric_vehicle).
using default_car = series_hybrid<map_engine<linear_interp>, thesis_battery, manual_gearbox_5, least_power_gear>;
using hawker_car = series_hybrid<map_engine<linear_interp>, rint_battery, manual_gearbox_5, least_power_gear>;
using thesis_ev = battery_electric<thesis_battery, manual_gearbox_5, thesis_shift, thesis_series_rules>;
using default_ev = electric_vehicle<thesis_battery, manual_gearbox_5, least_power_gear>;

static_assert(Powertrain<thesis_car>);
static_assert(Powertrain<default_car>);
static_assert(Powertrain<hawker_car>);
static_assert(Powertrain<thesis_ev>);
static_assert(Powertrain<default_ev>);

vehicle_body futurecar_body() {
  vehicle_body b;
  b.mass_kg = 1800.0;
  b.drag_coefficient = 0.30;
  b.frontal_area_m2 = 2.05;
  b.rolling_coefficient = 0.005;
  b.wheel_radius_m = 0.33;  // 0.66 m tyre diameter
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

/// Everything the variants share, loaded once.
struct parts {
  engine_map_data engine = scale_displacement(io::load_engine_map(data_dir + "/maps/advisor_fc_si95_saturn_1p9_dohc.json"), 1.6);
  map_motor motor{io::load_motor_map(data_dir + "/maps/advisor_mc_pm32ev_uqm_sr218n.json")};
  thesis_battery pack{thesis_battery::params{324.0, 13.0, 0.52}};
  rint_battery hawker{io::load_battery_module(data_dir + "/batteries/advisor_ess_pb12_hawker_genesis_12ah.json"),
                      rint_battery::params{27, 1, 22.0}};
  double idle = 800.0 * units::rpm;
  manual_gearbox_5 gearbox = thesis_manual_gearbox(3.9);  // top torque 225 N·m in (200, 250)
  least_power_gear gears{1.65};  // machine ratio = motor_ratio
  thesis_shift shift = [] {
    thesis_shift s;
    s.torque_ref_Nm = 225.0;  // motor map's top torque-axis value
    s.overspeed_rpm = 6000.0;
    s.k_high = 0.8;
    s.k_low = 0.7;
    return s;
  }();
};

const parts& shared() {
  static const parts p;
  return p;
}

series_common ev_common() {
  series_common c;
  c.initial_soc = 1.0;  // EV runs start full
  return c;
}

thesis_car make_thesis() {
  const parts& p = shared();
  return {{"wvu_futurecar_1997", futurecar_body(), 500.0, {}, p.shift, {}, {}, {}},
          map_engine<nearest_cell>(p.engine, {p.idle}), p.motor, p.pack, p.gearbox};
}
default_car make_default() {
  const parts& p = shared();
  return make_series_hybrid(series_hybrid_params<least_power_gear>{"wvu_futurecar_1997", futurecar_body(), 500.0, {}, p.gears, {}, {}},
                            map_engine<linear_interp>(p.engine, {p.idle}), p.motor, p.pack, p.gearbox);
}
hawker_car make_hawker() {
  const parts& p = shared();
  return make_series_hybrid(series_hybrid_params<least_power_gear>{"wvu_futurecar_1997", futurecar_body(), 500.0, {}, p.gears, {}, {}},
                            map_engine<linear_interp>(p.engine, {p.idle}), p.motor, p.hawker, p.gearbox);
}
thesis_ev make_thesis_ev() {
  const parts& p = shared();
  return {{"wvu_futurecar_1997", futurecar_body(), 500.0, ev_common(), p.shift, {}, {}, {}}, no_engine{}, p.motor,
          p.pack, p.gearbox};
}
default_ev make_default_ev() {
  const parts& p = shared();
  const series_common c = ev_common();
  return make_electric_vehicle(electric_vehicle_params<least_power_gear>{"wvu_futurecar_1997", futurecar_body(), 500.0, c.motor_ratio, c.regen_limit_W,
                                c.initial_soc, p.gears},
                               p.motor, p.pack, p.gearbox);
}

drive_cycle ftp_with_soak() { return hevsim_test::ftp75_with_soak(); }

const std::vector<drive_cycle>& thesis_cycles() {
  static const std::vector<drive_cycle> c{ftp_with_soak(), io::load_cycle(data_dir + "/cycles/hwfet.csv"),
                                          io::load_cycle(data_dir + "/cycles/us06.csv")};
  return c;
}

/// Watches every step: SoC range, NaN in the battery signals, and the worst
/// per-step balance sources − sinks − Δstored relative to the step's scale.
struct watch_recorder {
  double soc_min = std::numeric_limits<double>::infinity();
  double soc_max = -std::numeric_limits<double>::infinity();
  std::size_t non_finite = 0;
  double worst_step_residual = 0.0;
  void begin(const drive_cycle&) noexcept {}
  template <class Out>
  void record(const drive_cycle&, std::size_t, const Out& out) noexcept {
    double soc = 0.0;
    if constexpr (requires { out.point.soc; }) soc = out.point.soc;  // the thesis's series_output
    else soc = out.point.battery.soc;                               // a composition: the bus's signals
    soc_min = std::min(soc_min, soc);
    soc_max = std::max(soc_max, soc);
    hevsim::detail::for_each_signal(out.point, [&](const char*, const char*, double v) {
      if (!std::isfinite(v)) ++non_finite;
    });
    worst_step_residual = std::max(worst_step_residual, out.flows.relative_residual());
  }
  void finish(const run_result&) noexcept {}
};

/// The checks every run must pass.
template <class PT>
run_result check_run(const PT& pt, const drive_cycle& c, const char* label) {
  watch_recorder w;
  const run_result r = simulate(pt, c, w);
  CAPTURE(label);
  CAPTURE(c.name);
  // Energy conservation over the run: sources − sinks − Δstored ≈ 0.
  CHECK(r.ledger.relative_residual() < 1e-9);
  CHECK(w.worst_step_residual < 1e-9);
  // The battery never returns NaN, and the SoC stays in [0, 1].
  CHECK(w.non_finite == 0);
  CHECK(std::isfinite(r.final_soc));
  CHECK(w.soc_min >= 0.0);
  CHECK(w.soc_max <= 1.0);
  CHECK(r.final_soc >= 0.0);
  CHECK(r.final_soc <= 1.0);
  // Distance is Σ V·dt of the samples.
  CHECK(r.distance_m == rel(c.distance_sum_m(), 1e-12));
  return r;
}

}  // namespace

TEST_CASE("series: every run of the thesis variant closes its energy balance and keeps SoC in range") {
  const thesis_car car = make_thesis();
  for (const auto& c : thesis_cycles()) {
    const run_result r = check_run(car, c, "thesis");
    CHECK(r.initial_soc == 0.80);
    CHECK(r.variant == "thesis");
  }
}

TEST_CASE("series: every run of the default variant closes its energy balance and keeps SoC in range") {
  const default_car car = make_default();
  for (const auto& c : thesis_cycles()) {
    const run_result r = check_run(car, c, "default");
    CHECK(r.initial_soc == 0.80);
    CHECK(r.variant == "default");
  }
}

TEST_CASE("series: every run of the default variant with the Hawker pack closes its energy balance") {
  const hawker_car car = make_hawker();
  for (const auto& c : thesis_cycles()) (void)check_run(car, c, "default Hawker");
}

TEST_CASE("series: EV runs of both rule sets burn no fuel and end with a lower SoC") {
  const thesis_ev t = make_thesis_ev();
  const default_ev d = make_default_ev();
  for (const auto& c : thesis_cycles()) {
    for (const run_result& r : {check_run(t, c, "thesis EV"), check_run(d, c, "default EV")}) {
      CAPTURE(r.variant);
      CAPTURE(r.cycle);
      CHECK(r.fuel_J == 0.0);
      CHECK(r.ledger.sources.fuel == 0.0);
      CHECK(r.fuel_converter_J == 0.0);
      // The thesis's series layout keeps its engine's book (never on), the default EV has no engine.
      const named_counter* on = r.parts.counter("engine.on");
      CHECK((on == nullptr || on->counter.steps == 0));
      CHECK(r.initial_soc == 1.0);
      CHECK(r.final_soc < r.initial_soc);
      // With no fuel, the battery is the net source: it ends with less chemical energy.
      CHECK(r.ledger.stored.battery < 0.0);
      CHECK(r.battery_Wh_per_mi() > 0.0);
    }
  }
}

TEST_CASE("series: the thesis EV on US06 hits the battery power limit and books the shortfall as unserved") {
  const thesis_ev t = make_thesis_ev();
  const drive_cycle& us06 = thesis_cycles()[2];
  REQUIRE(us06.name == "us06");
  const run_result r = check_run(t, us06, "thesis EV");
  // US06 asks for well over 50 kW at the wheels in its hardest accelerations; the pack gives at most
  // Vc²/4R ≈ 324²…353²/2.08 ≈ 50–60 kW, so some steps must be limited.
  CHECK(r.counters.battery_power_limit.steps > 0);
  CHECK(r.counters.battery_power_limit.energy_J > 0.0);
  // What the pack could not deliver is energy the powertrain did not have.
  CHECK(r.ledger.sources.unserved > 0.0);
  CHECK(r.counters.trace_missed.steps > 0);
}

TEST_CASE("series: a steady 45 mph step of the default EV draws motor electrical power plus 500 W from the pack") {
  const default_ev car = make_default_ev();
  const drive_cycle c = steady_speed(45.0 * units::mph, 500.0, 1.0, "steady_45mph");
  default_ev::state_type s = car.initial_state(c);
  const std::size_t k_test = 250;
  for (std::size_t k = 0; k < k_test; ++k) (void)car.step(s, c, k);
  const double soc_before = s.battery.soc;
  const default_ev::output_type out = car.step(s, c, k_test);
  const auto& p = out.point;
  const auto& motor = car.drive().machine;

  // Road load at constant speed (five-point acceleration of a flat trace is 0):
  // aero = ½·1.2·0.30·2.05·V³, rolling = 0.005·1800·9.81·V.
  const double v = 45.0 * 0.44704;  // 20.1168 m/s
  const double aero = 0.5 * 1.2 * 0.30 * 2.05 * v * v * v;
  const double rolling = 0.005 * 1800.0 * 9.81 * v;
  CHECK(p.wheels.accel_mps2 == doctest::Approx(0.0).epsilon(1e-12));  // (v − 8v + 8v − v)/12: 0 up to rounding
  CHECK(out.flows.sinks.aero == rel(aero));
  CHECK(out.flows.sinks.rolling == rel(rolling));
  CHECK(p.wheels.wheel_W == rel(aero + rolling));  // ≈ 3.00 kW + 1.78 kW
  CHECK(std::abs(out.flows.stored.kinetic) < 1e-6);  // m·a·V with a ≈ 1e-15 from rounding

  // Driveline back to the motor in the gear chosen: fd_in = P/0.95, gb_in = fd_in/η_g,
  // ω_m = (V/0.33)·3.9·ratio_g·1.65, T_m = gb_in/ω_m.
  const auto g = static_cast<std::size_t>(boost::hana::at_c<0>(p.chain).gear);
  REQUIRE(g >= 1);
  REQUIRE(g <= 5);
  const double ratios[5] = {3.083, 1.833, 1.217, 0.888, 0.741};
  const double etas[5] = {0.96, 0.96, 0.96, 0.98, 0.955};
  const double p_w = aero + rolling;
  const double fd_in = p_w / 0.95, gb_in = fd_in / etas[g - 1];
  const double w_m = v / 0.33 * 3.9 * ratios[g - 1] * 1.65;
  const double t_m = gb_in / w_m;
  CHECK(p.drive.speed_rad_s == rel(w_m));
  CHECK(p.drive.torque_Nm == rel(t_m));
  CHECK(out.flows.sinks.final_drive == rel(fd_in - p_w));
  CHECK(out.flows.sinks.gearbox == rel(gb_in - fd_in));
  const motor_point mp = motor.run(w_m, t_m);
  CHECK(p.drive.electrical_W == rel(mp.electrical_W));
  CHECK(out.machine_electrical_W == rel(mp.electrical_W));
  CHECK(out.flows.sinks.machine_loss == rel(mp.electrical_W - gb_in));

  // The chosen gear is within the 3 % hysteresis of the best feasible gear.
  for (std::size_t h = 1; h <= 5; ++h) {
    const double wh = v / 0.33 * 3.9 * ratios[h - 1] * 1.65;
    const double th = p_w / 0.95 / etas[h - 1] / wh;
    if (wh > motor.max_speed() || th > motor.max_torque(wh)) continue;
    CAPTURE(h);
    CHECK(motor.run(wh, th).electrical_W >= 0.97 * mp.electrical_W);
  }

  // Bus: no source on it, demand = motor electrical + 500 W of accessories.
  CHECK(out.flows.sources.fuel == 0.0);
  CHECK(out.fuel_converter_W == 0.0);
  const double demand = mp.electrical_W + 500.0;
  CHECK(p.battery.terminal_W == rel(demand));
  CHECK(out.flows.sinks.accessories == 500.0);
  // Battery by the Rint quadratic at the previous SoC: Vc = (0.91 + 0.18·SoC)·324, R = 0.52.
  const double voc = (0.91 + 0.18 * soc_before) * 324.0;
  const double i = (voc - std::sqrt(voc * voc - 4.0 * 0.52 * demand)) / (2.0 * 0.52);
  CHECK(p.battery.current_A == rel(i));
  CHECK(p.battery.voltage_V == rel(voc - 0.52 * i));
  CHECK(out.flows.sinks.battery_loss == rel(i * i * 0.52));
  CHECK(out.flows.stored.battery == rel(-i * voc));
  CHECK(s.battery.soc == rel(soc_before - i / 3600.0 / 13.0));
  CHECK(p.battery.soc == rel(s.battery.soc));
  CHECK_FALSE(out.events.battery_power_limited);
  CHECK(out.events.unserved_W == 0.0);
  // The step closes its own balance: −Δstored(battery) = wheel + driveline + motor + accessories + battery loss.
  CHECK(-out.flows.stored.battery ==
        rel(aero + rolling + (fd_in - p_w) + (gb_in - fd_in) + (mp.electrical_W - gb_in) + 500.0 + i * i * 0.52));
}

TEST_CASE("series: the thesis rules skip the first sample and turn accessories off in the hard-coded soak window") {
  const thesis_ev car = make_thesis_ev();
  const drive_cycle& ftp = thesis_cycles()[0];
  series_state s = car.initial_state(ftp);
  const series_output first = car.step(s, ftp, 0);
  CHECK(first.flows.total_sinks() == 0.0);  // the printed loop starts at i = 2
  CHECK(s.battery.soc == 1.0);
  // 1-based steps 1357..1990 (0-based 1356..1989) have 0 W of accessories, others 500 W.
  for (std::size_t k = 1; k < 1360; ++k) {
    const series_output o = car.step(s, ftp, k);
    if (k == 1355) CHECK(o.flows.sinks.accessories == 500.0);
    if (k == 1356) CHECK(o.flows.sinks.accessories == 0.0);
  }
}

TEST_CASE("series: the default rules switch the accessories off exactly where the FTP key-on file says the key is off") {
  // Key-on signal read from the CSV directly: time_s,key_on per line (t = 0 and 1373–1972 s are off).
  std::ifstream f(data_dir + "/cycles/ftp75_key_on.csv");
  REQUIRE(f.good());
  std::string line;
  std::getline(f, line);  // header
  std::vector<int> key;
  while (std::getline(f, line))
    if (!line.empty()) key.push_back(std::stoi(line.substr(line.find(',') + 1)));
  const default_ev car = make_default_ev();
  const drive_cycle& ftp = thesis_cycles()[0];
  REQUIRE(key.size() == ftp.size());
  default_ev::state_type s = car.initial_state(ftp);
  std::size_t off = 0, mismatches = 0;
  for (std::size_t k = 0; k < ftp.size(); ++k) {
    const auto o = car.step(s, ftp, k);
    const double expected = key[k] != 0 ? 500.0 : 0.0;
    if (o.flows.sinks.accessories != expected) ++mismatches;
    if (key[k] == 0) ++off;
  }
  CHECK(mismatches == 0);
  CHECK(off == 1 + (1972 - 1373 + 1));  // t = 0 plus the 600 s soak
}
