#pragma once
/// @file
/// An engine and a motor on one shaft (the motor through a torque coupler
/// of fixed ratio) behind a launch clutch: the drive of the thesis's
/// parallel hybrid. Below the clutch's minimum shaft speed the shaft is held
/// at that speed and the clutch slips when driving, or opens when coasting
/// (the brakes take the wheels' power). The energy manager commands the
/// engine's power; the motor takes the rest within its envelope. A braking
/// demand the motor cannot absorb first throttles the engine back; what the
/// shaft still cannot take or give is left at the wheels (limit_at_wheels).
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/engine_use.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// The shaft the energy manager sees: its speed and the power it must carry.
struct coupler_preview {
  double shaft_rad_s = 0.0;  ///< engine-side shaft speed (>= the clutch's minimum)
  double shaft_W = 0.0;      ///< power the shaft must deliver (after clutch slip; 0 when open)
  double slip_W = 0.0;       ///< clutch slip at launch
  bool open = false;         ///< the clutch is open (at rest or coasting below its speed)
  double gearbox_in_rad_s = 0.0;  ///< the chain's demand at the gearbox input
  double gearbox_in_W = 0.0;
  [[nodiscard]] static constexpr double bus_W() noexcept { return 0.0; }  ///< decided by the command
};

template <class Engine, class Motor = map_motor, EngineColdStart ColdStart = linear_cold_start>
struct coupler_drive {
  static constexpr const char* name = "coupler";

  using state_type = engine_run_state;

  Engine engine;
  Motor motor;
  double motor_ratio = 1.65;                           ///< motor speed / shaft speed; > 0
  double min_shaft_speed_rad_s = 1000.0 * units::rpm;  ///< below it the clutch slips; > 0
  ColdStart cold_start{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, shaft_rad_s),
      (double, engine_mode),
      (double, engine_Nm),
      (double, engine_W),
      (double, fuel_W),
      (double, motor_rad_s),
      (double, motor_Nm),
      (double, motor_elec_W),
      (double, motor_efficiency),
      (double, clutch_slip_W)
    );
  };

  void validate() const {
    if (!(motor_ratio > 0.0)) throw data_error(hevsim::detail::concat("coupler_drive: motor_ratio must be > 0, is ", motor_ratio));
    if (!(min_shaft_speed_rad_s > 0.0))
      throw data_error(hevsim::detail::concat("coupler_drive: min_shaft_speed_rad_s must be > 0, is ", min_shaft_speed_rad_s));
  }

  /// The gearbox's shift schedule sees the engine.
  [[nodiscard]] const Engine& mover() const noexcept { return engine; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }

  [[nodiscard]] coupler_preview preview(const step_context& ctx, const shaft& in) const noexcept {
    coupler_preview v;
    const double w_in = in.speed_rad_s, gb_in = in.power_W;
    v.gearbox_in_rad_s = w_in;
    v.gearbox_in_W = gb_in;
    v.shaft_rad_s = std::max(w_in, min_shaft_speed_rad_s);
    v.shaft_W = gb_in;
    if (ctx.moving && w_in < min_shaft_speed_rad_s && gb_in > 0.0) {
      const double t_clutch = gb_in / w_in;
      v.shaft_W = t_clutch * v.shaft_rad_s;
      v.slip_W = v.shaft_W - gb_in;
    } else if (!ctx.moving || w_in < min_shaft_speed_rad_s) {
      v.open = true;  // nothing crosses it
      v.shaft_W = 0.0;
    }
    return v;
  }

  template <class Driveline>
  double solve(const step_context& ctx, state_type& s, const coupler_preview& first, const source_command& cmd,
               Driveline& dl, part_io<coupler_drive> io) const noexcept {
    auto& b = io.book;
    coupler_preview v = first;
    if (v.open && ctx.moving && dl.wheel_W() < 0.0) {
      // Coasting with the clutch open: the brakes take it at the wheels.
      b.flows.sinks.brakes += -dl.wheel_W();
      dl.disengage();
    }
    const double w_s = v.shaft_rad_s;
    double t_e = 0.0;
    if (cmd.mode == engine_mode::deliver) t_e = within_full_load(engine, w_s, cmd.power_W / w_s, b.events);
    double p_eng = t_e * w_s;

    // The motor takes the rest, within its envelope; a charge it cannot
    // absorb first throttles the engine back.
    const double w_m = w_s * motor_ratio;
    double t_m = (v.shaft_W - p_eng) / w_m;
    const auto [t_lo, t_hi] = envelope_of(motor, w_m);
    if (t_m > t_hi || t_m < t_lo) {
      b.events.motor_torque_limited = true;
      b.events.motor_torque_excess_Nm = t_m > t_hi ? t_m - t_hi : t_lo - t_m;
      const double t_lim = t_m > t_hi ? t_hi : t_lo;
      if (t_m < t_lo) {
        const double cut = std::min((t_lo - t_m) * w_m, p_eng);
        p_eng -= cut;
        t_e = p_eng / w_s;
      }
      // What the shaft can carry with the motor at its limit, as the chain sees it.
      const double achievable_shaft = p_eng + t_lim * w_m;
      const bool beyond = t_m > t_hi ? achievable_shaft < v.shaft_W : achievable_shaft > v.shaft_W;
      if (beyond && !v.open && achievable_shaft * v.shaft_W > 0.0) {
        const shaft in = limit_at_wheels(dl, {first.gearbox_in_rad_s, first.gearbox_in_W},
                                         first.gearbox_in_W * (achievable_shaft / v.shaft_W), b);
        v = preview(ctx, in);
      }
      t_m = std::clamp((v.shaft_W - p_eng) / w_m, t_lo, t_hi);
      const double rest = v.shaft_W - p_eng - t_m * w_m;  // a sliver of round-off, at the shaft
      if (rest > 0.0) b.flows.sources.unserved += rest;
      else b.flows.sinks.brakes += -rest;
    }
    // At rest with nothing to do the machine is stopped (no idle losses).
    const bool turning = ctx.moving || p_eng > 0.0 || t_m != 0.0;
    const motor_point mp = turning ? motor.run(w_m, t_m) : motor_point{0, 0, 0, 0, false, false};
    b.events.motor_map_outside = b.events.motor_map_outside || mp.outside_map;

    const double fuel =
        is_running(cmd.mode) ? running_engine_fuel(engine, cold_start, s, ctx, w_s, t_e, b.events).fuel_W : 0.0;
    if (!is_running(cmd.mode)) rest_engine(cold_start, s, ctx);  // a warm-up model cools while the engine is off
    HEVSIM_LOSS(v.slip_W, v.shaft_W);
    HEVSIM_LOSS(mp.electrical_W - mp.mechanical_W, mp.mechanical_W);
    book_engine(b, fuel, p_eng);
    b.flows.sinks.clutch += v.slip_W;
    b.flows.sinks.motor_loss += mp.electrical_W - mp.mechanical_W;
    b.motor_electrical_W += mp.electrical_W;
    auto& g = io.signals;
    g.shaft_rad_s = w_s;
    g.engine_mode = static_cast<double>(cmd.mode);
    g.engine_Nm = t_e;
    g.engine_W = p_eng;
    g.fuel_W = fuel;
    g.motor_rad_s = w_m;
    g.motor_Nm = t_m;
    g.motor_elec_W = mp.electrical_W;
    g.motor_efficiency = mp.efficiency;
    g.clutch_slip_W = v.slip_W;
    return mp.electrical_W;
  }
};

}  // namespace hevsim::parts
