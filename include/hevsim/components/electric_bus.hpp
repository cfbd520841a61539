#pragma once
/// @file
/// The electric bus: the node where the battery, the traction motor(s),
/// the generator and the electric accessories meet. Its balance is
/// explicit: battery demand = Σ motor electrical power + accessories −
/// generator output; whatever the battery cannot supply is a shortfall,
/// whatever it cannot accept is dumped (a real controller would reduce
/// regeneration and use the friction brakes).
#include <cmath>

#include <hevsim/components/battery.hpp>

namespace hevsim {

/// One step of the bus.
struct bus_output {
  double demand_W = 0.0;     ///< what the loads asked of the battery (> 0 discharging)
  battery_output battery{};  ///< what the battery did
  double shortfall_W = 0.0;  ///< > 0: the loads got less than they needed (not delivered)
  double dumped_W = 0.0;     ///< > 0: generated or regenerated power the battery could not take
};

struct electric_bus {
  /// Balances the bus for one step and steps the battery.
  template <Battery B>
  [[nodiscard]] static bus_output step(const B& battery, battery_state& s, double motors_W, double accessories_W,
                                       double generator_W, double dt_s) noexcept {
    bus_output o;
    o.demand_W = motors_W + accessories_W - generator_W;
    o.battery = battery.step(s, o.demand_W, dt_s);
    const double gap = o.demand_W - o.battery.terminal_W;
    if (gap > 0.0) o.shortfall_W = gap;
    else o.dumped_W = -gap;
    return o;
  }
};

}  // namespace hevsim
