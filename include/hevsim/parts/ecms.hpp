#pragma once
/// @file
/// The equivalent consumption minimisation strategy (ECMS, Paganelli et
/// al. 2002) as an energy manager of a composed hybrid (issue 16): at each
/// step it tries every candidate command (parts/optimal_control.hpp's
/// candidate sets) on the powertrain's own step and keeps the one of least
///
///   fuel power + s · chemical power drawn from the battery,
///
/// the equivalence factor s (J of fuel per J of battery energy) either fixed
/// or adapted to the SoC's distance from its target:
/// s = s0 + gain · (target − SoC). `equivalence_for_charge_sustaining` finds
/// the s0 that ends a cycle where it began (bisection on ΔSoC).
///
/// The manager keeps a shadow of the powertrain's state (the same model, run
/// with the chosen candidate), so that it can try a candidate from the state
/// the step starts in; it is an ordinary manager of an ordinary run.
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <hevsim/parts/optimal_control.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/parts/control.hpp>

namespace hevsim::dp {

/// The equivalence factor and its SoC feedback.
struct equivalence {
  double s0 = 2.5;      ///< J of fuel per J of battery energy at the target; > 0
  double gain = 0.0;    ///< per unit of SoC below the target; 0: fixed; >= 0
  double soc_target = 0.6;

  void validate() const {
    if (!(s0 > 0.0)) throw data_error(hevsim::detail::concat("dp::equivalence: s0 must be > 0, is ", s0));
    if (!(gain >= 0.0)) throw data_error(hevsim::detail::concat("dp::equivalence: gain must be >= 0, is ", gain));
  }
  [[nodiscard]] double at(double soc) const noexcept { return s0 + gain * (soc_target - soc); }
};

/// The ECMS manager over `Planned` (a composed powertrain under a
/// planned_control with no plan: the parts the manager tries candidates on).
template <class Planned>
struct ecms_control {
  static constexpr const char* name = "control";
  struct state_type {
    typename Planned::state_type shadow{};  ///< the powertrain's state at the step's start
    bool started = false;                   ///< the shadow holds the run's state
  };

  Planned model;
  equivalence factor{};
  /// W of cost per W of trace not delivered (as optimal_options').
  double unserved_weight = 1e3;

  void validate() const { factor.validate(); }

  template <class View>
  [[nodiscard]] parts::source_command command(state_type& s, const View& v) const noexcept {
    const auto& ctx = v.ctx;
    if (!s.started) s.shadow = model.initial_state(ctx.cycle), s.started = true;
    s.shadow.battery.soc = v.soc;  // the run's own SoC (it may have started elsewhere than the model)
    const double eq = factor.at(s.shadow.battery.soc);
    const auto& candidates = model.controller().candidates;
    std::size_t best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    typename Planned::state_type best_state = s.shadow;
    for (std::size_t u = 0; u < candidates.count(); ++u) {
      typename Planned::state_type trial = s.shadow;
      trial.control.pick = u;
      const double cost = trial_cost(trial, ctx, eq);
      if (cost < best_cost) best = u, best_cost = cost, best_state = trial;
    }
    s.shadow = best_state;
    return ctx.key ? candidates(best) : parts::source_command{};
  }

 private:
  /// One candidate's step from the shadow (`trial` holds the candidate and
  /// leaves with the state after it): its cost, +∞ if it would leave the
  /// pack's window. Out of line: simulate() flattens its step loop, which
  /// would otherwise inline the model's whole step into every vehicle's
  /// ECMS run a second time (compile time, not speed).
  [[gnu::noinline]] double trial_cost(typename Planned::state_type& trial, const parts::step_context& ctx,
                                      double eq) const noexcept {
    const auto out = model.step(trial, ctx.cycle, ctx.k, ctx.road);
    if (out.events.soc_limited) return std::numeric_limits<double>::infinity();
    // stored.battery is the power into chemical storage: drawn = −stored.
    return out.flows.sources.fuel - eq * out.flows.stored.battery + unserved_weight * out.flows.sources.unserved;
  }
};

/// A powertrain's parts under ECMS with `candidates` and `factor`.
template <class PT, class Candidates>
[[nodiscard]] auto with_ecms(const PT& pt, Candidates candidates, equivalence factor) {
  auto model = pt.with_control(planned_control<Candidates>{std::move(candidates), {}});
  return pt.with_control(ecms_control<decltype(model)>{std::move(model), factor});
}

/// The fixed s0 (gain kept) found by bisection within [lo, hi] that ends
/// the cycle within `soc_tolerance` of its start, and the run.
struct charge_sustaining_ecms {
  equivalence factor;
  run_result run;
  int runs = 0;
  bool converged = false;
};

/// @throws data_error if [lo, hi] is not a bracket (named with both ends'
/// ΔSoC), so that a factor is never silently clipped to an end.
template <class PT, class Candidates, class Accel>
[[nodiscard]] charge_sustaining_ecms equivalence_for_charge_sustaining(const PT& pt, const Candidates& candidates,
                                                                       const prepared_cycle<Accel>& pc,
                                                                       equivalence factor, double lo, double hi,
                                                                       double soc_tolerance = 0.005,
                                                                       int max_runs = 40) {
  auto run_at = [&](double s0) {
    equivalence f = factor;
    f.s0 = s0;
    run_result r = simulate(with_ecms(pt, candidates, f), pc);
    r.variant = "default ECMS";
    return r;
  };
  charge_sustaining_ecms out{factor, {}, 0, false};
  // A higher s makes battery energy dearer: the SoC ends higher.
  run_result r_lo = run_at(lo), r_hi = run_at(hi);
  out.runs = 2;
  if (!(r_lo.delta_soc() <= soc_tolerance && r_hi.delta_soc() >= -soc_tolerance))
    throw data_error(hevsim::detail::concat("dp::equivalence_for_charge_sustaining: '", pt.vehicle_id(), "' on '",
                                            pc.cycle().name, "': s0 in [", lo, ", ", hi, "] ends at dSoC ",
                                            r_lo.delta_soc(), " and ", r_hi.delta_soc(), ", not around 0"));
  const bool lo_ends = std::abs(r_lo.delta_soc()) <= soc_tolerance;
  if (lo_ends || std::abs(r_hi.delta_soc()) <= soc_tolerance) {
    out.factor.s0 = lo_ends ? lo : hi;
    out.run = lo_ends ? std::move(r_lo) : std::move(r_hi);
    out.converged = true;
    return out;
  }
  while (out.runs < max_runs) {
    const double mid = 0.5 * (lo + hi);
    run_result r = run_at(mid);
    ++out.runs;
    out.factor.s0 = mid;
    const double d = r.delta_soc();
    out.run = std::move(r);
    if (std::abs(d) <= soc_tolerance) {
      out.converged = true;
      return out;
    }
    (d < 0.0 ? lo : hi) = mid;
  }
  return out;
}

}  // namespace hevsim::dp
