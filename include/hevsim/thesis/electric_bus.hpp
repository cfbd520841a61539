#pragma once
/// @file
/// The electric bus: the node where the battery, the traction motor(s),
/// the generator and the electric accessories meet. Its balance is
/// explicit: battery demand = Σ motor electrical power + accessories −
/// generator output; whatever the battery cannot supply is a shortfall,
/// whatever it cannot accept is dumped (a real controller would reduce
/// regeneration and use the friction brakes). The thesis powertrains'
/// bus; the compositions of parts have their own, parts::dc_bus.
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

/// Steps the bus and books it into a powertrain step output `out` (any
/// output with `events`, `flows` and the point's battery fields): a
/// discharge shortfall is energy the powertrain did not have (unserved), a
/// charge the pack would not take goes to the friction brakes.
template <Battery B, class Out>
battery_output book_bus(const B& battery, battery_state& s, double motors_W, double accessories_W,
                        double generator_W, double dt_s, Out& out) noexcept {
  const bus_output bus = electric_bus::step(battery, s, motors_W, accessories_W, generator_W, dt_s);
  const battery_output& b = bus.battery;
  out.events.battery_power_limited = b.power_limited;
  out.events.soc_limited = b.soc_limited;
  out.events.battery_shortfall_W = bus.shortfall_W + bus.dumped_W;
  out.flows.sources.unserved += bus.shortfall_W;
  out.flows.sinks.brakes += bus.dumped_W;
  out.events.unserved_W = out.flows.sources.unserved;
  out.flows.sinks.battery_loss = b.loss_W;
  out.flows.stored.battery = -b.chemical_W;
  out.point.battery_W = b.terminal_W;
  out.point.battery_V = b.terminal_V;
  out.point.battery_A = b.current_A;
  out.point.soc = s.soc;
  return b;
}

}  // namespace hevsim
