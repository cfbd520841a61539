// Property tests of the architectures that exist only as compositions of
// parts (fuel-cell hybrid, ...) on random vehicles and random cycle segments;
// see property_support.hpp: balance (with the parts' own accounts), SoC
// window, no negative loss on any step, road-load monotonicity, determinism.
#include "property/property_support.hpp"

using namespace hevsim_test;
using namespace hevsim_test::property;

namespace {
constexpr int cases = 250;  // per composition
}

TEST_CASE("property: fuel-cell hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0031, cases, fuel_cell_knobs(), true, make_fuel_cell);
}

TEST_CASE("property: P2 parallel hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0032, cases, midsize_hybrid_knobs(), true, make_p2);
}

TEST_CASE("property: two-motor series-parallel hybrid random vehicles keep every law") {
  check_random_vehicles(0x5eed0033, cases, midsize_hybrid_knobs(), true, make_two_motor);
}
