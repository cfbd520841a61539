// Unit tests for powertrains/power_split.hpp with the 1997 Toyota Prius,
// composed the way examples/vehicles/toyota_prius_1997.hpp composes both cars:
//
// thesis car (thesis-model.md §5.4): 1200 kg, Cd 0.30, A 1.9 m², μ 0.0055,
// 0.33 m wheels; Saturn 1.9 L map scaled to 1.5 L (nearest cell, idle
// 800 rpm); UQM SR218N map with its torque axis ÷ 3 as MG2; alternator
// 0.90 × coupling 0.98 as MG1; planetary Ns 50 / Nr 100; final drive 2.15,
// differential 0.95; thesis pack 324 V, 13 Ah, 0.28 Ω; SoC 0.70; 500 W of
// accessories; thesis PARSER rules.
//
// measured car: ADVISOR's Prius parts — 1.5 L engine (idle 1200 rpm, top
// 4000 rpm), MG1 (efficiency table) and MG2 maps, 40 NiMH modules, planetary
// 30/78, final drive 3.93 (no loss), 0.287 m wheels, 1368 kg, Cd 0.30,
// A 1.746 m², Crr 0.009, 700 W accessories, MG1 ±5500 rpm, best-efficiency
// line controller; default (physical) rules.
//
// Expected numbers come from the spec's laws (Willis, the steady torque split,
// the thesis's control laws and the bus balance) or from counting the trace;
// the derivation is next to each assertion.
#include <doctest/doctest.h>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/thesis/power_split.hpp>

#include "support/test_support.hpp"
#include "support/vehicles.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

using namespace hevsim;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

using thesis_car = power_split<map_engine<nearest_cell>, fixed_efficiency_generator, thesis_battery, rules_own_control,
                               thesis_power_split_rules>;
// The default (measured) car is a composition of parts (power_split_hybrid).
using measured_car = power_split_hybrid<map_engine<linear_interp>, map_motor, rint_battery>;

static_assert(Powertrain<thesis_car>);
static_assert(Powertrain<measured_car>);

vehicle_body thesis_body() {
  vehicle_body b;
  b.mass_kg = 1200.0;
  b.drag_coefficient = 0.30;
  b.frontal_area_m2 = 1.9;
  b.rolling_coefficient = 0.0055;
  b.wheel_radius_m = 0.33;  // 0.66 m tyre diameter
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

thesis_car make_thesis() {
  const auto engine_data =
      scale_displacement(io::load_engine_map(data_dir + "/maps/advisor_fc_si95_saturn_1p9_dohc.json"), 1.5);
  const map_motor mg2(
      scale_torque(io::load_motor_map(data_dir + "/maps/advisor_mc_pm32ev_uqm_sr218n.json"), 1.0 / 3.0));
  const fixed_efficiency_generator alternator{0.90, 0.98, 1.0};
  power_split_common common;
  common.planetary = {50, 100, 1.0};
  common.final_drive_ratio = 2.15;
  common.initial_soc = 0.70;
  common.engine_max_speed_rad_s = engine_data.speed_rad_s.maxCoeff();
  return thesis_car({"toyota_prius_1997", thesis_body(), 500.0, common, {}, {}, {}},
                    map_engine<nearest_cell>(engine_data, {800.0 * units::rpm}), alternator, mg2,
                    thesis_battery({324.0, 13.0, 0.28}));
}

measured_car make_measured(double mesh_efficiency = 1.0) {
  const engine_map_data engine_data = io::load_engine_map(data_dir + "/maps/advisor_fc_prius_jpn_1p5.json");
  const map_engine<linear_interp> engine(engine_data, {*engine_data.idle_speed_rad_s});
  motor_map_data mg1_data = io::load_motor_map(data_dir + "/maps/advisor_gc_prius_jpn_mg1.json");
  mg1_data.electrical_input_W.reset();  // as the example: use the efficiency table
  const map_motor mg1(mg1_data);
  const map_motor mg2(io::load_motor_map(data_dir + "/maps/advisor_mc_prius_jpn_mg2.json"));
  const rint_battery pack(io::load_battery_module(data_dir + "/batteries/advisor_ess_nimh6_prius_insight.json"),
                          {40, 1, 25.0});
  vehicle_body body;
  body.mass_kg = 1368;
  body.drag_coefficient = 0.30;
  body.frontal_area_m2 = 1.746;
  body.rolling_coefficient = 0.009;
  body.wheel_radius_m = 0.287;
  power_split_common common;
  common.planetary = {30, 78, mesh_efficiency};
  common.final_drive_ratio = 3.93;
  common.final_drive_efficiency = 1.0;
  common.initial_soc = 0.6;
  common.engine_max_speed_rad_s = 4000.0 * units::rpm;
  common.mg1_max_speed_rad_s = 5500.0 * units::rpm;
  best_line_split control;
  control.line = best_efficiency_line(engine);
  return make_power_split_hybrid(
      power_split_hybrid_params<>{"toyota_prius_1997_measured", body, 700.0, common, control, {}}, engine, mg1, mg2,
      pack);
}

const thesis_car& the_thesis_car() {
  static const thesis_car car = make_thesis();
  return car;
}
const measured_car& the_measured_car() {
  static const measured_car car = make_measured();
  return car;
}

drive_cycle ftp_with_soak() { return hevsim_test::ftp75_with_soak(); }

drive_cycle steady_45() { return steady_speed(45.0 * units::mph, 500.0, 1.0, "steady_45mph"); }

/// FTP with soak, HWFET, US06, Japan 10-15 and a steady 45 mph.
const std::vector<drive_cycle>& cycles() {
  static const std::vector<drive_cycle> c{ftp_with_soak(), io::load_cycle(data_dir + "/cycles/hwfet.csv"),
                                          io::load_cycle(data_dir + "/cycles/us06.csv"),
                                          io::load_cycle(data_dir + "/cycles/jp1015.csv"), steady_45()};
  return c;
}

struct traced_run {
  run_result result;
  trace_recorder trace;
  const drive_cycle* cycle = nullptr;
};

template <class PT>
std::vector<traced_run> run_all(const PT& car) {
  std::vector<traced_run> out;
  for (const drive_cycle& c : cycles()) {
    traced_run t;
    t.result = simulate(car, c, t.trace);
    t.cycle = &c;
    out.push_back(std::move(t));
  }
  return out;
}

const std::vector<traced_run>& thesis_runs() {
  static const std::vector<traced_run> r = run_all(the_thesis_car());
  return r;
}
const std::vector<traced_run>& measured_runs() {
  static const std::vector<traced_run> r = run_all(the_measured_car());
  return r;
}

/// Column accessor for one run's trace.
/// A trace's value by the thesis variant's signal name; a composition's
/// trace names its signals by part ("split.engine_rad_s").
struct rows {
  const trace_recorder& t;
  double operator()(std::size_t r, const std::string& name) const {
    if (std::isnan(t.at(0, "split.mode"))) return t.at(r, name);  // not a composition
    if (name == "wheel_W") return t.at(r, "wheels.wheel_W");
    if (name == "soc") return t.at(r, "battery.soc");
    if (name == "speed_mps" || name == "time_s" || name.rfind("sink_", 0) == 0) return t.at(r, name);
    return t.at(r, "split." + name);
  }
};

}  // namespace

// ---------------------------------------------------------------- thesis rules

TEST_CASE("power_split with the thesis rules closes its energy balance and its planetary power check on every cycle") {
  for (const traced_run& run : thesis_runs()) {
    const run_result& r = run.result;
    const rows at{run.trace};
    CAPTURE(r.cycle);
    CHECK(r.variant == "thesis");
    CHECK(r.initial_soc == 0.70);
    REQUIRE(run.trace.rows == run.cycle->size());
    // Energy conservation over the run: sources − sinks − Δstored = 0.
    CHECK(r.ledger.relative_residual() < 1e-9);
    std::size_t bad_check = 0, bad_willis = 0, bad_split = 0, bad_balance = 0, soc_out = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      const double pe = at(k, "engine_W");
      const double scale = 1e-6 * (1.0 + std::abs(pe));
      // The step's own check Ps + Pc + Pr + loss.
      if (!(std::abs(at(k, "planetary_check_W")) < scale)) ++bad_check;
      // Independently from the trace columns, Ns 50, Nr 100:
      // Willis 50·ωs + 100·ωr = 150·ωc ...
      const double ws = at(k, "mg1_rad_s"), wr = at(k, "mg2_rad_s"), wc = at(k, "engine_rad_s");
      if (!(std::abs(50.0 * ws + 100.0 * wr - 150.0 * wc) < 1e-9 * (1.0 + 150.0 * std::abs(wc) + 100.0 * wr)))
        ++bad_willis;
      // ... the sun reacts Ts = −Tc·50/150 ...
      const double tc = at(k, "engine_Nm"), ts = at(k, "mg1_Nm");
      if (!(std::abs(ts + tc / 3.0) < 1e-9 * (1.0 + std::abs(tc)))) ++bad_split;
      // ... and with Tr = −Tc·100/150 the shaft powers add up to 0.
      const double tr = -tc * 100.0 / 150.0;
      if (!(std::abs(ts * ws + tc * wc + tr * wr) < scale)) ++bad_balance;
      const double soc = at(k, "soc");
      if (!(soc >= 0.0 && soc <= 1.0)) ++soc_out;
    }
    CHECK(bad_check == 0);
    CHECK(bad_willis == 0);
    CHECK(bad_split == 0);
    CHECK(bad_balance == 0);
    CHECK(soc_out == 0);
  }
}

TEST_CASE("power_split with the thesis rules keeps the engine off below 5 m/s") {
  std::size_t slow_steps = 0;
  for (const traced_run& run : thesis_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t on_when_slow = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      if (!(at(k, "speed_mps") < 5.0)) continue;
      ++slow_steps;
      // §5.4 item 3: V < 5 m/s → engine speed, torque and power 0, so no fuel and ZEV mode.
      if (at(k, "engine_W") != 0.0 || at(k, "fuel_W") != 0.0 || at(k, "engine_Nm") != 0.0 ||
          at(k, "engine_rad_s") != 0.0 || at(k, "mode") != 0.0)
        ++on_when_slow;
    }
    CHECK(on_when_slow == 0);
  }
  // The FTP, US06 and Japan 10-15 start and stop, so the rule was exercised.
  CHECK(slow_steps > 100);
}

TEST_CASE("power_split with the thesis rules at a steady 45 mph step follows the printed PARSER laws by hand") {
  const traced_run& run = thesis_runs().back();
  REQUIRE(run.result.cycle == "steady_45mph");
  const rows at{run.trace};
  const std::size_t k = 250;  // 1-based i = 251 > 7: the 7-step mean applies
  REQUIRE(run.trace.rows > k);

  // Road load at constant speed (the five-point acceleration of a flat trace is 0):
  // aero ½·1.2·0.30·1.9·V³ = 2784.2 W, rolling 0.0055·1200·9.81·V = 1302.5 W.
  const double v = 45.0 * 0.44704;  // 20.1168 m/s
  const double aero = 0.5 * 1.2 * 0.30 * 1.9 * v * v * v;
  const double rolling = 0.0055 * 1200.0 * 9.81 * v;
  const double p_t = aero + rolling;
  CHECK(at(k, "accel_mps2") == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(at(k, "wheel_W") == rel(p_t));
  CHECK(at(k, "sink_aero_W") == rel(aero));
  CHECK(at(k, "sink_rolling_W") == rel(rolling));
  // Every one of the last 7 samples had the same demand, so P̄ = Pt.
  const double p_bar = p_t;

  // CRG(i) = (0.7 − SoC(i−1))·50 000 W, SoC(i−1) from the previous row.
  const double soc_prev = at(k - 1, "soc");
  const double crg = (0.7 - soc_prev) * 50000.0;
  // Engine speed law: rpm_e = 800 + (CRG + 0.7·P̄)/15 (≈ 990 rpm, above the 750 rpm floor), π = 3.14159.
  const double rpm_e = 800.0 + (crg + 0.7 * p_bar) / 15.0;
  REQUIRE(rpm_e > 750.0);
  const double w_e = rpm_e * 2.0 * 3.14159 / 60.0;
  CHECK(at(k, "engine_rad_s") == rel(w_e, 1e-12));
  // Engine power: P̄ ≤ 40 kW so P = 0.7·P̄ + CRG (≈ 2.86 kW, > CRG and > 0: no sub-case applies).
  REQUIRE(p_bar <= 40000.0);
  const double p_eng = 0.7 * p_bar + crg;
  REQUIRE(p_eng > 0.0);
  REQUIRE(p_eng >= crg);
  CHECK(at(k, "engine_W") == rel(p_eng));
  const double t_c = p_eng / w_e;
  CHECK(at(k, "engine_Nm") == rel(t_c));
  CHECK(at(k, "fuel_W") > p_eng);  // some efficiency below 1 (× 1.05, at least 0.005)

  // Ring = MG2 speed ωr = 2.15·ωt with ωt = 2V/0.66 = V/0.33.
  const double w_r = 2.15 * v / 0.33;
  CHECK(at(k, "mg2_rad_s") == rel(w_r));
  // Sun from Willis with Ns 50, Nr 100: ωs = (150·ωe − 100·ωr)/50.
  const double w_s = (150.0 * w_e - 100.0 * w_r) / 50.0;
  CHECK(at(k, "mg1_rad_s") == rel(w_s));
  // Torque split: Ts = −Tc·50/150, Tr = −Tc·100/150.
  const double t_s = -t_c * 50.0 / 150.0, t_r = -t_c * 100.0 / 150.0;
  CHECK(at(k, "mg1_Nm") == rel(t_s));
  // MG2 takes the ring demand through the differential: Tm = Pt/(ωr·0.95) + Tr.
  const double t_m = p_t / (w_r * 0.95) + t_r;
  CHECK(at(k, "mg2_Nm") == rel(t_m));
  // Pm = Tm·ωr ≈ 1.9 kW (no regen limit at stake); motoring, so Pe = Pm/η with η clipped to [0.78, 0.95].
  const double p_m = t_m * w_r;
  REQUIRE(p_m > 0.0);
  CHECK(at(k, "brakes_W") == 0.0);
  CHECK(at(k, "mg2_elec_W") >= p_m / 0.95 * (1.0 - 1e-12));
  CHECK(at(k, "mg2_elec_W") <= p_m / 0.78 * (1.0 + 1e-12));
  // Generator: P_gen = Ts·ωs·0.90·0.98 (negative: generating, ωs > 0).
  REQUIRE(w_s > 0.0);
  CHECK(at(k, "mg1_elec_W") == rel(t_s * w_s * 0.90 * 0.98));
  CHECK(at(k, "sink_generator_loss_W") == rel(t_s * w_s * (0.90 * 0.98 - 1.0)));
  CHECK(at(k, "sink_final_drive_W") == rel(p_t / 0.95 - p_t));

  // Bus: P_batt = Pe + P_gen + 500 W of accessories (no soak on this cycle).
  const double p_batt = at(k, "mg2_elec_W") + at(k, "mg1_elec_W") + 500.0;
  CHECK(at(k, "battery_W") == rel(p_batt));
  CHECK(at(k, "sink_accessories_W") == 500.0);
  // Battery (§4.6) at the previous SoC: Vc = (0.91 + 0.18·SoC)·324, R = 0.28 Ω discharging and
  // 2·0.28 charging (SoC below 0.8); I = (Vc − √(Vc² − 4RP))/(2R); SoC −= I/(3600·13).
  const double voc = (0.91 + 0.18 * soc_prev) * 324.0;
  const double r_ohm = p_batt >= 0.0 ? 0.28 : 0.56;
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r_ohm * p_batt)) / (2.0 * r_ohm);
  CHECK(at(k, "battery_A") == rel(i));
  CHECK(at(k, "soc") == rel(soc_prev - i / 3600.0 / 13.0, 1e-12));
  // Mode (§5.4 item 9): engine on, so battery assist if P_batt > 0 else load levelling.
  CHECK(at(k, "mode") == (p_batt > 0.0 ? 1.0 : 2.0));
}

TEST_CASE("power_split with the thesis rules counts the energy its two kept defects create on the FTP") {
  const traced_run& run = thesis_runs().front();
  REQUIRE(run.result.cycle == "ftp75");
  const rows at{run.trace};
  const double dt = run.cycle->dt_s;
  double created_J = 0.0, fd_created_J = 0.0, gen_created_J = 0.0;
  std::size_t created_steps = 0, bad_fd = 0, bad_gen = 0;
  for (std::size_t k = 1; k < run.trace.rows; ++k) {
    const double fd = at(k, "sink_final_drive_W"), gl = at(k, "sink_generator_loss_W");
    // The differential divides the demand in both directions: sink = Pt/0.95 − Pt, negative when Pt < 0.
    const double pt = at(k, "wheel_W");
    if (!(std::abs(fd - (pt / 0.95 - pt)) < 1e-9 * (1.0 + std::abs(pt)))) ++bad_fd;
    // The generator multiplies by 0.90·0.98 in both directions: sink = Ps·(0.882 − 1), negative when MG1 motors.
    const double ps = at(k, "mg1_Nm") * at(k, "mg1_rad_s");
    if (!(std::abs(gl - ps * (0.90 * 0.98 - 1.0)) < 1e-9 * (1.0 + std::abs(ps)))) ++bad_gen;
    const double created = std::max(0.0, -fd) + std::max(0.0, -gl);
    fd_created_J += std::max(0.0, -fd) * dt;
    gen_created_J += std::max(0.0, -gl) * dt;
    created_J += created * dt;
    if (created > 0.0) ++created_steps;
  }
  CHECK(bad_fd == 0);
  CHECK(bad_gen == 0);
  const limit_counter& c = run.result.counters.energy_created;
  // The FTP brakes often, so Pt < 0 on many steps and the 0.95 divisor creates energy.
  CHECK(fd_created_J > 0.0);
  CHECK(c.steps > 0);
  CHECK(c.steps == created_steps);
  CHECK(c.seconds == rel(static_cast<double>(created_steps) * dt, 1e-12));
  // As energy: Σ over steps of the negative parts of the final-drive and generator-loss sinks, × dt.
  CHECK(c.energy_J == rel(created_J));
  CHECK(c.energy_J == rel(fd_created_J + gen_created_J));
  // Booked as negative losses, the created energy keeps the ledger closed.
  CHECK(run.result.ledger.relative_residual() < 1e-9);
}

// ---------------------------------------------------------------- default (measured) rules

TEST_CASE("power_split with the default rules on the measured Prius closes its energy balance on every cycle") {
  for (const traced_run& run : measured_runs()) {
    const run_result& r = run.result;
    CAPTURE(r.cycle);
    CHECK(r.variant == "default");
    CHECK(r.initial_soc == 0.6);
    REQUIRE(run.trace.rows == run.cycle->size());
    CHECK(r.ledger.relative_residual() < 1e-9);
    // The planetary's own check and Willis for 30/78 on the trace.
    const rows at{run.trace};
    std::size_t bad_check = 0, bad_willis = 0, bad_balance = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      const double scale = 1e-6 * (1.0 + std::abs(at(k, "engine_W")));
      if (!(std::abs(at(k, "planetary_check_W")) < scale)) ++bad_check;
      const double ws = at(k, "mg1_rad_s"), wr = at(k, "mg2_rad_s"), wc = at(k, "engine_rad_s");
      if (!(std::abs(30.0 * ws + 78.0 * wr - 108.0 * wc) < 1e-9 * (1.0 + 108.0 * wc + 78.0 * wr))) ++bad_willis;
      // Ts = −Tc·30/108 (the mg1_Nm column), Tr = −Tc·78/108: Ps + Pc + Pr = 0.
      const double tc = at(k, "engine_Nm");
      if (!(std::abs(-tc * 30.0 / 108.0 * ws + tc * wc - tc * 78.0 / 108.0 * wr) < scale)) ++bad_balance;
    }
    CHECK(bad_check == 0);
    CHECK(bad_willis == 0);
    CHECK(bad_balance == 0);
  }
}

TEST_CASE("power_split with the default rules keeps the engine between idle and 4000 rpm or counts each step outside") {
  const double idle = 1200.0 * units::rpm, top = 4000.0 * units::rpm;
  for (const traced_run& run : measured_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t on = 0, outside = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      if (at(k, "mode") == 0.0) continue;  // ZEV: engine off
      ++on;
      const double w = at(k, "engine_rad_s");
      // Idle within rounding of 1200 rpm counts as at idle, not below it.
      if (w > top * (1.0 + 1e-12) || w < idle * (1.0 - 1e-12)) ++outside;
    }
    // Mode 0 exactly when the engine is off, so the engine-on counter counts the non-ZEV rows.
    CHECK(hevsim_test::part_counter(run.result, "split.engine_on").steps == on);
    CHECK(hevsim_test::part_counter(run.result, "split.engine_speed").steps == outside);
    CHECK(hevsim_test::part_counter(run.result, "split.mode_zev").steps == run.trace.rows - on);
  }
}

TEST_CASE("power_split with the default rules keeps MG1 within 5500 rpm or counts each step beyond") {
  const double limit = 5500.0 * units::rpm;
  for (const traced_run& run : measured_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t beyond = 0, beyond_round_off = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      const double ws = std::abs(at(k, "mg1_rad_s"));
      if (ws > limit * (1.0 + 1e-9)) ++beyond;  // the counter's own tolerance for "held at the limit"
      // The controller holds the engine within [(78·ωr − 30·ωs,max)/108, (78·ωr + 30·ωs,max)/108], so MG1
      // can sit at its limit but not beyond it by more than round-off.
      if (ws > limit * (1.0 + 1e-12)) ++beyond_round_off;
    }
    CHECK(hevsim_test::part_counter(run.result, "split.mg1_speed").steps == beyond);
    CHECK(beyond_round_off == 0);
  }
}

// Regression: MG1 held exactly at its limit (1 ulp over after the carrier
// speed round trip) was once counted as an over-speed violation.
TEST_CASE("power_split with the default rules does not count MG1 held at its speed limit as a violation") {
  const double limit = 5500.0 * units::rpm;
  for (const traced_run& run : measured_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t beyond = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k)
      if (std::abs(at(k, "mg1_rad_s")) > limit * (1.0 + 1e-12)) ++beyond;
    CHECK(hevsim_test::part_counter(run.result, "split.mg1_speed").steps == beyond);
  }
}

TEST_CASE("power_split with the default rules keeps MG2 torque in its envelope and counts each step it clips") {
  const measured_car& car = the_measured_car();
  const map_motor& mg2 = car.drive().mg2;
  std::size_t total_beyond = 0;
  for (const traced_run& run : measured_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t outside = 0, demand_beyond = 0, not_at_edge = 0;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      const double wr = at(k, "mg2_rad_s"), tm = at(k, "mg2_Nm");
      if (!(wr > 1e-6)) continue;  // at rest MG2 does nothing
      const double hi = mg2.max_torque(wr), lo = mg2.min_torque(wr);
      const double tol = 1e-9 * (1.0 + std::abs(hi) + std::abs(lo));
      if (tm > hi + tol || tm < lo - tol) ++outside;
      // Torque asked of MG2: ring demand Pw/ωr (final drive lossless) less the ring torque the set
      // hands over, Tr = −Te·78/108.
      const double asked = at(k, "wheel_W") / wr - at(k, "engine_Nm") * 78.0 / 108.0;
      if (asked > hi || asked < lo) {
        ++demand_beyond;
        // Clipped to the edge it crossed.
        if (std::abs(tm - (asked > hi ? hi : lo)) > tol) ++not_at_edge;
      }
    }
    CHECK(outside == 0);
    CHECK(not_at_edge == 0);
    CHECK(hevsim_test::part_counter(run.result, "split.mg2_torque_limit").steps == demand_beyond);
    total_beyond += demand_beyond;
  }
  // US06 and HWFET ask for more than MG2 can give on some steps, so the counting was exercised.
  CHECK(total_beyond > 0);
}

TEST_CASE("power_split with the default rules runs electric at rest while the SoC is at least 0.45") {
  for (const traced_run& run : measured_runs()) {
    const rows at{run.trace};
    CAPTURE(run.result.cycle);
    std::size_t at_rest = 0, engine_on = 0;
    double soc_min = 1e9, soc_max = -1e9;
    for (std::size_t k = 0; k < run.trace.rows; ++k) {
      const double soc = at(k, "soc");
      soc_min = std::min(soc_min, soc);
      soc_max = std::max(soc_max, soc);
      // The controller decides with the SoC the step starts from: the previous row's (0.6 at k = 0).
      const double soc_before = k == 0 ? 0.6 : at(k - 1, "soc");
      if (at(k, "speed_mps") != 0.0 || soc_before < 0.45) continue;
      ++at_rest;
      if (at(k, "mode") != 0.0 || at(k, "engine_W") != 0.0 || at(k, "fuel_W") != 0.0) {
        ++engine_on;
        MESSAGE("engine on at rest: cycle " << run.result.cycle << " step " << k << " SoC " << soc_before);
      }
    }
    CHECK(engine_on == 0);
    CHECK(soc_min >= 0.0);
    CHECK(soc_max <= 1.0);
    CHECK(run.result.final_soc >= 0.0);
    CHECK(run.result.final_soc <= 1.0);
    if (run.result.cycle != "steady_45mph") CHECK(at_rest > 0);
  }
}

// A lossy set (mesh efficiency 0.97). By conservation, with the final drive lossless: the engine's crank
// power Pc and MG1's shaft power Ps go into the set, the ring hands Pr = 0.97·Tr·ωr (Tr = −Te·78/108) to the
// wheels and MG2, and the set books the difference Ps + Pc + Pr = (1 − 0.97)·|Tr·ωr| ≥ 0 as its loss
// (the gearbox sink). At HEAD 3cda373 loss_W returned −(Ps + Pc + Pr), which left each step's balance off by
// twice the mesh loss; the working tree's planetary.hpp books it with the right sign, and this case holds.
TEST_CASE("power_split with the default rules closes its energy balance with a planetary mesh efficiency of 0.97") {
  const measured_car car = make_measured(0.97);
  for (const drive_cycle& c : {cycles()[0], cycles()[1]}) {
    CAPTURE(c.name);
    trace_recorder trace;
    const run_result r = simulate(car, c, trace);
    CHECK(r.ledger.relative_residual() < 1e-9);
    // The mesh loss is a real loss: the gearbox sink is positive over the run.
    CHECK(r.ledger.sinks.gearbox > 0.0);
    const rows at{trace};
    std::size_t bad_loss = 0, bad_check = 0, engine_steps = 0;
    for (std::size_t k = 0; k < trace.rows; ++k) {
      const double te = at(k, "engine_Nm"), wr = at(k, "mg2_rad_s");
      if (te > 0.0 && wr > 0.0) ++engine_steps;
      // Each step: gearbox sink = 0.03·|Tr_lossless·ωr| = 0.03·Te·(78/108)·ωr.
      const double expected = 0.03 * te * 78.0 / 108.0 * wr;
      if (!(std::abs(at(k, "sink_gearbox_W") - expected) < 1e-9 * (1.0 + expected))) ++bad_loss;
      if (!(std::abs(at(k, "planetary_check_W")) < 1e-6 * (1.0 + std::abs(at(k, "engine_W"))))) ++bad_check;
    }
    CHECK(engine_steps > 0);
    CHECK(bad_loss == 0);
    CHECK(bad_check == 0);
  }
}
