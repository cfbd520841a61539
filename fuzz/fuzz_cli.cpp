// libFuzzer target: the command line's argument handling. The bytes are split
// at newlines (or NULs) into the arguments after "hevsim" and parsed by
// hevsim_cli::parse (CLI11 and the options' conversions), which must end in a
// command, or in exit code 0 (--help, --version) or 2 with a message saying
// why. A parsed sweep's --set values are then read as `hevsim sweep` reads
// them (io::parse_sets, io::grid_size) and, for grids of up to 16 points,
// set into a vehicle file's JSON point by point and parsed as a vehicle
// (dotted paths, index ranges, value kinds) and checked for plausibility.
// Nothing is simulated or written; no file named by the input is opened (the
// vehicle is a fixed one).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include <hevsim/core/error.hpp>
#include <hevsim/vehicle/cli_support.hpp>
#include <hevsim/vehicle/plausibility.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>

#include "../apps/cli/app.hpp"

namespace {

/// The base for --set: a conventional car of data/vehicles/, given the
/// fields the plausibility checks compare (gear ratios, final drive,
/// displacement), so that a grid can reach them and index into the ratios.
const nlohmann::json& base_vehicle() {
  static const nlohmann::json j = [] {
    nlohmann::json v =
        hevsim::io::read_vehicle_json(std::string(HEVSIM_DATA_DIR) + "/vehicles/2016_toyota_corolla_4cyl_2wd.json");
    v["gearbox"]["ratios"] = {3.5, 2.0, 1.4, 1.0, 0.75};
    v["final_drive"]["ratio"] = 3.9;
    v["engine"]["displacement_L"] = 1.8;
    return v;
  }();
  return j;
}

std::vector<std::string> split_arguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"hevsim"};
  std::string cur;
  for (std::size_t k = 0; k < size; ++k) {
    const char c = static_cast<char>(data[k]);
    if (c == '\n' || c == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  return args;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = split_arguments(data, size);
  if (args.size() > 64) return 0;
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const auto parsed = hevsim_cli::parse(static_cast<int>(argv.size()), argv.data(), out, err);
  if (const int* code = std::get_if<int>(&parsed)) {
    // A refused command line exits 2 and says why; --help and --version exit 0.
    if (*code == hevsim_cli::exit_bad_input && err.str().empty()) __builtin_trap();
    if (*code != hevsim_cli::exit_bad_input && *code != hevsim_cli::exit_ok) __builtin_trap();
    return 0;
  }
  const hevsim_cli::command& cmd = std::get<hevsim_cli::command>(parsed);
  if (cmd.which != hevsim_cli::command::kind::sweep) return 0;
  try {
    const auto axes = hevsim::io::parse_sets(cmd.sweep.sets);
    if (hevsim::io::grid_size(axes) > 16) return 0;
    hevsim::io::for_each_grid_spec(base_vehicle(), axes, "fuzz.json",
                                   [](std::size_t, const auto&, const nlohmann::json& j, const std::string& name) {
                                     const auto spec = hevsim::io::parse_vehicle(j, name);
                                     (void)hevsim::io::check_vehicle_spec(spec, name);
                                   });
  } catch (const hevsim::data_error&) {
  }
  return 0;
}
