#pragma once
/// @file
/// The power split's drive: the engine on the carrier of a planetary set,
/// the generator (MG1) on the sun, the motor (MG2) and the final drive on
/// the ring. The energy manager commands the engine's power and its speed
/// on a line; the drive holds that speed within the windows the engine and
/// MG1 allow (MG1 sets it), caps the torque at full load and at what MG1
/// can react, and MG2 takes the rest of the ring torque within its envelope.
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/engine_use.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// Operating mode of a power-split step (thesis §5.4 item 9).
enum class split_mode_kind : int { zev = 0, battery_assist = 1, load_levelling = 2 };

/// The ring's demand, as the manager sees it.
struct planetary_preview {
  double ring_rad_s = 0.0;
  double ring_W = 0.0;  ///< power the ring must deliver toward the wheels (< 0 braking)
  [[nodiscard]] static constexpr double bus_W() noexcept { return 0.0; }  ///< decided by the command
};

template <class Engine, class MG1 = map_motor, class MG2 = map_motor, EngineColdStart ColdStart = linear_cold_start>
struct planetary_drive {
  static constexpr const char* name = "split";

  using state_type = engine_run_state;

  Engine engine;
  MG1 mg1;
  MG2 mg2;
  simple_planetary planetary{};
  double engine_max_speed_rad_s = 4000.0 * units::rpm;  ///< > idle
  double mg1_max_speed_rad_s = 5500.0 * units::rpm;     ///< > 0
  ColdStart cold_start{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, mode),          ///< 0 ZEV, 1 battery assist, 2 load levelling
      (double, engine_rad_s),  ///< carrier
      (double, engine_Nm),
      (double, engine_W),
      (double, fuel_W),
      (double, mg1_rad_s),     ///< sun
      (double, mg1_Nm),
      (double, mg1_elec_W),
      (double, mg2_rad_s),     ///< ring
      (double, mg2_Nm),
      (double, mg2_elec_W),
      (double, planetary_check_W)  ///< Ps + Pc + Pr − loss: 0 up to round-off
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_edge, engine_map_edge),     ///< the engine's fuel look-up held at the map's edge
      (part_count, engine_on),          ///< the engine running
      (part_limit, engine_speed),       ///< the engine outside [idle, its top speed]
      (part_edge, mg1_map_edge),        ///< MG1's efficiency look-up outside its map
      (part_limit, mg1_speed),          ///< MG1 (the sun) beyond its speed limit
      (part_limit, mg2_torque_limit),   ///< MG2 asked beyond its envelope; excess N·m
      (part_edge, mg2_map_edge),        ///< MG2's efficiency look-up outside its map
      (part_limit, mg2_speed),          ///< MG2 (the ring) beyond its top speed
      (part_count, mode_zev),           ///< the engine off
      (part_count, mode_battery_assist),  ///< the engine on, the pack discharging
      (part_count, mode_load_levelling)   ///< the engine on, the pack charging or idle
    );
  };

  void validate() const {
    planetary.validate();
    if (!(mg1_max_speed_rad_s > 0.0))
      throw data_error(hevsim::detail::concat("planetary_drive: mg1_max_speed_rad_s must be > 0, is ", mg1_max_speed_rad_s));
    if (!(engine_max_speed_rad_s > engine.idle_speed()))
      throw data_error(hevsim::detail::concat("planetary_drive: engine_max_speed_rad_s must exceed idle, is ",
                                              engine_max_speed_rad_s));
  }

  [[nodiscard]] const MG2& mover() const noexcept { return mg2; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }

  [[nodiscard]] planetary_preview preview(const step_context&, const shaft& in) const noexcept {
    return {in.speed_rad_s, in.power_W};
  }

  template <class Driveline>
  double solve(const step_context& ctx, state_type& s, const planetary_preview& first, const source_command& cmd,
               Driveline& dl, part_io<planetary_drive> io) const noexcept {
    auto& b = io.book;
    planetary_preview v = first;
    const auto& pg = planetary;
    const double w_r = v.ring_rad_s;
    const bool on = cmd.mode == engine_mode::deliver;
    double w_e = 0.0, t_e = 0.0;
    if (on) {
      w_e = std::clamp(cmd.speed_rad_s, engine.idle_speed(), engine_max_speed_rad_s);
      // |ωs| <= limit: ωe within [(Nr ωr − Ns ωs_max)/(Ns+Nr), (Nr ωr + Ns ωs_max)/(Ns+Nr)]. If the two
      // windows do not overlap (extreme vehicle speeds), hold the engine's own limit and count MG1's.
      const double lo = pg.carrier_speed(-mg1_max_speed_rad_s, w_r), hi = pg.carrier_speed(mg1_max_speed_rad_s, w_r);
      const double w_lo = std::max(lo, engine.idle_speed()), w_hi = std::min(hi, engine_max_speed_rad_s);
      w_e = w_lo <= w_hi ? std::clamp(w_e, w_lo, w_hi) : std::min(w_lo, engine_max_speed_rad_s);
      t_e = std::min(cmd.power_W / w_e, engine.max_torque(w_e));
      // MG1 must react Ts = −Te·Ns/(Ns+Nr) within its envelope.
      const double w_s0 = pg.sun_speed(w_e, w_r);
      const torque_envelope e1 = envelope_of(mg1, w_s0);
      const double ts_limit = std::min(e1.max_Nm, -e1.min_Nm);
      t_e = std::min(t_e, ts_limit * (pg.ns() + pg.nr()) / pg.ns());
    }
    const double w_s = pg.sun_speed(w_e, w_r);
    const auto split = pg.split(t_e);
    const double p_eng = t_e * w_e;

    // MG2 takes the rest of the ring torque, within its envelope; beyond it
    // the wheels keep the rest (limit_at_wheels).
    double t_m = ctx.moving ? v.ring_W / w_r + split.ring_Nm : 0.0;
    if (ctx.moving) {
      const auto [t_lo, t_hi] = envelope_of(mg2, w_r);
      if (t_m > t_hi || t_m < t_lo) {
        io.own.mg2_torque_limit.raise(t_m > t_hi ? t_m - t_hi : t_lo - t_m);
        const double t_lim = t_m > t_hi ? t_hi : t_lo;
        const double achievable = (t_lim - split.ring_Nm) * w_r;  // ring power with MG2 at its limit
        if (achievable * v.ring_W > 0.0 && std::abs(achievable) < std::abs(v.ring_W))
          v.ring_W = limit_at_wheels(dl, {w_r, v.ring_W}, achievable, b).power_W;
        t_m = std::clamp(v.ring_W / w_r + split.ring_Nm, t_lo, t_hi);
        const double rest = v.ring_W - (t_m - split.ring_Nm) * w_r;  // round-off, or a limit of the other sign, at the ring
        if (rest > 0.0) b.flows.sources.unserved += rest;
        else b.flows.sinks.brakes += -rest;
      }
    }
    const motor_point m2 = ctx.moving ? mg2.run(w_r, t_m) : motor_point{0, 0, 0, 0, false, false};
    const motor_point m1 = on ? mg1.run(w_s, split.sun_Nm) : motor_point{0, 0, 0, 0, false, false};
    io.own.mg2_map_edge.raise_if(m2.outside_map);
    io.own.mg1_map_edge.raise_if(m1.outside_map);

    const double fuel =
        on ? running_engine_fuel(engine, cold_start, s, ctx, w_e, t_e, {io.own.engine_map_edge, io.own.engine_on}).fuel_W
           : 0.0;
    if (!on) rest_engine(cold_start, s, ctx);  // a warm-up model cools while the engine is off
    io.own.engine_speed.raise_if(on && (w_e > engine_max_speed_rad_s || w_e < engine.idle_speed()));
    io.own.mg1_speed.raise_if(std::abs(w_s) > mg1_max_speed_rad_s * (1.0 + 1e-9));  // held at the limit is not over it
    io.own.mg2_speed.raise_if(w_r > mg2.max_speed());

    const double gear_loss = pg.loss_W(t_e, w_e, w_r);
    HEVSIM_LOSS(gear_loss, p_eng);
    HEVSIM_LOSS(m1.electrical_W - m1.mechanical_W, m1.mechanical_W);
    HEVSIM_LOSS(m2.electrical_W - m2.mechanical_W, m2.mechanical_W);
    book_engine(b, fuel, p_eng);
    b.flows.sinks.gearbox += gear_loss;
    b.flows.sinks.generator_loss += m1.electrical_W - m1.mechanical_W;
    b.flows.sinks.machine_loss += m2.electrical_W - m2.mechanical_W;
    b.machine_electrical_W += m2.electrical_W + m1.electrical_W;

    auto& g = io.signals;
    record_engine(g, w_e, t_e, p_eng, fuel);
    g.mg1_rad_s = w_s;
    g.mg1_Nm = split.sun_Nm;
    g.mg1_elec_W = m1.electrical_W;
    g.mg2_rad_s = w_r;
    g.mg2_Nm = t_m;
    g.mg2_elec_W = m2.electrical_W;
    g.planetary_check_W = split.sun_Nm * w_s + t_e * w_e + split.ring_Nm * w_r - gear_loss;
    HEVSIM_ASSERT(std::abs(g.planetary_check_W) <= 1e-9 * (1.0 + std::abs(p_eng) + std::abs(split.sun_Nm * w_s)),
                  "planetary power balance Ps + Pc + Pr = loss");
    return m2.electrical_W + m1.electrical_W;
  }

  /// After the bus has settled: the step's mode (the pack's sign decides it).
  void settled(double battery_terminal_W, part_io<planetary_drive> io) const noexcept {
    const bool on = io.own.engine_on.hit;
    const split_mode_kind m = !on                       ? split_mode_kind::zev
                              : battery_terminal_W > 0.0 ? split_mode_kind::battery_assist
                                                         : split_mode_kind::load_levelling;
    io.signals.mode = static_cast<double>(m);
    io.own.mode_zev.raise_if(m == split_mode_kind::zev);
    io.own.mode_battery_assist.raise_if(m == split_mode_kind::battery_assist);
    io.own.mode_load_levelling.raise_if(m == split_mode_kind::load_levelling);
  }
};

/// The power split's manager: the engine on its best-efficiency line. On
/// and off with hysteresis and a least time between switches; forced on
/// below `soc_low` and where a stopped engine would over-speed MG1; off
/// with the key. The power asked is the ring's positive demand plus the bus
/// loads plus a charge term, within [engine_off_W, the line's maximum]; the
/// speed is the line's for that power.
template <class Rule>
struct best_line_control {
  static constexpr const char* name = "control";

  using state_type = engine_switch;

  Rule rule{};

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    const Rule& ctl = rule;
    const auto& pg = v.drive.planetary;
    const double mg1_max = v.drive.mg1_max_speed_rad_s;
    const double w_r = v.preview.ring_rad_s;
    const double charge = ctl.charge_gain_W * (ctl.soc_target - v.soc);
    const double request = std::max(v.preview.ring_W, 0.0) + v.loads_W + charge;
    const bool overspeed = std::abs(pg.sun_speed(0.0, w_r)) > mg1_max;  // a stopped engine would over-speed MG1
    bool want = s.engine_on;
    if (!v.ctx.key) want = false;
    else if (v.soc < ctl.soc_low || overspeed) want = true;
    else if (!s.engine_on) want = request > ctl.engine_on_W && v.ctx.road.speed_mps >= ctl.launch_speed_mps;
    else want = !(request < ctl.engine_off_W || v.soc > ctl.soc_high || !v.ctx.moving);
    const bool forced = !v.ctx.key || v.soc < ctl.soc_low || overspeed;
    if (!s.step(want, forced, v.ctx.dt_s, ctl.min_switch_s)) return {};
    const double p_req = std::clamp(request, ctl.engine_off_W, ctl.line.max_power_W());
    return {engine_mode::deliver, p_req, ctl.line.speed_for(p_req)};
  }
};

}  // namespace hevsim::parts
