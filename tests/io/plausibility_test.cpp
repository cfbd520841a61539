// Unit tests for vehicle/plausibility.hpp: implausible values warn, impossible
// ones throw, and nothing in data/ does either.
#include <doctest/doctest.h>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/vehicle/plausibility.hpp>
#include <hevsim/io/text_csv.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/test_car.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

using hevsim::io::check_cycle;
using hevsim::io::check_vehicle_spec;
using hevsim::io::input_warning;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {

namespace fs = std::filesystem;
const fs::path data = HEVSIM_DATA_DIR;

std::string all_text(const std::vector<input_warning>& ws) {
  std::string s;
  for (const auto& w : ws) s += w.where + ": " + w.message + "\n";
  return s;
}

hevsim::drive_cycle scaled_udds(double factor) {
  hevsim::drive_cycle c = hevsim::io::load_cycle((data / "cycles" / "udds.csv").string());
  for (double& v : c.speed_mps) v *= factor;
  return c;
}

hevsim::vehicle::vehicle_spec corolla() {
  return hevsim::io::load_vehicle((data / "vehicles" / "2016_toyota_corolla_4cyl_2wd.json").string());
}

}  // namespace

TEST_CASE("check_cycle: the UDDS in km/h given as m/s warns, naming km/h and the column") {
  const auto ws = check_cycle(scaled_udds(3.6), "udds_kmh.csv");
  REQUIRE_FALSE(ws.empty());
  const std::string text = all_text(ws);
  CHECK(contains(ws.front().where, "udds_kmh.csv"));
  CHECK(contains(ws.front().where, "speed_mps"));
  CHECK(contains(text, "km/h"));
  CHECK(contains(text, "above 70 m/s"));
}

TEST_CASE("check_cycle: the UDDS times 10 is beyond any road vehicle: data_error naming the cycle, bound and mistake") {
  const std::string msg = data_error_message([] { (void)check_cycle(scaled_udds(10.0), "udds_x10.csv"); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "udds_x10.csv"));
  CHECK(contains(msg, "speed_mps"));
  CHECK(contains(msg, "above 150 m/s"));
  CHECK(contains(msg, "km/h or mph"));
}

TEST_CASE("check_cycle: an acceleration no tyre gives warns, then throws") {
  hevsim::drive_cycle c;
  c.name = "jump";
  c.dt_s = 1.0;
  c.speed_mps = {0.0, 8.0, 8.0, 0.0};
  const std::string text = all_text(check_cycle(c, "jump.csv"));
  CHECK(contains(text, "|acceleration|"));
  CHECK(contains(text, "8 m/s² is above 6 m/s²"));
  c.speed_mps = {0.0, 20.0, 20.0, 0.0};
  const std::string msg = data_error_message([&] { (void)check_cycle(c, "jump.csv"); });
  CHECK(contains(msg, "above 15 m/s²"));
}

TEST_CASE("check_cycle: a grade in per cent warns, then throws") {
  hevsim::drive_cycle c;
  c.name = "hill";
  c.speed_mps = {0.0, 1.0, 0.0};
  c.grade = {0.0, 0.5, 0.0};
  CHECK(contains(all_text(check_cycle(c, "hill.csv")), "per cent"));
  c.grade = {0.0, 6.0, 0.0};
  CHECK(contains(data_error_message([&] { (void)check_cycle(c, "hill.csv"); }), "column grade"));
}

TEST_CASE("check_vehicle_spec: an engine of 100 000 kW warns: W in a kW field") {
  auto s = corolla();
  s.engine->rated_power_kW = 100000.0;
  const auto ws = check_vehicle_spec(s, "big.json");
  REQUIRE(ws.size() == 1);
  CHECK(ws.front().where == "big.json: field 'engine.rated_power_kW'");
  CHECK(contains(ws.front().message, "100000 kW is above 1500 kW"));
  CHECK(contains(ws.front().message, "W in a kW field"));
  s.engine->rated_power_kW = 98000000.0;  // 98 kW in mW: no vehicle
  const std::string msg = data_error_message([&] { (void)check_vehicle_spec(s, "big.json"); });
  CHECK(contains(msg, "big.json: field 'engine.rated_power_kW' is 98000000 kW, above 200000 kW"));
}

TEST_CASE("check_vehicle_spec: mass, wheel, road load and battery bounds") {
  auto s = corolla();
  s.test_mass_kg = 1.5;  // tonnes
  s.wheel_radius_m = 1.2;
  s.road_load.cd_crr->frontal_area_m2 = 24.0;  // ft²
  s.road_load.cd_crr->rolling_coefficient = 0.9;  // per cent
  const std::string text = all_text(check_vehicle_spec(s, "car.json"));
  CHECK(contains(text, "car.json: field 'test_mass_kg': 1.5 kg is below 50 kg"));
  CHECK(contains(text, "tonnes"));
  CHECK(contains(text, "field 'wheel_radius_m'"));
  CHECK(contains(text, "ft²"));
  CHECK(contains(text, "field 'road_load.rolling_coefficient'"));
  s = corolla();
  s.wheel_radius_m = 310.0;  // mm
  CHECK(contains(data_error_message([&] { (void)check_vehicle_spec(s, "car.json"); }), "mm"));

  // EPA coefficients: C a hundred times a car's warns; metric-sized values too.
  auto abc = hevsim::io::load_vehicle((data / "vehicles" / "examples" / "compact_sedan_abc.json").string());
  abc.road_load.abc->c_lbf_per_mph2 = 1.8;
  const std::string t2 = all_text(check_vehicle_spec(abc, "abc.json"));
  CHECK(contains(t2, "field 'road_load.C_lbf_per_mph2': 1.8 lbf/mph² is above 0.3 lbf/mph²"));
  abc.road_load.abc->c_lbf_per_mph2 = 18.0;
  CHECK(contains(data_error_message([&] { (void)check_vehicle_spec(abc, "abc.json"); }), "C_lbf_per_mph2"));

  auto ev = hevsim::io::load_vehicle((data / "vehicles" / "2017_chevrolet_bolt.json").string());
  ev.battery->energy_kWh = 60000.0;  // Wh
  CHECK(contains(data_error_message([&] { (void)check_vehicle_spec(ev, "ev.json"); }), "Wh in a kWh field"));
}

TEST_CASE("check_vehicle_spec: specific power names a slipped decimal or a displacement in cubic inches") {
  auto s = corolla();
  s.engine->rated_power_kW = 98.0;
  s.engine->displacement_L = 1.8;  // 54 kW/L: a car's
  CHECK(all_text(check_vehicle_spec(s, "car.json")) == "");
  s.engine->displacement_L = 0.18;  // 98 / 0.18 = 544 kW/L
  std::string text = all_text(check_vehicle_spec(s, "car.json"));
  CHECK(contains(text, "car.json: fields 'engine.rated_power_kW' and 'engine.displacement_L': 544 kW/L is above "
                       "400 kW/L"));
  CHECK(contains(text, "slipped decimal"));
  s.engine->displacement_L = 110.0;  // 1.8 L in cubic inches: 98 / 110 = 0.891 kW/L
  text = all_text(check_vehicle_spec(s, "car.json"));
  CHECK(contains(text, "0.891 kW/L is below 10 kW/L"));
  CHECK(contains(text, "field 'engine.displacement_L': 110 L is above 30 L"));
}

TEST_CASE("check_vehicle_spec: gear order, ratio ranges and the engine speed in top gear") {
  auto s = corolla();
  s.gearbox.kind = hevsim::vehicle::gearbox_kind::automatic;
  s.gearbox.ratios = {3.5, 2.0, 1.4, 1.0, 0.75};
  s.final_drive.ratio = 3.9;
  s.wheel_radius_m = 0.31;
  // By hand: 0.75 × 3.9 × (27.78 m/s / 0.31 m) = 262.1 rad/s = 2 503 rpm at 100 km/h.
  CHECK(all_text(check_vehicle_spec(s, "car.json")) == "");

  s.gearbox.ratios = {0.75, 1.0, 1.4, 2.0, 3.5};  // listed top gear first
  std::string text = all_text(check_vehicle_spec(s, "car.json"));
  CHECK(contains(text, "car.json: field 'gearbox.ratios[1]': 1 is not below gear 0's 0.75"));
  CHECK(contains(text, "top gear down"));
  // ... and top gear is now 3.5: 3.5 / 0.75 × 2 503 = 11 680 rpm at 100 km/h.
  CHECK(contains(text, "11700 rpm is above 10000 rpm"));

  s.gearbox.ratios = {45.0, 2.0, 1.4, 1.0, 0.75};  // an overall first-gear ratio
  CHECK(contains(all_text(check_vehicle_spec(s, "car.json")), "field 'gearbox.ratios[0]': 45 is above 20"));

  s.gearbox.ratios = {3.5, 2.0, 1.4, 1.0, 0.75};
  s.final_drive.ratio = 1.0 / 3.9;  // output/input: 2 503 / 3.9² = 165 rpm
  text = all_text(check_vehicle_spec(s, "car.json"));
  CHECK(contains(text, "field 'final_drive.ratio'"));
  CHECK(contains(text, "165 rpm is below 700 rpm"));
  CHECK(contains(text, "ratio inverted"));
}

TEST_CASE("check_vehicle_spec: a pack's power over its energy, and A over the weight") {
  auto ev = hevsim::io::load_vehicle((data / "vehicles" / "2017_chevrolet_bolt.json").string());
  REQUIRE(ev.battery->max_power_kW);
  ev.battery->max_power_kW = 160000.0;  // W: 160000 / 60 kWh
  std::string text = all_text(check_vehicle_spec(ev, "ev.json"));
  CHECK(contains(text, "fields 'battery.max_power_kW' and 'battery.energy_kWh'"));
  CHECK(contains(text, "C is above 150 C"));
  ev.battery->max_power_kW = 10.0;  // 10 kW from 60 kWh: 0.167 C
  ev.battery->energy_kWh = 60.0;
  CHECK(contains(all_text(check_vehicle_spec(ev, "ev.json")), "0.167 C is below 0.25 C"));

  auto abc = hevsim::io::load_vehicle((data / "vehicles" / "examples" / "compact_sedan_abc.json").string());
  abc.road_load.abc->a_lbf = 133.4;  // 30 lbf in N; 1475 kg = 3 252 lb: 133.4 / 3 252 = 0.041
  text = all_text(check_vehicle_spec(abc, "abc.json"));
  CHECK(contains(text, "abc.json: fields 'road_load.A_lbf' and 'test_mass_kg' (A over the weight in lbf): 0.041 is "
                       "above 0.03"));
  CHECK(contains(text, "A in N"));
}

TEST_CASE("plausibility: none of the 607 cars of the EPA 2022 test list warns") {
  std::ifstream in(data / "vehicles" / "epa_test_car_list_2022.csv");
  const auto rows = hevsim::vehicle::read_test_cars(hevsim::io::read_text_csv(in, "epa_test_car_list_2022.csv"));
  int checked = 0;
  for (const auto& r : rows) {
    if (!r.car) continue;
    const auto s = hevsim::vehicle::spec_of(*r.car);
    CAPTURE(s.file);
    CHECK(all_text(check_vehicle_spec(s, s.file)) == "");
    ++checked;
  }
  CHECK(checked >= 600);
}

TEST_CASE("plausibility: no vehicle file in data/vehicles and no cycle in data/cycles warns") {
  int vehicles = 0, cycles = 0;
  for (const auto& e : fs::recursive_directory_iterator(data / "vehicles")) {
    if (e.path().extension() != ".json") continue;
    const std::string f = e.path().string();
    CAPTURE(f);
    const auto s = hevsim::io::load_vehicle(f);
    CHECK(all_text(check_vehicle_spec(s, f)) == "");
    ++vehicles;
  }
  for (const auto& e : fs::directory_iterator(data / "cycles")) {
    if (e.path().extension() != ".csv") continue;
    const std::string f = e.path().string();
    const auto header = [&] {
      std::ifstream in(f);
      std::string h;
      std::getline(in, h);
      return h;
    }();
    if (!contains(header, "speed_mps")) continue;  // a key-on file (ftp75_key_on.csv)
    CAPTURE(f);
    CHECK(all_text(check_cycle(hevsim::io::load_cycle(f), f)) == "");
    ++cycles;
  }
  CHECK(vehicles >= 60);
  CHECK(cycles >= 20);
}
