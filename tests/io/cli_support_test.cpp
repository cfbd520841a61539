// Unit tests for vehicle/cli_support.hpp: --set grids, the dotted-path setter,
// cycle and vehicle names, the limits verdict and the CSV fields.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/vehicle/cli_support.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "support/test_support.hpp"

using hevsim::io::grid_axis;
using hevsim::io::grid_point;
using hevsim::io::grid_size;
using hevsim::io::parse_grid_values;
using hevsim::io::parse_set;
using hevsim::io::set_json_field;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {
std::vector<double> numbers(const std::vector<nlohmann::json>& v) {
  std::vector<double> out;
  for (const auto& x : v) out.push_back(x.get<double>());
  return out;
}
nlohmann::json car() {
  return nlohmann::json::parse(R"({"id": "car", "test_mass_kg": 1500, "road_load": {"A_lbf": 30.0, "C_lbf_per_mph2": 0.02},
    "gearbox": {"type": "automatic", "ratios": [4.1, 2.4, 1.5]}, "notes": ["a"]})");
}
}  // namespace

TEST_CASE("cli_support: a range FROM:TO:COUNT gives COUNT values with both ends") {
  const auto v = numbers(parse_grid_values("--set m", "1200:1800:13"));
  REQUIRE(v.size() == 13);
  CHECK(v.front() == 1200.0);
  CHECK(v.back() == 1800.0);
  for (std::size_t k = 0; k < v.size(); ++k) CHECK(v[k] == doctest::Approx(1200.0 + 50.0 * static_cast<double>(k)));
  // Descending ranges and fractional steps: 0.3, 0.2, 0.1 (the last one exactly the end).
  const auto d = numbers(parse_grid_values("--set cd", "0.3:0.1:3"));
  REQUIRE(d.size() == 3);
  CHECK(d[0] == 0.3);
  CHECK(d[1] == doctest::Approx(0.2));
  CHECK(d[2] == 0.1);
  CHECK(numbers(parse_grid_values("--set m", "5:5:1")) == std::vector<double>{5.0});
}

TEST_CASE("cli_support: a value or a comma list, numbers, booleans and strings") {
  CHECK(numbers(parse_grid_values("--set m", "1500")) == std::vector<double>{1500.0});
  CHECK(numbers(parse_grid_values("--set m", "1,2.5,-3e2")) == std::vector<double>{1.0, 2.5, -300.0});
  const auto s = parse_grid_values("--set gearbox.type", "manual,automatic");
  REQUIRE(s.size() == 2);
  CHECK(s[0] == "manual");
  CHECK(s[1] == "automatic");
  CHECK(parse_grid_values("--set flag", "true")[0] == true);
}

TEST_CASE("cli_support: bad grid strings are data_errors naming the option and the text") {
  auto msg = [](const std::string& text) { return data_error_message([&] { (void)parse_grid_values("--set m", text); }); };
  CHECK(msg("") == "--set m: no value after '='");
  CHECK(msg("1200:1800") == "--set m: range '1200:1800' must be FROM:TO:COUNT");
  CHECK(msg("1:2:3:4") == "--set m: range '1:2:3:4' must be FROM:TO:COUNT");
  CHECK(msg("a:1800:13") == "--set m: range 'a:1800:13': FROM 'a' is not a finite number");
  CHECK(msg("1200:inf:13") == "--set m: range '1200:inf:13': TO 'inf' is not a finite number");
  CHECK(msg("1200:1800:0") == "--set m: range '1200:1800:0': COUNT '0' must be an integer from 1 to 100000");
  CHECK(msg("1200:1800:2.5") == "--set m: range '1200:1800:2.5': COUNT '2.5' must be an integer from 1 to 100000");
  CHECK(msg("1200:1800:100001") ==
        "--set m: range '1200:1800:100001': COUNT '100001' must be an integer from 1 to 100000");
  CHECK(msg("1200:1800:1") == "--set m: range '1200:1800:1': COUNT 1 needs FROM = TO (which end was meant?)");
  CHECK(msg("1,,2") == "--set m: empty item in '1,,2'");
  CHECK(msg("1,") == "--set m: empty item in '1,'");
  CHECK(data_error_message([] { (void)parse_set("test_mass_kg"); }) ==
        "--set 'test_mass_kg': must be FIELD=VALUES (e.g. test_mass_kg=1200:1800:13)");
  CHECK(data_error_message([] { (void)parse_set("=5"); }) ==
        "--set '=5': must be FIELD=VALUES (e.g. test_mass_kg=1200:1800:13)");
}

TEST_CASE("cli_support: a --set that is not UTF-8 is a data_error naming the byte (found by fuzz_cli)") {
  // The fuzzer's input: a value ending in 0xF9 bytes reached nlohmann::json's
  // dump, whose type_error escaped as an unexpected error (exit 3).
  const std::string msg = data_error_message([] { (void)parse_set("engine.rated_power_kW=100000\xF9\xF9"); });
  CHECK(contains(msg, "--set 'engine.rated_power_kW=100000...': not valid UTF-8 at byte 28 (0xF9)"));
  // RFC 3629 by hand: an overlong '/', a surrogate, a code point above
  // U+10FFFF and a sequence cut short are refused ...
  CHECK(contains(data_error_message([] { (void)parse_set("name=\xC0\xAF"); }), "at byte 5 (0xC0)"));
  const std::string surrogate = data_error_message([] { (void)parse_set("name=\xED\xA0\x80"); });
  CHECK(contains(surrogate, "--set 'name=...': not valid UTF-8 at byte 6 (0xA0)"));  // the prefix stops before 0xED
  CHECK(contains(data_error_message([] { (void)parse_set("name=\xF4\x90\x80\x80"); }), "at byte 6 (0x90)"));
  CHECK(contains(data_error_message([] { (void)parse_set("name=ok\xE2\x82"); }), "--set 'name=ok...': not valid UTF-8 at byte 9 (end)"));
  // ... and two-, three- and four-byte characters are read as they are.
  CHECK(parse_set("name=R\xC3\xA9sum\xC3\xA9,\xE2\x82\xAC,\xF0\x9F\x9A\x97").values ==
        std::vector<nlohmann::json>{"R\xC3\xA9sum\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x9A\x97"});
}

TEST_CASE("cli_support: the full factorial walks the first axis slowest") {
  const std::vector<grid_axis> axes{parse_set("a=1,2"), parse_set("b=10:30:3")};
  REQUIRE(grid_size(axes) == 6);
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto p = grid_point(axes, i);
    points.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  CHECK(points == std::vector<std::pair<double, double>>{{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}});
  CHECK(grid_size({}) == 1);
  const std::vector<grid_axis> huge{parse_set("a=1:2:1000"), parse_set("b=1:2:1000"), parse_set("c=1,2")};
  CHECK(data_error_message([&] { (void)grid_size(huge); }) ==
        "--set: the grid has more than 1000000 points (1000 x 1000 x 2 values so far)");
  CHECK(grid_point({}, 0).empty());
}

TEST_CASE("cli_support: set_json_field sets existing numbers, strings and array elements") {
  nlohmann::json j = car();
  set_json_field(j, "test_mass_kg", 1234.5, "car.json");
  set_json_field(j, "road_load.C_lbf_per_mph2", 0.03, "car.json");
  set_json_field(j, "gearbox.ratios[1]", 2.2, "car.json");
  set_json_field(j, "gearbox.type", "manual", "car.json");
  set_json_field(j, "notes[0]", "b", "car.json");
  CHECK(j["test_mass_kg"] == 1234.5);
  CHECK(j["road_load"]["C_lbf_per_mph2"] == 0.03);
  CHECK(j["gearbox"]["ratios"] == nlohmann::json::array({4.1, 2.2, 1.5}));
  CHECK(j["gearbox"]["type"] == "manual");
  CHECK(j["notes"][0] == "b");
  CHECK(j["road_load"]["A_lbf"] == 30.0);  // nothing else touched
}

TEST_CASE("cli_support: set_json_field refuses paths the file does not have, and other kinds") {
  auto msg = [](const std::string& path, const nlohmann::json& v) {
    nlohmann::json j = car();
    return data_error_message([&] { set_json_field(j, path, v, "car.json"); });
  };
  CHECK(msg("mass_kg", 1.0) ==
        "car.json: --set mass_kg: no field 'mass_kg' in the file's top level (fields there: gearbox, id, notes, "
        "road_load, test_mass_kg)");
  CHECK(msg("road_load.B_lbf_per_mph", 1.0) ==
        "car.json: --set road_load.B_lbf_per_mph: no field 'B_lbf_per_mph' in 'road_load' (fields there: A_lbf, "
        "C_lbf_per_mph2)");
  CHECK(msg("gearbox.ratios[3]", 1.0) == "car.json: --set gearbox.ratios[3]: no element [3]: 'gearbox.ratios' has 3");
  CHECK(msg("test_mass_kg.x", 1.0) == "car.json: --set test_mass_kg.x: 'test_mass_kg' is not an object");
  CHECK(msg("road_load[0]", 1.0) == "car.json: --set road_load[0]: 'road_load' is not an array");
  CHECK(msg("road_load", 1.0) ==
        "car.json: --set road_load: is an object in the file; --set sets numbers, strings or booleans");
  CHECK(msg("test_mass_kg", "heavy") ==
        "car.json: --set test_mass_kg: value \"heavy\" is a string, the file has a number there (1500)");
  CHECK(msg("gearbox.type", 5.0) ==
        "car.json: --set gearbox.type: value 5.0 is a number, the file has a string there (\"automatic\")");
  CHECK(contains(msg("road_load.", 1.0), "ends with '.'"));
  CHECK(contains(msg("road_load..A_lbf", 1.0), "empty field name at character 11"));
  CHECK(contains(msg("gearbox.ratios[x]", 1.0), "index 'x' is not a non-negative integer"));
  CHECK(contains(msg("gearbox.ratios[1", 1.0), "'[' without ']'"));
  CHECK(contains(msg("", 1.0), "empty field path"));
}

TEST_CASE("cli_support: cycles by name or path") {
  const std::string data = HEVSIM_DATA_DIR;
  const auto udds = hevsim::io::resolve_cycle("udds", data);
  CHECK(udds.name == "udds");
  CHECK(udds.size() == 1370);
  CHECK(!udds.cold_start);
  const auto ftp = hevsim::io::resolve_cycle("ftp75", data);
  CHECK(ftp.cold_start);
  CHECK(ftp.key_on.size() == ftp.size());  // ftp75_key_on.csv beside it
  CHECK(hevsim::io::resolve_cycle(data + "/cycles/hwfet.csv", data).name == "hwfet");
  const std::string m = data_error_message([&] { (void)hevsim::io::resolve_cycle("no_such", data); });
  CHECK(contains(m, "no_such: no such cycle file, nor a cycle name in " + data + "/cycles (names: "));
  CHECK(contains(m, "udds"));
  CHECK(!contains(m, "ftp75_key_on"));
  CHECK(hevsim::io::resolve_vehicle_path("2016_toyota_corolla_4cyl_2wd", data) ==
        data + "/vehicles/2016_toyota_corolla_4cyl_2wd.json");
  CHECK(hevsim::io::resolve_vehicle_path("no/such.json", data) == "no/such.json");
}

TEST_CASE("cli_support: a run fails its limits on a trace missed by > 2 % of road load, or an open balance") {
  hevsim::run_result r;
  r.cycle = "six";
  r.distance_m = 100.0;
  r.ledger.sources.fuel = 1000.0;
  r.ledger.sinks.aero = 400.0;
  r.ledger.sinks.rolling = 600.0;
  r.fuel_J = 1000.0;
  CHECK(hevsim::io::limit_failures(r).empty());
  CHECK(hevsim::io::limits_hit(r) == "none");
  // A part's limit is listed, its activity is not.
  hevsim::limit_counter torque, shifts;
  torque.hit(5.0, 2.0);
  shifts.hit(0.0, 1.0);
  r.parts.counters.push_back({"engine.torque_limit", hevsim::event_kind::limit, torque});
  r.parts.counters.push_back({"gearbox.shifts", hevsim::event_kind::count, shifts});
  CHECK(hevsim::io::limit_failures(r).empty());  // a torque limit is reported, not failed
  CHECK(hevsim::io::limits_hit(r) == "engine.torque_limit 2 s");
  // 20 J of 1000 J road load not delivered: 2 %, not more, passes.
  r.counters.trace_missed.hit(20.0, 1.0, 20.0);
  r.ledger.sources.unserved = 20.0;
  r.ledger.sinks.brakes = 20.0;
  CHECK(hevsim::io::unserved_share(r) == doctest::Approx(0.02));
  CHECK(hevsim::io::limit_failures(r).empty());
  CHECK(hevsim::io::limits_hit(r) == "trace_missed 1 s, engine.torque_limit 2 s");
  // 30 J fails, and so does a balance off by 1e-6.
  r.counters.trace_missed.hit(10.0, 1.0, 10.0);
  r.ledger.sources.unserved = 30.0;
  r.ledger.sinks.brakes = 30.0 - 1.03e-3;
  const auto f = hevsim::io::limit_failures(r);
  REQUIRE(f.size() == 2);
  CHECK(f[0] == "six: trace missed for 2 s, 0.03 kJ not delivered: 3 % of the road-load energy (more than 2 %)");
  CHECK(f[1] == "six: energy balance residual 1e-06 not < 1e-09");
}

TEST_CASE("cli_support: CSV fields and numbers") {
  CHECK(hevsim::io::csv_field("plain") == "plain");
  CHECK(hevsim::io::csv_field("a, \"b\"") == "\"a, \"\"b\"\"\"");
  CHECK(hevsim::io::csv_number(0.1) == "0.1");
  CHECK(std::stod(hevsim::io::csv_number(1.0 / 3.0)) == 1.0 / 3.0);  // reads back exactly
  CHECK(hevsim::io::csv_value(nlohmann::json(1200.0)) == "1200");
  CHECK(hevsim::io::csv_value(nlohmann::json("manual")) == "manual");
  const std::string h = hevsim::io::csv_header({parse_set("test_mass_kg=1")});
  CHECK(h.rfind("test_mass_kg,vehicle,cycle,distance_km,fuel_L,fuel_MJ,mpg,mpge,L_per_100km,kWh_per_mi,delta_soc,"
                "balance_residual,unserved_share,trace_missed_s,",
                0) == 0);
  CHECK(contains(h, ",energy_created_s,part_limits_s,limits_failed"));
}

TEST_CASE("cli_support: parse_sets refuses a path given twice, for_each_grid_spec names each point") {
  const std::string m = data_error_message([] { (void)hevsim::io::parse_sets({"test_mass_kg=1", "gearbox.ratios[0]=4", "test_mass_kg=2"}); });
  CHECK(m == "--set test_mass_kg: given twice (each field may be set once)");
  const auto axes = hevsim::io::parse_sets({"test_mass_kg=1200,1300", "gearbox.type=automatic,manual"});
  std::vector<std::string> names;
  std::vector<double> masses;
  hevsim::io::for_each_grid_spec(car(), axes, "car.json",
                                 [&](std::size_t i, const std::vector<nlohmann::json>& values, const nlohmann::json& j,
                                     const std::string& name) {
                                   CHECK(values == grid_point(axes, i));
                                   masses.push_back(j["test_mass_kg"].get<double>());
                                   names.push_back(name);
                                 });
  CHECK(masses == std::vector<double>{1200, 1200, 1300, 1300});
  CHECK(names.back() == "car.json [test_mass_kg=1300, gearbox.type=manual]");
  names.clear();
  hevsim::io::for_each_grid_spec(car(), {}, "car.json", [&](std::size_t, const auto&, const nlohmann::json& j,
                                                            const std::string& name) {
    CHECK(j == car());
    names.push_back(name);
  });
  CHECK(names == std::vector<std::string>{"car.json"});
}

TEST_CASE("cli_support: trace file names keep only [A-Za-z0-9_.-]") {
  CHECK(hevsim::io::trace_file_name("2016_car", "udds", "default") == "2016_car_udds_default.csv");
  CHECK(hevsim::io::trace_file_name("../up/car", "a b", "v/2") == ".._up_car_a_b_v_2.csv");
}

TEST_CASE("cli_support: read_vehicle_json has the loader's messages") {
  const std::string data = HEVSIM_DATA_DIR;
  const std::string file = data + "/vehicles/2016_toyota_corolla_4cyl_2wd.json";
  CHECK(hevsim::io::read_vehicle_json(file)["id"] == "2016_toyota_corolla_4cyl_2wd");
  CHECK(data_error_message([] { (void)hevsim::io::read_vehicle_json("no/such.json"); }) ==
        "no/such.json: cannot open file");
  CHECK(contains(data_error_message([&] { (void)hevsim::io::read_vehicle_json(data + "/cycles/udds.csv"); }),
                 "udds.csv: not valid JSON: "));
}

TEST_CASE("cli_support: fuel must be finite and >= 0 (an EV's 0 passes), an invalid SoC correction fails") {
  hevsim::run_result r;
  r.cycle = "ev";
  r.distance_m = 100.0;
  r.fuel_J = 0.0;
  CHECK(hevsim::io::limit_failures(r).empty());
  r.fuel_J = -1.0;
  REQUIRE(hevsim::io::limit_failures(r).size() == 1);
  CHECK(hevsim::io::limit_failures(r)[0] == "ev: fuel -1 J (not finite and >= 0)");
  r.fuel_J = 0.0;
  r.distance_m = 0.0;
  REQUIRE(hevsim::io::limit_failures(r).size() == 1);
  CHECK(hevsim::io::limit_failures(r)[0] == "ev: distance 0 m (not finite and positive)");

  hevsim::linear_soc_result soc;
  soc.valid = true;
  CHECK(!hevsim::io::soc_correction_failure("udds", soc));
  soc.valid = false;
  soc.a.initial_soc = 0.6;
  soc.a.final_soc = 0.6;
  const auto f = hevsim::io::soc_correction_failure("udds", soc);
  REQUIRE(f);
  CHECK(*f == "udds: SoC correction not valid (the two runs end with the same ΔSoC, 0): fuel not corrected");
}

TEST_CASE("cli_support: run_record is built from the ledger and limits records") {
  hevsim::run_result r;
  r.ledger.sources.fuel = 1000.0;
  r.counters.soc_limit.hit(0.0, 1.0);
  const nlohmann::json j = hevsim::io::run_record(r);
  CHECK(j["ledger_J"] == hevsim::io::ledger_record(r.ledger));
  CHECK(j["ledger_J"]["sources"]["fuel"] == 1000.0);
  CHECK(j["limits"] == hevsim::io::limits_record(r.counters));
  CHECK(j["limits"]["soc_limit"]["seconds"] == 1.0);
  CHECK(!j.contains("part_ledger_J"));
  CHECK(hevsim::io::part_ledger_record(r.parts) == nlohmann::json::object());
}
