#pragma once
/// @file
/// Road load (thesis §3): the tractive power a vehicle needs at its wheels
/// to follow a speed trace, with the acceleration estimate as a policy.
#include <cmath>
#include <concepts>
#include <cstddef>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>

namespace hevsim {

/// The body a powertrain drives: mass, drag, rolling resistance, wheels.
struct vehicle_body {
  double mass_kg = 0.0;             ///< test mass, kg; > 0
  double drag_coefficient = 0.0;    ///< Cd; >= 0
  double frontal_area_m2 = 0.0;     ///< A, m²; >= 0
  double rolling_coefficient = 0.0; ///< μ (Crr); >= 0
  double wheel_radius_m = 0.33;     ///< rolling radius, m; > 0 (thesis: 0.66 m tyre diameter)
  double air_density = 1.2;         ///< ρ, kg/m³; > 0
  double gravity = 9.81;            ///< g, m/s²; > 0

  /// @throws data_error naming the field and value if a parameter is out of its domain.
  void validate() const {
    auto need = [](bool ok, const char* field, double v) {
      if (!ok) throw data_error(detail::concat("vehicle_body: ", field, " out of range (", v, ")"));
    };
    need(std::isfinite(mass_kg) && mass_kg > 0, "mass_kg", mass_kg);
    need(std::isfinite(drag_coefficient) && drag_coefficient >= 0, "drag_coefficient", drag_coefficient);
    need(std::isfinite(frontal_area_m2) && frontal_area_m2 >= 0, "frontal_area_m2", frontal_area_m2);
    need(std::isfinite(rolling_coefficient) && rolling_coefficient >= 0, "rolling_coefficient", rolling_coefficient);
    need(std::isfinite(wheel_radius_m) && wheel_radius_m > 0, "wheel_radius_m", wheel_radius_m);
    need(std::isfinite(air_density) && air_density > 0, "air_density", air_density);
    need(std::isfinite(gravity) && gravity > 0, "gravity", gravity);
  }
};

/// Acceleration scheme (thesis §3): the fourth-order central difference
/// a = (V[k−2] − 8V[k−1] + 8V[k+1] − V[k+2]) / (12 dt), a one-sided
/// three-point difference at k = 1, and a = 0 at both ends.
struct five_point_acceleration {
  static double at(const drive_cycle& c, std::size_t k) noexcept {
    const auto& v = c.speed_mps;
    const std::size_t n = v.size();
    if (k == 0 || n < 4 || k + 2 >= n) return 0.0;
    if (k == 1) return (-3.0 * v[1] + 4.0 * v[2] - v[3]) / (2.0 * c.dt_s);
    return (v[k - 2] - 8.0 * v[k - 1] + 8.0 * v[k + 1] - v[k + 2]) / (12.0 * c.dt_s);
  }
};

/// Acceleration scheme: plain backward difference a = (V[k] − V[k−1]) / dt,
/// zero at k = 0.
struct backward_difference_acceleration {
  static double at(const drive_cycle& c, std::size_t k) noexcept {
    return k == 0 ? 0.0 : (c.speed_mps[k] - c.speed_mps[k - 1]) / c.dt_s;
  }
};

template <class A>
concept AccelerationScheme = requires(const drive_cycle& c, std::size_t k) {
  { A::at(c, k) } noexcept -> std::convertible_to<double>;
};

/// The wheel-side demand of one step.
struct road_demand {
  double speed_mps;       ///< vehicle speed, m/s
  double accel_mps2;      ///< acceleration estimate, m/s²
  double wheel_speed;     ///< wheel angular speed, rad/s
  double inertia_W;       ///< m·a·V: power into kinetic energy, W
  double aero_W;          ///< ½ρ·Cd·A·V³, W
  double rolling_W;       ///< μ·m·g·cosθ·V, W
  double grade_W;         ///< m·g·sinθ·V: power into potential energy, W
  [[nodiscard]] double wheel_W() const noexcept { return inertia_W + aero_W + rolling_W + grade_W; }
};

/// Road-load demand at sample k of the cycle.
template <AccelerationScheme Accel>
[[nodiscard]] inline road_demand road_load(const vehicle_body& b, const drive_cycle& c, std::size_t k) noexcept {
  const double v = c.speed_mps[k];
  const double a = Accel::at(c, k);
  // cos θ and sin θ from the grade g = tan θ without trigonometry.
  const double g = c.grade_at(k);
  const double cos_t = 1.0 / std::sqrt(1.0 + g * g), sin_t = g * cos_t;
  road_demand d{};
  d.speed_mps = v;
  d.accel_mps2 = a;
  d.wheel_speed = v / b.wheel_radius_m;
  d.inertia_W = b.mass_kg * a * v;
  d.aero_W = 0.5 * b.air_density * b.drag_coefficient * b.frontal_area_m2 * v * v * v;
  d.rolling_W = v > 0.0 ? b.rolling_coefficient * b.mass_kg * b.gravity * cos_t * v : 0.0;
  d.grade_W = b.mass_kg * b.gravity * sin_t * v;
  return d;
}

/// Books the road's part of a step's flows: drag and rolling resistance as
/// sinks, kinetic and potential energy as storage. Every rule set calls it,
/// so the wheel side of every balance is the same.
inline void book_road_load(energy_accounts& f, const road_demand& d) noexcept {
  f.sinks.aero = d.aero_W;
  f.sinks.rolling = d.rolling_W;
  f.stored.kinetic = d.inertia_W;
  f.stored.potential = d.grade_W;
}

}  // namespace hevsim
