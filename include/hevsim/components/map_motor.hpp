#pragma once
/// @file
/// `map_motor`: an electric machine with its controller (motor or
/// generator), from a measured map over shaft speed × torque with both
/// motoring (T·ω > 0) and generating quadrants, and its torque envelopes.
/// Plus the thesis's alternator + rectifier as fixed efficiencies.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <hevsim/components/torque_envelope.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/table.hpp>

namespace hevsim {

/// Measured machine data. Orientation: table(i, j) at torque_Nm[i], speed_rad_s[j].
struct motor_map_data {
  std::string id;
  Eigen::VectorXd speed_rad_s;              ///< strictly increasing (negative: running backwards, as MG1 does)
  Eigen::VectorXd torque_Nm;                ///< strictly increasing; negative rows = generating
  Eigen::MatrixXd efficiency;               ///< motor + controller, (0, 1]
  std::optional<Eigen::MatrixXd> electrical_input_W;  ///< DC power, W (< 0 returned to the bus)
  Eigen::VectorXd curve_speed_rad_s;        ///< speed axis of the envelopes; strictly increasing
  Eigen::VectorXd max_torque_Nm;            ///< continuous motoring envelope, N·m (> 0)
  Eigen::VectorXd max_regen_torque_Nm;      ///< generating envelope, N·m (<= 0)
  double overtorque_factor = 1.0;           ///< intermittent / continuous, >= 1
  std::vector<std::string> assumptions;     ///< what the loader filled in, in words
};

/// Scales a machine's torque by k (the thesis divides the SR218 map's torque
/// axis by 3 for the Prius): torque axis and envelopes × k, electrical power
/// × k, efficiency unchanged at scaled points.
[[nodiscard]] inline motor_map_data scale_torque(motor_map_data m, double k) {
  if (!(k > 0.0) || !std::isfinite(k))
    throw data_error(detail::concat("scale_torque(", m.id, "): factor must be positive, is ", k));
  m.torque_Nm *= k;
  m.max_torque_Nm *= k;
  m.max_regen_torque_Nm *= k;
  if (m.electrical_input_W) *m.electrical_input_W *= k;
  return m;
}

/// One machine operating point.
struct motor_point {
  double mechanical_W;  ///< T·ω at the shaft (> 0 motoring)
  double electrical_W;  ///< at the DC bus (> 0 drawn from the bus)
  double loss_W;        ///< electrical − mechanical (>= 0 on measured data)
  double efficiency;    ///< efficiency used (thesis) or implied (map)
  bool outside_map;     ///< the look-up left the map's axes
  bool clipped;         ///< thesis: efficiency clipped to [0.78, 0.95]
};

/// How the electrical power of a point is found.
/// `measured`: bilinear look-up of the measured electrical-power map (losses
/// at zero torque and zero speed included), or, without one, of the
/// efficiency map with P_e = P_m/η motoring and P_m·η generating.
/// `thesis`: the thesis's look-up of |T| on the motoring rows (nearest cell
/// with its defects, ×1.1 above 200 N·m), η clipped to [0.78, 0.95], and
/// P_e = P_m + |P_m|·(1 − η) (thesis-model.md §4.2).
enum class motor_model { measured, thesis };

class map_motor {
 public:
  /// @throws data_error naming the machine id and field if a table or
  /// envelope is unusable (shape, order, efficiency outside (0, 1]).
  explicit map_motor(motor_map_data d) : d_(std::move(d)) {
    const std::string& id = d_.id;
    const axis t(id + ".torque_Nm", d_.torque_Nm), w(id + ".speed_rad_s", d_.speed_rad_s);
    eff_ = table2d<linear_interp>(id + ".efficiency", t, w, d_.efficiency);
    for (Eigen::Index k = 0; k < d_.efficiency.size(); ++k) {
      const double e = d_.efficiency.data()[k];
      if (!(e > 0.0 && e <= 1.0))
        throw data_error(detail::concat("map_motor '", id, "': efficiency at flat index ", k, " is ", e,
                                        ", outside (0, 1]"));
    }
    if (d_.electrical_input_W) elec_ = table2d<linear_interp>(id + ".electrical_input_W", t, w, *d_.electrical_input_W);
    const axis cw(id + ".curve_speed_rad_s", d_.curve_speed_rad_s);
    max_ = table1d<linear_interp>(id + ".max_torque_Nm", cw, d_.max_torque_Nm);
    regen_ = table1d<linear_interp>(id + ".max_regen_torque_Nm", cw, d_.max_regen_torque_Nm);
    for (Eigen::Index k = 0; k < d_.max_torque_Nm.size(); ++k)
      if (!(d_.max_torque_Nm[k] > 0.0 && d_.max_regen_torque_Nm[k] <= 0.0))
        throw data_error(detail::concat("map_motor '", id, "': at envelope point ", k, " max_torque_Nm must be > 0 and "
                                        "max_regen_torque_Nm <= 0, are ", d_.max_torque_Nm[k], " and ",
                                        d_.max_regen_torque_Nm[k]));
    if (!(d_.overtorque_factor >= 1.0))
      throw data_error(detail::concat("map_motor '", id, "': overtorque_factor must be >= 1, is ", d_.overtorque_factor));
    // The motoring half for the thesis look-up: rows with T > 0.
    Eigen::Index first = 0;
    while (first < d_.torque_Nm.size() && !(d_.torque_Nm[first] > 0.0)) ++first;
    if (d_.torque_Nm.size() - first < 2)
      throw data_error(detail::concat("map_motor '", id, "': needs at least 2 positive-torque rows"));
    pos_torque_ = d_.torque_Nm.tail(d_.torque_Nm.size() - first);
    pos_eff_ = d_.efficiency.bottomRows(d_.torque_Nm.size() - first);
  }

  /// Electrical power at a shaft operating point.
  template <motor_model Model = motor_model::measured>
  [[nodiscard]] motor_point run(double speed_rad_s, double torque_Nm) const noexcept {
    const double pm = speed_rad_s * torque_Nm;
    if constexpr (Model == motor_model::thesis) {
      const thesis_lookup_result r =
          thesis_efficiency_lookup(pos_torque_, d_.speed_rad_s, pos_eff_, speed_rad_s, std::abs(torque_Nm));
      const double eta = std::clamp(r.efficiency, 0.78, 0.95);
      const double pe = pm + std::abs(pm) * (1.0 - eta);
      return {pm, pe, pe - pm, eta, r.flag != thesis_lookup_flag::none, eta != r.efficiency};
    } else {
      const bool out = speed_rad_s < d_.speed_rad_s[0] || speed_rad_s > d_.speed_rad_s[d_.speed_rad_s.size() - 1] ||
                       torque_Nm < d_.torque_Nm[0] || torque_Nm > d_.torque_Nm[d_.torque_Nm.size() - 1];
      if (elec_) {
        // Above the speed axis the table holds its edge: scaling the edge's
        // electrical power by ω/ω_edge holds the edge's efficiency instead, so
        // that no point beyond the data delivers more than it draws.
        const double w_edge = d_.speed_rad_s[d_.speed_rad_s.size() - 1];
        double pe = elec_->operator()(torque_Nm, speed_rad_s).value;
        if (speed_rad_s > w_edge) pe *= speed_rad_s / w_edge;
        const double eta = pm > 0.0 ? pm / pe : (pm < 0.0 && pe < 0.0 ? pe / pm : 0.0);
        return {pm, pe, pe - pm, eta, out, false};
      }
      const double eta = eff_(torque_Nm, speed_rad_s).value;
      const double pe = pm >= 0.0 ? pm / eta : pm * eta;
      return {pm, pe, pe - pm, eta, out, false};
    }
  }

  /// Continuous motoring torque limit at a speed, N·m (> 0).
  [[nodiscard]] double continuous_max_torque(double speed_rad_s) const noexcept { return max_(speed_rad_s).value; }
  /// Intermittent motoring torque limit at a speed, N·m (> 0): the envelope the models enforce.
  [[nodiscard]] double max_torque(double speed_rad_s) const noexcept {
    return max_(speed_rad_s).value * d_.overtorque_factor;
  }
  /// Intermittent generating torque limit at a speed, N·m (< 0).
  [[nodiscard]] double min_torque(double speed_rad_s) const noexcept {
    return regen_(speed_rad_s).value * d_.overtorque_factor;
  }
  /// Both intermittent limits at a speed: min_torque and max_torque, with one
  /// search of the speed axis the two curves share.
  [[nodiscard]] torque_envelope envelope(double speed_rad_s) const noexcept {
    const axis::position at = max_.x().locate(speed_rad_s);
    return {regen_.at(at).value * d_.overtorque_factor, max_.at(at).value * d_.overtorque_factor};
  }
  [[nodiscard]] double max_speed() const noexcept { return d_.speed_rad_s[d_.speed_rad_s.size() - 1]; }
  /// Largest torque-axis value of the map, N·m (the thesis's gearbox reference).
  [[nodiscard]] double map_torque_max() const noexcept { return d_.torque_Nm[d_.torque_Nm.size() - 1]; }
  [[nodiscard]] const motor_map_data& data() const noexcept { return d_; }

 private:
  motor_map_data d_;
  table2d<linear_interp> eff_;
  std::optional<table2d<linear_interp>> elec_;
  table1d<linear_interp> max_, regen_;
  Eigen::VectorXd pos_torque_;
  Eigen::MatrixXd pos_eff_;
};

/// The same machine with its losses × k at every point of its tables, k in
/// (0, 1] (a better machine of the same shape; envelopes unchanged): on the
/// electrical table P_e − P_m, on the efficiency table 1/η − 1 where the point
/// motors (T·ω > 0) and 1 − η where it generates, so that either table gives
/// k times the loss it gave.
/// @throws data_error naming the machine if k is outside (0, 1].
[[nodiscard]] inline motor_map_data scale_losses(motor_map_data m, double k) {
  if (!(k > 0.0 && k <= 1.0))
    throw data_error(detail::concat("scale_losses(", m.id, "): factor must be in (0, 1], is ", k));
  for (Eigen::Index i = 0; i < m.torque_Nm.size(); ++i)
    for (Eigen::Index j = 0; j < m.speed_rad_s.size(); ++j) {
      const double pm = m.torque_Nm[i] * m.speed_rad_s[j];
      double& eta = m.efficiency(i, j);
      eta = pm < 0.0 ? 1.0 - k * (1.0 - eta) : 1.0 / (1.0 + k * (1.0 / eta - 1.0));
      if (m.electrical_input_W) {
        double& pe = (*m.electrical_input_W)(i, j);
        pe = pm + k * (pe - pm);
      }
    }
  return m;
}

/// Peak efficiency of a machine with its controller, over the grid points of
/// its map that lie inside the intermittent envelopes and carry at least 2 %
/// of the largest power among them (below that the ratio of two small
/// numbers says little), motoring or generating, as `run` computes it.
[[nodiscard]] inline double peak_efficiency(const map_motor& m) {
  const motor_map_data& d = m.data();
  const auto inside = [&](double t, double w) {
    const torque_envelope e = m.envelope(w);
    return t <= e.max_Nm && t >= e.min_Nm;
  };
  double p_max = 0.0;
  for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i)
    for (Eigen::Index j = 0; j < d.speed_rad_s.size(); ++j)
      if (inside(d.torque_Nm[i], d.speed_rad_s[j]))
        p_max = std::max(p_max, std::abs(d.torque_Nm[i] * d.speed_rad_s[j]));
  double best = 0.0;
  for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i)
    for (Eigen::Index j = 0; j < d.speed_rad_s.size(); ++j) {
      const double t = d.torque_Nm[i], w = d.speed_rad_s[j];
      if (!inside(t, w) || std::abs(t * w) < 0.02 * p_max) continue;
      best = std::max(best, m.run(w, t).efficiency);
    }
  return best;
}

/// An engine-driven generator as a chain of constant efficiencies (the
/// thesis's alternator 0.98 × coupling 0.98 × rectifier 0.96).
struct fixed_efficiency_generator {
  double alternator = 0.98;  ///< (0, 1]
  double coupling = 0.98;    ///< (0, 1]
  double rectifier = 0.96;   ///< (0, 1]
  [[nodiscard]] constexpr double efficiency() const noexcept { return alternator * coupling * rectifier; }
  /// @throws data_error if an efficiency is outside (0, 1].
  void validate() const {
    const std::pair<const char*, double> parts[] = {{"alternator", alternator}, {"coupling", coupling},
                                                    {"rectifier", rectifier}};
    for (const auto& [name, e] : parts)
      if (!(e > 0.0 && e <= 1.0))
        throw data_error(detail::concat("fixed_efficiency_generator: ", name, " efficiency ", e, " outside (0, 1]"));
  }
};

}  // namespace hevsim
