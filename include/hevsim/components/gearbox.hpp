#pragma once
/// @file
/// Stepped gearboxes (manual and automatic) with the final drive and
/// differential behind them. Efficiency of gear g is affine in input speed,
/// η_g = slope_g·rpm + intercept_g (the thesis's automatic has a slope, its
/// manual has none), times the final drive's efficiency.
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>

#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// A gearbox with N forward gears (numbered 1..N) and a final drive.
template <std::size_t N>
struct stepped_gearbox {
  static_assert(N >= 1, "a stepped gearbox needs at least one gear");
  static constexpr std::size_t gear_count = N;

  std::array<double, N> ratio{};              ///< input/output speed ratio of each gear; > 0
  std::array<double, N> efficiency_slope{};   ///< per rpm of input speed
  std::array<double, N> efficiency_intercept{};  ///< at 0 rpm
  double final_drive_ratio = 1.0;             ///< > 0
  double final_drive_efficiency = 1.0;        ///< in (0, 1]

  /// Input-shaft speed in gear g for a wheel speed, rad/s.
  [[nodiscard]] constexpr double input_speed(std::size_t g, double wheel_speed) const noexcept {
    return wheel_speed * final_drive_ratio * ratio[g - 1];
  }
  /// Efficiency of gear g alone (without the final drive) at an input speed.
  [[nodiscard]] constexpr double gear_efficiency(std::size_t g, double input_speed_rad_s) const noexcept {
    return efficiency_slope[g - 1] * units::to_rpm(input_speed_rad_s) + efficiency_intercept[g - 1];
  }

  /// @throws data_error naming the field and gear if a value is out of its
  /// domain, or a gear's efficiency leaves (0, 1] between 0 and max_rpm.
  void validate(double max_rpm) const {
    for (std::size_t g = 1; g <= N; ++g) {
      if (!(ratio[g - 1] > 0.0) || !std::isfinite(ratio[g - 1]))
        throw data_error(detail::concat("gearbox: ratio of gear ", g, " must be positive, is ", ratio[g - 1]));
      for (double rpm : {0.0, max_rpm}) {
        const double e = efficiency_slope[g - 1] * rpm + efficiency_intercept[g - 1];
        if (!(e > 0.0 && e <= 1.0))
          throw data_error(detail::concat("gearbox: efficiency of gear ", g, " at ", rpm, " rpm is ", e,
                                          ", outside (0, 1]"));
      }
    }
    if (!(final_drive_ratio > 0.0) || !std::isfinite(final_drive_ratio))
      throw data_error(detail::concat("gearbox: final_drive_ratio must be positive, is ", final_drive_ratio));
    if (!(final_drive_efficiency > 0.0 && final_drive_efficiency <= 1.0))
      throw data_error(detail::concat("gearbox: final_drive_efficiency must be in (0, 1], is ", final_drive_efficiency));
  }
};

template <class G>
concept Gearbox = requires(const G& g, std::size_t gear, double w) {
  { G::gear_count } -> std::convertible_to<std::size_t>;
  { g.input_speed(gear, w) } noexcept -> std::convertible_to<double>;
  { g.gear_efficiency(gear, w) } noexcept -> std::convertible_to<double>;
  { g.final_drive_efficiency } -> std::convertible_to<double>;
};

using manual_gearbox_5 = stepped_gearbox<5>;
using automatic_gearbox_4 = stepped_gearbox<4>;

/// The thesis's 5-speed manual (§4.3): ratios 3.083 … 0.741, gear
/// efficiencies 0.96, 0.96, 0.96, 0.98, 0.955, differential 0.95; final
/// drive 4.8 (3.9 behind a map whose torque axis tops out in 200–250 N·m).
[[nodiscard]] constexpr manual_gearbox_5 thesis_manual_gearbox(double final_drive_ratio = 4.8) noexcept {
  return {{3.083, 1.833, 1.217, 0.888, 0.741}, {0, 0, 0, 0, 0}, {0.96, 0.96, 0.96, 0.98, 0.955}, final_drive_ratio, 0.95};
}

/// The thesis's 4-speed automatic (§4.3): ratios 2.77, 1.54, 1.00, 0.69,
/// efficiency linear in input rpm (torque converter unlocked in 1st only),
/// final drive 4.5, differential 0.95.
[[nodiscard]] constexpr automatic_gearbox_4 thesis_automatic_gearbox() noexcept {
  return {{2.77, 1.54, 1.00, 0.69},
          {4.25e-5, -1.3e-5, -1.85e-5, -2.0e-5},
          {0.61875, 0.9095, 0.93775, 0.92},
          4.5,
          0.95};
}

}  // namespace hevsim
