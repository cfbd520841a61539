#pragma once
/// @file
/// The builder's conventional cars: a stepped box (`conventional_car<N>`,
/// with a torque converter for automatics) or a CVT (`cvt_car`), the engine
/// warmed up by a temperature state, the gearbox's drag and mesh losses
/// CO2MPAS's (or the spec's efficiency), fuel cut-off in overrun, and a shift
/// schedule that follows the gearing (`top_gear_min_speed_kmh`).
#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/torque_converter.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/build/map_scaling.hpp>
#include <hevsim/vehicle/build/sizing.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle::detail {

/// The CVT car for the spec: a drag_cvt spanning the driveline's [low,
/// overdrive] ratios with losses `gl`, its ratio on the engine's
/// best-efficiency line but never below the lock-up speed when driving,
/// behind the converter (lock-up above cvt_lockup_min_kmh and
/// cvt_lockup_min_rpm).
inline cvt_car cvt_car_for(const vehicle_spec& s, const map_engine<linear_interp>& engine, const driveline& dl,
                           const gearbox_loss_constants& gl, const torque_converter& converter,
                           const thermal_warm_up& warm, double acc_W, const vehicle_body& body) {
  if (dl.ratios.size() != 2 || !(dl.ratios[0] > dl.ratios[1]))
    throw data_error(concat(s.file, ": field 'gearbox.ratios': a cvt needs its lowest and highest ratio, [low gear, ",
                            "overdrive], first larger; has ", dl.ratios.size(), " values"));
  drag_cvt::params cp;
  cp.final_drive_ratio = dl.final_drive;
  cp.ratio_min = dl.ratios[1];
  cp.ratio_max = dl.ratios[0];
  cp.efficiency = gl.mesh_efficiency * dl.final_drive_efficiency;
  cp.spin_Nm = gl.spin_Nm;
  cp.spin_Nm_per_rpm = gl.spin_Nm_per_rpm;
  parts::converter_coupling tc{converter, cvt_lockup_min_kmh * units::kmh, cvt_lockup_min_rpm,
                               converter_stalled_at_rest ? engine.idle_speed() : 0.0};
  using T = parts::cvt_transmission<best_efficiency_ratio, drag_cvt>;
  return cvt_car({s.id, body, 0.0}, parts::wheels{},
                 parts::chain<T, parts::converter_coupling>(
                     T{drag_cvt(cp), best_efficiency_ratio(engine, cvt_lockup_min_rpm * units::rpm)}, tc),
                 parts::engine_drive<map_engine<linear_interp>, thermal_warm_up>{
                     engine, acc_W, warm, engine_fuel_cut_min_rpm * units::rpm},
                 parts::no_bus{}, parts::no_control{});
}

/// The conventional car for the spec (architecture::conventional): the
/// engine's reference map scaled, the driveline with the drag and mesh loss
/// model (default box: automatic), a converter for automatics and CVTs.
/// Returns the powertrain; the assumptions go to `log`.
inline built_vehicle conventional_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                      double acc_W, const vehicle_body& body, assumption_log& log) {
  using join = assumption::join;
  const engine_map_data e = engine_for(s, data_dir, ref, log);
  const auto [p, w_peak] = peak_power(e);
  const driveline dl = driveline_for(s, gearbox_kind::automatic, w_peak, p, 1e9, true, log, true);
  const gearbox_kind kind = s.gearbox_given ? s.gearbox.kind : gearbox_kind::automatic;
  const bool cvt = kind == gearbox_kind::cvt;
  // Current automatics and CVTs start through a converter; manuals and dual-clutch boxes do not.
  const bool automatic = kind == gearbox_kind::automatic || cvt;
  const double t_max = e.max_torque_Nm.maxCoeff();
  std::optional<torque_converter> converter;
  if (automatic) converter = generic_torque_converter(t_max);
  const parts::lockup_schedule lockup{};
  const thermal_warm_up warm = warm_up_for(e, log);
  // CO2MPAS's constants for boxes without a converter are the ones it applies to CVTs.
  const gearbox_loss_constants gl = gearbox_losses_for(s, t_max, automatic && !cvt);
  const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
  // The schedule's engine speeds follow the gearing (top_gear_min_speed_kmh).
  const double shift_up_rpm =
      std::max(alpha_upshift_min_rpm, units::to_rpm(top_gear_min_speed_kmh * units::kmh / s.wheel_radius_m *
                                                    dl.final_drive * dl.ratios.back()));
  std::optional<built_powertrain> pt;
  if (cvt) {
    pt = cvt_car_for(s, engine, dl, gl, *converter, warm, acc_W, body);
  } else {
    pt = by_gear_count(
        dl.ratios.size(),
        [&](auto n) -> built_powertrain {
          constexpr std::size_t N = decltype(n)::value;
          conventional_vehicle_params<hysteresis_shift, thermal_warm_up> pp{s.id, body, acc_W, {}, warm};
          pp.shift.overspeed_rpm = units::to_rpm(e.speed_rad_s[e.speed_rad_s.size() - 1]);
          pp.shift.up_rpm = shift_up_rpm;
          pp.shift.down_rpm = alpha_downshift_rpm;
          return make_geared_conventional_vehicle(
              pp, engine, make_loss_gearbox<N>(dl.ratios, gl, dl.final_drive, dl.final_drive_efficiency), converter,
              lockup, engine_fuel_cut_min_rpm * units::rpm, converter_stalled_at_rest);
        },
        s, supported_gear_counts{});
  }
  if (s.gearbox.efficiency) {
    log.add({.field = "gearbox.efficiency",
             .what = "gearbox: efficiency",
             .value = *s.gearbox.efficiency,
             .rule = "in every gear as given, no drag",
             .rule_join = join::space});
  } else {
    log.add({.field = "gearbox.losses",
             .what = "gearbox: drag",
             .value = gl.spin_Nm,
             .unit = "N*m",
             .rule = concat("+ ", fmt(gl.spin_Nm_per_rpm * 1000.0), " N*m per 1000 rpm, mesh efficiency ",
                            fmt(gl.mesh_efficiency), " (CO2MPAS hot constants for ", fmt(t_max), " N*m peak torque, ",
                            automatic && !cvt ? "with" : "without", " a torque converter",
                            cvt ? ", which CO2MPAS applies to CVTs" : "", ")"),
             .rule_join = join::space});
  }
  if (converter)
    log.add({.field = "torque_converter",
             .what = "torque converter: K at stall",
             .value = converter->k_stall_rpm_per_sqrt_Nm,
             .unit = "rpm/sqrt(N*m)",
             .rule = concat("(peak torque absorbed at ", fmt(converter_stall_rpm_at_peak_torque),
                            " rpm), CO2MPAS curve; lock-up ",
                            cvt ? concat("above ", fmt(cvt_lockup_min_kmh), " km/h and ")
                                : concat("from gear ", lockup.from_gear, " "),
                            "above ", fmt(lockup.min_rpm), " rpm"),
             .rule_join = join::space});
  log.add({.field = "engine.fuel_cut_min_rpm",
           .what = "fuel cut-off in overrun down to",
           .value = engine_fuel_cut_min_rpm,
           .unit = "rpm"});
  if (cvt)
    log.add({.field = "cvt.ratio",
             .what = "ratio: the engine on its best-efficiency line for the demanded power, never below",
             .value = cvt_lockup_min_rpm,
             .unit = "rpm",
             .rule = "(the lock-up speed) when driving, within the CVT's range",
             .rule_join = join::space});
  else
    log.add({.field = "shift",
             .what = "shift: hysteresis schedule, top gear from",
             .value = top_gear_min_speed_kmh,
             .unit = "km/h",
             .rule = concat("(up from ", fmt(shift_up_rpm), " rpm, at least ", fmt(alpha_upshift_min_rpm),
                            "; down below ", fmt(alpha_downshift_rpm), " rpm), start-stop not modelled"),
             .rule_join = join::space});
  if (converter && !converter_stalled_at_rest)
    log.add({.field = "torque_converter.at_rest",
             .what = "at rest the converter is decoupled",
             .rule = "neutral idle"});
  return built_vehicle{std::move(*pt), {}, 1.0, 0.0, 0.0, {}};
}

}  // namespace hevsim::vehicle::detail
