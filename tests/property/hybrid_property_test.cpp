// Property tests of the parallel and power-split hybrids (default and
// thesis rules) on random vehicles and random cycle segments; see
// property_support.hpp.
#include "property/property_support.hpp"
#include "support/thesis_vehicles.hpp"

using namespace hevsim_test;
using namespace hevsim_test::property;

namespace {
constexpr int cases = 250;        // per composition
constexpr int split_cases = 150;  // building the best-efficiency line dominates this one's time
}

TEST_CASE("property: parallel default-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0021, cases, futurecar98_knobs(), true, make_parallel<parallel_default>);
}

TEST_CASE("property: parallel efficient-manager random vehicles keep every law") {
  check_random_vehicles(0x5eed0025, cases, futurecar98_knobs(), true, make_parallel_efficient);
}

TEST_CASE("property: parallel thesis-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0022, cases, futurecar98_knobs(), true, make_parallel<parallel_thesis>);
}

TEST_CASE("property: power-split default-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0023, split_cases, prius_measured_knobs(), true, make_split_default);
}

TEST_CASE("property: power-split thesis-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0024, cases, prius_thesis_knobs(), true, make_split_thesis);
}
