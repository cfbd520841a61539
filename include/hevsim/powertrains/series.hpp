#pragma once
/// @file
/// The series hybrid as a composition of parts: engine → generator →
/// electric bus ← battery; bus → motor → (ratio) → stepped gearbox → final
/// drive → wheels, accessories on the bus. `series_hybrid`: wheels and
/// brakes → stepped gearbox with its final drive and shift policy
/// (least_power_gear: the gear that draws the least electrical power) → the
/// motor ratio → the measured motor map within its torque envelope → the
/// bus with the accessories, an engine-generator set under the thermostat,
/// and the battery. The thesis's hand-written series hybrid and its rule
/// set are in thesis/series.hpp.
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/electric_machine.hpp>
#include <hevsim/parts/genset.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hevsim {

/// Parameters shared by `series_hybrid` and the thesis's `series` (thesis/series.hpp).
struct series_common {
  double motor_ratio = 1.65;          ///< motor speed / gearbox input speed
  double regen_limit_W = 10000.0;     ///< largest braking power the wheels hand back, W
  double engine_power_W = 16000.0;    ///< thermostat set point, W
  double engine_speed_rad_s = 2300.0 * units::rpm;  ///< set-point speed
  double initial_soc = 0.80;
  fixed_efficiency_generator generator{};
};

/// The default series hybrid as a composition of parts.
template <class Engine, Battery B, Gearbox G, class Shift, ColdStartModel ColdStart = linear_cold_start,
          AccelerationScheme Accel = five_point_acceleration>
using series_hybrid =
    parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<G, Shift>, parts::fixed_ratio>,
                    parts::electric_machine<map_motor>,
                    parts::dc_bus<B, parts::bus_accessories, parts::genset<Engine, fixed_efficiency_generator, ColdStart>>,
                    parts::thermostat_control, Accel>;

/// The numbers a `series_hybrid` is built from: those of a `series`, less
/// the rule set (the thesis vehicles keep one set for both variants).
template <class Shift, ColdStartModel ColdStart = linear_cold_start>
struct series_hybrid_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the electric bus, W; >= 0
  series_common common{};
  Shift shift{};
  thermostat controller{};
  ColdStart cold_start{};
};

/// Builds a `series_hybrid` part by part.
/// @throws data_error if a parameter is out of range.
template <class Engine, Battery B, Gearbox G, class Shift, ColdStartModel ColdStart = linear_cold_start,
          AccelerationScheme Accel = five_point_acceleration>
[[nodiscard]] series_hybrid<Engine, B, G, Shift, ColdStart, Accel> make_series_hybrid(
    const series_hybrid_params<Shift, ColdStart>& p, Engine engine, map_motor motor, B battery, G gearbox) {
  const series_common& cm = p.common;
  gearbox.validate(units::to_rpm(motor.max_speed()));
  return {{p.vehicle_id, p.body, cm.initial_soc},
          parts::wheels{cm.regen_limit_W},
          parts::chain(parts::stepped_transmission<G, Shift>{gearbox, p.shift}, parts::fixed_ratio{cm.motor_ratio}),
          parts::electric_machine<map_motor>{std::move(motor)},
          parts::dc_bus(std::move(battery), parts::bus_accessories{p.accessory_W},
                        parts::genset<Engine, fixed_efficiency_generator, ColdStart>{std::move(engine), cm.generator,
                                                                                      p.cold_start}),
          parts::thermostat_control{p.controller, cm.engine_power_W, cm.engine_speed_rad_s}};
}

}  // namespace hevsim
