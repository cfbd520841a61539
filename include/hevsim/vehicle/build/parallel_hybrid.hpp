#pragma once
/// @file
/// The builder's parallel hybrids (`parallel_car<N>`): the engine's reference
/// map scaled, the motor on the engine shaft, a Rint pack, a stepped box with
/// CO2MPAS's drag and mesh losses (the coupler's clutch launches, no
/// converter), and `parts::efficient_parallel_control` (engine off at rest,
/// braking and at low request, never below its best-efficiency torque when
/// running), its levels placed in the SoC window and its powers scaled to the
/// engine as the power split's.
#include <algorithm>
#include <cstddef>
#include <string>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/build/map_scaling.hpp>
#include <hevsim/vehicle/build/sizing.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle::detail {

/// The parallel hybrid for the spec (architecture::parallel_hybrid): pack by
/// default at hybrid_nominal_voltage_V in the window hybrid_soc_min to
/// hybrid_soc_max, the motor's top speed at the engine's, the regeneration
/// limit the smaller of motor and pack power. Returns the powertrain and the
/// SoC correction's starts (the middle and 3/4 of the window); the
/// assumptions go to `log`.
///
/// Known defect, kept (mending it changes results): the driveline is made
/// without the loss model (`driveline_for(..., 1e9, true, log)`, no
/// `loss_model`), while the box gets CO2MPAS's drag and mesh losses
/// (`gearbox_losses_for`). So the final drive is default_final_drive_efficiency
/// (0.97) on top of those losses, whatever the driven axles (a conventional
/// car's: 1, or 0.98 with two), the final-drive ratio is sized on the generic
/// gear efficiency, and the notes say "gearbox: efficiency 0.94 in every gear"
/// (0.97 for a manual), an efficiency the box does not use.
inline built_vehicle parallel_hybrid_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                         double acc_W, const vehicle_body& body, assumption_log& log) {
  const engine_map_data e = engine_for(s, data_dir, ref, log);
  const thermal_warm_up warm = warm_up_for(e, log);
  const map_motor motor(motor_for(s, data_dir, ref.motor, log));
  const rint_battery pack = battery_for(s, data_dir, ref, log, hybrid_nominal_voltage_V, hybrid_soc_min,
                                        hybrid_soc_max, s.motor->rated_power_kW * units::kW);
  const auto [p, w_peak] = peak_power(e);
  const driveline dl = driveline_for(s, gearbox_kind::automatic, w_peak, p, 1e9, true, log);
  const double engine_top = e.speed_rad_s[e.speed_rad_s.size() - 1];
  parallel_common cm;
  cm.motor_ratio = motor.max_speed() / engine_top;
  cm.regen_limit_W = std::min(s.motor->rated_power_kW, s.battery->max_power_kW.value_or(1e9)) * units::kW;
  const double lo = s.battery->soc_min.value_or(hybrid_soc_min), hi = s.battery->soc_max.value_or(hybrid_soc_max),
               w = hi - lo;
  const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
  // The box's drag and mesh losses as a conventional car's without a converter (the coupler's clutch launches).
  const gearbox_loss_constants gl = gearbox_losses_for(s, e.max_torque_Nm.maxCoeff(), false);
  parts::efficient_parallel_control ctl;
  place_in_window(ctl, lo, hi, p);
  ctl.best_torque = best_torque_curve(engine);
  cm.initial_soc = ctl.soc_target;
  const double soc_a = cm.initial_soc;
  const double soc_b = lo + 0.75 * w;
  log.add({.field = "control",
           .what = "control: engine efficient",
           .rule = concat("(off at rest, braking and below ", fmt(ctl.engine_off_W / units::kW),
                          " kW of request, on above ", fmt(ctl.engine_on_W / units::kW),
                          " kW, never below its best-efficiency torque), SoC target ", fmt(ctl.soc_target), " (low ",
                          fmt(ctl.soc_low), ", high ", fmt(ctl.soc_high), "), charge gain ", fmt(p / units::kW),
                          " kW per unit SoC; motor on the engine shaft at ratio ", fmt(cm.motor_ratio),
                          "; fuel economy SoC-corrected from starts at ", fmt(soc_a), " and ", fmt(soc_b)),
           .rule_join = assumption::join::space});
  built_powertrain pt = by_gear_count(
      dl.ratios.size(),
      [&](auto n) -> built_powertrain {
        constexpr std::size_t N = decltype(n)::value;
        parallel_hybrid_params<hysteresis_shift, parts::efficient_parallel_control, thermal_warm_up> pp{
            s.id, body, acc_W, cm, {}, ctl, warm};
        pp.shift.overspeed_rpm = units::to_rpm(engine_top);
        return make_parallel_hybrid(pp, engine, motor, pack,
                                    make_loss_gearbox<N>(dl.ratios, gl, dl.final_drive, dl.final_drive_efficiency));
      },
      s, supported_gear_counts{});
  return built_vehicle{std::move(pt), {}, 1.0, soc_a, soc_b, {}};
}

}  // namespace hevsim::vehicle::detail
