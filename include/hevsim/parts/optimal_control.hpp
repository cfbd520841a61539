#pragma once
/// @file
/// The optimal energy management of a composed hybrid on a known cycle
/// (issue 16): dynamic programming (control/dynamic_programming.hpp) whose
/// stage is the powertrain's own step, and a replay of the optimal plan
/// through the ordinary simulate(), so that the result has the same ledger,
/// counters and energy balance as every other run.
///
/// - The state is the battery's SoC; the control is the command the energy
///   manager would give (off, or the engine at one of a set of powers, at
///   the speed a rule gives). The gear stays the chain's own choice.
/// - The parts' other state (the gear held, the engine's warmth, the switch
///   timers) is not on the grid: each step starts from the state a reference
///   run had there, first the rule-based manager's, then the previous
///   plan's replay, so that the model the plan is optimal for and the run
///   that replays it agree after a pass or two.
/// - The stage cost is the fuel (J), plus `unserved_weight` J for each J of
///   the trace not delivered (none of the hybrids misses it; the weight
///   keeps a plan from buying fuel with a missed trace). A step that would
///   leave the pack's SoC window is infeasible.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/dynamic_programming.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/parts/control.hpp>

namespace hevsim::dp {

/// The drive picks the engine's speed (it is the shaft's: a parallel or P2
/// hybrid); the command carries none.
struct drive_speed {
  [[nodiscard]] double operator()(double) const noexcept { return 0.0; }
};
/// The engine's speed from its best-efficiency line (a power split's, a
/// series genset's).
struct line_speed {
  best_efficiency_line line{};
  [[nodiscard]] double operator()(double power_W) const noexcept { return line.speed_for(power_W); }
};

/// Candidate commands: 0 is the engine off; u = 1 … levels the engine
/// delivering u/levels of `max_W` at the speed `speed` gives; with
/// `coupled_too`, u = levels + 1 … 2·levels the same powers with the engine
/// coupled to the wheels (a two-motor drive's lock-up clutch, where the
/// drive can close it). The drive holds a command it cannot meet at its
/// full-load curve, as it does any manager's.
template <class Speed = drive_speed>
struct power_levels {
  double max_W = 0.0;        ///< the highest level, W; > 0
  std::size_t levels = 49;   ///< powers above off; >= 1
  Speed speed{};
  bool coupled_too = false;  ///< each power also coupled

  void validate() const {
    if (!(max_W > 0.0)) throw data_error(hevsim::detail::concat("dp::power_levels: max_W must be > 0, is ", max_W));
    if (levels < 1) throw data_error("dp::power_levels: levels must be >= 1, is 0");
  }
  [[nodiscard]] std::size_t count() const noexcept { return 1 + levels * (coupled_too ? 2 : 1); }
  [[nodiscard]] parts::source_command operator()(std::size_t u) const noexcept {
    if (u == 0) return {};
    const std::size_t j = (u - 1) % levels + 1;
    const double p = max_W * static_cast<double>(j) / static_cast<double>(levels);
    return {engine_mode::deliver, p, speed(p), u > levels};
  }
};

/// A manager that plays a plan: candidate `plan[k]` at sample k (the engine
/// off with the key). With no plan it plays the candidate its state holds,
/// which is how the stage model tries each one.
template <class Candidates>
struct planned_control {
  static constexpr const char* name = "control";
  struct state_type {
    std::size_t pick = 0;  ///< the candidate played while the plan is empty
  };

  Candidates candidates{};
  std::vector<std::size_t> plan{};  ///< one candidate per sample, or empty

  void validate() const {
    if constexpr (requires { candidates.validate(); }) candidates.validate();
    for (std::size_t k = 0; k < plan.size(); ++k)
      if (plan[k] >= candidates.count())
        throw data_error(hevsim::detail::concat("dp::planned_control: plan[", k, "] = ", plan[k], " but only ",
                                                candidates.count(), " candidates"));
  }

  template <class View>
  [[nodiscard]] parts::source_command command(state_type& s, const View& v) const noexcept {
    if (!v.ctx.key) return {};
    return candidates(plan.empty() ? s.pick : plan[v.ctx.k]);
  }
};

/// The parts' states other than the manager's, copied from a run of the
/// same parts under any manager.
template <class To, class From>
void copy_part_states(To& to, const From& from) {
  to.chain = from.chain;
  to.drive = from.drive;
  to.battery = from.battery;
  to.bus = from.bus;
}

/// The state before each sample of a run of `pt` over `pc`, as `Planned`'s state type.
template <class Planned, class PT, class Accel>
[[nodiscard]] std::vector<typename Planned::state_type> reference_states(const PT& pt, const prepared_cycle<Accel>& pc) {
  const drive_cycle& c = pc.cycle();
  std::vector<typename Planned::state_type> ref(c.size());
  typename PT::state_type s = pt.initial_state(c);
  for (std::size_t k = 0; k < c.size(); ++k) {
    copy_part_states(ref[k], s);
    (void)pt.step(s, c, k, pc.road(k));
  }
  return ref;
}

/// The stage model of a composed powertrain under a planned_control: step k
/// from SoC x with candidate u is the powertrain's step from the reference
/// state at k with that SoC.
template <class Planned, class Accel>
class powertrain_stages {
 public:
  using state_type = typename Planned::state_type;

  powertrain_stages(const Planned& pt, const prepared_cycle<Accel>& pc, std::vector<state_type> reference,
                    double unserved_weight)
      : pt_(pt), pc_(pc), ref_(std::move(reference)), unserved_weight_(unserved_weight) {}

  [[nodiscard]] std::size_t steps() const noexcept { return pc_.cycle().size(); }
  [[nodiscard]] std::size_t controls(std::size_t) const noexcept { return pt_.controller().candidates.count(); }
  [[nodiscard]] transition operator()(std::size_t k, double soc, std::size_t u) const noexcept {
    state_type s = ref_[k];
    s.battery.soc = soc;
    s.control.pick = u;
    const auto out = pt_.step(s, pc_.cycle(), k, pc_.road(k));
    const double cost = (out.flows.sources.fuel + unserved_weight_ * out.flows.sources.unserved) * pc_.cycle().dt_s;
    return {!out.events.soc_limited, cost, s.battery.soc};
  }

 private:
  const Planned& pt_;
  const prepared_cycle<Accel>& pc_;
  std::vector<state_type> ref_;
  double unserved_weight_;
};

/// How an optimal run is found.
struct optimal_options {
  state_grid grid{0.4, 0.8, 201};  ///< SoC grid (inside the pack's window)
  double soc_tolerance = 0.005;     ///< the final SoC within ± this of the initial
  std::optional<terminal_window> window{};  ///< the final SoC's window instead (a run to compare with)
  double unserved_weight = 1e3;     ///< J of cost per J of trace not delivered
  std::size_t passes = 4;           ///< at most this many solves, each from the previous replay's states; >= 1
  double pass_tolerance = 0.002;    ///< stop once the replay's cost is within this fraction of the plan's
  solve_options solver{};
};

/// An optimal run: the replayed run, the last pass's solution (its cost is
/// what the model predicted, J), the replay's cost counted the same way,
/// the passes made, and the powertrain holding the plan.
template <class Planned>
struct optimal_result {
  run_result run;
  solution plan;
  double replay_cost_J = 0.0;
  std::size_t passes = 0;
  Planned powertrain;
};

/// The least-fuel charge-sustaining run of `pt`'s parts on `pc` under the
/// candidate commands `candidates`, replayed through simulate() (variant
/// "default DP").
/// @throws data_error if an option is out of range, or if no plan ends in
/// the window (naming the vehicle and the cycle).
template <class PT, class Candidates, class Accel>
[[nodiscard]] auto optimal_run(const PT& pt, Candidates candidates, const prepared_cycle<Accel>& pc,
                               const optimal_options& o = {}) {
  using planned_type = decltype(pt.with_control(planned_control<Candidates>{}));
  if (o.passes < 1) throw data_error("dp::optimal_run: passes must be >= 1, is 0");
  if (!(o.soc_tolerance >= 0.0))
    throw data_error(hevsim::detail::concat("dp::optimal_run: soc_tolerance must be >= 0, is ", o.soc_tolerance));
  planned_type planned = pt.with_control(planned_control<Candidates>{std::move(candidates), {}});
  std::vector<typename planned_type::state_type> ref = reference_states<planned_type>(pt, pc);
  const double x0 = pt.parameters().initial_soc;
  const terminal_window end = o.window.value_or(terminal_window{x0 - o.soc_tolerance, x0 + o.soc_tolerance});
  solution best;
  planned_type replay = planned;
  run_result r;
  double replay_cost = 0.0;
  std::size_t pass = 0;
  while (pass < o.passes) {
    const powertrain_stages<planned_type, Accel> stages(planned, pc, std::move(ref), o.unserved_weight);
    best = solve(stages, o.grid, x0, end, o.solver);
    ++pass;
    if (!best.feasible)
      throw data_error(hevsim::detail::concat("dp::optimal_run: no plan for '", pt.vehicle_id(), "' on '",
                                              pc.cycle().name, "' from SoC ", x0, " ends in [", end.lo, ", ",
                                              end.hi, "]"));
    replay = pt.with_control(planned_control<Candidates>{planned.controller().candidates, best.controls});
    r = simulate(replay, pc);
    replay_cost = r.fuel_J + o.unserved_weight * r.counters.trace_missed.energy_J;
    if (std::abs(replay_cost - best.cost) <= o.pass_tolerance * best.cost) break;
    if (pass < o.passes) ref = reference_states<planned_type>(replay, pc);
  }
  r.variant = "default DP";
  return optimal_result<planned_type>{std::move(r), std::move(best), replay_cost, pass, std::move(replay)};
}

}  // namespace hevsim::dp
