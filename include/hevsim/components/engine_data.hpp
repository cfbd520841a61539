#pragma once
/// @file
/// Measured engine data as it comes from a file, and its displacement
/// scaling at constant brake mean effective pressure (thesis §4.1).
#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <string>

#include <hevsim/core/error.hpp>

namespace hevsim {

/// A fuel-rate map with its full-load and closed-throttle curves.
/// Orientation: fuel_rate_g_per_s(i, j) at torque_Nm[i], speed_rad_s[j].
struct engine_map_data {
  std::string id;                    ///< e.g. "advisor_fc_si95_saturn_1p9_dohc"
  std::string fuel;                  ///< "gasoline", "diesel", ...
  double displacement_L = 0.0;       ///< > 0
  Eigen::VectorXd speed_rad_s;       ///< map speed axis, rad/s; >= 0, strictly increasing
  Eigen::VectorXd torque_Nm;         ///< map torque axis, N·m (brake torque); strictly increasing
  Eigen::MatrixXd fuel_rate_g_per_s; ///< fuel mass rate, g/s; >= 0
  Eigen::VectorXd curve_speed_rad_s; ///< speed axis of the two curves below, rad/s; strictly increasing
  Eigen::VectorXd max_torque_Nm;     ///< full-load (wide-open-throttle) torque, N·m; > 0
  Eigen::VectorXd closed_throttle_torque_Nm;  ///< motoring torque with fuel cut, N·m; <= 0
  double lhv_J_per_g = 0.0;          ///< lower heating value, J/g; > 0
  double density_g_per_L = 0.0;      ///< fuel density, g/L; > 0
  std::optional<double> idle_speed_rad_s;  ///< if the source gives one
};

/// The same engine at another displacement: torques (axis and curves) and
/// fuel rate scale by disp₂/disp₁, so the efficiency at a scaled point
/// equals the efficiency at the source point.
/// @throws data_error if the target displacement is not positive and finite.
[[nodiscard]] inline engine_map_data scale_displacement(const engine_map_data& src, double displacement_L) {
  if (!(displacement_L > 0.0) || !std::isfinite(displacement_L))
    throw data_error(detail::concat("scale_displacement(", src.id, "): displacement must be positive, is ",
                                    displacement_L, " L"));
  const double k = displacement_L / src.displacement_L;
  engine_map_data d = src;
  d.displacement_L = displacement_L;
  d.torque_Nm *= k;
  d.fuel_rate_g_per_s *= k;
  d.max_torque_Nm *= k;
  d.closed_throttle_torque_Nm *= k;
  return d;
}

}  // namespace hevsim
