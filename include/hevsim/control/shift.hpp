#pragma once
/// @file
/// Shift schedules for stepped gearboxes: the thesis's rule set (§4.3) and
/// a hysteresis schedule with a real dead band and a minimum dwell time.
#include <cmath>
#include <cstddef>

#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/torque_envelope.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

/// Gear and shift history, kept between steps by any stepped-gearbox powertrain.
struct gear_state {
  std::size_t gear = 1;
  double since_shift_s = 1e9;    ///< time since the last shift, s
  int last_shift_direction = 0;  ///< +1 up, −1 down, 0 none yet
};

/// The events of a stepped gearbox, which the part holding it declares in its book.
struct shift_events {
  part_count& shifts;           ///< a gear change
  part_count& shift_reversals;  ///< a change that undoes one made within the reversal window
};

/// Books a gear change: shift count, reversals within `window_s`, dwell timer.
inline void note_gear(gear_state& s, std::size_t new_gear, double dt, const shift_events& ev,
                      double window_s = 3.0) noexcept {
  if (new_gear != s.gear) {
    const int dir = new_gear > s.gear ? 1 : -1;
    ev.shifts.raise();
    ev.shift_reversals.raise_if(s.last_shift_direction == -dir && s.since_shift_s <= window_s);
    s.last_shift_direction = dir;
    s.since_shift_s = 0.0;
    s.gear = new_gear;
  }
  s.since_shift_s += dt;
}

/// What a shift schedule sees at the start of a step.
struct shift_query {
  std::size_t gear;         ///< gear of the previous step (1-based)
  double wheel_speed;       ///< rad/s; > 0 (at rest the powertrain selects 1st itself)
  double output_power_W;    ///< power the gearbox must deliver at its output, W
  double accessory_W;       ///< load on the engine shaft besides the gearbox, W
  double since_shift_s;     ///< time since the last shift, s
  std::size_t step;         ///< sample index in the cycle
};

/// The thesis's shift logic, one gear per step, first matching rule wins:
/// lugging (input < lug_rpm, gear > 1) → down; over-speed → up; high torque
/// (> k_high·torque_ref, gear > 1) → down; low torque (< k_low·torque_ref,
/// not top) → up; else hold. Speeds and torques use the previous gear and
/// the output power without losses, T = P / ω_in. First gear is held for
/// the first `hold_steps` steps.
struct thesis_shift {
  double lug_rpm = 800.0;
  double overspeed_rpm = 6000.0;  ///< thesis: 6000 manual, 5000 automatic
  double k_high = 0.8;            ///< code: 0.8 manual, 0.75 automatic (text: 0.8)
  double k_low = 0.7;             ///< code: 0.7 manual, 0.15 automatic (text: 0.2)
  double torque_ref_Nm = 0.0;     ///< largest torque-axis value of the map handed to the gearbox
  std::size_t hold_steps = 5;     ///< first gear for samples 1..hold_steps

  template <Gearbox G, class Engine>
  [[nodiscard]] std::size_t select(const G& gb, const Engine& /*engine*/, const shift_query& q) const noexcept {
    if (q.step <= hold_steps) return 1;
    const std::size_t g = q.gear;
    const double w_in = gb.input_speed(g, q.wheel_speed);
    const double rpm = units::to_rpm(w_in);
    const double torque = q.output_power_W / w_in;
    if (rpm < lug_rpm && g > 1) return g - 1;
    if (rpm > overspeed_rpm) return g < G::gear_count ? g + 1 : g;  // the thesis indexes past top gear; we hold
    if (torque > k_high * torque_ref_Nm && g > 1) return g - 1;
    if (torque < k_low * torque_ref_Nm && g < G::gear_count) return g + 1;
    return g;
  }
};

/// A schedule with hysteresis: up-shift only when the next gear still turns
/// the engine at least `up_rpm` and needs at most `k_up` of its full-load
/// torque there; down-shift when the engine falls below `down_rpm` or needs
/// more than `k_down` of full load. With up_rpm > down_rpm·(ratio step) and
/// k_up < k_down the two rules cannot undo each other, and `dwell_s` keeps a
/// gear for a minimum time unless the engine would lug or over-speed.
struct hysteresis_shift {
  double up_rpm = 1500.0;
  double down_rpm = 1100.0;
  double k_up = 0.6;
  double k_down = 0.9;
  double dwell_s = 2.0;
  double overspeed_rpm = 6000.0;

  template <Gearbox G, class Engine>
  [[nodiscard]] std::size_t select(const G& gb, const Engine& engine, const shift_query& q) const noexcept {
    const std::size_t g = q.gear;
    auto torque_in = [&](std::size_t gear, double w_in) {
      const double eta = gb.gear_efficiency(gear, w_in) * gb.final_drive_efficiency;
      const double p = q.output_power_W >= 0.0 ? q.output_power_W / eta : q.output_power_W * eta;
      return (p + q.accessory_W) / w_in;
    };
    const double w = gb.input_speed(g, q.wheel_speed);
    const double rpm = units::to_rpm(w);
    // Forced moves ignore the dwell time.
    if (rpm > overspeed_rpm && g < G::gear_count) return g + 1;
    if (rpm < units::to_rpm(engine.idle_speed()) && g > 1) return g - 1;
    if (q.since_shift_s < dwell_s) return g;
    if (g > 1 && (rpm < down_rpm || torque_in(g, w) > k_down * engine.max_torque(w))) return g - 1;
    if (g < G::gear_count) {
      const double w_up = gb.input_speed(g + 1, q.wheel_speed);
      if (units::to_rpm(w_up) >= up_rpm && torque_in(g + 1, w_up) <= k_up * engine.max_torque(w_up)) return g + 1;
    }
    return g;
  }
};

/// For a gearbox behind an electric machine: the gear in which the machine
/// draws the least electrical power for the demand, among the gears that
/// keep it within its speed and torque limits; the current gear is kept for
/// at least `dwell_s` while it stays feasible, and left only for a saving of
/// more than `min_gain`. `Machine` provides run(speed, torque).electrical_W,
/// max_torque, min_torque and max_speed (e.g. map_motor).
struct least_power_gear {
  double machine_ratio = 1.0;  ///< machine speed / gearbox input speed
  double dwell_s = 5.0;
  double min_gain = 0.03;

  template <Gearbox G, class Machine>
  [[nodiscard]] std::size_t select(const G& gb, const Machine& m, const shift_query& q) const noexcept {
    struct option {
      bool feasible;
      double power_W;
    };
    // Each gear is evaluated once: one search for both torque limits, one map look-up.
    auto evaluate = [&](std::size_t g) {
      const double w_in = gb.input_speed(g, q.wheel_speed);
      const double eta = gb.gear_efficiency(g, w_in) * gb.final_drive_efficiency;
      const double p_in = q.output_power_W >= 0.0 ? q.output_power_W / eta : q.output_power_W * eta;
      const double w = w_in * machine_ratio, t = p_in / w;
      if (!(w <= m.max_speed())) return option{false, 1e300};
      const auto [t_min, t_max] = envelope_of(m, w);
      const double tc = t > t_max ? t_max : (t < t_min ? t_min : t);
      return option{t <= t_max && t >= t_min, m.run(w, tc).electrical_W};
    };
    const option cur = evaluate(q.gear);
    if (cur.feasible && q.since_shift_s < dwell_s) return q.gear;  // no need to look at the others
    std::size_t best = 0;
    option best_opt{false, 1e300};
    for (std::size_t g = 1; g <= G::gear_count; ++g) {
      const option o = g == q.gear ? cur : evaluate(g);
      // A feasible gear beats any infeasible one; then the lower power wins.
      if ((o.feasible && !best_opt.feasible) || (o.feasible == best_opt.feasible && o.power_W < best_opt.power_W)) {
        best = g;
        best_opt = o;
      }
    }
    if (cur.feasible && !(best_opt.power_W < cur.power_W - min_gain * std::abs(cur.power_W))) return q.gear;
    return best;
  }
};

}  // namespace hevsim
