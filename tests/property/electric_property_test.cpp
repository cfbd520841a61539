// Property tests of the series hybrid (default and thesis rules) and the
// battery EV on random vehicles and random cycle segments; see
// property_support.hpp.
#include "property/property_support.hpp"
#include "support/thesis_vehicles.hpp"

using namespace hevsim_test;
using namespace hevsim_test::property;

namespace {
constexpr int cases = 250;  // per composition
}

TEST_CASE("property: series default-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0011, cases, futurecar97_knobs(), true, make_series<series_default>);
}

TEST_CASE("property: series thesis-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0012, cases, futurecar97_knobs(), true, make_series<series_thesis>);
}

TEST_CASE("property: battery-electric random vehicles keep every law") {
  check_random_vehicles(0x5eed0013, cases, bev_knobs(), true, make_bev);
}
