// Hand-derived tests of REGENERATING (braking) steps of the default
// variants (compositions of parts): the series hybrid, the battery EV, the
// parallel hybrid and the power split.
//
// Why: each part books a loss as the difference of two adjacent power
// levels, so a step's energy balance closes whatever the sign of that loss
// or the direction in which an efficiency is applied. A balance check alone
// passes a final drive that divides by η while the wheels drive it, a motor
// whose generated power is P_m/η instead of P_m·η, or a dropped road-load
// term. These tests compute every account of one braking step by hand from
// the components' parameters and compare each with what the step books.
//
// Every vehicle is built here from simple parts whose numbers appear in the
// derivations as literals:
//   body        1000 kg, Cd 0.30, A 2.0 m², Crr 0.01, wheel radius 0.30 m,
//               ρ 1.2 kg/m³, g 9.81 m/s²; flat road; 500 W of accessories on
//               the bus;
//   motor       a map of CONSTANT efficiency η_m (0.90, the EV's 0.88) over
//               −1000…1000 rad/s × −300…300 N·m, envelope +300 N·m motoring
//               and a given regenerating minimum (−300 N·m unless a test
//               says otherwise); no electrical-power map, so generating
//               electrical power = mechanical · η_m;
//   gearbox     one gear (no shift decision), constant efficiency;
//   lead pack   thesis_battery: 300 V nominal, 10 Ah, 0.1 Ω discharging,
//               × 2 charging (× 3 above SoC 0.8); Voc = (0.91 + 0.18·SoC)·300;
//   Rint pack   rint_battery: 25 modules in series of 12 V, 0.010 Ω
//               discharging, 0.012 Ω charging, 50 Ah, coulombic efficiency
//               0.95, 9–15 V: Voc 300 V, R 0.25 Ω / 0.30 Ω, charge accepted
//               up to 375 V at the terminals;
//   engine      (hybrids) a small fuel map; every step tested here has it off,
//               which each test checks.
// The cycle has two samples, 1 s apart: speed V₀ at k = 0 and V₁ at k = 1;
// the step under test is k = 1, run from the powertrain's initial state
// (so the SoC before it is the configured initial SoC), with the backward
// difference a = (V₁ − V₀)/1 s, exact for these speeds. Road load at
// k = 1: kinetic m·a·V₁, aero ½ρ·Cd·A·V₁³, rolling Crr·m·g·V₁.
//
// Rint charging by hand: a terminal power P (< 0 charging) with P = I·(Voc − I·R)
// gives I = (Voc − √(Voc² − 4RP)) / (2R) < 0; chemical power into the store is
// |I|·Voc (lead pack) or |I|·η_c·Voc (Rint pack); battery loss = chemical − P
// = I²R (+ |I|·Voc·(1 − η_c)).
//
// Vehicle construction and the call that yields one step's flows are in the
// four *_braking_step helpers below, and nowhere else.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <boost/hana/accessors.hpp>
#include <boost/hana/first.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/second.hpp>
#include <boost/hana/string.hpp>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/powertrains/electric.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/powertrains/series.hpp>

#include "support/test_support.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

using namespace hevsim;
using hevsim_test::vec;

namespace {

doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

// ---------------------------------------------------------------------------
// Parts
// ---------------------------------------------------------------------------

vehicle_body toy_body() {
  vehicle_body b;
  b.mass_kg = 1000.0;
  b.drag_coefficient = 0.30;
  b.frontal_area_m2 = 2.0;
  b.rolling_coefficient = 0.01;
  b.wheel_radius_m = 0.30;
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

/// Constant efficiency over the whole map; envelope +300 N·m and `min_torque_Nm`.
map_motor toy_motor(double efficiency, double min_torque_Nm) {
  motor_map_data d;
  d.id = "toy_motor";
  d.speed_rad_s = vec({-1000.0, 0.0, 1000.0});
  d.torque_Nm = vec({-300.0, -100.0, 100.0, 300.0});
  d.efficiency = Eigen::MatrixXd::Constant(4, 3, efficiency);
  d.curve_speed_rad_s = vec({0.0, 1000.0});
  d.max_torque_Nm = vec({300.0, 300.0});
  d.max_regen_torque_Nm = vec({min_torque_Nm, min_torque_Nm});
  return map_motor(std::move(d));
}

/// A small spark-ignition-like fuel map (only ever off in these tests).
map_engine<linear_interp> toy_engine() {
  engine_map_data e;
  e.id = "toy_engine";
  e.fuel = "gasoline";
  e.displacement_L = 1.0;
  e.speed_rad_s = vec({0.0, 300.0, 600.0});
  e.torque_Nm = vec({10.0, 120.0});
  e.fuel_rate_g_per_s.resize(2, 3);
  e.fuel_rate_g_per_s << 0.3, 0.4, 0.6,  //
      1.0, 2.2, 4.4;
  e.curve_speed_rad_s = vec({0.0, 600.0});
  e.max_torque_Nm = vec({120.0, 120.0});
  e.closed_throttle_torque_Nm = vec({-15.0, -15.0});
  e.lhv_J_per_g = 43000.0;
  e.density_g_per_L = 745.0;
  return map_engine<linear_interp>(std::move(e), {80.0});
}

/// 300 V nominal, 10 Ah, 0.1 Ω (× 2 charging, × 3 charging above SoC 0.8).
thesis_battery toy_lead_pack() { return thesis_battery({300.0, 10.0, 0.1, 2.0, 3.0, 0.8, 0.0, 1.0}); }

/// 25 × (12 V, 0.010 Ω discharging, 0.012 Ω charging, 50 Ah, η_c 0.95, 9–15 V), flat in SoC and temperature.
rint_battery toy_rint_pack() {
  battery_module_data m;
  m.id = "toy_module";
  m.soc = vec({0.0, 1.0});
  m.temperature_C = vec({0.0, 50.0});
  m.ocv_V = Eigen::MatrixXd::Constant(2, 2, 12.0);
  m.r_discharge_ohm = Eigen::MatrixXd::Constant(2, 2, 0.010);
  m.r_charge_ohm = Eigen::MatrixXd::Constant(2, 2, 0.012);
  m.capacity_Ah = vec({50.0, 50.0});
  m.coulombic_efficiency = vec({0.95, 0.95});
  m.min_voltage_V = 9.0;
  m.max_voltage_V = 15.0;
  m.nominal_voltage_V = 12.0;
  rint_battery::params p;
  p.series = 25;
  p.parallel = 1;
  p.temperature_C = 25.0;
  return rint_battery(m, p);
}

drive_cycle two_samples(double v0_mps, double v1_mps) {
  drive_cycle c;
  c.name = "braking_step";
  c.dt_s = 1.0;
  c.speed_mps = {v0_mps, v1_mps};
  c.validate();
  return c;
}

// ---------------------------------------------------------------------------
// The one step under test, per architecture (the only code that knows the
// powertrain types, their parameter records, state and step output)
// ---------------------------------------------------------------------------

/// What a helper hands back for step k = 1.
struct step_flows {
  energy_accounts flows{};  ///< W
  double soc_before = 0.0;
  double soc_after = 0.0;
  bool engine_on = false;
  bool motor_torque_limited = false;
};

using one_gear = stepped_gearbox<1>;

/// Whether a step raised any of the named events ("<part>.<event>") of its
/// parts' books; with `must_exist`, one of them must be in the books.
template <class Out>
bool raised(const Out& out, std::initializer_list<std::string_view> names, bool must_exist) {
  bool any = false, found = false;
  const auto books = Out::part_book_names();
  std::size_t i = 0;
  boost::hana::for_each(out.parts, [&](const auto& b) {
    using B = std::remove_cvref_t<decltype(b)>;
    boost::hana::for_each(boost::hana::accessors<B>(), [&](auto acc) {
      const auto& m = boost::hana::second(acc)(b);
      if constexpr (hevsim::detail::is_part_event<std::remove_cvref_t<decltype(m)>>::value) {
        const std::string name = std::string(books[i]) + "." + boost::hana::to<const char*>(boost::hana::first(acc));
        for (std::string_view n : names)
          if (name == n) found = true, any = any || m.hit;
      }
    });
    ++i;
  });
  if (must_exist) CHECK(found);
  return any;
}

template <class PT>
step_flows braking_step(const PT& pt, const drive_cycle& c) {
  auto s = pt.initial_state(c);
  step_flows r;
  r.soc_before = pt.state_of_charge(s);
  const auto out = pt.step(s, c, 1);
  r.flows = out.flows;
  r.soc_after = pt.state_of_charge(s);
  r.engine_on = raised(out, {"engine.on", "genset.on", "split.engine_on"}, false);  // an EV has no engine
  r.motor_torque_limited = raised(out, {"motor.torque_limit", "split.mg2_torque_limit"}, true);
  return r;
}

using toy_series_params = series_hybrid_params<least_power_gear>;
step_flows series_braking_step(double v0, double v1, double regen_limit_W, double motor_min_torque_Nm = -300.0) {
  toy_series_params p;
  p.vehicle_id = "toy_series";
  p.body = toy_body();
  p.accessory_W = 500.0;
  p.common.motor_ratio = 1.5;
  p.common.regen_limit_W = regen_limit_W;
  p.common.initial_soc = 0.70;
  p.shift = least_power_gear{1.5};
  const auto car = make_series_hybrid<map_engine<linear_interp>, thesis_battery, one_gear, least_power_gear,
                                      linear_cold_start, backward_difference_acceleration>(
      p, toy_engine(), toy_motor(0.90, motor_min_torque_Nm), toy_lead_pack(), one_gear{{2.0}, {0.0}, {0.95}, 4.0, 0.96});
  return braking_step(car, two_samples(v0, v1));
}
step_flows ev_braking_step(double v0, double v1, double regen_limit_W) {
  electric_vehicle_params<least_power_gear> p;
  p.vehicle_id = "toy_ev";
  p.body = toy_body();
  p.accessory_W = 500.0;
  p.motor_ratio = 1.0;
  p.regen_limit_W = regen_limit_W;
  p.initial_soc = 0.50;
  p.shift = least_power_gear{1.0};
  const auto car = make_electric_vehicle<rint_battery, one_gear, least_power_gear, backward_difference_acceleration>(
      p, toy_motor(0.88, -300.0), toy_rint_pack(), one_gear{{1.8}, {0.0}, {0.93}, 5.0, 0.97});
  return braking_step(car, two_samples(v0, v1));
}


/// Parallel hybrid: gear 2.0 (η 0.95), final drive 4.0 (η 0.96), motor ratio
/// 1.5, motor η 0.90, clutch minimum 1000 rpm, no regeneration below 5 m/s,
/// lead pack from SoC 0.85 (semi-load-following thermostat: engine off).
step_flows parallel_braking_step(double v0, double v1, double regen_limit_W, double motor_min_torque_Nm = -300.0) {
  parallel_hybrid_params<hysteresis_shift> p;
  p.vehicle_id = "toy_parallel";
  p.body = toy_body();
  p.accessory_W = 500.0;
  p.common.motor_ratio = 1.5;
  p.common.regen_limit_W = regen_limit_W;
  p.common.regen_min_speed_mps = 5.0;
  p.common.min_shaft_speed_rad_s = 1000.0 * units::rpm;
  p.common.initial_soc = 0.85;
  const auto car = make_parallel_hybrid<backward_difference_acceleration>(
      p, toy_engine(), toy_motor(0.90, motor_min_torque_Nm), toy_lead_pack(), one_gear{{2.0}, {0.0}, {0.95}, 4.0, 0.96});
  return braking_step(car, two_samples(v0, v1));
}


/// Power split: lossless planetary 30/78, final drive 4.0 (η 0.96), MG2 on the
/// ring with η 0.90, MG1 the same map, Rint pack from SoC 0.70 (best-line
/// controller: engine off, the request max(P_ring, 0) + 500 W + 50 kW·(0.6 − 0.7)
/// is below its 7 kW start threshold).
step_flows power_split_braking_step(double v0, double v1, double mg2_min_torque_Nm = -300.0) {
  const map_engine<linear_interp> engine = toy_engine();
  power_split_hybrid_params<> p;
  p.vehicle_id = "toy_split";
  p.body = toy_body();
  p.accessory_W = 500.0;
  p.common.planetary = {30, 78, 1.0};
  p.common.final_drive_ratio = 4.0;
  p.common.final_drive_efficiency = 0.96;
  p.common.initial_soc = 0.70;
  p.common.engine_max_speed_rad_s = 4000.0 * units::rpm;
  p.common.mg1_max_speed_rad_s = 5500.0 * units::rpm;
  p.controller.line = best_efficiency_line(engine);
  const auto car = make_power_split_hybrid<backward_difference_acceleration>(
      p, engine, toy_motor(0.90, -300.0), toy_motor(0.90, mg2_min_torque_Nm), toy_rint_pack());
  return braking_step(car, two_samples(v0, v1));
}

// ---------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------

/// Every sink is a loss or a load: none may be negative.
void check_no_negative_sink(const energy_accounts& f) {
  const energy_sinks& s = f.sinks;
  CHECK(s.aero >= 0.0);
  CHECK(s.rolling >= 0.0);
  CHECK(s.brakes >= 0.0);
  CHECK(s.fuel_converter_loss >= 0.0);
  CHECK(s.clutch >= 0.0);
  CHECK(s.gearbox >= 0.0);
  CHECK(s.final_drive >= 0.0);
  CHECK(s.accessories >= 0.0);
  CHECK(s.machine_loss >= 0.0);
  CHECK(s.generator_loss >= 0.0);
  CHECK(s.battery_loss >= 0.0);
  CHECK(f.sources.fuel >= 0.0);
  CHECK(f.sources.unserved >= 0.0);
}

/// The accounts an engine-off electric braking step leaves at zero.
void check_engine_off_accounts(const step_flows& r) {
  CHECK_FALSE(r.engine_on);
  CHECK(r.flows.sources.fuel == 0.0);
  CHECK(r.flows.sources.unserved == 0.0);
  CHECK(r.flows.sinks.fuel_converter_loss == 0.0);
  CHECK(r.flows.sinks.generator_loss == 0.0);
  CHECK(r.flows.sinks.clutch == 0.0);
  CHECK(r.flows.stored.potential == 0.0);  // flat road
}

/// Terminal current of a Rint circuit for a terminal power P (> 0 discharging): P = I·(Voc − I·R).
double rint_current(double voc_V, double r_ohm, double p_W) {
  return (voc_V - std::sqrt(voc_V * voc_V - 4.0 * r_ohm * p_W)) / (2.0 * r_ohm);
}

}  // namespace

// ===========================================================================
// Series hybrid
// ===========================================================================

TEST_CASE("series_hybrid (default): a braking step books the final-drive loss as |P|·(1 − η) and sends "
          "P·η_fd·η_gb·η_m to the bus") {
  const step_flows r = series_braking_step(12.0, 10.0, 30000.0);  // regen limit 30 kW: not reached
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = (10 − 12)/1 = −2 m/s², V = 10 m/s.
  const double V = 10.0, a = (10.0 - 12.0) / 1.0;
  const double kinetic = 1000.0 * a * V;                   // m·a·V = −20 000 W
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;  // ½·1.2·0.30·2.0·10³ = 360 W
  const double rolling = 0.01 * 1000.0 * 9.81 * V;         // 0.01·1000·9.81·10 = 981 W
  const double p_wheel = kinetic + aero + rolling;         // −18 659 W: the wheels hand back 18.659 kW
  REQUIRE(p_wheel < 0.0);

  // Final drive (η 0.96): power toward the gearbox P·η_fd = −17 912.64 W; loss |P|·(1 − η_fd) = 746.36 W.
  const double fd_out = p_wheel * 0.96;
  const double fd_loss = -p_wheel * (1.0 - 0.96);
  // Gearbox (η 0.95): toward the motor −17 912.64·0.95 = −17 017.008 W; loss 17 912.64·0.05 = 895.632 W.
  const double gb_out = fd_out * 0.95;
  const double gb_loss = -fd_out * (1.0 - 0.95);
  // Motor at ω = (10/0.30)·4.0·2.0·1.5 = 400 rad/s, T = −17 017.008/400 = −42.54 N·m, inside
  // its −300 N·m envelope. Generating: electrical = mechanical·η_m = −15 315.3072 W; loss 1 701.7008 W.
  const double motor_elec = gb_out * 0.90;
  const double machine_loss = -gb_out * (1.0 - 0.90);
  // Bus: the motor's −15 315.3072 W plus 500 W of accessories; engine off, so the pack's terminal
  // power is −14 815.3072 W.
  const double p_batt = motor_elec + 500.0;
  // Lead pack at SoC 0.70: Voc = (0.91 + 0.18·0.70)·300 = 310.8 V; charging R = 2·0.1 = 0.2 Ω;
  // I = (310.8 − √(310.8² + 4·0.2·14 815.3072))/0.4 = −46.2895 A; chemical I·Voc = −14 386.764 W;
  // loss I²R = 428.543 W.
  const double voc = (0.91 + 0.18 * 0.70) * 300.0;
  const double i = rint_current(voc, 0.2, p_batt);
  const double chemical = i * voc;
  const double battery_loss = i * i * 0.2;
  // The hand numbers close on their own: what the wheels hand back ends in drag, rolling, the losses,
  // the accessories and the store.
  CHECK(-kinetic == rel(aero + rolling + fd_loss + gb_loss + machine_loss + 500.0 + battery_loss - chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == 0.0);
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.final_drive == rel(746.36));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(battery_loss));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK_FALSE(r.motor_torque_limited);
  // SoC: 0.70 + 46.2895 A·1 s/3600/10 Ah.
  CHECK(r.soc_before == 0.70);
  CHECK(r.soc_after == rel(0.70 - i * 1.0 / 3600.0 / 10.0));
  CHECK(std::abs(f.residual()) <= 1e-9 * -kinetic);
}

TEST_CASE("series_hybrid (default): above the 10 kW regen limit the friction brakes take the excess at the wheels and "
          "the driveline carries 10 kW") {
  const step_flows r = series_braking_step(12.0, 10.0, 10000.0);
  const energy_accounts& f = r.flows;

  // Road load as above: −20 000 + 360 + 981 = −18 659 W at the wheels.
  const double V = 10.0, a = -2.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;
  // Regen limit at the wheels: the brakes take 18 659 − 10 000 = 8 659 W, the driveline −10 000 W.
  const double brakes = -p_wheel - 10000.0;
  const double p_regen = -10000.0;
  // Final drive: loss 10 000·0.04 = 400 W, −9 600 W on; gearbox: loss 9 600·0.05 = 480 W, −9 120 W on.
  const double fd_loss = -p_regen * (1.0 - 0.96);
  const double gb_out = p_regen * 0.96 * 0.95;
  const double gb_loss = -p_regen * 0.96 * (1.0 - 0.95);
  // Motor (T = −9 120/400 = −22.8 N·m): electrical −9 120·0.9 = −8 208 W, loss 912 W.
  const double motor_elec = gb_out * 0.90;
  const double machine_loss = -gb_out * (1.0 - 0.90);
  // Pack: terminal −8 208 + 500 = −7 708 W at Voc 310.8 V, R 0.2 Ω: I = −24.417 A, loss 119.237 W.
  const double p_batt = motor_elec + 500.0;
  const double voc = (0.91 + 0.18 * 0.70) * 300.0;
  const double i = rint_current(voc, 0.2, p_batt);
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + gb_loss + machine_loss + 500.0 + i * i * 0.2 - i * voc));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.brakes == rel(8659.0));
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.final_drive == rel(400.0));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.gearbox == rel(480.0));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.machine_loss == rel(912.0));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(i * i * 0.2));
  CHECK(f.stored.battery == rel(-i * voc));
  CHECK_FALSE(r.motor_torque_limited);
  CHECK(r.soc_after == rel(0.70 - i / 3600.0 / 10.0));
}

TEST_CASE("series_hybrid (default): when the motor's regen envelope binds, the friction brakes at the wheels take the "
          "excess and the driveline carries only what the motor absorbs") {
  // Motor envelope −30 N·m: the −42.54 N·m the unlimited step asks for (first test) is beyond it.
  const step_flows r = series_braking_step(12.0, 10.0, 30000.0, -30.0);
  const energy_accounts& f = r.flows;

  const double V = 10.0, a = -2.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;  // −18 659 W
  // The motor absorbs −30 N·m at 400 rad/s: −12 000 W at its shaft. The friction brakes sit at the
  // wheels, so the power that enters the final drive from the wheels is −12 000/(0.95·0.96)
  // = −13 157.895 W; the brakes take the rest, 18 659 − 13 157.895 = 5 501.105 W.
  const double p_motor_shaft = -30.0 * (10.0 / 0.30 * 4.0 * 2.0 * 1.5);
  const double p_through = p_motor_shaft / (0.95 * 0.96);
  const double brakes = -p_wheel + p_through;
  // Losses of what flows: final drive 13 157.895·0.04 = 526.316 W, gearbox 12 631.579·0.05 = 631.579 W.
  const double fd_loss = -p_through * (1.0 - 0.96);
  const double gb_loss = -p_through * 0.96 * (1.0 - 0.95);
  // Motor: electrical −12 000·0.9 = −10 800 W, loss 1 200 W; pack terminal −10 300 W.
  const double motor_elec = p_motor_shaft * 0.90;
  const double machine_loss = -p_motor_shaft * (1.0 - 0.90);
  const double p_batt = motor_elec + 500.0;
  const double voc = (0.91 + 0.18 * 0.70) * 300.0;
  const double i = rint_current(voc, 0.2, p_batt);
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + gb_loss + machine_loss + 500.0 + i * i * 0.2 - i * voc));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(r.motor_torque_limited);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(i * i * 0.2));
  CHECK(f.stored.battery == rel(-i * voc));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.gearbox == rel(gb_loss));
}

// ===========================================================================
// Battery EV
// ===========================================================================

TEST_CASE("electric_vehicle (default): a braking step multiplies by η_fd, η_gb and η_m toward the "
          "pack and stores the charge net of I²R and coulombic loss") {
  const step_flows r = ev_braking_step(20.0, 17.0, 60000.0);  // regen limit 60 kW: not reached
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = (17 − 20)/1 = −3 m/s², V = 17 m/s.
  const double V = 17.0, a = (17.0 - 20.0) / 1.0;
  const double kinetic = 1000.0 * a * V;                   // −51 000 W
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;  // 0.36·4 913 = 1 768.68 W
  const double rolling = 0.01 * 1000.0 * 9.81 * V;         // 98.1·17 = 1 667.7 W
  const double p_wheel = kinetic + aero + rolling;         // −47 563.62 W
  // Final drive (η 0.97): loss 47 563.62·0.03 = 1 426.9086 W, −46 136.7114 W on.
  const double fd_out = p_wheel * 0.97;
  const double fd_loss = -p_wheel * (1.0 - 0.97);
  // Gearbox (η 0.93): loss 46 136.7114·0.07 = 3 229.5698 W, −42 907.1416 W to the motor.
  const double gb_out = fd_out * 0.93;
  const double gb_loss = -fd_out * (1.0 - 0.93);
  // Motor at ω = (17/0.30)·5.0·1.8·1.0 = 510 rad/s, T = −84.13 N·m (inside −300 N·m); η 0.88:
  // electrical −37 758.2846 W, loss 5 148.857 W.
  const double motor_elec = gb_out * 0.88;
  const double machine_loss = -gb_out * (1.0 - 0.88);
  // Pack terminal −37 758.2846 + 500 = −37 258.2846 W. Rint pack: Voc 25·12 = 300 V, R charging
  // 25·0.012 = 0.3 Ω: I = (300 − √(300² + 4·0.3·37 258.2846))/0.6 = −111.714 A; terminal voltage
  // 300 + 111.714·0.3 = 333.5 V < 375 V, so the pack accepts it all. Chemical I·η_c·Voc
  // = −111.714·0.95·300 = −31 838.55 W; loss chemical − P = I²R + |I|·Voc·0.05 = 5 419.73 W.
  const double p_batt = motor_elec + 500.0;
  const double i = rint_current(300.0, 0.3, p_batt);
  const double chemical = i * 0.95 * 300.0;
  const double battery_loss = i * i * 0.3 + -i * 300.0 * (1.0 - 0.95);
  CHECK(battery_loss == rel(chemical - p_batt));
  CHECK(300.0 - i * 0.3 < 375.0);
  CHECK(-kinetic == rel(aero + rolling + fd_loss + gb_loss + machine_loss + 500.0 + battery_loss - chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == 0.0);
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(battery_loss));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK_FALSE(r.motor_torque_limited);
  // SoC: 0.50 + 111.714 A·0.95·1 s/3600/50 Ah.
  CHECK(r.soc_before == 0.50);
  CHECK(r.soc_after == rel(0.50 - i * 0.95 * 1.0 / 3600.0 / 50.0));
  CHECK(std::abs(f.residual()) <= 1e-9 * -kinetic);
}

TEST_CASE("electric_vehicle (default): above the 10 kW regen limit the brakes take the excess at "
          "the wheels") {
  const step_flows r = ev_braking_step(20.0, 17.0, 10000.0);  // 10 kW, series_common's default
  const energy_accounts& f = r.flows;

  const double V = 17.0, a = -3.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;  // −47 563.62 W
  // Brakes: 47 563.62 − 10 000 = 37 563.62 W. Final drive loss 10 000·0.03 = 300 W; gearbox
  // 9 700·0.07 = 679 W; motor (T = −9 021/510 = −17.69 N·m) electrical −9 021·0.88 = −7 938.48 W,
  // loss 1 082.52 W; pack terminal −7 438.48 W.
  const double brakes = -p_wheel - 10000.0;
  const double fd_loss = 10000.0 * (1.0 - 0.97);
  const double gb_loss = 10000.0 * 0.97 * (1.0 - 0.93);
  const double gb_out = -10000.0 * 0.97 * 0.93;
  const double motor_elec = gb_out * 0.88;
  const double machine_loss = -gb_out * (1.0 - 0.88);
  const double p_batt = motor_elec + 500.0;
  const double i = rint_current(300.0, 0.3, p_batt);
  const double chemical = i * 0.95 * 300.0;
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + gb_loss + machine_loss + 500.0 + (chemical - p_batt) -
                        chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.brakes == rel(37563.62));
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(chemical - p_batt));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK_FALSE(r.motor_torque_limited);
  CHECK(r.soc_after == rel(0.50 - i * 0.95 / 3600.0 / 50.0));
}

// ===========================================================================
// Parallel hybrid
// ===========================================================================

TEST_CASE("parallel_hybrid (default): an engine-off braking step books the final-drive and gearbox losses as "
          "|P|·(1 − η) and charges the pack with P·η_fd·η_gb·η_m − 500 W") {
  const step_flows r = parallel_braking_step(12.0, 10.0, 35000.0);  // 35 kW, parallel_common's default
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = −2 m/s², V = 10 m/s: −20 000 + 360 + 981 = −18 659 W.
  const double V = 10.0, a = (10.0 - 12.0) / 1.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;
  // V = 10 m/s ≥ 5 m/s and 18.659 kW < 35 kW: all of it regenerates. Gearbox input speed
  // (10/0.30)·4.0·2.0 = 266.67 rad/s = 2 546 rpm ≥ 1000 rpm: the clutch is closed, no slip.
  // Final drive: loss 18 659·0.04 = 746.36 W; gearbox: loss 17 912.64·0.05 = 895.632 W, −17 017.008 W
  // on the shaft. SoC 0.85 ≥ 0.60: the thermostat keeps the engine off, so the motor (ω = 400 rad/s,
  // T = −42.54 N·m) takes it all: electrical −15 315.3072 W, loss 1 701.7008 W.
  const double fd_out = p_wheel * 0.96;
  const double fd_loss = -p_wheel * (1.0 - 0.96);
  const double gb_out = fd_out * 0.95;
  const double gb_loss = -fd_out * (1.0 - 0.95);
  const double motor_elec = gb_out * 0.90;
  const double machine_loss = -gb_out * (1.0 - 0.90);
  // Lead pack at SoC 0.85: Voc = (0.91 + 0.18·0.85)·300 = 318.9 V; charging above SoC 0.8, R = 3·0.1
  // = 0.3 Ω; terminal −14 815.3072 W: I = −44.587 A, chemical I·Voc = −14 218.898 W, loss I²R = 596.409 W.
  const double p_batt = motor_elec + 500.0;
  const double voc = (0.91 + 0.18 * 0.85) * 300.0;
  const double i = rint_current(voc, 0.3, p_batt);
  const double chemical = i * voc;
  const double battery_loss = i * i * 0.3;
  CHECK(-kinetic == rel(aero + rolling + fd_loss + gb_loss + machine_loss + 500.0 + battery_loss - chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == 0.0);
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(battery_loss));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK_FALSE(r.motor_torque_limited);
  CHECK(r.soc_before == 0.85);
  CHECK(r.soc_after == rel(0.85 - i / 3600.0 / 10.0));
  CHECK(std::abs(f.residual()) <= 1e-9 * -kinetic);
}

TEST_CASE("parallel_hybrid (default): above the 35 kW regen limit the brakes take the excess at the wheels and the "
          "driveline carries 35 kW") {
  const step_flows r = parallel_braking_step(20.0, 17.0, 35000.0);
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = −3 m/s², V = 17 m/s: −51 000 + 1 768.68 + 1 667.7 = −47 563.62 W.
  const double V = 17.0, a = -3.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;
  // Brakes 47 563.62 − 35 000 = 12 563.62 W. Final drive loss 35 000·0.04 = 1 400 W; gearbox
  // 33 600·0.05 = 1 680 W; shaft −31 920 W at (17/0.30)·8 = 453.3 rad/s (clutch closed); motor at
  // 680 rad/s, T = −46.94 N·m: electrical −28 728 W, loss 3 192 W; pack terminal −28 228 W.
  const double brakes = -p_wheel - 35000.0;
  const double fd_loss = 35000.0 * (1.0 - 0.96);
  const double gb_loss = 35000.0 * 0.96 * (1.0 - 0.95);
  const double gb_out = -35000.0 * 0.96 * 0.95;
  const double motor_elec = gb_out * 0.90;
  const double machine_loss = -gb_out * (1.0 - 0.90);
  const double p_batt = motor_elec + 500.0;
  const double voc = (0.91 + 0.18 * 0.85) * 300.0;  // 318.9 V, R 0.3 Ω
  const double i = rint_current(voc, 0.3, p_batt);
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + gb_loss + machine_loss + 500.0 + i * i * 0.3 - i * voc));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.brakes == rel(12563.62));
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.final_drive == rel(1400.0));
  CHECK(f.sinks.gearbox == rel(gb_loss));
  CHECK(f.sinks.gearbox == rel(1680.0));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.machine_loss == rel(3192.0));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(i * i * 0.3));
  CHECK(f.stored.battery == rel(-i * voc));
  CHECK_FALSE(r.motor_torque_limited);
  CHECK(r.soc_after == rel(0.85 - i / 3600.0 / 10.0));
}

TEST_CASE("parallel_hybrid (default): below 5 m/s a braking step sends all of the wheel power to the brakes and the "
          "pack only feeds the accessories") {
  const step_flows r = parallel_braking_step(6.0, 4.5, 35000.0);
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = (4.5 − 6)/1 = −1.5 m/s², V = 4.5 m/s: −6 750 + 0.36·91.125 + 98.1·4.5
  // = −6 750 + 32.805 + 441.45 = −6 275.745 W.
  const double V = 4.5, a = (4.5 - 6.0) / 1.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;
  // Below 5 m/s no regeneration: the brakes take 6 275.745 W; nothing crosses the driveline
  // (gearbox input (4.5/0.30)·8 = 120 rad/s = 1 146 rpm: clutch closed, zero torque); the motor
  // turns at zero torque with no loss.
  const double brakes = -p_wheel;
  // Pack: discharges 500 W for the accessories at Voc 318.9 V, R 0.1 Ω: I = 1.5687 A, loss 0.246 W.
  const double voc = (0.91 + 0.18 * 0.85) * 300.0;
  const double i = rint_current(voc, 0.1, 500.0);
  CHECK(-kinetic == rel(aero + rolling + brakes));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.brakes == rel(6275.745));
  CHECK(f.sinks.final_drive == 0.0);
  CHECK(f.sinks.gearbox == 0.0);
  CHECK(f.sinks.machine_loss == 0.0);
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(i * i * 0.1));
  CHECK(f.stored.battery == rel(-i * voc));
  CHECK(r.soc_after == rel(0.85 - i / 3600.0 / 10.0));
}

TEST_CASE("parallel_hybrid (default): when the motor's regen envelope binds with the engine off, the friction brakes "
          "at the wheels take the excess and the driveline carries only what the motor absorbs") {
  // Envelope −30 N·m; unlimited the motor would take −42.54 N·m (first parallel test).
  const step_flows r = parallel_braking_step(12.0, 10.0, 35000.0, -30.0);
  const energy_accounts& f = r.flows;

  const double V = 10.0, a = -2.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;  // −18 659 W
  // Motor at −30 N·m and 400 rad/s: −12 000 W at its shaft; the engine is off, so there is no engine
  // power to throttle back. Friction brakes at the wheels: the final drive takes in
  // −12 000/(0.95·0.96) = −13 157.895 W, the brakes 5 501.105 W; final drive loss 526.316 W, gearbox
  // 631.579 W; motor electrical −10 800 W, loss 1 200 W; pack terminal −10 300 W.
  const double p_motor_shaft = -30.0 * (10.0 / 0.30 * 4.0 * 2.0 * 1.5);
  const double p_through = p_motor_shaft / (0.95 * 0.96);
  const double brakes = -p_wheel + p_through;
  const double fd_loss = -p_through * (1.0 - 0.96);
  const double gb_loss = -p_through * 0.96 * (1.0 - 0.95);
  const double motor_elec = p_motor_shaft * 0.90;
  const double machine_loss = -p_motor_shaft * (1.0 - 0.90);
  const double p_batt = motor_elec + 500.0;
  const double voc = (0.91 + 0.18 * 0.85) * 300.0;
  const double i = rint_current(voc, 0.3, p_batt);
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + gb_loss + machine_loss + 500.0 + i * i * 0.3 - i * voc));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(r.motor_torque_limited);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.machine_loss == rel(machine_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(i * i * 0.3));
  CHECK(f.stored.battery == rel(-i * voc));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.gearbox == rel(gb_loss));
}

// ===========================================================================
// Power split
// ===========================================================================

TEST_CASE("power_split_hybrid (default): an engine-off braking step books the final-drive loss as |P|·(1 − η) and "
          "sends P·η_fd·η_MG2 to the bus") {
  const step_flows r = power_split_braking_step(12.0, 10.0);
  const energy_accounts& f = r.flows;

  // Road load at k = 1: a = −2 m/s², V = 10 m/s: −20 000 + 360 + 981 = −18 659 W.
  const double V = 10.0, a = (10.0 - 12.0) / 1.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;
  // Engine: off at the start and it stays off: the request 0 + 500 + 50 000·(0.6 − 0.7) = −4 500 W is
  // below 7 kW, SoC 0.70 is above 0.45, and a stopped engine turns MG1 at 78/30·ω_ring
  // = 2.6·133.33 = 346.7 rad/s (3 310 rpm) < 5 500 rpm. No MG1 power, no planetary loss.
  // Final drive (η 0.96): ring power P·η_fd = −17 912.64 W, loss 746.36 W.
  const double p_ring = p_wheel * 0.96;
  const double fd_loss = -p_wheel * (1.0 - 0.96);
  // MG2 on the ring at ω = (10/0.30)·4.0 = 133.33 rad/s, T = −134.34 N·m (inside −300 N·m); η 0.90:
  // electrical −16 121.376 W, loss 1 791.264 W.
  const double mg2_elec = p_ring * 0.90;
  const double mg2_loss = -p_ring * (1.0 - 0.90);
  // Pack terminal −16 121.376 + 500 = −15 621.376 W; Rint: Voc 300 V, R 0.3 Ω: I = −49.610 A
  // (terminal 314.9 V < 375 V); chemical I·0.95·300 = −14 138.876 W; loss 1 482.500 W.
  const double p_batt = mg2_elec + 500.0;
  const double i = rint_current(300.0, 0.3, p_batt);
  const double chemical = i * 0.95 * 300.0;
  const double battery_loss = i * i * 0.3 + -i * 300.0 * (1.0 - 0.95);
  CHECK(battery_loss == rel(chemical - p_batt));
  CHECK(-kinetic == rel(aero + rolling + fd_loss + mg2_loss + 500.0 + battery_loss - chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.brakes == 0.0);
  CHECK(f.sinks.final_drive == rel(fd_loss));
  CHECK(f.sinks.final_drive == rel(746.36));
  CHECK(f.sinks.gearbox == 0.0);  // lossless planetary, and nothing turns the carrier
  CHECK(f.sinks.machine_loss == rel(mg2_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(battery_loss));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK_FALSE(r.motor_torque_limited);
  CHECK(r.soc_before == 0.70);
  CHECK(r.soc_after == rel(0.70 - i * 0.95 / 3600.0 / 50.0));
  CHECK(std::abs(f.residual()) <= 1e-9 * -kinetic);
}

TEST_CASE("power_split_hybrid (default): when MG2's regen envelope binds, the friction brakes at the wheels take the "
          "excess and the final drive carries only what MG2 absorbs") {
  // MG2 envelope −100 N·m; unlimited it would take −134.34 N·m (previous test).
  const step_flows r = power_split_braking_step(12.0, 10.0, -100.0);
  const energy_accounts& f = r.flows;

  const double V = 10.0, a = -2.0;
  const double kinetic = 1000.0 * a * V;
  const double aero = 0.5 * 1.2 * 0.30 * 2.0 * V * V * V;
  const double rolling = 0.01 * 1000.0 * 9.81 * V;
  const double p_wheel = kinetic + aero + rolling;  // −18 659 W
  // MG2 absorbs −100 N·m at 133.33 rad/s = −13 333.33 W at the ring. The friction brakes sit at the
  // wheels: the final drive takes in −13 333.33/0.96 = −13 888.89 W from the wheels, the brakes the
  // rest, 18 659 − 13 888.89 = 4 770.11 W; final drive loss 13 888.89·0.04 = 555.56 W.
  const double p_mg2_shaft = -100.0 * (10.0 / 0.30 * 4.0);
  const double p_through = p_mg2_shaft / 0.96;
  const double brakes = -p_wheel + p_through;
  const double fd_loss = -p_through * (1.0 - 0.96);
  // MG2: electrical −13 333.33·0.9 = −12 000 W, loss 1 333.33 W; pack terminal −11 500 W.
  const double mg2_elec = p_mg2_shaft * 0.90;
  const double mg2_loss = -p_mg2_shaft * (1.0 - 0.90);
  const double p_batt = mg2_elec + 500.0;
  const double i = rint_current(300.0, 0.3, p_batt);
  const double chemical = i * 0.95 * 300.0;
  CHECK(-kinetic == rel(aero + rolling + brakes + fd_loss + mg2_loss + 500.0 + (chemical - p_batt) - chemical));

  check_no_negative_sink(f);
  check_engine_off_accounts(r);
  CHECK(r.motor_torque_limited);
  CHECK(f.stored.kinetic == rel(kinetic));
  CHECK(f.sinks.aero == rel(aero));
  CHECK(f.sinks.rolling == rel(rolling));
  CHECK(f.sinks.gearbox == 0.0);
  CHECK(f.sinks.machine_loss == rel(mg2_loss));
  CHECK(f.sinks.accessories == 500.0);
  CHECK(f.sinks.battery_loss == rel(chemical - p_batt));
  CHECK(f.stored.battery == rel(-chemical));
  CHECK(f.sinks.brakes == rel(brakes));
  CHECK(f.sinks.final_drive == rel(fd_loss));
}
