#pragma once
/// @file
/// `map_engine`: an internal-combustion engine described by a measured
/// fuel-rate map over speed × torque, its full-load (wide-open-throttle)
/// torque curve and its closed-throttle (motoring) curve.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/table.hpp>

namespace hevsim {

/// Fuel use at one operating point.
struct engine_fuel {
  double fuel_W;      ///< fuel power (mass rate × LHV), W; >= 0
  bool extrapolated;  ///< torque below the lowest map row (Willans-line extension)
  bool outside_map;   ///< speed outside the map, or torque above its top row
};

/// An engine from a fuel-rate map. `Lookup` chooses how the map is read
/// (linear_interp: bilinear; nearest_cell: value of the nearest grid point).
///
/// Below the lowest torque row the fuel rate is extended linearly in torque
/// (the Willans line: at fixed speed, fuel rate is close to affine in brake
/// torque) down to zero torque, which gives no-load and idle fuel from the
/// engine's own data; between zero torque and the closed-throttle torque it
/// falls linearly to nothing (fuel cut). Above the top row the same linear extension
/// applies; outside the speed range the map is held at its edge. Both are
/// beyond the data, and the look-up says so (`outside_map`).
template <LookupPolicy Lookup = linear_interp>
class map_engine {
 public:
  /// Parameters beyond the map.
  struct params {
    double idle_speed_rad_s = 0.0;  ///< idle speed, rad/s; > 0
  };

  /// @throws data_error if the map, curves or fuel properties are unusable
  /// (names the engine id and the field).
  map_engine(engine_map_data data, params p) : data_(std::move(data)), p_(p) {
    const std::string& id = data_.id;
    auto need = [&](bool ok, const char* what, double v) {
      if (!ok) throw data_error(detail::concat("map_engine '", id, "': ", what, " (", v, ")"));
    };
    need(data_.displacement_L > 0.0 && std::isfinite(data_.displacement_L), "displacement_L must be positive",
         data_.displacement_L);
    need(data_.lhv_J_per_g > 0.0 && std::isfinite(data_.lhv_J_per_g), "fuel_lhv_J_per_g must be positive",
         data_.lhv_J_per_g);
    need(data_.density_g_per_L > 0.0 && std::isfinite(data_.density_g_per_L),
         "fuel_density_g_per_L must be positive", data_.density_g_per_L);
    need(p_.idle_speed_rad_s > 0.0 && std::isfinite(p_.idle_speed_rad_s), "params.idle_speed_rad_s must be positive",
         p_.idle_speed_rad_s);
    for (Eigen::Index k = 0; k < data_.fuel_rate_g_per_s.size(); ++k)
      need(data_.fuel_rate_g_per_s.data()[k] >= 0.0, "fuel_rate_g_per_s must be >= 0, flat index has",
           data_.fuel_rate_g_per_s.data()[k]);
    for (Eigen::Index k = 0; k < data_.speed_rad_s.size(); ++k)
      need(data_.speed_rad_s[k] >= 0.0, "speed_rad_s must be >= 0, a point is", data_.speed_rad_s[k]);
    need(data_.torque_Nm.size() >= 2 && data_.torque_Nm[0] > 0.0, "torque axis must start above 0 N·m, starts at",
         data_.torque_Nm.size() ? data_.torque_Nm[0] : 0.0);

    if (data_.closed_throttle_torque_Nm.size() == 0)
      throw data_error(detail::concat("map_engine '", id, "': no closed_throttle_torque_Nm (the map has no motoring ",
                                      "data; supply a curve, e.g. with willans_closed_throttle)"));
    fuel_ = table2d<Lookup>(id + ".fuel_rate_g_per_s", axis(id + ".torque_Nm", data_.torque_Nm, extrapolation::linear),
                            axis(id + ".speed_rad_s", data_.speed_rad_s, extrapolation::clamp),
                            data_.fuel_rate_g_per_s);
    const axis curve_speed(id + ".curve_speed_rad_s", data_.curve_speed_rad_s);
    wot_ = table1d<linear_interp>(id + ".max_torque_Nm", curve_speed, data_.max_torque_Nm);
    closed_ = table1d<linear_interp>(id + ".closed_throttle_torque_Nm", curve_speed, data_.closed_throttle_torque_Nm);
    for (Eigen::Index k = 0; k < data_.max_torque_Nm.size(); ++k) {
      need(data_.max_torque_Nm[k] > 0.0, "max_torque_Nm must be positive, a point is", data_.max_torque_Nm[k]);
      need(data_.closed_throttle_torque_Nm[k] <= 0.0, "closed_throttle_torque_Nm must be <= 0, a point is",
           data_.closed_throttle_torque_Nm[k]);
    }

    // Efficiency on the map grid, η = T·ω / (ṁ·LHV), for the thesis look-up.
    const Eigen::Index nt = data_.torque_Nm.size(), ns = data_.speed_rad_s.size();
    eff_.resize(nt, ns);
    for (Eigen::Index i = 0; i < nt; ++i)
      for (Eigen::Index j = 0; j < ns; ++j) {
        const double fuel_W = data_.fuel_rate_g_per_s(i, j) * data_.lhv_J_per_g;
        eff_(i, j) = fuel_W > 0.0 ? data_.torque_Nm[i] * data_.speed_rad_s[j] / fuel_W : 0.0;
      }
  }

  /// Fuel power at a crankshaft operating point (speed rad/s, brake torque N·m).
  /// Below zero torque (the wheels drive the engine) fuel falls linearly
  /// from its no-load value at 0 N·m to nothing at the closed-throttle
  /// torque, so fuel is continuous down to the fuel cut.
  [[nodiscard]] engine_fuel fuel(double speed_rad_s, double torque_Nm) const noexcept {
    if (torque_Nm < 0.0) {
      const double t_ct = closed_(speed_rad_s).value;
      if (torque_Nm <= t_ct) return {0.0, false, false};
      const engine_fuel no_load = fuel(speed_rad_s, 0.0);
      return {no_load.fuel_W * (torque_Nm - t_ct) / -t_ct, no_load.extrapolated, no_load.outside_map};
    }
    const sample s = fuel_(torque_Nm, speed_rad_s);
    const bool below = torque_Nm < data_.torque_Nm[0];
    const bool speed_out = speed_rad_s < data_.speed_rad_s[0] || speed_rad_s > data_.speed_rad_s[data_.speed_rad_s.size() - 1];
    const bool above = torque_Nm > data_.torque_Nm[data_.torque_Nm.size() - 1];
    return {std::max(0.0, s.value) * data_.lhv_J_per_g, below && !speed_out, speed_out || above};
  }

  /// Brake efficiency η = T·ω / fuel power at an operating point (0 where no fuel).
  [[nodiscard]] double efficiency(double speed_rad_s, double torque_Nm) const noexcept {
    const double f = fuel(speed_rad_s, torque_Nm).fuel_W;
    return f > 0.0 ? torque_Nm * speed_rad_s / f : 0.0;
  }

  /// The thesis's look-up of the efficiency map (see thesis_efficiency_lookup).
  [[nodiscard]] thesis_lookup_result thesis_efficiency(double speed_rad_s, double torque_Nm,
                                                       bool faithful = true) const noexcept {
    return thesis_efficiency_lookup(data_.torque_Nm, data_.speed_rad_s, eff_, speed_rad_s, torque_Nm, faithful);
  }

  /// Full-load torque at a speed, N·m (held at the curve's ends).
  [[nodiscard]] double max_torque(double speed_rad_s) const noexcept { return wot_(speed_rad_s).value; }
  /// Motoring torque with the fuel cut at a speed, N·m (<= 0).
  [[nodiscard]] double closed_throttle_torque(double speed_rad_s) const noexcept {
    return closed_(speed_rad_s).value;
  }

  [[nodiscard]] double idle_speed() const noexcept { return p_.idle_speed_rad_s; }
  [[nodiscard]] double max_speed() const noexcept { return data_.speed_rad_s[data_.speed_rad_s.size() - 1]; }
  /// Largest torque-axis value of the map, N·m (the thesis's shift reference).
  [[nodiscard]] double map_torque_max() const noexcept { return data_.torque_Nm[data_.torque_Nm.size() - 1]; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return data_.lhv_J_per_g * data_.density_g_per_L; }
  [[nodiscard]] const engine_map_data& data() const noexcept { return data_; }
  /// Efficiency on the map grid, eff(i, j) at (torque[i], speed[j]).
  [[nodiscard]] const Eigen::MatrixXd& efficiency_grid() const noexcept { return eff_; }

 private:
  engine_map_data data_;
  params p_;
  table2d<Lookup> fuel_;
  table1d<linear_interp> wot_;
  table1d<linear_interp> closed_;
  Eigen::MatrixXd eff_;
};

/// The same engine with its brake mean effective pressure raised (k > 1) or
/// lowered (k < 1) at the same displacement and speeds: a more or less
/// highly rated engine of the same size. The indicated torque T + T_f(ω)
/// and the fuel rate scale by k, the friction torque T_f(ω) (the map's
/// closed-throttle torque, negated) stays the displacement's: the result
/// burns k × the source's fuel at (ω, (T + T_f)/k − T_f). Torque axis ×
/// k; full load k·(T_max + T_f) − T_f; closed-throttle torque unchanged.
/// @throws data_error naming the map if k is not positive and finite.
template <class Lookup>
[[nodiscard]] engine_map_data scale_bmep(const map_engine<Lookup>& src, double k) {
  const engine_map_data& d = src.data();
  if (!(k > 0.0) || !std::isfinite(k))
    throw data_error(detail::concat("scale_bmep(", d.id, "): factor must be positive, is ", k));
  engine_map_data out = d;
  out.torque_Nm = d.torque_Nm * k;
  for (Eigen::Index j = 0; j < d.speed_rad_s.size(); ++j) {
    const double w = d.speed_rad_s[j], t_f = -src.closed_throttle_torque(w);
    for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i) {
      const double t_src = (out.torque_Nm[i] + t_f) / k - t_f;
      out.fuel_rate_g_per_s(i, j) = k * src.fuel(w, t_src).fuel_W / d.lhv_J_per_g;
    }
  }
  for (Eigen::Index c = 0; c < d.curve_speed_rad_s.size(); ++c) {
    const double t_f = -d.closed_throttle_torque_Nm[c];
    out.max_torque_Nm[c] = k * (d.max_torque_Nm[c] + t_f) - t_f;
  }
  return out;
}

/// Peak brake efficiency of an engine over the grid points of its map at or
/// below full load.
template <class Lookup>
[[nodiscard]] double peak_brake_efficiency(const map_engine<Lookup>& e) noexcept {
  const engine_map_data& d = e.data();
  double best = 0.0;
  for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i)
    for (Eigen::Index j = 0; j < d.speed_rad_s.size(); ++j)
      if (d.torque_Nm[i] <= e.max_torque(d.speed_rad_s[j])) best = std::max(best, e.efficiency_grid()(i, j));
  return best;
}

}  // namespace hevsim
