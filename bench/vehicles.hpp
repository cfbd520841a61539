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

/// Calls `f(spec, data, gearbox)` for each of the six conventional vehicles:
/// its spec, its map scaled to its displacement and its gearbox, as
/// vehicles::run_conventional builds them.
template <class F>
void for_each_conventional_spec(F&& f) {
  for (const auto& spec : vehicles::thesis_conventional_vehicles()) {
    const engine_map_data data = scale_displacement(
        io::load_engine_map(report::data(std::string("maps/") + spec.engine_map)), spec.displacement_L);
    const double tmax = data.torque_Nm.maxCoeff();
    if (spec.gearbox == vehicles::box::manual5) f(spec, data, thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8));
    else f(spec, data, thesis_automatic_gearbox());
  }
}

/// One conventional vehicle's default variant (as vehicles::run_conventional builds it).
template <class G>
vehicles::default_conventional<G> default_conventional(const vehicles::conventional_spec& spec,
                                                       const engine_map_data& data, const G& gearbox) {
  conventional_vehicle_params<hysteresis_shift> dp{spec.id, spec.body, 500.0, {}, {}};
  dp.shift.overspeed_rpm = units::to_rpm(data.speed_rad_s[data.speed_rad_s.size() - 1]);
  return make_conventional_vehicle(dp, map_engine<linear_interp>(data, {800.0 * units::rpm}), gearbox);
}

/// The default-variant Passat TDI as vehicles::run_conventional builds it:
/// the baselines in cycle_bench.cpp are checked against this one.
inline vehicles::default_conventional<manual_gearbox_5> default_passat() {
  const auto spec = vehicles::thesis_conventional_vehicles()[0];
  const engine_map_data data = scale_displacement(
      io::load_engine_map(report::data(std::string("maps/") + spec.engine_map)), spec.displacement_L);
  const double tmax = data.torque_Nm.maxCoeff();
  return default_conventional(spec, data, thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8));
}

/// The Saturn SL's map and the Subaru Justy push-belt CVT (examples/saturn_transmissions.cpp).
struct saturn_cvt_parts {
  vehicles::conventional_spec spec = vehicles::thesis_conventional_vehicles()[2];
  engine_map_data engine = io::load_engine_map(report::data(std::string("maps/") + spec.engine_map));
  pushbelt_cvt cvt = pushbelt_cvt(io::load_cvt_map(report::data("maps/advisor_tx_cvt50_subaru_justy_ecvt.json")), {});
};

/// The Saturn SL with the push-belt CVT, default variant.
template <class F>
void for_each_cvt(F&& f) {
  const saturn_cvt_parts parts;
  const map_engine<linear_interp> engine(parts.engine, {800.0 * units::rpm});
  f("saturn_sl_1996_cvt/default",
    make_conventional_vehicle(conventional_vehicle_params<best_efficiency_ratio>{parts.spec.id, parts.spec.body, 500.0,
                                                                                 best_efficiency_ratio(engine), {}},
                              engine, parts.cvt));
}

/// The 1997 FutureCar's parts (examples/wvu_futurecar_1997.cpp).
struct futurecar97_parts {
  engine_map_data engine =
      scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json")), 1.6);
  map_motor motor = map_motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  thesis_battery pack = thesis_battery({324.0, 13.0, 0.52});
  rint_battery hawker =
      rint_battery(io::load_battery_module(report::data("batteries/advisor_ess_pb12_hawker_genesis_12ah.json")),
                   {27, 1, 22.0});
  vehicle_body body = vehicles::thesis_body(1800, 0.30, 2.05, 0.005);
  double tmax = motor.map_torque_max();
  manual_gearbox_5 gearbox = thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);
};

/// The 1997 FutureCar, series hybrid: default and Hawker-pack variants.
template <class F>
void for_each_series(F&& f) {
  const futurecar97_parts parts;
  const double idle = 800.0 * units::rpm;
  const least_power_gear gears{series_common{}.motor_ratio};
  const std::string id = "wvu_futurecar_1997";
  const series_hybrid_params<least_power_gear> dp{id, parts.body, 500.0, {}, gears, {}, {}};
  f(id + "/default", make_series_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor, parts.pack,
                                        parts.gearbox));
  f(id + "/default_hawker", make_series_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor,
                                               parts.hawker, parts.gearbox));
}

/// The 1998 FutureCar, parallel hybrid: default and Hawker-pack variants.
template <class F>
void for_each_parallel(F&& f) {
  const auto parts = vehicles::futurecar98();
  const double idle = 800.0 * units::rpm;
  const std::string id = "wvu_futurecar_1998";
  const parallel_hybrid_params<hysteresis_shift> dp{id, parts.body, 500.0, {}, parts.default_gears, {}, {}};
  f(id + "/default", make_parallel_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor,
                                          parts.pack, parts.gearbox));
  f(id + "/default_hawker", make_parallel_hybrid(dp, map_engine<linear_interp>(parts.engine, {idle}), parts.motor,
                                                 parts.hawker, parts.gearbox));
}

/// The 1997 Prius from its measured parts, power split.
template <class F>
void for_each_power_split(F&& f) {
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
  const std::string d = report::data_dir();
  f("p0_mild_hybrid_example/default", vehicles::make_p0_mild_hybrid(d));
  f("p1_hybrid_example/default", vehicles::make_p1_hybrid(d));
  f("p2_hybrid_example/default", vehicles::make_p2_hybrid());
  f("p3_hybrid_example/default", vehicles::make_p3_hybrid(d));
  f("p2_p4_plug_in_example/default", vehicles::make_p2_p4_plug_in(d));
  f("split_p4_hybrid_example/default", vehicles::make_split_p4_hybrid(d));
  f("series_ucap_hybrid_example/default", vehicles::make_series_ucap_hybrid(d));
  f("two_motor_hybrid_example/default", vehicles::make_two_motor_hybrid());
  f("toyota_mirai_2016/default", vehicles::make_mirai());
}

}  // namespace bench
