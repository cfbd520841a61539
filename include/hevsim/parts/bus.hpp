#pragma once
/// @file
/// The DC bus: the node where the traction machine(s), the loads, the
/// sources and the battery meet. Its balance is explicit: battery demand =
/// traction + Σ loads − Σ sources. What the battery cannot supply is not
/// delivered (unserved); what it cannot accept goes to the friction brakes
/// (a real controller would cut regeneration by as much).
///
/// A bus part is a load (`bus_W(ctx, state, io)`, no command) or a source
/// (`bus_W(ctx, state, command, io)`: the energy manager's command), and
/// returns the power it draws from the bus (W; < 0 when it supplies); or a
/// storage beside the battery (`take(ctx, state, demand, io)`, BusStorage).
/// Loads are summed before the controller is asked (it may follow them),
/// sources after, then the storages take their shares.
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/at.hpp>

#include <cmath>
#include <cstddef>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// Electric accessories: a constant load while the key is on.
struct bus_accessories {
  static constexpr const char* name = "accessories";
  double power_W = 500.0;  ///< while the key is on, W; >= 0

  void validate() const {
    if (!(power_W >= 0.0) || !std::isfinite(power_W))
      throw data_error(hevsim::detail::concat("bus_accessories: power_W must be >= 0, is ", power_W));
  }
  [[nodiscard]] double bus_W(const step_context& ctx, no_state&, part_io<bus_accessories> io) const noexcept {
    const double p = ctx.key ? power_W : 0.0;
    io.book.flows.sinks.accessories += p;
    return p;
  }
};

/// A bus part that draws without a command (a load).
template <class P>
concept BusLoad = requires(const P& p, const step_context& ctx, state_of<P>& s, part_io<P> io) {
  { p.bus_W(ctx, s, io) } noexcept -> std::convertible_to<double>;
};

/// A storage on the bus beside the battery (an ultracapacitor): offered the
/// bus's demand once the drive, the loads and the sources are summed (W,
/// > 0 discharging), it takes a share by its own law within its window and
/// returns what it delivers (< 0 absorbs); the battery settles the rest,
/// delivering exactly that unless it is limited (then what it cannot is not
/// delivered, or braked). Storages are offered the demand in the order given.
template <class P>
concept BusStorage = requires(const P& p, const step_context& ctx, state_of<P>& s, double demand_W, part_io<P> io) {
  { p.take(ctx, s, demand_W, io) } noexcept -> std::convertible_to<double>;
};

/// The battery on the bus and what settles there. `Parts` are the loads and
/// sources, stepped in the order given.
template <Battery B, class... Parts>
struct dc_bus {
  static constexpr const char* name = "battery";
  using state_type = battery_state;
  using parts_type = boost::hana::tuple<Parts...>;
  static constexpr bool has_storage = true;

  B battery;
  parts_type parts{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, terminal_W),  ///< delivered (> 0 discharging)
      (double, voltage_V),
      (double, current_A),
      (double, soc)
    );
  };

  dc_bus(B b, Parts... p) : battery(std::move(b)), parts(std::move(p)...) {}

  /// Settles the bus for `demand_W` (traction, loads and sources summed)
  /// and books the battery: its loss, its change of stored energy, and a
  /// shortfall or a charge it would not take.
  void settle(const step_context& ctx, state_type& s, double demand_W, part_io<dc_bus> io) const noexcept {
    const battery_output b = battery.step(s, demand_W, ctx.dt_s);
    const double gap = demand_W - b.terminal_W;
    const double shortfall = gap > 0.0 ? gap : 0.0, dumped = gap > 0.0 ? 0.0 : -gap;
    auto& bk = io.book;
    bk.events.battery_power_limited = b.power_limited;
    bk.events.soc_limited = b.soc_limited;
    bk.events.battery_shortfall_W = shortfall + dumped;
    bk.flows.sources.unserved += shortfall;
    bk.flows.sinks.brakes += dumped;
    HEVSIM_LOSS(b.loss_W, b.terminal_W);
    bk.flows.sinks.battery_loss += b.loss_W;
    bk.flows.stored.battery += -b.chemical_W;
    io.signals.terminal_W = b.terminal_W;
    io.signals.voltage_V = b.terminal_V;
    io.signals.current_A = b.current_A;
    io.signals.soc = s.soc;
  }
};

/// No storage on the bus.
struct no_battery {
  [[nodiscard]] static battery_output step(battery_state&, double, double) noexcept { return {}; }
  [[nodiscard]] static double max_discharge_W(const battery_state&) noexcept { return 0.0; }
  [[nodiscard]] static double nominal_voltage() noexcept { return 0.0; }
  [[nodiscard]] static double capacity_Ah() noexcept { return 0.0; }
};

/// No electric bus at all (a conventional car: its accessories hang on the
/// crankshaft). Nothing may be drawn from it.
template <>
struct dc_bus<no_battery> {
  static constexpr const char* name = "bus";
  using state_type = battery_state;
  using parts_type = boost::hana::tuple<>;
  static constexpr bool has_storage = false;

  no_battery battery{};
  parts_type parts{};

  void settle(const step_context&, state_type&, double demand_W, part_io<dc_bus> io) const noexcept {
    HEVSIM_ASSERT(demand_W == 0.0, "a powertrain without a bus drew power from it");
    (void)demand_W;
    (void)io;
  }
};
using no_bus = dc_bus<no_battery>;

}  // namespace hevsim::parts
