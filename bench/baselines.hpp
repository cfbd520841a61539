#pragma once
// Three baselines for the composed default Passat (bench::default_passat()):
//
// - hand_written_passat: the same vehicle as one plain loop, with the
//   physics of the composed conventional_vehicle (wheels, gearbox, engine
//   drive), hysteresis_shift and
//   map_engine<linear_interp> written out in place, for a key-on, flat,
//   warm cycle. It keeps the totals the composed run keeps (every ledger
//   account a conventional car uses and the limit counters it can hit).
// - virtual_passat_type: the same composition of parts with engine, gearbox
//   and shift schedule behind abstract base classes (runtime polymorphism),
//   run by simulate().
// - speed_of_light: not the same vehicle but the least a conventional step
//   can do (road load, a gear, one bilinear look-up); every vehicle's time
//   is quoted as a ratio to it.
//
// cycle_bench.cpp checks that the first two give the composed vehicle's
// numbers before it times anything.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

#include "vehicles/thesis_conventional.hpp"

namespace bench {

using namespace hevsim;

/// What the hand-written loop keeps of a run.
struct hand_written_totals {
  double fuel_J = 0.0, unserved_J = 0.0;
  double aero_J = 0.0, rolling_J = 0.0, brakes_J = 0.0, engine_loss_J = 0.0, clutch_J = 0.0, gearbox_J = 0.0,
         final_drive_J = 0.0, accessories_J = 0.0, kinetic_J = 0.0, potential_J = 0.0;
  double distance_m = 0.0, fuel_converter_J = 0.0;
  std::size_t shifts = 0, shift_reversals = 0, torque_limited = 0, map_extrapolated = 0, map_clamped = 0,
              engine_on = 0;
};

/// The default Passat without any composition: maps as plain tables, every
/// decision written out. Same arithmetic in the same order as the composed
/// vehicle, so the totals agree to the last bit.
class hand_written_passat {
 public:
  explicit hand_written_passat(const vehicles::default_conventional<manual_gearbox_5>& v)
      : body_(v.body()), gb_(v.shaft_part<0>().gearbox), shift_(v.shaft_part<0>().shift),
        acc_W_(v.drive().accessory_W), idle_(v.drive().engine.idle_speed()),
        lhv_(v.drive().engine.data().lhv_J_per_g), cold_(v.drive().cold_start) {
    const engine_map_data& d = v.drive().engine.data();
    fuel_ = table2d<linear_interp>("fuel", axis("torque", d.torque_Nm, extrapolation::linear),
                                   axis("speed", d.speed_rad_s), d.fuel_rate_g_per_s);
    wot_ = table1d<linear_interp>("wot", axis("curve speed", d.curve_speed_rad_s), d.max_torque_Nm);
    closed_ = table1d<linear_interp>("closed", axis("curve speed", d.curve_speed_rad_s), d.closed_throttle_torque_Nm);
    t_lo_ = d.torque_Nm[0];
    t_hi_ = d.torque_Nm[d.torque_Nm.size() - 1];
    w_lo_ = d.speed_rad_s[0];
    w_hi_ = d.speed_rad_s[d.speed_rad_s.size() - 1];
  }

  /// Runs a cycle (validated by the caller): grade, key signal and cold start included.
  [[nodiscard]] hand_written_totals run(const drive_cycle& c) const noexcept {
    hand_written_totals r;
    const std::size_t n = c.size();
    const double dt = c.dt_s;
    const double* v = c.speed_mps.data();
    std::size_t gear = 1;
    double since_shift = 1e9;
    int last_dir = 0;
    double engine_run_s = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const bool key = c.key_on.empty() || c.key_on[k] != 0;
      const double acc = key ? acc_W_ : 0.0;
      // Road load with the five-point acceleration and the cycle's grade.
      const double a = (k == 0 || n < 4 || k + 2 >= n) ? 0.0
                       : k == 1 ? (-3.0 * v[1] + 4.0 * v[2] - v[3]) / (2.0 * dt)
                                : (v[k - 2] - 8.0 * v[k - 1] + 8.0 * v[k + 1] - v[k + 2]) / (12.0 * dt);
      const double speed = v[k];
      const double g = c.grade.empty() ? 0.0 : c.grade[k];
      const double cos_t = 1.0 / std::sqrt(1.0 + g * g), sin_t = g * cos_t;
      const double wheel = speed / body_.wheel_radius_m;
      const double inertia = body_.mass_kg * a * speed;
      const double aero = 0.5 * body_.air_density * body_.drag_coefficient * body_.frontal_area_m2 * speed * speed * speed;
      const double rolling = speed > 0.0 ? body_.rolling_coefficient * body_.mass_kg * body_.gravity * cos_t * speed : 0.0;
      const double potential = body_.mass_kg * body_.gravity * sin_t * speed;
      const double p_w = inertia + aero + rolling + potential;

      // Gear: the hysteresis schedule.
      const bool moving = wheel >= 1e-3;
      double w_in = 0.0, eta_g = 1.0;
      std::size_t new_gear = 1;
      if (moving) {
        new_gear = select_gear(gear, wheel, p_w, acc, since_shift);
        w_in = wheel * gb_.final_drive_ratio * gb_.ratio[new_gear - 1];
        eta_g = efficiency(new_gear, w_in);
      }
      if (new_gear != gear) {
        const int dir = new_gear > gear ? 1 : -1;
        ++r.shifts;
        if (last_dir == -dir && since_shift <= 3.0) ++r.shift_reversals;
        last_dir = dir;
        since_shift = 0.0;
        gear = new_gear;
      }
      since_shift += dt;
      const double eta_fd = gb_.final_drive_efficiency;
      const bool engaged = moving && w_in >= idle_;

      // Wheel power back to the engine shaft.
      double brakes = 0.0, unserved = 0.0, clutch = 0.0, loss_gb = 0.0, loss_fd = 0.0, w_e = 0.0, shaft = 0.0;
      auto driveline = [&](double wheel_W) {
        const double fd_in = wheel_W >= 0.0 ? wheel_W / eta_fd : wheel_W * eta_fd;
        const double gb_in = wheel_W >= 0.0 ? fd_in / eta_g : fd_in * eta_g;
        loss_fd = fd_in - wheel_W;
        loss_gb = gb_in - fd_in;
        return gb_in;
      };
      if (!key) {  // engine off: nothing drives, the brakes absorb
        if (p_w > 0.0) unserved = p_w;
        else brakes = -p_w;
      } else if (!moving || (p_w < 0.0 && !engaged)) {
        brakes = std::max(0.0, -p_w);
        w_e = idle_;
        shaft = acc;
      } else if (p_w >= 0.0) {
        const double gb_in = driveline(p_w);
        if (engaged) {
          w_e = w_in;
          shaft = gb_in + acc;
        } else {  // launch: clutch slip at idle speed
          const double t_clutch = gb_in / w_in;
          w_e = idle_;
          clutch = t_clutch * (idle_ - w_in);
          shaft = t_clutch * idle_ + acc;
        }
      } else {
        w_e = w_in;
        const double absorb_max = -closed_(w_e).value * w_e + acc;
        double gb_in = driveline(p_w);
        if (-gb_in > absorb_max) {
          const double wheel_limit = p_w * absorb_max / -gb_in;
          brakes = wheel_limit - p_w;
          gb_in = driveline(wheel_limit);
        }
        shaft = gb_in + acc;
      }

      // Engine: full-load limit, then fuel from the map.
      double torque = w_e > 0.0 ? shaft / w_e : 0.0;
      if (w_e > 0.0) {
        const double t_max = wot_(w_e).value;
        if (torque > t_max) {
          ++r.torque_limited;
          unserved += (torque - t_max) * w_e;
          torque = t_max;
        }
      }
      const double crank = torque * w_e;
      double fuel = 0.0;
      if (w_e > 0.0) {
        bool extrapolated = false, clamped = false;
        fuel = fuel_W(w_e, torque, extrapolated, clamped);
        if (extrapolated && torque > 0.0) ++r.map_extrapolated;
        if (clamped) ++r.map_clamped;
        if (c.cold_start) fuel *= cold_.factor(engine_run_s);
        engine_run_s += dt;
        ++r.engine_on;
      }

      r.fuel_J += fuel * dt;
      r.unserved_J += unserved * dt;
      r.aero_J += aero * dt;
      r.rolling_J += rolling * dt;
      r.brakes_J += brakes * dt;
      r.engine_loss_J += (fuel - crank) * dt;
      r.clutch_J += clutch * dt;
      r.gearbox_J += loss_gb * dt;
      r.final_drive_J += loss_fd * dt;
      r.accessories_J += acc * dt;
      r.kinetic_J += inertia * dt;
      r.potential_J += potential * dt;
      r.fuel_converter_J += std::max(0.0, crank) * dt;
      r.distance_m += speed * dt;
    }
    return r;
  }

 private:
  [[nodiscard]] double efficiency(std::size_t g, double w_in) const noexcept {
    return gb_.efficiency_slope[g - 1] * units::to_rpm(w_in) + gb_.efficiency_intercept[g - 1];
  }

  [[nodiscard]] std::size_t select_gear(std::size_t g, double wheel, double out_W, double acc,
                                        double since_shift) const noexcept {
    const hysteresis_shift& s = shift_;
    auto torque_in = [&](std::size_t gear, double w) {
      const double eta = efficiency(gear, w) * gb_.final_drive_efficiency;
      const double p = out_W >= 0.0 ? out_W / eta : out_W * eta;
      return (p + acc) / w;
    };
    const double w = wheel * gb_.final_drive_ratio * gb_.ratio[g - 1];
    const double rpm = units::to_rpm(w);
    if (rpm > s.overspeed_rpm && g < 5) return g + 1;
    if (rpm < units::to_rpm(idle_) && g > 1) return g - 1;
    if (since_shift < s.dwell_s) return g;
    if (g > 1 && (rpm < s.down_rpm || torque_in(g, w) > s.k_down * wot_(w).value)) return g - 1;
    if (g < 5) {
      const double w_up = wheel * gb_.final_drive_ratio * gb_.ratio[g];
      if (units::to_rpm(w_up) >= s.up_rpm && torque_in(g + 1, w_up) <= s.k_up * wot_(w_up).value) return g + 1;
    }
    return g;
  }

  [[nodiscard]] double fuel_W(double w, double torque, bool& extrapolated, bool& clamped) const noexcept {
    if (torque < 0.0) {  // from the no-load fuel at 0 N·m down to the fuel cut
      const double t_ct = closed_(w).value;
      if (torque <= t_ct) return 0.0;
      return fuel_W(w, 0.0, extrapolated, clamped) * (torque - t_ct) / -t_ct;
    }
    const double rate = fuel_(torque, w).value;
    const bool speed_out = w < w_lo_ || w > w_hi_;
    extrapolated = torque < t_lo_ && !speed_out;
    clamped = speed_out || torque > t_hi_;
    return std::max(0.0, rate) * lhv_;
  }

  vehicle_body body_;
  manual_gearbox_5 gb_;
  hysteresis_shift shift_;
  double acc_W_, idle_, lhv_;
  linear_cold_start cold_;
  table2d<linear_interp> fuel_;
  table1d<linear_interp> wot_, closed_;
  double t_lo_ = 0.0, t_hi_ = 0.0, w_lo_ = 0.0, w_hi_ = 0.0;
};

// ---------------------------------------------------------------------------
// The speed of light: the least work a backward-facing conventional step
// must do, written as plainly as possible. Road load from the trace (central
// difference for the acceleration), a five-speed gear chosen by two wheel-
// speed thresholds per gear, the engine's speed and torque (idling at rest
// and in braking), and one bilinear look-up on an evenly spaced 16 × 16 fuel
// map every step (index by division, no search). No limits, no counters, no ledger beyond the fuel: every vehicle
// does at least this much, so the ratio of a vehicle's time to this loop's is
// a machine-independent measure of the work it does beyond the minimum.

/// The minimal conventional car, built from the default Passat's body,
/// gearing and engine (its fuel map resampled onto the 16 × 16 grid).
class speed_of_light {
 public:
  static constexpr int n = 16;

  explicit speed_of_light(const vehicles::default_conventional<manual_gearbox_5>& v) {
    const vehicle_body& b = v.body();
    const auto& gb = v.shaft_part<0>().gearbox;
    const auto& engine = v.drive().engine;
    const engine_map_data& d = engine.data();
    mass_kg_ = b.mass_kg;
    aero_N_per_mps2_ = 0.5 * b.air_density * b.drag_coefficient * b.frontal_area_m2;
    rolling_N_ = b.rolling_coefficient * b.mass_kg * b.gravity;
    for (int g = 0; g < 5; ++g) wheel_to_engine_[g] = gb.final_drive_ratio * gb.ratio[g] / b.wheel_radius_m;
    // Shift at 2200 rpm up and 1200 rpm down, as wheel (vehicle) speeds.
    for (int g = 0; g < 5; ++g) {
      up_mps_[g] = 2200.0 * units::rpm / wheel_to_engine_[g];
      down_mps_[g] = 1200.0 * units::rpm / wheel_to_engine_[g];
    }
    w0_ = d.speed_rad_s[0];
    t0_ = 0.0;
    dw_ = (d.speed_rad_s[d.speed_rad_s.size() - 1] - w0_) / (n - 1);
    dt_ = d.torque_Nm[d.torque_Nm.size() - 1] / (n - 1);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) fuel_W_[i][j] = engine.fuel(w0_ + i * dw_, t0_ + j * dt_).fuel_W;
    idle_rad_s_ = std::max(engine.idle_speed(), w0_);
  }

  /// Fuel over the cycle, J.
  [[nodiscard]] double run(const drive_cycle& c) const noexcept {
    const std::size_t count = c.size();
    const double* v = c.speed_mps.data();
    const double h = c.dt_s;
    double fuel_J = 0.0;
    int g = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const double speed = v[k];
      const double a = (k == 0 || k + 1 == count) ? 0.0 : (v[k + 1] - v[k - 1]) / (2.0 * h);
      const double p_W = (mass_kg_ * a + rolling_N_ + aero_N_per_mps2_ * speed * speed) * speed;
      if (g < 4 && speed > up_mps_[g]) ++g;
      else if (g > 0 && speed < down_mps_[g]) --g;
      // Below idle the clutch slips at idle speed; braking and coasting idle.
      const double w = std::max(speed * wheel_to_engine_[g], idle_rad_s_);
      const double torque_Nm = p_W > 0.0 ? p_W / w : 0.0;
      const double x = std::min((w - w0_) / dw_, n - 1.000001);
      const double y = std::min(torque_Nm / dt_, n - 1.000001);
      const int i = static_cast<int>(x), j = static_cast<int>(y);
      const double fx = x - i, fy = y - j;
      const double lo = fuel_W_[i][j] + fy * (fuel_W_[i][j + 1] - fuel_W_[i][j]);
      const double hi = fuel_W_[i + 1][j] + fy * (fuel_W_[i + 1][j + 1] - fuel_W_[i + 1][j]);
      fuel_J += (lo + fx * (hi - lo)) * h;
    }
    return fuel_J;
  }

 private:
  double mass_kg_ = 0.0, aero_N_per_mps2_ = 0.0, rolling_N_ = 0.0;
  double wheel_to_engine_[5] = {}, up_mps_[5] = {}, down_mps_[5] = {};
  double w0_ = 0.0, t0_ = 0.0, dw_ = 1.0, dt_ = 1.0, idle_rad_s_ = 0.0;
  double fuel_W_[n][n] = {};
};

// ---------------------------------------------------------------------------
// Runtime polymorphism: the same parts behind abstract interfaces.

/// An engine as an interface (what parts::engine_drive and hysteresis_shift
/// ask of it).
struct virtual_engine {
  virtual ~virtual_engine() = default;
  [[nodiscard]] virtual engine_fuel fuel(double speed_rad_s, double torque_Nm) const noexcept = 0;
  [[nodiscard]] virtual double max_torque(double speed_rad_s) const noexcept = 0;
  [[nodiscard]] virtual double closed_throttle_torque(double speed_rad_s) const noexcept = 0;
  [[nodiscard]] virtual double idle_speed() const noexcept = 0;
  [[nodiscard]] virtual double fuel_J_per_L() const noexcept = 0;
};

/// A five-speed gearbox as an interface.
struct virtual_gearbox {
  static constexpr std::size_t gear_count = 5;
  double final_drive_efficiency = 1.0;
  virtual ~virtual_gearbox() = default;
  [[nodiscard]] virtual double input_speed(std::size_t g, double wheel_speed) const noexcept = 0;
  [[nodiscard]] virtual double gear_efficiency(std::size_t g, double input_speed_rad_s) const noexcept = 0;
};

/// A shift schedule as an interface.
struct virtual_shift {
  virtual ~virtual_shift() = default;
  [[nodiscard]] virtual std::size_t select(const virtual_gearbox& gb, const virtual_engine& engine,
                                           const shift_query& q) const noexcept = 0;
};

/// The parts of the default Passat behind the interfaces.
struct map_engine_impl final : virtual_engine {
  explicit map_engine_impl(map_engine<linear_interp> e) : e_(std::move(e)) {}
  engine_fuel fuel(double w, double t) const noexcept override { return e_.fuel(w, t); }
  double max_torque(double w) const noexcept override { return e_.max_torque(w); }
  double closed_throttle_torque(double w) const noexcept override { return e_.closed_throttle_torque(w); }
  double idle_speed() const noexcept override { return e_.idle_speed(); }
  double fuel_J_per_L() const noexcept override { return e_.fuel_J_per_L(); }
  map_engine<linear_interp> e_;
};
struct stepped_gearbox_impl final : virtual_gearbox {
  explicit stepped_gearbox_impl(const manual_gearbox_5& g) : g_(g) { final_drive_efficiency = g.final_drive_efficiency; }
  double input_speed(std::size_t g, double w) const noexcept override { return g_.input_speed(g, w); }
  double gear_efficiency(std::size_t g, double w) const noexcept override { return g_.gear_efficiency(g, w); }
  manual_gearbox_5 g_;
};
struct hysteresis_shift_impl final : virtual_shift {
  explicit hysteresis_shift_impl(const hysteresis_shift& s) : s_(s) {}
  std::size_t select(const virtual_gearbox& gb, const virtual_engine& e, const shift_query& q) const noexcept override {
    return s_.select(gb, e, q);
  }
  hysteresis_shift s_;
};

/// Handles on the interfaces with the shapes the parts expect of an engine,
/// a gearbox and a shift schedule: every call through them is virtual.
struct engine_ref {
  std::shared_ptr<const virtual_engine> e;
  engine_fuel fuel(double w, double t) const noexcept { return e->fuel(w, t); }
  double max_torque(double w) const noexcept { return e->max_torque(w); }
  double closed_throttle_torque(double w) const noexcept { return e->closed_throttle_torque(w); }
  double idle_speed() const noexcept { return e->idle_speed(); }
  double fuel_J_per_L() const noexcept { return e->fuel_J_per_L(); }
};
struct gearbox_ref {
  static constexpr std::size_t gear_count = 5;
  double final_drive_efficiency = 1.0;
  std::shared_ptr<const virtual_gearbox> g;
  double input_speed(std::size_t gear, double w) const noexcept { return g->input_speed(gear, w); }
  double gear_efficiency(std::size_t gear, double w) const noexcept { return g->gear_efficiency(gear, w); }
};
struct shift_ref {
  std::shared_ptr<const virtual_shift> s;
  std::size_t select(const gearbox_ref& gb, const engine_ref& e, const shift_query& q) const noexcept {
    return s->select(*gb.g, *e.e, q);
  }
};

/// The default Passat composed from the same parts as the library's, with
/// engine, gearbox and shift schedule reached through virtual calls.
using virtual_passat_type = parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<gearbox_ref, shift_ref>>,
                                            parts::engine_drive<engine_ref>, parts::no_bus, parts::no_control>;

inline virtual_passat_type make_virtual_passat(const vehicles::default_conventional<manual_gearbox_5>& v) {
  const auto& t = v.shaft_part<0>();
  const auto& d = v.drive();
  gearbox_ref gb{t.gearbox.final_drive_efficiency, std::make_shared<const stepped_gearbox_impl>(t.gearbox)};
  return {{v.vehicle_id(), v.body(), 0.0},
          v.wheels(),
          parts::chain(parts::stepped_transmission<gearbox_ref, shift_ref>{
              gb, shift_ref{std::make_shared<const hysteresis_shift_impl>(t.shift)}}),
          parts::engine_drive<engine_ref>{engine_ref{std::make_shared<const map_engine_impl>(d.engine)}, d.accessory_W,
                                          d.cold_start},
          parts::no_bus{},
          parts::no_control{}};
}

}  // namespace bench
