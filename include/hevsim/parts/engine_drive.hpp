#pragma once
/// @file
/// An engine as the drive at the end of a shaft chain (the conventional
/// car): a friction clutch between the chain and the crankshaft, the
/// accessories on the crankshaft, the engine's full-load curve and fuel map
/// with closed-throttle braking and fuel cut-off.
///
/// The clutch: engaged when the input shaft turns at least at idle speed;
/// below it, driving, it slips with the engine at idle (the slip is its
/// loss); coasting, it opens and the brakes take the wheels' power. In
/// overrun the engine absorbs at most its closed-throttle torque plus the
/// accessories: the drive asks the chain again for the wheel power whose
/// input demand the engine can take, and leaves the rest to the brakes at
/// the wheels (the chain's feedback, see composed::driveline).
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/engine_use.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// What the engine drive sees at the chain's demand (nothing is decided
/// before the command: the engine drive has no source to manage).
struct engine_preview {
  shaft in;
  [[nodiscard]] static constexpr double bus_W() noexcept { return 0.0; }
};

template <class Engine, EngineColdStart ColdStart = linear_cold_start>
struct engine_drive {
  static constexpr const char* name = "engine";

  using state_type = engine_run_state;

  Engine engine;
  double accessory_W = 500.0;  ///< on the crankshaft while the key is on, W; >= 0
  ColdStart cold_start{};
  /// Lowest engine speed of fuel cut-off in overrun, rad/s; >= 0. Below it
  /// an engine control unit keeps the engine fired (it would stall, and the
  /// converter no longer holds it up), so in overrun the drive line is let
  /// go and the engine idles while the brakes slow the car. 0: fuel is cut
  /// down to idle speed.
  double fuel_cut_min_rad_s = 0.0;

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, speed_rad_s),
      (double, torque_Nm),
      (double, crank_W),       ///< negative when motored (overrun)
      (double, fuel_W),
      (double, efficiency),
      (double, clutch_slip_W)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_limit, torque_limit),       ///< demand above the full-load torque; excess N·m
      (part_edge, map_edge),            ///< the fuel look-up held at the map's edge
      (part_count, map_extrapolated),   ///< the look-up extrapolated (below the map's lowest torque row)
      (part_count, on)                  ///< running
    );
  };

  void validate() const {
    if (!(accessory_W >= 0.0) || !std::isfinite(accessory_W))
      throw data_error(hevsim::detail::concat("engine_drive: accessory_W must be >= 0, is ", accessory_W));
    if (!(fuel_cut_min_rad_s >= 0.0) || !std::isfinite(fuel_cut_min_rad_s))
      throw data_error(hevsim::detail::concat("engine_drive: fuel_cut_min_rad_s must be >= 0, is ", fuel_cut_min_rad_s));
    if constexpr (requires { cold_start.validate(); }) cold_start.validate();
  }

  [[nodiscard]] const Engine& mover() const noexcept { return engine; }
  /// The load on the crankshaft besides the chain (a shift schedule counts it).
  [[nodiscard]] double shaft_load_W(const step_context& ctx) const noexcept { return ctx.key ? accessory_W : 0.0; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }

  [[nodiscard]] engine_preview preview(const step_context&, const shaft& in) const noexcept { return {in}; }

  template <class Driveline>
  double solve(const step_context& ctx, state_type& s, const engine_preview& v, const source_command&, Driveline& dl,
               part_io<engine_drive> io) const noexcept {
    auto& b = io.book;
    const double acc = shaft_load_W(ctx);
    const double p_w = dl.wheel_W();
    const double w_in = v.in.speed_rad_s, w_idle = engine.idle_speed();
    const bool engaged = ctx.moving && w_in >= w_idle;
    const bool can_cut = w_in >= fuel_cut_min_rad_s;  // overrun may be held by the engine
    double w_e = 0.0, shaft_W = 0.0, slip = 0.0;
    if (!ctx.key) {
      // Engine off: nothing can drive; whatever must be absorbed is braked.
      if (ctx.moving) {  // at rest the wheels brake what there is
        dl.disengage();
        if (p_w > 0.0) b.flows.sources.unserved += p_w;
        else b.flows.sinks.brakes += -p_w;
      }
    } else if (!ctx.moving || (p_w < 0.0 && (!engaged || !can_cut))) {
      // At rest (the wheels brake what there is) or coasting with the clutch open.
      if (ctx.moving) {
        dl.disengage();
        b.flows.sinks.brakes += std::max(0.0, -p_w);
      }
      w_e = w_idle;
      shaft_W = acc + (ctx.moving ? 0.0 : v.in.power_W);  // at rest: what the chain still draws (a stalled converter)
    } else if (p_w >= 0.0) {
      const double gb_in = v.in.power_W;
      if (engaged) {
        w_e = w_in;
        shaft_W = gb_in + acc;
      } else {  // launch: the clutch slips with the engine at idle speed
        const double t_clutch = gb_in / w_in;
        w_e = w_idle;
        slip = t_clutch * (w_idle - w_in);
        shaft_W = t_clutch * w_idle + acc;
      }
    } else {
      // Overrun in gear: closed throttle and accessories absorb what they can.
      w_e = w_in;
      const double absorb_max = -engine.closed_throttle_torque(w_e) * w_e + acc;
      double gb_in = v.in.power_W;
      if (-gb_in > absorb_max) {
        // Exact for a gearbox, whose losses are proportional; close for a CVT's map.
        double wheel_limit = p_w * absorb_max / -gb_in;
        double limited_in = dl.resolve(wheel_limit).power_W;
        if constexpr (Driveline::affine_losses) {
          // A drag adds a constant at the gear and speed: one secant step is exact.
          wheel_limit += (-absorb_max - limited_in) * (wheel_limit - p_w) / (limited_in - gb_in);
          limited_in = dl.resolve(wheel_limit).power_W;
        }
        b.flows.sinks.brakes += wheel_limit - p_w;
        gb_in = limited_in;
      }
      shaft_W = gb_in + acc;
    }

    double torque = w_e > 0.0 ? shaft_W / w_e : 0.0;
    if (w_e > 0.0) {  // full load: deliver what the engine can, count the rest as not delivered
      const double held = within_full_load(engine, w_e, torque, io.own.torque_limit);
      if (held < torque) b.flows.sources.unserved += (torque - held) * w_e;
      torque = held;
    }
    const double crank = torque * w_e;
    double fuel = 0.0;
    if (w_e > 0.0) {
      const engine_fuel ef = running_engine_fuel(engine, cold_start, s, ctx, w_e, torque, engine_events_of(io.own));
      fuel = ef.fuel_W;  // zero at or below the closed-throttle torque (fuel cut)
      io.own.map_extrapolated.raise_if(ef.extrapolated && torque > 0.0);
    } else {
      rest_engine(cold_start, s, ctx);
    }
    HEVSIM_LOSS(slip, shaft_W);
    book_engine(b, fuel, crank);
    b.flows.sinks.clutch += slip;
    b.flows.sinks.accessories += acc;
    io.signals.speed_rad_s = w_e;
    io.signals.torque_Nm = torque;
    io.signals.crank_W = crank;
    io.signals.fuel_W = fuel;
    io.signals.efficiency = fuel > 0.0 ? crank / fuel : 0.0;
    io.signals.clutch_slip_W = slip;
    return 0.0;
  }
};

}  // namespace hevsim::parts
