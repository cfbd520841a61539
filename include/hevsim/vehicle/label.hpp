#pragma once
/// @file
/// Fuel-economy label figures from dynamometer (unadjusted) results.
///
/// - EPA 2008 onwards (40 CFR 600, the "derived 5-cycle" formulas):
///   city = 1 / (0.003259 + 1.1805 / UDDS_mpg),
///   highway = 1 / (0.001376 + 1.3466 / HWFET_mpg);
/// - EPA 1985–2007: city = 0.90 × UDDS_mpg, highway = 0.78 × HWFET_mpg;
/// - combined: 55 % city, 45 % highway, harmonic (it averages fuel per mile);
/// - electric vehicles: consumption (kWh/mi) divided by 0.7 on both cycles,
///   combined 55/45 arithmetic in kWh/mi (again: energy per mile averages),
///   MPGe = 33.705 kWh/gal ÷ kWh/mi.
/// All inputs are unadjusted test values; every function takes positive,
/// finite inputs (mpg > 0, kWh/mi > 0) and returns positive values.
#include <hevsim/core/units.hpp>

namespace hevsim::label {

/// City label from the unadjusted UDDS fuel economy (2008 formula), mpg.
[[nodiscard]] constexpr double city_2008(double udds_mpg) noexcept { return 1.0 / (0.003259 + 1.1805 / udds_mpg); }
/// Highway label from the unadjusted HWFET fuel economy (2008 formula), mpg.
[[nodiscard]] constexpr double highway_2008(double hwfet_mpg) noexcept { return 1.0 / (0.001376 + 1.3466 / hwfet_mpg); }
/// City label 1985–2007: 90 % of the unadjusted UDDS figure, mpg.
[[nodiscard]] constexpr double city_1985(double udds_mpg) noexcept { return 0.90 * udds_mpg; }
/// Highway label 1985–2007: 78 % of the unadjusted HWFET figure, mpg.
[[nodiscard]] constexpr double highway_1985(double hwfet_mpg) noexcept { return 0.78 * hwfet_mpg; }
/// Combined fuel economy: 55 % city / 45 % highway by distance, so the
/// fuel per mile is averaged (harmonic mean of mpg).
[[nodiscard]] constexpr double combined_mpg(double city_mpg, double highway_mpg) noexcept {
  return 1.0 / (0.55 / city_mpg + 0.45 / highway_mpg);
}
/// Combined consumption, 55/45 by distance, same unit as the inputs (e.g. kWh/mi).
[[nodiscard]] constexpr double combined_consumption(double city, double highway) noexcept {
  return 0.55 * city + 0.45 * highway;
}

/// EPA's electric adjustment: label consumption = test consumption / 0.7.
inline constexpr double ev_adjustment = 0.7;
/// EPA's kWh per gallon of gasoline equivalent for MPGe labels.
inline constexpr double kWh_per_gallon_equivalent = 33.705;

/// Label electric consumption from the unadjusted test value, kWh/mi.
[[nodiscard]] constexpr double ev_label_kWh_per_mi(double unadjusted_kWh_per_mi) noexcept {
  return unadjusted_kWh_per_mi / ev_adjustment;
}
/// MPGe of an electric consumption (kWh/mi at the wall).
[[nodiscard]] constexpr double mpge_of_kWh_per_mi(double kWh_per_mi) noexcept {
  return kWh_per_gallon_equivalent / kWh_per_mi;
}

/// City, highway and combined values of one label method.
struct figures {
  double city = 0.0;
  double highway = 0.0;
  double combined = 0.0;
};

/// Liquid-fuel labels from unadjusted UDDS and HWFET mpg.
struct fuel_label {
  figures unadjusted;  ///< dynamometer values, combined 55/45
  figures epa2008;     ///< 2008-onwards formulas
  figures epa1985;     ///< 1985–2007 factors
};

/// @pre udds_mpg > 0, hwfet_mpg > 0.
[[nodiscard]] constexpr fuel_label fuel_label_from(double udds_mpg, double hwfet_mpg) noexcept {
  fuel_label l;
  l.unadjusted = {udds_mpg, hwfet_mpg, combined_mpg(udds_mpg, hwfet_mpg)};
  const double c8 = city_2008(udds_mpg), h8 = highway_2008(hwfet_mpg);
  l.epa2008 = {c8, h8, combined_mpg(c8, h8)};
  const double c5 = city_1985(udds_mpg), h5 = highway_1985(hwfet_mpg);
  l.epa1985 = {c5, h5, combined_mpg(c5, h5)};
  return l;
}

/// Electric labels from unadjusted UDDS and HWFET consumption at the wall, kWh/mi.
struct electric_label {
  figures unadjusted_kWh_per_mi;
  figures label_kWh_per_mi;  ///< ÷ 0.7
  figures label_mpge;        ///< 33.705 ÷ label kWh/mi
};

/// @pre both consumptions > 0.
[[nodiscard]] constexpr electric_label electric_label_from(double udds_kWh_per_mi, double hwfet_kWh_per_mi) noexcept {
  electric_label l;
  l.unadjusted_kWh_per_mi = {udds_kWh_per_mi, hwfet_kWh_per_mi,
                             combined_consumption(udds_kWh_per_mi, hwfet_kWh_per_mi)};
  const double c = ev_label_kWh_per_mi(udds_kWh_per_mi), h = ev_label_kWh_per_mi(hwfet_kWh_per_mi);
  l.label_kWh_per_mi = {c, h, combined_consumption(c, h)};
  l.label_mpge = {mpge_of_kWh_per_mi(c), mpge_of_kWh_per_mi(h), mpge_of_kWh_per_mi(combined_consumption(c, h))};
  return l;
}

/// Miles per (actual) gallon from a fuel volume over a distance.
/// @pre fuel_L > 0, distance_m > 0.
[[nodiscard]] constexpr double mpg_of(double distance_m, double fuel_L) noexcept {
  return (distance_m / units::mile) / (fuel_L / units::us_gallon);
}

}  // namespace hevsim::label
