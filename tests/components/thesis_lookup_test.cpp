// Unit tests for components/thesis_lookup.hpp (thesis-model.md §4.1): the
// printed program's nearest-cell look-up with its late-starting band search,
// its fallbacks and its ×1.1 factor, and the corrected search.
//
// Hand-made map: speed axis 1000, 2000, 3000, 4000, 5000 rpm; torque axis
// 10, 20, 30, 40, 50 N·m; eff(i, j) = 0.40 + 0.10·i + 0.01·j, so the value
// names its cell: row i is the tenths digit − 4, column j the hundredths.
//   speed midpoints 1500, 2500, 3500, 4500 rpm; torque midpoints 15, 25, 35, 45 N·m.
// Rule (§4.1), 1-based: column s1 if rpm ≤ (s1+s2)/2, else the first k in
// 3..m−1 with (s(k−1)+s(k))/2 < rpm ≤ (s(k)+s(k+1))/2, else sm; row t1 if
// T ≤ (t1+t2)/2 (0.02 if also T ≤ 5), else the first k in 3..p−1 by the same
// test, else 0.35; < 500 rpm → 0.02; ×1.1 if the top torque value > 200.
#include <doctest/doctest.h>

#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/core/units.hpp>

#include "support/test_support.hpp"

using hevsim::thesis_efficiency_lookup;
using hevsim::thesis_lookup_flag;
using hevsim::thesis_lookup_result;
using hevsim_test::vec;

namespace {

Eigen::VectorXd speed_axis() {
  Eigen::VectorXd s(5);
  for (int j = 0; j < 5; ++j) s[j] = 1000.0 * (j + 1) * hevsim::units::rpm;  // 1000..5000 rpm in rad/s
  return s;
}

Eigen::MatrixXd eff_map() {
  Eigen::MatrixXd e(5, 5);
  e << 0.40, 0.41, 0.42, 0.43, 0.44,  //
      0.50, 0.51, 0.52, 0.53, 0.54,   //
      0.60, 0.61, 0.62, 0.63, 0.64,   //
      0.70, 0.71, 0.72, 0.73, 0.74,   //
      0.80, 0.81, 0.82, 0.83, 0.84;
  return e;
}

const Eigen::VectorXd small_torque = vec({10.0, 20.0, 30.0, 40.0, 50.0});
const Eigen::VectorXd large_torque = vec({50.0, 100.0, 150.0, 200.0, 250.0});   // top 250 > 200: ×1.1
const Eigen::VectorXd edge_torque = vec({40.0, 80.0, 120.0, 160.0, 200.0});     // top exactly 200: no ×1.1

thesis_lookup_result look(double rpm, double torque, bool faithful = true,
                          const Eigen::VectorXd& tq = small_torque) {
  return thesis_efficiency_lookup(tq, speed_axis(), eff_map(), rpm * hevsim::units::rpm, torque, faithful);
}

}  // namespace

// Speed tests use T = 30 N·m: 30 > 15, and the faithful band search (k = 3..4,
// 1-based) finds 25 < 30 ≤ 35 → row 3 (0-based 2): efficiencies 0.6x.

TEST_CASE("thesis_efficiency_lookup: a speed below the first midpoint reads column 0") {
  const auto r = look(1200.0, 30.0);  // 1200 ≤ 1500 → s1
  CHECK(r.efficiency == doctest::Approx(0.60));
  CHECK(r.flag == thesis_lookup_flag::none);
}

TEST_CASE("thesis_efficiency_lookup: faithful, a speed in the second band reads the last column") {
  // 1800 is in (1500, 2500]; the printed search starts at k = 3, whose band is
  // (2500, 3500], then k = 4 (3500, 4500]: no match → sm, the last column.
  const auto r = look(1800.0, 30.0);
  CHECK(r.efficiency == doctest::Approx(0.64));
  CHECK(r.flag == thesis_lookup_flag::none);
}

TEST_CASE("thesis_efficiency_lookup: faithful, speeds in later bands read their own column") {
  CHECK(look(2800.0, 30.0).efficiency == doctest::Approx(0.62));  // (2500, 3500] → s3
  CHECK(look(4000.0, 30.0).efficiency == doctest::Approx(0.63));  // (3500, 4500] → s4
  CHECK(look(4800.0, 30.0).efficiency == doctest::Approx(0.64));  // > 4500 → sm
  CHECK(look(9000.0, 30.0).efficiency == doctest::Approx(0.64));  // far above the map → sm
}

TEST_CASE("thesis_efficiency_lookup: a torque below the first midpoint reads row 0") {
  const auto r = look(2800.0, 12.0);  // 12 ≤ 15 and 12 > 5 → t1, column s3
  CHECK(r.efficiency == doctest::Approx(0.42));
  CHECK(r.flag == thesis_lookup_flag::none);
}

TEST_CASE("thesis_efficiency_lookup: faithful, a torque in the second band gets the 0.35 fallback") {
  // 18 is in (15, 25]; the search starts at k = 3 (25, 35] and k = 4 (35, 45]:
  // no match → 0.35 with the high-torque flag.
  const auto r = look(2800.0, 18.0);
  CHECK(r.efficiency == doctest::Approx(0.35));
  CHECK(r.flag == thesis_lookup_flag::high_torque);
}

TEST_CASE("thesis_efficiency_lookup: a torque above the top midpoint gets the 0.35 fallback") {
  const auto r = look(2800.0, 47.0);  // 47 > 45 → 0.35
  CHECK(r.efficiency == doctest::Approx(0.35));
  CHECK(r.flag == thesis_lookup_flag::high_torque);
  CHECK(look(2800.0, 40.0).efficiency == doctest::Approx(0.72));  // 35 < 40 ≤ 45 → t4, s3
}

TEST_CASE("thesis_efficiency_lookup: a torque at or below 5 N·m gives 0.02 with the low-torque flag") {
  const auto r = look(2800.0, 4.0);
  CHECK(r.efficiency == doctest::Approx(0.02));
  CHECK(r.flag == thesis_lookup_flag::low_torque);
  CHECK(look(2800.0, 5.0).efficiency == doctest::Approx(0.02));  // T ≤ 5 includes 5
  CHECK(look(2800.0, -3.0).flag == thesis_lookup_flag::low_torque);  // negative torque is ≤ 5 too
}

TEST_CASE("thesis_efficiency_lookup: a speed below 500 rpm gives 0.02 with the low-speed flag") {
  const auto r = look(400.0, 30.0);
  CHECK(r.efficiency == doctest::Approx(0.02));
  CHECK(r.flag == thesis_lookup_flag::low_speed);
  // It overrides the high-torque fallback as well.
  const auto h = look(400.0, 18.0);
  CHECK(h.efficiency == doctest::Approx(0.02));
  CHECK(h.flag == thesis_lookup_flag::low_speed);
  // 600 rpm is above the limit and reads column 0 (600 ≤ 1500).
  CHECK(look(600.0, 30.0).efficiency == doctest::Approx(0.60));
}

TEST_CASE("thesis_efficiency_lookup: corrected, the second speed band reads column 1") {
  const auto r = look(1800.0, 30.0, false);  // the search starts at k = 2: (1500, 2500] → s2
  CHECK(r.efficiency == doctest::Approx(0.61));
  CHECK(r.flag == thesis_lookup_flag::none);
  CHECK(look(2800.0, 30.0, false).efficiency == doctest::Approx(0.62));  // other bands unchanged
}

TEST_CASE("thesis_efficiency_lookup: corrected, the second torque band reads row 1") {
  const auto r = look(2800.0, 18.0, false);  // (15, 25] → t2
  CHECK(r.efficiency == doctest::Approx(0.52));
  CHECK(r.flag == thesis_lookup_flag::none);
}

TEST_CASE("thesis_efficiency_lookup: corrected, a torque above the top midpoint reads the top row") {
  const auto r = look(2800.0, 47.0, false);  // no fallback: last row t5
  CHECK(r.efficiency == doctest::Approx(0.82));
  CHECK(r.flag == thesis_lookup_flag::none);
}

TEST_CASE("thesis_efficiency_lookup: a map whose top torque exceeds 200 N·m is scaled by 1.1") {
  // Torque axis 50..250, midpoints 75, 125, 175, 225.
  CHECK(look(2800.0, 130.0, true, large_torque).efficiency == doctest::Approx(0.682));  // 125 < 130 ≤ 175 → 0.62·1.1
  CHECK(look(2800.0, 60.0, true, large_torque).efficiency == doctest::Approx(0.462));   // ≤ 75 → 0.42·1.1
}

TEST_CASE("thesis_efficiency_lookup: the 1.1 factor applies to the fallbacks too") {
  const auto hi = look(2800.0, 90.0, true, large_torque);  // (75, 125] → 0.35 fallback, ×1.1
  CHECK(hi.efficiency == doctest::Approx(0.385));
  CHECK(hi.flag == thesis_lookup_flag::high_torque);
  CHECK(look(400.0, 130.0, true, large_torque).efficiency == doctest::Approx(0.022));  // 0.02·1.1
  CHECK(look(2800.0, 4.0, true, large_torque).efficiency == doctest::Approx(0.022));   // 0.02·1.1
}

TEST_CASE("thesis_efficiency_lookup: a map whose top torque is exactly 200 N·m is not scaled") {
  // Torque axis 40..200 (midpoints 60, 100, 140, 180): 130 is in (100, 140] → t3 → 0.62, no factor.
  CHECK(look(2800.0, 130.0, true, edge_torque).efficiency == doctest::Approx(0.62));
}
