#pragma once
/// @file
/// The battery electric vehicle as a composition of parts: battery → bus →
/// motor → (ratio) → stepped gearbox → final drive → wheels, with the
/// accessories on the bus; the series hybrid's drive line and bus with no
/// source on the bus. The thesis's battery EV (its series module with the
/// engine off) is in thesis/electric.hpp.
#include <limits>
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/electric_machine.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hevsim {

/// The default battery EV as a composition of parts: the series hybrid's
/// drive line and bus with no source on the bus.
template <Battery B, Gearbox G, class Shift, AccelerationScheme Accel = five_point_acceleration>
using electric_vehicle =
    parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<G, Shift>, parts::fixed_ratio>,
                    parts::electric_machine<map_motor>, parts::dc_bus<B, parts::bus_accessories>, parts::no_control,
                    Accel>;

/// The numbers an `electric_vehicle` is built from.
template <class Shift>
struct electric_vehicle_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the electric bus, W; >= 0
  double motor_ratio = 1.0;    ///< motor speed / gearbox input speed; > 0
  double regen_limit_W = std::numeric_limits<double>::infinity();  ///< largest braking power handed back, W
  double initial_soc = 1.0;
  Shift shift{};
};

/// Builds an `electric_vehicle` part by part.
/// @throws data_error if a parameter is out of range.
template <Battery B, Gearbox G, class Shift, AccelerationScheme Accel = five_point_acceleration>
[[nodiscard]] electric_vehicle<B, G, Shift, Accel> make_electric_vehicle(const electric_vehicle_params<Shift>& p,
                                                                         map_motor motor, B battery, G gearbox) {
  gearbox.validate(units::to_rpm(motor.max_speed()));
  if (!(p.motor_ratio > 0.0))
    throw data_error(detail::concat("electric_vehicle '", p.vehicle_id, "': motor_ratio must be > 0, is ", p.motor_ratio));
  return {{p.vehicle_id, p.body, p.initial_soc},
          parts::wheels{p.regen_limit_W},
          parts::chain(parts::stepped_transmission<G, Shift>{gearbox, p.shift}, parts::fixed_ratio{p.motor_ratio}),
          parts::electric_machine<map_motor>{std::move(motor)},
          parts::dc_bus(std::move(battery), parts::bus_accessories{p.accessory_W}),
          parts::no_control{}};
}

}  // namespace hevsim
