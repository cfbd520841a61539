#pragma once
// Two hybrids the thesis did not have, each one `using` declaration of parts:
//
// - a P2 parallel hybrid: engine → disconnect clutch → motor → 6-speed
//   automatic → final drive;
// - a two-motor series-parallel hybrid: engine and generator on one shaft,
//   traction motor on the wheels through a single reduction, and a lock-up
//   clutch that couples the engine to the wheels at cruise.
//
// Illustrative mid-size sedans built from the maps in data/ (no particular
// car): 1650 kg, Cd 0.28, A 2.3 m², μ 0.008, wheel radius 0.32 m, 40 Prius
// NiMH modules (288 V, 1.7 kWh), 500 W accessories. P2: the Saturn 1.9 L map
// scaled to 2.0 L (constant BMEP), the UQM SR218N motor with its torque
// × 1.2, the builder's generic 6-speed ratios (4.15 … 0.69, 0.97 per gear)
// and a final drive putting 1830 rpm in sixth at 100 km/h. Two-motor: the
// Prius 1.5 L Atkinson map scaled to 2.0 L, the Prius MG1 map with its
// torque × 2.0/1.5, the UQM PowerPhase 100 map as MG2 at its own rating,
// the reduction putting MG2's top speed at 180 km/h, and the lock-up gear
// putting the engine at 2000 rpm at 100 km/h.
#include "common/report.hpp"

#include <hevsim/parts/p2_drive.hpp>
#include <hevsim/parts/two_motor_drive.hpp>

namespace vehicles {

using namespace hevsim;

/// P2: wheels → 6-speed automatic → P2 drive (K0, engine, motor) → bus.
using p2_hybrid =
    parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>>,
                    parts::p2_drive<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
                    parts::p2_control>;

/// Two-motor: wheels → reduction → two-motor drive (MG2; engine + MG1; lock-up) → bus.
using two_motor_hybrid =
    parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>>,
                    parts::two_motor_drive<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
                    parts::two_motor_control<best_efficiency_line>>;

inline vehicle_body midsize_body() {
  vehicle_body b;
  b.mass_kg = 1650.0;
  b.drag_coefficient = 0.28;
  b.frontal_area_m2 = 2.3;
  b.rolling_coefficient = 0.008;
  b.wheel_radius_m = 0.32;
  return b;
}

inline rint_battery prius_nimh_pack() {
  return rint_battery(io::load_battery_module(report::data("batteries/advisor_ess_nimh6_prius_insight.json")),
                      {40, 1, 25.0});
}

inline p2_hybrid make_p2_hybrid() {
  const vehicle_body body = midsize_body();
  const map_engine<linear_interp> engine(
      scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json")), 2.0),
      {800.0 * units::rpm});
  const map_motor motor(scale_torque(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")), 1.2));
  stepped_gearbox<6> gb;
  gb.ratio = {4.15, 2.37, 1.56, 1.16, 0.86, 0.69};
  gb.efficiency_slope.fill(0.0);
  gb.efficiency_intercept.fill(0.97);
  gb.final_drive_ratio = 1830.0 * units::rpm / (100.0 * units::kmh / body.wheel_radius_m * 0.69);
  gb.final_drive_efficiency = 0.98;
  gb.validate(units::to_rpm(engine.max_speed()));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(engine.max_speed());
  return {{"p2_hybrid_example", body, 0.6},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift}),
          parts::p2_drive<map_engine<linear_interp>>{engine, motor, 1.0, {}},
          parts::dc_bus(prius_nimh_pack(), parts::bus_accessories{500.0}),
          parts::p2_control{}};
}

inline two_motor_hybrid make_two_motor_hybrid() {
  const vehicle_body body = midsize_body();
  const engine_map_data prius = io::load_engine_map(report::data("maps/advisor_fc_prius_jpn_1p5.json"));
  const map_engine<linear_interp> engine(scale_displacement(prius, 2.0), {*prius.idle_speed_rad_s});
  motor_map_data mg1_data = io::load_motor_map(report::data("maps/advisor_gc_prius_jpn_mg1.json"));
  mg1_data.electrical_input_W.reset();  // lossless in the file: use the efficiency table (as the Prius example)
  const map_motor mg1(scale_torque(mg1_data, 2.0 / 1.5));
  const map_motor mg2(io::load_motor_map(report::data("maps/advisor_mc_pm100_uqm_powerphase100.json")));
  const double reduction_ratio = mg2.max_speed() * body.wheel_radius_m / (180.0 * units::kmh);
  const stepped_gearbox<1> reduction{{1.0}, {0.0}, {0.97}, reduction_ratio, 1.0};
  reduction.validate(units::to_rpm(mg2.max_speed()));
  const double mg2_at_100 = 100.0 * units::kmh / body.wheel_radius_m * reduction_ratio;
  parts::two_motor_control<best_efficiency_line> control;
  control.line = best_efficiency_line(engine);
  return {{"two_motor_hybrid_example", body, 0.6},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>{reduction, least_power_gear{1.0}}),
          parts::two_motor_drive<map_engine<linear_interp>>{engine, mg1, mg2, 2000.0 * units::rpm / mg2_at_100, 1.0,
                                                            engine.max_speed(), {}},
          parts::dc_bus(prius_nimh_pack(), parts::bus_accessories{500.0}),
          control};
}

/// The columns of a composed vehicle's table: uncorrected and SoC-corrected.
inline const report::table_columns composed_columns{
    {{"hevsim default", "default"}, {"default, SoC-corrected", "default corrected"}},
    "default",
    "default corrected"};

/// `extras`: what the caller adds after the rule-based variants (report::no_extras).
template <class Extras>
report::vehicle_report run_composed_hybrid(const std::string& id, const std::string& title, auto make,
                                           const Extras& extras) {
  report::vehicle_report out{id, title, "mpge",
                             {{"ftp75", "FUDS (FTP + soak)", std::nullopt, std::nullopt},
                              {"hwfet", "HWFET", std::nullopt, std::nullopt},
                              {"us06", "US06", std::nullopt, std::nullopt}}};
  const std::vector<drive_cycle> cycles{report::ftp_with_soak(), report::cycle("hwfet"), report::cycle("us06")};
  const auto pt = make();
  report::run_hybrid_variant(out, pt, cycles, "default", 0.50, 0.70);
  extras(out, pt, "default", 0.50, 0.70);
  return out;
}

template <class Extras = report::no_extras>
report::vehicle_report run_p2_hybrid(const Extras& extras = {}) {
  return run_composed_hybrid("p2_hybrid_example", "P2 parallel hybrid, 6-speed automatic (composed from parts)",
                             make_p2_hybrid, extras);
}
template <class Extras = report::no_extras>
report::vehicle_report run_two_motor_hybrid(const Extras& extras = {}) {
  return run_composed_hybrid("two_motor_hybrid_example",
                             "Two-motor series-parallel hybrid with lock-up clutch (composed from parts)",
                             make_two_motor_hybrid, extras);
}

}  // namespace vehicles
