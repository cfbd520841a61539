#pragma once
/// @file
/// Energy managers of composed powertrains: one shape for all of them. A
/// manager sees a const view of the step (the drive's demand and window,
/// the bus loads, the previous SoC) and returns a `source_command`; it owns
/// its state, which persists in the powertrain's state. `update` (optional)
/// runs after the step with the new SoC.
#include <concepts>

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

}  // namespace hevsim::parts
