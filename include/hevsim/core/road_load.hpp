#pragma once
/// @file
/// Road load (thesis §3): the tractive power a vehicle needs at its wheels
/// to follow a speed trace, with the acceleration estimate as a policy.
#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>

namespace hevsim {

/// Road load as a coast-down (EPA "target") curve F(V) = A + B·V + C·V², in SI.
/// A stands for the speed-independent part (mostly tyre rolling resistance),
/// C for the quadratic part (mostly aerodynamic drag), B for what grows
/// linearly with speed (tyre and driveline spin losses).
struct coastdown_coefficients {
  double a_N = 0.0;           ///< A, N; >= 0
  double b_N_per_mps = 0.0;   ///< B, N/(m/s); finite (published B values can be slightly negative)
  double c_N_per_mps2 = 0.0;  ///< C, N/(m/s)²; >= 0

  /// From the EPA's published units: A in lbf, B in lbf/mph, C in lbf/mph².
  [[nodiscard]] static constexpr coastdown_coefficients from_lbf_mph(double a_lbf, double b_lbf_per_mph,
                                                                     double c_lbf_per_mph2) noexcept {
    constexpr double lbf = 4.4482216152605;  // N
    constexpr double mph = 0.44704;          // m/s
    return {a_lbf * lbf, b_lbf_per_mph * lbf / mph, c_lbf_per_mph2 * lbf / (mph * mph)};
  }
  /// Road-load force at speed V (m/s) on the level, N.
  [[nodiscard]] constexpr double force_N(double v_mps) const noexcept {
    return a_N + b_N_per_mps * v_mps + c_N_per_mps2 * v_mps * v_mps;
  }
  bool operator==(const coastdown_coefficients&) const = default;
};

/// The body a powertrain drives: mass, drag, rolling resistance, wheels.
/// Road load is either Cd·A and Crr (the default) or, when `coastdown` is
/// set, the A/B/C curve, which then replaces Cd, A and Crr.
struct vehicle_body {
  double mass_kg = 0.0;             ///< test mass, kg; > 0
  double drag_coefficient = 0.0;    ///< Cd; >= 0
  double frontal_area_m2 = 0.0;     ///< A, m²; >= 0
  double rolling_coefficient = 0.0; ///< μ (Crr); >= 0
  double wheel_radius_m = 0.33;     ///< rolling radius, m; > 0 (thesis: 0.66 m tyre diameter)
  double air_density = 1.2;         ///< ρ, kg/m³; > 0
  double gravity = 9.81;            ///< g, m/s²; > 0
  /// A/B/C road load; when set, drag_coefficient, frontal_area_m2 and
  /// rolling_coefficient are not used.
  std::optional<coastdown_coefficients> coastdown{};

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
    if (coastdown) {
      need(std::isfinite(coastdown->a_N) && coastdown->a_N >= 0, "coastdown.a_N", coastdown->a_N);
      need(std::isfinite(coastdown->b_N_per_mps), "coastdown.b_N_per_mps", coastdown->b_N_per_mps);
      need(std::isfinite(coastdown->c_N_per_mps2) && coastdown->c_N_per_mps2 >= 0, "coastdown.c_N_per_mps2",
           coastdown->c_N_per_mps2);
      // A negative B (a coast-down fit's correction) is allowed while the
      // whole force stays positive at every speed: B² < 4·A·C.
      const double a = coastdown->a_N, b = coastdown->b_N_per_mps, c = coastdown->c_N_per_mps2;
      if (b < 0.0 && !(b * b < 4.0 * a * c))
        throw data_error(detail::concat("vehicle_body: coastdown A + B·V + C·V² (A ", a, " N, B ", b, " N/(m/s), C ", c,
                                        " N/(m/s)²) is negative at some speed: B² >= 4·A·C"));
    }
  }
  /// Equal bodies give equal road loads (a prepared cycle is checked by it).
  bool operator==(const vehicle_body&) const = default;
};

/// The A/B/C curve of a Cd·A/Crr body: A = Crr·m·g, B = 0, C = ½·ρ·Cd·A.
[[nodiscard]] inline coastdown_coefficients coastdown_of(const vehicle_body& b) noexcept {
  return {b.rolling_coefficient * b.mass_kg * b.gravity, 0.0,
          0.5 * b.air_density * b.drag_coefficient * b.frontal_area_m2};
}

/// Cd·A and Crr that match an A/B/C curve's A and C terms.
struct drag_and_rolling {
  double drag_area_m2;          ///< Cd·A = 2C/ρ, m²
  double rolling_coefficient;   ///< Crr = A/(m·g)
  double dropped_b_N_per_mps;   ///< B: the Cd·A/Crr form has no linear term, so it is left out (and reported here)
};

/// Crr = A/(m·g), Cd·A = 2C/ρ. B has no Cd·A/Crr counterpart and is dropped;
/// the caller sees it in `dropped_b_N_per_mps` (at speed V it is a force B·V
/// the converted body no longer has). Mass, ρ and g are those of `b`.
[[nodiscard]] inline drag_and_rolling drag_and_rolling_of(const coastdown_coefficients& c,
                                                          const vehicle_body& b) noexcept {
  return {2.0 * c.c_N_per_mps2 / b.air_density, c.a_N / (b.mass_kg * b.gravity), c.b_N_per_mps};
}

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
  double aero_W;          ///< ½ρ·Cd·A·V³, or C·V³ with A/B/C road load, W
  double rolling_W;       ///< μ·m·g·cosθ·V, or (A·cosθ + B·V)·V with A/B/C road load, W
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
  if (b.coastdown) {
    // A scales with the normal force like Crr does; B·V is a speed-dependent
    // tyre and driveline loss, so it is booked with rolling resistance.
    const coastdown_coefficients& r = *b.coastdown;
    const double bv = r.b_N_per_mps * v;
    if (bv >= 0.0) {
      d.aero_W = r.c_N_per_mps2 * v * v * v;
      d.rolling_W = v > 0.0 ? (r.a_N * cos_t + bv) * v : 0.0;
    } else {
      // A negative B is no force of its own but a fit's correction of the
      // other two: it is shared out in proportion to A and C·V², so that
      // neither account turns negative while the whole force is positive.
      const double a_N = r.a_N * cos_t, cv2 = r.c_N_per_mps2 * v * v;
      const double share = (a_N + bv + cv2) / (a_N + cv2);
      d.aero_W = cv2 * share * v;
      d.rolling_W = a_N * share * v;
    }
  } else {
    d.aero_W = 0.5 * b.air_density * b.drag_coefficient * b.frontal_area_m2 * v * v * v;
    d.rolling_W = v > 0.0 ? b.rolling_coefficient * b.mass_kg * b.gravity * cos_t * v : 0.0;
  }
  d.grade_W = b.mass_kg * b.gravity * sin_t * v;
  return d;
}

/// Books the road's part of a step's flows: drag and rolling resistance as
/// sinks, kinetic and potential energy as storage. Every rule set calls it,
/// so the wheel side of every balance is the same. With A/B/C road load the
/// C term is `aero` and the A and B terms are `rolling`.
inline void book_road_load(energy_accounts& f, const road_demand& d) noexcept {
  f.sinks.aero = d.aero_W;
  f.sinks.rolling = d.rolling_W;
  f.stored.kinetic = d.inertia_W;
  f.stored.potential = d.grade_W;
}

}  // namespace hevsim
