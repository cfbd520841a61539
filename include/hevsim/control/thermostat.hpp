#pragma once
/// @file
/// The thesis's thermostat (on/off) engine controller for hybrids (§5.2):
/// the engine starts when the SoC falls below `on_soc`, idles through a
/// warm-up, then delivers a fixed power until the SoC rises above
/// `off_soc`, and idles through a cool-down before it stops.
#include <cstdint>

namespace hevsim {

/// What the engine does this step.
enum class engine_mode : std::uint8_t {
  off,           ///< stopped, no fuel
  idle,          ///< running, no load (warm-up or cool-down)
  deliver,       ///< running at the controller's power set point
  last_cooldown  ///< the final cool-down step: counted as running, but no fuel (the thesis's rule)
};

[[nodiscard]] constexpr bool is_running(engine_mode m) noexcept { return m != engine_mode::off; }

struct thermostat_state {
  bool start_flag = false;
  int counter = 0;  ///< warm-up / cool-down counter, steps
};

struct thermostat {
  double on_soc = 0.60;   ///< start below this SoC
  double off_soc = 0.80;  ///< stop above this SoC
  int warmup_steps = 19;  ///< delivers once the counter exceeds this (so 20 idle steps first)

  /// Decides this step's mode from the previous step's SoC, in the
  /// printed program's order.
  [[nodiscard]] engine_mode decide(thermostat_state& s, double soc) const noexcept {
    if (soc < on_soc) {
      if (!s.start_flag) s.counter = 0;
      s.start_flag = true;
    }
    engine_mode m = engine_mode::off;
    if (s.start_flag) {
      if (soc > off_soc) {
        s.start_flag = false;
        m = engine_mode::idle;
      } else if (s.counter > warmup_steps) {
        m = engine_mode::deliver;
      } else {
        ++s.counter;
        m = engine_mode::idle;
      }
    } else if (s.counter > 0) {
      --s.counter;
      m = engine_mode::idle;
    }
    if (!s.start_flag && s.counter == 0 && m != engine_mode::off) m = engine_mode::last_cooldown;
    return m;
  }
};

/// A controller that never starts the engine (battery EV runs).
struct engine_never_on {
  [[nodiscard]] constexpr engine_mode decide(thermostat_state&, double) const noexcept { return engine_mode::off; }
};

}  // namespace hevsim
