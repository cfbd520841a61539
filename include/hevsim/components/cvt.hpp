#pragma once
/// @file
/// `pushbelt_cvt`: a push-belt continuously variable transmission with its
/// input gear and final drive, whose loss comes from a measured efficiency
/// table over belt ratio × input torque × input speed (thesis §4.4; data:
/// the Subaru Justy ECVT tested by the University of Maryland, whose
/// efficiency includes its final drive).
///
/// The loss depends on the input torque, which depends on the loss:
/// `solve()` iterates L ← loss(T_in = (P_out + L)/ω_in) to a tolerance with
/// an iteration cap and says whether it converged. For power flowing back
/// from the wheels the loss torque is mirrored (as ADVISOR does).
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <hevsim/core/error.hpp>
#include <hevsim/core/table.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// Measured CVT efficiency: efficiency[(r·nT + i)·nW + j] at belt ratio[r]
/// (increasing), input torque[i], input speed[j].
struct cvt_map_data {
  std::string id;
  Eigen::VectorXd ratio;        ///< belt (pulley) ratio, input/output speed; strictly increasing
  Eigen::VectorXd torque_Nm;    ///< input torque; strictly increasing
  Eigen::VectorXd speed_rad_s;  ///< input speed; strictly increasing
  Eigen::VectorXd efficiency;   ///< flat, (0, 1]
};

/// The ratio and its short history, kept between steps.
struct cvt_state {
  double ratio = 2.6;
  std::array<double, 5> history{};  ///< previous ratios, newest first (thesis step-size rule)
  std::size_t moving_steps = 0;     ///< steps driven so far (the history advances only when moving)
};

/// A CVT loss solve.
struct cvt_flow {
  double input_W = 0.0;  ///< at the input shaft (engine side)
  double loss_W = 0.0;   ///< >= 0
  int iterations = 0;
  bool converged = true;
  bool outside_map = false;
};

class pushbelt_cvt {
 public:
  struct params {
    double final_drive_ratio = 3.84;  ///< thesis; > 0
    double input_gear_ratio = 1.48;   ///< thesis: planetary ahead of the belt; > 0
    double ratio_min = 0.46;          ///< belt ratio limits: 0 < ratio_min < ratio_max, finite
    double ratio_max = 2.6;
    double tolerance_W = 1e-6;        ///< fixed-point stop: |ΔL| below this; > 0
    int max_iterations = 50;          ///< >= 1
  };

  /// @throws data_error naming the map id and field if the table or a
  /// parameter is unusable (shape, axis order, efficiency outside (0, 1]).
  pushbelt_cvt(cvt_map_data d, params p) : d_(std::move(d)), p_(p) {
    for (Eigen::Index k = 0; k < d_.efficiency.size(); ++k)
      if (!(d_.efficiency[k] > 0.0 && d_.efficiency[k] <= 1.0))
        throw data_error(detail::concat("pushbelt_cvt '", d_.id, "': efficiency at flat index ", k, " is ", d_.efficiency[k],
                                        ", outside (0, 1]"));
    eff_ = table3d<linear_interp>(d_.id + ".efficiency", axis(d_.id + ".ratio", d_.ratio),
                                  axis(d_.id + ".torque_Nm", d_.torque_Nm), axis(d_.id + ".speed_rad_s", d_.speed_rad_s),
                                  d_.efficiency);
    auto need = [&](bool ok, const char* f, double v) {
      if (!ok) throw data_error(detail::concat("pushbelt_cvt '", d_.id, "': params.", f, " out of range (", v, ")"));
    };
    need(p_.final_drive_ratio > 0 && std::isfinite(p_.final_drive_ratio), "final_drive_ratio", p_.final_drive_ratio);
    need(p_.input_gear_ratio > 0 && std::isfinite(p_.input_gear_ratio), "input_gear_ratio", p_.input_gear_ratio);
    need(p_.ratio_min > 0 && p_.ratio_min < p_.ratio_max, "ratio_min", p_.ratio_min);
    need(std::isfinite(p_.ratio_max), "ratio_max", p_.ratio_max);
    need(p_.tolerance_W > 0 && std::isfinite(p_.tolerance_W), "tolerance_W", p_.tolerance_W);
    need(p_.max_iterations >= 1, "max_iterations", p_.max_iterations);
  }

  /// Input speed for a belt ratio and wheel speed, rad/s.
  [[nodiscard]] double input_speed(double ratio, double wheel_speed) const noexcept {
    return wheel_speed * p_.final_drive_ratio * p_.input_gear_ratio * ratio;
  }
  /// Efficiency at (ratio, |input torque|, input speed), trilinear, held at the edges.
  [[nodiscard]] sample efficiency(double ratio, double input_torque, double input_speed) const noexcept {
    return eff_(ratio, std::abs(input_torque), input_speed);
  }
  /// Loss at an input operating point, W (mirrored for negative torque).
  [[nodiscard]] double loss_W(double ratio, double input_torque, double input_speed) const noexcept {
    return std::abs(input_torque * input_speed) * (1.0 - efficiency(ratio, input_torque, input_speed).value);
  }

  /// Input power and loss for an output power at a ratio and wheel speed,
  /// by fixed-point iteration from `initial_loss_W`.
  [[nodiscard]] cvt_flow solve(double ratio, double wheel_speed, double output_W, double initial_loss_W = 0.0) const noexcept {
    cvt_flow f;
    const double w = input_speed(ratio, wheel_speed);
    if (!(w > 0.0)) return f;
    // Driving: input = out + L; coasting (out < 0): input = out + L as well
    // (the wheels supply the loss), with the loss at the mirrored torque.
    // Ratio and speed stay put while the loss converges: located once, the
    // iteration searches only the torque axis (the same look-up as loss_W).
    const axis::position at_ratio = eff_.axis0().locate(ratio), at_speed = eff_.axis2().locate(w);
    auto efficiency_at = [&](double t_in) { return eff_.at(at_ratio, eff_.axis1().locate(std::abs(t_in)), at_speed); };
    double loss = initial_loss_W;
    f.converged = false;
    for (int it = 1; it <= p_.max_iterations; ++it) {
      const double t_in = (output_W + loss) / w;
      const double next = std::abs(t_in * w) * (1.0 - efficiency_at(t_in).value);
      f.iterations = it;
      const bool done = std::abs(next - loss) < p_.tolerance_W;
      loss = next;
      if (done) {
        f.converged = true;
        break;
      }
    }
    f.outside_map = efficiency_at((output_W + loss) / w).outside;
    f.loss_W = loss;
    f.input_W = output_W + loss;
    return f;
  }

  [[nodiscard]] const params& parameters() const noexcept { return p_; }
  [[nodiscard]] const cvt_map_data& data() const noexcept { return d_; }

 private:
  cvt_map_data d_;
  params p_;
  table3d<linear_interp> eff_;
};

/// A belt or chain CVT whose loss is a drag torque plus a variator
/// efficiency, the form of spin_mesh_gearbox (CO2MPAS applies its constants
/// for boxes without a converter to CVTs), behind a fixed final drive; the
/// same ratio interface as pushbelt_cvt (input_speed, parameters' ratio
/// range, solve), closed form instead of a map:
///
///     P_in = (P_out / η or P_out · η) + (spin_Nm + spin_Nm_per_rpm · n_in) · ω_in
class drag_cvt {
 public:
  /// Its drag does not scale with the power carried (see composed::driveline).
  static constexpr bool affine_losses = true;

  struct params {
    double final_drive_ratio = 3.5;  ///< > 0
    double input_gear_ratio = 1.0;   ///< > 0
    double ratio_min = 0.4;          ///< variator ratio limits: 0 < ratio_min < ratio_max, finite
    double ratio_max = 2.8;
    double efficiency = 0.98;        ///< variator and gears, (0, 1]
    double spin_Nm = 0.0;            ///< drag at zero speed, N·m; >= 0
    double spin_Nm_per_rpm = 0.0;    ///< drag rise per input rpm, N·m/rpm; >= 0
  };

  /// @throws data_error naming the field and value if a parameter is out of range.
  explicit drag_cvt(params p) : p_(p) {
    auto need = [](bool ok, const char* f, double v) {
      if (!ok || !std::isfinite(v)) throw data_error(detail::concat("drag_cvt: params.", f, " out of range (", v, ")"));
    };
    need(p_.final_drive_ratio > 0, "final_drive_ratio", p_.final_drive_ratio);
    need(p_.input_gear_ratio > 0, "input_gear_ratio", p_.input_gear_ratio);
    need(p_.ratio_min > 0 && p_.ratio_min < p_.ratio_max, "ratio_min", p_.ratio_min);
    need(p_.ratio_max > 0, "ratio_max", p_.ratio_max);
    need(p_.efficiency > 0 && p_.efficiency <= 1.0, "efficiency", p_.efficiency);
    need(p_.spin_Nm >= 0, "spin_Nm", p_.spin_Nm);
    need(p_.spin_Nm_per_rpm >= 0, "spin_Nm_per_rpm", p_.spin_Nm_per_rpm);
  }

  [[nodiscard]] double input_speed(double ratio, double wheel_speed) const noexcept {
    return wheel_speed * p_.final_drive_ratio * p_.input_gear_ratio * ratio;
  }
  /// Input power and loss for an output power at a ratio and wheel speed
  /// (exact: `initial_loss_W` is not needed and ignored).
  [[nodiscard]] cvt_flow solve(double ratio, double wheel_speed, double output_W,
                               double /*initial_loss_W*/ = 0.0) const noexcept {
    cvt_flow f;
    const double w = input_speed(ratio, wheel_speed);
    if (!(w > 0.0)) return f;
    const double drag_W = (p_.spin_Nm + p_.spin_Nm_per_rpm * units::to_rpm(w)) * w;
    f.input_W = (output_W >= 0.0 ? output_W / p_.efficiency : output_W * p_.efficiency) + drag_W;
    f.loss_W = f.input_W - output_W;
    f.iterations = 1;
    return f;
  }
  [[nodiscard]] const params& parameters() const noexcept { return p_; }

 private:
  params p_;
};

}  // namespace hevsim
