// Optimal energy management of composed hybrids (parts/optimal_control.hpp):
// the candidate commands by hand, the planned manager, and dynamic
// programming over two of the library's hybrids on the UDDS, whose replayed
// run must close its energy balance, end where it started and burn no more
// than the rule-based manager once that one is SoC-corrected (the optimum
// over a set of controls that includes what the rule does, up to the grid).
#include <doctest/doctest.h>

#include <hevsim/parts/ecms.hpp>
#include <hevsim/parts/optimal_control.hpp>
#include <hevsim/core/soc_correction.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

#include "support/test_support.hpp"
#include "support/vehicles.hpp"

using namespace hevsim;
using namespace hevsim_test;

namespace {

drive_cycle udds_cycle() {
  io::cycle_options o;
  o.name = "udds";
  return io::load_cycle(data_path("cycles/udds.csv"), o);
}

/// The rule-based run's fuel at ΔSoC = 0 (SAE J1711's two-run method), J.
template <class PT>
double corrected_fuel_J(const PT& pt, const drive_cycle& c) {
  const double soc = pt.parameters().initial_soc;
  const linear_soc_result r =
      linear_soc_correction([&](double s) { return simulate(pt.with_initial_soc(s), c); }, soc - 0.05, soc + 0.05);
  REQUIRE(r.valid);
  return r.fuel_J_per_m * r.a.distance_m;
}

template <class PT, class Candidates>
void check_optimal_run(const PT& pt, const Candidates& candidates, const dp::optimal_options& o) {
  const drive_cycle c = udds_cycle();
  const prepared_cycle<> pc(c, pt.body());
  const auto opt = dp::optimal_run(pt, candidates, pc, o);
  const run_result& r = opt.run;
  CHECK(r.variant == "default DP");
  // The replay is an ordinary run: its balance closes to round-off.
  CHECK(r.balance_residual() < 1e-12);
  CHECK(r.counters.trace_missed.steps == 0);
  // Charge-sustaining within the stated tolerance.
  CHECK(std::abs(r.delta_soc()) <= o.soc_tolerance);
  // The plan's own prediction and the replay agree (the reference states
  // converged): the cost is fuel alone when nothing is unserved.
  CHECK(r.fuel_J == doctest::Approx(opt.plan.cost).epsilon(0.01));
  // No worse than the rule, corrected to ΔSoC = 0.
  const double rule = corrected_fuel_J(pt, c);
  MESSAGE("DP fuel ", r.fuel_J / 1e6, " MJ against the rule's ", rule / 1e6, " MJ");
  CHECK(r.fuel_J <= rule);

  // ECMS with the same candidates, its factor found for ΔSoC = 0: an
  // ordinary run that closes its balance, between the optimum and the rule.
  dp::equivalence f;
  f.soc_target = pt.parameters().initial_soc;
  const dp::charge_sustaining_ecms e = dp::equivalence_for_charge_sustaining(pt, candidates, pc, f, 1.0, 6.0,
                                                                            o.soc_tolerance);
  REQUIRE(e.converged);
  CHECK(e.run.variant == "default ECMS");
  CHECK(e.run.balance_residual() < 1e-12);
  CHECK(std::abs(e.run.delta_soc()) <= o.soc_tolerance);
  MESSAGE("ECMS fuel ", e.run.fuel_J / 1e6, " MJ at s0 = ", e.factor.s0, " after ", e.runs, " runs");
  CHECK(r.fuel_J <= e.run.fuel_J * (1.0 + 1e-3));
  CHECK(e.run.fuel_J <= rule);
}

}  // namespace

TEST_CASE("dp::power_levels: off, then powers evenly spaced up to max_W, at the speed the rule gives") {
  const dp::power_levels<> p{40000.0, 4, {}};
  CHECK(p.count() == 5);
  CHECK(p(0).mode == engine_mode::off);
  CHECK(p(1).mode == engine_mode::deliver);
  CHECK(p(1).power_W == 10000.0);
  CHECK(p(4).power_W == 40000.0);
  CHECK(p(4).speed_rad_s == 0.0);
  CHECK_FALSE(p(4).couple);
  const dp::power_levels<> both{40000.0, 4, {}, true};
  CHECK(both.count() == 9);
  CHECK(both(4).power_W == 40000.0);
  CHECK_FALSE(both(4).couple);
  CHECK(both(5).power_W == 10000.0);
  CHECK(both(5).couple);
  CHECK(both(8).power_W == 40000.0);
  CHECK_THROWS_WITH_AS((dp::power_levels<>{0.0, 4, {}}.validate()), doctest::Contains("max_W must be > 0, is 0"),
                       data_error);
  CHECK_THROWS_WITH_AS((dp::power_levels<>{1.0, 0, {}}.validate()), doctest::Contains("levels must be >= 1, is 0"),
                       data_error);
}

TEST_CASE("dp::planned_control: plays its plan by sample, the state's pick without one, off with the key") {
  using control = dp::planned_control<dp::power_levels<>>;
  const control c{{30000.0, 3, {}}, {0, 3, 1}};
  const drive_cycle cyc{"three", 1.0, {0.0, 1.0, 2.0}, {1, 1, 0}, {}, false};
  const road_demand road{};
  control::state_type s;
  s.pick = 2;
  const int preview = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const parts::step_context ctx{cyc, k, 1.0, cyc.key_is_on(k), road, true};
    const parts::control_view<int, int> v{ctx, 0.6, {}, preview, preview, 0.0};
    const parts::source_command cmd = c.command(s, v);
    CAPTURE(k);
    if (k == 1) CHECK(cmd.power_W == 30000.0);
    else CHECK(cmd.mode == engine_mode::off);  // plan[0] = 0 is off; sample 2 has the key off
  }
  const control unplanned{{30000.0, 3, {}}, {}};
  const parts::step_context ctx{cyc, 0, 1.0, true, road, true};
  CHECK(unplanned.command(s, parts::control_view<int, int>{ctx, 0.6, {}, preview, preview, 0.0}).power_W == 20000.0);
  const control wrong{{30000.0, 3, {}}, {0, 4}};
  CHECK_THROWS_WITH_AS(wrong.validate(), doctest::Contains("plan[1] = 4 but only 4 candidates"), data_error);
}

TEST_CASE("dp::optimal_run: the efficient parallel FutureCar's optimal UDDS closes its balance and beats the rule") {
  const auto pt = make_parallel_efficient(futurecar98_knobs());
  const double max_W = best_efficiency_line(pt.drive().engine).max_power_W();
  dp::optimal_options o;
  o.grid = {0.55, 0.85, 61};
  o.solver.threads = 2;
  check_optimal_run(pt, dp::power_levels<>{max_W, 30, {}}, o);
}

TEST_CASE("dp::optimal_run: the measured Prius's optimal UDDS closes its balance and beats the rule") {
  const auto pt = make_split_default(prius_measured_knobs());
  const best_efficiency_line line(pt.drive().engine);
  dp::optimal_options o;
  o.grid = {0.45, 0.75, 61};
  o.solver.threads = 2;
  check_optimal_run(pt, dp::power_levels<dp::line_speed>{line.max_power_W(), 30, {line}}, o);
}

TEST_CASE("dp::equivalence: s = s0 + gain times the SoC below its target, a bracket that ends on one side is an error") {
  const dp::equivalence f{2.0, 10.0, 0.6};
  CHECK(f.at(0.6) == 2.0);
  CHECK(f.at(0.5) == doctest::Approx(3.0));
  CHECK(f.at(0.7) == doctest::Approx(1.0));
  CHECK_THROWS_WITH_AS((dp::equivalence{0.0, 0.0, 0.6}.validate()), doctest::Contains("s0 must be > 0, is 0"),
                       data_error);
  const auto pt = make_split_default(prius_measured_knobs());
  const drive_cycle c = udds_cycle();
  const prepared_cycle<> pc(c, pt.body());
  const best_efficiency_line line(pt.drive().engine);
  // s0 between 0.01 and 0.02: battery energy nearly free, the SoC falls either way.
  CHECK_THROWS_WITH_AS((void)dp::equivalence_for_charge_sustaining(
                           pt, dp::power_levels<dp::line_speed>{line.max_power_W(), 5, {line}}, pc,
                           dp::equivalence{1.0, 0.0, 0.6}, 0.01, 0.02),
                       doctest::Contains("not around 0"), data_error);
}

TEST_CASE("dp::optimal_run: a tolerance, a pass count or a window no plan reaches is a data_error naming it") {
  const auto pt = make_split_default(prius_measured_knobs());
  const drive_cycle c = udds_cycle();
  const prepared_cycle<> pc(c, pt.body());
  const best_efficiency_line line(pt.drive().engine);
  const dp::power_levels<dp::line_speed> cand{line.max_power_W(), 5, {line}};
  dp::optimal_options o;
  o.passes = 0;
  CHECK_THROWS_WITH_AS((void)dp::optimal_run(pt, cand, pc, o), doctest::Contains("passes must be >= 1"), data_error);
  o.passes = 1;
  o.grid = {0.61, 0.75, 11};  // the start, 0.6, lies below the grid
  CHECK_THROWS_WITH_AS((void)dp::optimal_run(pt, cand, pc, o), doctest::Contains("is off the grid"), data_error);
  o.grid = {0.45, 0.75, 31};
  o.window = dp::terminal_window{0.9, 0.95};  // a UDDS cannot charge the pack by 0.3
  CHECK_THROWS_WITH_AS((void)dp::optimal_run(pt, cand, pc, o), doctest::Contains("ends in [0.9"), data_error);
}

TEST_CASE("dp::optimal_run: a window given ends the run in it, and the passes stop once plan and replay agree") {
  const auto pt = make_split_default(prius_measured_knobs());
  const drive_cycle c = udds_cycle();
  const prepared_cycle<> pc(c, pt.body());
  const best_efficiency_line line(pt.drive().engine);
  dp::optimal_options o;
  o.grid = {0.45, 0.75, 31};
  o.window = dp::terminal_window{0.61, 0.615};
  const auto r = dp::optimal_run(pt, dp::power_levels<dp::line_speed>{line.max_power_W(), 10, {line}}, pc, o);
  CHECK(r.run.final_soc >= 0.61 - 1e-9);
  CHECK(r.run.final_soc <= 0.615 + 1e-9);
  CHECK(r.passes >= 1);
  CHECK(r.passes <= o.passes);
  if (r.passes < o.passes) CHECK(std::abs(r.replay_cost_J - r.plan.cost) <= o.pass_tolerance * r.plan.cost);
}
