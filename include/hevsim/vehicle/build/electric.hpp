#pragma once
/// @file
/// The builder's battery EVs (`electric_car`): the reference motor scaled, a
/// Rint pack, a single-speed box whose final drive puts the motor's top speed
/// at the top speed (capped at motor_top_speed_cap_kmh), each cycle from the
/// middle of the SoC window.
#include <algorithm>
#include <string>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/electric.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/build/map_scaling.hpp>
#include <hevsim/vehicle/build/sizing.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle::detail {

/// The battery EV for the spec (architecture::battery_electric): pack by
/// default at ev_nominal_voltage_V in the window ev_soc_min to ev_soc_max,
/// the regeneration limit the smaller of motor and pack power, the charger
/// default_charger_efficiency unless given. Returns the powertrain and the
/// charger efficiency; the assumptions go to `log`.
inline built_vehicle electric_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                  double acc_W, const vehicle_body& body, assumption_log& log) {
  const map_motor motor(motor_for(s, data_dir, ref.motor, log));
  const rint_battery pack = battery_for(s, data_dir, ref, log, ev_nominal_voltage_V, ev_soc_min, ev_soc_max,
                                        s.motor->rated_power_kW * units::kW);
  const driveline dl = driveline_for(s, gearbox_kind::single_speed, motor.max_speed(),
                                     s.motor->rated_power_kW * units::kW,
                                     motor_top_speed_cap_kmh * units::kmh, false, log);
  electric_vehicle_params<least_power_gear> ep{s.id, body, acc_W};
  ep.motor_ratio = 1.0;
  ep.regen_limit_W = std::min(s.motor->rated_power_kW, s.battery->max_power_kW.value_or(1e9)) * units::kW;
  // SAE J1634's multi-cycle test drives a full pack empty, so its energy per
  // cycle is that of the window's middle, not of a full pack (whose
  // charge limit blocks regeneration on the first cycles only).
  ep.initial_soc = 0.5 * (s.battery->soc_min.value_or(ev_soc_min) + s.battery->soc_max.value_or(ev_soc_max));
  ep.shift = least_power_gear{1.0};
  const double charger_efficiency = s.battery->charger_efficiency.value_or(default_charger_efficiency);
  if (!s.battery->charger_efficiency)
    log.add({.field = "battery.charger_efficiency",
             .what = "battery: charger efficiency",
             .value = default_charger_efficiency,
             .rule = "wall to battery"});
  log.add({.field = "initial_soc",
           .what = "EV: each cycle from the middle of the SoC window",
           .rule = concat("(", fmt(ep.initial_soc),
                          ", the average of a multi-cycle test from full to empty); consumption = battery "
                          "energy drawn / charger efficiency"),
           .rule_join = assumption::join::space});
  return built_vehicle{make_electric_vehicle(
                           ep, motor, pack,
                           make_gearbox<1>(dl.ratios, dl.gear_efficiency, dl.final_drive, dl.final_drive_efficiency)),
                       {},
                       charger_efficiency,
                       0.0,
                       0.0,
                       {}};
}

}  // namespace hevsim::vehicle::detail
