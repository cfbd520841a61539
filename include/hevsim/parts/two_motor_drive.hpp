#pragma once
/// @file
/// The two-motor series-parallel hybrid's drive (the layout of current
/// two-motor hybrids): the traction motor (MG2) drives the wheels through a
/// fixed reduction; the engine turns the generator (MG1); a lock-up clutch
/// can couple the engine to the wheels through a fixed gear. Three modes,
/// set by the energy manager:
/// - electric: engine off, MG2 alone;
/// - series: the engine at the commanded speed and power, MG1 turning all of
///   it into bus power, MG2 driving;
/// - engine drive (`couple`): the clutch closed, the engine at the speed the
///   wheels set, delivering the commanded power to the wheel shaft; MG2
///   assists or charges with the rest; MG1 spins unloaded.
/// What MG2 cannot meet is left at the wheels (limit_at_wheels).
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

/// The MG2-shaft demand and the engine speed lock-up would set.
struct two_motor_preview {
  shaft in;
  double locked_engine_rad_s = 0.0;  ///< engine speed with the clutch closed
  [[nodiscard]] static constexpr double bus_W() noexcept { return 0.0; }  ///< decided by the command
};

template <class Engine, class Generator = map_motor, class Motor = map_motor, ColdStartModel ColdStart = linear_cold_start>
struct two_motor_drive {
  static constexpr const char* name = "two_motor";

  using state_type = engine_run_state;

  Engine engine;
  Generator mg1;
  Motor mg2;
  double lockup_ratio = 0.4;      ///< engine speed / MG2 speed with the clutch closed; > 0
  double generator_ratio = 1.0;   ///< MG1 speed / engine speed; > 0
  double engine_max_speed_rad_s = 6000.0 * units::rpm;  ///< > idle
  ColdStart cold_start{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, mode),          ///< 0 electric, 1 series, 2 engine drive (clutch closed)
      (double, engine_rad_s),
      (double, engine_Nm),
      (double, engine_W),
      (double, fuel_W),
      (double, mg1_rad_s),
      (double, mg1_Nm),
      (double, mg1_elec_W),
      (double, mg2_rad_s),
      (double, mg2_Nm),
      (double, mg2_elec_W)
    );
  };

  void validate() const {
    auto fail = [](const char* f, double v) {
      return data_error(hevsim::detail::concat("two_motor_drive: ", f, " out of range (", v, ")"));
    };
    if (!(lockup_ratio > 0.0)) throw fail("lockup_ratio", lockup_ratio);
    if (!(generator_ratio > 0.0)) throw fail("generator_ratio", generator_ratio);
    if (!(engine_max_speed_rad_s > engine.idle_speed())) throw fail("engine_max_speed_rad_s", engine_max_speed_rad_s);
  }

  [[nodiscard]] const Motor& mover() const noexcept { return mg2; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }

  [[nodiscard]] two_motor_preview preview(const step_context&, const shaft& in) const noexcept {
    return {in, in.speed_rad_s * lockup_ratio};
  }

  template <class Driveline>
  double solve(const step_context& ctx, state_type& s, const two_motor_preview& v, const source_command& cmd,
               Driveline& dl, part_io<two_motor_drive> io) const noexcept {
    auto& b = io.book;
    shaft in = v.in;
    const bool on = cmd.mode == engine_mode::deliver;
    const bool locked = on && cmd.couple && ctx.moving && v.locked_engine_rad_s >= engine.idle_speed() &&
                        v.locked_engine_rad_s <= engine_max_speed_rad_s;
    double w_e = 0.0, t_e = 0.0;
    motor_point m1{0, 0, 0, 0, false, false};
    double w_g = 0.0, t_g = 0.0;
    if (locked) {
      w_e = v.locked_engine_rad_s;
      t_e = std::min(std::max(cmd.power_W, 0.0) / w_e, engine.max_torque(w_e));
      w_g = w_e * generator_ratio;
      m1 = mg1.run(w_g, 0.0);  // spins unloaded with the engine
    } else if (on) {
      w_e = std::clamp(cmd.speed_rad_s, engine.idle_speed(), engine_max_speed_rad_s);
      t_e = std::min(std::max(cmd.power_W, 0.0) / w_e, engine.max_torque(w_e));
      // MG1 must absorb the engine's torque within its envelope.
      w_g = w_e * generator_ratio;
      t_e = std::min(t_e, -mg1.min_torque(w_g) * generator_ratio);
      t_g = -t_e / generator_ratio;
      m1 = mg1.run(w_g, t_g);
    }
    double p_eng = t_e * w_e;
    double to_shaft = locked ? p_eng : 0.0;  // engine power on the MG2 shaft

    // MG2 takes the rest within its envelope; beyond it the wheels keep the rest.
    const double w_m = in.speed_rad_s;
    double t_m = 0.0;
    motor_point m2{0, 0, 0, 0, false, false};
    if (ctx.moving) {
      const torque_envelope e = envelope_of(mg2, w_m);
      t_m = rest_within_envelope(dl, in, to_shaft, locked, w_m, e.min_Nm, e.max_Nm, b);
      if (locked && to_shaft != p_eng) {  // throttled back: MG2 could not absorb the charge
        p_eng = to_shaft;
        t_e = p_eng / w_e;
      }
      m2 = mg2.run(w_m, t_m);
    }
    b.events.motor_map_outside = b.events.motor_map_outside || m1.outside_map || m2.outside_map;

    const double fuel = on ? running_engine_fuel(engine, cold_start, s, ctx, w_e, t_e, b.events).fuel_W : 0.0;
    HEVSIM_LOSS(m1.electrical_W - m1.mechanical_W, m1.mechanical_W);
    HEVSIM_LOSS(m2.electrical_W - m2.mechanical_W, m2.mechanical_W);
    book_engine(b, fuel, p_eng);
    // In series the engine's crankshaft power goes into MG1: its loss is what it does not put on the bus.
    b.flows.sinks.generator_loss += m1.electrical_W - m1.mechanical_W;
    b.flows.sinks.motor_loss += m2.electrical_W - m2.mechanical_W;
    b.motor_electrical_W += m2.electrical_W;

    auto& g = io.signals;
    g.mode = !on ? 0.0 : locked ? 2.0 : 1.0;
    record_engine(g, w_e, t_e, p_eng, fuel);
    g.mg1_rad_s = w_g;
    g.mg1_Nm = t_g;
    g.mg1_elec_W = m1.electrical_W;
    g.mg2_rad_s = w_m;
    g.mg2_Nm = t_m;
    g.mg2_elec_W = m2.electrical_W;
    return m2.electrical_W + m1.electrical_W;
  }
};

/// The two-motor hybrid's manager. The engine starts when the wheels ask
/// for more than `engine_on_W` (or the SoC is low) and stops below
/// `engine_off_W`, with a least time between switches; when it runs it
/// delivers the positive demand plus the loads plus a charge term. Above
/// `lockup_speed_mps`, where the locked engine speed makes that power at
/// no more than `lockup_max_load` of full load, the clutch closes (engine
/// drive); otherwise the engine runs on its best-efficiency line in series.
template <class Line>
struct two_motor_control {
  static constexpr const char* name = "control";

  using state_type = engine_switch;

  Line line{};                   ///< the engine's best-efficiency line (best_efficiency_line)
  double soc_target = 0.6;
  double soc_low = 0.45;
  double soc_high = 0.75;
  double charge_gain_W = 50000.0;
  double engine_on_W = 12000.0;
  double engine_off_W = 5000.0;
  double min_switch_s = 5.0;
  double lockup_speed_mps = 70.0 / 3.6;  ///< engine drive only above this (cruise)
  double lockup_max_load = 0.9;          ///< locked only while the power needs at most this share of full load

  void validate() const {
    auto fail = [](const char* f, double v) {
      return data_error(hevsim::detail::concat("two_motor_control: ", f, " out of range (", v, ")"));
    };
    if (!(soc_low < soc_target && soc_target < soc_high)) throw fail("soc_target", soc_target);
    if (!(engine_off_W <= engine_on_W)) throw fail("engine_off_W", engine_off_W);
    if (!(lockup_max_load > 0.0 && lockup_max_load <= 1.0)) throw fail("lockup_max_load", lockup_max_load);
  }

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    const double demand = v.preview.in.power_W;
    const double request = std::max(demand, 0.0) + v.loads_W + charge_gain_W * (soc_target - v.soc);
    bool want = s.engine_on;
    if (!v.ctx.key) want = false;
    else if (v.soc < soc_low) want = true;
    else if (!s.engine_on) want = request > engine_on_W;
    else want = !(request < engine_off_W || v.soc > soc_high);
    const bool forced = !v.ctx.key || v.soc < soc_low;
    if (!s.step(want, forced, v.ctx.dt_s, min_switch_s)) return {};
    const double p_req = std::clamp(request, engine_off_W, line.max_power_W());
    const auto& eng = v.drive.engine;
    const double w_lock = v.preview.locked_engine_rad_s;
    const bool lock = v.ctx.road.speed_mps >= lockup_speed_mps && w_lock >= eng.idle_speed() &&
                      p_req <= lockup_max_load * eng.max_torque(w_lock) * w_lock;
    return {engine_mode::deliver, p_req, line.speed_for(p_req), lock};
  }
};

}  // namespace hevsim::parts
