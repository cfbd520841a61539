#pragma once
/// @file
/// Runs as records: `run_record` (the examples' and `hevsim run`'s --json
/// record) and its parts (`ledger_record`, `limits_record`, ...),
/// `figures_record`, a label's records (`add_label_records`,
/// `soc_correction_record`), the sweep CSV (`csv_header`, `csv_row`, `csv_field`,
/// `csv_number`, `csv_value`) and `terminal_progress` (a progress bar on stderr).
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <hevsim/core/ledger.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/soc_correction.hpp>
#include <hevsim/io/grid.hpp>
#include <hevsim/vehicle/run_verdict.hpp>
#include <hevsim/vehicle/label.hpp>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace hevsim::io {

// ---------------------------------------------------------------------------
// Records: JSON and CSV
// ---------------------------------------------------------------------------

/// A limit counter as {"steps", "seconds", "worst", "energy_J"}.
[[nodiscard]] inline nlohmann::json counter_record(const limit_counter& c) {
  return {{"steps", c.steps}, {"seconds", c.seconds}, {"worst", c.worst}, {"energy_J", c.energy_J}};
}
/// The ledger as {"sources": {line: J}, "sinks": {...}, "stored": {...}}, every line.
[[nodiscard]] inline nlohmann::json ledger_record(const energy_ledger& l) {
  nlohmann::json led;
  hevsim::detail::for_each_member(l.sources, [&](const char* n, double v) { led["sources"][n] = v; });
  hevsim::detail::for_each_member(l.sinks, [&](const char* n, double v) { led["sinks"][n] = v; });
  hevsim::detail::for_each_member(l.stored, [&](const char* n, double v) { led["stored"][n] = v; });
  return led;
}
/// Every run counter as {name: counter_record}.
[[nodiscard]] inline nlohmann::json limits_record(const run_counters& c) {
  nlohmann::json j;
  hevsim::detail::for_each_member(c, [&](const char* n, const limit_counter& x) { j[n] = counter_record(x); });
  return j;
}
/// The part accounts as {name: J} (an empty object if there are none).
[[nodiscard]] inline nlohmann::json part_ledger_record(const part_totals& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& a : p.accounts) j[a.name] = a.J;
  return j;
}
/// The part counters as {name: counter_record} (an empty object if there are none).
[[nodiscard]] inline nlohmann::json part_limits_record(const part_totals& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : p.counters) j[c.name] = counter_record(c.counter);
  return j;
}

/// A run as one JSON record, in the shape of the examples' --json (vehicle,
/// cycle, variant, distance, fuel, mpge, l_per_100km, ..., ledger_J, limits,
/// part_ledger_J, part_limits, operating_range when `ranges` is given).
[[nodiscard]] inline nlohmann::json run_record(const run_result& r, const summary_recorder* ranges = nullptr) {
  nlohmann::json j;
  j["vehicle"] = r.vehicle;
  j["cycle"] = r.cycle;
  j["variant"] = r.variant;
  j["distance_mi"] = r.distance_mi();
  j["distance_m"] = r.distance_m;
  j["fuel_J"] = r.fuel_J;
  j["fuel_L"] = r.fuel_L;
  j["mpge"] = r.mpge();
  j["l_per_100km"] = r.l_per_100km();
  j["mean_fuel_converter_efficiency"] = r.mean_fuel_converter_efficiency();
  j["balance_residual"] = r.balance_residual();
  if (r.initial_soc > 0.0) {
    j["initial_soc"] = r.initial_soc;
    j["final_soc"] = r.final_soc;
    j["machine_Wh_per_mi"] = r.machine_Wh_per_mi();
    j["battery_Wh_per_mi"] = r.battery_Wh_per_mi();
    j["net_energy_change_ratio"] = r.net_energy_change_ratio();
  }
  j["mile_m"] = r.conventions.mile_m;
  j["gallon_J"] = r.conventions.gallon_J;
  j["ledger_J"] = ledger_record(r.ledger);
  j["limits"] = limits_record(r.counters);
  if (!r.parts.accounts.empty()) j["part_ledger_J"] = part_ledger_record(r.parts);
  if (!r.parts.counters.empty()) j["part_limits"] = part_limits_record(r.parts);
  if (!r.warnings.empty()) j["warnings"] = r.warnings;  // absent when empty: records stay as before
  if (ranges)
    for (const auto& rg : ranges->ranges) j["operating_range"][rg.name] = {rg.min, rg.max};
  return j;
}

/// The figures as JSON fields (mpg, kWh_per_mi, delta_soc only where they apply).
[[nodiscard]] inline nlohmann::json figures_record(const cycle_figures& f) {
  nlohmann::json j{{"distance_km", f.distance_km}, {"fuel_L", f.fuel_L}, {"fuel_MJ", f.fuel_MJ},
                   {"L_per_100km", f.L_per_100km}, {"mpge", f.mpge}};
  if (f.mpg) j["mpg"] = *f.mpg;
  if (f.kWh_per_mi) j["kWh_per_mi"] = *f.kWh_per_mi;
  if (f.delta_soc) j["delta_soc"] = *f.delta_soc;
  return j;
}

/// A progress bar for `sweep_options::progress`, one line on stderr redrawn
/// in place ("[#####     ] 12/40 runs"), or an empty function when stderr
/// is not a terminal (a log or a test's output gets no carriage returns).
[[nodiscard]] inline std::function<void(std::size_t, std::size_t)> terminal_progress(std::string what) {
#if defined(__unix__) || defined(__APPLE__)
  if (isatty(STDERR_FILENO) == 0) return {};
#else
  return {};
#endif
  return [what = std::move(what)](std::size_t done, std::size_t total) {
    constexpr std::size_t width = 40;
    const std::size_t filled = total ? done * width / total : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu %s", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total, what.c_str());
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

/// A CSV field: quoted (with doubled quotes) if it holds a comma, quote or line break.
[[nodiscard]] inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
/// A number as the shortest text that reads back as the same double; "inf",
/// "-inf" or "nan" as such.
[[nodiscard]] inline std::string csv_number(double v) { return cli_detail::shortest_number(v); }
/// A --set value as a CSV field: numbers as csv_number, strings as text.
[[nodiscard]] inline std::string csv_value(const nlohmann::json& v) {
  if (v.is_number()) return csv_number(v.get<double>());
  if (v.is_string()) return csv_field(v.get<std::string>());
  return csv_field(v.dump());
}

/// The sweep CSV's header: each --set path, then vehicle, cycle, the
/// figures, the balance residual, the unserved share (of the road-load
/// energy not delivered), `<counter>_s` (seconds) for every run
/// counter, and `limits_failed` (limit_failures joined by "; ", empty if none).
/// A figure that does not apply (mpg of an EV, kWh_per_mi of a fuel car,
/// delta_soc of a conventional car) is an empty field.
[[nodiscard]] inline std::string csv_header(const std::vector<grid_axis>& axes) {
  std::string h;
  for (const auto& a : axes) h += csv_field(a.path) + ",";
  h += "vehicle,cycle,distance_km,fuel_L,fuel_MJ,mpg,mpge,L_per_100km,kWh_per_mi,delta_soc,balance_residual,"
       "unserved_share";
  run_counters c{};
  hevsim::detail::for_each_member(c, [&](const char* n, const limit_counter&) { h += std::string(",") + n + "_s"; });
  return h + ",part_limits_s,limits_failed";
}

/// One row of the sweep CSV (columns as csv_header), for point `values` of the grid.
[[nodiscard]] inline std::string csv_row(const std::vector<nlohmann::json>& values, const run_result& r,
                                         const cycle_figures& f) {
  auto opt = [](const std::optional<double>& v) { return v ? csv_number(*v) : std::string(); };
  std::string row;
  for (const auto& v : values) row += csv_value(v) + ",";
  row += csv_field(r.vehicle) + "," + csv_field(r.cycle) + "," + csv_number(f.distance_km) + "," +
         csv_number(f.fuel_L) + "," + csv_number(f.fuel_MJ) + "," + opt(f.mpg) + "," + csv_number(f.mpge) + "," +
         csv_number(f.L_per_100km) + "," + opt(f.kWh_per_mi) + "," + opt(f.delta_soc) + "," +
         csv_number(r.balance_residual()) + "," + csv_number(unserved_share(r));
  hevsim::detail::for_each_member(r.counters,
                                  [&](const char*, const limit_counter& c) { row += "," + csv_number(c.seconds); });
  // The parts' limits and map edges (their sets differ by vehicle): "engine.torque_limit 12; p2.map_edge 3".
  std::string parts;
  for (const auto& c : r.parts.counters)
    if (c.is_limit() && c.counter.steps > 0)
      parts += (parts.empty() ? "" : "; ") + c.name + " " + csv_number(c.counter.seconds);
  row += "," + csv_field(parts);
  std::string failed;
  for (const auto& s : limit_failures(r)) failed += (failed.empty() ? "" : "; ") + s;
  return row + "," + csv_field(failed);
}

/// A label's figures: {"city", "highway", "combined"}.
[[nodiscard]] inline nlohmann::json label_figures_record(const label::figures& f) {
  return {{"city", f.city}, {"highway", f.highway}, {"combined", f.combined}};
}

/// Adds a label's figure sets to `j`: a battery EV's `unadjusted_kWh_per_mi`,
/// `label_kWh_per_mi` and `label_mpge`, or a fuel car's `unadjusted_mpg`,
/// `epa2008_mpg` and `epa1985_mpg` (as the label example and `hevsim label`
/// write them).
inline void add_label_records(nlohmann::json& j, bool electric, const label::fuel_label& fuel,
                              const label::electric_label& ev) {
  if (electric) {
    j["unadjusted_kWh_per_mi"] = label_figures_record(ev.unadjusted_kWh_per_mi);
    j["label_kWh_per_mi"] = label_figures_record(ev.label_kWh_per_mi);
    j["label_mpge"] = label_figures_record(ev.label_mpge);
  } else {
    j["unadjusted_mpg"] = label_figures_record(fuel.unadjusted);
    j["epa2008_mpg"] = label_figures_record(fuel.epa2008);
    j["epa1985_mpg"] = label_figures_record(fuel.epa1985);
  }
}

/// A SoC correction: each run's ΔSoC, whether ΔSoC = 0 lies between them, and whether it is valid.
[[nodiscard]] inline nlohmann::json soc_correction_record(const linear_soc_result& s) {
  return {{"delta_soc_runs", {s.a.delta_soc(), s.b.delta_soc()}}, {"interpolated", s.interpolated}, {"valid", s.valid}};
}

}  // namespace hevsim::io
