#pragma once
/// @file
/// Deterministic dynamic programming over one scalar state on a grid (a
/// battery's state of charge), for the optimal energy management of a known
/// cycle (issue 16): backward value iteration with linear interpolation of
/// the cost-to-go between grid points, then a forward pass from the actual
/// start that picks, at each step, the control of least stage cost plus
/// interpolated cost-to-go. The stage model says what a control does; this
/// header knows nothing of vehicles (parts/optimal_control.hpp applies it
/// to a composed powertrain).
///
/// Near the edge of the set of states from which the terminal window can
/// still be reached, a grid point just outside it is unreachable, and plain
/// interpolation would call every state between it and its reachable
/// neighbour unreachable too: the optimum then keeps a margin of up to a
/// grid spacing from the edge and pays for it in fuel. The boundary-line
/// method (Sundström, Ambühl and Guzzella, 2010) removes that: each step's
/// two edges are found exactly (the least state from which the most
/// charging control still reaches the next step's lower edge, and the
/// greatest from which the least charging one reaches its upper edge), with
/// their costs, and states between an edge and the nearest reachable grid
/// point interpolate toward the edge.
#include <algorithm>
#include <barrier>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <thread>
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
/// The next state must not decrease as x increases (true of a state of
/// charge): the boundary line relies on it. Solved on several threads, the
/// call operator runs concurrently and must not throw.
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

/// How the problem is solved; the optimum found does not depend on `threads`.
struct solve_options {
  std::size_t threads = 1;    ///< threads of the backward pass; >= 1
  bool boundary_line = true;  ///< interpolate toward the exact edges of the reachable set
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
/// An edge is located to this fraction of a grid spacing (or of the next
/// step's reachable width, if narrower).
inline constexpr double edge_fraction = 1e-7;

/// One edge of the reachable set at a step: the state and its cost-to-go.
/// x = −∞ (lower) or +∞ (upper): no edge on the grid.
struct edge {
  double x;
  double cost;
};

/// Cost-to-go at a state, from the values `j` at the grid points and the
/// step's two edges: linear between the two nearest of {reachable grid
/// point, edge} around x; unreachable outside the edges, off the grid, or
/// next to an unreachable grid point with no edge between.
inline double interpolate(const double* j, const state_grid& g, edge lo, edge hi, double x) noexcept {
  const double h = g.spacing(), tol = snap_fraction * h;
  if (!(x >= lo.x - tol && x <= hi.x + tol)) return unreachable;
  const double pos = (x - g.lo) / h;
  const double last = static_cast<double>(g.points - 1);
  if (!(pos >= -snap_fraction && pos <= last + snap_fraction)) return unreachable;
  const double nearest = std::round(pos);
  if (std::abs(pos - nearest) <= snap_fraction && j[static_cast<std::size_t>(nearest)] != unreachable)
    return j[static_cast<std::size_t>(nearest)];
  const auto i = std::min(static_cast<std::size_t>(std::max(std::floor(pos), 0.0)), g.points - 2);
  double xl = g.at(i), vl = j[i], xr = g.at(i + 1), vr = j[i + 1];
  if (lo.x > xl && lo.x <= x + tol) xl = lo.x, vl = lo.cost;
  if (hi.x < xr && hi.x >= x - tol) xr = hi.x, vr = hi.cost;
  if (vl == unreachable || vr == unreachable) return unreachable;
  if (xr - xl <= tol) return std::min(vl, vr);
  const double t = std::clamp((x - xl) / (xr - xl), 0.0, 1.0);
  return vl + t * (vr - vl);
}

/// The cost-to-go of one step: grid values and edges.
struct cost_to_go_view {
  const double* j;
  edge lo, hi;
};

/// A control, its transition, and its stage cost plus cost-to-go.
struct best_control {
  std::size_t u = 0;
  double total = unreachable;
  transition t{false, 0.0, 0.0};
};
/// The control of least stage cost plus cost-to-go `next` from state x at step k.
template <StageModel S>
best_control choose(const S& stage, std::size_t k, double x, const cost_to_go_view& next, const state_grid& g) {
  best_control best;
  const std::size_t n = stage.controls(k);
  for (std::size_t u = 0; u < n; ++u) {
    const transition t = stage(k, x, u);
    if (!t.feasible) continue;
    const double total = t.cost + interpolate(next.j, g, next.lo, next.hi, t.next_state);
    if (total < best.total) best = {u, total, t};  // ties keep the first control
  }
  return best;
}

/// The feasible control whose next state is the greatest (`most`) or the
/// least from x at step k; `found` false if none is feasible.
struct extreme_control {
  bool found = false;
  transition t{false, 0.0, 0.0};
};
template <StageModel S>
extreme_control extreme(const S& stage, std::size_t k, double x, bool most) {
  extreme_control e;
  const std::size_t n = stage.controls(k);
  for (std::size_t u = 0; u < n; ++u) {
    const transition t = stage(k, x, u);
    if (!t.feasible) continue;
    if (!e.found || (most ? t.next_state > e.t.next_state : t.next_state < e.t.next_state)) e = {true, t};
  }
  return e;
}

/// The step's edge on the side `lower`: the least state whose most
/// charging control lands at or above the next step's lower edge (the
/// grid's bottom where that step has none), or the greatest whose least
/// charging control lands at or below its upper edge (the grid's top),
/// found by bisection on the grid's range; its cost is that control's stage
/// cost plus the cost-to-go where it lands. The grid's range is a state
/// constraint like the window: without edges of its own, a grid end that a
/// step must leave (regeneration at the top) would make its neighbour
/// unreachable, and that one its neighbour, a cell a step.
template <StageModel S>
edge find_edge(const S& stage, std::size_t k, const cost_to_go_view& next, const state_grid& g, bool lower) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const edge none{lower ? -inf : inf, 0.0}, closed{lower ? inf : -inf, 0.0};
  if (lower ? next.lo.x == inf : next.hi.x == -inf) return closed;
  const double floor = std::max(next.lo.x, g.lo), ceiling = std::min(next.hi.x, g.hi);
  const double target = lower ? floor : ceiling;
  // ok(x): from x the extreme control gets to the right side of the target.
  auto ok = [&](double x, extreme_control& e) {
    e = extreme(stage, k, x, lower);
    return e.found && (lower ? e.t.next_state >= target : e.t.next_state <= target);
  };
  extreme_control e;
  if (!ok(lower ? g.hi : g.lo, e)) return closed;  // not even from the easiest end
  if (ok(lower ? g.lo : g.hi, e)) return none;     // the grid's own end is inside
  double good = lower ? g.hi : g.lo, bad = lower ? g.lo : g.hi;
  // Located well within the next step's reachable width, so that where the
  // edge's control lands is reachable even when that width is a narrow
  // terminal window; the count bounds the loop at the doubles' resolution.
  const double tol = edge_fraction * std::min(g.spacing(), ceiling - floor);
  for (int i = 0; i < 64 && std::abs(good - bad) > tol; ++i) {
    const double mid = 0.5 * (good + bad);
    (ok(mid, e) ? good : bad) = mid;
  }
  (void)ok(good, e);
  return {good, e.t.cost + interpolate(next.j, g, next.lo, next.hi, e.t.next_state)};
}

/// Runs `body(t)` for t = 0 .. threads−1, t = 0 on the calling thread.
template <class Body>
void on_threads(std::size_t threads, Body&& body) {
  if (threads <= 1) {
    body(std::size_t{0});
    return;
  }
  std::vector<std::jthread> workers;
  workers.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back([&body, t] { body(t); });
  body(std::size_t{0});
}
}  // namespace detail

/// Solves the stage model from `x0` to `end` on grid `g`.
/// @throws data_error if the grid is unusable, x0 lies off it, the window is
/// empty or no thread is asked for.
template <StageModel S>
[[nodiscard]] solution solve(const S& stage, const state_grid& g, double x0, terminal_window end,
                             solve_options opt = {}) {
  g.validate();
  if (!(x0 >= g.lo && x0 <= g.hi))
    throw data_error(hevsim::detail::concat("dp::solve: start ", x0, " is off the grid [", g.lo, ", ", g.hi, "]"));
  if (!(end.lo <= end.hi))
    throw data_error(hevsim::detail::concat("dp::solve: terminal window [", end.lo, ", ", end.hi, "] is empty"));
  if (opt.threads < 1) throw data_error("dp::solve: threads must be >= 1, is 0");
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = stage.steps(), p = g.points;
  // cost_to_go[k·p + i]: least cost from grid point i at step k to the window.
  std::vector<double> cost_to_go((n + 1) * p, detail::unreachable);
  std::vector<detail::edge> lo(n + 1, {-inf, 0.0}), hi(n + 1, {inf, 0.0});
  for (std::size_t i = 0; i < p; ++i) {
    const double x = g.at(i);
    if (x >= end.lo && x <= end.hi) cost_to_go[n * p + i] = 0.0;
  }
  if (opt.boundary_line) lo[n] = {end.lo, 0.0}, hi[n] = {end.hi, 0.0};
  auto view = [&](std::size_t k) { return detail::cost_to_go_view{cost_to_go.data() + k * p, lo[k], hi[k]}; };

  // Backward: the grid points of a step split among the threads; the first
  // also finds the step's edges, which only the step before reads.
  const std::size_t threads = std::min(opt.threads, p);
  std::barrier sync(static_cast<std::ptrdiff_t>(threads));
  detail::on_threads(threads, [&](std::size_t t) {
    const std::size_t first = p * t / threads, past = p * (t + 1) / threads;
    for (std::size_t k = n; k-- > 0;) {
      const detail::cost_to_go_view next = view(k + 1);
      for (std::size_t i = first; i < past; ++i)
        cost_to_go[k * p + i] = detail::choose(stage, k, g.at(i), next, g).total;
      if (t == 0 && opt.boundary_line) {
        lo[k] = detail::find_edge(stage, k, next, g, true);
        hi[k] = detail::find_edge(stage, k, next, g, false);
      }
      sync.arrive_and_wait();
    }
  });

  solution s;
  s.states.push_back(x0);
  double x = x0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto best = detail::choose(stage, k, x, view(k + 1), g);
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
