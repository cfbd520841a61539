#pragma once
// The thesis variants of the example vehicles as the benchmarks run them:
// the thesis's hand-written powertrains (<hevsim/thesis.hpp>), each built
// as its example program builds it, and every example vehicle and variant
// in one list (for_each_vehicle), handed to a callback as (name, powertrain).
#include <string>

#include <hevsim/thesis.hpp>

#include "vehicles.hpp"

namespace bench {

/// The Saturn SL with the push-belt CVT, thesis variant.
inline auto thesis_saturn_cvt() {
  const saturn_cvt_parts parts;
  thesis_cvt_ratio thesis_ratio;
  thesis_ratio.torque_ref_Nm = parts.engine.torque_Nm.maxCoeff();
  using cvt_t = conventional<map_engine<nearest_cell>, pushbelt_cvt, thesis_cvt_ratio, thesis_conventional_rules>;
  return cvt_t({parts.spec.id, parts.spec.body, 500.0, thesis_ratio, {}, {}},
               map_engine<nearest_cell>(parts.engine, {800.0 * units::rpm}), parts.cvt);
}

/// The 1997 FutureCar, series hybrid, thesis variant.
inline auto thesis_futurecar97() {
  const futurecar97_parts parts;
  const thesis_shift shift = vehicles::thesis_shift_for(vehicles::box::manual5, parts.tmax);
  using thesis_car =
      vehicles::futurecar97<map_engine<nearest_cell>, thesis_battery, thesis_shift, thermostat, thesis_series_rules>;
  return thesis_car({"wvu_futurecar_1997", parts.body, 500.0, {}, shift, {}, {}, {}},
                    map_engine<nearest_cell>(parts.engine, {800.0 * units::rpm}), parts.motor, parts.pack,
                    parts.gearbox);
}

/// The 1998 FutureCar, parallel hybrid, thesis variant.
inline auto thesis_futurecar98() {
  const auto parts = vehicles::futurecar98();
  using thesis_car = parallel<map_engine<nearest_cell>, thesis_battery, manual_gearbox_5, thesis_shift,
                              semi_load_following, thesis_parallel_rules>;
  return thesis_car({"wvu_futurecar_1998", parts.body, 500.0, {}, parts.thesis_gears, {}, {}, {}},
                    map_engine<nearest_cell>(parts.engine, {800.0 * units::rpm}), parts.motor, parts.pack,
                    parts.gearbox);
}

/// The 1997 Prius in the thesis configuration, power split.
inline auto thesis_prius() {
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
  return car({"toyota_prius_1997", vehicles::thesis_body(1200, 0.30, 1.9, 0.0055), 500.0, common, {}, {}, {}},
             map_engine<nearest_cell>(engine_data, {800.0 * units::rpm}), alternator, mg2,
             thesis_battery({324.0, 13.0, 0.28}));
}

/// Every example vehicle and variant, thesis variant first where there is
/// one (as the example programs report them).
template <class F>
void for_each_vehicle(F&& f) {
  for_each_conventional_spec([&](const vehicles::conventional_spec& spec, const engine_map_data& data, auto gearbox) {
    using T = vehicles::thesis_conventional<decltype(gearbox)>;
    const double tmax = data.torque_Nm.maxCoeff();
    typename T::params tp{spec.id, spec.body, 500.0, vehicles::thesis_shift_for(spec.gearbox, tmax), {}, {}};
    f(std::string(spec.id) + "/thesis", T(tp, map_engine<nearest_cell>(data, {800.0 * units::rpm}), gearbox));
    f(std::string(spec.id) + "/default", default_conventional(spec, data, gearbox));
  });
  f("saturn_sl_1996_cvt/thesis", thesis_saturn_cvt());
  for_each_cvt(f);
  f("wvu_futurecar_1997/thesis", thesis_futurecar97());
  for_each_series(f);
  f("wvu_futurecar_1998/thesis", thesis_futurecar98());
  for_each_parallel(f);
  f("toyota_prius_1997/thesis", thesis_prius());
  for_each_power_split(f);
  for_each_composed(f);
}

}  // namespace bench
