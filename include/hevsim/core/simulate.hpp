#pragma once
/// @file
/// `simulate(powertrain, cycle, recorder)`: runs a powertrain over a drive
/// cycle, integrates its energy flows into the ledger, counts the limits it
/// hit, and hands every step to a recorder policy.
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <string>
#include <utility>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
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
  { out.crank_W } -> std::convertible_to<double>;
};

/// Runs `pt` over every sample of `c`.
/// @throws data_error if the cycle is invalid (see drive_cycle::validate);
/// nothing inside the loop throws.
template <Powertrain P, class Recorder = no_recorder>
[[nodiscard]] run_result simulate(const P& pt, const drive_cycle& c, Recorder&& rec = Recorder{}) {
  c.validate();
  run_result r;
  r.vehicle = pt.vehicle_id();
  r.cycle = c.name;
  r.variant = pt.variant_name();
  r.conventions = pt.conventions();
  r.duration_s = c.duration_s();
  rec.begin(c);
  typename P::state_type s = pt.initial_state(c);
  const double dt = c.dt_s;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const typename P::output_type out = pt.step(s, c, k);
    r.ledger.add(out.flows, dt);
    r.counters.record(out.events, dt);
    r.engine_output_J += std::max(0.0, out.crank_W) * dt;
    r.distance_m += c.speed_mps[k] * dt;
    if constexpr (requires { out.motor_electrical_W; }) r.motor_electrical_J += out.motor_electrical_W * dt;
    rec.record(c, k, out);
  }
  if constexpr (requires { pt.state_of_charge(s); }) {
    r.initial_soc = pt.state_of_charge(pt.initial_state(c));
    r.final_soc = pt.state_of_charge(s);
  }
  r.fuel_J = r.ledger.sources.fuel;
  r.fuel_L = r.fuel_J / pt.fuel_J_per_L();
  rec.finish(r);
  return r;
}

}  // namespace hevsim
