// Unit tests for vehicle/vehicle_json.hpp: a good file read field by field, and
// the bad-input corpus tests/data/bad/vehicle/<case>.json, each of which
// must fail with a data_error containing every line of <case>.expected.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace fs = std::filesystem;
using namespace hevsim;

namespace {
const std::string data_dir = std::string(HEVSIM_TEST_DATA_DIR) + "/../../data";
}

TEST_CASE("vehicle_json: the A/B/C example is read field by field") {
  const auto s = io::load_vehicle(data_dir + "/vehicles/examples/compact_sedan_abc.json");
  CHECK(s.id == "compact_sedan_abc");
  CHECK(s.arch == vehicle::architecture::conventional);
  CHECK(s.test_mass_kg == 1475.0);
  CHECK(s.wheel_radius_m == 0.31);
  REQUIRE(s.accessory_kW);
  CHECK(*s.accessory_kW == 0.5);
  REQUIRE(s.road_load.abc);
  CHECK_FALSE(s.road_load.cd_crr);
  CHECK(s.road_load.abc->a_lbf == 30.0);
  CHECK(s.road_load.abc->b_lbf_per_mph == 0.20);
  CHECK(s.road_load.abc->c_lbf_per_mph2 == 0.018);
  REQUIRE(s.engine);
  CHECK(s.engine->kind == vehicle::engine_kind::spark_ignition);
  CHECK(s.engine->rated_power_kW == 100.0);
  CHECK_FALSE(s.engine->displacement_L);
  CHECK(s.gearbox_given);
  CHECK(s.gearbox.kind == vehicle::gearbox_kind::automatic);
  CHECK(s.gearbox.ratios.empty());
  CHECK_FALSE(s.motor);
  CHECK_FALSE(s.battery);
}

TEST_CASE("vehicle_json: a battery EV with every optional battery field") {
  const nlohmann::json j = nlohmann::json::parse(R"({
    "id": "ev", "architecture": "battery_electric", "test_mass_kg": 1700, "wheel_radius_m": 0.33,
    "road_load": {"drag_coefficient": 0.25, "frontal_area_m2": 2.3, "rolling_coefficient": 0.008},
    "motor": {"rated_power_kW": 150, "max_speed_rpm": 12000},
    "battery": {"energy_kWh": 60, "nominal_voltage_V": 360, "max_power_kW": 160, "soc_min": 0.05,
                "soc_max": 0.95, "charger_efficiency": 0.88},
    "gearbox": {"type": "single_speed", "ratios": [9.0]}, "notes": ["hand-written"]})");
  const auto s = io::parse_vehicle(j, "ev.json");
  CHECK(s.name == "ev");  // defaults to the id
  REQUIRE(s.motor);
  CHECK(*s.motor->max_speed_rpm == 12000.0);
  REQUIRE(s.battery);
  CHECK(s.battery->energy_kWh == 60.0);
  CHECK(*s.battery->charger_efficiency == 0.88);
  CHECK(s.gearbox.ratios == std::vector<double>{9.0});
  CHECK(s.notes == std::vector<std::string>{"hand-written"});
}

TEST_CASE("vehicle_json: a power split needs no gearbox") {
  const auto s = io::parse_vehicle(nlohmann::json::parse(R"({
    "id": "ps", "architecture": "power_split", "test_mass_kg": 1500, "wheel_radius_m": 0.3,
    "road_load": {"drag_coefficient": 0.3, "frontal_area_m2": 2.2, "rolling_coefficient": 0.009},
    "engine": {"type": "atkinson", "rated_power_kW": 72}, "motor": {"rated_power_kW": 60},
    "battery": {"energy_kWh": 1.3}, "final_drive": {"efficiency": 0.95}})"),
                                   "ps.json");
  CHECK(s.arch == vehicle::architecture::power_split);
  CHECK_FALSE(s.gearbox_given);
  REQUIRE(s.final_drive.efficiency);
  CHECK(*s.final_drive.efficiency == 0.95);
}

TEST_CASE("vehicle_json: every converted FASTSim vehicle file loads") {
  int n = 0;
  for (const auto& e : fs::directory_iterator(data_dir + "/vehicles")) {
    if (e.path().extension() != ".json") continue;
    CHECK_NOTHROW((void)io::load_vehicle(e.path().string()));
    ++n;
  }
  CHECK(n >= 50);
}

TEST_CASE("vehicle_json: bad vehicle files fail naming the file field and value") {
  const fs::path dir = fs::path(HEVSIM_TEST_DATA_DIR) / "bad" / "vehicle";
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  REQUIRE(cases.size() >= 6);
  for (const auto& c : cases) {
    fs::path expected = c;
    expected.replace_extension(".expected");
    REQUIRE_MESSAGE(fs::exists(expected), "no " << expected.string());
    std::vector<std::string> lines;
    std::ifstream in(expected);
    for (std::string l; std::getline(in, l);) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      if (!l.empty()) lines.push_back(l);
    }
    REQUIRE_MESSAGE(!lines.empty(), expected.string() << " is empty");
    const std::string message = hevsim_test::data_error_message([&] { (void)io::load_vehicle(c.string()); });
    INFO("case ", c.filename().string(), ": ", message);
    CHECK_MESSAGE(!message.empty(), c.filename().string() << " did not fail");
    for (const auto& l : lines) CHECK_MESSAGE(message.find(l) != std::string::npos, "missing: " << l);
  }
}
