#pragma once
/// @file
/// What a run reports: distance, fuel, the energy ledger, and counters of
/// every limit the vehicle hit.
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <hevsim/core/counter.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// What a powertrain step reports besides its flows: the limits of the
/// vehicle as a whole. A component's own events (a full-load limit, a
/// speed limit, a look-up outside its map, a mode) are its part's, declared
/// in the part's book (core/part_ledger.hpp).
/// Every flag left false and every number 0 means a clean step.
struct step_events {
  double unserved_W = 0.0;          ///< demand not delivered (W); > 0 means the trace was missed
  bool battery_power_limited = false; ///< the storage asked for more than it can deliver or accept
  double battery_shortfall_W = 0.0;
  bool soc_limited = false;           ///< the step would have left the SoC window
  bool thesis_fallback = false;       ///< the thesis look-up returned a hard-coded fallback
  bool fuel_free_output = false;      ///< thesis defect: shaft power with zero fuel
  double energy_created_W = 0.0;      ///< thesis defects that create energy (booked as negative losses)
};

/// Limit counters of a run, named so reports and JSON list them all (the
/// parts' own are in run_result::parts).
struct run_counters {
  BOOST_HANA_DEFINE_STRUCT(run_counters,
    (limit_counter, trace_missed),          ///< excess in W; energy not delivered
    (limit_counter, thesis_fallback),
    (limit_counter, fuel_free_output),
    (limit_counter, battery_power_limit),   ///< shortfall in W
    (limit_counter, soc_limit),
    (limit_counter, energy_created)        ///< W created by a thesis defect; energy in J
  );

  void record(const step_events& e, double dt_s) noexcept {
    if (e.unserved_W > 0.0) trace_missed.hit(e.unserved_W, dt_s, e.unserved_W * dt_s);
    if (e.thesis_fallback) thesis_fallback.hit(0.0, dt_s);
    if (e.fuel_free_output) fuel_free_output.hit(0.0, dt_s);
    if (e.battery_power_limited) battery_power_limit.hit(e.battery_shortfall_W, dt_s, e.battery_shortfall_W * dt_s);
    if (e.soc_limited) soc_limit.hit(0.0, dt_s);
    if (e.energy_created_W > 0.0) energy_created.hit(e.energy_created_W, dt_s, e.energy_created_W * dt_s);
  }
};

/// Reporting conventions of a variant: how long a mile is and how much
/// energy a gallon of gasoline equivalent holds.
struct reporting_units {
  double mile_m = units::mile;
  double gallon_J = units::gasoline_gallon_epa_J;
};

/// The result of one simulated run.
struct run_result {
  std::string vehicle;  ///< example id, e.g. "vw_passat_1996"
  std::string cycle;    ///< cycle name
  std::string variant;  ///< "thesis", "default", ...
  reporting_units conventions{};
  double duration_s = 0.0;
  double distance_m = 0.0;            ///< Σ V·dt over the samples the model drove
  double fuel_J = 0.0;                ///< fuel energy (LHV)
  double fuel_L = 0.0;                ///< fuel volume, L (actual fuel, not gasoline-equivalent)
  double fuel_converter_J = 0.0;      ///< shaft energy the fuel converters delivered (positive part)
  double machine_electrical_J = 0.0;  ///< net electrical energy into the electric machines
  double initial_soc = 0.0;           ///< hybrids and EVs: SoC at the start
  double final_soc = 0.0;             ///< hybrids and EVs: SoC at the end
  energy_ledger ledger{};
  run_counters counters{};
  part_totals parts{};  ///< accounts and counters that parts declare for themselves (see part_ledger.hpp)
  /// Implausible inputs ("WHERE: MESSAGE", vehicle/plausibility.hpp) that whoever
  /// loaded the vehicle and cycle attached; the simulation leaves it empty.
  std::vector<std::string> warnings{};

  [[nodiscard]] double distance_mi() const noexcept { return distance_m / conventions.mile_m; }
  /// Miles per gallon of gasoline equivalent (fuel energy only).
  [[nodiscard]] double mpge() const noexcept {
    return fuel_J > 0.0 ? distance_mi() / (fuel_J / conventions.gallon_J) : std::numeric_limits<double>::infinity();
  }
  /// Actual fuel volume per distance, L/100 km.
  [[nodiscard]] double l_per_100km() const noexcept {
    return distance_m > 0.0 ? fuel_L / (distance_m / 1e5) : std::numeric_limits<double>::quiet_NaN();
  }
  /// sources − sinks − Δstored over the core ledger and every part account, J.
  [[nodiscard]] double residual() const noexcept {
    return ledger.residual() + parts.total(account_kind::source) - parts.total(account_kind::sink) -
           parts.total(account_kind::storage);
  }
  /// |residual()| relative to the largest of sources, sinks and |Δstored|.
  [[nodiscard]] double balance_residual() const noexcept {
    if (parts.accounts.empty()) return ledger.relative_residual();
    const double src = ledger.total_sources() + parts.total(account_kind::source);
    const double snk = ledger.total_sinks() + parts.total(account_kind::sink);
    const double sto = ledger.total_stored() + parts.total(account_kind::storage);
    return std::abs(residual()) / std::max({src, snk, std::abs(sto), 1e-300});
  }
  /// Net electrical energy into the electric machines per mile, Wh/mi (the thesis's EV figure).
  [[nodiscard]] double machine_Wh_per_mi() const noexcept { return machine_electrical_J / 3600.0 / distance_mi(); }
  /// Battery chemical energy drawn per mile, Wh/mi.
  [[nodiscard]] double battery_Wh_per_mi() const noexcept { return -ledger.stored.battery / 3600.0 / distance_mi(); }
  /// Net energy change ratio of SAE J1711: battery energy change / fuel energy.
  [[nodiscard]] double net_energy_change_ratio() const noexcept {
    return fuel_J > 0.0 ? ledger.stored.battery / fuel_J : 0.0;
  }
  [[nodiscard]] double delta_soc() const noexcept { return final_soc - initial_soc; }
  /// Mean fuel-converter efficiency: shaft energy out / fuel energy in.
  [[nodiscard]] double mean_fuel_converter_efficiency() const noexcept {
    return fuel_J > 0.0 ? fuel_converter_J / fuel_J : 0.0;
  }
};

}  // namespace hevsim
