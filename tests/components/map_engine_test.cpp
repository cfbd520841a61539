// Unit tests for components/map_engine.hpp and components/engine_data.hpp.
// A hand-made 2×2 map makes every number hand-computable:
//
//   torque axis 10, 30 N·m; speed axis 100, 200 rad/s; LHV 40 000 J/g
//   fuel rate (g/s)       100 rad/s   200 rad/s
//     T = 10 N·m            0.10        0.20
//     T = 30 N·m            0.25        0.45
//   efficiency T·ω/(ṁ·LHV): 1000/4000 = 0.25, 2000/8000 = 0.25,
//                           3000/10000 = 0.30, 6000/18000 = 1/3.
#include <doctest/doctest.h>

#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "support/test_support.hpp"

using hevsim::data_error;
using hevsim::engine_map_data;
using hevsim::linear_interp;
using hevsim::map_engine;
using hevsim::nearest_cell;
using hevsim_test::contains;
using hevsim_test::data_error_message;
using hevsim_test::vec;

namespace {

engine_map_data hand_map() {
  engine_map_data d;
  d.id = "hand";
  d.fuel = "gasoline";
  d.displacement_L = 2.0;
  d.speed_rad_s = vec({100.0, 200.0});
  d.torque_Nm = vec({10.0, 30.0});
  d.fuel_rate_g_per_s.resize(2, 2);
  d.fuel_rate_g_per_s << 0.10, 0.20, 0.25, 0.45;
  d.curve_speed_rad_s = vec({100.0, 200.0});
  d.max_torque_Nm = vec({50.0, 60.0});
  d.closed_throttle_torque_Nm = vec({-10.0, -20.0});
  d.lhv_J_per_g = 40000.0;
  d.density_g_per_L = 750.0;
  return d;
}

map_engine<linear_interp> hand_engine() { return map_engine<linear_interp>(hand_map(), {90.0}); }

const std::string saturn_path = std::string(HEVSIM_DATA_DIR) + "/maps/advisor_fc_si95_saturn_1p9_dohc.json";

}  // namespace

TEST_CASE("map_engine: fuel at a grid point is the map's fuel rate times the LHV") {
  const auto e = hand_engine();
  const auto f = e.fuel(200.0, 30.0);
  CHECK(f.fuel_W == doctest::Approx(18000.0));  // 0.45 g/s · 40 000 J/g
  CHECK_FALSE(f.extrapolated);
  CHECK_FALSE(f.outside_map);
  CHECK(e.fuel(100.0, 10.0).fuel_W == doctest::Approx(4000.0));  // 0.10 · 40 000
}

TEST_CASE("map_engine: bilinear fuel at the cell centre is the mean of the four corners") {
  const auto e = hand_engine();
  // (0.10 + 0.20 + 0.25 + 0.45)/4 = 0.25 g/s → 10 000 W.
  const auto f = e.fuel(150.0, 20.0);
  CHECK(f.fuel_W == doctest::Approx(10000.0));
  CHECK_FALSE(f.extrapolated);
  CHECK_FALSE(f.outside_map);
}

TEST_CASE("map_engine: bilinear fuel at a general point") {
  const auto e = hand_engine();
  // (ω, T) = (125, 15): speed fraction 0.25, torque fraction 0.25.
  // T = 10 row: 0.10 + 0.25·0.10 = 0.125; T = 30 row: 0.25 + 0.25·0.20 = 0.30;
  // 0.125 + 0.25·(0.30 − 0.125) = 0.16875 g/s → 6750 W.
  CHECK(e.fuel(125.0, 15.0).fuel_W == doctest::Approx(6750.0));
}

TEST_CASE("map_engine: below the lowest torque row the fuel follows the Willans line and is flagged") {
  const auto e = hand_engine();
  // At ω = 100, slope (0.25 − 0.10)/20 = 0.0075 g/s per N·m; T = 0: 0.10 − 10·0.0075 = 0.025 g/s → 1000 W.
  const auto f0 = e.fuel(100.0, 0.0);
  CHECK(f0.fuel_W == doctest::Approx(1000.0));
  CHECK(f0.extrapolated);
  CHECK_FALSE(f0.outside_map);
  // At ω = 200, slope (0.45 − 0.20)/20 = 0.0125; T = 0: 0.20 − 0.125 = 0.075 g/s → 3000 W.
  CHECK(e.fuel(200.0, 0.0).fuel_W == doctest::Approx(3000.0));
  // At ω = 150 the two lines average: 0.05 g/s → 2000 W.
  CHECK(e.fuel(150.0, 0.0).fuel_W == doctest::Approx(2000.0));
}

TEST_CASE("map_engine: below zero torque fuel falls linearly to the fuel cut at the closed-throttle torque") {
  const auto e = hand_engine();
  // ω = 100: the closed-throttle torque is −10 N·m, so T = −10 is the fuel cut.
  const auto f = e.fuel(100.0, -10.0);
  CHECK(f.fuel_W == 0.0);
  CHECK(e.fuel(100.0, -15.0).fuel_W == 0.0);  // beyond the cut: still nothing
  // ω = 200: closed throttle −20 N·m, no-load fuel 3000 W (test above); at
  // T = −10, halfway from 0 to −20: 3000·(−10 − (−20))/20 = 1500 W.
  CHECK(e.fuel(200.0, -10.0).fuel_W == doctest::Approx(1500.0));
  // Continuous at 0 N·m: just below equals the no-load value.
  CHECK(e.fuel(200.0, -1e-9).fuel_W == doctest::Approx(3000.0));
  CHECK(e.efficiency(100.0, -10.0) == 0.0);  // no fuel: efficiency reported as 0
}

TEST_CASE("map_engine: above the top torque row the fuel is extended linearly and flagged outside") {
  const auto e = hand_engine();
  // ω = 100, T = 40: 0.10 + 1.5·0.15 = 0.325 g/s → 13 000 W.
  const auto f = e.fuel(100.0, 40.0);
  CHECK(f.fuel_W == doctest::Approx(13000.0));
  CHECK(f.outside_map);
  CHECK_FALSE(f.extrapolated);
}

TEST_CASE("map_engine: outside the speed axis the map is held at its edge and flagged outside") {
  const auto e = hand_engine();
  // ω = 300 is held at 200: (0.20 + 0.45)/2 = 0.325 g/s at T = 20 → 13 000 W.
  const auto hi = e.fuel(300.0, 20.0);
  CHECK(hi.fuel_W == doctest::Approx(13000.0));
  CHECK(hi.outside_map);
  CHECK_FALSE(hi.extrapolated);
  // ω = 50 held at 100, T = 5 (below the lowest row): 0.10 − 5·0.0075 = 0.0625 g/s → 2500 W;
  // the speed is outside, so it is reported as outside, not as a Willans extension.
  const auto lo = e.fuel(50.0, 5.0);
  CHECK(lo.fuel_W == doctest::Approx(2500.0));
  CHECK(lo.outside_map);
  CHECK_FALSE(lo.extrapolated);
}

TEST_CASE("map_engine: efficiency is T·ω over the fuel power") {
  const auto e = hand_engine();
  CHECK(e.efficiency(150.0, 20.0) == doctest::Approx(0.3));       // 20·150 / 10 000
  CHECK(e.efficiency(200.0, 30.0) == doctest::Approx(1.0 / 3.0)); // 30·200 / 18 000
  const auto& g = e.efficiency_grid();
  REQUIRE(g.rows() == 2);
  REQUIRE(g.cols() == 2);
  CHECK(g(0, 0) == doctest::Approx(0.25));  // 10·100 / 4000
  CHECK(g(0, 1) == doctest::Approx(0.25));  // 10·200 / 8000
  CHECK(g(1, 0) == doctest::Approx(0.30));  // 30·100 / 10 000
  CHECK(g(1, 1) == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("map_engine: nearest_cell reads the nearest grid point and breaks midpoint ties low") {
  const map_engine<nearest_cell> e(hand_map(), {90.0});
  CHECK(e.fuel(140.0, 15.0).fuel_W == doctest::Approx(4000.0));   // (T=10, ω=100): 0.10 g/s
  CHECK(e.fuel(160.0, 21.0).fuel_W == doctest::Approx(18000.0));  // (T=30, ω=200): 0.45 g/s
  CHECK(e.fuel(150.0, 20.0).fuel_W == doctest::Approx(4000.0));   // both midpoints → lower corner
}

TEST_CASE("map_engine: full-load and closed-throttle curves are interpolated and held at their ends") {
  const auto e = hand_engine();
  CHECK(e.max_torque(150.0) == doctest::Approx(55.0));   // (50 + 60)/2
  CHECK(e.max_torque(50.0) == doctest::Approx(50.0));    // held at the first point
  CHECK(e.max_torque(250.0) == doctest::Approx(60.0));   // held at the last point
  CHECK(e.closed_throttle_torque(150.0) == doctest::Approx(-15.0));  // (−10 − 20)/2
  CHECK(e.closed_throttle_torque(125.0) == doctest::Approx(-12.5));  // −10 + 0.25·(−10)
}

TEST_CASE("map_engine: accessors report idle, top speed, torque-axis maximum and fuel energy per litre") {
  const auto e = hand_engine();
  CHECK(e.idle_speed() == 90.0);
  CHECK(e.max_speed() == 200.0);
  CHECK(e.map_torque_max() == 30.0);
  CHECK(e.fuel_J_per_L() == doctest::Approx(3.0e7));  // 40 000 J/g · 750 g/L
}

TEST_CASE("map_engine: the thesis look-up reads the engine's own efficiency grid") {
  const auto e = hand_engine();
  // Speed axis 100, 200 rad/s = 954.9, 1909.9 rpm (first midpoint 1432.4 rpm);
  // torque midpoint 20 N·m. (100 rad/s, 10 N·m) → column 0, row 0 → 0.25.
  CHECK(e.thesis_efficiency(100.0, 10.0).efficiency == doctest::Approx(0.25));
  // T = 30 > 20 with no band to search in a 2-row map → 0.35 fallback when faithful,
  // row 1 (the last) when corrected: (200 rad/s, 30 N·m) → 1/3.
  CHECK(e.thesis_efficiency(200.0, 30.0).efficiency == doctest::Approx(0.35));
  CHECK(e.thesis_efficiency(200.0, 30.0).flag == hevsim::thesis_lookup_flag::high_torque);
  CHECK(e.thesis_efficiency(200.0, 30.0, false).efficiency == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("map_engine: scale_displacement scales the torque axis and fuel and keeps the efficiency") {
  const engine_map_data src = hand_map();
  const engine_map_data d = hevsim::scale_displacement(src, 3.0);  // k = 3.0/2.0 = 1.5
  CHECK(d.displacement_L == 3.0);
  CHECK(d.torque_Nm[0] == doctest::Approx(15.0));  // 10 · 1.5
  CHECK(d.torque_Nm[1] == doctest::Approx(45.0));  // 30 · 1.5
  CHECK(d.fuel_rate_g_per_s(1, 1) == doctest::Approx(0.675));  // 0.45 · 1.5
  CHECK(d.max_torque_Nm[1] == doctest::Approx(90.0));           // 60 · 1.5
  CHECK(d.closed_throttle_torque_Nm[0] == doctest::Approx(-15.0));  // −10 · 1.5
  CHECK(d.speed_rad_s[1] == 200.0);  // speeds unchanged
  CHECK(d.lhv_J_per_g == src.lhv_J_per_g);

  const map_engine<linear_interp> a(src, {90.0}), b(d, {90.0});
  // Source (150 rad/s, 20 N·m): 0.3; scaled point (150, 30): 30·150/(0.25·1.5·40 000) = 4500/15 000 = 0.3.
  CHECK(b.efficiency(150.0, 30.0) == doctest::Approx(a.efficiency(150.0, 20.0)));
  CHECK(b.efficiency(150.0, 30.0) == doctest::Approx(0.3));
  CHECK(b.fuel(150.0, 30.0).fuel_W == doctest::Approx(15000.0));  // 1.5 · 10 000 W
  CHECK(b.efficiency_grid()(1, 1) == doctest::Approx(a.efficiency_grid()(1, 1)));
}

TEST_CASE("map_engine: scale_displacement rejects a non-positive or non-finite displacement") {
  const engine_map_data src = hand_map();
  CHECK_THROWS_AS((void)hevsim::scale_displacement(src, 0.0), data_error);
  CHECK_THROWS_AS((void)hevsim::scale_displacement(src, -1.0), data_error);
  CHECK_THROWS_AS((void)hevsim::scale_displacement(src, std::numeric_limits<double>::quiet_NaN()), data_error);
  CHECK_THROWS_AS((void)hevsim::scale_displacement(src, std::numeric_limits<double>::infinity()), data_error);
}

TEST_CASE("map_engine: the constructor rejects a negative fuel rate") {
  engine_map_data d = hand_map();
  d.fuel_rate_g_per_s(0, 1) = -0.01;
  const std::string msg = data_error_message([&] { map_engine<>(d, {90.0}); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "hand"));
  CHECK(contains(msg, "fuel_rate_g_per_s"));
}

TEST_CASE("map_engine: the constructor rejects a non-positive LHV") {
  engine_map_data d = hand_map();
  d.lhv_J_per_g = 0.0;
  const std::string msg = data_error_message([&] { map_engine<>(d, {90.0}); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "lhv"));
  d.lhv_J_per_g = -42000.0;
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
}

TEST_CASE("map_engine: the constructor rejects an idle speed of zero") {
  const std::string msg = data_error_message([] { map_engine<>(hand_map(), {0.0}); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "idle"));
}

TEST_CASE("map_engine: the constructor rejects other unusable data") {
  engine_map_data d = hand_map();
  d.density_g_per_L = 0.0;
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.displacement_L = 0.0;
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.torque_Nm = vec({0.0, 30.0});  // the torque axis must start above 0
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.speed_rad_s = vec({200.0, 100.0});  // not increasing
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.max_torque_Nm = vec({50.0, 0.0});  // full load must be positive
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.closed_throttle_torque_Nm = vec({-10.0, 1.0});  // motoring torque must be <= 0
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
  d = hand_map();
  d.fuel_rate_g_per_s.resize(2, 3);  // shape does not match the axes
  d.fuel_rate_g_per_s.setConstant(0.1);
  CHECK_THROWS_AS(map_engine<>(d, {90.0}), data_error);
}

// ---------------------------------------------------------------------------
// The real Saturn 1.9 L map, checked against its JSON read independently.
// ---------------------------------------------------------------------------

TEST_CASE("map_engine: on the Saturn map the fuel power at every grid point is fuel_rate times the LHV") {
  std::ifstream f(saturn_path);
  REQUIRE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  const auto& tq = j.at("torque_Nm");
  const auto& sp = j.at("speed_rad_s");
  const auto& fr = j.at("fuel_rate_g_per_s");
  const double lhv = j.at("fuel_lhv_J_per_g").get<double>();
  CHECK(lhv == 42600.0);  // ADVISOR FC_SI95 gasoline LHV, 42.6 kJ/g

  const map_engine<linear_interp> e(hevsim::io::load_engine_map(saturn_path), {800.0 * hevsim::units::rpm});
  const std::size_t nt = tq.size(), ns = sp.size();
  REQUIRE(nt >= 2);
  REQUIRE(ns >= 2);
  for (std::size_t i = 0; i < nt; ++i)
    for (std::size_t jj = 0; jj < ns; ++jj) {
      CAPTURE(i);
      CAPTURE(jj);
      const double T = tq[i].get<double>(), w = sp[jj].get<double>();
      const double fuel_W = fr[i][jj].get<double>() * lhv;
      const auto got = e.fuel(w, T);
      if (i + 1 < nt && jj + 1 < ns)
        CHECK(got.fuel_W == fuel_W);  // interior grid point: interpolation fraction 0 → exact
      else
        CHECK(got.fuel_W == doctest::Approx(fuel_W).epsilon(1e-13));  // last row/column: fraction 1
      CHECK_FALSE(got.outside_map);
      CHECK_FALSE(got.extrapolated);
      const double eta = fuel_W > 0.0 ? T * w / fuel_W : 0.0;  // η = T·ω/(ṁ·LHV)
      CHECK(e.efficiency(w, T) == doctest::Approx(eta).epsilon(1e-12));
      CHECK(e.efficiency_grid()(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(jj)) ==
            doctest::Approx(eta).epsilon(1e-12));
    }
}

TEST_CASE("map_engine: the Saturn map gives plausible spark-ignition efficiencies") {
  const map_engine<linear_interp> e(hevsim::io::load_engine_map(saturn_path), {800.0 * hevsim::units::rpm});
  // A physical sanity bound: no grid point of a 1990s SI engine beats 40 %,
  // and every point with fuel is positive.
  CHECK(e.efficiency_grid().maxCoeff() < 0.40);
  CHECK(e.efficiency_grid().minCoeff() >= 0.0);
  CHECK(e.map_torque_max() == doctest::Approx(171.6));  // last torque-axis value in the file
}

TEST_CASE("map_engine: peak_brake_efficiency is the best grid point at or below full load") {
  // Grid efficiencies 0.25, 0.25, 0.30 and 1/3 (the test above); all four lie within full load.
  CHECK(hevsim::peak_brake_efficiency(hand_engine()) == doctest::Approx(1.0 / 3.0));
  // Full load 20 N·m at 200 rad/s leaves (30 N·m, 200 rad/s) out: the best is 0.30 at 100 rad/s.
  engine_map_data d = hand_map();
  d.max_torque_Nm = vec({50.0, 20.0});
  CHECK(hevsim::peak_brake_efficiency(map_engine<linear_interp>(d, {90.0})) == doctest::Approx(0.30));
}

TEST_CASE("map_engine: scale_bmep scales the indicated torque and the fuel, the friction stays") {
  // Hand map at 100 rad/s: T_f = 10 N·m (closed-throttle −10); fuel 0.10 g/s at
  // 10 N·m and 0.25 at 30, 0.0075 g/s per N·m between (and extended below).
  const engine_map_data d = hevsim::scale_bmep(hand_engine(), 2.0);
  CHECK(d.torque_Nm[0] == doctest::Approx(20.0));
  CHECK(d.torque_Nm[1] == doctest::Approx(60.0));
  // 20 N·m is (20 + 10)/2 − 10 = 5 N·m of the source: 2 × (0.10 − 5 × 0.0075) = 0.125 g/s.
  CHECK(d.fuel_rate_g_per_s(0, 0) == doctest::Approx(0.125));
  // 60 N·m is (60 + 10)/2 − 10 = 25 N·m: 2 × (0.10 + 15 × 0.0075) = 0.425 g/s.
  CHECK(d.fuel_rate_g_per_s(1, 0) == doctest::Approx(0.425));
  // Full load 2 (T_max + T_f) − T_f: 2 × 60 − 10 = 110 at 100 rad/s, 2 × 80 − 20 = 140 at 200 rad/s.
  CHECK(d.max_torque_Nm[0] == doctest::Approx(110.0));
  CHECK(d.max_torque_Nm[1] == doctest::Approx(140.0));
  CHECK(d.closed_throttle_torque_Nm[0] == -10.0);
  CHECK(d.speed_rad_s[1] == 200.0);
  CHECK_THROWS_AS((void)hevsim::scale_bmep(hand_engine(), 0.0), data_error);
}
