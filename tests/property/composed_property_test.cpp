// Property tests of the architectures that exist only as compositions of
// parts (fuel-cell hybrid, the P0 to P4 layouts, ...) on random vehicles and random cycle segments;
// see property_support.hpp: balance (with the parts' own accounts), SoC
// window, no negative loss on any step, road-load monotonicity, determinism.
#include "property/property_support.hpp"
#include "vehicles/architectures.hpp"

using namespace hevsim_test;
using namespace hevsim_test::property;
using namespace vehicles;

namespace {
constexpr int cases = 250;  // per composition

/// The property knobs as the architecture examples' options.
architecture_options options_of(const vehicle_knobs& k) {
  architecture_options o;
  o.body = k.body;
  o.accessory_W = k.accessory_W;
  o.engine_scale = k.engine_scale;
  o.motor_scale = k.motor_scale;
  o.final_drive_scale = k.final_drive_scale;
  o.pack_scale = k.pack_scale;
  o.pack_strings = k.pack_strings;
  o.soc_min = k.soc_min;
  o.soc_max = k.soc_max;
  o.initial_soc = k.initial_soc;
  return o;
}

/// `make(data dir, options)` of an architecture example as a property maker.
template <auto Make>
auto architecture(const vehicle_knobs& k) {
  return Make(HEVSIM_DATA_DIR, options_of(k));
}
}  // namespace

TEST_CASE("property: fuel-cell hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0031, cases, fuel_cell_knobs(), true, make_fuel_cell);
}

TEST_CASE("property: P2 parallel hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0032, cases, midsize_hybrid_knobs(), true, make_p2);
}

TEST_CASE("property: two-motor series-parallel hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0033, cases, midsize_hybrid_knobs(), true, make_two_motor);
}

// The layouts of examples/vehicles/architectures.hpp: each machine, clutch,
// storage and converter part under every law (the DC/DC's and the
// ultracapacitor's lines are sinks checked on every step).
TEST_CASE("property: P0 48 V mild hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0034, cases, midsize_hybrid_knobs(), true, architecture<make_p0_mild_hybrid>);
}

TEST_CASE("property: P1 hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0035, cases, midsize_hybrid_knobs(), true, architecture<make_p1_hybrid>);
}

TEST_CASE("property: P3 hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0036, cases, midsize_hybrid_knobs(), true, architecture<make_p3_hybrid>);
}

TEST_CASE("property: P2 and P4 plug-in random vehicles keep every law") {
  check_random_vehicles(0x5eed0037, cases, midsize_hybrid_knobs(), true, architecture<make_p2_p4_plug_in>);
}

TEST_CASE("property: power split with a P4 rear machine random vehicles keep every law") {
  check_random_vehicles(0x5eed0038, cases, midsize_hybrid_knobs(), true, architecture<make_split_p4_hybrid>);
}

TEST_CASE("property: series hybrid with an ultracapacitor random vehicles keep every law") {
  check_random_vehicles(0x5eed0039, cases, midsize_hybrid_knobs(), true, architecture<make_series_ucap_hybrid>);
}
