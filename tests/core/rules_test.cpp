// Rules of core/ that integrate or classify per step (issue 28), checked on a
// half-second time step, where "per step" and "per second" differ, against
// values worked by hand: a limit counter's worst excess, the energy a defect
// creates, a part's own ledger lines (integrated over dt and booked on the
// right side of the balance), the trace's time column, and the acceleration
// of the cycle statistics.
#include <doctest/doctest.h>

#include <boost/hana/at.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <hevsim/core/counter.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/cycle_stats.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/simulate.hpp>

#include <array>
#include <cstddef>
#include <string>

using namespace hevsim;

namespace {

// A part's own book: a loss, a store and a limit.
struct toy_book {
  BOOST_HANA_DEFINE_STRUCT(toy_book,
    (part_sink, loss),
    (part_storage, tank),
    (part_limit, overload)
  );
};
struct toy_point {
  BOOST_HANA_DEFINE_STRUCT(toy_point, (double, x));
};
struct toy_output {
  energy_accounts flows{};
  step_events events{};
  double fuel_converter_W = 0.0;
  toy_point point{};
  boost::hana::tuple<toy_book> parts{};
  static constexpr std::array<const char*, 1> part_book_names() noexcept { return {"toy"}; }
};

// Every step: 1000 W of fuel in; 500 W of drag and the part's 300 W loss out;
// 200 W into the part's tank: 1000 − 500 − 300 − 200 = 0. At step 2 the part
// refuses 7 units of a demand, 100 W.
struct toy_powertrain {
  using state_type = int;
  using output_type = toy_output;
  [[nodiscard]] state_type initial_state(const drive_cycle&) const { return 0; }
  [[nodiscard]] output_type step(state_type&, const drive_cycle&, std::size_t k) const noexcept {
    toy_output o;
    o.flows.sources.fuel = 1000.0;
    o.flows.sinks.aero = 500.0;
    o.point.x = static_cast<double>(k);
    auto& b = boost::hana::at_c<0>(o.parts);
    b.loss.W = 300.0;
    b.tank.W = 200.0;
    if (k == 2) b.overload.raise(7.0, 100.0);
    return o;
  }
  [[nodiscard]] reporting_units conventions() const { return {}; }
  [[nodiscard]] std::string vehicle_id() const { return "toy"; }
  [[nodiscard]] std::string variant_name() const { return "test"; }
  [[nodiscard]] double fuel_J_per_L() const { return 3.0e7; }
};
static_assert(Powertrain<toy_powertrain>);

// Four samples at 0.5 s: 2 s of steps.
drive_cycle four_half_seconds() {
  drive_cycle c;
  c.name = "four";
  c.dt_s = 0.5;
  c.speed_mps = {0.0, 1.0, 1.0, 0.0};
  return c;
}

}  // namespace

TEST_CASE("limit_counter: the worst excess is the largest seen, not the last") {
  // By hand: excesses 5 then 3, each for 0.5 s; the second with 6 J.
  limit_counter c;
  c.hit(5.0, 0.5);
  c.hit(3.0, 0.5, 6.0);
  CHECK(c.steps == 2);
  CHECK(c.seconds == doctest::Approx(1.0));
  CHECK(c.worst == 5.0);
  CHECK(c.energy_J == 6.0);
}

TEST_CASE("run_counters: the energy a defect creates is its power times the step") {
  // By hand: 200 W created in two steps of 0.5 s is 200 J, over 1 s.
  run_counters rc;
  step_events e;
  e.energy_created_W = 200.0;
  rc.record(e, 0.5);
  rc.record(e, 0.5);
  CHECK(rc.energy_created.steps == 2);
  CHECK(rc.energy_created.seconds == doctest::Approx(1.0));
  CHECK(rc.energy_created.worst == 200.0);
  CHECK(rc.energy_created.energy_J == doctest::Approx(200.0));
}

TEST_CASE("run_result: a part's stored energy is taken from the balance like the core's") {
  // By hand: 1000 J fuel − 500 J drag − 300 J part loss − 200 J into a part store = 0;
  // with 250 J stored instead the run created 50 J out of nothing: residual −50 J.
  run_result r;
  r.ledger.sources.fuel = 1000.0;
  r.ledger.sinks.aero = 500.0;
  r.parts.accounts = {{"toy.loss", account_kind::sink, 300.0}, {"toy.tank", account_kind::storage, 200.0}};
  CHECK(r.residual() == doctest::Approx(0.0));
  CHECK(r.balance_residual() < 1e-12);
  r.parts.accounts[1].J = 250.0;
  CHECK(r.residual() == doctest::Approx(-50.0));
  CHECK(r.balance_residual() == doctest::Approx(50.0 / 1000.0));  // over the largest, the 1000 J of sources
}

TEST_CASE("simulate: a part's own accounts and limits are integrated over a half-second step") {
  // By hand: 4 steps of 0.5 s = 2 s. Part loss 300 W · 2 s = 600 J, tank 200 W · 2 s = 400 J,
  // fuel 2000 J, drag 1000 J; the overload once: 0.5 s, worst 7, 100 W · 0.5 s = 50 J.
  const run_result r = simulate(toy_powertrain{}, four_half_seconds());
  CHECK(r.ledger.sources.fuel == doctest::Approx(2000.0));
  const named_account* loss = r.parts.account("toy.loss");
  const named_account* tank = r.parts.account("toy.tank");
  REQUIRE(loss);
  REQUIRE(tank);
  CHECK(loss->kind == account_kind::sink);
  CHECK(loss->J == doctest::Approx(600.0));
  CHECK(tank->kind == account_kind::storage);
  CHECK(tank->J == doctest::Approx(400.0));
  CHECK(r.balance_residual() < 1e-12);  // 2000 − 1000 − 600 − 400 = 0
  const named_counter* over = r.parts.counter("toy.overload");
  REQUIRE(over);
  CHECK(over->kind == event_kind::limit);
  CHECK(over->is_limit());
  CHECK(over->counter.steps == 1);
  CHECK(over->counter.seconds == doctest::Approx(0.5));
  CHECK(over->counter.worst == 7.0);
  CHECK(over->counter.energy_J == doctest::Approx(50.0));
}

TEST_CASE("trace_recorder: time_s is the sample index times the step") {
  // By hand: samples 0..3 at 0.5 s are at t = 0, 0.5, 1, 1.5 s.
  trace_recorder tr;
  (void)simulate(toy_powertrain{}, four_half_seconds(), tr);
  REQUIRE(tr.rows == 4);
  CHECK(tr.at(0, "time_s") == 0.0);
  CHECK(tr.at(2, "time_s") == doctest::Approx(1.0));
  CHECK(tr.at(3, "time_s") == doctest::Approx(1.5));
  CHECK(tr.at(3, "speed_mps") == 0.0);
  CHECK(tr.at(1, "part_toy.loss_W") == 300.0);
}

TEST_CASE("cycle statistics: accelerations are per second on a half-second cycle") {
  // V = 0 0 1 2 2 2 1 0 m/s every 0.5 s: backward differences 0 0 2 2 0 0 −2 −2 m/s².
  // With a 1.5 m/s² threshold samples 2 and 3 accelerate and 6 decelerates (7 is at rest).
  drive_cycle c;
  c.name = "half";
  c.dt_s = 0.5;
  c.speed_mps = {0, 0, 1, 2, 2, 2, 1, 0};
  const cycle_stats s = statistics(c, {0.01, 1.5});
  CHECK(s.max_accel_mps2 == doctest::Approx(2.0));
  CHECK(s.max_decel_mps2 == doctest::Approx(2.0));
  CHECK(s.accelerating == doctest::Approx(2.0 / 8));
  CHECK(s.decelerating == doctest::Approx(1.0 / 8));
  CHECK(s.cruising == doctest::Approx(2.0 / 8));  // samples 4, 5
}
