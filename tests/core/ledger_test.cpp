// Unit tests for core/ledger.hpp: energy_accounts add/totals/residual.
#include <doctest/doctest.h>

#include <hevsim/core/ledger.hpp>

#include <cmath>

using hevsim::energy_accounts;

namespace {
// A balanced set of flows, W: 1000 W of fuel in; 300 aero + 200 rolling +
// 100 brakes + 300 engine loss = 900 W out; 150 W into kinetic energy and
// −50 W from potential energy = 100 W stored. 1000 − 900 − 100 = 0.
energy_accounts balanced_flows() {
  energy_accounts f;
  f.sources.fuel = 1000.0;
  f.sinks.aero = 300.0;
  f.sinks.rolling = 200.0;
  f.sinks.brakes = 100.0;
  f.sinks.fuel_converter_loss = 300.0;
  f.stored.kinetic = 150.0;
  f.stored.potential = -50.0;
  return f;
}
}  // namespace

TEST_CASE("energy_accounts: a default ledger is empty and has zero residual") {
  const energy_accounts l;
  CHECK(l.total_sources() == 0.0);
  CHECK(l.total_sinks() == 0.0);
  CHECK(l.total_stored() == 0.0);
  CHECK(l.residual() == 0.0);
  CHECK(l.relative_residual() == 0.0);  // 0 / (floor 1e-300)
}

TEST_CASE("energy_accounts: totals sum every member of each group") {
  const energy_accounts f = balanced_flows();
  CHECK(f.total_sources() == doctest::Approx(1000.0));
  CHECK(f.total_sinks() == doctest::Approx(900.0));   // 300 + 200 + 100 + 300
  CHECK(f.total_stored() == doctest::Approx(100.0));  // 150 − 50
  CHECK(f.residual() == doctest::Approx(0.0));
}

TEST_CASE("energy_accounts: add integrates flows over the step time") {
  energy_accounts l;
  l.add(balanced_flows(), 2.0);  // 2 s of the flows
  l.add(balanced_flows(), 0.5);  // and another 0.5 s: 2.5 s in all
  CHECK(l.sources.fuel == doctest::Approx(2500.0));   // 1000 W · 2.5 s
  CHECK(l.sinks.aero == doctest::Approx(750.0));      // 300 W · 2.5 s
  CHECK(l.sinks.fuel_converter_loss == doctest::Approx(750.0));
  CHECK(l.stored.potential == doctest::Approx(-125.0));  // −50 W · 2.5 s
  CHECK(l.total_sinks() == doctest::Approx(2250.0));     // 900 W · 2.5 s
  CHECK(l.residual() == doctest::Approx(0.0));
  CHECK(l.relative_residual() < 1e-15);
}

TEST_CASE("energy_accounts: every source, sink and store member takes part in the totals") {
  energy_accounts f;
  f.sources.fuel = 1.0;
  f.sources.unserved = 2.0;
  f.sinks.aero = 1.0;
  f.sinks.rolling = 2.0;
  f.sinks.brakes = 4.0;
  f.sinks.fuel_converter_loss = 8.0;
  f.sinks.clutch = 16.0;
  f.sinks.gearbox = 32.0;
  f.sinks.final_drive = 64.0;
  f.sinks.accessories = 128.0;
  f.sinks.machine_loss = 256.0;
  f.sinks.generator_loss = 512.0;
  f.sinks.battery_loss = 1024.0;
  f.stored.kinetic = 1.0;
  f.stored.potential = 2.0;
  f.stored.battery = 4.0;
  CHECK(f.total_sources() == 3.0);   // 1 + 2
  CHECK(f.total_sinks() == 2047.0);  // 1 + 2 + ... + 1024 = 2¹¹ − 1
  CHECK(f.total_stored() == 7.0);    // 1 + 2 + 4
  CHECK(f.residual() == 3.0 - 2047.0 - 7.0);
}

TEST_CASE("energy_accounts: an unbalanced ledger reports its residual relative to the sources") {
  energy_accounts f;
  f.sources.fuel = 1000.0;
  f.sinks.aero = 990.0;
  CHECK(f.residual() == doctest::Approx(10.0));            // 1000 − 990 − 0
  CHECK(f.relative_residual() == doctest::Approx(0.01));   // 10 / max(1000, 990, 0)
  f.sinks.brakes = 20.0;                                   // now sinks exceed sources
  CHECK(f.residual() == doctest::Approx(-10.0));           // 1000 − 1010
  CHECK(f.relative_residual() == doctest::Approx(10.0 / 1010.0));  // scale is the larger, the sinks
}

TEST_CASE("energy_accounts: a ledger without fuel is judged on the scale of its stored energy") {
  // An EV-like step: the battery gives 500 W (Δstored = −500), 490 W reach the sinks.
  energy_accounts f;
  f.stored.battery = -500.0;
  f.sinks.machine_loss = 90.0;
  f.sinks.aero = 400.0;
  CHECK(f.residual() == doctest::Approx(10.0));  // 0 − 490 − (−500)
  CHECK(f.relative_residual() == doctest::Approx(0.02));  // 10 / max(0, 490, 500)
}
