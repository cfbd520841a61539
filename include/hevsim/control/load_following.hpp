#pragma once
/// @file
/// The thesis's semi-load-following controller for the parallel hybrid
/// (§5.3): the thermostat decides when the engine runs; once warm it
/// delivers a fraction of the demand plus a charge term that grows as the
/// SoC falls below its target, within torque caps; the motor takes the rest.
#include <algorithm>

#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/units.hpp>

namespace hevsim {

struct load_following_state {
  thermostat_state thermo{};
  double charge_W = 0.0;  ///< the charge term CRG for this step, W
};

/// Engine command for one step.
struct engine_command {
  engine_mode mode;
  double power_W;  ///< crankshaft power asked of the engine (deliver only), W
};

struct semi_load_following {
  thermostat thermo{0.60, 0.80, 19};
  double load_fraction = 0.8;        ///< share of a positive demand the engine takes
  double charge_target_soc = 0.8;    ///< CRG = (target − SoC)·gain + offset
  double charge_gain_W = 70000.0;
  double charge_offset_W = 5000.0;
  double cap_speed_rpm = 1500.0;     ///< below it the torque cap is low_speed_cap_Nm
  double low_speed_cap_Nm = 40.0;
  double cap_Nm = 100.0;

  /// Mode from the previous SoC; power from the demand and the charge term,
  /// capped at the torque cap at `engine_speed` (rad/s; the thesis uses the
  /// previous step's speed).
  [[nodiscard]] engine_command decide(load_following_state& s, double soc, double demand_W,
                                      double engine_speed) const noexcept {
    const engine_mode mode = thermo.decide(s.thermo, soc);
    if (mode != engine_mode::deliver) return {mode, 0.0};
    double p = demand_W > 0.0 ? load_fraction * demand_W + s.charge_W : s.charge_W;
    const double cap = units::to_rpm(engine_speed) < cap_speed_rpm ? low_speed_cap_Nm : cap_Nm;
    p = std::min(p, cap * engine_speed);
    return {mode, std::max(p, 0.0)};
  }

  /// The charge term for the next step from this step's SoC.
  void update(load_following_state& s, double soc) const noexcept {
    s.charge_W = (charge_target_soc - soc) * charge_gain_W + charge_offset_W;
  }
};

/// A parallel-hybrid controller that never starts the engine (EV runs).
struct parallel_engine_never_on {
  [[nodiscard]] engine_command decide(load_following_state&, double, double, double) const noexcept {
    return {engine_mode::off, 0.0};
  }
  void update(load_following_state&, double) const noexcept {}
};

}  // namespace hevsim
