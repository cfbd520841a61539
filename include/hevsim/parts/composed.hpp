#pragma once
/// @file
/// `composed<Wheels, chain<Shaft...>, Drive, Bus, Control>`: a powertrain
/// assembled from parts. One generic step runs every composition:
///
/// 1. the wheels book the road load and hand the drive line its demand
///    (friction brakes take what may not be regenerated);
/// 2. each shaft part of the chain, wheel side first, is configured
///    (`select`: a gear, given the machine at the drive end) and carries the
///    demand to its source side (`solve`), booking its loss;
/// 3. the drive previews the demand within its window (`preview`: torque
///    envelope, what it would draw from the bus);
/// 4. the bus loads are stepped; the energy manager sees the previous SoC,
///    the drive's demand and preview and the loads, and commands the
///    sources;
/// 5. the drive solves with the command (`solve`, the one place where a
///    feedback between a limit and the command is resolved), the bus
///    sources deliver, and the battery settles the bus.
///
/// State, signals and books are the parts' own: the powertrain's state is a
/// struct of its parts' states, its recorded signals are its parts'
/// signals named `<part>.<signal>`, and the lines a part declares for
/// itself are integrated as `<part>.<line>`.
#include <boost/hana/at.hpp>
#include <boost/hana/tuple.hpp>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/bus.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/part.hpp>
#include <hevsim/parts/wheels.hpp>

namespace hevsim::parts {

/// Shaft parts in series, wheel side first.
template <class... Parts>
struct chain {
  boost::hana::tuple<Parts...> parts;
  chain() = default;
  explicit chain(Parts... p) : parts(std::move(p)...) {}
};

/// A shaft part: `solve(ctx, state, wheel-side shaft)` → a `flow_type`
/// whose `in` is the source-side shaft (pure, so that a drive may ask the
/// chain again), `free(flow)` → the same flow carrying nothing (a clutch
/// open at the drive), and `book(flow, io)` that books a flow. Optionally
/// `select(ctx, state, shaft, drive, io)`, the configuration phase (a gear),
/// and `carry_events(first, second)` for what a second solve must keep.
template <class P>
concept ShaftPart = NamedPart<P> && requires(const P& p, const step_context& ctx, const state_of<P>& s,
                                             const shaft& out, const typename P::flow_type& f, part_io<P> io) {
  { p.solve(ctx, s, out) } noexcept -> std::same_as<typename P::flow_type>;
  { p.free(f) } noexcept -> std::same_as<typename P::flow_type>;
  { f.in } -> std::convertible_to<shaft>;
  { p.book(f, io) } noexcept;
};

/// A drive: `mover()`, `preview(ctx, shaft)` and
/// `solve(ctx, state, preview, command, driveline, io)` → bus power, where
/// `driveline` is the composed powertrain's handle on the chain (see
/// composed::driveline): the one place where a drive's limit feeds back
/// into the chain.
template <class D>
concept Drive = NamedPart<D> && requires(const D& d, const step_context& ctx, const shaft& in) {
  d.mover();
  { d.preview(ctx, in) } noexcept;
};

/// A bus source: `bus_W(ctx, state, command, io)` → power drawn (< 0 supplied).
template <class P>
concept BusSource = requires(const P& p, const step_context& ctx, state_of<P>& s, const source_command& cmd,
                             part_io<P> io) {
  { p.bus_W(ctx, s, cmd, io) } noexcept -> std::convertible_to<double>;
};

template <class P>
concept BusPart = NamedPart<P> && (BusLoad<P> || BusSource<P>);

/// Vehicle-level parameters of a composed powertrain.
struct composed_params {
  std::string vehicle_id;
  vehicle_body body;
  double initial_soc = 0.7;  ///< [0, 1]
};

template <class Wheels, class Chain, class Drive_, class Bus, class Control,
          AccelerationScheme Accel = five_point_acceleration>
class composed;

template <class Wheels, class... Shaft, class Drive_, Battery B, class... BusParts, class Control,
          AccelerationScheme Accel>
class composed<Wheels, chain<Shaft...>, Drive_, dc_bus<B, BusParts...>, Control, Accel> {
  static_assert((ShaftPart<Shaft> && ...),
                "every part of the chain must be a ShaftPart: a name, a flow_type with `in`, and noexcept "
                "solve(ctx, state, shaft) -> flow_type, free(flow) -> flow_type and book(flow, io)");
  static_assert(Drive<Drive_>, "the drive must model Drive: a name, mover(), preview(ctx, shaft) noexcept and "
                               "solve(ctx, state, preview, command, driveline, io) noexcept -> bus power");
  static_assert((BusPart<BusParts> && ...),
                "every bus part must be a BusLoad (bus_W(ctx, state, io)) or a BusSource (bus_W(ctx, state, "
                "command, io)) with a name");

  using bus_type = dc_bus<B, BusParts...>;
  static constexpr std::size_t n_chain = sizeof...(Shaft);
  static constexpr std::size_t n_bus = sizeof...(BusParts);
  // Book indices: wheels, chain..., drive, bus parts..., battery, controller.
  static constexpr std::size_t i_drive = 1 + n_chain;
  static constexpr std::size_t i_bus_parts = i_drive + 1;
  static constexpr std::size_t i_battery = i_bus_parts + n_bus;
  static constexpr std::size_t i_control = i_battery + 1;

 public:
  using acceleration = Accel;
  using params = composed_params;

  struct state_type {
    boost::hana::tuple<state_of<Shaft>...> chain{};
    state_of<Drive_> drive{};
    battery_state battery{};
    boost::hana::tuple<state_of<BusParts>...> bus{};
    state_of<Control> control{};
  };

  /// Recorded signals, grouped by part (the bus's own only where it stores energy).
  struct point_type {
    signals_of<Wheels> wheels;
    boost::hana::tuple<signals_of<Shaft>...> chain;
    signals_of<Drive_> drive;
    boost::hana::tuple<signals_of<BusParts>...> bus;
    signals_of<bus_type> battery;

    template <class F>
    void for_each_signal(F&& f) const {
      auto group = [&](const char* part, const auto& s) {
        hevsim::detail::for_each_member(s, [&](const char* n, const auto& v) { f(part, n, static_cast<double>(v)); });
      };
      group(Wheels::name, wheels);
      each_(chain, std::index_sequence_for<Shaft...>{}, [&](auto i, const auto& s) {
        using P = std::tuple_element_t<decltype(i)::value, std::tuple<Shaft...>>;
        group(P::name, s);
      });
      group(Drive_::name, drive);
      each_(bus, std::index_sequence_for<BusParts...>{}, [&](auto i, const auto& s) {
        using P = std::tuple_element_t<decltype(i)::value, std::tuple<BusParts...>>;
        group(P::name, s);
      });
      group(bus_type::name, battery);
    }

   private:
    template <class T, std::size_t... I, class G>
    static void each_(const T& t, std::index_sequence<I...>, G&& g) {
      (g(std::integral_constant<std::size_t, I>{}, boost::hana::at_c<I>(t)), ...);
    }
  };

  using books_type = boost::hana::tuple<book_of<Wheels>, book_of<Shaft>..., book_of<Drive_>, book_of<BusParts>...,
                                        book_of<bus_type>, book_of<Control>>;

  /// One step's output: the core book, the signals and the parts' books.
  struct output_type : step_book {
    point_type point;  ///< left unset by construction: every part sets all its signals each step
    books_type parts{};
    static constexpr std::array<const char*, 4 + n_chain + n_bus> part_book_names() noexcept {
      return {Wheels::name, Shaft::name..., Drive_::name, BusParts::name..., bus_type::name, Control::name};
    }
  };

  /// A drive's handle on the shaft chain behind it: the wheel-side demand,
  /// and the chain solved again at another wheel power. What the drive
  /// cannot take or give is then left at the wheels (friction brakes, or
  /// not delivered), and the chain's losses follow what it carries.
  class driveline {
   public:
    /// Whether some part of the chain loses a power that does not scale
    /// with what it carries (a drag torque: `static constexpr bool
    /// affine_losses = true`), so that a drive's limit is found by a
    /// secant step rather than by proportion (see limit_at_wheels).
    static constexpr bool affine_losses = (detail::has_affine_losses<Shaft>() || ...);

    [[nodiscard]] const shaft& wheel() const noexcept { return wheel_; }
    [[nodiscard]] double wheel_W() const noexcept { return wheel_.power_W; }
    /// The chain solved again for `wheel_W` at the wheels (the gear kept);
    /// returns the new demand at the drive's shaft.
    shaft resolve(double wheel_W) noexcept {
      return pt_.resolve_chain_(ctx_, s_, shaft{wheel_.speed_rad_s, wheel_W}, flows_,
                                std::index_sequence_for<Shaft...>{});
    }
    /// The chain carries nothing (a clutch at the drive open, or no drive
    /// at all): its parts book no loss; what the wheels ask is the drive's
    /// to book (not delivered, or braked).
    void disengage() noexcept { pt_.free_chain_(flows_, std::index_sequence_for<Shaft...>{}); }

   private:
    friend class composed;
    using flows_type = boost::hana::tuple<typename Shaft::flow_type...>;
    driveline(const composed& pt, const step_context& ctx, const state_type& s, shaft wheel, flows_type& flows)
        : pt_(pt), ctx_(ctx), s_(s), wheel_(wheel), flows_(flows) {}
    const composed& pt_;
    const step_context& ctx_;
    const state_type& s_;
    shaft wheel_;
    flows_type& flows_;
  };

  /// @throws data_error if the body, the initial SoC or a part's parameters are out of range.
  composed(params p, Wheels wheels, chain<Shaft...> shafts, Drive_ drive, bus_type bus, Control control = {})
      : p_(std::move(p)), wheels_(std::move(wheels)), chain_(std::move(shafts)), drive_(std::move(drive)),
        bus_(std::move(bus)), control_(std::move(control)) {
    p_.body.validate();
    if (!(p_.initial_soc >= 0.0 && p_.initial_soc <= 1.0))
      throw data_error(hevsim::detail::concat("composed '", p_.vehicle_id, "': initial_soc out of range (",
                                              p_.initial_soc, ")"));
    auto check = [](const auto& part) {
      if constexpr (requires { part.validate(); }) part.validate();
    };
    check(wheels_);
    boost::hana::for_each(chain_.parts, check);
    check(drive_);
    boost::hana::for_each(bus_.parts, check);
    check(control_);
  }

  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept {
    state_type s;
    s.battery.soc = p_.initial_soc;
    return s;
  }

  [[nodiscard]] output_type step(state_type& s, const drive_cycle& c, std::size_t k) const noexcept {
    return step(s, c, k, road_load<Accel>(p_.body, c, k));
  }
  /// The same step with the road load of sample k given (a prepared_cycle's,
  /// computed once for this body and acceleration scheme).
  [[nodiscard]] output_type step(state_type& s, const drive_cycle& c, std::size_t k,
                                 const road_demand& d) const noexcept {
    output_type out;
    const step_context ctx{c, k, c.dt_s, c.key_is_on(k), d, wheels_.moving(d)};

    // 1.–2. Wheels, then the shaft chain toward the drive: configured and
    // solved part by part; booked once the drive has settled what it carries.
    const shaft wheel = wheels_.solve(ctx, io<0, Wheels>(out, out.point.wheels));
    typename driveline::flows_type flows;
    const shaft demand = select_chain_(ctx, s, wheel, flows, out, std::index_sequence_for<Shaft...>{});
    driveline dl(*this, ctx, s, wheel, flows);

    // 3.–4. The drive's window, the loads, the manager's command.
    const auto preview = drive_.preview(ctx, demand);
    double loads_W = 0.0;
    bus_loads_(ctx, s, loads_W, out, std::index_sequence_for<BusParts...>{});
    using view_type = control_view<Drive_, std::remove_cvref_t<decltype(preview)>>;
    static_assert(EnergyManager<Control, view_type>,
                  "the controller must model EnergyManager: command(state, control_view) noexcept -> source_command");
    const view_type view{ctx, s.battery.soc, demand, drive_, preview, loads_W};
    const source_command cmd = control_.command(s.control, view);

    // 5. The drive, the sources, the battery.
    double bus_W = drive_.solve(ctx, s.drive, preview, cmd, dl, io<i_drive, Drive_>(out, out.point.drive)) + loads_W;
    book_chain_(flows, out, std::index_sequence_for<Shaft...>{});
    bus_sources_(ctx, s, cmd, bus_W, out, std::index_sequence_for<BusParts...>{});
    bus_.settle(ctx, s.battery, bus_W, io<i_battery, bus_type>(out, out.point.battery));
    if constexpr (requires { drive_.settled(0.0, io<i_drive, Drive_>(out, out.point.drive)); })
      drive_.settled(out.point.battery.terminal_W, io<i_drive, Drive_>(out, out.point.drive));
    if constexpr (requires { control_.update(s.control, s.battery.soc); }) control_.update(s.control, s.battery.soc);
    out.events.unserved_W = out.flows.sources.unserved;
    return out;
  }

  [[nodiscard]] reporting_units conventions() const noexcept { return {units::mile, units::gasoline_gallon_epa_J}; }
  [[nodiscard]] const std::string& vehicle_id() const noexcept { return p_.vehicle_id; }
  [[nodiscard]] std::string variant_name() const { return "default"; }
  /// Energy per litre of the fuel: the drive's (an engine), else that of the
  /// first bus source that burns one; infinite without one.
  [[nodiscard]] double fuel_J_per_L() const noexcept {
    if constexpr (requires { drive_.fuel_J_per_L(); }) return drive_.fuel_J_per_L();
    double e = std::numeric_limits<double>::infinity();
    bool found = false;
    boost::hana::for_each(bus_.parts, [&](const auto& p) {
      if constexpr (requires { p.fuel_J_per_L(); })
        if (!found) e = p.fuel_J_per_L(), found = true;
    });
    return e;
  }
  [[nodiscard]] double state_of_charge(const state_type& s) const noexcept
    requires(bus_type::has_storage)
  {
    return s.battery.soc;
  }

  /// A copy that starts from another SoC (the runs of an SoC correction).
  [[nodiscard]] composed with_initial_soc(double soc) const
    requires(bus_type::has_storage)
  {
    composed copy = *this;
    copy.p_.initial_soc = soc;
    return copy;
  }

  /// The same parts under another energy manager (an optimal plan, ECMS).
  template <class Other>
  [[nodiscard]] composed<Wheels, chain<Shaft...>, Drive_, bus_type, Other, Accel> with_control(Other c) const {
    return composed<Wheels, chain<Shaft...>, Drive_, bus_type, Other, Accel>(p_, wheels_, chain_, drive_, bus_,
                                                                             std::move(c));
  }

  [[nodiscard]] const params& parameters() const noexcept { return p_; }
  [[nodiscard]] const vehicle_body& body() const noexcept { return p_.body; }
  [[nodiscard]] const Wheels& wheels() const noexcept { return wheels_; }
  template <std::size_t I>
  [[nodiscard]] const auto& shaft_part() const noexcept { return boost::hana::at_c<I>(chain_.parts); }
  [[nodiscard]] const Drive_& drive() const noexcept { return drive_; }
  [[nodiscard]] const bus_type& bus() const noexcept { return bus_; }
  [[nodiscard]] const B& battery() const noexcept
    requires(bus_type::has_storage)
  {
    return bus_.battery;
  }
  template <std::size_t I>
  [[nodiscard]] const auto& bus_part() const noexcept { return boost::hana::at_c<I>(bus_.parts); }
  [[nodiscard]] const Control& controller() const noexcept { return control_; }

 private:
  template <std::size_t I, class P, class Signals>
  static part_io<P> io(output_type& out, Signals& sig) noexcept {
    return {out, boost::hana::at_c<I>(out.parts), sig};
  }

  template <std::size_t I>
  part_io<std::tuple_element_t<I, std::tuple<Shaft...>>> chain_io_(output_type& out) const noexcept {
    return io<1 + I, std::tuple_element_t<I, std::tuple<Shaft...>>>(out, boost::hana::at_c<I>(out.point.chain));
  }
  // First pass: each part, wheel side first, is configured for the demand at
  // its wheel side, then solved.
  template <std::size_t... I>
  shaft select_chain_(const step_context& ctx, state_type& s, shaft demand, typename driveline::flows_type& flows,
                      output_type& out, std::index_sequence<I...>) const noexcept {
    auto one = [&](auto i) {
      constexpr std::size_t k = decltype(i)::value;
      const auto& part = boost::hana::at_c<k>(chain_.parts);
      auto& st = boost::hana::at_c<k>(s.chain);
      if constexpr (requires { part.select(ctx, st, demand, drive_, chain_io_<k>(out)); })
        part.select(ctx, st, demand, drive_, chain_io_<k>(out));
      boost::hana::at_c<k>(flows) = part.solve(ctx, st, demand);
      demand = boost::hana::at_c<k>(flows).in;
    };
    (one(std::integral_constant<std::size_t, I>{}), ...);
    return demand;
  }
  // Again at another wheel power, the configuration kept; what a part
  // reported in the first solve it still reports.
  template <std::size_t... I>
  shaft resolve_chain_(const step_context& ctx, const state_type& s, shaft demand,
                       typename driveline::flows_type& flows, std::index_sequence<I...>) const noexcept {
    auto one = [&](auto i) {
      constexpr std::size_t k = decltype(i)::value;
      const auto& part = boost::hana::at_c<k>(chain_.parts);
      auto f = part.solve(ctx, boost::hana::at_c<k>(s.chain), demand);
      if constexpr (requires { part.carry_events(boost::hana::at_c<k>(flows), f); })
        part.carry_events(boost::hana::at_c<k>(flows), f);
      boost::hana::at_c<k>(flows) = f;
      demand = f.in;
    };
    (one(std::integral_constant<std::size_t, I>{}), ...);
    return demand;
  }
  // Nothing carried: each part's `free(flow)`.
  template <std::size_t... I>
  void free_chain_(typename driveline::flows_type& flows, std::index_sequence<I...>) const noexcept {
    auto one = [&](auto i) {
      constexpr std::size_t k = decltype(i)::value;
      const auto& part = boost::hana::at_c<k>(chain_.parts);
      auto& f = boost::hana::at_c<k>(flows);
      f = part.free(f);
    };
    (one(std::integral_constant<std::size_t, I>{}), ...);
  }
  template <std::size_t... I>
  void book_chain_(const typename driveline::flows_type& flows, output_type& out,
                   std::index_sequence<I...>) const noexcept {
    (boost::hana::at_c<I>(chain_.parts).book(boost::hana::at_c<I>(flows), chain_io_<I>(out)), ...);
  }

  template <std::size_t... I>
  void bus_loads_(const step_context& ctx, state_type& s, double& loads_W, output_type& out,
                  std::index_sequence<I...>) const noexcept {
    (bus_load_<I>(ctx, s, loads_W, out), ...);
  }
  template <std::size_t I>
  void bus_load_(const step_context& ctx, state_type& s, double& loads_W, output_type& out) const noexcept {
    using P = std::tuple_element_t<I, std::tuple<BusParts...>>;
    if constexpr (BusLoad<P>)
      loads_W += boost::hana::at_c<I>(bus_.parts).bus_W(
          ctx, boost::hana::at_c<I>(s.bus), io<i_bus_parts + I, P>(out, boost::hana::at_c<I>(out.point.bus)));
  }
  template <std::size_t... I>
  void bus_sources_(const step_context& ctx, state_type& s, const source_command& cmd, double& bus_W,
                    output_type& out, std::index_sequence<I...>) const noexcept {
    (bus_source_<I>(ctx, s, cmd, bus_W, out), ...);
  }
  template <std::size_t I>
  void bus_source_(const step_context& ctx, state_type& s, const source_command& cmd, double& bus_W,
                   output_type& out) const noexcept {
    using P = std::tuple_element_t<I, std::tuple<BusParts...>>;
    if constexpr (!BusLoad<P>)
      bus_W += boost::hana::at_c<I>(bus_.parts).bus_W(
          ctx, boost::hana::at_c<I>(s.bus), cmd, io<i_bus_parts + I, P>(out, boost::hana::at_c<I>(out.point.bus)));
  }

  params p_;
  Wheels wheels_;
  chain<Shaft...> chain_;
  Drive_ drive_;
  bus_type bus_;
  Control control_;
};

}  // namespace hevsim::parts
