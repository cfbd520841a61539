#pragma once
/// @file
/// Cold-start fuel models: a factor on fuel power as a function of the
/// engine's running time since a cold start.
#include <cmath>
#include <concepts>

#include <hevsim/core/error.hpp>

namespace hevsim {

/// No cold-start penalty.
struct no_cold_start {
  [[nodiscard]] static constexpr double factor(double /*running_s*/) noexcept { return 1.0; }
};

/// Thesis §4.1: fuel × ((1 − CSP)·t/CST + CSP) while t < CST, i.e. double
/// fuel at key-on decaying linearly to none at 240 s of running.
struct linear_cold_start {
  double initial_factor = 2.0;  ///< CSP, factor at t = 0; >= 1
  double duration_s = 240.0;    ///< CST, s; > 0
  /// @throws data_error naming the field and value if one is out of its domain.
  void validate() const {
    if (!(initial_factor >= 1.0) || !std::isfinite(initial_factor))
      throw data_error(detail::concat("linear_cold_start: initial_factor must be >= 1, is ", initial_factor));
    if (!(duration_s > 0.0) || !std::isfinite(duration_s))
      throw data_error(detail::concat("linear_cold_start: duration_s must be > 0, is ", duration_s));
  }
  [[nodiscard]] constexpr double factor(double running_s) const noexcept {
    return running_s < duration_s ? (1.0 - initial_factor) * running_s / duration_s + initial_factor : 1.0;
  }
};

template <class C>
concept ColdStartModel = requires(const C& c, double t) {
  { c.factor(t) } noexcept -> std::convertible_to<double>;
};

}  // namespace hevsim
