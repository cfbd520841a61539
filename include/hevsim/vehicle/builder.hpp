#pragma once
/// @file
/// From a `vehicle_spec` to a powertrain. Architectures are different types,
/// so the result is a `std::variant` of the powertrains the builder can
/// make (`built_powertrain`); `with_built_vehicle(spec, data_dir, f)` builds
/// and calls `f(powertrain, built)` with the concrete type, so that `f` can
/// simulate it. All use the library's physical ("default") rule sets.
///
/// Every value that did not come from the spec, and every rule applied to
/// one that did, is appended to the build's `assumption_log` (records of
/// field, value, unit and rule, build/assumptions.hpp); `built_vehicle::log`
/// holds them and `built_vehicle::assumptions` their text, one sentence each.
/// The builder is split by concern under build/:
/// - catalogue.hpp: the powertrain types, `built_vehicle`, the reference
///   files and the default constants (each with its unit and source);
/// - map_scaling.hpp: the engine's and motor's reference maps, chosen for the
///   spec and scaled to its ratings;
/// - sizing.hpp: body and top speed, gear sets and boxes, final drive, packs,
///   warm-up, a hybrid manager's levels in the SoC window;
/// - conventional.hpp (stepped box or CVT), parallel_hybrid.hpp,
///   power_split.hpp, electric.hpp: one builder per architecture.
/// This header dispatches on the spec's architecture (`build_vehicle`).
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/build/conventional.hpp>
#include <hevsim/vehicle/build/electric.hpp>
#include <hevsim/vehicle/build/map_scaling.hpp>
#include <hevsim/vehicle/build/parallel_hybrid.hpp>
#include <hevsim/vehicle/build/power_split.hpp>
#include <hevsim/vehicle/build/sizing.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle {

namespace detail {
inline double accessory_W_for(const vehicle_spec& s, assumption_log& log) {
  if (!s.accessory_kW) log.add_default("accessory_kW", "accessories:", default_accessory_kW, "kW");
  return s.accessory_kW.value_or(default_accessory_kW) * units::kW;
}
}  // namespace detail

/// Builds the powertrain a spec describes. `data_dir` is hevsim's data/
/// folder (maps and batteries are read from it).
/// @throws data_error naming the file and field if the spec cannot be built
/// (a gear count the builder has no type for, an inconsistent power and
/// displacement, a reference file that does not load, a parameter a
/// powertrain rejects).
[[nodiscard]] inline built_vehicle build_vehicle(const vehicle_spec& s, const std::string& data_dir,
                                                 const reference_files& ref = {}) {
  using detail::concat;
  assumption_log log;
  const vehicle_body body = body_of(s);
  if (s.road_load.abc) {
    const drag_and_rolling eq = drag_and_rolling_of(*body.coastdown, body);
    log.add({.field = "road_load",
             .what = "road load: A/B/C used as given",
             .rule = concat("equivalent Crr ", detail::fmt(eq.rolling_coefficient), ", Cd*A ",
                            detail::fmt(eq.drag_area_m2),
                            " m2; B booked with rolling resistance, a negative B shared with aero")});
  }
  const double acc_W = detail::accessory_W_for(s, log);
  try {
    built_vehicle b = [&] {
      if (s.arch == architecture::conventional) return detail::conventional_for(s, data_dir, ref, acc_W, body, log);
      if (s.arch == architecture::parallel_hybrid)
        return detail::parallel_hybrid_for(s, data_dir, ref, acc_W, body, log);
      if (s.arch == architecture::power_split) return detail::power_split_for(s, data_dir, ref, acc_W, log);
      return detail::electric_for(s, data_dir, ref, acc_W, body, log);
    }();
    b.assumptions = to_text(log);
    b.log = std::move(log);
    return b;
  } catch (const data_error& e) {
    const std::string what = e.what();
    if (!s.file.empty() && what.rfind(s.file, 0) != 0) throw data_error(concat(s.file, ": ", what));
    throw;
  }
}

/// Builds the spec and calls `f(powertrain, built)` with the powertrain's
/// concrete type; returns what `f` returns (the same type for every powertrain).
/// @throws data_error as build_vehicle.
template <class F>
auto with_built_vehicle(const vehicle_spec& s, const std::string& data_dir, F&& f) {
  const built_vehicle b = build_vehicle(s, data_dir);
  return std::visit([&](const auto& pt) { return f(pt, b); }, b.powertrain);
}

}  // namespace hevsim::vehicle
