#pragma once
/// @file
/// The parallel hybrid as a composition of parts: engine and motor on one
/// shaft ahead of a stepped gearbox (the motor through a torque coupler of
/// ratio `motor_ratio`), a launch clutch that slips below a minimum shaft
/// speed, the battery on the bus with the accessories. `parallel_hybrid`:
/// wheels and brakes (regeneration limits) → stepped gearbox → launch clutch
/// → the machine "motor" on the shaft, balancing → the engine on the same
/// shaft (`engine_source` with no clutch between, at the manager's power
/// within its full-load curve) → the bus with the accessories and the
/// battery; the manager a rule names (parts::parallel_manager: the
/// thesis's semi-load-following rule by default, or
/// efficient_parallel_control). No drive code of its own: what
/// parts/coupler_drive.hpp once wrote by hand is these parts.
/// The thesis's hand-written parallel hybrid and its rule set are in
/// thesis/parallel.hpp.
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/clutch.hpp>
#include <hevsim/parts/engine_source.hpp>
#include <hevsim/parts/shaft_machine.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hevsim {

/// Parameters shared by `parallel_hybrid` and the thesis's `parallel` (thesis/parallel.hpp).
struct parallel_common {
  double motor_ratio = 1.65;            ///< motor speed / shaft speed
  double regen_limit_W = 35000.0;       ///< largest braking power handed back at the wheels, W
  double regen_min_speed_mps = 5.0;     ///< no regeneration below this vehicle speed
  double min_shaft_speed_rad_s = 1000.0 * units::rpm;  ///< below it the clutch slips
  double initial_soc = 0.70;
};

/// The default parallel hybrid as a composition of parts.
template <class Engine, Battery B, Gearbox G, class Shift, class Rule = semi_load_following,
          EngineColdStart ColdStart = linear_cold_start, AccelerationScheme Accel = five_point_acceleration>
using parallel_hybrid =
    parts::composed<parts::wheels,
                    parts::chain<parts::stepped_transmission<G, Shift>, parts::launch_clutch,
                                 parts::shaft_machine<"motor", map_motor>>,
                    parts::engine_source<Engine, ColdStart>, parts::dc_bus<B, parts::bus_accessories>,
                    parts::parallel_manager<Rule>, Accel>;

/// The numbers a `parallel_hybrid` is built from: those of a `parallel`,
/// less the rule set.
template <class Shift, class Rule = semi_load_following, EngineColdStart ColdStart = linear_cold_start>
struct parallel_hybrid_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the electric bus, W; >= 0
  parallel_common common{};
  Shift shift{};
  Rule controller{};
  ColdStart cold_start{};
};

/// Builds a `parallel_hybrid` part by part.
/// @throws data_error if a parameter is out of range.
template <AccelerationScheme Accel = five_point_acceleration, class Engine, Battery B, Gearbox G, class Shift,
          class Rule, EngineColdStart ColdStart>
[[nodiscard]] parallel_hybrid<Engine, B, G, Shift, Rule, ColdStart, Accel> make_parallel_hybrid(
    const parallel_hybrid_params<Shift, Rule, ColdStart>& p, Engine engine, map_motor motor, B battery, G gearbox) {
  const parallel_common& cm = p.common;
  gearbox.validate(units::to_rpm(motor.max_speed()));
  return {{p.vehicle_id, p.body, cm.initial_soc},
          parts::wheels{cm.regen_limit_W, 1e-3, cm.regen_min_speed_mps},
          parts::chain(parts::stepped_transmission<G, Shift>{gearbox, p.shift},
                       parts::launch_clutch{cm.min_shaft_speed_rad_s},
                       parts::shaft_machine<"motor", map_motor>{std::move(motor), cm.motor_ratio}),
          parts::engine_source<Engine, ColdStart>{std::move(engine), p.cold_start, false},
          parts::dc_bus(std::move(battery), parts::bus_accessories{p.accessory_W}),
          parts::parallel_manager<Rule>{p.controller}};
}

}  // namespace hevsim
