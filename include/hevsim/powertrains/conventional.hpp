#pragma once
/// @file
/// The conventional powertrain as a composition of parts: engine → clutch →
/// stepped gearbox → final drive → wheels, with the accessories on the
/// engine shaft. Backward facing: each step starts from the road load the
/// trace demands and works back to the fuel the engine burns.
/// `conventional_vehicle`: wheels and brakes → stepped gearbox (or
/// push-belt CVT) with its shift schedule (ratio policy) → the engine drive
/// (clutch, crankshaft accessories, full-load curve, fuel map with fuel
/// cut-off and engine braking, cold start by running time), no bus. Every
/// loss is booked where it happens (transmission loss = input − output
/// power, no lag), with the cycle's key-on signal. The thesis's
/// hand-written conventional powertrain and its rule set are in
/// thesis/conventional.hpp.
#include <optional>
#include <string>
#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/engine_drive.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hevsim {

/// What a conventional powertrain's transmission may be.
template <class T>
concept ConventionalTransmission = Gearbox<T> || std::same_as<T, pushbelt_cvt>;

namespace detail {
template <class G, class Shift>
struct transmission_part {
  using type = parts::stepped_transmission<G, Shift>;
};
template <class Shift>
struct transmission_part<pushbelt_cvt, Shift> {
  using type = parts::cvt_transmission<Shift>;
};
}  // namespace detail

/// The default conventional vehicle as a composition of parts.
template <class Engine, ConventionalTransmission G, class Shift, EngineColdStart ColdStart = linear_cold_start,
          AccelerationScheme Accel = five_point_acceleration>
using conventional_vehicle =
    parts::composed<parts::wheels, parts::chain<typename detail::transmission_part<G, Shift>::type>,
                    parts::engine_drive<Engine, ColdStart>, parts::no_bus, parts::no_control, Accel>;

/// The numbers a `conventional_vehicle` is built from.
template <class Shift, EngineColdStart ColdStart = linear_cold_start>
struct conventional_vehicle_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the crankshaft while the key is on, W; >= 0
  Shift shift{};
  ColdStart cold_start{};
};

/// Builds a `conventional_vehicle` part by part.
/// @throws data_error if the body, gearbox or accessory load is out of range.
template <AccelerationScheme Accel = five_point_acceleration, class Engine, ConventionalTransmission G, class Shift,
          EngineColdStart ColdStart>
[[nodiscard]] conventional_vehicle<Engine, G, Shift, ColdStart, Accel> make_conventional_vehicle(
    const conventional_vehicle_params<Shift, ColdStart>& p, Engine engine, G gearbox) {
  if constexpr (Gearbox<G>) gearbox.validate(units::to_rpm(engine.max_speed()));
  using T = typename detail::transmission_part<G, Shift>::type;
  return {{p.vehicle_id, p.body, 0.0},
          parts::wheels{},
          parts::chain<T>(T{gearbox, p.shift}),
          parts::engine_drive<Engine, ColdStart>{std::move(engine), p.accessory_W, p.cold_start},
          parts::no_bus{},
          parts::no_control{}};
}

/// A current car's conventional powertrain: the stepped gearbox behind a
/// torque converter with lock-up (an automatic) or behind the engine
/// drive's clutch alone (a manual or dual-clutch box), see
/// parts::geared_transmission; by default warmed up by a temperature state.
template <class Engine, Gearbox G, class Shift, EngineColdStart ColdStart = thermal_warm_up,
          AccelerationScheme Accel = five_point_acceleration>
using geared_conventional_vehicle =
    parts::composed<parts::wheels, parts::chain<parts::geared_transmission<G, Shift>>,
                    parts::engine_drive<Engine, ColdStart>, parts::no_bus, parts::no_control, Accel>;

/// Builds a `geared_conventional_vehicle`; `converter` empty for a box
/// without one. `stalled_at_rest`: an automatic idles in gear at rest, the
/// stalled converter loading the engine at its idle speed (false: it
/// decouples at standstill, as neutral-idle controls do).
/// @throws data_error if the body, gearbox, converter, lock-up schedule,
/// warm-up or accessory load is out of range.
template <AccelerationScheme Accel = five_point_acceleration, class Engine, Gearbox G, class Shift,
          EngineColdStart ColdStart>
[[nodiscard]] geared_conventional_vehicle<Engine, G, Shift, ColdStart, Accel> make_geared_conventional_vehicle(
    const conventional_vehicle_params<Shift, ColdStart>& p, Engine engine, G gearbox,
    std::optional<torque_converter> converter, parts::lockup_schedule lockup = {}, double fuel_cut_min_rad_s = 0.0,
    bool stalled_at_rest = true) {
  gearbox.validate(units::to_rpm(engine.max_speed()));
  using T = parts::geared_transmission<G, Shift>;
  const double idle = converter && stalled_at_rest ? engine.idle_speed() : 0.0;
  return {{p.vehicle_id, p.body, 0.0},
          parts::wheels{},
          parts::chain<T>(T{gearbox, p.shift, std::move(converter), lockup, idle}),
          parts::engine_drive<Engine, ColdStart>{std::move(engine), p.accessory_W, p.cold_start, fuel_cut_min_rad_s},
          parts::no_bus{},
          parts::no_control{}};
}

}  // namespace hevsim
