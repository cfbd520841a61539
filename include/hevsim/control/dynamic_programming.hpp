#pragma once
/// @file
/// Deterministic dynamic programming over one scalar state on a grid (a
/// battery's state of charge), for the optimal energy management of a known
/// cycle (issue 16): backward value iteration with linear interpolation of
/// the cost-to-go between grid points, then a forward pass from the actual
/// start that picks, at each step, the control of least stage cost plus
/// interpolated cost-to-go. The stage model says what a control does; this
/// header knows nothing of vehicles.
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim::dp {

/// What one control does from one state at one step.
struct transition {
  bool feasible;      ///< false: outside an engine, machine or pack window
  double cost;        ///< stage cost (fuel, J, plus any penalty)
  double next_state;  ///< state after the step
};

/// A stage model: `steps()` steps, `controls(k)` candidate controls at step
/// k, and `operator()(k, x, u)` the transition of control u from state x.
template <class S>
concept StageModel = requires(const S& s, std::size_t k, double x, std::size_t u) {
  { s.steps() } -> std::convertible_to<std::size_t>;
  { s.controls(k) } -> std::convertible_to<std::size_t>;
  { s(k, x, u) } -> std::same_as<transition>;
};

/// Evenly spaced state grid [lo, hi] with `points` points.
struct state_grid {
  double lo = 0.0;
  double hi = 1.0;
  std::size_t points = 2;

  /// @throws data_error naming the field if the grid is unusable.
  void validate() const {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw data_error(hevsim::detail::concat("dp::state_grid: needs finite lo < hi, has lo ", lo, ", hi ", hi));
    if (points < 2) throw data_error(hevsim::detail::concat("dp::state_grid: points must be >= 2, is ", points));
  }
  [[nodiscard]] double spacing() const noexcept { return (hi - lo) / static_cast<double>(points - 1); }
  [[nodiscard]] double at(std::size_t i) const noexcept { return lo + spacing() * static_cast<double>(i); }
};

/// The window the final state must end in (charge-sustaining: around the start).
struct terminal_window {
  double lo;
  double hi;
};

/// The optimal control sequence from the start, its states and its cost.
struct solution {
  bool feasible = false;         ///< false: no control sequence reaches the window
  double cost = 0.0;             ///< sum of stage costs along `controls`
  std::vector<std::size_t> controls;  ///< one per step
  std::vector<double> states;         ///< steps + 1, the start first
};

namespace detail {
inline constexpr double unreachable = std::numeric_limits<double>::infinity();

/// A state within this fraction of a grid spacing of a point is that point,
/// so that round-off in a transition that lands on a point does not read a
/// neighbour that cannot reach the end.
inline constexpr double snap_fraction = 1e-9;

/// Cost-to-go at a state between grid points: linear between two reachable
/// points, unreachable if either neighbour is (or the state is off the grid).
inline double interpolate(const std::vector<double>& j, const state_grid& g, double x) noexcept {
  const double pos = (x - g.lo) / g.spacing();
  const double last = static_cast<double>(g.points - 1);
  if (!(pos >= -snap_fraction && pos <= last + snap_fraction)) return unreachable;
  const double nearest = std::round(pos);
  if (std::abs(pos - nearest) <= snap_fraction) return j[static_cast<std::size_t>(nearest)];
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double t = pos - static_cast<double>(i);
  if (j[i] == unreachable || j[i + 1] == unreachable) return unreachable;
  return j[i] + t * (j[i + 1] - j[i]);
}

/// A control, its transition, and its stage cost plus cost-to-go.
struct best_control {
  std::size_t u = 0;
  double total = unreachable;
  transition t{false, 0.0, 0.0};
};
/// The control of least stage cost plus cost-to-go `next` from state x at step k.
template <StageModel S>
best_control choose(const S& stage, std::size_t k, double x, const std::vector<double>& next, const state_grid& g) {
  best_control best;
  const std::size_t n = stage.controls(k);
  for (std::size_t u = 0; u < n; ++u) {
    const transition t = stage(k, x, u);
    if (!t.feasible) continue;
    const double total = t.cost + interpolate(next, g, t.next_state);
    if (total < best.total) best = {u, total, t};  // ties keep the first control
  }
  return best;
}
}  // namespace detail

/// Solves the stage model from `x0` to `end` on grid `g`.
/// @throws data_error if the grid is unusable, x0 lies off it, or the window is empty.
template <StageModel S>
[[nodiscard]] solution solve(const S& stage, const state_grid& g, double x0, terminal_window end) {
  g.validate();
  if (!(x0 >= g.lo && x0 <= g.hi))
    throw data_error(hevsim::detail::concat("dp::solve: start ", x0, " is off the grid [", g.lo, ", ", g.hi, "]"));
  if (!(end.lo <= end.hi))
    throw data_error(hevsim::detail::concat("dp::solve: terminal window [", end.lo, ", ", end.hi, "] is empty"));
  const std::size_t n = stage.steps();
  // cost_to_go[k][i]: least cost from grid point i at step k to the window.
  std::vector<std::vector<double>> cost_to_go(n + 1, std::vector<double>(g.points, detail::unreachable));
  for (std::size_t i = 0; i < g.points; ++i) {
    const double x = g.at(i);
    if (x >= end.lo && x <= end.hi) cost_to_go[n][i] = 0.0;
  }
  for (std::size_t k = n; k-- > 0;)
    for (std::size_t i = 0; i < g.points; ++i)
      cost_to_go[k][i] = detail::choose(stage, k, g.at(i), cost_to_go[k + 1], g).total;

  solution s;
  s.states.push_back(x0);
  double x = x0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto best = detail::choose(stage, k, x, cost_to_go[k + 1], g);
    if (best.total == detail::unreachable) return solution{false, 0.0, {}, {}};
    s.controls.push_back(best.u);
    s.cost += best.t.cost;
    x = best.t.next_state;
    s.states.push_back(x);
  }
  s.feasible = x >= end.lo - detail::snap_fraction * g.spacing() && x <= end.hi + detail::snap_fraction * g.spacing();
  if (!s.feasible) return solution{false, 0.0, {}, {}};
  return s;
}

}  // namespace hevsim::dp
