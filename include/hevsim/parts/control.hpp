#pragma once
/// @file
/// Energy managers of composed powertrains: one shape for all of them. A
/// manager sees a const view of the step (the drive's demand and window,
/// the bus loads, the previous SoC) and returns a `source_command`; it owns
/// its state, which persists in the powertrain's state. `update` (optional)
/// runs after the step with the new SoC.
#include <algorithm>
#include <concepts>
#include <type_traits>

#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// What a manager asks of the sources: the engine's (or stack's) mode, the
/// power it should deliver and, where the source has one to set, the speed.
struct source_command {
  engine_mode mode = engine_mode::off;
  double power_W = 0.0;      ///< set point, W (crankshaft for an engine, net for a fuel cell)
  double speed_rad_s = 0.0;  ///< set-point speed, rad/s (0: the source's own choice)
  bool couple = false;       ///< couple the engine to the wheels (a lock-up clutch), where the drive has one
};

/// What a manager sees when it decides: the step, the SoC, the demand at
/// the drive's shaft, the drive itself (its parts, const) and its preview
/// (what it can do at this demand), and the bus loads.
template <class Drive, class Preview>
struct control_view {
  const step_context& ctx;
  double soc;              ///< SoC at the start of the step
  shaft demand;            ///< demand at the drive's shaft (speed, power)
  const Drive& drive;      ///< the drive's parts and parameters
  const Preview& preview;  ///< the drive's window at this demand
  double loads_W;          ///< Σ of the bus loads (accessories), W
  /// Electrical power the drive would draw with no source helping (> 0 drawing).
  [[nodiscard]] double traction_W() const noexcept { return preview.bus_W(); }
};

/// An energy manager: `command(state, view)` noexcept → source_command, for
/// the view its powertrain gives it.
template <class C, class View>
concept EnergyManager = requires(const C& c, state_of<C>& s, const View& v) {
  { c.command(s, v) } noexcept -> std::same_as<source_command>;
};

/// No sources to manage (a battery EV).
struct no_control {
  static constexpr const char* name = "control";
  template <class View>
  [[nodiscard]] source_command command(no_state&, const View&) const noexcept { return {}; }
};

/// The thesis's thermostat as a manager: on below `on_soc`, idle through a
/// warm-up, then the fixed set point until `off_soc`, idle through a
/// cool-down; off with the key. Decides on the SoC at the start of the step.
struct thermostat_control {
  static constexpr const char* name = "control";
  using state_type = thermostat_state;

  thermostat rule{};
  double power_W = 16000.0;                     ///< set point, W; >= 0
  double speed_rad_s = 2300.0 * units::rpm;     ///< set-point speed, rad/s; > 0

  void validate() const {
    if (!(power_W >= 0.0)) throw data_error(hevsim::detail::concat("thermostat_control: power_W must be >= 0, is ", power_W));
    if (!(speed_rad_s > 0.0))
      throw data_error(hevsim::detail::concat("thermostat_control: speed_rad_s must be > 0, is ", speed_rad_s));
  }

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    engine_mode m = v.ctx.key ? rule.decide(s, v.soc) : engine_mode::off;
    if (m == engine_mode::last_cooldown) m = engine_mode::off;  // the thesis's last cool-down step burns nothing
    return {m, power_W, speed_rad_s};
  }
};

/// The state of a manager that starts and stops an engine at least
/// `min_switch_s` apart unless forced (the key, a low SoC, a demand the
/// machines cannot meet alone).
struct engine_switch {
  bool engine_on = false;
  double since_switch_s = 1e9;  ///< time since the last start or stop, s

  /// One step of dt_s: switches to `want` once the least time has passed,
  /// or at once when `forced`. Returns whether the engine runs.
  bool step(bool want, bool forced, double dt_s, double min_switch_s) noexcept {
    since_switch_s += dt_s;
    if (want != engine_on && (since_switch_s >= min_switch_s || forced)) {
      engine_on = want;
      since_switch_s = 0.0;
    }
    return engine_on;
  }
};

/// A parallel hybrid's manager that keeps its engine efficient (for a drive
/// whose preview gives the shaft's speed and power and whose motor sits on
/// the shaft at `motor_ratio`: coupler_drive). The engine is off at rest,
/// while braking (the motor regenerates all it can) and below a power
/// request; it starts above one, when the SoC falls below its low level or
/// when the motor alone cannot carry the shaft. Running, it delivers the
/// request (shaft demand + bus loads + a charge term proportional to the SoC
/// below its target), but never less than its best-efficiency torque at the
/// shaft's speed: the surplus charges the battery, which later drives
/// electrically, instead of the engine running at light load.
struct efficient_parallel_control {
  static constexpr const char* name = "control";
  using state_type = engine_switch;

  best_torque_curve best_torque{};  ///< the engine's, by crankshaft speed
  double soc_target = 0.6;
  double soc_low = 0.45;          ///< below it the engine runs whatever the request
  double soc_high = 0.75;         ///< above it the engine stops
  double charge_gain_W = 50000.0; ///< charge request per unit of SoC below target, W
  double engine_on_W = 7000.0;    ///< start when the request exceeds this, W
  double engine_off_W = 3500.0;   ///< stop when it falls below this, W
  double min_switch_s = 5.0;      ///< least time between starts and stops unless forced, s

  void validate() const {
    const auto fail = [](const char* what, double v) {
      throw data_error(hevsim::detail::concat("efficient_parallel_control: ", what, ", is ", v));
    };
    if (!(soc_low < soc_target && soc_target < soc_high)) fail("needs soc_low < soc_target < soc_high; soc_target", soc_target);
    if (!(charge_gain_W >= 0.0)) fail("charge_gain_W must be >= 0", charge_gain_W);
    if (!(engine_off_W >= 0.0 && engine_off_W <= engine_on_W)) fail("needs 0 <= engine_off_W <= engine_on_W; engine_off_W", engine_off_W);
    if (!(min_switch_s >= 0.0)) fail("min_switch_s must be >= 0", min_switch_s);
  }

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    const double w = v.preview.shaft_rad_s, w_m = w * v.drive.motor_ratio;
    const double demand = v.preview.shaft_W;
    const double request = std::max(demand, 0.0) + v.loads_W + charge_gain_W * (soc_target - v.soc);
    const bool beyond_motor = demand > v.drive.motor.max_torque(w_m) * w_m;
    bool want = s.engine_on;
    if (!v.ctx.key || demand < 0.0) want = false;
    else if (v.soc < soc_low || beyond_motor) want = true;
    else if (!s.engine_on) want = v.ctx.moving && request > engine_on_W;
    else want = !(request < engine_off_W || v.soc > soc_high || !v.ctx.moving);
    const bool forced = !v.ctx.key || demand < 0.0 || v.soc < soc_low || beyond_motor;
    if (!s.step(want, forced, v.ctx.dt_s, min_switch_s)) return {};
    return {engine_mode::deliver, std::max(request, best_torque.torque_at(w) * w), 0.0};
  }
};

/// The thesis's semi-load-following controller (or `parallel_engine_never_on`)
/// as a manager for a drive whose preview gives the shaft's speed and power
/// (coupler_drive): the thermostat decides on the previous SoC; the engine
/// delivers a share of the shaft demand plus a charge term, within torque
/// caps; off with the key. `update` sets the next step's charge term.
template <class Rule = semi_load_following>
struct load_following_control {
  static constexpr const char* name = "control";
  using state_type = load_following_state;

  Rule rule{};

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    engine_command c = v.ctx.key ? rule.decide(s, v.soc, v.preview.shaft_W, v.preview.shaft_rad_s)
                                 : engine_command{engine_mode::off, 0.0};
    if (c.mode == engine_mode::last_cooldown) c.mode = engine_mode::off;
    return {c.mode, c.power_W, 0.0};
  }
  void update(state_type& s, double soc) const noexcept { rule.update(s, soc); }
};

/// The manager a parallel hybrid's rule runs as: a rule written as a manager
/// part (it has a `name`, as efficient_parallel_control) runs as itself; a
/// thesis-shaped rule (`decide`/`update`, as semi_load_following) inside
/// load_following_control.
template <class Rule>
inline constexpr bool is_manager_part = requires { Rule::name; };
template <class Rule>
using parallel_manager = std::conditional_t<is_manager_part<Rule>, Rule, load_following_control<Rule>>;

}  // namespace hevsim::parts
