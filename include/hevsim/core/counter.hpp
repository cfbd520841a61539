#pragma once
/// @file
/// `limit_counter`: how often a limit was hit over a run.
#include <algorithm>
#include <cstddef>

namespace hevsim {

/// Counts how often a limit was hit: steps, seconds, the worst excess and
/// the energy it cost (not delivered, or delivered from nowhere).
struct limit_counter {
  std::size_t steps = 0;
  double seconds = 0.0;
  double worst = 0.0;     ///< largest excess seen, in the unit of the limit (W, N·m, ...)
  double energy_J = 0.0;  ///< energy involved, J (e.g. not delivered)

  void hit(double excess, double dt_s, double energy_J_ = 0.0) noexcept {
    ++steps;
    seconds += dt_s;
    worst = std::max(worst, excess);
    energy_J += energy_J_;
  }
};

}  // namespace hevsim
