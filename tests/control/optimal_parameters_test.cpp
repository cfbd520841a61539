// Each parameter of the optimal managers moves the result the way its
// definition says, at operating points worked by hand:
// - ECMS (parts/ecms.hpp) on a hand-made one-bus toy whose step the
//   manager tries its candidates on: the candidate picked as the
//   equivalence factor s rises, the SoC feedback s = s0 + gain·(target − SoC)
//   on both sides of the target and at gain 0, the SoC window and the
//   weight of a missed trace;
// - dp::solve (control/dynamic_programming.hpp) on toy stage models small
//   enough to enumerate: the final window, the grid against a brute-force
//   search, infeasible transitions and states, the interpolated
//   cost-to-go and the boundary line's upper edge;
// - ECMS's charge-sustaining bisection and dp::optimal_run's final window
//   and pass rule on the measured Prius over a one-minute synthetic trace,
//   checked against their definitions (no number of the program's own).
#include <doctest/doctest.h>

#include <hevsim/control/dynamic_programming.hpp>
#include <hevsim/parts/ecms.hpp>
#include <hevsim/parts/optimal_control.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/part.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "support/vehicles.hpp"

using namespace hevsim;

namespace {

// ---------------------------------------------------------------------------
// ECMS toy
// ---------------------------------------------------------------------------

using toy_candidates = dp::power_levels<>;  // {4 kW, 4 levels}: u = 0..4 is the engine at u kW
using toy_planned_control = dp::planned_control<toy_candidates>;

/// A hybrid reduced to one bus, with the interface ecms_control tries its
/// candidates on (initial_state, step, controller().candidates). At sample
/// k the wheels ask demand_kW[k]; candidate u runs the engine at u kW and
/// the battery gives the rest, lossless (chemical = electrical), at most
/// battery_max_kW (what it cannot give is unserved); each kW of it for a
/// step moves the SoC by 0.01. Fuel kW for P kW at the shaft: 2·P + 0.5·P²
/// (0 when off, no idle cost), so the ECMS cost of candidate u with the
/// battery giving D − u kW is, in kW,
///   J(u) = 2u + 0.5u² + s·(D − u),
/// least at u = s − 2: each unit of s moves the choice one kW toward the
/// engine.
struct ecms_toy {
  struct state_type {
    struct {
      double soc = 0.6;
    } battery;
    toy_planned_control::state_type control;
  };

  std::vector<double> demand_kW;
  toy_planned_control control{{4000.0, 4, {}}, {}};
  double battery_max_kW = 2.0;
  double soc_min = 0.3, soc_max = 0.9;
  double initial_soc = 0.6;

  static double fuel_kW(double p_kW) { return p_kW > 0.0 ? 2.0 * p_kW + 0.5 * p_kW * p_kW : 0.0; }

  [[nodiscard]] const toy_planned_control& controller() const noexcept { return control; }
  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept {
    state_type s;
    s.battery.soc = initial_soc;
    return s;
  }
  [[nodiscard]] parts::step_book step(state_type& s, const drive_cycle&, std::size_t k,
                                      const road_demand&) const noexcept {
    const double engine_kW = control.candidates(s.control.pick).power_W / 1000.0;
    const double wanted_kW = demand_kW[k] - engine_kW;
    const double battery_kW = std::min(wanted_kW, battery_max_kW);
    parts::step_book b;
    b.flows.sources.fuel = 1000.0 * fuel_kW(engine_kW);
    b.flows.sources.unserved = 1000.0 * (wanted_kW - battery_kW);
    b.flows.stored.battery = -1000.0 * battery_kW;
    const double next = s.battery.soc - 0.01 * battery_kW;
    if (next < soc_min || next > soc_max) b.events.soc_limited = true;
    else s.battery.soc = next;
    return b;
  }
};

/// One ECMS decision at sample 0 from the run's SoC `soc`: the candidate
/// picked (the engine's kW) and the manager's state after it.
struct ecms_decision {
  double engine_kW;
  dp::ecms_control<ecms_toy>::state_type state;
};
ecms_decision ecms_decide(const ecms_toy& toy, dp::equivalence f, double soc, double unserved_weight = 1e3) {
  dp::ecms_control<ecms_toy> m{toy, f, unserved_weight};
  m.validate();
  const drive_cycle c{"one", 1.0, {0.0}, {}, {}, false};
  const road_demand road{};
  const parts::step_context ctx{c, 0, 1.0, true, road, true};
  const int preview = 0;
  const parts::control_view<int, int> v{ctx, soc, {}, preview, preview, 0.0};
  ecms_decision d{0.0, {}};
  const parts::source_command cmd = m.command(d.state, v);
  d.engine_kW = cmd.power_W / 1000.0;
  CHECK(d.state.started);
  CHECK(static_cast<double>(d.state.shadow.control.pick) == d.engine_kW);  // the shadow ran what was commanded
  return d;
}

// ---------------------------------------------------------------------------
// DP toys
// ---------------------------------------------------------------------------

/// The SoC in per cent, so that every state a transition reaches is an
/// integer and exact in floating point: at step k the wheels ask
/// demand_kW[k]; control u (0..4) puts b = u − 2 kW on the battery (charge
/// 2 kW … discharge 2 kW, at most battery_max_kW), the engine the rest,
/// which must not be negative; each battery kW·step moves the SoC by 1 %.
/// Fuel (kW·step) for P kW: 1 + 2.5·P + 0.1·P² (0 off): fuel(1) = 3.6,
/// fuel(2) = 6.4, fuel(3) = 9.4, fuel(4) = 12.6, fuel(5) = 1 + 12.5 + 2.5 = 16.0,
/// fuel(6) = 1 + 15 + 3.6 = 19.6.
struct percent_toy {
  std::vector<double> demand_kW;
  double soc_lo = 50.0, soc_hi = 70.0;
  double battery_max_kW = 2.0;

  static double fuel(double p_kW) { return p_kW > 0.0 ? 1.0 + 2.5 * p_kW + 0.1 * p_kW * p_kW : 0.0; }

  [[nodiscard]] std::size_t steps() const { return demand_kW.size(); }
  [[nodiscard]] std::size_t controls(std::size_t) const { return 5; }
  [[nodiscard]] dp::transition operator()(std::size_t k, double soc, std::size_t u) const {
    const double b = static_cast<double>(u) - 2.0;
    const double engine_kW = demand_kW.at(k) - b;  // .at: a step index off the end throws
    const double next = soc - b;
    const bool ok = engine_kW >= 0.0 && b <= battery_max_kW && next >= soc_lo && next <= soc_hi;
    return {ok, fuel(engine_kW), next};
  }
};

/// Every control sequence of a percent_toy from `start`, by recursion: the
/// least cost of those that stay feasible and end in [end_lo, end_hi].
double brute_force(const percent_toy& h, std::size_t k, double soc, double end_lo, double end_hi) {
  if (k == h.steps()) return soc >= end_lo && soc <= end_hi ? 0.0 : std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t u = 0; u < 5; ++u) {
    const dp::transition t = h(k, soc, u);
    if (t.feasible) best = std::min(best, t.cost + brute_force(h, k + 1, t.next_state, end_lo, end_hi));
  }
  return best;
}

/// The cost of a plan on a percent_toy, recomputed from the toy's rules
/// (every transition must be feasible).
double plan_cost(const percent_toy& h, double start, const std::vector<std::size_t>& plan) {
  double soc = start, cost = 0.0;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const double b = static_cast<double>(plan[k]) - 2.0;
    cost += percent_toy::fuel(h.demand_kW[k] - b);
    soc -= b;
    CHECK(soc >= h.soc_lo);
    CHECK(soc <= h.soc_hi);
  }
  return cost;
}

/// Two steps whose cost-to-go is linear in the state, so that linear
/// interpolation between grid points is exact: step 0 from x either stays
/// (u = 0, cost 0) or moves to x + 0.2 for 1.8 (u = 1, only while x + 0.2
/// <= 1); step 1 has one control, cost 10·(1 − x), staying at x.
/// Cost-to-go before step 1: J1(x) = 10·(1 − x).
struct linear_toy {
  [[nodiscard]] std::size_t steps() const { return 2; }
  [[nodiscard]] std::size_t controls(std::size_t k) const { return k == 0 ? 2 : 1; }
  [[nodiscard]] dp::transition operator()(std::size_t k, double x, std::size_t u) const {
    if (k == 1) return {true, 10.0 * (1.0 - x), x};
    return u == 0 ? dp::transition{true, 0.0, x} : dp::transition{x + 0.2 <= 1.0 + 1e-12, 1.8, x + 0.2};
  }
};

}  // namespace

// ===========================================================================
// ECMS
// ===========================================================================

TEST_CASE("ecms: as the equivalence factor s rises the step moves from the battery to the engine") {
  // Demand D = 2 kW, gain 0 (s = s0 at any SoC). By hand, J(u) = 2u + 0.5u²
  // + s·(2 − u) kW for the engine at u kW (the toy's comment):
  //   u:      0     1          2     3           4
  //   J:      2s    2.5 + s    6     10.5 − s    16 − 2s
  // s = 1: 2, 3.5, 6, 9.5, 14            -> u = 0 (the battery gives 2 kW)
  // s = 3: 6, 5.5, 6, 7.5, 10            -> u = 1
  // s = 4: 8, 6.5, 6, 6.5, 8             -> u = 2 (the battery idle)
  // s = 5: 10, 7.5, 6, 5.5, 6            -> u = 3 (the battery charged 1 kW)
  // s = 6: 12, 8.5, 6, 4.5, 4            -> u = 4 (charged 2 kW)
  const ecms_toy toy{{2.0}};
  const double s_values[] = {1.0, 3.0, 4.0, 5.0, 6.0};
  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(s_values[i]);
    const ecms_decision d = ecms_decide(toy, dp::equivalence{s_values[i], 0.0, 0.6}, 0.6);
    CHECK(d.engine_kW == static_cast<double>(i));
    // The shadow holds the state after the chosen step: SoC − 0.01·(2 − u).
    CHECK(d.state.shadow.battery.soc == doctest::Approx(0.6 - 0.01 * (2.0 - static_cast<double>(i))).epsilon(1e-12));
  }
}

TEST_CASE("ecms: the SoC feedback raises s below the target and lowers it above, gain 0 is the plain factor") {
  // s0 = 4, gain = 10, target 0.6: s = 4 + 10·(0.6 − SoC) (ecms.hpp's
  // definition): SoC 0.4 -> 6, 0.5 -> 5, 0.6 -> 4, 0.7 -> 3. With the table
  // of the previous case (D = 2 kW): u = 4, 3, 2, 1: the engine's share,
  // hence the charging, grows as the SoC falls below the target and shrinks
  // above it. The run's SoC (the view's) is what counts, not the toy's
  // initial 0.6 that the manager's shadow starts from.
  const ecms_toy toy{{2.0}};
  const dp::equivalence fed{4.0, 10.0, 0.6};
  CHECK(fed.at(0.4) == doctest::Approx(6.0).epsilon(1e-12));
  CHECK(fed.at(0.5) == doctest::Approx(5.0).epsilon(1e-12));
  CHECK(fed.at(0.6) == 4.0);
  CHECK(fed.at(0.7) == doctest::Approx(3.0).epsilon(1e-12));
  CHECK(ecms_decide(toy, fed, 0.4).engine_kW == 4.0);
  CHECK(ecms_decide(toy, fed, 0.5).engine_kW == 3.0);
  CHECK(ecms_decide(toy, fed, 0.6).engine_kW == 2.0);
  CHECK(ecms_decide(toy, fed, 0.7).engine_kW == 1.0);
  // The SoC after the step starts from the run's SoC: 0.5 − 0.01·(2 − 3) = 0.51.
  CHECK(ecms_decide(toy, fed, 0.5).state.shadow.battery.soc == doctest::Approx(0.51).epsilon(1e-12));

  // Gain 0: s = s0 = 4 at every SoC, so u = 2 wherever the SoC is.
  const dp::equivalence plain{4.0, 0.0, 0.6};
  for (double soc : {0.4, 0.5, 0.6, 0.7}) {
    CAPTURE(soc);
    CHECK(plain.at(soc) == 4.0);
    CHECK(ecms_decide(toy, plain, soc).engine_kW == 2.0);
  }
  // The target moves the neutral point: target 0.5, SoC 0.5 -> s = s0 = 4 -> u = 2.
  CHECK(ecms_decide(toy, dp::equivalence{4.0, 10.0, 0.5}, 0.5).engine_kW == 2.0);
  CHECK_THROWS_AS((dp::equivalence{4.0, -1.0, 0.6}.validate()), data_error);
}

TEST_CASE("ecms: a candidate that would leave the SoC window is never picked, however cheap") {
  // s = 1, D = 2 kW: unconstrained, u = 0 (J = 2, the previous table). From
  // SoC 0.305 with the window's floor at 0.3, u = 0 (battery 2 kW, SoC
  // 0.285) and u = 1 (1 kW, 0.295) would leave it; u = 2 (J = 6), u = 3
  // (9.5), u = 4 (14) stay: u = 2.
  const ecms_toy toy{{2.0}};
  const ecms_decision d = ecms_decide(toy, dp::equivalence{1.0, 0.0, 0.6}, 0.305);
  CHECK(d.engine_kW == 2.0);
  CHECK(d.state.shadow.battery.soc == doctest::Approx(0.305).epsilon(1e-12));
  // At the top of the window, charging is what is refused: s = 6 would
  // charge 2 kW (u = 4), but from 0.895 under a ceiling of 0.9 only u = 2
  // (0.895) and below stay, and of u = 0, 1, 2 (12, 8.5, 6) u = 2 is least.
  CHECK(ecms_decide(toy, dp::equivalence{6.0, 0.0, 0.6}, 0.895).engine_kW == 2.0);
}

TEST_CASE("ecms: trace not delivered costs unserved_weight per W, so the engine covers what the pack cannot") {
  // D = 5 kW, the pack gives at most 2 kW, s = 1. Candidate u leaves
  // max(0, 3 − u) kW unserved; in kW,
  //   J(u) = 2u + 0.5u² + 1·min(5 − u, 2) + w·max(0, 3 − u).
  // w = 1000 (the default): u = 0: 2 + 3000, u = 1: 4.5 + 2000, u = 2:
  // 8 + 1000, u = 3: 10.5 + 2 = 12.5, u = 4: 16 + 1 = 17 -> u = 3.
  // w = 0 (a missed trace free): u = 0: 0 + 2 = 2 is least -> u = 0.
  const ecms_toy toy{{5.0}};
  const dp::equivalence f{1.0, 0.0, 0.6};
  CHECK(ecms_decide(toy, f, 0.6).engine_kW == 3.0);
  CHECK(ecms_decide(toy, f, 0.6, 0.0).engine_kW == 0.0);
  // w = 0.5: u = 0: 2 + 1.5 = 3.5, u = 1: 4.5 + 1 = 5.5, u = 2: 8.5 -> u = 0;
  // w = 5: u = 0: 17, u = 1: 14.5, u = 2: 13, u = 3: 12.5 -> u = 3.
  CHECK(ecms_decide(toy, f, 0.6, 0.5).engine_kW == 0.0);
  CHECK(ecms_decide(toy, f, 0.6, 5.0).engine_kW == 3.0);
}

// ===========================================================================
// dp::solve
// ===========================================================================

TEST_CASE("dp::solve: a tighter final window can only raise the optimal cost, by the amounts worked by hand") {
  // Two steps of 2 kW from 60 %, toy window 50..70 %, grid every 1 %. The
  // end is 60 − (b0 + b1) %, the cost fuel(2 − b0) + fuel(2 − b1):
  // - window 56..64 (|b0 + b1| <= 4): b = 2, 2, engine off: 0, ends at 56;
  // - window 58..62 (|b0 + b1| <= 2): b0 + b1 = 2 with (2, 0) or (0, 2):
  //   0 + 6.4 = 6.4 (1, 1: 7.2; sums below 2 cost at least 9.4), ends at 58;
  // - window 59..61 (sum in −1..1): (2, −1) or (−1, 2): 0 + 9.4 = 9.4
  //   ((1, 0): 10.0; sum 0: (2, −2) 12.6, (0, 0) 12.8), ends at 59;
  // - window 60..60: (2, −2) or (−2, 2): 12.6, ends at 60.
  // Each window's optimum lies on its lower end or inside it: grid points
  // exactly on a window's end belong to the window.
  const percent_toy h{{2.0, 2.0}};
  const dp::state_grid grid{50.0, 70.0, 21};
  struct expected {
    double lo, hi, cost, end;
  };
  const expected cases[] = {{56.0, 64.0, 0.0, 56.0}, {58.0, 62.0, 6.4, 58.0}, {59.0, 61.0, 9.4, 59.0},
                            {60.0, 60.0, 12.6, 60.0}};
  double previous = -1.0;
  for (const expected& e : cases) {
    CAPTURE(e.lo);
    const dp::solution s = dp::solve(h, grid, 60.0, {e.lo, e.hi});
    REQUIRE(s.feasible);
    CHECK(s.cost == doctest::Approx(e.cost).epsilon(1e-12));
    CHECK(s.states.back() == e.end);
    CHECK(s.cost == doctest::Approx(plan_cost(h, 60.0, s.controls)).epsilon(1e-12));
    CHECK(s.cost >= previous);
    previous = s.cost;
  }
  // The window's upper end counts too: 54..56 holds the free optimum (56,
  // both steps on the battery) at its top: cost 0, controls 4, 4. Solved
  // without the boundary line: with it, the plan is reported infeasible
  // (58, where it is at step 1, is exactly the upper edge of step 1, which
  // the line's bisection locates only to within 1e-7 of a spacing below it,
  // while the cost-to-go admits states only 1e-9 of a spacing past an edge).
  dp::solve_options plain;
  plain.boundary_line = false;
  const dp::solution top = dp::solve(h, grid, 60.0, {54.0, 56.0}, plain);
  REQUIRE(top.feasible);
  CHECK(top.cost == 0.0);
  CHECK(top.controls == std::vector<std::size_t>{4, 4});
  CHECK(top.states == std::vector<double>{60.0, 58.0, 56.0});
}

TEST_CASE("dp::solve: the optimum of a hand-enumerated two-step plan, and a solution's cost is its plan's") {
  // Demand 1 then 5 kW, from 60 % back to 60 %: b1 = −b0, and b0 <= 1 (the
  // engine's 1 − b0 >= 0). The four plans:
  //   b0 = −2: fuel(3) + fuel(3) = 9.4 + 9.4 = 18.8
  //   b0 = −1: fuel(2) + fuel(4) = 6.4 + 12.6 = 19.0
  //   b0 =  0: fuel(1) + fuel(5) = 3.6 + 16.0 = 19.6
  //   b0 =  1: fuel(0) + fuel(6) = 0 + 19.6 = 19.6
  // -> 18.8 with controls u = b + 2 = 0, 4.
  const percent_toy h{{1.0, 5.0}};
  const dp::solution s = dp::solve(h, dp::state_grid{50.0, 70.0, 21}, 60.0, {60.0, 60.0});
  REQUIRE(s.feasible);
  CHECK(s.cost == doctest::Approx(18.8).epsilon(1e-12));
  CHECK(s.controls == std::vector<std::size_t>{0, 4});
  CHECK(s.states == std::vector<double>{60.0, 62.0, 60.0});
  CHECK(plan_cost(h, 60.0, s.controls) == doctest::Approx(s.cost).epsilon(1e-12));
}

TEST_CASE("dp::solve: a finer grid reaches the brute-force optimum, a coarser one never beats it") {
  // Six steps from 60 % back to 60 %: the least cost over all 5^6 sequences
  // (brute force, an independent search). A grid with a point on every
  // integer SoC (spacing 1, 0.5, 0.25) holds every state a sequence
  // reaches, so interpolation adds nothing and dynamic programming is exact;
  // on a coarser grid (spacing 2, 5, 10) the plan found is still a feasible
  // sequence, so its cost is at least the optimum, and recomputed from the
  // toy's rules it is the solution's.
  const percent_toy h{{0.0, 3.0, 1.0, 4.0, 2.5, 5.0}};
  const double bf = brute_force(h, 0, 60.0, 60.0, 60.0);
  REQUIRE(std::isfinite(bf));
  for (std::size_t points : {21u, 41u, 81u}) {
    CAPTURE(points);
    const dp::solution s = dp::solve(h, dp::state_grid{50.0, 70.0, points}, 60.0, {60.0, 60.0});
    REQUIRE(s.feasible);
    CHECK(s.cost == doctest::Approx(bf).epsilon(1e-12));
  }
  for (std::size_t points : {11u, 5u, 3u}) {
    CAPTURE(points);
    const dp::solution s = dp::solve(h, dp::state_grid{50.0, 70.0, points}, 60.0, {60.0, 60.0});
    REQUIRE(s.feasible);
    CHECK(s.cost >= bf * (1.0 - 1e-12));
    CHECK(s.states.back() == 60.0);
    CHECK(plan_cost(h, 60.0, s.controls) == doctest::Approx(s.cost).epsilon(1e-12));
  }
}

TEST_CASE("dp::solve: an infeasible transition is never taken and a state with none feasible costs infinity") {
  // One step of 2 kW, any end in 50..70 %: unconstrained, b = 2 (engine
  // off, cost 0). With the pack limited to 1 kW, b = 2 is infeasible and
  // the best is b = 1: fuel(1) = 3.6, control 3, ends at 59.
  percent_toy h{{2.0}};
  const dp::state_grid grid{50.0, 70.0, 21};
  const dp::solution free = dp::solve(h, grid, 60.0, {50.0, 70.0});
  REQUIRE(free.feasible);
  CHECK(free.cost == 0.0);
  CHECK(free.controls == std::vector<std::size_t>{4});
  h.battery_max_kW = 1.0;
  const dp::solution limited = dp::solve(h, grid, 60.0, {50.0, 70.0});
  REQUIRE(limited.feasible);
  CHECK(limited.cost == doctest::Approx(3.6).epsilon(1e-12));
  CHECK(limited.controls == std::vector<std::size_t>{3});
  CHECK(limited.states.back() == 59.0);

  // From 52 % with the toy's window at 55..65 %, every move (the engine's
  // 0 − b >= 0: b <= 0, to 52..54) leaves the window: no plan, reported
  // infeasible and empty.
  percent_toy narrow{{0.0}};
  narrow.soc_lo = 55.0;
  narrow.soc_hi = 65.0;
  const dp::solution none = dp::solve(narrow, grid, 52.0, {50.0, 70.0});
  CHECK_FALSE(none.feasible);
  CHECK(none.controls.empty());
  CHECK(none.states.empty());

  // The cost-to-go itself: between a reachable point (0) and an unreachable
  // one with no edge between, +inf; off the edges, +inf.
  constexpr double inf = std::numeric_limits<double>::infinity();
  const dp::state_grid g3{0.0, 2.0, 3};
  const double j[3] = {0.0, inf, 4.0};
  const dp::detail::edge no_lo{-inf, 0.0}, no_hi{inf, 0.0};
  CHECK(dp::detail::interpolate(j, g3, no_lo, no_hi, 0.5) == inf);
  CHECK(dp::detail::interpolate(j, g3, no_lo, no_hi, 1.5) == inf);
  CHECK(dp::detail::interpolate(j, g3, no_lo, no_hi, 0.0) == 0.0);
  CHECK(dp::detail::interpolate(j, g3, no_lo, no_hi, 2.0) == 4.0);
  CHECK(dp::detail::interpolate(j, g3, no_lo, dp::detail::edge{1.5, 0.0}, 1.75) == inf);
  CHECK(dp::detail::interpolate(j, g3, no_lo, no_hi, 2.5) == inf);
  // With an edge between, the state interpolates toward the edge instead:
  // lower edge at 0.5 costing 6, point 1 costing 2: at 0.875 (0.75 of the
  // way) 6 + 0.75·(2 − 6) = 3; below the edge, +inf. Upper edge at 1.5
  // costing 8, point 1 costing 2: at 1.375, 2 + 0.75·(8 − 2) = 6.5.
  const double j_lo[3] = {inf, 2.0, 4.0}, j_hi[3] = {0.0, 2.0, inf};
  CHECK(dp::detail::interpolate(j_lo, g3, dp::detail::edge{0.5, 6.0}, no_hi, 0.875) == doctest::Approx(3.0));
  CHECK(dp::detail::interpolate(j_lo, g3, dp::detail::edge{0.5, 6.0}, no_hi, 0.25) == inf);
  CHECK(dp::detail::interpolate(j_hi, g3, no_lo, dp::detail::edge{1.5, 8.0}, 1.375) == doctest::Approx(6.5));
}

TEST_CASE("dp::solve: the cost-to-go is interpolated linearly between grid points, each weight on its side") {
  // linear_toy on the grid 0, 0.25, …, 1, from 0.5: J1 at the points is
  // 10, 7.5, 5, 2.5, 0. Staying costs 0 + J1(0.5) = 5. Moving to 0.7 (0.8
  // of the way from 0.5 to 0.75) costs 1.8 + J1(0.7) = 1.8 + (5 + 0.8·(2.5
  // − 5)) = 1.8 + 3 = 4.8 < 5: move. (The weights the other way round
  // would read 2.5 + 0.8·(5 − 2.5) = 4.5 and stay.)
  const dp::solution s = dp::solve(linear_toy{}, dp::state_grid{0.0, 1.0, 5}, 0.5, {0.0, 1.0});
  REQUIRE(s.feasible);
  CHECK(s.controls == std::vector<std::size_t>{1, 0});
  CHECK(s.cost == doctest::Approx(4.8).epsilon(1e-12));
  CHECK(s.states.back() == doctest::Approx(0.7).epsilon(1e-12));
  // The same by the interpolation alone: 0.25 of the way from 10 to 7.5 is 9.375.
  const double j[5] = {10.0, 7.5, 5.0, 2.5, 0.0};
  constexpr double inf = std::numeric_limits<double>::infinity();
  const dp::state_grid g{0.0, 1.0, 5};
  CHECK(dp::detail::interpolate(j, g, {-inf, 0.0}, {inf, 0.0}, 0.0625) == doctest::Approx(9.375).epsilon(1e-12));
  CHECK(dp::detail::interpolate(j, g, {-inf, 0.0}, {inf, 0.0}, 0.7) == doctest::Approx(3.0).epsilon(1e-12));
}

TEST_CASE("dp::solve: the boundary line's upper edge lets the optimum come within a grid spacing of it") {
  // Grid 54, 57, 60, 63, 66 % (spacing 3), demand 3 then 1 kW, back to 60 %
  // exactly. The plans (b1 = −b0, b1 <= 1 for the engine's 1 − b1 >= 0):
  //   b0 = −1: fuel(4) + fuel(0) = 12.6           (charge to 61, then the battery)
  //   b0 =  0: fuel(3) + fuel(1) = 9.4 + 3.6 = 13.0
  //   b0 =  1: fuel(2) + fuel(2) = 12.8           (via 59)
  //   b0 =  2: fuel(1) + fuel(3) = 13.0
  // 61 lies between 60 and 63, from which 60 cannot be reached in one step
  // (the battery may give only 1 kW at step 1): only the upper edge of step
  // 1 (61: the greatest SoC whose least charging move, b = 1, lands on 60)
  // makes it reachable. Without the line, 59 and 61 are both unreachable and
  // the plan stays at 60 (13.0).
  percent_toy h{{3.0, 1.0}};
  h.soc_lo = 54.0;
  h.soc_hi = 66.0;
  const dp::state_grid grid{54.0, 66.0, 5};
  CHECK(brute_force(h, 0, 60.0, 60.0, 60.0) == doctest::Approx(12.6).epsilon(1e-12));
  const dp::solution with_line = dp::solve(h, grid, 60.0, {60.0, 60.0});
  REQUIRE(with_line.feasible);
  CHECK(with_line.cost == doctest::Approx(12.6).epsilon(1e-12));
  CHECK(with_line.controls == std::vector<std::size_t>{1, 3});
  dp::solve_options plain;
  plain.boundary_line = false;
  const dp::solution without = dp::solve(h, grid, 60.0, {60.0, 60.0}, plain);
  REQUIRE(without.feasible);
  CHECK(without.cost == doctest::Approx(13.0).epsilon(1e-12));
  CHECK(without.controls == std::vector<std::size_t>{2, 2});
}

// ===========================================================================
// The charge-sustaining bisection and dp::optimal_run on a real hybrid
// ===========================================================================

namespace {

/// One minute: 1 m/s² up to 15 m/s, 25 s at 15 m/s, 1 m/s² down, at rest to 60 s.
drive_cycle one_minute() {
  drive_cycle c{"one_minute", 1.0, {}, {}, {}, false};
  for (int k = 0; k <= 60; ++k)
    c.speed_mps.push_back(k <= 15 ? k : k <= 40 ? 15.0 : std::max(0.0, 15.0 - (k - 40)));
  return c;
}

}  // namespace

TEST_CASE("ecms: on the Prius a higher s0 or a feedback gain ends the SoC higher, the bisection lands on a midpoint") {
  // The definitions: s0 is the price of a joule from the battery, so a
  // dearer one (6 against 1) leaves more in it at the end; with s0 = 1 the
  // SoC falls below its target (the start), and a positive gain raises s as
  // it does, so the run ends higher than with gain 0.
  // equivalence_for_charge_sustaining bisects [1, 5]: after its two end
  // runs, each run is at the midpoint of the bracket left, so the s0 it
  // returns after `runs` runs is 1 + 4·m / 2^(runs − 2) with m odd, and its
  // run is the plain ECMS run at that s0.
  const auto pt = hevsim_test::make_split_default(hevsim_test::prius_measured_knobs());
  const drive_cycle c = one_minute();
  const prepared_cycle<> pc(c, pt.body());
  const best_efficiency_line line(pt.drive().engine);
  const dp::power_levels<dp::line_speed> cand{line.max_power_W(), 5, {line}};
  const double target = pt.parameters().initial_soc;
  auto ecms_dsoc = [&](double s0, double gain) {
    return simulate(dp::with_ecms(pt, cand, dp::equivalence{s0, gain, target}), pc).delta_soc();
  };
  const double cheap = ecms_dsoc(1.0, 0.0), dear = ecms_dsoc(6.0, 0.0);
  CHECK(cheap < 0.0);
  CHECK(dear > cheap);
  CHECK(ecms_dsoc(1.0, 100.0) > cheap);

  const double tol = 0.002;
  const dp::charge_sustaining_ecms e =
      dp::equivalence_for_charge_sustaining(pt, cand, pc, dp::equivalence{2.5, 0.0, target}, 1.0, 5.0, tol);
  REQUIRE(e.converged);
  CHECK(std::abs(e.run.delta_soc()) <= tol);
  REQUIRE(e.runs >= 3);
  CHECK(e.factor.s0 > 1.0);
  CHECK(e.factor.s0 < 5.0);
  const double m = (e.factor.s0 - 1.0) / 4.0 * std::ldexp(1.0, e.runs - 2);
  CHECK(m == std::round(m));
  CHECK(std::fmod(m, 2.0) == 1.0);
  CHECK(e.factor.gain == 0.0);
  CHECK(e.factor.soc_target == target);
  CHECK(e.run.delta_soc() == ecms_dsoc(e.factor.s0, 0.0));
}

TEST_CASE("dp::optimal_run: soc_tolerance is the window start plus or minus it, pass_tolerance decides the passes") {
  // By optimal_options' definitions: a tolerance t is the final window
  // [x0 − t, x0 + t] (the same plan, bit for bit, as that window given);
  // the passes stop at the first whose replay costs within pass_tolerance
  // of its plan, so a tolerance of 1 (a replay within 100 % of its plan)
  // stops after one pass, and a tolerance of 0 runs all passes unless a
  // replay matches its plan exactly.
  const auto pt = hevsim_test::make_split_default(hevsim_test::prius_measured_knobs());
  const drive_cycle c = one_minute();
  const prepared_cycle<> pc(c, pt.body());
  const best_efficiency_line line(pt.drive().engine);
  const dp::power_levels<dp::line_speed> cand{line.max_power_W(), 5, {line}};
  const double x0 = pt.parameters().initial_soc;
  dp::optimal_options o;
  o.grid = {0.45, 0.75, 31};
  o.soc_tolerance = 0.01;
  o.passes = 1;
  const auto by_tolerance = dp::optimal_run(pt, cand, pc, o);
  o.window = dp::terminal_window{x0 - 0.01, x0 + 0.01};
  const auto by_window = dp::optimal_run(pt, cand, pc, o);
  CHECK(by_tolerance.plan.controls == by_window.plan.controls);
  CHECK(by_tolerance.plan.cost == by_window.plan.cost);
  CHECK(by_tolerance.run.final_soc >= x0 - 0.01 - 1e-9);
  CHECK(by_tolerance.run.final_soc <= x0 + 0.01 + 1e-9);

  o.window.reset();
  o.passes = 3;
  o.pass_tolerance = 1.0;
  const auto loose = dp::optimal_run(pt, cand, pc, o);
  CHECK(loose.passes == 1);
  CHECK(loose.plan.controls == by_tolerance.plan.controls);  // the first pass is the one-pass run
  o.pass_tolerance = 0.0;
  const auto strict = dp::optimal_run(pt, cand, pc, o);
  CHECK((strict.passes == 3 || strict.replay_cost_J == strict.plan.cost));
}
