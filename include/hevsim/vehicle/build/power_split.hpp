#pragma once
/// @file
/// The builder's power splits (`power_split_car`): a Toyota-type planetary,
/// the Prius MG1 and MG2 maps scaled, the engine on its best-efficiency line
/// (`best_line_split`); see `detail::power_split_for`.
#include <algorithm>
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/build/map_scaling.hpp>
#include <hevsim/vehicle/build/sizing.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle::detail {

/// A power-split hybrid after the Toyota Hybrid System: planetary with 30
/// sun and 78 ring teeth (the tooth counts of Toyota's and Ford's
/// power-split transaxles), engine on the carrier, MG1 on the sun, MG2 and
/// the final drive on the ring. MG1 is the Prius MG1 map with its torque
/// scaled like the engine's (it must react Ns/(Ns+Nr) of the engine torque,
/// so it keeps the Prius's torque margin); MG2 the Prius MG2 map scaled to
/// the motor's rated power; final drive so that MG2's top speed is reached
/// at the top speed the engine's rated power holds (capped at
/// motor_top_speed_cap_kmh); control: engine on the best-efficiency line
/// (`best_line_split`). Returns the powertrain and the SoC correction's
/// starts (the middle and 3/4 of the window); the assumptions go to `log`.
inline built_vehicle power_split_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                     double acc_W, assumption_log& log) {
  const engine_map_data e = engine_for(s, data_dir, ref, log);
  const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
  const map_motor mg2(motor_for(s, data_dir, ref.split_mg2, log));
  const engine_map_data toyota = io::load_engine_map(data_dir + "/" + ref.split_mg1_engine);
  const double k_mg1 = e.max_torque_Nm.maxCoeff() / toyota.max_torque_Nm.maxCoeff();
  motor_map_data mg1_data = scale_torque(io::load_motor_map(data_dir + "/" + ref.split_mg1), k_mg1);
  mg1_data.electrical_input_W.reset();  // the file's electrical power is lossless: use its efficiency table
  const map_motor mg1(current_machine(std::move(mg1_data), log));
  const rint_battery pack = battery_for(s, data_dir, ref, log, hybrid_nominal_voltage_V, hybrid_soc_min,
                                        hybrid_soc_max, s.motor->rated_power_kW * units::kW);

  power_split_common cm;
  cm.planetary = {30, 78, 1.0};
  cm.final_drive_efficiency = s.final_drive.efficiency.value_or(default_final_drive_efficiency);
  if (!s.final_drive.efficiency)
    log.add({.field = "final_drive.efficiency",
             .what = "final drive: efficiency",
             .value = default_final_drive_efficiency,
             .rule = "planetary lossless"});
  const double p_e = peak_power(e).first;
  const double v =
      std::min(top_speed_mps(body_of(s), p_e * cm.final_drive_efficiency), motor_top_speed_cap_kmh * units::kmh);
  cm.final_drive_ratio = s.final_drive.ratio.value_or(mg2.max_speed() / (v / s.wheel_radius_m));
  if (!s.final_drive.ratio)
    log.add({.field = "final_drive.ratio",
             .what = "final drive: ratio",
             .value = cm.final_drive_ratio,
             .rule = concat("so that MG2 turns its top speed ", fmt(units::to_rpm(mg2.max_speed())), " rpm at ",
                            fmt(v / units::kmh), " km/h"),
             .rule_join = assumption::join::space});
  cm.engine_max_speed_rad_s = e.speed_rad_s[e.speed_rad_s.size() - 1];
  cm.mg1_max_speed_rad_s = mg1.max_speed();
  const double lo = s.battery->soc_min.value_or(hybrid_soc_min), hi = s.battery->soc_max.value_or(hybrid_soc_max),
               w = hi - lo;
  cm.initial_soc = lo + 0.5 * w;
  const double soc_a = cm.initial_soc;
  const double soc_b = lo + 0.75 * w;

  best_line_split ctl;
  ctl.line = best_efficiency_line(engine);
  place_in_window(ctl, lo, hi, p_e);
  log.add({.field = "control",
           .what = "power split: planetary",
           .value = "30/78",
           .rule = concat("MG1 = Prius MG1 map, torque x", fmt(k_mg1),
                          " (as the engine's); engine on the best-efficiency line, on above ",
                          fmt(ctl.engine_on_W / 1000.0), " kW and off below ", fmt(ctl.engine_off_W / 1000.0),
                          " kW of demand (1/6 and 1/12 of rated power), SoC target ", fmt(ctl.soc_target), " (low ",
                          fmt(ctl.soc_low), ", high ", fmt(ctl.soc_high), "), charge gain ", fmt(p_e / 1000.0),
                          " kW per unit SoC; fuel economy SoC-corrected from starts at ", fmt(soc_a), " and ",
                          fmt(soc_b)),
           .rule_join = assumption::join::comma});
  return built_vehicle{make_power_split_hybrid(power_split_hybrid_params<thermal_warm_up>{s.id, body_of(s), acc_W, cm,
                                                                                          ctl, warm_up_for(e, log)},
                                               engine, mg1, mg2, pack),
                       {},
                       1.0,
                       soc_a,
                       soc_b,
                       {}};
}

}  // namespace hevsim::vehicle::detail
