// Rules of parts/ that the balance and second-law checks cannot see (issue
// 28): each part stepped alone on a hand-made operating point and checked
// against the value its own documented formula gives by hand. The fuel-cell
// stack's gross power and efficiency and its manager's SoC term, the lock-up
// schedule, the fixed ratio, and the genset's cold start, running time and
// full-load hold (on a toy engine whose fuel is 2000 W + 3 × shaft power).
#include <doctest/doctest.h>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/fuel_cell.hpp>
#include <hevsim/parts/genset.hpp>
#include <hevsim/parts/part.hpp>
#include <hevsim/parts/transmission.hpp>

#include <cstddef>

using namespace hevsim;
using namespace hevsim::parts;

namespace {

drive_cycle cycle_of(double dt_s, bool cold) {
  drive_cycle c;
  c.name = "hand";
  c.dt_s = dt_s;
  c.speed_mps = {0.0, 0.0, 0.0, 0.0};
  c.cold_start = cold;
  return c;
}

// A stack of 44 kW net; auxiliaries 1000 W + 10 % of the gross power, so the
// largest gross power is (44 000 + 1000) / (1 − 0.1) = 50 000 W; LHV
// efficiency 0.6 at no load falling linearly to 0.4 at full gross power.
fuel_cell_data toy_stack() {
  fuel_cell_data d;
  d.id = "toy";
  d.max_net_W = 44000.0;
  d.gross_fraction = {0.0, 1.0};
  d.efficiency = {0.6, 0.4};
  d.aux_base_W = 1000.0;
  d.aux_fraction = 0.1;
  return d;
}

// What fuel_cell_load_following reads of a control_view.
struct fc_view {
  const step_context& ctx;
  double soc;
  double loads_W;
  double traction;
  [[nodiscard]] double traction_W() const noexcept { return traction; }
};

// Fuel 2000 W + 3 × shaft power at any speed; full load 150 N·m; idle 100 rad/s.
struct toy_engine {
  [[nodiscard]] double idle_speed() const noexcept { return 100.0; }
  [[nodiscard]] double max_torque(double) const noexcept { return 150.0; }
  [[nodiscard]] engine_fuel fuel(double w, double t) const noexcept { return {2000.0 + 3.0 * t * w, false, false}; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return 3.2e7; }
};
using toy_genset = genset<toy_engine>;

// One genset step at sample k; returns the power drawn from the bus.
struct genset_step {
  step_book book{};
  book_of<toy_genset> own{};
  toy_genset::signals_type signals{};
  double bus_W = 0.0;
};
genset_step run_genset(const toy_genset& g, engine_run_state& s, const drive_cycle& c, std::size_t k,
                       const source_command& cmd) {
  const road_demand road{};
  const step_context ctx{c, k, c.dt_s, true, road, false};
  genset_step out;
  out.bus_W = g.bus_W(ctx, s, cmd, part_io<toy_genset>{out.book, out.own, out.signals});
  return out;
}

}  // namespace

TEST_CASE("fuel_cell_stack: the gross power carries the auxiliaries and the efficiency is read at the gross fraction") {
  // By hand, 17 kW net: gross = (17 000 + 1000) / 0.9 = 20 000 W, auxiliaries 20 000 − 17 000 = 3000 W;
  // gross fraction 20 000 / 50 000 = 0.4, η = 0.6 − 0.2 × 0.4 = 0.52; hydrogen 20 000 / 0.52 = 38 461.54 W,
  // stack loss 38 461.54 − 20 000 = 18 461.54 W.
  const fuel_cell_stack stack(toy_stack());
  const drive_cycle c = cycle_of(1.0, false);
  const road_demand road{};
  const step_context ctx{c, 0, 1.0, true, road, false};
  fuel_cell_stack::state_type s;
  step_book b;
  fuel_cell_stack::book_type own;
  fuel_cell_stack::signals_type sig;
  const double bus = stack.bus_W(ctx, s, {engine_mode::deliver, 17000.0, 0.0}, part_io<fuel_cell_stack>{b, own, sig});
  CHECK(bus == doctest::Approx(-17000.0));
  CHECK(sig.gross_W == doctest::Approx(20000.0));
  CHECK(own.auxiliaries.W == doctest::Approx(3000.0));
  CHECK(sig.hydrogen_W == doctest::Approx(20000.0 / 0.52));
  CHECK(b.flows.sources.fuel == doctest::Approx(20000.0 / 0.52));
  CHECK(own.stack_loss.W == doctest::Approx(20000.0 / 0.52 - 20000.0));
  CHECK(sig.efficiency == doctest::Approx(17000.0 / (20000.0 / 0.52)));  // 0.442
  CHECK(own.starts.hit);
  CHECK_FALSE(own.power_limit.hit);
  CHECK(stack.net_efficiency(17000.0) == doctest::Approx(0.442));

  // 50 kW asked of the running stack: held at 44 kW (6000 W over), gross 50 000 W at η 0.4,
  // hydrogen 125 000 W; no new start.
  step_book b2;
  fuel_cell_stack::book_type own2;
  const double bus2 = stack.bus_W(ctx, s, {engine_mode::deliver, 50000.0, 0.0}, part_io<fuel_cell_stack>{b2, own2, sig});
  CHECK(bus2 == doctest::Approx(-44000.0));
  CHECK(own2.power_limit.hit);
  CHECK(own2.power_limit.excess == doctest::Approx(6000.0));
  CHECK(sig.gross_W == doctest::Approx(50000.0));
  CHECK(sig.hydrogen_W == doctest::Approx(125000.0));
  CHECK_FALSE(own2.starts.hit);
}

TEST_CASE("fuel_cell_load_following: a pack below its SoC target asks the stack for more than the bus draws") {
  // By hand, defaults (target 0.6, gain 50 000 W per unit of SoC): 10 kW traction + 500 W of loads
  // at SoC 0.5 asks 10 500 + 50 000 × 0.1 = 15 500 W; at SoC 0.7, 10 500 − 5000 = 5500 W.
  const fuel_cell_load_following m{};
  const drive_cycle c = cycle_of(1.0, false);
  const road_demand road{};
  const step_context ctx{c, 0, 1.0, true, road, true};
  fuel_cell_load_following::state_type s;
  const source_command low = m.command(s, fc_view{ctx, 0.5, 500.0, 10000.0});
  CHECK(low.mode == engine_mode::deliver);
  CHECK(low.power_W == doctest::Approx(15500.0));
  const source_command high = m.command(s, fc_view{ctx, 0.7, 500.0, 10000.0});
  CHECK(high.mode == engine_mode::deliver);
  CHECK(high.power_W == doctest::Approx(5500.0));
}

TEST_CASE("lockup_schedule: closed from its from_gear once the turbine turns at min_rpm") {
  // Defaults: from gear 2, from 1000 rpm (104.72 rad/s).
  const lockup_schedule l{};
  CHECK(l.closed(2, 1000.0 * units::rpm));
  CHECK(l.closed(3, 1500.0 * units::rpm));
  CHECK_FALSE(l.closed(1, 2000.0 * units::rpm));
  CHECK_FALSE(l.closed(2, 990.0 * units::rpm));
}

TEST_CASE("fixed_ratio: the source side turns ratio times faster and carries the same power") {
  // By hand: ratio 3, 10 rad/s at the wheel side: 30 rad/s; the power passes unchanged (lossless).
  const fixed_ratio r{3.0};
  const drive_cycle c = cycle_of(1.0, false);
  const road_demand road{};
  const step_context ctx{c, 0, 1.0, true, road, true};
  const auto f = r.solve(ctx, no_state{}, shaft{10.0, 5000.0});
  CHECK(f.in.speed_rad_s == doctest::Approx(30.0));
  CHECK(f.in.power_W == 5000.0);
}

TEST_CASE("genset: a cold idling engine burns its idle fuel times the cold-start factor") {
  // linear_cold_start defaults: factor 2 at 0 s, falling by 1/240 per second to 1 at 240 s.
  // By hand: idle fuel 2000 W (no shaft power); cold, 2000 × 2 = 4000 W at 0 s and
  // 2000 × (2 − 1/240) = 3991.67 W at 1 s; warm, 2000 W. No power onto the bus at idle.
  const toy_genset g{toy_engine{}};
  const drive_cycle cold = cycle_of(1.0, true), warm = cycle_of(1.0, false);
  engine_run_state s;
  const source_command idle{engine_mode::idle, 0.0, 0.0};
  const genset_step first = run_genset(g, s, cold, 0, idle);
  CHECK(first.signals.fuel_W == doctest::Approx(4000.0));
  CHECK(first.bus_W == 0.0);
  CHECK(first.own.on.hit);
  const genset_step second = run_genset(g, s, cold, 1, idle);
  CHECK(second.signals.fuel_W == doctest::Approx(2000.0 * (2.0 - 1.0 / 240.0)));
  engine_run_state w;
  CHECK(run_genset(g, w, warm, 0, idle).signals.fuel_W == doctest::Approx(2000.0));
}

TEST_CASE("genset: on a half-second cold cycle the cold-start factor follows the running time in seconds") {
  // By hand: 10 kW at 200 rad/s is 50 N·m; map fuel 2000 + 3 × 10 000 = 32 000 W; cold-start
  // factors after 0, 0.5 and 1 s of running: 2, 2 − 0.5/240, 2 − 1/240. Onto the bus:
  // 10 000 × 0.98 × 0.98 × 0.96 = 9219.84 W.
  const toy_genset g{toy_engine{}};
  const drive_cycle cold = cycle_of(0.5, true);
  engine_run_state s;
  const source_command run{engine_mode::deliver, 10000.0, 200.0};
  CHECK(run_genset(g, s, cold, 0, run).signals.fuel_W == doctest::Approx(64000.0));
  CHECK(run_genset(g, s, cold, 1, run).signals.fuel_W == doctest::Approx(32000.0 * (2.0 - 0.5 / 240.0)));
  const genset_step third = run_genset(g, s, cold, 2, run);
  CHECK(third.signals.fuel_W == doctest::Approx(32000.0 * (2.0 - 1.0 / 240.0)));
  CHECK(third.signals.engine_Nm == doctest::Approx(50.0));
  CHECK(third.bus_W == doctest::Approx(-9219.84));
  CHECK(s.engine_run_s == doctest::Approx(1.5));
}

TEST_CASE("genset: a set point above the full-load curve is held on it, the excess being demand minus curve") {
  // By hand: 40 kW at 200 rad/s asks 200 N·m of a 150 N·m engine: held at 150 N·m (30 kW),
  // 50 N·m over; fuel 2000 + 3 × 30 000 = 92 000 W.
  const toy_genset g{toy_engine{}};
  const drive_cycle warm = cycle_of(1.0, false);
  engine_run_state s;
  const genset_step st = run_genset(g, s, warm, 0, {engine_mode::deliver, 40000.0, 200.0});
  CHECK(st.own.torque_limit.hit);
  CHECK(st.own.torque_limit.excess == doctest::Approx(50.0));
  CHECK(st.signals.engine_Nm == doctest::Approx(150.0));
  CHECK(st.signals.fuel_W == doctest::Approx(92000.0));
}
