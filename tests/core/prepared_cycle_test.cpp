// A prepared cycle computes the road load of every sample once for a body;
// simulate() over it must give the run of the plain cycle, bit for bit
// (every ledger account, counter and part book), on every kind of vehicle,
// and must refuse a vehicle whose body is not the one prepared for.
#include <doctest/doctest.h>

#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/simulate.hpp>

#include <cmath>
#include <cstddef>
#include <string>

#include "support/test_support.hpp"
#include "support/thesis_vehicles.hpp"
#include "support/vehicles.hpp"

namespace {

using namespace hevsim;

// Every total, account and counter to the bit (hevsim_test::bit_identical),
// and the parts' own books, which it does not cover.
void check_same_run(const run_result& a, const run_result& b) {
  CHECK(hevsim_test::bit_identical(a, b));
  REQUIRE(a.parts.accounts.size() == b.parts.accounts.size());
  for (std::size_t i = 0; i < a.parts.accounts.size(); ++i) {
    CAPTURE(a.parts.accounts[i].name);
    CHECK(a.parts.accounts[i].J == b.parts.accounts[i].J);
  }
}

template <class PT>
void check_prepared_runs_like_plain(const PT& pt, const drive_cycle& c) {
  CAPTURE(c.name);
  const prepared_cycle<> pc(c, pt.body());
  check_same_run(simulate(pt, pc), simulate(pt, c));
}

// A hilly copy of the UDDS: grade ±4 % in a slow wave, so that the sloped
// road load (cos θ, sin θ) is prepared too.
drive_cycle udds_cycle();
drive_cycle hilly_udds() {
  drive_cycle c = udds_cycle();
  c.name = "udds_hilly";
  c.grade.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) c.grade[k] = 0.04 * std::sin(static_cast<double>(k) / 60.0);
  return c;
}

drive_cycle udds_cycle() {
  hevsim::io::cycle_options o;
  o.name = "udds";
  return hevsim::io::load_cycle(hevsim_test::data_path("cycles/udds.csv"), o);
}

}  // namespace

TEST_CASE("prepared_cycle: runs equal the plain cycle's bit for bit, conventional, hybrid and electric") {
  using namespace hevsim_test;
  const drive_cycle udds = udds_cycle(), hilly = hilly_udds(), ftp = ftp75_with_soak();
  for (const drive_cycle* c : {&udds, &hilly, &ftp}) {
    check_prepared_runs_like_plain(make_conv_manual<conv_manual_default>(passat_knobs()), *c);
    check_prepared_runs_like_plain(make_split_default(prius_measured_knobs()), *c);
    check_prepared_runs_like_plain(make_p2(midsize_hybrid_knobs()), *c);
    check_prepared_runs_like_plain(make_bev(bev_knobs()), *c);
  }
}

TEST_CASE("prepared_cycle: a powertrain that computes its own road load runs on the prepared cycle as on the plain one") {
  using namespace hevsim_test;
  const auto thesis = make_conv_manual<conv_manual_thesis>(passat_knobs());
  const drive_cycle udds = udds_cycle();
  check_same_run(simulate(thesis, prepared_cycle<>(udds, thesis.body())), simulate(thesis, udds));
}

TEST_CASE("prepared_cycle: the demand at a steady speed is the road load by hand") {
  // 10 m/s held: no acceleration, drag ½·1.2·0.30·2.0·10³ = 360 W, rolling
  // 0.01·1000·9.81·10 = 981 W, wheel speed 10 / 0.3 rad/s.
  drive_cycle c;
  c.name = "steady";
  c.speed_mps.assign(20, 10.0);
  const vehicle_body b = hevsim_test::body(1000, 0.30, 2.0, 0.01, 0.3);
  const prepared_cycle<> pc(c, b);
  const road_demand& d = pc.road(10);
  CHECK(d.accel_mps2 == 0.0);
  CHECK(d.aero_W == doctest::Approx(360.0));
  CHECK(d.rolling_W == doctest::Approx(981.0));
  CHECK(d.wheel_speed == doctest::Approx(10.0 / 0.3));
  CHECK(d.wheel_W() == doctest::Approx(1341.0));
}

TEST_CASE("prepared_cycle: a vehicle with another body is refused, naming the cycle and the field") {
  using namespace hevsim_test;
  const auto passat = make_conv_manual<conv_manual_default>(passat_knobs());
  vehicle_body other = passat.body();
  other.mass_kg += 100.0;
  const prepared_cycle<> pc(udds_cycle(), other);
  const std::string msg = data_error_message([&] { (void)simulate(passat, pc); });
  CHECK(contains(msg, "'udds'"));
  CHECK(contains(msg, "mass_kg"));
  CHECK(contains(msg, "1574"));
  CHECK(contains(msg, "1474"));
}

TEST_CASE("prepared_cycle: an invalid cycle or body is refused when preparing") {
  drive_cycle c;
  c.name = "bad";
  c.speed_mps = {0.0, -1.0, 0.0};
  const vehicle_body b = hevsim_test::body(1000, 0.30, 2.0, 0.01);
  CHECK(hevsim_test::contains(hevsim_test::data_error_message([&] { (void)prepared_cycle<>(c, b); }), "'bad'"));
  c.speed_mps = {0.0, 1.0, 0.0};
  vehicle_body no_mass = b;
  no_mass.mass_kg = 0.0;
  CHECK(hevsim_test::contains(hevsim_test::data_error_message([&] { (void)prepared_cycle<>(c, no_mass); }),
                              "mass_kg"));
}
