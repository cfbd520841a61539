// Unit tests for core/cycle.hpp (drive_cycle, steady_speed) and the
// published figures of the cycle files in data/cycles (loaded via io).
#include <doctest/doctest.h>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <string>

#include "support/test_support.hpp"

using hevsim::data_error;
using hevsim::drive_cycle;
using hevsim::steady_speed;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {
std::string cycle_file(const std::string& name) { return std::string(HEVSIM_DATA_DIR) + "/cycles/" + name + ".csv"; }

drive_cycle small_cycle() {
  drive_cycle c;
  c.name = "small";
  c.dt_s = 1.0;
  c.speed_mps = {0.0, 1.0, 2.0, 1.0};
  return c;
}
}  // namespace

TEST_CASE("drive_cycle: steady_speed of 20 m/s for 500 s has 500 samples and 10 km by the sum") {
  const drive_cycle c = steady_speed(20.0, 500.0);
  CHECK(c.size() == 500);                                // 500 s / 1 s
  CHECK(c.dt_s == 1.0);
  CHECK(c.distance_sum_m() == doctest::Approx(10000.0)); // 500 · 20 m/s · 1 s
  CHECK(c.duration_s() == doctest::Approx(499.0));       // (500 − 1) · 1 s from the first to the last sample
  // The trapezoid loses half a step at each end of a trace that does not start at rest:
  // 499 intervals · 20 m/s · 1 s = 9980 m.
  CHECK(c.distance_m() == doctest::Approx(9980.0));
  for (double v : c.speed_mps) CHECK(v == 20.0);
  CHECK(c.key_is_on(0));     // empty key-on signal: on throughout
  CHECK(c.grade_at(10) == 0.0);
  CHECK_FALSE(c.cold_start);
}

TEST_CASE("drive_cycle: steady_speed with a half-second step has twice the samples") {
  const drive_cycle c = steady_speed(10.0, 20.0, 0.5);
  CHECK(c.size() == 40);                               // 20 s / 0.5 s
  CHECK(c.distance_sum_m() == doctest::Approx(200.0)); // 40 · 10 m/s · 0.5 s
}

TEST_CASE("drive_cycle: steady_speed rejects a duration that is not a multiple of dt") {
  CHECK_THROWS_AS(steady_speed(20.0, 10.5), data_error);  // 10.5 s / 1 s is not whole
  CHECK_THROWS_AS(steady_speed(20.0, 1.0), data_error);   // a single sample is not a trace
}

TEST_CASE("drive_cycle: steady_speed rejects a negative speed") { CHECK_THROWS_AS(steady_speed(-1.0, 10.0), data_error); }

TEST_CASE("drive_cycle: steady_speed names the cycle by its speed in mph unless told") {
  CHECK(steady_speed(45.0 * hevsim::units::mph, 10.0).name == "steady_45mph");  // 45 mph exactly
  CHECK(steady_speed(20.0, 10.0, 1.0, "mine").name == "mine");
}

TEST_CASE("drive_cycle: steady_speed names a non-integer mph speed to one decimal") {
  // Regression: the name was once printed at 17 digits ("steady_44.700000000000003mph").
  // 20 m/s = 20/0.44704 = 44.739 mph; the name rounds it to 0.1 mph: 44.7.
  CHECK(steady_speed(20.0, 10.0).name == "steady_44.7mph");
}

TEST_CASE("drive_cycle: validate accepts a small valid trace") { CHECK_NOTHROW(small_cycle().validate()); }

TEST_CASE("drive_cycle: validate rejects a negative speed naming the sample") {
  drive_cycle c = small_cycle();
  c.speed_mps[2] = -0.1;
  const std::string msg = data_error_message([&] { c.validate(); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "small"));
  CHECK(contains(msg, "sample 2"));
}

TEST_CASE("drive_cycle: validate rejects a NaN speed") {
  drive_cycle c = small_cycle();
  c.speed_mps[1] = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = data_error_message([&] { c.validate(); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "sample 1"));
}

TEST_CASE("drive_cycle: validate rejects a key-on signal of the wrong length") {
  drive_cycle c = small_cycle();
  c.key_on = {1, 1, 1};  // 3 entries for 4 samples
  const std::string msg = data_error_message([&] { c.validate(); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "key-on"));
  c.key_on = {1, 1, 0, 1};
  CHECK_NOTHROW(c.validate());
  CHECK_FALSE(c.key_is_on(2));
  CHECK(c.key_is_on(3));
}

TEST_CASE("drive_cycle: validate rejects a grade of the wrong length or not finite") {
  drive_cycle c = small_cycle();
  c.grade = {0.0, 0.01};
  CHECK_THROWS_AS(c.validate(), data_error);
  c.grade = {0.0, 0.01, std::numeric_limits<double>::infinity(), 0.0};
  CHECK_THROWS_AS(c.validate(), data_error);
  c.grade = {0.0, 0.01, 0.02, 0.0};
  CHECK_NOTHROW(c.validate());
  CHECK(c.grade_at(2) == 0.02);
}

TEST_CASE("drive_cycle: validate rejects a non-positive time step and a single sample") {
  drive_cycle c = small_cycle();
  c.dt_s = 0.0;
  CHECK_THROWS_AS(c.validate(), data_error);
  c.dt_s = -1.0;
  CHECK_THROWS_AS(c.validate(), data_error);
  c = small_cycle();
  c.speed_mps = {3.0};
  CHECK_THROWS_AS(c.validate(), data_error);
}

TEST_CASE("drive_cycle: trapezoidal and summed distances of a small trace") {
  const drive_cycle c = small_cycle();  // 0, 1, 2, 1 m/s at 1 s
  // Trapezoid: (0+1)/2 + (1+2)/2 + (2+1)/2 = 0.5 + 1.5 + 1.5 = 3.5 m.
  CHECK(c.distance_m() == doctest::Approx(3.5));
  // Sum: (0 + 1 + 2 + 1)·1 = 4 m.
  CHECK(c.distance_sum_m() == doctest::Approx(4.0));
  CHECK(c.duration_s() == doctest::Approx(3.0));
}

// ---------------------------------------------------------------------------
// Published figures of the real cycle files (EPA / JP schedules).
// ---------------------------------------------------------------------------

TEST_CASE("drive_cycle: UDDS lasts 1369 s and covers the published 7.45 mi") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("udds"));
  CHECK(c.name == "udds");
  CHECK(c.duration_s() == doctest::Approx(1369.0));  // EPA: 1369 s
  CHECK(std::abs(c.distance_m() / 1609.344 - 7.45) < 0.005);  // EPA: 7.45 mi
}

TEST_CASE("drive_cycle: HWFET lasts 765 s and covers the published 10.26 mi") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("hwfet"));
  CHECK(c.duration_s() == doctest::Approx(765.0));  // EPA: 765 s
  CHECK(std::abs(c.distance_m() / 1609.344 - 10.26) < 0.005);  // EPA: 10.26 mi
}

TEST_CASE("drive_cycle: US06 lasts 600 s and covers the published 8.01 mi") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("us06"));
  CHECK(c.duration_s() == doctest::Approx(600.0));  // EPA: 600 s
  CHECK(std::abs(c.distance_m() / 1609.344 - 8.01) < 0.005);  // EPA: 8.01 mi
}

TEST_CASE("drive_cycle: Japanese 10-15 mode lasts 660 s and covers the published 4.16 km") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("jp1015"));
  CHECK(c.duration_s() == doctest::Approx(660.0));  // published: 660 s
  // Published: 4.16 km (and 22.7 km/h mean speed: 22.7/3.6·660 = 4.162 km), both
  // given to 3 significant figures. The trace's schedule integrates to 4.165 km
  // (see the breakpoint test below), which a 3-figure "4.16" does not bound to
  // ±0.005 km, so the check allows one unit of the published last digit.
  CHECK(std::abs(c.distance_m() / 1000.0 - 4.16) < 0.01);
}

TEST_CASE("drive_cycle: Japanese 10-15 mode trace integrates to the area under its km/h breakpoints") {
  // cycles_meta.json keeps the schedule's piecewise-linear breakpoints (integer
  // seconds, km/h); the area under them, trapezoid by trapezoid, is the exact
  // distance of the schedule, and a 1 Hz linear resampling keeps it.
  std::ifstream f(std::string(HEVSIM_DATA_DIR) + "/cycles/cycles_meta.json");
  REQUIRE(f.good());
  const nlohmann::json meta = nlohmann::json::parse(f);
  const auto& bp = meta.at("jp1015").at("breakpoints_s_kmh");
  double area_m = 0.0;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double t0 = bp[i][0].get<double>(), t1 = bp[i + 1][0].get<double>();
    const double v0 = bp[i][1].get<double>() / 3.6, v1 = bp[i + 1][1].get<double>() / 3.6;
    area_m += 0.5 * (v0 + v1) * (t1 - t0);
  }
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("jp1015"));
  CHECK(c.distance_m() == doctest::Approx(area_m).epsilon(1e-9));
  CHECK(bp[bp.size() - 1][0].get<double>() == 660.0);  // the schedule ends at 660 s
}

TEST_CASE("drive_cycle: FTP-75 without soak lasts 1874 s and covers the published 11.04 mi") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("ftp75_nosoak"));
  CHECK(c.duration_s() == doctest::Approx(1874.0));  // EPA: 1874 s
  CHECK(std::abs(c.distance_m() / 1609.344 - 11.04) < 0.005);  // EPA: 11.04 mi
}

TEST_CASE("drive_cycle: FTP-75 with the hot soak lasts 2477 s and still covers 11.04 mi") {
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("ftp75"));
  CHECK(c.duration_s() == doctest::Approx(2477.0));  // 1372 s of bags 1-2, 600 s soak, 505 s bag 3
  CHECK(c.size() == 2478);
  CHECK(std::abs(c.distance_m() / 1609.344 - 11.04) < 0.005);  // the soak adds no distance
}

TEST_CASE("drive_cycle: FTP-75 key-on file switches the key off at t = 0 and during the soak") {
  hevsim::io::cycle_options o;
  o.key_on_file = cycle_file("ftp75_key_on");
  const drive_cycle c = hevsim::io::load_cycle(cycle_file("ftp75"), o);
  REQUIRE(c.key_on.size() == c.size());
  // dt = 1 s, so sample k is t = k s.
  CHECK_FALSE(c.key_is_on(0));     // key off at t = 0
  CHECK(c.key_is_on(1));           // on at t = 1
  CHECK(c.key_is_on(1372));        // still on at the end of bag 2
  CHECK_FALSE(c.key_is_on(1373));  // soak starts
  CHECK_FALSE(c.key_is_on(1700));
  CHECK_FALSE(c.key_is_on(1972));  // soak ends
  CHECK(c.key_is_on(1973));        // bag 3
  CHECK(c.key_is_on(2477));
  // Off exactly at t = 0 and t = 1373..1972: 1 + 600 samples.
  std::size_t off = 0;
  for (std::size_t k = 0; k < c.size(); ++k) off += c.key_is_on(k) ? 0 : 1;
  CHECK(off == 601);
}

TEST_CASE("drive_cycle: a file with a half-second step loads with dt 0.5 s") {
  const auto dir = hevsim_test::test_dir("cycle_half_second");
  const std::string path =
      hevsim_test::write_file(dir / "half.csv", "time_s,speed_mps\n0,0\n0.5,1\n1,2\n1.5,1\n2,0\n");
  const drive_cycle c = hevsim::io::load_cycle(path);
  CHECK(c.dt_s == 0.5);
  CHECK(c.size() == 5);
  CHECK(c.duration_s() == doctest::Approx(2.0));  // 4 intervals · 0.5 s
  // Trapezoid: 0.5·((0+1) + (1+2) + (2+1) + (1+0))/2 = 0.5·8/2 = 2 m; sum: 0.5·4 = 2 m.
  CHECK(c.distance_m() == doctest::Approx(2.0));
  CHECK(c.distance_sum_m() == doctest::Approx(2.0));
}
