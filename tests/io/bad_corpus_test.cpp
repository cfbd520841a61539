// The bad-input corpus: every file under tests/data/bad/<kind>/ must be
// rejected by its loader with a data_error whose message contains every
// non-empty line of the sibling <case>.expected file.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace fs = std::filesystem;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {

const fs::path corpus = fs::path(HEVSIM_TEST_DATA_DIR) / "bad";

// The kinds this test walks, by directory name, with their loaders.
const std::map<std::string, std::function<void(const std::string&)>>& loaders() {
  static const std::map<std::string, std::function<void(const std::string&)>> m = {
      {"cycle", [](const std::string& p) { (void)hevsim::io::load_cycle(p); }},
      {"engine_map", [](const std::string& p) { (void)hevsim::io::load_engine_map(p); }},
      {"motor_map", [](const std::string& p) { (void)hevsim::io::load_motor_map(p); }},
      {"battery", [](const std::string& p) { (void)hevsim::io::load_battery_module(p); }},
      {"cvt_map", [](const std::string& p) { (void)hevsim::io::load_cvt_map(p); }},
  };
  return m;
}

// Kinds another test walks (vehicle definitions).
const std::set<std::string> walked_elsewhere = {"vehicle"};

std::vector<std::string> expected_parts(const fs::path& file) {
  std::ifstream f(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

// Runs one kind's cases; returns how many there were.
std::size_t walk(const std::string& kind) {
  const auto& load = loaders().at(kind);
  std::size_t n = 0;
  std::set<std::string> data_stems, expected_stems;
  for (const auto& entry : fs::directory_iterator(corpus / kind)) {
    const fs::path p = entry.path();
    if (p.extension() == ".expected") {
      expected_stems.insert(p.stem().string());
      continue;
    }
    data_stems.insert(p.stem().string());
    ++n;
    CAPTURE(p.string());
    const fs::path exp = fs::path(p).replace_extension(".expected");
    REQUIRE_MESSAGE(fs::exists(exp), "no .expected file beside the case");
    const std::vector<std::string> parts = expected_parts(exp);
    REQUIRE_MESSAGE(!parts.empty(), "the .expected file is empty");
    const std::string msg = data_error_message([&] { load(p.string()); });
    CAPTURE(msg);
    REQUIRE_MESSAGE(!msg.empty(), "the loader accepted a bad file");
    for (const std::string& part : parts) {
      CAPTURE(part);
      CHECK(contains(msg, part));
    }
  }
  CHECK_MESSAGE(data_stems == expected_stems, "every case needs exactly one data file and one .expected file");
  return n;
}

}  // namespace

TEST_CASE("bad corpus: every kind directory is one this test or the vehicle test walks") {
  REQUIRE(fs::is_directory(corpus));
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const std::string kind = entry.path().filename().string();
    CAPTURE(kind);
    CHECK(entry.is_directory());
    CHECK((loaders().count(kind) == 1 || walked_elsewhere.count(kind) == 1));
  }
}

TEST_CASE("bad corpus: every bad cycle file is rejected with its expected message") { CHECK(walk("cycle") >= 20); }

TEST_CASE("bad corpus: every bad engine map is rejected with its expected message") {
  CHECK(walk("engine_map") >= 10);
}

TEST_CASE("bad corpus: every bad motor map is rejected with its expected message") {
  CHECK(walk("motor_map") >= 5);
}

TEST_CASE("bad corpus: every bad battery module is rejected with its expected message") {
  CHECK(walk("battery") >= 5);
}

TEST_CASE("bad corpus: every bad CVT map is rejected with its expected message") { CHECK(walk("cvt_map") >= 5); }
