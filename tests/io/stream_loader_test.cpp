// The stream overloads of the loaders (what the fuzz targets call), and
// every real data file still loading under the stricter checks.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/test_support.hpp"

namespace fs = std::filesystem;
using hevsim_test::contains;
using hevsim_test::data_error_message;

TEST_CASE("load_cycle from a stream names the display name and takes the cycle name from it") {
  std::istringstream good("time_s,speed_mps\n0,0\n0.5,2\n1,0\n");
  const hevsim::drive_cycle c = hevsim::io::load_cycle(good, "memory/trace.csv");
  CHECK(c.name == "trace");
  CHECK(c.dt_s == 0.5);
  CHECK(c.size() == 3);
  std::istringstream bad("time_s,speed_mps\n0,0\n1,-2\n");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_cycle(bad, "memory/trace.csv"); });
  CHECK(contains(msg, "memory/trace.csv: line 3"));
  CHECK(contains(msg, "is -2"));
}

TEST_CASE("load_cycle rejects a time grid whose k times dt overflows") {
  // t1 = 1e308 makes 2·dt infinite: the grid check must fail, not pass.
  std::istringstream in("time_s,speed_mps\n0,0\n1e308,0\n1.5e308,0\n");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_cycle(in, "huge.csv"); });
  CHECK(contains(msg, "huge.csv: line 4"));
  CHECK(contains(msg, "not uniform"));
}

TEST_CASE("read_csv cuts a long offending field short in its message") {
  std::istringstream in("a,b\n1," + std::string(500, 'x') + "\n");
  const std::string msg = data_error_message([&] { (void)hevsim::io::read_csv(in, "long.csv"); });
  CHECK(contains(msg, "line 2"));
  std::string cut = "'";  // built in steps: g++ 12 -O3 warns (-Wrestrict) on the chained operator+
  cut.append(40, 'x');
  cut += "...'";
  CHECK(contains(msg, cut));
  CHECK(msg.size() < 200);
}

TEST_CASE("JSON loaders from a stream name the display name") {
  std::istringstream in(R"({"kind": "motor", "id": "m"})");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_engine_map(in, "inline engine"); });
  CHECK(contains(msg, "inline engine: field 'kind' must be \"engine\", is \"motor\""));
}

TEST_CASE("JSON loaders describe deeply nested values by size instead of dumping them") {
  // 100000 nested arrays as an axis: a recursive dump would overflow the stack.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::istringstream in(R"({"kind": "battery_module", "id": "b", "soc": [)" + deep + ", 0]}");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_battery_module(in, "deep.json"); });
  CHECK(contains(msg, "deep.json: field 'soc'[0] must be a number, is an array of 1"));
}

TEST_CASE("JSON loaders reject a number too large for a double naming it") {
  std::istringstream in(R"({"kind": "engine", "id": "e", "displacement_L": 1e400})");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_engine_map(in, "big.json"); });
  CHECK(contains(msg, "big.json: not valid JSON"));
  CHECK(contains(msg, "1e400"));
}

TEST_CASE("every real map and battery file in data loads with its loader") {
  int loaded = 0;
  for (const char* dir : {"maps", "batteries"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(HEVSIM_DATA_DIR) / dir)) {
      if (entry.path().extension() != ".json") continue;
      CAPTURE(entry.path().string());
      std::ifstream f(entry.path());
      const std::string kind = nlohmann::json::parse(f).value("kind", "");
      const std::string p = entry.path().string();
      if (kind == "engine") CHECK_NOTHROW((void)hevsim::io::load_engine_map(p));
      else if (kind == "motor") CHECK_NOTHROW((void)hevsim::io::load_motor_map(p));
      else if (kind == "battery_module") CHECK_NOTHROW((void)hevsim::io::load_battery_module(p));
      else if (kind == "cvt_efficiency_map") CHECK_NOTHROW((void)hevsim::io::load_cvt_map(p));
      else continue;
      ++loaded;
    }
  }
  CHECK(loaded >= 9);  // 3 engines, 3 motors, 2 batteries, 1 CVT at the time of writing
}

TEST_CASE("every real cycle file in data loads") {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(HEVSIM_DATA_DIR) / "cycles")) {
    if (entry.path().extension() != ".csv" || entry.path().stem() == "ftp75_key_on") continue;
    CAPTURE(entry.path().string());
    CHECK_NOTHROW((void)hevsim::io::load_cycle(entry.path().string()));
    ++loaded;
  }
  CHECK(loaded >= 20);
}
