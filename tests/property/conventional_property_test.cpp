// Property tests of the conventional powertrain (stepped manual and
// automatic gearboxes, push-belt CVT; default and thesis rules) on random
// vehicles and random cycle segments; see property_support.hpp.
#include "property/property_support.hpp"
#include "support/thesis_vehicles.hpp"

using namespace hevsim_test;
using namespace hevsim_test::property;

namespace {
constexpr int cases = 250;      // per composition
constexpr int cvt_cases = 100;  // the best-efficiency ratio costs ~10x a stepped gearbox per step and per build
}

TEST_CASE("property: conventional manual default-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0001, cases, passat_knobs(), false, make_conv_manual<conv_manual_default>);
}

TEST_CASE("property: conventional manual thesis-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0002, cases, passat_knobs(), false, make_conv_manual<conv_manual_thesis>);
}

TEST_CASE("property: conventional automatic random vehicles keep every law") {
  check_random_vehicles(0x5eed0003, cases, lumina_knobs(), false, make_conv_automatic);
}

TEST_CASE("property: conventional geared automatic (converter, drag, warm-up) random vehicles keep every law") {
  check_random_vehicles(0x5eed0006, cases, lumina_knobs(), false, make_conv_geared);
}

TEST_CASE("property: conventional drag CVT behind a converter random vehicles keep every law") {
  check_random_vehicles(0x5eed0007, cvt_cases, saturn_knobs(), false, make_conv_drag_cvt);
}

TEST_CASE("property: conventional CVT default-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0004, cvt_cases, saturn_knobs(), false, make_conv_cvt_default);
}

TEST_CASE("property: conventional CVT thesis-rules random vehicles keep every law") {
  check_random_vehicles(0x5eed0005, cases, saturn_knobs(), false, make_conv_cvt_thesis);
}
