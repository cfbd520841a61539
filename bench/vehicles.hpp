#pragma once
// The example vehicles as the benchmarks run them: each composed exactly as
// its example program composes it (same data, same parameters), handed to a
// callback as (name, powertrain) so that a benchmark can be registered per
// vehicle and variant without naming the types.
#include <string>

#include "vehicles/composed_hybrids.hpp"
#include "vehicles/saturn_transmissions.hpp"
#include "vehicles/thesis_conventional.hpp"
#include "vehicles/toyota_mirai_2016.hpp"
#include "vehicles/toyota_prius_1997.hpp"
#include "vehicles/wvu_futurecar_1997.hpp"
#include "vehicles/wvu_futurecar_1998.hpp"

namespace bench {

using namespace hevsim;

/// The default-variant Passat TDI as vehicles::run_conventional builds it:
/// the baselines in cycle_bench.cpp are checked against this one.
inline vehicles::default_conventional<manual_gearbox_5> default_passat() {
  const auto spec = vehicles::thesis_conventional_vehicles()[0];
  const engine_map_data data = scale_displacement(
      io::load_engine_map(report::data(std::string("maps/") + spec.engine_map)), spec.displacement_L);
  const double tmax = data.torque_Nm.maxCoeff();
  conventional_vehicle_params<hysteresis_shift> p{spec.id, spec.body, 500.0, {}, {}};
  p.shift.overspeed_rpm = units::to_rpm(data.speed_rad_s[data.speed_rad_s.size() - 1]);
  return make_conventional_vehicle(p, map_engine<linear_interp>(data, {800.0 * units::rpm}),
                                   thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8));
}

/// The six conventional vehicles, thesis and default variants (as
/// vehicles::run_conventional builds them).
template <class F>
void for_each_conventional(F&& f) {
  for (const auto& spec : vehicles::thesis_conventional_vehicles()) {
    const engine_map_data data = scale_displacement(
        io::load_engine_map(report::data(std::string("maps/") + spec.engine_map)), spec.displacement_L);
    const double idle = 800.0 * units::rpm;
    const double tmax = data.torque_Nm.maxCoeff();
    auto build = [&](auto gearbox) {
      using G = decltype(gearbox);
      using T = vehicles::thesis_conventional<G>;
      typename T::params tp{spec.id, spec.body, 500.0, vehicles::thesis_shift_for(spec.gearbox, tmax), {}, {}};
      conventional_vehicle_params<hysteresis_shift> dp{spec.id, spec.body, 500.0, {}, {}};
      dp.shift.overspeed_rpm = units::to_rpm(data.speed_rad_s[data.speed_rad_s.size() - 1]);
      f(std::string(spec.id) + "/thesis", T(tp, map_engine<nearest_cell>(data, {idle}), gearbox));
      f(std::string(spec.id) + "/default", make_conventional_vehicle(dp, map_engine<linear_interp>(data, {idle}), gearbox));
    };
    if (spec.gearbox == vehicles::box::manual5) build(thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8));
    else build(thesis_automatic_gearbox());
  }
}

/// The Saturn SL with the push-belt CVT (examples/saturn_transmissions.cpp).
template <class F>
void for_each_cvt(F&& f) {
  const auto spec = vehicles::thesis_conventional_vehicles()[2];
  const engine_map_data data = io::load_engine_map(report::data(std::string("maps/") + spec.engine_map));
  const double idle = 800.0 * units::rpm;
  const map_engine<nearest_cell> thesis_engine(data, {idle});
  const map_engine<linear_interp> engine(data, {idle});
  const pushbelt_cvt cvt(io::load_cvt_map(report::data("maps/advisor_tx_cvt50_subaru_justy_ecvt.json")), {});
  thesis_cvt_ratio thesis_ratio;
  thesis_ratio.torque_ref_Nm = data.torque_Nm.maxCoeff();
  using cvt_t = conventional<map_engine<nearest_cell>, pushbelt_cvt, thesis_cvt_ratio, thesis_conventional_rules>;
  f("saturn_sl_1996_cvt/thesis", cvt_t({spec.id, spec.body, 500.0, thesis_ratio, {}, {}}, thesis_engine, cvt));
  f("saturn_sl_1996_cvt/default",
    make_conventional_vehicle(
        conventional_vehicle_params<best_efficiency_ratio>{spec.id, spec.body, 500.0, best_efficiency_ratio(engine), {}},
        engine, cvt));
}

/// The 1997 FutureCar, series hybrid: thesis, default and Hawker-pack variants.
template <class F>
void for_each_series(F&& f) {
  const auto engine_data =
      scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json")), 1.6);
  const map_motor motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  const double idle = 800.0 * units::rpm;
  const thesis_battery pack({324.0, 13.0, 0.52});
  const rint_battery hawker(
      io::load_battery_module(report::data("batteries/advisor_ess_pb12_hawker_genesis_12ah.json")), {27, 1, 22.0});
  const vehicle_body body = vehicles::thesis_body(1800, 0.30, 2.05, 0.005);
  const double tmax = motor.map_torque_max();
  const auto gearbox = thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);
  const thesis_shift shift = vehicles::thesis_shift_for(vehicles::box::manual5, tmax);
  const least_power_gear gears{series_common{}.motor_ratio};
  using thesis_car =
      vehicles::futurecar97<map_engine<nearest_cell>, thesis_battery, thesis_shift, thermostat, thesis_series_rules>;
  const std::string id = "wvu_futurecar_1997";
  f(id + "/thesis", thesis_car({id, body, 500.0, {}, shift, {}, {}, {}},
                               map_engine<nearest_cell>(engine_data, {idle}), motor, pack, gearbox));
  const series_hybrid_params<least_power_gear> dp{id, body, 500.0, {}, gears, {}, {}};
  f(id + "/default", make_series_hybrid(dp, map_engine<linear_interp>(engine_data, {idle}), motor, pack, gearbox));
  f(id + "/default_hawker",
    make_series_hybrid(dp, map_engine<linear_interp>(engine_data, {idle}), motor, hawker, gearbox));
}

/// The 1998 FutureCar, parallel hybrid: thesis, default and Hawker-pack variants.
template <class F>
void for_each_parallel(F&& f) {
  const auto parts = vehicles::futurecar98();
  const double idle = 800.0 * units::rpm;
  using thesis_car = parallel<map_engine<nearest_cell>, thesis_battery, manual_gearbox_5, thesis_shift,
                              semi_load_following, thesis_parallel_rules>;
  const std::string id = "wvu_futurecar_1998";
  f(id + "/thesis", thesis_car({id, parts.body, 500.0, {}, parts.thesis_gears, {}, {}, {}},
                               map_engine<nearest_cell>(parts.engine, {idle}), parts.motor, parts.pack, parts.gearbox));
  const parallel_hybrid_params<hysteresis_shift> dp{id, parts.body, 500.0, {}, parts.default_gears, {}, {}};
  f(id + "/default", make_parallel_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor,
                                          parts.pack, parts.gearbox));
  f(id + "/default_hawker", make_parallel_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor,
                                                 parts.hawker, parts.gearbox));
}

/// The 1997 Prius, power split: the thesis configuration and the measured parts.
template <class F>
void for_each_power_split(F&& f) {
  {
    const auto engine_data =
        scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json")), 1.5);
    const map_motor mg2(
        scale_torque(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")), 1.0 / 3.0));
    const fixed_efficiency_generator alternator{0.90, 0.98, 1.0};
    power_split_common common;
    common.planetary = {50, 100, 1.0};
    common.final_drive_ratio = 2.15;
    common.initial_soc = 0.70;
    common.engine_max_speed_rad_s = engine_data.speed_rad_s.maxCoeff();
    using car = power_split<map_engine<nearest_cell>, fixed_efficiency_generator, thesis_battery, rules_own_control,
                            thesis_power_split_rules>;
    f("toyota_prius_1997/thesis",
      car({"toyota_prius_1997", vehicles::thesis_body(1200, 0.30, 1.9, 0.0055), 500.0, common, {}, {}, {}},
          map_engine<nearest_cell>(engine_data, {800.0 * units::rpm}), alternator, mg2,
          thesis_battery({324.0, 13.0, 0.28})));
  }
  const engine_map_data engine_data = io::load_engine_map(report::data("maps/advisor_fc_prius_jpn_1p5.json"));
  const map_engine<linear_interp> engine(engine_data, {*engine_data.idle_speed_rad_s});
  motor_map_data mg1_data = io::load_motor_map(report::data("maps/advisor_gc_prius_jpn_mg1.json"));
  mg1_data.electrical_input_W.reset();
  const map_motor mg1(mg1_data);
  const map_motor mg2(io::load_motor_map(report::data("maps/advisor_mc_prius_jpn_mg2.json")));
  const rint_battery pack(io::load_battery_module(report::data("batteries/advisor_ess_nimh6_prius_insight.json")),
                          {40, 1, 25.0});
  vehicle_body body;
  body.mass_kg = 1368;
  body.drag_coefficient = 0.30;
  body.frontal_area_m2 = 1.746;
  body.rolling_coefficient = 0.009;
  body.wheel_radius_m = 0.287;
  power_split_common common;
  common.planetary = {30, 78, 1.0};
  common.final_drive_ratio = 3.93;
  common.final_drive_efficiency = 1.0;
  common.initial_soc = 0.6;
  common.engine_max_speed_rad_s = 4000.0 * units::rpm;
  common.mg1_max_speed_rad_s = 5500.0 * units::rpm;
  best_line_split control;
  control.line = best_efficiency_line(engine);
  f("toyota_prius_1997_measured/default",
    make_power_split_hybrid(power_split_hybrid_params<>{"toyota_prius_1997_measured", body, 700.0, common, control, {}},
                            engine, mg1, mg2, pack));
}

/// The architectures that exist only as compositions of parts.
template <class F>
void for_each_composed(F&& f) {
  f("p2_hybrid_example/default", vehicles::make_p2_hybrid());
  f("two_motor_hybrid_example/default", vehicles::make_two_motor_hybrid());
  f("toyota_mirai_2016/default", vehicles::make_mirai());
}

/// Every example vehicle and variant above.
template <class F>
void for_each_vehicle(F&& f) {
  for_each_conventional(f);
  for_each_cvt(f);
  for_each_series(f);
  for_each_parallel(f);
  for_each_power_split(f);
  for_each_composed(f);
}

}  // namespace bench
