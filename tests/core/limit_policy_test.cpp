// Unit tests for core/limit_policy.hpp: the default policy (limit and
// count, in run_counters and the parts' books) and fail_on_limits, on a toy
// powertrain whose limit events are set by hand, and on the bus and thesis battery.
#include <doctest/doctest.h>

#include <boost/hana/at.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <hevsim/components/battery.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/limit_policy.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/thesis/electric_bus.hpp>

#include <array>
#include <cstddef>
#include <string>

#include "support/test_support.hpp"

using hevsim::fail_on_limits;
using hevsim::limit_kind;
using hevsim::limit_set;
using hevsim::run_failed;

namespace {

/// A machine's events, as the part holding it declares them.
struct machine_book {
  BOOST_HANA_DEFINE_STRUCT(machine_book,
    (hevsim::part_limit, torque_limit),  ///< excess N·m
    (hevsim::part_edge, map_edge)
  );
};

struct toy_output {
  hevsim::energy_accounts flows{};
  hevsim::step_events events{};
  double fuel_converter_W = 0.0;
  boost::hana::tuple<machine_book> parts{};
  static constexpr std::array<const char*, 1> part_book_names() noexcept { return {"motor"}; }
};

// From step 3 on the trace is missed by 100·k W (booked as unserved, so
// the balance closes); at step 4 the motor is 7 N·m over its envelope, at
// step 5 its look-up is held at its map's edge.
struct limited_powertrain {
  using state_type = int;
  using output_type = toy_output;

  [[nodiscard]] state_type initial_state(const hevsim::drive_cycle&) const { return 0; }
  [[nodiscard]] output_type step(state_type&, const hevsim::drive_cycle&, std::size_t k) const noexcept {
    toy_output o;
    o.flows.sources.fuel = 1000.0;
    o.flows.sinks.aero = 1000.0;
    if (k >= 3) {
      const double missed = 100.0 * static_cast<double>(k);
      o.events.unserved_W = missed;
      o.flows.sources.unserved = missed;
      o.flows.sinks.brakes = missed;
    }
    if (k == 4) boost::hana::at_c<0>(o.parts).torque_limit.raise(7.0);
    if (k == 5) boost::hana::at_c<0>(o.parts).map_edge.raise();
    return o;
  }
  [[nodiscard]] hevsim::reporting_units conventions() const { return {}; }
  [[nodiscard]] std::string vehicle_id() const { return "limited"; }
  [[nodiscard]] std::string variant_name() const { return "test"; }
  [[nodiscard]] double fuel_J_per_L() const { return 3.0e7; }
};
static_assert(hevsim::Powertrain<limited_powertrain>);

hevsim::drive_cycle six_samples() {
  hevsim::drive_cycle c;
  c.name = "six";
  c.dt_s = 0.5;
  c.speed_mps = {0.0, 1.0, 2.0, 2.0, 1.0, 0.0};
  return c;
}

// Counts the steps it was handed.
struct counting_recorder {
  std::size_t steps = 0;
  bool finished = false;
  void begin(const hevsim::drive_cycle&) { steps = 0; }
  template <class Out>
  void record(const hevsim::drive_cycle&, std::size_t, const Out&) {
    ++steps;
  }
  void finish(const hevsim::run_result&) { finished = true; }
};

}  // namespace

TEST_CASE("limit policy: the default limits and counts trace misses in steps and seconds and energy") {
  const hevsim::run_result r = hevsim::simulate(limited_powertrain{}, six_samples());
  const hevsim::limit_counter& m = r.counters.trace_missed;
  CHECK(m.steps == 3);                             // k = 3, 4, 5
  CHECK(m.seconds == doctest::Approx(1.5));        // 3 · 0.5 s
  CHECK(m.worst == doctest::Approx(500.0));        // 100 · 5 W
  CHECK(m.energy_J == doctest::Approx(600.0));     // (300 + 400 + 500) W · 0.5 s
  CHECK(r.ledger.sources.unserved == doctest::Approx(600.0));
  const hevsim::named_counter* t = r.parts.counter("motor.torque_limit");
  REQUIRE(t != nullptr);
  CHECK(t->kind == hevsim::event_kind::limit);
  CHECK(t->counter.steps == 1);
  CHECK(t->counter.worst == doctest::Approx(7.0));
  CHECK(r.parts.counter("motor.map_edge")->counter.steps == 1);
}

TEST_CASE("limit policy: fail_on_limits stops at the first limited step naming time and step and size") {
  counting_recorder inner;
  bool thrown = false;
  try {
    (void)hevsim::simulate(limited_powertrain{}, six_samples(), fail_on_limits<counting_recorder&>(inner));
  } catch (const run_failed& e) {
    thrown = true;
    CHECK(e.step() == 3);
    CHECK(e.time_s() == doctest::Approx(1.5));  // 3 · 0.5 s
    CHECK(e.hit().kind == limit_kind::trace_missed);
    CHECK(e.hit().size == doctest::Approx(300.0));
    const std::string msg = e.what();
    CHECK(hevsim_test::contains(msg, "cycle 'six'"));
    CHECK(hevsim_test::contains(msg, "t = 1.5 s"));
    CHECK(hevsim_test::contains(msg, "step 3"));
    CHECK(hevsim_test::contains(msg, "trace missed by 300 W"));
  }
  CHECK(thrown);
  CHECK(inner.steps == 4);  // steps 0..3: the failing step is recorded before the throw
  CHECK_FALSE(inner.finished);
}

TEST_CASE("limit policy: fail_on_limits ignores the kinds left out of its set") {
  // Without trace misses the first limit is the motor torque at step 4 (t = 2 s).
  const limit_set no_trace = limit_set::demands().without(limit_kind::trace_missed);
  try {
    (void)hevsim::simulate(limited_powertrain{}, six_samples(), fail_on_limits<>({}, no_trace));
    FAIL("no run_failed");
  } catch (const run_failed& e) {
    CHECK(e.step() == 4);
    CHECK(e.hit().kind == limit_kind::part_limit);
    CHECK(e.hit().part_event == "motor.torque_limit");
    CHECK(hevsim_test::contains(e.what(), "part limit 'motor.torque_limit' by 7"));
  }
  // The map edge at step 5 stops a run only when edges are asked for.
  try {
    (void)hevsim::simulate(limited_powertrain{}, six_samples(),
                           fail_on_limits<>({}, limit_set{limit_kind::part_edge}));
    FAIL("no run_failed");
  } catch (const run_failed& e) {
    CHECK(e.step() == 5);
    CHECK(e.hit().kind == limit_kind::part_edge);
    CHECK(hevsim_test::contains(e.what(), "map edge 'motor.map_edge'"));
  }
  // With neither, the run completes and still counts every limit.
  const limit_set neither = no_trace.without(limit_kind::part_limit);
  counting_recorder inner;
  const hevsim::run_result r =
      hevsim::simulate(limited_powertrain{}, six_samples(), fail_on_limits<counting_recorder&>(inner, neither));
  CHECK(inner.steps == 6);
  CHECK(inner.finished);
  CHECK(r.counters.trace_missed.steps == 3);
}

TEST_CASE("limit policy: a clean step has no limit and map edges are outside the default set") {
  hevsim::step_events e;
  CHECK_FALSE(hevsim::first_limit(e).has_value());
  CHECK_FALSE(limit_set::demands().contains(limit_kind::part_edge));
  CHECK(limit_set::all().contains(limit_kind::part_edge));
  CHECK(limit_set::demands().contains(limit_kind::part_limit));
  e.soc_limited = true;
  REQUIRE(hevsim::first_limit(e).has_value());
  CHECK(hevsim::first_limit(e)->kind == limit_kind::soc);
  CHECK(limit_set{limit_kind::soc}.contains(limit_kind::soc));
  CHECK_FALSE(limit_set{limit_kind::soc}.contains(limit_kind::battery_power));
}

namespace {
// The parts of a powertrain step output that book_bus writes.
struct bus_point {
  double battery_W = 0.0, battery_V = 0.0, battery_A = 0.0, soc = 0.0;
};
struct bus_step {
  hevsim::energy_accounts flows{};
  hevsim::step_events events{};
  bus_point point{};
};
}  // namespace

TEST_CASE("limit policy: a pack power limit is reported with its shortfall and counted with its energy") {
  // Thesis pack 324 V nominal, 0.52 Ω, at SoC 0.5: Voc = (0.91 + 0.18·0.5)·324 = 324 V and
  // the most it can deliver is Voc²/4R = 324²/2.08 W; 60 kW asked for 2 s.
  const hevsim::thesis_battery pack(hevsim::thesis_battery::params{});
  hevsim::battery_state s{0.5};
  bus_step out;
  (void)hevsim::book_bus(pack, s, 60000.0, 0.0, 0.0, 2.0, out);
  const double p_max = 324.0 * 324.0 / 2.08;
  const double shortfall = 60000.0 - p_max;
  const auto hit = hevsim::first_limit(out.events);
  REQUIRE(hit.has_value());
  CHECK(hit->kind == limit_kind::trace_missed);  // the loads went short: unserved comes first
  CHECK(hit->size == doctest::Approx(shortfall));
  const auto pack_hit = hevsim::first_limit(out.events, limit_set{limit_kind::battery_power});
  REQUIRE(pack_hit.has_value());
  CHECK(pack_hit->size == doctest::Approx(shortfall));
  hevsim::run_counters counters;
  counters.record(out.events, 2.0);
  CHECK(counters.battery_power_limit.steps == 1);
  CHECK(counters.battery_power_limit.seconds == doctest::Approx(2.0));
  CHECK(counters.battery_power_limit.worst == doctest::Approx(shortfall));
  CHECK(counters.battery_power_limit.energy_J == doctest::Approx(2.0 * shortfall));
  CHECK(counters.trace_missed.energy_J == doctest::Approx(2.0 * shortfall));
}
