// Unit tests for core/road_load.hpp: the acceleration schemes and the road
// load powers (thesis §3), with hand-derived values.
#include <doctest/doctest.h>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>

#include <cmath>
#include <cstddef>
#include <string>

#include "support/test_support.hpp"

using hevsim::backward_difference_acceleration;
using hevsim::drive_cycle;
using hevsim::five_point_acceleration;
using hevsim::road_demand;
using hevsim::vehicle_body;

namespace {

// V(t) = 2 + 0.5 t + 0.1 t² + 0.01 t³, so V'(t) = 0.5 + 0.2 t + 0.03 t².
double v_cubic(double t) { return 2.0 + 0.5 * t + 0.1 * t * t + 0.01 * t * t * t; }
double a_cubic(double t) { return 0.5 + 0.2 * t + 0.03 * t * t; }

drive_cycle cubic_cycle(double dt, std::size_t n) {
  drive_cycle c;
  c.name = "cubic";
  c.dt_s = dt;
  for (std::size_t k = 0; k < n; ++k) c.speed_mps.push_back(v_cubic(dt * static_cast<double>(k)));
  return c;
}

vehicle_body small_body() {
  vehicle_body b;
  b.mass_kg = 1000.0;
  b.drag_coefficient = 0.3;
  b.frontal_area_m2 = 2.0;
  b.rolling_coefficient = 0.01;
  b.wheel_radius_m = 0.33;
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

}  // namespace

TEST_CASE("five_point_acceleration: the central formula is exact for a cubic at interior samples with dt 1") {
  const std::size_t n = 12;
  const drive_cycle c = cubic_cycle(1.0, n);
  // The 4th-order central difference is exact for polynomials up to degree 4.
  for (std::size_t k = 2; k + 3 <= n; ++k) {
    CAPTURE(k);
    const double t = static_cast<double>(k);
    CHECK(five_point_acceleration::at(c, k) == doctest::Approx(a_cubic(t)).epsilon(1e-12));
  }
  // E.g. k = 2: 0.5 + 0.4 + 0.12 = 1.02; k = 5: 0.5 + 1.0 + 0.75 = 2.25.
  CHECK(five_point_acceleration::at(c, 2) == doctest::Approx(1.02).epsilon(1e-12));
  CHECK(five_point_acceleration::at(c, 5) == doctest::Approx(2.25).epsilon(1e-12));
}

TEST_CASE("five_point_acceleration: the central formula is exact for a cubic at interior samples with dt 0.5") {
  const std::size_t n = 16;
  const drive_cycle c = cubic_cycle(0.5, n);
  for (std::size_t k = 2; k + 3 <= n; ++k) {
    CAPTURE(k);
    const double t = 0.5 * static_cast<double>(k);
    CHECK(five_point_acceleration::at(c, k) == doctest::Approx(a_cubic(t)).epsilon(1e-12));
  }
  // k = 4 is t = 2 s: 0.5 + 0.4 + 0.12 = 1.02.
  CHECK(five_point_acceleration::at(c, 4) == doctest::Approx(1.02).epsilon(1e-12));
}

TEST_CASE("five_point_acceleration: sample 1 uses the one-sided three-point formula") {
  // dt = 1: V1 = 2 + 0.5 + 0.1 + 0.01 = 2.61, V2 = 2 + 1 + 0.4 + 0.08 = 3.48,
  // V3 = 2 + 1.5 + 0.9 + 0.27 = 4.67; (−3·2.61 + 4·3.48 − 4.67)/2 = (−7.83 + 13.92 − 4.67)/2 = 0.71.
  // (The exact V'(1) is 0.73; the formula's error −h²/3·V''' = −0.06/3 = −0.02 agrees.)
  CHECK(five_point_acceleration::at(cubic_cycle(1.0, 10), 1) == doctest::Approx(0.71).epsilon(1e-12));
  // dt = 0.5: V(0.5) = 2.27625, V(1) = 2.61, V(1.5) = 3.00875;
  // (−6.82875 + 10.44 − 3.00875)/(2·0.5) = 0.6025 (exact V'(0.5) = 0.6075; error −0.25/3·0.06 = −0.005).
  CHECK(five_point_acceleration::at(cubic_cycle(0.5, 10), 1) == doctest::Approx(0.6025).epsilon(1e-12));
}

TEST_CASE("five_point_acceleration: the first and the last two samples have zero acceleration") {
  const std::size_t n = 10;
  const drive_cycle c = cubic_cycle(1.0, n);
  CHECK(five_point_acceleration::at(c, 0) == 0.0);      // thesis a(1) = 0
  CHECK(five_point_acceleration::at(c, n - 2) == 0.0);  // thesis a(n−1) = 0
  CHECK(five_point_acceleration::at(c, n - 1) == 0.0);  // thesis a(n) = 0
  CHECK(five_point_acceleration::at(c, n - 3) != 0.0);  // the last interior sample is not zeroed
}

TEST_CASE("five_point_acceleration: a trace shorter than four samples has zero acceleration everywhere") {
  const drive_cycle c = cubic_cycle(1.0, 3);
  for (std::size_t k = 0; k < 3; ++k) CHECK(five_point_acceleration::at(c, k) == 0.0);
}

TEST_CASE("backward_difference_acceleration: is the plain backward difference and zero at the start") {
  const drive_cycle c = cubic_cycle(1.0, 6);
  CHECK(backward_difference_acceleration::at(c, 0) == 0.0);
  // k = 3: V3 − V2 = 4.67 − 3.48 = 1.19.
  CHECK(backward_difference_acceleration::at(c, 3) == doctest::Approx(1.19).epsilon(1e-12));
  // dt = 0.5, k = 1: (V(0.5) − V(0))/0.5 = (2.27625 − 2)/0.5 = 0.5525.
  CHECK(backward_difference_acceleration::at(cubic_cycle(0.5, 6), 1) == doctest::Approx(0.5525).epsilon(1e-12));
}

TEST_CASE("road_load: powers on the flat at 20 m/s and 1 m/s² by hand") {
  const vehicle_body b = small_body();
  drive_cycle c;
  c.speed_mps = {19.0, 20.0};  // backward difference at k = 1: (20 − 19)/1 = 1 m/s²
  const road_demand d = hevsim::road_load<backward_difference_acceleration>(b, c, 1);
  CHECK(d.speed_mps == 20.0);
  CHECK(d.accel_mps2 == doctest::Approx(1.0));
  CHECK(d.inertia_W == doctest::Approx(20000.0));  // m·a·V = 1000·1·20
  CHECK(d.aero_W == doctest::Approx(2880.0));      // ½·1.2·0.3·2·20³ = 0.36·8000
  CHECK(d.rolling_W == doctest::Approx(1962.0));   // 0.01·1000·9.81·20
  CHECK(d.grade_W == 0.0);                         // flat road
  CHECK(d.wheel_W() == doctest::Approx(24842.0));  // 20000 + 2880 + 1962
  CHECK(d.wheel_speed == doctest::Approx(20.0 / 0.33));  // V / r
}

TEST_CASE("road_load: a 5 percent grade adds m·g·sinθ·V and scales rolling by cosθ") {
  const vehicle_body b = small_body();
  drive_cycle c;
  c.speed_mps = {19.0, 20.0};
  c.grade = {0.05, 0.05};
  const road_demand d = hevsim::road_load<backward_difference_acceleration>(b, c, 1);
  // θ = atan(0.05): sinθ = 0.05/√(1 + 0.05²), cosθ = 1/√(1 + 0.05²), √1.0025 ≈ 1.0012492.
  const double root = std::sqrt(1.0 + 0.05 * 0.05);
  CHECK(d.grade_W == doctest::Approx(1000.0 * 9.81 * 20.0 * 0.05 / root));  // ≈ 9797.76 W
  CHECK(d.grade_W == doctest::Approx(9797.76).epsilon(1e-6));
  CHECK(d.rolling_W == doctest::Approx(1962.0 / root));  // ≈ 1959.55 W
  CHECK(d.inertia_W == doctest::Approx(20000.0));        // unchanged by the grade
  CHECK(d.aero_W == doctest::Approx(2880.0));
  CHECK(d.wheel_W() == doctest::Approx(20000.0 + 2880.0 + (1962.0 + 9810.0) / root));
}

TEST_CASE("road_load: a downhill grade gives negative grade power") {
  const vehicle_body b = small_body();
  drive_cycle c;
  c.speed_mps = {10.0, 10.0};
  c.grade = {-0.1, -0.1};
  const road_demand d = hevsim::road_load<backward_difference_acceleration>(b, c, 1);
  // −m·g·V·0.1/√1.01 = −9810/1.0049876 ≈ −9761.31 W.
  CHECK(d.grade_W == doctest::Approx(-9810.0 / std::sqrt(1.01)));
  CHECK(d.inertia_W == 0.0);  // constant speed
}

TEST_CASE("road_load: at rest there is no rolling, aero or inertia power") {
  const vehicle_body b = small_body();
  const drive_cycle c = hevsim::steady_speed(0.0, 10.0);
  const road_demand d = hevsim::road_load<five_point_acceleration>(b, c, 5);
  CHECK(d.rolling_W == 0.0);  // μ·m·g·V with V = 0 (and no static rolling force)
  CHECK(d.aero_W == 0.0);
  CHECK(d.inertia_W == 0.0);
  CHECK(d.wheel_W() == 0.0);
  CHECK(d.wheel_speed == 0.0);
}

TEST_CASE("road_load: at a steady speed the five-point scheme gives zero inertia power") {
  const vehicle_body b = small_body();
  const drive_cycle c = hevsim::steady_speed(20.0, 20.0);
  const road_demand d = hevsim::road_load<five_point_acceleration>(b, c, 10);
  // (V − 8V + 8V − V)/12 = 0 up to rounding.
  CHECK(std::abs(d.accel_mps2) < 1e-12);
  CHECK(d.wheel_W() == doctest::Approx(2880.0 + 1962.0));  // aero + rolling
}

TEST_CASE("vehicle_body: validate names the field that is out of range") {
  vehicle_body b = small_body();
  CHECK_NOTHROW(b.validate());
  b.mass_kg = 0.0;
  const std::string msg = hevsim_test::data_error_message([&] { b.validate(); });
  REQUIRE_FALSE(msg.empty());
  CHECK(hevsim_test::contains(msg, "mass_kg"));
  b = small_body();
  b.drag_coefficient = -0.1;
  CHECK_THROWS_AS(b.validate(), hevsim::data_error);
  b = small_body();
  b.wheel_radius_m = 0.0;
  CHECK_THROWS_AS(b.validate(), hevsim::data_error);
  b = small_body();
  b.rolling_coefficient = std::nan("");
  CHECK_THROWS_AS(b.validate(), hevsim::data_error);
}
