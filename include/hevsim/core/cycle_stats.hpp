#pragma once
/// @file
/// Drive-cycle statistics (thesis Table 3.1.1.1): how much of a trace is
/// spent idling, accelerating, decelerating and cruising, and its speed and
/// acceleration extremes.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>

namespace hevsim {

/// Where one sample counts as idle, accelerating or decelerating.
struct cycle_stats_thresholds {
  double idle_speed_mps = 0.01;  ///< below this the vehicle is idling; > 0
  double accel_mps2 = 0.1;       ///< |a| above this is accelerating / decelerating; > 0
};

/// Shares are fractions of all samples (they sum to 1); the acceleration of
/// sample k is the backward difference (V[k] − V[k−1]) / dt, 0 at k = 0.
struct cycle_stats {
  std::size_t samples = 0;
  double idle = 0.0;          ///< V < idle_speed
  double accelerating = 0.0;  ///< moving and a > accel threshold
  double decelerating = 0.0;  ///< moving and a < −accel threshold
  double cruising = 0.0;      ///< moving, |a| within the threshold
  double mean_speed_mps = 0.0;          ///< over every sample, idle included
  double mean_running_speed_mps = 0.0;  ///< over the moving samples
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  double max_decel_mps2 = 0.0;  ///< largest deceleration, as a positive number
};

/// @throws data_error if the cycle is invalid or empty, or a threshold is not positive.
[[nodiscard]] inline cycle_stats statistics(const drive_cycle& c, const cycle_stats_thresholds& t = {}) {
  c.validate();
  if (c.size() == 0) throw data_error(detail::concat("statistics: cycle '", c.name, "' has no samples"));
  if (!(t.idle_speed_mps > 0.0) || !(t.accel_mps2 > 0.0))
    throw data_error(detail::concat("statistics: thresholds must be positive (idle_speed_mps ", t.idle_speed_mps,
                                    ", accel_mps2 ", t.accel_mps2, ")"));
  cycle_stats s;
  s.samples = c.size();
  std::size_t idle = 0, acc = 0, dec = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double v = c.speed_mps[k];
    const double a = k == 0 ? 0.0 : (v - c.speed_mps[k - 1]) / c.dt_s;
    sum += v;
    s.max_speed_mps = std::max(s.max_speed_mps, v);
    s.max_accel_mps2 = std::max(s.max_accel_mps2, a);
    s.max_decel_mps2 = std::max(s.max_decel_mps2, -a);
    if (v < t.idle_speed_mps) ++idle;
    else if (a > t.accel_mps2) ++acc;
    else if (a < -t.accel_mps2) ++dec;
  }
  const auto n = static_cast<double>(s.samples);
  s.idle = static_cast<double>(idle) / n;
  s.accelerating = static_cast<double>(acc) / n;
  s.decelerating = static_cast<double>(dec) / n;
  s.cruising = static_cast<double>(s.samples - idle - acc - dec) / n;
  s.mean_speed_mps = sum / n;
  s.mean_running_speed_mps = idle == s.samples ? 0.0 : sum / static_cast<double>(s.samples - idle);
  return s;
}

}  // namespace hevsim
