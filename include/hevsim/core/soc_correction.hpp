#pragma once
/// @file
/// State-of-charge correction of hybrid fuel economy: a run that ends with
/// a different SoC than it started has borrowed or banked battery energy.
/// Two methods, both from real runs (never from constants typed in):
/// - `linear_soc_correction`: two runs from different initial SoCs, fuel
///   consumption interpolated linearly to ΔSoC = 0 (SAE J1711, ADVISOR's
///   "linear" method, what the thesis meant to do);
/// - `zero_delta_soc`: adjust the initial SoC until the run ends where it
///   started, |ΔE_battery / E_fuel| below a tolerance (ADVISOR "zero-delta",
///   FASTSim), with the iteration count reported.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <hevsim/core/results.hpp>

namespace hevsim {

struct linear_soc_result {
  run_result a, b;             ///< the two runs
  double fuel_J_per_m = 0.0;   ///< fuel consumption at ΔSoC = 0
  double mpge = 0.0;           ///< fuel economy at ΔSoC = 0
  bool interpolated = false;   ///< ΔSoC = 0 lies between the runs (else extrapolated)
  bool valid = false;          ///< the two runs differ in ΔSoC
  double slope_J_per_m = 0.0;  ///< d(fuel_J/distance_m)/dΔSoC: the line's slope, to correct other runs
};

/// Runs `run(initial_soc)` at `soc_a` and `soc_b` and interpolates the fuel
/// consumption (J/m, linear in ΔSoC) to ΔSoC = 0.
template <class Run>
[[nodiscard]] linear_soc_result linear_soc_correction(Run&& run, double soc_a, double soc_b) {
  linear_soc_result r;
  r.a = run(soc_a);
  r.b = run(soc_b);
  const double xa = r.a.delta_soc(), xb = r.b.delta_soc();
  const double ya = r.a.fuel_J / r.a.distance_m, yb = r.b.fuel_J / r.b.distance_m;
  r.valid = std::abs(xa - xb) > 1e-9;
  if (!r.valid) return r;
  r.slope_J_per_m = (yb - ya) / (xb - xa);
  r.fuel_J_per_m = ya - xa * (yb - ya) / (xb - xa);
  r.interpolated = (xa <= 0.0 && xb >= 0.0) || (xb <= 0.0 && xa >= 0.0);
  const auto& u = r.a.conventions;
  r.mpge = r.fuel_J_per_m > 0.0 ? (1.0 / u.mile_m) / (r.fuel_J_per_m / u.gallon_J) : 0.0;
  return r;
}

struct zero_delta_result {
  run_result run;           ///< the last run
  double initial_soc = 0.0; ///< where it started
  int iterations = 0;       ///< runs made
  double ratio = 0.0;       ///< ΔE_battery / E_fuel of the last run
  bool converged = false;
};

/// Adjusts the initial SoC of `run(initial_soc)` until |ΔE_battery/E_fuel|
/// < `tolerance`: first the fixed point "start where the last run ended",
/// then bisection once the sign of ΔSoC has changed between two starts.
/// Stops after `max_iterations` runs and says whether it converged. A run
/// with no fuel (no fuel converter ever on) cannot be corrected and stops at once.
template <class Run>
[[nodiscard]] zero_delta_result zero_delta_soc(Run&& run, double initial_soc, double tolerance = 0.005,
                                               int max_iterations = 40, double soc_low = 0.05,
                                               double soc_high = 0.95) {
  zero_delta_result z;
  std::optional<double> below, above;  // starts whose ΔSoC was > 0 and < 0
  double s = initial_soc;
  for (int it = 1; it <= max_iterations; ++it) {
    z.run = run(s);
    z.initial_soc = s;
    z.iterations = it;
    if (!(z.run.fuel_J > 0.0)) return z;
    z.ratio = z.run.net_energy_change_ratio();
    if (std::abs(z.ratio) < tolerance) {
      z.converged = true;
      return z;
    }
    const double d = z.run.delta_soc();
    if (d > 0.0) below = s;  // gained charge: start higher
    else above = s;
    if (below && above) s = 0.5 * (*below + *above);
    else s = std::clamp(s + d, soc_low, soc_high);
    if (below && above && std::abs(*below - *above) < 1e-9) return z;
  }
  return z;
}

}  // namespace hevsim
