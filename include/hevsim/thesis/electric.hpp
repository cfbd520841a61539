#pragma once
/// @file
/// The thesis's battery EV, hand-written: the thesis's series powertrain
/// (thesis/series.hpp) with no engine and a controller that never starts
/// one, which is how the thesis ran its EV tests (its series module with
/// the engine off). The default battery EV is a composition of parts,
/// `electric_vehicle` (powertrains/electric.hpp).
#include <limits>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/thesis/series.hpp>

namespace hevsim {

/// The absence of an engine: the series rules never ask it for power
/// because `engine_never_on` never starts it; what they could ask returns
/// no fuel.
struct no_engine {
  [[nodiscard]] engine_fuel fuel(double, double) const noexcept { return {0.0, false, false}; }
  [[nodiscard]] thesis_lookup_result thesis_efficiency(double, double, bool = true) const noexcept {
    return {1.0, thesis_lookup_flag::none};
  }
  [[nodiscard]] double max_torque(double) const noexcept { return 0.0; }
  [[nodiscard]] double idle_speed() const noexcept { return 0.0; }
  /// No fuel to measure: volume of no fuel is 0.
  [[nodiscard]] double fuel_J_per_L() const noexcept { return std::numeric_limits<double>::infinity(); }
};

/// A battery EV run by a series rule set (the thesis's EV tests).
template <Battery B, Gearbox G, class Shift, class Rules, AccelerationScheme Accel = five_point_acceleration>
using battery_electric = series<no_engine, B, G, Shift, engine_never_on, Rules, no_cold_start, Accel>;

}  // namespace hevsim
