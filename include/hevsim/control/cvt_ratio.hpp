#pragma once
/// @file
/// Ratio control for a CVT: the thesis's rule set (§4.4) and a policy that
/// puts the engine on its best-efficiency line for the demanded power; the
/// engine's best-efficiency line (torque by power) and curve (torque by
/// speed) that hybrid managers use too.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

#include <hevsim/components/cvt.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/table.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// The thesis's CVT ratio rules, first match wins, all with the old ratio:
/// lugging (< lug_rpm) and ratio below the maximum → up; over-speed → down;
/// input torque above k·torque_ref and ratio below the maximum → up; ratio
/// below the minimum → up; else down (towards low speed, high load). The
/// step is 0.05, doubled after two consecutive decreases and doubled again
/// after four; the first five moving steps hold the maximum ratio. The
/// ratio is not clamped (it can fall below the minimum for a step).
struct thesis_cvt_ratio {
  double lug_rpm = 800.0;
  double overspeed_rpm = 5000.0;
  double k_torque = 0.8;
  double torque_ref_Nm = 0.0;  ///< largest torque-axis value of the engine map
  double step = 0.05;
  std::size_t hold_steps = 5;

  /// The next ratio from the old one (`s.ratio`) and the input torque at the
  /// old ratio; advances the history.
  [[nodiscard]] double select(const pushbelt_cvt& cvt, cvt_state& s, double wheel_speed,
                              double input_torque_Nm) const noexcept {
    const auto& p = cvt.parameters();
    const std::size_t n = s.moving_steps + 1;  // the printed history length
    double next = p.ratio_max;
    if (n > hold_steps) {
      double inc = step;
      const auto& h = s.history;  // h[0] = previous ratio, h[1] the one before, ...
      if (s.ratio < h[0] && h[0] < h[1]) {
        inc *= 2.0;
        if (h[1] < h[2] && h[2] < h[3]) inc *= 2.0;
      }
      const double rpm = units::to_rpm(cvt.input_speed(s.ratio, wheel_speed));
      const bool below_max = s.ratio < p.ratio_max;
      if (rpm < lug_rpm && below_max) next = s.ratio + inc;
      else if (rpm > overspeed_rpm) next = s.ratio - inc;
      else if (input_torque_Nm > k_torque * torque_ref_Nm && below_max) next = s.ratio + inc;
      else if (s.ratio < p.ratio_min) next = s.ratio + inc;
      else next = s.ratio - inc;
    } else {
      s.ratio = p.ratio_max;
    }
    for (std::size_t k = s.history.size() - 1; k > 0; --k) s.history[k] = s.history[k - 1];
    s.history[0] = s.ratio;
    ++s.moving_steps;
    return next;
  }
};

/// An engine's best-efficiency line: for each crankshaft power, the speed
/// that burns the least fuel within full load, found on a fine speed grid
/// between idle and the map's top speed at construction.
class best_efficiency_line {
 public:
  best_efficiency_line() = default;

  template <class Engine>
  explicit best_efficiency_line(const Engine& engine, int points = 60, int speed_steps = 200) {
    const double w_lo = engine.idle_speed(), w_hi = engine.max_speed();
    double p_max = 0.0;
    for (int j = 0; j <= speed_steps; ++j) {
      const double w = w_lo + (w_hi - w_lo) * j / speed_steps;
      p_max = std::max(p_max, engine.max_torque(w) * w);
    }
    Eigen::VectorXd pw(points), speed(points);
    for (int i = 0; i < points; ++i) {
      const double p = p_max * (i + 1) / points;
      double best_w = w_hi, best_fuel = std::numeric_limits<double>::infinity();
      for (int j = 0; j <= speed_steps; ++j) {
        const double w = w_lo + (w_hi - w_lo) * j / speed_steps;
        const double t = p / w;
        if (t > engine.max_torque(w)) continue;
        const double f = engine.fuel(w, t).fuel_W;
        if (f < best_fuel) {
          best_fuel = f;
          best_w = w;
        }
      }
      pw[i] = p;
      speed[i] = best_w;
    }
    line_ = table1d<linear_interp>("best_efficiency_line", axis("power_W", pw), speed);
    idle_ = w_lo;
    p_max_ = p_max;
  }

  /// Engine speed on the line for a crankshaft power, rad/s (never below idle).
  [[nodiscard]] double speed_for(double power_W) const noexcept {
    if (power_W <= line_.x().front()) return std::max(idle_, line_(line_.x().front()).value);
    return std::max(idle_, line_(power_W).value);
  }
  [[nodiscard]] double max_power_W() const noexcept { return p_max_; }
  [[nodiscard]] double idle_speed() const noexcept { return idle_; }
  [[nodiscard]] const table1d<linear_interp>& table() const noexcept { return line_; }

 private:
  table1d<linear_interp> line_;
  double idle_ = 0.0, p_max_ = 0.0;
};

/// An engine's best-efficiency torque at each speed: the brake torque, within
/// full load, at which it burns the least fuel per unit of work there (the
/// load a manager holds an engine that must turn at the wheels' speed),
/// found on a grid of speeds between idle and the map's top speed and of
/// torques up to full load at construction.
class best_torque_curve {
 public:
  best_torque_curve() = default;

  template <class Engine>
  explicit best_torque_curve(const Engine& engine, int speed_steps = 40, int torque_steps = 100) {
    const double w_lo = engine.idle_speed(), w_hi = engine.max_speed();
    Eigen::VectorXd speed(speed_steps + 1), torque(speed_steps + 1);
    for (int j = 0; j <= speed_steps; ++j) {
      const double w = w_lo + (w_hi - w_lo) * j / speed_steps, t_max = engine.max_torque(w);
      double best_t = t_max, best_eta = 0.0;
      for (int i = 1; i <= torque_steps; ++i) {
        const double t = t_max * i / torque_steps, eta = engine.efficiency(w, t);
        if (eta > best_eta) {
          best_eta = eta;
          best_t = t;
        }
      }
      speed[j] = w;
      torque[j] = best_t;
    }
    curve_ = table1d<linear_interp>("best_torque_curve", axis("speed_rad_s", speed), torque);
  }

  /// Best-efficiency torque at a speed, N·m (held at the grid's ends).
  [[nodiscard]] double torque_at(double speed_rad_s) const noexcept { return curve_(speed_rad_s).value; }
  [[nodiscard]] const table1d<linear_interp>& table() const noexcept { return curve_; }

 private:
  table1d<linear_interp> curve_;
};

/// CVT ratio policy: the ratio that puts the engine on its best-efficiency
/// line for the demanded crankshaft power, within the CVT's ratio range (a
/// limit that binds is reported). When driving, the engine is held at no
/// less than `min_driving_speed_rad_s`: behind a torque converter that is
/// the speed from which the converter locks up, as a CVT calibration keeps
/// the engine where the converter can stay closed instead of slipping at
/// the line's lowest speeds (0, the default, holds no floor).
class best_efficiency_ratio {
 public:
  best_efficiency_ratio() = default;
  /// @throws data_error if the floor is negative or not finite.
  template <class Engine>
  explicit best_efficiency_ratio(const Engine& engine, double min_driving_speed_rad_s = 0.0)
      : line_(engine), min_driving_(min_driving_speed_rad_s) {
    if (!(min_driving_ >= 0.0) || !std::isfinite(min_driving_))
      throw data_error(detail::concat("best_efficiency_ratio: min_driving_speed_rad_s must be finite and >= 0, is ",
                                      min_driving_));
  }

  struct choice {
    double ratio;
    bool limited;  ///< the ratio limits kept the engine off the line
  };
  /// Ratio for a wheel speed and a crankshaft power demand.
  template <class CVT>
  [[nodiscard]] choice select(const CVT& cvt, double wheel_speed, double power_W) const noexcept {
    const auto& p = cvt.parameters();
    const double w_target = power_W > 0.0 ? std::max(line_.speed_for(power_W), min_driving_) : line_.idle_speed();
    double r = w_target / cvt.input_speed(1.0, wheel_speed);
    // The floor is a threshold that the lock-up compares with >=: round-off
    // in speed / ratio · ratio must not leave the engine an ulp or two below it.
    if (power_W > 0.0 && min_driving_ > 0.0)
      for (int k = 0; k < 8 && cvt.input_speed(r, wheel_speed) < min_driving_; ++k) r = std::nextafter(r, HUGE_VAL);
    const double rc = std::clamp(r, p.ratio_min, p.ratio_max);
    return {rc, rc != r};
  }
  [[nodiscard]] const best_efficiency_line& line() const noexcept { return line_; }
  [[nodiscard]] double min_driving_speed() const noexcept { return min_driving_; }

 private:
  best_efficiency_line line_;
  double min_driving_ = 0.0;  ///< rad/s
};

}  // namespace hevsim
