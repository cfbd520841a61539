#pragma once
/// @file
/// The thesis's efficiency-map look-up (EngLU, thesis-model.md §4.1),
/// reproduced with its defects so that a thesis variant produces the
/// thesis's numbers, and a corrected nearest-cell search beside it.
#include <Eigen/Core>

#include <cstdint>

#include <hevsim/core/units.hpp>

namespace hevsim {

/// Why the thesis look-up did not return a map cell.
enum class thesis_lookup_flag : std::uint8_t {
  none = 0,
  high_torque = 1,  ///< 0.35 fallback (torque above the searched bands)
  low_torque = 2,   ///< 0.02 for T <= 5 N·m in the first row
  low_speed = 3,    ///< 0.02 below 500 rpm
};

struct thesis_lookup_result {
  double efficiency;
  thesis_lookup_flag flag;
};

/// The printed program's look-up over an efficiency map eff(i, j) at
/// (torque[i], speed[j]). With `faithful` the band searches start one index
/// late as printed (a speed between the first and second midpoints reads the
/// last speed column; a torque in that band gets the 0.35 fallback); without
/// it every cell is reachable. Then: < 500 rpm → 0.02; ×1.1 when the largest
/// torque-axis value exceeds 200 N·m (fallbacks included).
[[nodiscard]] inline thesis_lookup_result thesis_efficiency_lookup(const Eigen::VectorXd& torque,
                                                                   const Eigen::VectorXd& speed,
                                                                   const Eigen::MatrixXd& eff, double speed_rad_s,
                                                                   double torque_Nm, bool faithful = true) noexcept {
  const Eigen::Index m = speed.size(), p = torque.size();
  const double rpm = units::to_rpm(speed_rad_s);
  const double top_torque = torque[p - 1];
  // The printed search tests bands k = 3..m-1 (1-based); corrected, k = 2..m-1.
  const Eigen::Index first_band = faithful ? 2 : 1;  // 0-based

  Eigen::Index col = -1;
  const double s_mid0 = 0.5 * (units::to_rpm(speed[0]) + units::to_rpm(speed[1]));
  if (rpm <= s_mid0) {
    col = 0;
  } else {
    for (Eigen::Index k = first_band; k <= m - 2 && col < 0; ++k) {
      const double lo = 0.5 * (units::to_rpm(speed[k - 1]) + units::to_rpm(speed[k]));
      const double hi = 0.5 * (units::to_rpm(speed[k]) + units::to_rpm(speed[k + 1]));
      if (rpm > lo && rpm <= hi) col = k;
    }
    if (col < 0) col = m - 1;
  }

  double eta = -1.0;
  thesis_lookup_flag flag = thesis_lookup_flag::none;
  Eigen::Index row = -1;
  if (torque_Nm <= 0.5 * (torque[0] + torque[1])) {
    row = 0;
    if (torque_Nm <= 5.0) {
      eta = 0.02;
      flag = thesis_lookup_flag::low_torque;
    }
  } else {
    for (Eigen::Index k = first_band; k <= p - 2 && row < 0; ++k) {
      const double lo = 0.5 * (torque[k - 1] + torque[k]);
      const double hi = 0.5 * (torque[k] + torque[k + 1]);
      if (torque_Nm > lo && torque_Nm <= hi) row = k;
    }
    if (row < 0) {
      if (faithful) {
        eta = 0.35;
        flag = thesis_lookup_flag::high_torque;
      }
      row = p - 1;
    }
  }
  if (rpm < 500.0) {
    eta = 0.02;
    flag = thesis_lookup_flag::low_speed;
  }
  if (eta < 0.0) eta = eff(row, col);
  if (top_torque > 200.0) eta *= 1.1;  // the thesis's "compensation for larger engines"
  return {eta, flag};
}

}  // namespace hevsim
