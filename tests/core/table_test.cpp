// Unit tests for core/table.hpp: axis validation and 1-D/2-D/3-D look-ups.
// Every expected value is worked out by hand in the comment beside it.
#include <doctest/doctest.h>

#include <hevsim/core/table.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "support/test_support.hpp"

using hevsim::axis;
using hevsim::data_error;
using hevsim::extrapolation;
using hevsim::linear_interp;
using hevsim::nearest_cell;
using hevsim::table1d;
using hevsim::table2d;
using hevsim::table3d;
using hevsim_test::contains;
using hevsim_test::data_error_message;
using hevsim_test::vec;

namespace {

// x = 0, 1, 3 with y = 10, 20, 60: slope 10 on [0, 1], slope 20 on [1, 3].
template <class L = linear_interp>
table1d<L> ramp1d(extrapolation ext = extrapolation::clamp) {
  return table1d<L>("ramp", axis("x", vec({0.0, 1.0, 3.0}), ext), vec({10.0, 20.0, 60.0}));
}

// rows r = 0, 2; cols c = 0, 10, 20;
//   v(r=0, c) = 1, 2, 4
//   v(r=2, c) = 3, 6, 10
template <class L = linear_interp>
table2d<L> grid2d(extrapolation row_ext = extrapolation::clamp) {
  Eigen::MatrixXd v(2, 3);
  v << 1.0, 2.0, 4.0, 3.0, 6.0, 10.0;
  return table2d<L>("grid", axis("r", vec({0.0, 2.0}), row_ext), axis("c", vec({0.0, 10.0, 20.0})), v);
}

// a = 0, 1, 2; b = 0, 10; c = 0, 4; flat index (i*2 + j)*2 + k.
// Plane i = 0 is all 100; plane i = 1 holds 1, 2, 4, 8; plane i = 2 holds 16, 32, 64, 128.
template <class L = linear_interp>
table3d<L> grid3d(extrapolation a_ext = extrapolation::clamp) {
  return table3d<L>("cube", axis("a", vec({0.0, 1.0, 2.0}), a_ext), axis("b", vec({0.0, 10.0})),
                    axis("c", vec({0.0, 4.0})),
                    vec({100, 100, 100, 100, 1, 2, 4, 8, 16, 32, 64, 128}));
}

}  // namespace

// ---------------------------------------------------------------------------
// axis validation
// ---------------------------------------------------------------------------

TEST_CASE("axis: fewer than two points throws a data_error naming the axis") {
  const std::string msg = data_error_message([] { axis("speed", vec({1.0})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "speed"));
  CHECK(contains(msg, "2 points"));
  CHECK_THROWS_AS(axis("empty", Eigen::VectorXd()), data_error);
}

TEST_CASE("axis: a NaN point throws a data_error naming the axis and the index") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = data_error_message([&] { axis("torque", vec({0.0, nan, 2.0})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "torque"));
  CHECK(contains(msg, "point 1"));  // the NaN is at index 1
}

TEST_CASE("axis: an infinite point throws a data_error") {
  CHECK_THROWS_AS(axis("x", vec({0.0, 1.0, std::numeric_limits<double>::infinity()})), data_error);
}

TEST_CASE("axis: a decreasing point throws a data_error naming the axis and the index") {
  // 1, 3, 2: the order breaks between index 1 and index 2.
  const std::string msg = data_error_message([] { axis("rpm", vec({1.0, 3.0, 2.0})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "rpm"));
  CHECK(contains(msg, "index 2"));
}

TEST_CASE("axis: a duplicated point throws a data_error naming the axis and the index") {
  // 1, 2, 2, 3: index 2 repeats index 1, not strictly increasing.
  const std::string msg = data_error_message([] { axis("soc", vec({1.0, 2.0, 2.0, 3.0})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "soc"));
  CHECK(contains(msg, "index 2"));
}

TEST_CASE("axis: a valid axis keeps its points, name and policy") {
  const axis a("x", vec({-1.0, 0.5, 4.0}), extrapolation::linear);
  CHECK(a.size() == 3);
  CHECK(a.front() == -1.0);
  CHECK(a.back() == 4.0);
  CHECK(a[1] == 0.5);
  CHECK(a.name() == "x");
  CHECK(a.extrapolation_policy() == extrapolation::linear);
}

// ---------------------------------------------------------------------------
// table1d
// ---------------------------------------------------------------------------

TEST_CASE("table1d: linear look-up at a grid point returns the grid value") {
  const auto t = ramp1d();
  const auto s = t(1.0);  // x = 1 is a grid point with y = 20
  CHECK(s.value == doctest::Approx(20.0));
  CHECK_FALSE(s.outside);
  CHECK(t(0.0).value == doctest::Approx(10.0));  // first point
  CHECK(t(3.0).value == doctest::Approx(60.0));  // last point (lands in the last interval, t = 1)
  CHECK_FALSE(t(3.0).outside);
}

TEST_CASE("table1d: linear look-up at a midpoint is the mean of its neighbours") {
  const auto t = ramp1d();
  CHECK(t(0.5).value == doctest::Approx(15.0));  // (10 + 20) / 2
  CHECK(t(2.0).value == doctest::Approx(40.0));  // (20 + 60) / 2
}

TEST_CASE("table1d: linear look-up at a general point") {
  const auto t = ramp1d();
  CHECK(t(0.25).value == doctest::Approx(12.5));  // 10 + 0.25·(20 − 10)
  CHECK(t(2.5).value == doctest::Approx(50.0));   // 20 + (2.5 − 1)/2·(60 − 20) = 20 + 0.75·40
}

TEST_CASE("table1d: nearest_cell picks the nearer point") {
  const auto t = ramp1d<nearest_cell>();
  CHECK(t(0.4).value == 10.0);  // 0.4 is nearer 0 than 1
  CHECK(t(0.6).value == 20.0);  // 0.6 is nearer 1
  CHECK(t(2.1).value == 60.0);  // 2.1 is past the midpoint 2 of [1, 3]
  CHECK(t(1.9).value == 20.0);  // 1.9 is before it
  CHECK_FALSE(t(0.4).outside);
}

TEST_CASE("table1d: nearest_cell on an exact midpoint goes to the lower point") {
  const auto t = ramp1d<nearest_cell>();
  CHECK(t(0.5).value == 10.0);  // midpoint of 0 and 1 → 0
  CHECK(t(2.0).value == 20.0);  // midpoint of 1 and 3 → 1
}

TEST_CASE("table1d: clamp extrapolation holds the edge value and flags outside") {
  const auto t = ramp1d();
  const auto lo = t(-5.0), hi = t(7.0);
  CHECK(lo.value == doctest::Approx(10.0));  // held at y(0)
  CHECK(lo.outside);
  CHECK(hi.value == doctest::Approx(60.0));  // held at y(3)
  CHECK(hi.outside);
}

TEST_CASE("table1d: linear extrapolation extends the edge slope and flags outside") {
  const auto t = ramp1d(extrapolation::linear);
  const auto lo = t(-1.0), hi = t(5.0);
  CHECK(lo.value == doctest::Approx(0.0));  // 10 + (−1 − 0)·10 (slope of [0, 1] is 10)
  CHECK(lo.outside);
  CHECK(hi.value == doctest::Approx(100.0));  // 60 + (5 − 3)·20 (slope of [1, 3] is 20)
  CHECK(hi.outside);
}

TEST_CASE("table1d: nearest_cell outside the axis returns the edge point and flags outside") {
  const auto t = ramp1d<nearest_cell>();
  CHECK(t(-2.0).value == 10.0);
  CHECK(t(-2.0).outside);
  CHECK(t(9.0).value == 60.0);
  CHECK(t(9.0).outside);
}

TEST_CASE("table1d: a NaN query is reported as outside") {
  const auto t = ramp1d();
  const auto s = t(std::numeric_limits<double>::quiet_NaN());
  CHECK(s.outside);             // !(NaN >= x0) is true: the query is off the axis
  CHECK(s.value == 10.0);       // and is held at the first point, not propagated
}

TEST_CASE("table1d: a value count that differs from the axis throws") {
  const std::string msg = data_error_message(
      [] { table1d<>("short", axis("x", vec({0.0, 1.0, 2.0})), vec({1.0, 2.0})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "short"));
}

TEST_CASE("table1d: a non-finite value throws naming the table and flat index") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = data_error_message(
      [&] { table1d<>("bad", axis("x", vec({0.0, 1.0, 2.0})), vec({1.0, 2.0, nan})); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "bad"));
  CHECK(contains(msg, "flat index 2"));
}

// ---------------------------------------------------------------------------
// table2d
// ---------------------------------------------------------------------------

TEST_CASE("table2d: bilinear look-up at a grid point returns the grid value") {
  const auto t = grid2d();
  CHECK(t(2.0, 10.0).value == doctest::Approx(6.0));  // v(r=2, c=10)
  CHECK(t(0.0, 20.0).value == doctest::Approx(4.0));  // v(r=0, c=20)
  CHECK(t(2.0, 20.0).value == doctest::Approx(10.0)); // the far corner
  CHECK_FALSE(t(2.0, 20.0).outside);
}

TEST_CASE("table2d: bilinear look-up at a cell centre is the mean of its four corners") {
  const auto t = grid2d();
  CHECK(t(1.0, 5.0).value == doctest::Approx(3.0));    // (1 + 2 + 3 + 6)/4 = 12/4
  CHECK(t(1.0, 15.0).value == doctest::Approx(5.5));   // (2 + 4 + 6 + 10)/4 = 22/4
}

TEST_CASE("table2d: bilinear look-up at a general point") {
  const auto t = grid2d();
  // (r, c) = (0.5, 15): along c at r = 0: (2 + 4)/2 = 3; at r = 2: (6 + 10)/2 = 8;
  // along r with fraction 0.5/2 = 0.25: 3 + 0.25·(8 − 3) = 4.25.
  CHECK(t(0.5, 15.0).value == doctest::Approx(4.25));
  // (r, c) = (1.5, 2): at r = 0: 1 + 0.2·1 = 1.2; at r = 2: 3 + 0.2·3 = 3.6;
  // fraction 0.75: 1.2 + 0.75·2.4 = 3.0.
  CHECK(t(1.5, 2.0).value == doctest::Approx(3.0));
}

TEST_CASE("table2d: nearest_cell picks the nearer grid point and breaks midpoint ties low") {
  const auto t = grid2d<nearest_cell>();
  CHECK(t(0.9, 14.0).value == 2.0);   // r → 0 (0.9 < 1), c → 10 (14 < 15)
  CHECK(t(1.1, 15.1).value == 10.0);  // r → 2, c → 20
  CHECK(t(1.0, 15.0).value == 2.0);   // both on midpoints → lower: r = 0, c = 10
  CHECK(t(1.0, 5.0).value == 1.0);    // both on midpoints → lower: r = 0, c = 0
  CHECK_FALSE(t(1.0, 5.0).outside);
}

TEST_CASE("table2d: clamp extrapolation holds the edge and flags outside") {
  const auto t = grid2d();
  CHECK(t(3.0, 25.0).value == doctest::Approx(10.0));  // both held at the far corner
  CHECK(t(3.0, 25.0).outside);
  CHECK(t(-1.0, 5.0).value == doctest::Approx(1.5));   // r held at 0: (1 + 2)/2
  CHECK(t(-1.0, 5.0).outside);
  CHECK(t(1.0, -3.0).value == doctest::Approx(2.0));   // c held at 0: (1 + 3)/2
  CHECK(t(1.0, -3.0).outside);
}

TEST_CASE("table2d: linear extrapolation on the row axis extends the edge slope") {
  const auto t = grid2d(extrapolation::linear);
  // c = 5: v(r=0) = 1.5, v(r=2) = 4.5, slope 1.5 per unit r; r = 3 → 4.5 + 1·1.5 = 6.
  CHECK(t(3.0, 5.0).value == doctest::Approx(6.0));
  CHECK(t(3.0, 5.0).outside);
  // r = −2 at c = 0: v(0) = 1, v(2) = 3, slope 1; 1 − 2 = −1.
  CHECK(t(-2.0, 0.0).value == doctest::Approx(-1.0));
  CHECK(t(-2.0, 0.0).outside);
}

TEST_CASE("table2d: a shape that does not match the axes throws") {
  Eigen::MatrixXd v(2, 2);
  v << 1, 2, 3, 4;
  const std::string msg = data_error_message(
      [&] { table2d<>("g", axis("r", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0, 2.0})), v); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "shape 2x2"));
  // Transposed storage (3x2 for 2 rows, 3 columns) is also a mismatch.
  Eigen::MatrixXd w(3, 2);
  w << 1, 2, 3, 4, 5, 6;
  CHECK_THROWS_AS(table2d<>("g", axis("r", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0, 2.0})), w), data_error);
}

TEST_CASE("table2d: a non-finite value throws") {
  Eigen::MatrixXd v(2, 2);
  v << 1, 2, std::numeric_limits<double>::infinity(), 4;
  CHECK_THROWS_AS(table2d<>("g", axis("r", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0})), v), data_error);
}

// ---------------------------------------------------------------------------
// table3d
// ---------------------------------------------------------------------------

TEST_CASE("table3d: at() follows the documented flat layout") {
  const auto t = grid3d();
  CHECK(t.at(2, 1, 0) == 64.0);  // flat (2·2 + 1)·2 + 0 = 10 → 64
  CHECK(t.at(1, 0, 1) == 2.0);   // flat (1·2 + 0)·2 + 1 = 5 → 2
}

TEST_CASE("table3d: trilinear look-up at a grid point returns the grid value") {
  const auto t = grid3d();
  CHECK(t(1.0, 0.0, 4.0).value == doctest::Approx(2.0));    // (i, j, k) = (1, 0, 1)
  CHECK(t(2.0, 10.0, 0.0).value == doctest::Approx(64.0));  // (2, 1, 0)
  CHECK(t(2.0, 10.0, 4.0).value == doctest::Approx(128.0)); // last corner
}

TEST_CASE("table3d: trilinear look-up at a cell centre equals the mean of the 8 corners") {
  const auto t = grid3d();
  // Cell a ∈ [1, 2], b ∈ [0, 10], c ∈ [0, 4]: corners 1, 2, 4, 8, 16, 32, 64, 128;
  // mean = 255/8 = 31.875.
  CHECK(t(1.5, 5.0, 2.0).value == doctest::Approx(31.875));
  // Cell a ∈ [0, 1]: corners 100 ×4 and 1, 2, 4, 8: (400 + 15)/8 = 51.875.
  CHECK(t(0.5, 5.0, 2.0).value == doctest::Approx(51.875));
  CHECK_FALSE(t(1.5, 5.0, 2.0).outside);
}

TEST_CASE("table3d: trilinear look-up reproduces an affine function at a general point") {
  // v = 1 + 4a + 2b + c on the unit cube is reproduced exactly by trilinear
  // interpolation: at (0.25, 0.5, 0.75), 1 + 1 + 1 + 0.75 = 3.75.
  const table3d<> t("affine", axis("a", vec({0.0, 1.0})), axis("b", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0})),
                    vec({1, 2, 3, 4, 5, 6, 7, 8}));  // (i·2 + j)·2 + k → 1 + 4i + 2j + k
  CHECK(t(0.25, 0.5, 0.75).value == doctest::Approx(3.75));
}

TEST_CASE("table3d: nearest_cell picks the nearer corner and breaks midpoint ties low") {
  const auto t = grid3d<nearest_cell>();
  CHECK(t(1.5, 5.0, 2.0).value == 1.0);    // all on midpoints → (1, 0, 0) → 1
  CHECK(t(1.6, 6.0, 2.1).value == 128.0);  // → (2, 1, 1) → 128
  CHECK(t(0.4, 6.0, 1.0).value == 100.0);  // → (0, 1, 0) → 100
}

TEST_CASE("table3d: clamp extrapolation holds the edge plane and flags outside") {
  const auto t = grid3d();
  // a = 3 is held at a = 2: the centre of plane 2 is (16 + 32 + 64 + 128)/4 = 60.
  const auto s = t(3.0, 5.0, 2.0);
  CHECK(s.value == doctest::Approx(60.0));
  CHECK(s.outside);
}

TEST_CASE("table3d: linear extrapolation extends the edge slope") {
  const auto t = grid3d(extrapolation::linear);
  // At (b, c) = (0, 0): v(a=1) = 1, v(a=2) = 16, slope 15; a = 3 → 16 + 15 = 31.
  const auto s = t(3.0, 0.0, 0.0);
  CHECK(s.value == doctest::Approx(31.0));
  CHECK(s.outside);
}

TEST_CASE("table3d: a value count that does not match the axes throws") {
  CHECK_THROWS_AS(table3d<>("c", axis("a", vec({0.0, 1.0})), axis("b", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0})),
                            vec({1, 2, 3, 4, 5, 6, 7})),
                  data_error);  // 7 values for 2·2·2 = 8
}

TEST_CASE("table3d: a non-finite value throws naming the flat index") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = data_error_message([&] {
    table3d<>("c", axis("a", vec({0.0, 1.0})), axis("b", vec({0.0, 1.0})), axis("c", vec({0.0, 1.0})),
              vec({1, 2, 3, nan, 5, 6, 7, 8}));
  });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "flat index 3"));
}
