#pragma once
/// @file
/// The label test of a built vehicle: a UDDS run and a HWFET run (both hot,
/// no cold-start weighting), turned into unadjusted and label figures.
/// EPA's city figure comes from the FTP-75 (the UDDS from a cold start, then
/// its first 505 s again hot after a 10-min soak; the cold and hot halves
/// weighted 0.43 / 0.57); hot runs only leave out the cold-start fuel, so
/// the city figures here are high by that much (about 4 % of the unadjusted
/// city mpg of a conventional car with the thesis's cold-start model).
/// Hybrids are SoC-corrected by the linear two-run method (SAE J1711) from
/// the builder's two starting SoCs; battery EVs report the battery energy
/// drawn divided by the charger efficiency (energy at the wall).
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/soc_correction.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/vehicle/builder.hpp>
#include <hevsim/vehicle/label.hpp>

namespace hevsim::vehicle {

/// One cycle of the label test.
struct label_cycle_run {
  run_result run;                        ///< the run (hybrids: the first SoC-correction start)
  std::optional<linear_soc_result> soc;  ///< hybrids: both runs and the corrected consumption
  double unadjusted = 0.0;               ///< mpg (actual fuel gallons), or kWh/mi at the wall for EVs
};

/// A vehicle's label figures with everything they came from.
struct vehicle_label {
  bool electric = false;
  label_cycle_run udds, hwfet;
  label::fuel_label fuel{};              ///< when !electric
  label::electric_label ev{};            ///< when electric
  std::vector<std::string> assumptions;  ///< the builder's
};

namespace detail {
template <class PT>
label_cycle_run label_cycle(const PT& pt, const built_vehicle& b, const drive_cycle& c) {
  label_cycle_run out;
  if constexpr (std::is_same_v<PT, electric_car>) {
    out.run = simulate(pt, c);
    out.unadjusted =
        -out.run.ledger.stored.battery / units::kWh / (out.run.distance_m / units::mile) / b.charger_efficiency;
  } else if constexpr (requires { pt.with_initial_soc(0.5); }) {
    auto run_from = [&](double soc) { return simulate(pt.with_initial_soc(soc), c); };
    out.soc = linear_soc_correction(run_from, b.soc_start_a, b.soc_start_b);
    out.run = out.soc->a;
    // Corrected fuel energy per metre → actual fuel volume → mpg.
    const double fuel_J_per_m = out.soc->valid ? out.soc->fuel_J_per_m : out.run.fuel_J / out.run.distance_m;
    const double L_per_m = fuel_J_per_m / pt.fuel_J_per_L();
    out.unadjusted = units::us_gallon / (L_per_m * units::mile);
  } else {
    out.run = simulate(pt, c);
    out.unadjusted = label::mpg_of(out.run.distance_m, out.run.fuel_L);
  }
  return out;
}
}  // namespace detail

/// Runs the label test of a built vehicle on the given UDDS and HWFET traces.
[[nodiscard]] inline vehicle_label run_label(const built_vehicle& b, const drive_cycle& udds,
                                             const drive_cycle& hwfet) {
  vehicle_label l;
  l.assumptions = b.assumptions;
  std::visit(
      [&](const auto& pt) {
        l.electric = std::is_same_v<std::decay_t<decltype(pt)>, electric_car>;
        l.udds = detail::label_cycle(pt, b, udds);
        l.hwfet = detail::label_cycle(pt, b, hwfet);
      },
      b.powertrain);
  if (l.electric)
    l.ev = label::electric_label_from(l.udds.unadjusted, l.hwfet.unadjusted);
  else
    l.fuel = label::fuel_label_from(l.udds.unadjusted, l.hwfet.unadjusted);
  return l;
}

}  // namespace hevsim::vehicle
