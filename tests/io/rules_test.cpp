// Rules of io/ that turn numbers into other numbers (issue 28), each checked
// against a value worked by hand on a small hand-made input: the figures of a
// run (cycle_figures_of: a battery EV's energy at the wall, a fuel car's mpg),
// the plausibility check's acceleration on a cycle whose step is not 1 s,
// and the CVT loader's reversal of a ratio axis given high to low.
#include <doctest/doctest.h>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/vehicle/plausibility.hpp>
#include <hevsim/vehicle/run_verdict.hpp>
#include <hevsim/vehicle/spec.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

using namespace hevsim;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {

std::string all_text(const std::vector<io::input_warning>& ws) {
  std::string s;
  for (const auto& w : ws) s += w.where + ": " + w.message + "\n";
  return s;
}

drive_cycle half_second_cycle(std::vector<double> speeds) {
  drive_cycle c;
  c.name = "half";
  c.dt_s = 0.5;
  c.speed_mps = std::move(speeds);
  return c;
}

}  // namespace

TEST_CASE("run figures: a battery EV's kWh per mile at the wall is the battery energy over the charger efficiency") {
  // By hand: 10 mi (16 093.44 m) on 2.7 kWh drawn from the pack (2.7 × 3.6e6 J);
  // at the wall through a 90 % charger that is 2.7 / 0.9 = 3 kWh, 0.3 kWh/mi, and
  // EPA's 33.705 kWh per gallon equivalent gives 33.705 / 0.3 = 112.35 MPGe.
  run_result r;
  r.distance_m = 10.0 * units::mile;
  r.ledger.stored.battery = -2.7 * 3.6e6;
  r.initial_soc = 0.9;
  r.final_soc = 0.6;
  const io::cycle_figures f = io::cycle_figures_of(r, vehicle::architecture::battery_electric, 0.9);
  CHECK(f.distance_km == doctest::Approx(16.09344));
  REQUIRE(f.kWh_per_mi);
  CHECK(*f.kWh_per_mi == doctest::Approx(0.3));
  CHECK(f.mpge == doctest::Approx(112.35));
  CHECK_FALSE(f.mpg);  // no fuel gallons for a battery EV
  REQUIRE(f.delta_soc);
  CHECK(*f.delta_soc == doctest::Approx(-0.3));  // 0.6 − 0.9
}

TEST_CASE("run figures: a fuel car's mpg is miles over US gallons, and only a hybrid has a delta SoC") {
  // By hand: 10 mi on half a US gallon (1.892705892 L) is 20 mpg; 30.33 MJ of fuel is
  // 30.33 / 121.32 = 0.25 gallons equivalent (33.7 kWh = 121.32 MJ), so 40 MPGe;
  // 1.892705892 L over 16.09344 km is 11.7607 L/100 km.
  run_result r;
  r.distance_m = 10.0 * units::mile;
  r.fuel_L = 3.785411784 / 2.0;
  r.fuel_J = 30.33e6;
  r.initial_soc = 0.6;
  r.final_soc = 0.62;
  const io::cycle_figures car = io::cycle_figures_of(r, vehicle::architecture::conventional, 1.0);
  REQUIRE(car.mpg);
  CHECK(*car.mpg == doctest::Approx(20.0));
  CHECK(car.mpge == doctest::Approx(40.0));
  CHECK(car.L_per_100km == doctest::Approx(1.892705892 / 16.09344 * 100.0));
  CHECK(car.fuel_MJ == doctest::Approx(30.33));
  CHECK_FALSE(car.kWh_per_mi);
  CHECK_FALSE(car.delta_soc);
  const io::cycle_figures hybrid = io::cycle_figures_of(r, vehicle::architecture::parallel_hybrid, 1.0);
  REQUIRE(hybrid.delta_soc);
  CHECK(*hybrid.delta_soc == doctest::Approx(0.02));
}

TEST_CASE("plausibility: the acceleration between samples is per second on a half-second cycle") {
  // By hand: 0 → 4 m/s in 0.5 s is 8 m/s², above the 6 m/s² warning bound; 0 → 2 m/s
  // in 0.5 s is 4 m/s², below it; 0 → 8 m/s in 0.5 s is 16 m/s², above the 15 m/s² error bound.
  const std::string text = all_text(io::check_cycle(half_second_cycle({0.0, 4.0, 4.0, 0.0}), "half.csv"));
  CHECK(contains(text, "|acceleration| between samples 0 and 1"));
  CHECK(contains(text, "8 m/s² is above 6 m/s²"));
  CHECK(io::check_cycle(half_second_cycle({0.0, 2.0, 2.0, 0.0}), "half.csv").empty());
  const std::string msg =
      data_error_message([] { (void)io::check_cycle(half_second_cycle({0.0, 8.0, 8.0, 0.0}), "half.csv"); });
  CHECK(contains(msg, "16 m/s², above 15 m/s²"));
}

TEST_CASE("load_cvt_map: a ratio axis given high to low is reversed together with its efficiency tables") {
  // Two ratio tables as the ADVISOR file lists them, ratio 2.0 first (every efficiency
  // 0.8x) then 0.5 (0.9x). Reversed, ratio[0] = 0.5 must hold the 0.9x table and
  // ratio[1] = 2.0 the 0.8x one, flat index (r·n_torque + i)·n_speed + w.
  std::istringstream in(R"({"kind": "cvt_efficiency_map", "id": "two_ratios",
    "pulley_ratio": [2.0, 0.5],
    "input_torque_Nm": [0, 100],
    "input_speed_rad_s": [0, 300, 600],
    "efficiency_by_ratio": [
      [[0.80, 0.81, 0.82], [0.83, 0.84, 0.85]],
      [[0.90, 0.91, 0.92], [0.93, 0.94, 0.95]]]})");
  const cvt_map_data d = io::load_cvt_map(in, "two_ratios.json");
  REQUIRE(d.ratio.size() == 2);
  CHECK(d.ratio[0] == 0.5);
  CHECK(d.ratio[1] == 2.0);
  REQUIRE(d.efficiency.size() == 12);
  CHECK(d.efficiency[0] == 0.90);                // ratio 0.5, torque 0, speed 0
  CHECK(d.efficiency[(0 * 2 + 1) * 3 + 2] == 0.95);  // ratio 0.5, torque 100, speed 600
  CHECK(d.efficiency[(1 * 2 + 0) * 3 + 1] == 0.81);  // ratio 2.0, torque 0, speed 300
  CHECK(d.efficiency[(1 * 2 + 1) * 3 + 0] == 0.83);  // ratio 2.0, torque 100, speed 0
}
