// Storages and converters on the bus (parts/ultracapacitor.hpp, bus.hpp's
// BusStorage, examples/vehicles/architectures.hpp's dc_dc_12v), each step
// worked by hand.
#include <doctest/doctest.h>

#include "vehicles/architectures.hpp"

#include <cmath>

using namespace hevsim;
using namespace hevsim::parts;

namespace {

drive_cycle one_second() {
  drive_cycle c;
  c.name = "hand";
  c.dt_s = 1.0;
  c.speed_mps = {0.0};
  return c;
}

struct ucap_step {
  step_book book{};
  ultracapacitor::book_type own{};
  ultracapacitor::signals_type signals{};
  double delivered_W = 0.0;
};

ucap_step take(const ultracapacitor& u, ultracapacitor::state_type& s, double demand_W) {
  static const drive_cycle c = one_second();
  const road_demand road{};
  const step_context ctx{c, 0, 1.0, true, road, false};
  ucap_step out;
  out.delivered_W = u.take(ctx, s, demand_W, part_io<ultracapacitor>{out.book, out.own, out.signals});
  return out;
}

}  // namespace

TEST_CASE("ultracapacitor: beyond the battery's peak it delivers the rest, its voltage and energy by hand") {
  // 24 F, 36 mΩ, 300 V, 95 % converter, battery peak 15 kW; dt = 1 s, so R' = 0.036 + 1 / 48 = 0.0568333 Ω.
  // Bus demand 25 kW: it delivers 10 kW to the bus, 10 000 / 0.95 = 10 526.32 W at its cells, so
  // I = (300 − √(300² − 4 R' · 10 526.32)) / (2 R') = 35.3241 A, the voltage falls by I / 24 to 298.5282 V;
  // resistance loss I² · 0.036 = 44.92 W, converter loss 526.32 W.
  const ultracapacitor u{};
  auto s = u.initial_state();
  const ucap_step st = take(u, s, 25000.0);
  CHECK(st.delivered_W == doctest::Approx(10000.0));
  CHECK(st.signals.current_A == doctest::Approx(35.32410666));
  CHECK(s.voltage_V == doctest::Approx(298.52816222));
  CHECK(st.own.loss.W == doctest::Approx(44.92053));
  CHECK(st.own.converter.W == doctest::Approx(526.31579));
  // Its stored line is the change of ½CV² over the step, from the voltages alone.
  CHECK(st.own.stored.W == doctest::Approx(0.5 * 24.0 * (s.voltage_V * s.voltage_V - 300.0 * 300.0)));
  // Conservation: what left the cells went to the bus or was lost.
  CHECK(-st.own.stored.W == doctest::Approx(st.delivered_W + st.own.loss.W + st.own.converter.W));
}

TEST_CASE("ultracapacitor: beyond the battery's regeneration it absorbs the rest") {
  // Bus demand −18 kW, battery regen share 10 kW: it absorbs 8 kW, 8000 × 0.95 = 7600 W into its cells:
  // I = −25.2129 A, the voltage rises to 301.0505 V; converter loss 400 W.
  const ultracapacitor u{};
  auto s = u.initial_state();
  const ucap_step st = take(u, s, -18000.0);
  CHECK(st.delivered_W == doctest::Approx(-8000.0));
  CHECK(s.voltage_V == doctest::Approx(301.05053772));
  CHECK(st.own.converter.W == doctest::Approx(400.0));
  CHECK(st.own.stored.W == doctest::Approx(0.5 * 24.0 * (s.voltage_V * s.voltage_V - 300.0 * 300.0)));
}

TEST_CASE("ultracapacitor: at its lowest voltage its share is cut and counted, the battery keeps the rest") {
  // At 170.1 V (its floor 170 V) it may draw at most (170.1 − 170) × 24 / 1 = 2.4 A.
  ultracapacitor u{};
  u.initial_voltage_V = 170.1;
  auto s = u.initial_state();
  const ucap_step st = take(u, s, 40000.0);
  CHECK(st.signals.current_A == doctest::Approx(2.4));
  CHECK(s.voltage_V == doctest::Approx(170.0));
  CHECK(st.own.limited.hit);
  CHECK(st.delivered_W < 25000.0);
}

TEST_CASE("ultracapacitor: a parameter out of range is refused by name") {
  ultracapacitor u{};
  u.initial_voltage_V = 400.0;
  CHECK_THROWS_WITH_AS(u.validate(), doctest::Contains("ultracapacitor: initial_voltage_V"), data_error);
  u = ultracapacitor{};
  u.converter_efficiency = 0.0;
  CHECK_THROWS_WITH_AS(u.validate(), doctest::Contains("ultracapacitor: converter_efficiency"), data_error);
}

TEST_CASE("dc_dc_12v: the 12 V accessories are drawn through its efficiency, its loss on its own line") {
  // 500 W at 92 %: 543.48 W from the 48 V bus, 43.48 W lost; nothing with the key off.
  const vehicles::dc_dc_12v dcdc{500.0, 0.92};
  const drive_cycle c = one_second();
  const road_demand road{};
  step_book b;
  vehicles::dc_dc_12v::book_type own;
  vehicles::dc_dc_12v::signals_type sig;
  no_state none;
  const double in = dcdc.bus_W(step_context{c, 0, 1.0, true, road, false}, none, {b, own, sig});
  CHECK(in == doctest::Approx(500.0 / 0.92));
  CHECK(own.loss.W == doctest::Approx(500.0 / 0.92 - 500.0));
  CHECK(b.flows.sinks.accessories == doctest::Approx(500.0));
  step_book off;
  vehicles::dc_dc_12v::book_type own_off;
  CHECK(dcdc.bus_W(step_context{c, 0, 1.0, false, road, false}, none, {off, own_off, sig}) == 0.0);
}
