#pragma once
// The thesis variants of support/vehicles.hpp's vehicles: the same numbers
// in the thesis's hand-written powertrains (<hevsim/thesis.hpp>), with the
// thesis's shift thresholds, nearest-cell maps and rule sets.
#include <hevsim/thesis.hpp>

#include "support/vehicles.hpp"

namespace hevsim_test {

using conv_manual_thesis = conventional<map_engine<nearest_cell>, manual_gearbox_5, thesis_shift,
                                        thesis_conventional_rules>;
using conv_cvt_thesis =
    conventional<map_engine<nearest_cell>, pushbelt_cvt, thesis_cvt_ratio, thesis_conventional_rules>;
using series_thesis = series<map_engine<nearest_cell>, thesis_battery, manual_gearbox_5, thesis_shift, thermostat,
                             thesis_series_rules>;
using parallel_thesis = parallel<map_engine<nearest_cell>, thesis_battery, manual_gearbox_5, thesis_shift,
                                 semi_load_following, thesis_parallel_rules>;
using split_thesis = power_split<map_engine<nearest_cell>, fixed_efficiency_generator, thesis_battery,
                                 rules_own_control, thesis_power_split_rules>;

namespace detail_vehicles {

/// The thesis shift with the code's manual thresholds (§4.3).
inline thesis_shift thesis_manual_shift(double torque_ref_Nm) {
  thesis_shift s;
  s.torque_ref_Nm = torque_ref_Nm;
  s.overspeed_rpm = 6000.0;
  s.k_high = 0.8;
  s.k_low = 0.7;
  return s;
}

/// A FutureCar in the thesis powertrain PT (its `Common` parameters at
/// their defaults): the thesis pack and the thesis shift.
template <class PT, class Common>
PT thesis_futurecar(const char* id, const vehicle_knobs& k) {
  const auto [motor, tmax, d] = futurecar(k);
  Common common;
  common.initial_soc = k.initial_soc;
  const typename PT::params p{id, k.body, k.accessory_W, common, thesis_manual_shift(tmax), {}, {}, {}};
  return PT(p, typename PT::engine_type(d, {idle}), motor, thesis_pack(0.52, k), manual(tmax, k));
}

}  // namespace detail_vehicles

// ---------------------------------------------------------------------------
// Builders: the base vehicles and knobs of support/vehicles.hpp.
// ---------------------------------------------------------------------------

/// The Passat TDI (passat_knobs).
template <>
inline conv_manual_thesis make_conv_manual<conv_manual_thesis>(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const engine_map_data d = scale_displacement(shared_vehicle_data().tdi, 1.9 * k.engine_scale);
  const conv_manual_thesis::params p{"passat", k.body, k.accessory_W, thesis_manual_shift(d.torque_Nm.maxCoeff()), {}, {}};
  return conv_manual_thesis(p, conv_manual_thesis::engine_type(d, {idle}), manual(d.torque_Nm.maxCoeff(), k));
}

/// The Saturn SL with the push-belt CVT (saturn_knobs).
inline conv_cvt_thesis make_conv_cvt_thesis(const vehicle_knobs& k) {
  const engine_map_data d = scale_displacement(shared_vehicle_data().saturn, 1.9 * k.engine_scale);
  thesis_cvt_ratio ratio;
  ratio.torque_ref_Nm = d.torque_Nm.maxCoeff();
  return {{"saturn_cvt", k.body, k.accessory_W, ratio, {}, {}}, map_engine<nearest_cell>(d, {detail_vehicles::idle}),
          pushbelt_cvt(shared_vehicle_data().justy, {})};
}

/// The FutureCar 1997 (futurecar97_knobs).
template <>
inline series_thesis make_series<series_thesis>(const vehicle_knobs& k) {
  return detail_vehicles::thesis_futurecar<series_thesis, series_common>("futurecar97", k);
}

/// The FutureCar 1998 with the thesis pack (futurecar98_knobs).
template <>
inline parallel_thesis make_parallel<parallel_thesis>(const vehicle_knobs& k) {
  return detail_vehicles::thesis_futurecar<parallel_thesis, parallel_common>("futurecar98", k);
}

/// 1997 Toyota Prius in the thesis configuration: 1200 kg, Cd 0.30, A 1.9 m², μ 0.0055, Saturn map at 1.5 L,
/// UQM map ÷ 3 as MG2, the thesis alternator as MG1, thesis pack with 0.28 Ω.
inline vehicle_knobs prius_thesis_knobs() { return {body(1200, 0.30, 1.9, 0.0055)}; }

inline split_thesis make_split_thesis(const vehicle_knobs& k) {
  const vehicle_data& v = shared_vehicle_data();
  const engine_map_data d = scale_displacement(v.saturn, 1.5 * k.engine_scale);
  power_split_common common;
  common.planetary = {50, 100, 1.0};
  common.final_drive_ratio = 2.15 * k.final_drive_scale;
  common.initial_soc = k.initial_soc;
  common.engine_max_speed_rad_s = d.speed_rad_s.maxCoeff();
  return {{"prius_thesis", k.body, k.accessory_W, common, {}, {}, {}},
          map_engine<nearest_cell>(d, {detail_vehicles::idle}), fixed_efficiency_generator{0.90, 0.98, 1.0},
          map_motor(scale_torque(v.uqm, k.motor_scale / 3.0)), detail_vehicles::thesis_pack(0.28, k)};
}

}  // namespace hevsim_test
