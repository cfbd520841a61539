#pragma once
/// @file
/// The figures of a run and whether it failed its limits, as the `hevsim`
/// command line decides its exit code 1 and the Python module its
/// `Result.limits_failed`: `cycle_figures_of`, `limit_failures` (trace missed
/// by more than 2 % of the road-load energy, an open energy balance, a
/// distance not finite and positive or a fuel not finite and >= 0),
/// `soc_correction_failure` (a label run whose SoC correction is not valid),
/// `limits_hit`.
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/soc_correction.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/vehicle/label.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::io {

namespace cli_detail {
/// A number for a message: 4 significant digits.
[[nodiscard]] inline std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace cli_detail

// ---------------------------------------------------------------------------
// Figures and limits of a run
// ---------------------------------------------------------------------------

/// The figures of one run of a built vehicle. Optional: what does not apply
/// to the architecture.
struct cycle_figures {
  double distance_km = 0.0;
  double fuel_L = 0.0;   ///< actual fuel volume (gasoline or diesel), L
  double fuel_MJ = 0.0;  ///< fuel energy (LHV), MJ
  double L_per_100km = 0.0;
  std::optional<double> mpg;         ///< miles per actual US gallon of fuel; not for battery EVs
  double mpge = 0.0;                 ///< fuel: gasoline-gallon equivalent of the fuel energy; battery EVs: 33.705 kWh/gal at the wall
  std::optional<double> kWh_per_mi;  ///< battery EVs: battery energy drawn / charger efficiency (at the wall), kWh/mi
  std::optional<double> delta_soc;   ///< hybrids and EVs: final − initial SoC
};

/// Figures of `r`, a run of a vehicle of architecture `arch`;
/// `charger_efficiency` (built_vehicle::charger_efficiency) turns a battery
/// EV's battery energy into energy at the wall. Hybrids are not
/// SoC-corrected here (see vehicle::run_label for that).
[[nodiscard]] inline cycle_figures cycle_figures_of(const run_result& r, vehicle::architecture arch,
                                                    double charger_efficiency) {
  cycle_figures f;
  f.distance_km = r.distance_m / 1e3;
  f.fuel_L = r.fuel_L;
  f.fuel_MJ = r.fuel_J / 1e6;
  f.L_per_100km = r.l_per_100km();
  if (arch == vehicle::architecture::battery_electric) {
    f.kWh_per_mi = -r.ledger.stored.battery / units::kWh / (r.distance_m / units::mile) / charger_efficiency;
    f.mpge = label::mpge_of_kWh_per_mi(*f.kWh_per_mi);
  } else {
    f.mpg = r.fuel_L > 0.0 ? label::mpg_of(r.distance_m, r.fuel_L) : std::numeric_limits<double>::infinity();
    f.mpge = r.mpge();
  }
  if (arch != vehicle::architecture::conventional) f.delta_soc = r.delta_soc();
  return f;
}

/// The largest relative balance residual a run may have (the examples' --check).
inline constexpr double max_balance_residual = 1e-9;
/// The largest share of the road-load energy a run may leave undelivered:
/// the label program's criterion of a valid test (examples/common/label_report.hpp,
/// missed_trace). A few seconds of a gear change at full load lose far less
/// (the 98 kW 2016 Corolla on the HWFET: 2 s, 0.08 %); a car that cannot follow the cycle loses more.
inline constexpr double max_unserved_share = 0.02;

/// Energy not delivered (ledger.sources.unserved) over the road-load energy
/// (aero + rolling); infinite if energy was not delivered on a cycle without road load.
[[nodiscard]] inline double unserved_share(const run_result& r) {
  const double demand = r.ledger.sinks.aero + r.ledger.sinks.rolling;
  if (!(r.ledger.sources.unserved > 0.0)) return 0.0;
  return demand > 0.0 ? r.ledger.sources.unserved / demand : std::numeric_limits<double>::infinity();
}

/// Why a run "failed its limits", one sentence each; empty if it did not.
/// A run fails if it missed the trace by more than max_unserved_share of its
/// road-load energy, if its energy balance does not close (balance_residual()
/// not < max_balance_residual), or if its distance or fuel is not a finite
/// number, it drove no distance, or its fuel is negative (battery EVs use
/// none: 0 passes). The other limits (torque, pack power, map
/// edges, a smaller trace miss, ...) are reported, not failed.
[[nodiscard]] inline std::vector<std::string> limit_failures(const run_result& r) {
  using hevsim::detail::concat;
  std::vector<std::string> out;
  const auto& m = r.counters.trace_missed;
  if (const double share = unserved_share(r); share > max_unserved_share)
    out.push_back(concat(r.cycle, ": trace missed for ", cli_detail::short_number(m.seconds), " s, ",
                         cli_detail::short_number(r.ledger.sources.unserved / 1e3), " kJ not delivered: ",
                         cli_detail::short_number(100.0 * share), " % of the road-load energy (more than ",
                         cli_detail::short_number(100.0 * max_unserved_share), " %)"));
  if (!(r.balance_residual() < max_balance_residual))
    out.push_back(concat(r.cycle, ": energy balance residual ", cli_detail::short_number(r.balance_residual()),
                         " not < ", cli_detail::short_number(max_balance_residual)));
  if (!std::isfinite(r.distance_m) || !(r.distance_m > 0.0))
    out.push_back(concat(r.cycle, ": distance ", r.distance_m, " m (not finite and positive)"));
  if (!std::isfinite(r.fuel_J) || !(r.fuel_J >= 0.0))
    out.push_back(concat(r.cycle, ": fuel ", r.fuel_J, " J (not finite and >= 0)"));
  return out;
}

/// Why a label run's SoC correction failed its limits, or nothing if it is
/// valid: when the two runs of a hybrid's SoC correction (SAE J1711) do not
/// differ in ΔSoC, the label falls back to the uncorrected fuel of the first
/// run (vehicle::run_label), and the figure is not a label figure.
[[nodiscard]] inline std::optional<std::string> soc_correction_failure(const std::string& cycle,
                                                                       const linear_soc_result& soc) {
  if (soc.valid) return std::nullopt;
  return hevsim::detail::concat(cycle, ": SoC correction not valid (the two runs end with the same ΔSoC, ",
                                cli_detail::short_number(soc.a.delta_soc()), "): fuel not corrected");
}

/// "trace_missed 2 s, engine.torque_limit 12 s, engine.map_edge 3 s": every
/// limit the run hit, the vehicle's and its parts' (limits and map edges,
/// not activities such as `engine.on` or `gearbox.shifts`), with its
/// seconds; "none" if none.
[[nodiscard]] inline std::string limits_hit(const run_result& r) {
  std::string out;
  auto add = [&](const std::string& name, const limit_counter& c) {
    if (c.steps > 0) out += (out.empty() ? "" : ", ") + name + " " + cli_detail::short_number(c.seconds) + " s";
  };
  hevsim::detail::for_each_member(r.counters, [&](const char* n, const limit_counter& c) { add(n, c); });
  for (const auto& c : r.parts.counters)
    if (c.is_limit()) add(c.name, c.counter);
  return out.empty() ? "none" : out;
}

}  // namespace hevsim::io
