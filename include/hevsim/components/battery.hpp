#pragma once
/// @file
/// Batteries behind one concept: an open-circuit voltage in series with an
/// internal resistance (the "Rint" equivalent circuit). `thesis_battery` is
/// the thesis's lead-acid pack (§4.6: linear OCV in SoC, resistance ×2
/// charging, ×3 charging above 80 % SoC); `rint_battery` is driven by
/// measured per-module tables (OCV and charge/discharge resistance over
/// SoC), built up into a pack of modules in series and parallel strings.
///
/// For a terminal power demand P (W, > 0 discharging) the current solves
/// P = I·(Voc − I·R): I = (Voc − √(Voc² − 4RP)) / 2R. A demand beyond what
/// the pack can deliver (Voc²/4R, or less where the voltage limit binds)
/// is limited to that maximum and reported, never a complex-root current;
/// so are charge demands beyond the upper voltage limit and SoC bounds.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <utility>

#include <hevsim/core/error.hpp>
#include <hevsim/core/table.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// The pack's state between steps.
struct battery_state {
  double soc = 0.7;  ///< state of charge, fraction of capacity; [0, 1]
};

/// One battery step.
struct battery_output {
  double demand_W = 0.0;    ///< terminal power asked for (> 0 discharging)
  double terminal_W = 0.0;  ///< terminal power delivered (= demand unless limited)
  double current_A = 0.0;   ///< > 0 discharging
  double terminal_V = 0.0;
  double ocv_V = 0.0;       ///< open-circuit ("chemical") voltage
  double resistance_ohm = 0.0;
  double loss_W = 0.0;      ///< I²R plus coulombic loss when charging
  double chemical_W = 0.0;  ///< power drawn from (> 0) or put into (< 0) chemical storage
  bool power_limited = false;  ///< demand beyond the deliverable or acceptable power
  bool soc_limited = false;    ///< the step would leave the SoC window
};

/// A battery: turns a terminal power demand into current, voltage and loss.
/// Laws: terminal_W = chemical_W − loss_W; discharging lowers SoC, charging
/// raises it; zero demand holds SoC; |terminal_W| <= |demand_W|.
template <class B>
concept Battery = requires(const B& b, battery_state& s, double p, double dt) {
  { b.step(s, p, dt) } noexcept -> std::same_as<battery_output>;
  { b.max_discharge_W(s) } noexcept -> std::convertible_to<double>;
  { b.nominal_voltage() } noexcept -> std::convertible_to<double>;
  { b.capacity_Ah() } noexcept -> std::convertible_to<double>;
};

namespace detail {
/// Solves the Rint circuit for a terminal demand within [p_min, p_max]
/// (p_min < 0 < p_max) and updates the SoC; the shared core of every model.
inline battery_output rint_step(battery_state& s, double demand_W, double dt, double voc, double r_dis, double r_chg,
                                double p_max, double p_min, double capacity_Ah, double coulombic_eff, double soc_min,
                                double soc_max) noexcept {
  battery_output o;
  o.demand_W = demand_W;
  o.ocv_V = voc;
  double p = demand_W;
  if (p > p_max) {
    p = p_max;
    o.power_limited = true;
  } else if (p < p_min) {
    p = p_min;
    o.power_limited = true;
  }
  const double r = p >= 0.0 ? r_dis : r_chg;
  auto current_for = [&](double pw) {
    const double disc = std::max(0.0, voc * voc - 4.0 * r * pw);  // >= 0 by the limits above
    return (voc - std::sqrt(disc)) / (2.0 * r);
  };
  double i = current_for(p);
  // SoC window: charge moved this step, with the coulombic efficiency on charge.
  auto soc_after = [&](double cur) {
    const double ah = (cur >= 0.0 ? cur : cur * coulombic_eff) * dt / units::Ah;
    return s.soc - ah / capacity_Ah;
  };
  double soc_new = soc_after(i);
  if (soc_new < soc_min || soc_new > soc_max) {
    // Deliver only what keeps the SoC inside the window: the current that
    // lands exactly on the bound, and the power that goes with it.
    const double bound = soc_new < soc_min ? soc_min : soc_max;
    const double ah = (s.soc - bound) * capacity_Ah;
    double cur = ah * units::Ah / dt;
    if (cur < 0.0) cur /= coulombic_eff;
    i = cur;
    p = i * (voc - i * r);
    soc_new = bound;
    o.soc_limited = true;
  }
  o.current_A = i;
  o.resistance_ohm = r;
  o.terminal_W = p;
  o.terminal_V = voc - i * r;
  o.chemical_W = i >= 0.0 ? i * voc : i * coulombic_eff * voc;
  o.loss_W = o.chemical_W - p;
  s.soc = soc_new;
  return o;
}
}  // namespace detail

/// The thesis's lead-acid pack (thesis-model.md §4.6).
class thesis_battery {
 public:
  struct params {
    double nominal_V = 324.0;       ///< > 0
    double capacity_Ah = 13.0;      ///< > 0
    double resistance_ohm = 0.52;   ///< discharge resistance, Ω; > 0
    double charge_factor = 2.0;     ///< R × this when charging; > 0
    double high_soc_charge_factor = 3.0;  ///< R × this when charging above high_soc; > 0
    double high_soc = 0.8;          ///< [0, 1]
    double soc_min = 0.0;           ///< SoC window the pack is kept in: 0 <= soc_min < soc_max <= 1
    double soc_max = 1.0;
  };

  /// @throws data_error naming the field if a parameter is out of range.
  explicit thesis_battery(params p) : p_(p) {
    auto need = [](bool ok, const char* f, double v) {
      if (!ok) throw data_error(detail::concat("thesis_battery: ", f, " out of range (", v, ")"));
    };
    need(p_.nominal_V > 0 && std::isfinite(p_.nominal_V), "nominal_V", p_.nominal_V);
    need(p_.capacity_Ah > 0 && std::isfinite(p_.capacity_Ah), "capacity_Ah", p_.capacity_Ah);
    need(p_.resistance_ohm > 0 && std::isfinite(p_.resistance_ohm), "resistance_ohm", p_.resistance_ohm);
    need(p_.charge_factor > 0 && std::isfinite(p_.charge_factor), "charge_factor", p_.charge_factor);
    need(p_.high_soc_charge_factor > 0 && std::isfinite(p_.high_soc_charge_factor), "high_soc_charge_factor",
         p_.high_soc_charge_factor);
    need(p_.high_soc >= 0 && p_.high_soc <= 1, "high_soc", p_.high_soc);
    need(p_.soc_min >= 0 && p_.soc_min < 1, "soc_min", p_.soc_min);
    need(p_.soc_max > p_.soc_min && p_.soc_max <= 1, "soc_max (must be above soc_min, at most 1)", p_.soc_max);
  }

  /// Open-circuit voltage: (0.91 + 0.18·SoC)·V_nominal.
  [[nodiscard]] double ocv(double soc) const noexcept { return (0.91 + 0.18 * soc) * p_.nominal_V; }
  [[nodiscard]] double charge_resistance(double soc) const noexcept {
    return p_.resistance_ohm * (soc > p_.high_soc ? p_.high_soc_charge_factor : p_.charge_factor);
  }
  /// Largest deliverable power at this SoC: Voc²/4R (load equals loss).
  [[nodiscard]] double max_discharge_W(const battery_state& s) const noexcept {
    const double v = ocv(s.soc);
    return v * v / (4.0 * p_.resistance_ohm);
  }

  [[nodiscard]] battery_output step(battery_state& s, double demand_W, double dt) const noexcept {
    const double voc = ocv(s.soc);
    return detail::rint_step(s, demand_W, dt, voc, p_.resistance_ohm, charge_resistance(s.soc), max_discharge_W(s),
                             -std::numeric_limits<double>::infinity(), p_.capacity_Ah, 1.0, p_.soc_min, p_.soc_max);
  }

  [[nodiscard]] double nominal_voltage() const noexcept { return p_.nominal_V; }
  [[nodiscard]] double capacity_Ah() const noexcept { return p_.capacity_Ah; }
  [[nodiscard]] const params& parameters() const noexcept { return p_; }

 private:
  params p_;
};

/// Measured module data (ADVISOR Rint model), per module.
struct battery_module_data {
  std::string id;
  Eigen::VectorXd soc;                  ///< SoC axis, fraction; strictly increasing
  Eigen::VectorXd temperature_C;        ///< temperature axis, °C; strictly increasing
  Eigen::MatrixXd ocv_V;                ///< (temperature, soc) → V per module; > 0
  Eigen::MatrixXd r_discharge_ohm;      ///< (temperature, soc) → Ω per module; > 0
  Eigen::MatrixXd r_charge_ohm;         ///< (temperature, soc) → Ω per module; > 0
  Eigen::VectorXd capacity_Ah;          ///< by temperature; > 0
  Eigen::VectorXd coulombic_efficiency; ///< by temperature, (0, 1]
  double min_voltage_V = 0.0;           ///< per module; >= 0
  double max_voltage_V = 0.0;           ///< per module; > min_voltage_V
  double nominal_voltage_V = 0.0;       ///< per module; between min_voltage_V and max_voltage_V
  bool nominal_voltage_derived = false; ///< not in the file: the OCV at SoC 0.5 and 25 °C (see load_battery_module)
};

/// A pack of measured modules: `series` modules per string, `parallel`
/// strings, at a fixed temperature (the public data are isothermal).
/// Tables are read by linear interpolation in SoC (held at the ends).
class rint_battery {
 public:
  struct params {
    int series = 1;                 ///< modules per string; >= 1
    int parallel = 1;               ///< strings; >= 1
    double temperature_C = 25.0;    ///< within the data's temperature axis
    double soc_min = 0.0;           ///< SoC window: 0 <= soc_min < soc_max <= 1
    double soc_max = 1.0;
  };

  /// @throws data_error naming the module id and field if the data or
  /// parameters are unusable (table shapes, non-positive resistance or
  /// capacity, efficiencies outside (0, 1], temperature outside the data).
  rint_battery(const battery_module_data& m, params p) : p_(p), id_(m.id) {
    auto need = [&](bool ok, const char* f, double v) {
      if (!ok) throw data_error(detail::concat("rint_battery '", m.id, "': ", f, " (", v, ")"));
    };
    need(p_.series >= 1, "series must be >= 1", p_.series);
    need(p_.parallel >= 1, "parallel must be >= 1", p_.parallel);
    need(p_.soc_min >= 0 && p_.soc_min < 1, "soc_min must be in [0, 1)", p_.soc_min);
    need(p_.soc_max > p_.soc_min && p_.soc_max <= 1, "soc_max must be above soc_min and at most 1", p_.soc_max);
    const axis temp(m.id + ".temperature_C", m.temperature_C);
    need(p_.temperature_C >= temp.front() && p_.temperature_C <= temp.back(), "temperature outside the data",
         p_.temperature_C);
    const axis soc(m.id + ".soc", m.soc);
    auto at_temperature = [&](const Eigen::MatrixXd& tab, const char* name) {
      const table2d<linear_interp> full(m.id + "." + name, temp, soc, tab);
      Eigen::VectorXd v(m.soc.size());
      for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = full(p_.temperature_C, m.soc[k]).value;
      return table1d<linear_interp>(m.id + "." + name, soc, v);
    };
    ocv_ = at_temperature(m.ocv_V, "ocv_V");
    r_dis_ = at_temperature(m.r_discharge_ohm, "r_discharge_ohm");
    r_chg_ = at_temperature(m.r_charge_ohm, "r_charge_ohm");
    for (Eigen::Index k = 0; k < m.soc.size(); ++k) {
      need(ocv_.values()[k] > 0, "ocv must be positive, a point is", ocv_.values()[k]);
      need(r_dis_.values()[k] > 0, "r_discharge must be positive, a point is", r_dis_.values()[k]);
      need(r_chg_.values()[k] > 0, "r_charge must be positive, a point is", r_chg_.values()[k]);
    }
    const table1d<linear_interp> cap(m.id + ".capacity_Ah", temp, m.capacity_Ah);
    const table1d<linear_interp> eff(m.id + ".coulombic_efficiency", temp, m.coulombic_efficiency);
    capacity_Ah_ = cap(p_.temperature_C).value * p_.parallel;
    coulombic_ = eff(p_.temperature_C).value;
    need(capacity_Ah_ > 0, "capacity must be positive", capacity_Ah_);
    need(coulombic_ > 0 && coulombic_ <= 1, "coulombic efficiency must be in (0, 1]", coulombic_);
    need(m.min_voltage_V >= 0 && m.max_voltage_V > m.min_voltage_V, "voltage limits invalid, max", m.max_voltage_V);
    need(m.nominal_voltage_V > m.min_voltage_V && m.nominal_voltage_V < m.max_voltage_V,
         "nominal voltage must lie between the limits, is", m.nominal_voltage_V);
    v_min_ = m.min_voltage_V * p_.series;
    v_max_ = m.max_voltage_V * p_.series;
    v_nom_ = m.nominal_voltage_V * p_.series;
  }

  /// Pack open-circuit voltage at a SoC, V.
  [[nodiscard]] double ocv(double soc) const noexcept { return ocv_(soc).value * p_.series; }
  [[nodiscard]] double discharge_resistance(double soc) const noexcept {
    return r_dis_(soc).value * p_.series / p_.parallel;
  }
  [[nodiscard]] double charge_resistance(double soc) const noexcept {
    return r_chg_(soc).value * p_.series / p_.parallel;
  }

  /// The pack's open-circuit voltage (V) and resistances (Ω) at one SoC,
  /// the SoC located once on the axis the three tables share.
  struct at_soc {
    double ocv_V, r_discharge_ohm, r_charge_ohm;
  };
  [[nodiscard]] at_soc at(double soc) const noexcept {
    const axis::position x = ocv_.x().locate(soc);
    return {ocv_.at(x).value * p_.series, r_dis_.at(x).value * p_.series / p_.parallel,
            r_chg_.at(x).value * p_.series / p_.parallel};
  }

  /// Largest deliverable power: Voc²/4R, or less where the terminal voltage
  /// would fall below the minimum first.
  [[nodiscard]] double max_discharge_W(const battery_state& s) const noexcept { return max_discharge_W(at(s.soc)); }
  [[nodiscard]] double max_discharge_W(const at_soc& a) const noexcept {
    const double v = a.ocv_V, r = a.r_discharge_ohm;
    if (v_min_ >= v) return 0.0;
    if (v_min_ <= 0.5 * v) return v * v / (4.0 * r);
    return v_min_ * (v - v_min_) / r;
  }
  /// Largest acceptable charge power (<= 0): terminal voltage at most the maximum.
  [[nodiscard]] double max_charge_W(const battery_state& s) const noexcept { return max_charge_W(at(s.soc)); }
  [[nodiscard]] double max_charge_W(const at_soc& a) const noexcept {
    const double v = a.ocv_V, r = a.r_charge_ohm;
    return v_max_ <= v ? 0.0 : -v_max_ * (v_max_ - v) / r;
  }

  [[nodiscard]] battery_output step(battery_state& s, double demand_W, double dt) const noexcept {
    const at_soc a = at(s.soc);  // one search of the SoC axis for the step
    return detail::rint_step(s, demand_W, dt, a.ocv_V, a.r_discharge_ohm, a.r_charge_ohm, max_discharge_W(a),
                             max_charge_W(a), capacity_Ah_, coulombic_, p_.soc_min, p_.soc_max);
  }

  [[nodiscard]] double nominal_voltage() const noexcept { return v_nom_; }
  [[nodiscard]] double capacity_Ah() const noexcept { return capacity_Ah_; }
  [[nodiscard]] double coulombic_efficiency() const noexcept { return coulombic_; }
  [[nodiscard]] const std::string& id() const noexcept { return id_; }

 private:
  params p_;
  std::string id_;
  table1d<linear_interp> ocv_, r_dis_, r_chg_;
  double capacity_Ah_ = 0, coulombic_ = 1, v_min_ = 0, v_max_ = 0, v_nom_ = 0;
};

}  // namespace hevsim
