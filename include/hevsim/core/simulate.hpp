#pragma once
/// @file
/// `simulate(powertrain, cycle, recorder)`: runs a powertrain over a drive
/// cycle, integrates its energy flows into the ledger, counts the limits it
/// hit, and hands every step to a recorder policy.
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>

namespace hevsim {

/// A powertrain: a vehicle that turns a drive cycle, one sample at a time,
/// into energy flows. Laws: step() closes its own balance, sources − sinks −
/// Δstored = 0 for every step; it never allocates, throws or dispatches
/// virtually.
template <class P>
concept Powertrain = requires(const P& p, typename P::state_type& s, const drive_cycle& c, std::size_t k,
                              const typename P::output_type& out) {
  { p.initial_state(c) } -> std::same_as<typename P::state_type>;
  { p.step(s, c, k) } noexcept -> std::same_as<typename P::output_type>;
  { p.conventions() } -> std::same_as<reporting_units>;
  { p.vehicle_id() } -> std::convertible_to<std::string>;
  { p.variant_name() } -> std::convertible_to<std::string>;
  { p.fuel_J_per_L() } -> std::convertible_to<double>;
  { out.flows } -> std::convertible_to<energy_accounts>;
  { out.events } -> std::convertible_to<step_events>;
  { out.fuel_converter_W } -> std::convertible_to<double>;
};

/// A step output whose parts keep books of their own (see part_ledger.hpp):
/// `parts` is a hana::tuple of books and `part_book_names()` names each.
template <class Out>
concept HasPartBooks = requires(const Out& out) {
  out.parts;
  { Out::part_book_names()[0] } -> std::convertible_to<const char*>;
};

namespace detail {
struct no_part_sums {
  template <class Names>
  void write(const Names&, part_totals&) const noexcept {}
};
template <class Out>
struct part_sums_for {
  using type = no_part_sums;
};
template <HasPartBooks Out>
struct part_sums_for<Out> {
  using type = books_sums<std::remove_cvref_t<decltype(std::declval<const Out&>().parts)>>;
};
template <class Out>
using part_sums_of = typename part_sums_for<Out>::type;

/// The step loop of simulate(): returns the final state and writes the
/// run's totals into `r`. Flattened (every call inside is inlined) so that the
/// compiler sees the whole step at once, keeps the step output in registers
/// and drops what the recorder never reads; the state and the totals are
/// locals so that no store to them can alias the cycle or the powertrain.
/// `step(s, k)` is the powertrain's step at sample k (with or without a
/// prepared road load).
template <class P, class Recorder, class Step>
[[gnu::flatten]] typename P::state_type run_steps(const P& pt, const drive_cycle& c, Recorder& rec, run_result& r,
                                                  const Step& step) {
  typename P::state_type s = pt.initial_state(c);
  energy_ledger ledger{};
  run_counters counters{};
  part_sums_of<typename P::output_type> part_sums{};
  double fuel_converter_J = 0.0, distance_m = 0.0, machine_electrical_J = 0.0;
  const double dt = c.dt_s;
  for (std::size_t k = 0; k < c.size(); ++k) {
    // Not const: GCC 12 does not break up a const aggregate that a call
    // constructs in place into registers (SRA), which left the step's
    // accounts in memory (4-5 % more instructions for a conventional car).
    typename P::output_type out = step(s, k);
    ledger.add(out.flows, dt);
    counters.record(out.events, dt);
    if constexpr (HasPartBooks<typename P::output_type>) part_sums.add(out.parts, dt);
    fuel_converter_J += std::max(0.0, out.fuel_converter_W) * dt;
    distance_m += c.speed_mps[k] * dt;
    if constexpr (requires { out.machine_electrical_W; }) machine_electrical_J += out.machine_electrical_W * dt;
    rec.record(c, k, out);
  }
  r.ledger = ledger;
  r.counters = counters;
  if constexpr (HasPartBooks<typename P::output_type>) part_sums.write(P::output_type::part_book_names(), r.parts);
  r.fuel_converter_J = fuel_converter_J;
  r.distance_m = distance_m;
  r.machine_electrical_J = machine_electrical_J;
  return s;
}
/// "field: prepared value, vehicle value" for the first field in which two bodies differ.
inline std::string first_difference(const vehicle_body& prepared, const vehicle_body& vehicle) {
  const std::pair<const char*, double> a[] = {
      {"mass_kg", prepared.mass_kg},
      {"drag_coefficient", prepared.drag_coefficient},
      {"frontal_area_m2", prepared.frontal_area_m2},
      {"rolling_coefficient", prepared.rolling_coefficient},
      {"wheel_radius_m", prepared.wheel_radius_m},
      {"air_density", prepared.air_density},
      {"gravity", prepared.gravity}};
  const double b[] = {vehicle.mass_kg,        vehicle.drag_coefficient, vehicle.frontal_area_m2,
                      vehicle.rolling_coefficient, vehicle.wheel_radius_m, vehicle.air_density, vehicle.gravity};
  for (std::size_t i = 0; i < std::size(b); ++i)
    if (!(a[i].second == b[i])) return concat(a[i].first, ": prepared ", a[i].second, ", vehicle ", b[i]);
  return "coastdown: the A/B/C road-load coefficients differ";
}

template <class P>
run_result begin_run(const P& pt, const drive_cycle& c) {
  run_result r;
  r.vehicle = pt.vehicle_id();
  r.cycle = c.name;
  r.variant = pt.variant_name();
  r.conventions = pt.conventions();
  r.duration_s = c.duration_s();
  return r;
}

template <class P>
void finish_run(const P& pt, const drive_cycle& c, const typename P::state_type& s, run_result& r) {
  if constexpr (requires { pt.state_of_charge(s); }) {
    r.initial_soc = pt.state_of_charge(pt.initial_state(c));
    r.final_soc = pt.state_of_charge(s);
  }
  r.fuel_J = r.ledger.sources.fuel;
  r.fuel_L = r.fuel_J / pt.fuel_J_per_L();
}
}  // namespace detail

/// Runs `pt` over every sample of `c`.
/// @throws data_error if the cycle is invalid (see drive_cycle::validate);
/// inside the loop only the recorder may throw (`fail_on_limits` throws
/// `run_failed` at the first limited step).
template <Powertrain P, class Recorder = no_recorder>
[[nodiscard]] run_result simulate(const P& pt, const drive_cycle& c, Recorder&& rec = Recorder{}) {
  c.validate();
  run_result r = detail::begin_run(pt, c);
  rec.begin(c);
  const typename P::state_type s = detail::run_steps(
      pt, c, rec, r, [&](typename P::state_type& st, std::size_t k) noexcept { return pt.step(st, c, k); });
  detail::finish_run(pt, c, s, r);
  rec.finish(r);
  return r;
}

/// A powertrain whose step can take the road load of a sample as given
/// (parts::composed): what simulate() hands it from a prepared_cycle.
template <class P>
concept TakesRoadLoad = Powertrain<P> && requires(const P& p, typename P::state_type& s, const drive_cycle& c,
                                                  const road_demand& d) {
  typename P::acceleration;
  { p.body() } -> std::convertible_to<const vehicle_body&>;
  { p.step(s, c, std::size_t{0}, d) } noexcept -> std::same_as<typename P::output_type>;
};

/// Runs `pt` over a prepared cycle: the same result, bit for bit, as
/// simulate(pt, pc.cycle()), without computing the road load again where
/// the powertrain takes it as given (TakesRoadLoad; any other runs on the
/// cycle as usual).
/// @throws data_error if the cycle was prepared for another body than the
/// powertrain's (named by vehicle and cycle).
template <Powertrain P, class Accel, class Recorder = no_recorder>
[[nodiscard]] run_result simulate(const P& pt, const prepared_cycle<Accel>& pc, Recorder&& rec = Recorder{}) {
  if constexpr (!TakesRoadLoad<P>) {
    return simulate(pt, pc.cycle(), std::forward<Recorder>(rec));
  } else {
    static_assert(std::same_as<typename P::acceleration, Accel>,
                  "simulate: the cycle was prepared with another acceleration scheme than the powertrain's");
    const drive_cycle& c = pc.cycle();
    if (!(pt.body() == pc.body()))
      throw data_error(detail::concat("simulate: cycle '", c.name, "' was prepared for another body than that of '",
                                      pt.vehicle_id(), "' (", detail::first_difference(pc.body(), pt.body()), ")"));
    run_result r = detail::begin_run(pt, c);
    rec.begin(c);
    const typename P::state_type s =
        detail::run_steps(pt, c, rec, r, [&](typename P::state_type& st, std::size_t k) noexcept {
          return pt.step(st, c, k, pc.road(k));
        });
    detail::finish_run(pt, c, s, r);
    rec.finish(r);
    return r;
  }
}

}  // namespace hevsim
