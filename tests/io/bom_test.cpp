// Unit tests for io/csv.hpp reject_utf8_bom: every path loader refuses a file
// that starts with a UTF-8 byte-order mark (EF BB BF), naming the file and
// the mark, and still reads the same file without it.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/io/text_csv.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "support/test_support.hpp"

using hevsim_test::contains;
using hevsim_test::data_error_message;
using hevsim_test::test_dir;
using hevsim_test::write_file;

namespace {

const std::string bom = "\xEF\xBB\xBF";
const std::string cycle_text = "time_s,speed_mps\n0,0\n1,1\n2,0\n";

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void check_bom_message(const std::string& msg, const std::string& path) {
  CHECK(contains(msg, path + ": "));
  CHECK(contains(msg, "byte-order mark"));
  CHECK(contains(msg, "EF BB BF"));
}

}  // namespace

TEST_CASE("CSV cycle file with a UTF-8 byte-order mark is refused, naming the file") {
  const auto dir = test_dir("bom_cycle");
  const std::string with = write_file(dir / "with_bom.csv", bom + cycle_text);
  check_bom_message(data_error_message([&] { (void)hevsim::io::load_cycle(with); }), with);
  check_bom_message(data_error_message([&] { (void)hevsim::io::read_csv(with); }), with);
  check_bom_message(data_error_message([&] { (void)hevsim::io::read_text_csv(with); }), with);

  // The check leaves a file without the mark at its start.
  const std::string without = write_file(dir / "without_bom.csv", cycle_text);
  const hevsim::drive_cycle c = hevsim::io::load_cycle(without);
  CHECK(c.distance_m() > 0.0);
  CHECK(hevsim::io::read_csv(without).header.at(0) == "time_s");
  CHECK(hevsim::io::read_text_csv(without).header.at(0) == "time_s");
}

TEST_CASE("JSON vehicle and map files with a UTF-8 byte-order mark are refused, naming the file") {
  const auto dir = test_dir("bom_json");
  const std::string vehicle = read_all(HEVSIM_DATA_DIR "/vehicles/examples/compact_sedan_abc.json");
  REQUIRE(!vehicle.empty());
  const std::string with = write_file(dir / "with_bom.json", bom + vehicle);
  check_bom_message(data_error_message([&] { (void)hevsim::io::load_vehicle(with); }), with);

  const std::string without = write_file(dir / "without_bom.json", vehicle);
  CHECK(hevsim::io::load_vehicle(without).id.size() > 0);

  const std::string map = write_file(dir / "map_bom.json", bom + R"({"kind": "engine"})");
  check_bom_message(data_error_message([&] { (void)hevsim::io::load_engine_map(map); }), map);
}

TEST_CASE("a file shorter than a BOM, or starting with only part of one, is not taken for a BOM") {
  const auto dir = test_dir("bom_short");
  const std::string two = write_file(dir / "two.csv", "\xEF\xBB");
  const std::string msg = data_error_message([&] { (void)hevsim::io::load_cycle(two); });
  CHECK(!msg.empty());
  CHECK(!contains(msg, "byte-order mark"));
}
