#pragma once
/// @file
/// The P2 hybrid's drive: engine → disconnect clutch (K0) → motor → the
/// gearbox input. The motor sits on the gearbox input shaft and drives or
/// regenerates at any speed; the engine is coupled through K0 when the
/// energy manager runs it and the shaft turns at least at idle (below, it
/// idles declutched). Coupled, it delivers the commanded power within its
/// full-load curve and the motor takes the rest within its envelope (assist
/// or charge). What the motor cannot meet is left at the wheels
/// (limit_at_wheels): a braking demand beyond it first throttles the engine
/// back, then goes to the friction brakes.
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

/// The gearbox-input demand, as the manager sees it.
struct p2_preview {
  shaft in;
  double engine_max_W = 0.0;  ///< what the engine could deliver coupled at this speed (0 below idle)
  [[nodiscard]] static constexpr double bus_W() noexcept { return 0.0; }  ///< decided by the command
};

template <class Engine, class Motor = map_motor, ColdStartModel ColdStart = linear_cold_start>
struct p2_drive {
  static constexpr const char* name = "p2";

  using state_type = engine_run_state;

  Engine engine;
  Motor motor;
  double motor_ratio = 1.0;  ///< motor speed / gearbox input speed; > 0
  ColdStart cold_start{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, shaft_rad_s),   ///< gearbox input
      (double, engine_mode),   ///< engine_mode: 0 off, 1 idle (declutched), 2 deliver (coupled)
      (double, engine_rad_s),
      (double, engine_Nm),
      (double, engine_W),
      (double, fuel_W),
      (double, motor_rad_s),
      (double, motor_Nm),
      (double, motor_elec_W)
    );
  };

  void validate() const {
    if (!(motor_ratio > 0.0)) throw data_error(hevsim::detail::concat("p2_drive: motor_ratio must be > 0, is ", motor_ratio));
  }

  /// The gearbox's shift schedule sees the engine (it keeps the input shaft where the engine can run).
  [[nodiscard]] const Engine& mover() const noexcept { return engine; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }

  [[nodiscard]] p2_preview preview(const step_context& ctx, const shaft& in) const noexcept {
    const bool couplable = ctx.moving && in.speed_rad_s >= engine.idle_speed();
    return {in, couplable ? engine.max_torque(in.speed_rad_s) * in.speed_rad_s : 0.0};
  }

  template <class Driveline>
  double solve(const step_context& ctx, state_type& s, const p2_preview& v, const source_command& cmd, Driveline& dl,
               part_io<p2_drive> io) const noexcept {
    auto& b = io.book;
    shaft in = v.in;
    const bool coupled = cmd.mode == engine_mode::deliver && v.engine_max_W > 0.0;
    const engine_mode mode = coupled ? engine_mode::deliver : is_running(cmd.mode) ? engine_mode::idle : engine_mode::off;
    const double w_e = coupled ? in.speed_rad_s : is_running(mode) ? engine.idle_speed() : 0.0;
    double t_e = coupled ? within_full_load(engine, w_e, std::max(cmd.power_W, 0.0) / w_e, b.events) : 0.0;
    double p_eng = t_e * w_e;  // 0 unless coupled

    // The motor takes the rest within its envelope; beyond it the wheels keep the rest.
    const double w_m = in.speed_rad_s * motor_ratio;
    double t_m = 0.0;
    motor_point mp{0, 0, 0, 0, false, false};
    if (ctx.moving) {
      const torque_envelope e = envelope_of(motor, w_m);
      t_m = rest_within_envelope(dl, in, p_eng, true, w_m, e.min_Nm, e.max_Nm, b);
      if (coupled) t_e = p_eng / w_e;  // throttled back if the motor could not absorb the charge
      mp = motor.run(w_m, t_m);
      b.events.motor_map_outside = b.events.motor_map_outside || mp.outside_map;
    }

    const double fuel =
        is_running(mode) ? running_engine_fuel(engine, cold_start, s, ctx, w_e, t_e, b.events).fuel_W : 0.0;
    HEVSIM_LOSS(mp.electrical_W - mp.mechanical_W, mp.mechanical_W);
    book_engine(b, fuel, p_eng);
    b.flows.sinks.motor_loss += mp.electrical_W - mp.mechanical_W;
    b.motor_electrical_W += mp.electrical_W;
    auto& g = io.signals;
    g.shaft_rad_s = in.speed_rad_s;
    g.engine_mode = static_cast<double>(mode);
    record_engine(g, w_e, t_e, p_eng, fuel);
    g.motor_rad_s = w_m;
    g.motor_Nm = t_m;
    g.motor_elec_W = mp.electrical_W;
    return mp.electrical_W;
  }
};

/// A P2 hybrid's manager: electric below `ev_max_W` of shaft demand while
/// the SoC allows (with hysteresis and a least time between switches); when
/// the engine runs, it delivers the shaft's positive demand plus a charge
/// term toward `soc_target`, and the motor assists or charges with the rest.
/// Off with the key; forced on below `soc_low`.
struct p2_control {
  static constexpr const char* name = "control";

  using state_type = engine_switch;

  double soc_target = 0.6;       ///< (0, 1)
  double soc_low = 0.45;         ///< the engine runs below this
  double charge_gain_W = 50000.0;  ///< W per unit of SoC below target; >= 0
  double ev_max_W = 15000.0;     ///< start when the shaft demand exceeds this, W
  double engine_off_W = 8000.0;  ///< stop when it falls below this, W; <= ev_max_W
  double min_switch_s = 5.0;     ///< least time between starts and stops, s

  void validate() const {
    auto fail = [](const char* f, double v) {
      return data_error(hevsim::detail::concat("p2_control: ", f, " out of range (", v, ")"));
    };
    if (!(soc_target > 0.0 && soc_target < 1.0)) throw fail("soc_target", soc_target);
    if (!(soc_low >= 0.0 && soc_low < soc_target)) throw fail("soc_low", soc_low);
    if (!(charge_gain_W >= 0.0)) throw fail("charge_gain_W", charge_gain_W);
    if (!(engine_off_W >= 0.0 && engine_off_W <= ev_max_W)) throw fail("engine_off_W", engine_off_W);
    if (!(min_switch_s >= 0.0)) throw fail("min_switch_s", min_switch_s);
  }

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    const double demand = v.preview.in.power_W;
    bool want = s.engine_on;
    if (!v.ctx.key) want = false;
    else if (v.soc < soc_low) want = true;
    else if (!s.engine_on) want = demand > ev_max_W;
    else want = !(demand < engine_off_W && v.soc > soc_target);
    const bool forced = !v.ctx.key || v.soc < soc_low;
    if (!s.step(want, forced, v.ctx.dt_s, min_switch_s)) return {};
    const double charge = charge_gain_W * (soc_target - v.soc);
    return {engine_mode::deliver, std::max(std::max(demand, 0.0) + v.loads_W + charge, 0.0), 0.0};
  }
};

}  // namespace hevsim::parts
