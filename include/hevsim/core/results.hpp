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

/// What a powertrain step reports besides its flows: the limits it hit.
/// Every flag left false and every number 0 means a clean step.
struct step_events {
  double unserved_W = 0.0;          ///< demand not delivered (W); > 0 means the trace was missed
  bool engine_torque_limited = false;  ///< demand above the full-load torque
  double engine_torque_excess_Nm = 0.0;
  bool engine_map_extrapolated = false;  ///< look-up extrapolated (e.g. below the lowest torque row)
  bool engine_map_clamped = false;       ///< look-up held at a map edge (outside the data)
  bool thesis_fallback = false;          ///< the thesis look-up returned a hard-coded fallback
  bool fuel_free_output = false;         ///< thesis defect: crankshaft power with zero fuel
  bool engine_on = false;
  bool shifted = false;
  bool shift_reversal = false;  ///< a shift that undoes one made within the reversal window
  bool motor_torque_limited = false;  ///< demand beyond the motor's torque envelope
  double motor_torque_excess_Nm = 0.0;
  bool motor_map_outside = false;     ///< motor look-up outside its map (or a thesis fallback)
  bool motor_efficiency_clipped = false;  ///< thesis: motor efficiency clipped to [0.78, 0.95]
  bool battery_power_limited = false; ///< pack asked for more than it can deliver or accept
  double battery_shortfall_W = 0.0;
  bool soc_limited = false;           ///< the step would have left the SoC window
  bool cvt_not_converged = false;     ///< the CVT loss iteration hit its cap
  bool cvt_ratio_limited = false;     ///< the ratio policy wanted a ratio outside the CVT's range
  bool cvt_map_outside = false;       ///< CVT look-up outside its map (held at the edge)
  bool engine_speed_violation = false;  ///< engine outside its speed range
  bool mg1_speed_violation = false;     ///< generator (MG1) beyond its speed limit
  bool mg2_speed_violation = false;     ///< motor (MG2) beyond its speed limit
  double energy_created_W = 0.0;        ///< thesis defects that create energy (booked as negative losses)
  int split_mode = -1;                  ///< power split: 0 ZEV, 1 battery assist, 2 load levelling (−1: n/a)
};

/// Limit counters of a run, named so reports and JSON list them all.
struct run_counters {
  BOOST_HANA_DEFINE_STRUCT(run_counters,
    (limit_counter, trace_missed),          ///< excess in W; energy not delivered
    (limit_counter, engine_torque_limit),   ///< excess in N·m
    (limit_counter, engine_map_extrapolated),
    (limit_counter, engine_map_clamped),
    (limit_counter, thesis_fallback),
    (limit_counter, fuel_free_output),
    (limit_counter, engine_on),
    (limit_counter, shifts),
    (limit_counter, shift_reversals),
    (limit_counter, motor_torque_limit),    ///< excess in N·m
    (limit_counter, motor_map_outside),
    (limit_counter, motor_efficiency_clipped),
    (limit_counter, battery_power_limit),   ///< shortfall in W
    (limit_counter, soc_limit),
    (limit_counter, cvt_not_converged),
    (limit_counter, cvt_ratio_limit),
    (limit_counter, cvt_map_outside),
    (limit_counter, engine_speed_violation),
    (limit_counter, mg1_speed_violation),
    (limit_counter, mg2_speed_violation),
    (limit_counter, energy_created),       ///< W created by a thesis defect; energy in J
    (limit_counter, mode_zev),             ///< power split: time with the engine off
    (limit_counter, mode_battery_assist),  ///< power split: engine on, battery discharging
    (limit_counter, mode_load_levelling)   ///< power split: engine on, battery charging or idle
  );

  void record(const step_events& e, double dt_s) noexcept {
    if (e.unserved_W > 0.0) trace_missed.hit(e.unserved_W, dt_s, e.unserved_W * dt_s);
    if (e.engine_torque_limited) engine_torque_limit.hit(e.engine_torque_excess_Nm, dt_s);
    if (e.engine_map_extrapolated) engine_map_extrapolated.hit(0.0, dt_s);
    if (e.engine_map_clamped) engine_map_clamped.hit(0.0, dt_s);
    if (e.thesis_fallback) thesis_fallback.hit(0.0, dt_s);
    if (e.fuel_free_output) fuel_free_output.hit(0.0, dt_s);
    if (e.engine_on) engine_on.hit(0.0, dt_s);
    if (e.shifted) shifts.hit(0.0, dt_s);
    if (e.shift_reversal) shift_reversals.hit(0.0, dt_s);
    if (e.motor_torque_limited) motor_torque_limit.hit(e.motor_torque_excess_Nm, dt_s);
    if (e.motor_map_outside) motor_map_outside.hit(0.0, dt_s);
    if (e.motor_efficiency_clipped) motor_efficiency_clipped.hit(0.0, dt_s);
    if (e.battery_power_limited) battery_power_limit.hit(e.battery_shortfall_W, dt_s, e.battery_shortfall_W * dt_s);
    if (e.soc_limited) soc_limit.hit(0.0, dt_s);
    if (e.cvt_not_converged) cvt_not_converged.hit(0.0, dt_s);
    if (e.cvt_ratio_limited) cvt_ratio_limit.hit(0.0, dt_s);
    if (e.cvt_map_outside) cvt_map_outside.hit(0.0, dt_s);
    if (e.engine_speed_violation) engine_speed_violation.hit(0.0, dt_s);
    if (e.mg1_speed_violation) mg1_speed_violation.hit(0.0, dt_s);
    if (e.mg2_speed_violation) mg2_speed_violation.hit(0.0, dt_s);
    if (e.energy_created_W > 0.0) energy_created.hit(e.energy_created_W, dt_s, e.energy_created_W * dt_s);
    if (e.split_mode == 0) mode_zev.hit(0.0, dt_s);
    if (e.split_mode == 1) mode_battery_assist.hit(0.0, dt_s);
    if (e.split_mode == 2) mode_load_levelling.hit(0.0, dt_s);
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
  double engine_output_J = 0.0;       ///< crankshaft energy delivered (positive part)
  double motor_electrical_J = 0.0;    ///< net electrical energy into the traction motor(s)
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
  /// Net electrical energy at the traction motor per mile, Wh/mi (the thesis's EV figure).
  [[nodiscard]] double motor_Wh_per_mi() const noexcept { return motor_electrical_J / 3600.0 / distance_mi(); }
  /// Battery chemical energy drawn per mile, Wh/mi.
  [[nodiscard]] double battery_Wh_per_mi() const noexcept { return -ledger.stored.battery / 3600.0 / distance_mi(); }
  /// Net energy change ratio of SAE J1711: battery energy change / fuel energy.
  [[nodiscard]] double net_energy_change_ratio() const noexcept {
    return fuel_J > 0.0 ? ledger.stored.battery / fuel_J : 0.0;
  }
  [[nodiscard]] double delta_soc() const noexcept { return final_soc - initial_soc; }
  /// Mean engine efficiency: crankshaft energy out / fuel energy in.
  [[nodiscard]] double mean_engine_efficiency() const noexcept {
    return fuel_J > 0.0 ? engine_output_J / fuel_J : 0.0;
  }
};

}  // namespace hevsim
