#pragma once
/// @file
/// Files and names of the front ends (the `hevsim` command line, the Python
/// module): `resolve_cycle` and `resolve_vehicle_path` (a file, or a name under
/// data/), `cycle_names` and `trace_file_name` (a safe file name for a run's
/// trace). Reading a vehicle file is <hevsim/vehicle/vehicle_json.hpp>'s.
///
/// Every error is a `data_error` naming the file.
#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/cycle_io.hpp>

namespace hevsim::io {

// ---------------------------------------------------------------------------
// Files and names
// ---------------------------------------------------------------------------

/// Names of the cycles under `data_dir`/cycles (each `NAME.csv` but the key-on files), sorted.
[[nodiscard]] inline std::vector<std::string> cycle_names(const std::string& data_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(data_dir) / "cycles", ec)) {
    const std::string stem = e.path().stem().string();
    const bool key_on = stem.size() > 7 && stem.compare(stem.size() - 7, 7, "_key_on") == 0;
    if (e.path().extension() == ".csv" && !key_on) out.push_back(stem);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Cycles that are cold-start tests when given by name (the FTP-75 starts cold, as the examples run it).
[[nodiscard]] inline bool cold_start_cycle(const std::string& name) { return name == "ftp75"; }

/// A cycle from `arg`: an existing file is loaded as a cycle CSV (named by
/// its stem); otherwise a name without '/' is `data_dir`/cycles/NAME.csv,
/// with `NAME_key_on.csv` beside it as its key-on signal if there is one, and
/// a cold start for the cold-start tests (ftp75).
/// @throws data_error from the loader, or naming `arg`, the folder looked in
/// and the names there if it is neither a file nor a known name.
[[nodiscard]] inline drive_cycle resolve_cycle(const std::string& arg, const std::string& data_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) return load_cycle(arg);
  const fs::path file = fs::path(data_dir) / "cycles" / (arg + ".csv");
  if (arg.find('/') != std::string::npos || arg.empty() || !fs::is_regular_file(file, ec)) {
    std::string names;
    for (const auto& n : cycle_names(data_dir)) names += (names.empty() ? "" : ", ") + n;
    throw data_error(hevsim::detail::concat(arg, ": no such cycle file, nor a cycle name in ", data_dir,
                                            "/cycles (names: ", names.empty() ? "none" : names, ")"));
  }
  cycle_options o;
  o.name = arg;
  const fs::path key_on = fs::path(data_dir) / "cycles" / (arg + "_key_on.csv");
  if (fs::is_regular_file(key_on, ec)) o.key_on_file = key_on.string();
  o.cold_start = cold_start_cycle(arg);
  return load_cycle(file.string(), o);
}

/// A vehicle file from `arg`: an existing file as is; otherwise a name
/// without '/' that is `data_dir`/vehicles/NAME.json; otherwise `arg`
/// unchanged, so that the loader reports the file it cannot open.
[[nodiscard]] inline std::string resolve_vehicle_path(const std::string& arg, const std::string& data_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(arg, ec) || arg.find('/') != std::string::npos) return arg;
  const fs::path file = fs::path(data_dir) / "vehicles" / (arg + ".json");
  return fs::is_regular_file(file, ec) ? file.string() : arg;
}

/// The file name of a run's trace, VEHICLE_CYCLE_VARIANT.csv as the examples
/// name theirs, with every character but [A-Za-z0-9_.-] replaced by '_' (an
/// id or cycle name holding '/' or ".." stays inside the trace folder).
[[nodiscard]] inline std::string trace_file_name(const std::string& vehicle, const std::string& cycle,
                                                 const std::string& variant) {
  std::string name = vehicle + "_" + cycle + "_" + variant;
  for (char& c : name) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '.' || c == '-';
    if (!keep) c = '_';
  }
  return name + ".csv";
}

}  // namespace hevsim::io
