// libFuzzer target: a vehicle file (JSON) on arbitrary bytes, parsed in
// memory as io::load_vehicle does (nlohmann::json::parse, then
// io::parse_vehicle); a spec that parses is then built with
// vehicle::build_vehicle against the real data/ folder, so the builder's
// checks and the maps, batteries and defaults it loads are fuzzed too, after
// the plausibility checks (io::check_vehicle_spec) the front ends run.
#include <nlohmann/json.hpp>

#include <hevsim/vehicle/plausibility.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/builder.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      return;  // not JSON: load_vehicle's "not valid JSON" data_error
    }
    const hevsim::vehicle::vehicle_spec spec = hevsim::io::parse_vehicle(j, "fuzz.json");
    (void)hevsim::io::check_vehicle_spec(spec, "fuzz.json");
    (void)hevsim::vehicle::build_vehicle(spec, HEVSIM_DATA_DIR);
  });
}
