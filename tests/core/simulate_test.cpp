// Unit tests for core/simulate.hpp and core/results.hpp with a toy
// powertrain whose every flow is a constant, so the run totals are products.
#include <doctest/doctest.h>

#include <boost/hana/at.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/simulate.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

namespace {

/// The toy's own events, as a part declares them.
struct toy_book {
  BOOST_HANA_DEFINE_STRUCT(toy_book,
    (hevsim::part_count, shifts),
    (hevsim::part_count, on),
    (hevsim::part_count, reversals)
  );
};

struct toy_output {
  hevsim::energy_accounts flows{};
  hevsim::step_events events{};
  double fuel_converter_W = 0.0;
  boost::hana::tuple<toy_book> parts{};
  static constexpr std::array<const char*, 1> part_book_names() noexcept { return {"toy"}; }
};

// 100 W of fuel → 60 W aero + 40 W kinetic; shifts on odd samples; crank
// +10 W on odd samples, −10 W on even ones; 2 W not delivered on sample 3.
struct toy_powertrain {
  using state_type = std::size_t;  // steps taken
  using output_type = toy_output;

  [[nodiscard]] state_type initial_state(const hevsim::drive_cycle&) const { return 0; }
  [[nodiscard]] output_type step(state_type& s, const hevsim::drive_cycle&, std::size_t k) const noexcept {
    ++s;
    toy_output o;
    o.flows.sources.fuel = 100.0;
    o.flows.sinks.aero = 60.0;
    o.flows.stored.kinetic = 40.0;
    auto& own = boost::hana::at_c<0>(o.parts);
    own.shifts.raise_if((k % 2) == 1);
    own.on.raise();
    if (k == 3) {
      o.events.unserved_W = 2.0;
      o.flows.sources.unserved = 2.0;
      o.flows.sinks.brakes = 2.0;
    }
    o.fuel_converter_W = (k % 2) == 1 ? 10.0 : -10.0;
    return o;
  }
  [[nodiscard]] hevsim::reporting_units conventions() const { return {1000.0, 1.0e6}; }  // "mile" 1 km, "gallon" 1 MJ
  [[nodiscard]] std::string vehicle_id() const { return "toy"; }
  [[nodiscard]] std::string variant_name() const { return "test"; }
  [[nodiscard]] double fuel_J_per_L() const { return 3.0e7; }
};
static_assert(hevsim::Powertrain<toy_powertrain>);

}  // namespace

TEST_CASE("simulate: integrates constant flows over every sample of the cycle") {
  hevsim::drive_cycle c;
  c.name = "six";
  c.dt_s = 0.5;
  c.speed_mps = {0.0, 2.0, 4.0, 4.0, 2.0, 0.0};
  const hevsim::run_result r = hevsim::simulate(toy_powertrain{}, c);
  CHECK(r.vehicle == "toy");
  CHECK(r.cycle == "six");
  CHECK(r.variant == "test");
  CHECK(r.duration_s == doctest::Approx(2.5));             // 5 intervals · 0.5 s
  CHECK(r.fuel_J == doctest::Approx(300.0));               // 100 W · 6 samples · 0.5 s
  CHECK(r.ledger.sinks.aero == doctest::Approx(180.0));    // 60 · 3 s
  CHECK(r.ledger.stored.kinetic == doctest::Approx(120.0));
  CHECK(r.ledger.sources.unserved == doctest::Approx(1.0));  // 2 W · 0.5 s once
  CHECK(r.ledger.relative_residual() < 1e-15);
  CHECK(r.distance_m == doctest::Approx(6.0));             // (0+2+4+4+2+0)·0.5
  CHECK(r.fuel_L == doctest::Approx(1.0e-5));              // 300 J / 3e7 J/L
  CHECK(r.fuel_converter_J == doctest::Approx(15.0));       // only the +10 W samples: 3 · 10 · 0.5
}

TEST_CASE("simulate: counts limit hits in steps and seconds") {
  hevsim::drive_cycle c;
  c.dt_s = 0.5;
  c.speed_mps = {0.0, 2.0, 4.0, 4.0, 2.0, 0.0};
  const hevsim::run_result r = hevsim::simulate(toy_powertrain{}, c);
  REQUIRE(r.parts.counter("toy.shifts") != nullptr);
  CHECK(r.parts.counter("toy.shifts")->counter.steps == 3);  // k = 1, 3, 5
  CHECK(r.parts.counter("toy.shifts")->counter.seconds == doctest::Approx(1.5));
  CHECK(r.parts.counter("toy.shifts")->kind == hevsim::event_kind::count);
  CHECK(r.parts.counter("toy.on")->counter.steps == 6);
  CHECK(r.counters.trace_missed.steps == 1);
  CHECK(r.counters.trace_missed.worst == doctest::Approx(2.0));
  CHECK(r.counters.trace_missed.energy_J == doctest::Approx(1.0));  // 2 W · 0.5 s
  CHECK(r.parts.counter("toy.reversals")->counter.steps == 0);
  CHECK(r.parts.accounts.empty());  // events only: the balance is the core ledger's
}

TEST_CASE("simulate: reports fuel economy in the powertrain's own units") {
  hevsim::drive_cycle c;
  c.dt_s = 1.0;
  c.speed_mps = {10.0, 10.0, 10.0, 10.0};
  const hevsim::run_result r = hevsim::simulate(toy_powertrain{}, c);
  // 40 m = 0.04 "miles" of 1 km; 400 J = 4e-4 "gallons" of 1 MJ; 0.04/4e-4 = 100.
  CHECK(r.distance_mi() == doctest::Approx(0.04));
  CHECK(r.mpge() == doctest::Approx(100.0));
  // 1.333e-5 L over 0.04 km: 1.333e-5 / (40/1e5) = 0.0333 L/100 km.
  CHECK(r.l_per_100km() == doctest::Approx((400.0 / 3.0e7) / (40.0 / 1e5)));
}

TEST_CASE("simulate: rejects an invalid cycle before stepping") {
  hevsim::drive_cycle c;
  c.speed_mps = {1.0, -1.0};
  CHECK_THROWS_AS((void)hevsim::simulate(toy_powertrain{}, c), hevsim::data_error);
}

TEST_CASE("run_result: mpge is infinite and mean efficiency zero without fuel") {
  hevsim::run_result r;
  r.distance_m = 1000.0;
  CHECK(std::isinf(r.mpge()));
  CHECK(r.mean_fuel_converter_efficiency() == 0.0);
  hevsim::run_result z;
  CHECK(std::isnan(z.l_per_100km()));  // no distance
}
