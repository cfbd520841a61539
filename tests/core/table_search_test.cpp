// axis::locate finds the interval by a guess from the mean spacing, checked
// against its neighbours, with bisection when the guess is off. Whatever the
// spacing, the interval must be the one the definition gives: the last
// point at or below the query (the last interval for the top point), found
// here by a plain scan.
#include <doctest/doctest.h>

#include <hevsim/core/table.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "support/test_support.hpp"

using hevsim::axis;

namespace {

// Interval of x by definition: the largest i with p[i] <= x, at most n − 2.
Eigen::Index scan_interval(const Eigen::VectorXd& p, double x) {
  Eigen::Index i = 0;
  while (i + 2 < p.size() && p[i + 1] <= x) ++i;
  return i;
}

void check_axis(const std::string& label, const Eigen::VectorXd& p) {
  CAPTURE(label);
  const axis a(label, p);
  std::vector<double> queries;
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    queries.push_back(p[k]);  // on every point
    if (k + 1 < p.size()) {
      for (double f : {1e-12, 0.25, 0.5, 0.75, 1.0 - 1e-12}) queries.push_back(p[k] + f * (p[k + 1] - p[k]));
    }
  }
  for (double x : queries) {
    CAPTURE(x);
    const axis::position pos = a.locate(x);
    REQUIRE(pos.i == scan_interval(p, x));
    CHECK_FALSE(pos.outside);
    CHECK(pos.t >= 0.0);
    CHECK(pos.t <= 1.0);
  }
}

}  // namespace

TEST_CASE("table search: every query lands in its interval on even and uneven axes") {
  const int n = 40;
  Eigen::VectorXd even(n), geometric(n), clustered(n), last_apart(5);
  for (int k = 0; k < n; ++k) {
    even[k] = 100.0 + 25.0 * k;
    geometric[k] = std::pow(1.3, k);                     // the guess is far off at the low end
    clustered[k] = k < n - 1 ? 1e-3 * k : 1000.0;          // all but one point in the first 0.1 %
  }
  last_apart << 14.5, 29.0, 43.5, 58.0, 179.8;            // an engine map's torque axis shape
  check_axis("even", even);
  check_axis("geometric", geometric);
  check_axis("clustered", clustered);
  check_axis("last apart", last_apart);
  check_axis("two points", hevsim_test::vec({-1.0, 1.0}));
}

TEST_CASE("table search: outside the axis the edge intervals are used") {
  const axis a("x", hevsim_test::vec({0.0, 1.0, 10.0}), hevsim::extrapolation::linear);
  const axis::position below = a.locate(-1.0), above = a.locate(19.0);
  CHECK(below.i == 0);
  CHECK(below.outside);
  CHECK(below.t == doctest::Approx(-1.0));
  CHECK(above.i == 1);
  CHECK(above.outside);
  CHECK(above.t == doctest::Approx(2.0));  // (19 − 1) / (10 − 1)
}

TEST_CASE("table search: locate_near gives locate's answer whatever the hint") {
  // Hints right, one off, far off, out of range and negative: the answer
  // is the definition's interval every time (a stale hint only costs time).
  const axis a("x", hevsim_test::vec({0.0, 1.0, 3.0, 6.0, 10.0, 15.0}));
  for (double x : {-1.0, 0.0, 0.5, 1.0, 2.9, 3.0, 7.0, 10.0, 14.99, 15.0, 16.0}) {
    const axis::position want = a.locate(x);
    for (Eigen::Index hint : {Eigen::Index{-1}, Eigen::Index{0}, Eigen::Index{2}, Eigen::Index{4}, Eigen::Index{9}}) {
      CAPTURE(x);
      CAPTURE(hint);
      const axis::position got = a.locate_near(x, hint);
      CHECK(got.i == want.i);
      CHECK(got.t == want.t);
      CHECK(got.outside == want.outside);
    }
  }
}

TEST_CASE("table search: a position found once reads several tables as their own look-ups do") {
  const axis x("x", hevsim_test::vec({0.0, 2.0, 4.0}));
  const hevsim::table1d<> f("f", x, hevsim_test::vec({1.0, 3.0, 4.0}));
  const hevsim::table1d<> g("g", x, hevsim_test::vec({-2.0, 0.0, 8.0}));
  const hevsim::table1d<hevsim::nearest_cell> h("h", x, hevsim_test::vec({5.0, 6.0, 7.0}));
  for (double q : {-1.0, 0.5, 1.0, 3.0, 4.0, 9.0}) {
    CAPTURE(q);
    const axis::position at = x.locate(q);
    CHECK(f.at(at).value == f(q).value);
    CHECK(g.at(at).value == g(q).value);
    CHECK(h.at(at).value == h(q).value);
    CHECK(h.at(at).outside == h(q).outside);
  }
  // By hand: at x = 3, halfway between 2 and 4: f = 3.5, g = 4, h ties low to 6.
  const axis::position mid = x.locate(3.0);
  CHECK(f.at(mid).value == doctest::Approx(3.5));
  CHECK(g.at(mid).value == doctest::Approx(4.0));
  CHECK(h.at(mid).value == 6.0);
  // 3-D: two planes of 2 × 2, v = 100·i + 10·j + k at the corners; at the
  // centre of the cube the trilinear value is the mean, 55.5.
  const axis a("a", hevsim_test::vec({0.0, 1.0})), b("b", hevsim_test::vec({0.0, 1.0})), c("c", hevsim_test::vec({0.0, 1.0}));
  const hevsim::table3d<> cube("cube", a, b, c, hevsim_test::vec({0.0, 1.0, 10.0, 11.0, 100.0, 101.0, 110.0, 111.0}));
  CHECK(cube.at(a.locate(0.5), b.locate(0.5), c.locate(0.5)).value == doctest::Approx(55.5));
  for (double q : {-0.5, 0.25, 0.9, 1.5}) {
    CAPTURE(q);
    CHECK(cube.at(a.locate(q), b.locate(0.3), c.locate(1.0 - q)).value == cube(q, 0.3, 1.0 - q).value);
    CHECK(cube.at(a.locate(q), b.locate(0.3), c.locate(1.0 - q)).outside == cube(q, 0.3, 1.0 - q).outside);
  }
  CHECK(x.same_grid(axis("y", hevsim_test::vec({0.0, 2.0, 4.0}))));
  CHECK_FALSE(x.same_grid(axis("y", hevsim_test::vec({0.0, 2.0, 4.0}), hevsim::extrapolation::linear)));
  CHECK_FALSE(x.same_grid(axis("y", hevsim_test::vec({0.0, 2.0}))));
}
