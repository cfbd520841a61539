// Unit tests for control/dynamic_programming.hpp on a toy hybrid small
// enough to solve by exhaustive search: four steps, five battery powers a
// step, the state of charge on a grid that every transition lands on, so
// that the grid's interpolation adds nothing and the optimum found by
// dynamic programming must equal the brute-force one exactly.
#include <doctest/doctest.h>

#include <hevsim/control/dynamic_programming.hpp>
#include <hevsim/core/error.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

using namespace hevsim;

namespace {

/// A hybrid reduced to its energy split: at step k the wheels ask demand[k]
/// kW; the battery delivers b = u − 2 kW (u = 0..4: charge 2 kW … discharge
/// 2 kW) and the engine the rest, which must not be negative (no engine
/// braking into the pack here). Each battery kW·step moves the SoC by 0.01.
/// Fuel, kW of fuel for P kW at the shaft: off (0) at P = 0, else an idle
/// cost plus a rising marginal cost, so that running the engine is worth it
/// only at some load and the split is not trivial.
struct toy_hybrid {
  std::vector<double> demand_kW;
  double soc_lo = 0.55, soc_hi = 0.65;

  static double fuel(double p_kW) { return p_kW > 0.0 ? 1.0 + 2.5 * p_kW + 0.1 * p_kW * p_kW : 0.0; }

  [[nodiscard]] std::size_t steps() const { return demand_kW.size(); }
  [[nodiscard]] std::size_t controls(std::size_t) const { return 5; }
  [[nodiscard]] dp::transition operator()(std::size_t k, double soc, std::size_t u) const {
    const double battery_kW = static_cast<double>(u) - 2.0;
    const double engine_kW = demand_kW[k] - battery_kW;
    const double next = soc - 0.01 * battery_kW;
    const bool ok = engine_kW >= 0.0 && next >= soc_lo - 1e-12 && next <= soc_hi + 1e-12;
    return {ok, fuel(engine_kW), next};
  }
};

/// Every one of the 5^N control sequences, in integer SoC steps (no round-off):
/// the least fuel of those that stay in the window and end where they started.
struct brute_force_result {
  double cost = std::numeric_limits<double>::infinity();
  std::size_t sequences_feasible = 0;
};
brute_force_result brute_force(const toy_hybrid& h, int soc_start_centi, int soc_lo_centi, int soc_hi_centi) {
  brute_force_result best;
  const std::size_t n = h.steps();
  std::size_t total = 1;
  for (std::size_t k = 0; k < n; ++k) total *= 5;
  for (std::size_t code = 0; code < total; ++code) {
    std::size_t c = code;
    int soc = soc_start_centi;
    double cost = 0.0;
    bool ok = true;
    for (std::size_t k = 0; k < n && ok; ++k) {
      const int b = static_cast<int>(c % 5) - 2;
      c /= 5;
      const double engine_kW = h.demand_kW[k] - b;
      soc -= b;
      ok = engine_kW >= 0.0 && soc >= soc_lo_centi && soc <= soc_hi_centi;
      cost += toy_hybrid::fuel(engine_kW);
    }
    if (!ok || soc != soc_start_centi) continue;
    ++best.sequences_feasible;
    if (cost < best.cost) best.cost = cost;
  }
  return best;
}

}  // namespace

TEST_CASE("dp: on a four-step toy hybrid the optimum equals the brute-force search over all 625 sequences") {
  const dp::state_grid grid{0.55, 0.65, 11};  // every 0.01: each transition lands on a point
  for (const std::vector<double>& demand : {std::vector<double>{0.0, 3.0, 1.0, 4.0}, std::vector<double>{2.0, 2.0, 0.5, 6.0},
                                            std::vector<double>{1.0, 0.0, 0.0, 1.0}}) {
    const toy_hybrid h{demand};
    CAPTURE(demand[0]);
    CAPTURE(demand[3]);
    const brute_force_result bf = brute_force(h, 60, 55, 65);
    REQUIRE(bf.sequences_feasible > 0);
    const dp::solution s = dp::solve(h, grid, 0.60, {0.60 - 1e-9, 0.60 + 1e-9});
    REQUIRE(s.feasible);
    CHECK(s.cost == doctest::Approx(bf.cost).epsilon(1e-12));
    // The returned sequence is the one that costs that, ends where it began
    // and stays in the window.
    REQUIRE(s.controls.size() == 4);
    REQUIRE(s.states.size() == 5);
    double replayed = 0.0;
    double soc = 0.60;
    for (std::size_t k = 0; k < 4; ++k) {
      const dp::transition t = h(k, soc, s.controls[k]);
      CHECK(t.feasible);
      replayed += t.cost;
      soc = t.next_state;
      CHECK(soc == doctest::Approx(s.states[k + 1]).epsilon(1e-12));
    }
    CHECK(replayed == doctest::Approx(s.cost).epsilon(1e-12));
    CHECK(soc == doctest::Approx(0.60).epsilon(1e-12));
  }
}

TEST_CASE("dp: by hand, one step of 2 kW with a full-swing window puts the 2 kW on the battery") {
  // One step, demand 2 kW, start 0.60, any end in [0.55, 0.65]: the battery
  // can give 2 kW (engine off, fuel 0, SoC 0.58), which beats 1 kW (engine 1 kW:
  // 1 + 2.5 + 0.1 = 3.6) and 0 kW (engine 2 kW: 1 + 5 + 0.4 = 6.4).
  const toy_hybrid h{{2.0}};
  const dp::solution s = dp::solve(h, dp::state_grid{0.55, 0.65, 11}, 0.60, {0.55, 0.65});
  REQUIRE(s.feasible);
  CHECK(s.cost == 0.0);
  CHECK(s.controls == std::vector<std::size_t>{4});
  CHECK(s.states[1] == doctest::Approx(0.58));
}

TEST_CASE("dp: a window no sequence can reach is reported infeasible, not clipped") {
  // Two steps move the SoC by at most 0.04: 0.60 cannot reach 0.65.
  const toy_hybrid h{{0.0, 0.0}};
  const dp::solution s = dp::solve(h, dp::state_grid{0.55, 0.65, 11}, 0.60, {0.65, 0.65});
  CHECK_FALSE(s.feasible);
  CHECK(s.controls.empty());
}

TEST_CASE("dp: a grid, start or window that cannot be used is a data_error naming it") {
  const toy_hybrid h{{1.0}};
  CHECK_THROWS_WITH_AS((void)dp::solve(h, dp::state_grid{0.6, 0.5, 11}, 0.55, {0.5, 0.6}),
                       doctest::Contains("dp::state_grid: needs finite lo < hi"), data_error);
  CHECK_THROWS_WITH_AS((void)dp::solve(h, dp::state_grid{0.5, 0.6, 1}, 0.55, {0.5, 0.6}),
                       doctest::Contains("points must be >= 2, is 1"), data_error);
  CHECK_THROWS_WITH_AS((void)dp::solve(h, dp::state_grid{0.5, 0.6, 11}, 0.7, {0.5, 0.6}),
                       doctest::Contains("dp::solve: start 0.69"), data_error);
  CHECK_THROWS_WITH_AS((void)dp::solve(h, dp::state_grid{0.5, 0.6, 11}, 0.55, {0.6, 0.5}),
                       doctest::Contains("terminal window"), data_error);
}

TEST_CASE("dp: the boundary line lets the optimum come within a grid spacing of the edge, as brute force does") {
  // Moves of 0.01 on a grid of spacing 0.03, demand 1 then 3 kW, back to
  // 0.60 exactly. By hand: the battery gives 1 kW first (engine off, SoC
  // 0.59) and takes 1 kW back (engine 4 kW: 1 + 10 + 1.6 = 12.6); staying
  // at 0.60 costs 3.6 + 9.4 = 13.0, the other splits 12.8 and 13.0. 0.59
  // lies between 0.57 (from which 0.60 is out of reach) and 0.60, so plain
  // interpolation calls it unreachable and keeps to 0.60; the lower edge
  // of step 1 (0.58) makes it reachable.
  toy_hybrid h{{1.0, 3.0}};
  h.soc_lo = 0.54;
  h.soc_hi = 0.66;
  const dp::state_grid grid{0.54, 0.66, 5};
  const dp::terminal_window end{0.60 - 1e-9, 0.60 + 1e-9};
  const brute_force_result bf = brute_force(h, 60, 54, 66);
  CHECK(bf.cost == doctest::Approx(12.6).epsilon(1e-12));

  const dp::solution with_line = dp::solve(h, grid, 0.60, end);
  REQUIRE(with_line.feasible);
  CHECK(with_line.cost == doctest::Approx(bf.cost).epsilon(1e-12));
  CHECK(with_line.controls == std::vector<std::size_t>{3, 1});

  dp::solve_options plain;
  plain.boundary_line = false;
  const dp::solution without = dp::solve(h, grid, 0.60, end, plain);
  REQUIRE(without.feasible);
  CHECK(without.cost == doctest::Approx(13.0).epsilon(1e-12));
  CHECK(without.controls == std::vector<std::size_t>{2, 2});
}

TEST_CASE("dp: the optimum does not depend on the number of threads") {
  toy_hybrid h{{0.0, 3.0, 1.0, 4.0, 2.5, 0.5, 6.0, 1.0, 0.0, 3.5, 2.0, 1.5}};
  h.soc_lo = 0.50;
  h.soc_hi = 0.70;
  const dp::state_grid grid{0.50, 0.70, 29};  // spacing 1/140: transitions land between points
  const dp::terminal_window end{0.595, 0.605};
  const dp::solution one = dp::solve(h, grid, 0.60, end);
  REQUIRE(one.feasible);
  for (std::size_t threads : {2, 3, 7}) {
    dp::solve_options o;
    o.threads = threads;
    const dp::solution many = dp::solve(h, grid, 0.60, end, o);
    CAPTURE(threads);
    CHECK(many.feasible);
    CHECK(many.controls == one.controls);
    CHECK(many.cost == one.cost);
  }
  dp::solve_options none;
  none.threads = 0;
  CHECK_THROWS_WITH_AS((void)dp::solve(h, grid, 0.60, end, none), doctest::Contains("threads must be >= 1, is 0"),
                       data_error);
}
