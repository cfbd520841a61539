#pragma once
/// @file
/// The series hybrid (and, with the engine never on, the battery EV):
/// engine → generator → electric bus ← battery; bus → motor → (ratio) →
/// stepped gearbox → final drive → wheels. Accessories hang on the bus.
///
/// Rule sets:
/// - `thesis_series_rules`: the printed SER module step by step (§5.2):
///   gearbox chosen from |Pt| on the motor's map, motor electrical power
///   Pm + |Pm|(1 − η) with the thesis look-up, engine speed following the
///   battery voltage, 3000 W idle fuel, hard-coded soak and cold start.
/// - `physical_series_rules` (default): the measured motor power map with
///   its torque envelope, the gear from the Shift policy (least_power_gear:
///   the gear that draws the least electrical power),
///   the engine at its set point with fuel from its map (idle from the
///   Willans line), the cycle's key-on signal, cold start by running time.
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/electric_bus.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/hybrid_base.hpp>

namespace hevsim {

/// Recorded signals of one series step.
struct series_point {
  BOOST_HANA_DEFINE_STRUCT(series_point,
    (double, accel_mps2),
    (double, wheel_W),
    (double, gear),
    (double, motor_rad_s),
    (double, motor_Nm),
    (double, motor_elec_W),
    (double, motor_efficiency),
    (double, engine_mode),   ///< 0 off, 1 idle, 2 deliver, 3 last cool-down step
    (double, engine_rad_s),
    (double, engine_Nm),
    (double, engine_W),
    (double, fuel_W),
    (double, generator_W),   ///< electrical power onto the bus
    (double, battery_W),     ///< terminal power delivered (> 0 discharging)
    (double, battery_V),
    (double, battery_A),
    (double, soc),
    (double, brakes_W)
  );
};

/// Everything one series step reports. `point` is left unset by default
/// construction (see conventional_output): the physical rules set every
/// signal, the thesis rules value-initialize the output.
struct series_output {
  series_point point;
  energy_accounts flows{};
  step_events events{};
  double crank_W = 0.0;
  double motor_electrical_W = 0.0;
};

struct series_state {
  gear_state drive{};
  double engine_run_s = 0.0;   ///< engine running time (thesis: running steps), s
  thermostat_state engine{};
  battery_state battery{};
  double battery_V = 0.0;      ///< last step's terminal voltage (thesis engine-speed rule)
};

/// Parameters shared by both rule sets.
struct series_common {
  double motor_ratio = 1.65;          ///< motor speed / gearbox input speed
  double regen_limit_W = 10000.0;     ///< largest braking power the wheels hand back, W
  double engine_power_W = 16000.0;    ///< thermostat set point, W
  double engine_speed_rad_s = 2300.0 * units::rpm;  ///< set-point speed
  double initial_soc = 0.80;
  fixed_efficiency_generator generator{};
};


/// The printed SER module (thesis-model.md §5.2). Emulates §9 items 1, 4,
/// 5, 9, 10, 13; the battery beyond Vc²/4R is limited and counted (item 6).
struct thesis_series_rules {
  static constexpr const char* name = "thesis";
  static constexpr reporting_units conventions{units::mile_thesis, units::gasoline_gallon_thesis_J};

  double idle_fuel_W = 3000.0;
  std::size_t soak_first = 1357, soak_last = 1990;  ///< 1-based steps with accessories and delivery off
  double cold_start_steps = 240.0;

  template <class PT>
  series_output step(const PT& pt, series_state& s, const drive_cycle& c, std::size_t k) const noexcept {
    series_output out{};
    const road_demand d = road_load<typename PT::acceleration>(pt.body(), c, k);
    const auto& cm = pt.common();
    out.point.accel_mps2 = d.accel_mps2;
    out.point.wheel_W = d.wheel_W();
    out.point.soc = s.battery.soc;
    if (k == 0) return out;  // the printed loop starts at its second sample
    const std::size_t i = k + 1;
    const bool in_soak = i >= soak_first && i <= soak_last;

    // 1. Regen limit at the wheels.
    double p_t = d.wheel_W();
    double brakes = 0.0;
    if (p_t < -cm.regen_limit_W) {
      brakes = -p_t - cm.regen_limit_W;
      p_t = -cm.regen_limit_W;
    }
    const double acc = in_soak ? 0.0 : pt.accessory_W();

    // 3. Thermostat on the previous SoC.
    const engine_mode mode = pt.controller().decide(s.engine, s.battery.soc);
    double p_eng = 0.0, fuel = 0.0, w_e = 0.0, t_e = 0.0, eta_e = 0.0;
    if (mode == engine_mode::idle) fuel = idle_fuel_W;
    if (mode == engine_mode::deliver && !in_soak) p_eng = cm.engine_power_W;
    if (is_running(mode)) s.engine_run_s += 1.0;  // the thesis counts steps
    // 5. Engine speed follows the battery voltage; efficiency at the set speed.
    if (p_eng > 0.0) {
      w_e = cm.engine_speed_rad_s * s.battery_V / pt.battery().nominal_voltage();
      t_e = p_eng / w_e;
      thesis_lookup_result look = pt.engine().thesis_efficiency(cm.engine_speed_rad_s, t_e);
      const bool zero_cell = look.efficiency == 0.0;
      if (zero_cell) look.efficiency = 0.28;  // the callers' replacement for a zero map cell
      out.events.thesis_fallback = zero_cell || look.flag != thesis_lookup_flag::none;
      eta_e = look.efficiency;
      fuel = p_eng / eta_e;
    }
    // 7. Cold start by running-step count on the cold-start trace.
    const double n = s.engine_run_s;
    if (c.cold_start && is_running(mode) && n < cold_start_steps) fuel *= 2.0 - n / cold_start_steps;

    // 4. Gearbox on |Pt| with the motor's map, motor behind the 1.65 ratio.
    const auto& gb = pt.gearbox();
    std::size_t gear = 1;
    double w_in = 0.0, eta = 0.95;
    if (d.wheel_speed >= 0.01) {
      gear = pt.shift().select(gb, pt.motor(), shift_query{s.drive.gear, d.wheel_speed, std::abs(p_t), 0.0,
                                                           s.drive.since_shift_s, k});
      w_in = gb.input_speed(gear, d.wheel_speed);
      eta = gb.gear_efficiency(gear, w_in) * gb.final_drive_efficiency;
    }
    note_gear(s.drive, gear, c.dt_s, out.events);
    const double loss = d.wheel_speed >= 0.01 ? std::abs(p_t) * (1.0 - eta) : 0.0;
    const double w_m = w_in * cm.motor_ratio;
    const double t_m = w_m < 0.01 ? 100.0 : (p_t + loss) / w_m;
    const motor_point mp = pt.motor().template run<motor_model::thesis>(w_m, t_m);
    out.events.motor_map_outside = mp.outside_map;
    out.events.motor_efficiency_clipped = mp.clipped;

    // 6. Alternator and bus.
    const double gen_e = p_eng * cm.generator.efficiency();
    const battery_output b = book_bus(pt.battery(), s.battery, mp.electrical_W, acc, gen_e, c.dt_s, out);
    s.battery_V = b.terminal_V;

    out.events.engine_on = fuel > 0.0;
    out.events.fuel_free_output = p_eng > 0.0 && fuel == 0.0;
    out.crank_W = p_eng;
    out.motor_electrical_W = mp.electrical_W;
    auto& p = out.point;
    p.gear = static_cast<double>(gear);
    p.motor_rad_s = w_m;
    p.motor_Nm = t_m;
    p.motor_elec_W = mp.electrical_W;
    p.motor_efficiency = mp.efficiency;
    p.engine_mode = static_cast<double>(mode);
    p.engine_rad_s = w_e;
    p.engine_Nm = t_e;
    p.engine_W = p_eng;
    p.fuel_W = fuel;
    p.generator_W = gen_e;
    p.brakes_W = brakes;

    auto& f = out.flows;
    f.sources.fuel = fuel;
    book_road_load(f, d);
    f.sinks.brakes += brakes;
    f.sinks.engine_loss = fuel - p_eng;
    f.sinks.generator_loss = p_eng - gen_e;
    f.sinks.motor_loss = mp.electrical_W - mp.mechanical_W;
    f.sinks.gearbox = mp.mechanical_W - p_t;  // = the thesis's loss while moving
    f.sinks.accessories = acc;
    return out;
  }
};

/// The hevsim default series rules.
struct physical_series_rules {
  static constexpr const char* name = "default";
  static constexpr reporting_units conventions{units::mile, units::gasoline_gallon_epa_J};

  double stopped_wheel_speed = 1e-3;

  template <class PT>
  series_output step(const PT& pt, series_state& s, const drive_cycle& c, std::size_t k) const noexcept {
    series_output out;  // every point signal is set below (four of them by book_bus)
    const road_demand d = road_load<typename PT::acceleration>(pt.body(), c, k);
    const auto& cm = pt.common();
    const auto& gb = pt.gearbox();
    const auto& mot = pt.motor();
    const bool key = c.key_is_on(k);
    const double acc = key ? pt.accessory_W() : 0.0;
    const bool moving = d.wheel_speed >= stopped_wheel_speed;

    // Wheel demand; friction brakes take what regeneration may not.
    double p_w = d.wheel_W();
    double brakes = 0.0, unserved = 0.0;
    if (p_w < -cm.regen_limit_W) {
      brakes = -p_w - cm.regen_limit_W;
      p_w = -cm.regen_limit_W;
    }

    // Motor shaft demand in a gear; losses booked where they occur.
    struct drive {
      double w_m, t_m, gb_loss, fd_loss;
    };
    auto drive_in = [&](std::size_t g, double wheel_W) {
      const double w_in = gb.input_speed(g, d.wheel_speed);
      const double eta_g = gb.gear_efficiency(g, w_in), eta_fd = gb.final_drive_efficiency;
      const double fd_in = wheel_W >= 0.0 ? wheel_W / eta_fd : wheel_W * eta_fd;
      const double gb_in = wheel_W >= 0.0 ? fd_in / eta_g : fd_in * eta_g;
      const double w_m = w_in * cm.motor_ratio;
      return drive{w_m, gb_in / w_m, gb_in - fd_in, fd_in - wheel_W};
    };

    std::size_t gear = s.drive.gear;
    drive dr{0, 0, 0, 0};
    motor_point mp{0, 0, 0, 0, false, false};
    if (!moving) {
      gear = 1;
      brakes += std::max(0.0, -p_w);
    } else {
      gear = pt.shift().select(gb, mot, shift_query{s.drive.gear, d.wheel_speed, p_w, 0.0, s.drive.since_shift_s, k});
      dr = drive_in(gear, p_w);
      // Torque envelope: beyond it the motor delivers its limit, the rest is
      // missed (driving) or braked (regenerating).
      const double t_hi = mot.max_torque(dr.w_m), t_lo = mot.min_torque(dr.w_m);
      if (dr.t_m > t_hi) {
        out.events.motor_torque_limited = true;
        out.events.motor_torque_excess_Nm = dr.t_m - t_hi;
        unserved += (dr.t_m - t_hi) * dr.w_m;
        dr.t_m = t_hi;
      } else if (dr.t_m < t_lo) {
        out.events.motor_torque_limited = true;
        out.events.motor_torque_excess_Nm = t_lo - dr.t_m;
        brakes += (t_lo - dr.t_m) * dr.w_m;
        dr.t_m = t_lo;
      }
      mp = mot.run(dr.w_m, dr.t_m);
      out.events.motor_map_outside = mp.outside_map;
    }
    note_gear(s.drive, gear, c.dt_s, out.events);

    // Engine: thermostat on the previous SoC; idle fuel from the map.
    engine_mode mode = key ? pt.controller().decide(s.engine, s.battery.soc) : engine_mode::off;
    if (mode == engine_mode::last_cooldown) mode = engine_mode::off;
    double w_e = 0.0, t_e = 0.0, fuel = 0.0;
    const auto& eng = pt.engine();
    if (mode == engine_mode::idle) {
      w_e = eng.idle_speed();
      fuel = eng.fuel(w_e, 0.0).fuel_W;
    } else if (mode == engine_mode::deliver) {
      w_e = cm.engine_speed_rad_s;
      t_e = cm.engine_power_W / w_e;
      const double t_max = eng.max_torque(w_e);
      if (t_e > t_max) {
        out.events.engine_torque_limited = true;
        out.events.engine_torque_excess_Nm = t_e - t_max;
        t_e = t_max;
      }
      const engine_fuel ef = eng.fuel(w_e, t_e);
      fuel = ef.fuel_W;
      out.events.engine_map_clamped = ef.outside_map;
    }
    if (is_running(mode)) {
      if (c.cold_start) fuel *= pt.cold_start().factor(s.engine_run_s);
      s.engine_run_s += c.dt_s;
    }
    const double p_eng = t_e * w_e;
    const double gen_e = p_eng * cm.generator.efficiency();

    const battery_output b = book_bus(pt.battery(), s.battery, mp.electrical_W, acc, gen_e, c.dt_s, out);
    s.battery_V = b.terminal_V;
    out.flows.sources.unserved += unserved;
    out.events.unserved_W = out.flows.sources.unserved;

    out.events.engine_on = is_running(mode);
    out.crank_W = p_eng;
    out.motor_electrical_W = mp.electrical_W;
    auto& p = out.point;
    p.accel_mps2 = d.accel_mps2;
    p.wheel_W = d.wheel_W();
    p.gear = static_cast<double>(gear);
    p.motor_rad_s = dr.w_m;
    p.motor_Nm = dr.t_m;
    p.motor_elec_W = mp.electrical_W;
    p.motor_efficiency = mp.efficiency;
    p.engine_mode = static_cast<double>(mode);
    p.engine_rad_s = w_e;
    p.engine_Nm = t_e;
    p.engine_W = p_eng;
    p.fuel_W = fuel;
    p.generator_W = gen_e;
    p.brakes_W = brakes;

    auto& f = out.flows;
    f.sources.fuel = fuel;
    book_road_load(f, d);
    f.sinks.brakes += brakes;
    f.sinks.engine_loss = fuel - p_eng;
    f.sinks.generator_loss = p_eng - gen_e;
    f.sinks.motor_loss = mp.electrical_W - mp.mechanical_W;
    // Driveline losses of the demanded flow; a torque-limited shortfall is
    // already in `unserved`, a regen-limited excess in `brakes`.
    if (moving) {
      f.sinks.final_drive = dr.fd_loss;
      f.sinks.gearbox = dr.gb_loss;
    }
    f.sinks.accessories = acc;
    return out;
  }
};

/// Parameters of a series powertrain.
template <class Shift, class Controller, class Rules, class ColdStart>
struct series_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the electric bus, W; >= 0
  series_common common{};
  Shift shift{};
  Controller controller{};
  Rules rules{};
  ColdStart cold_start{};
};

/// A series hybrid as a type. `Controller` decides the engine's mode
/// (thermostat, or engine_never_on for EV runs).
template <class Engine, Battery B, Gearbox G, class Shift, class Controller, class Rules,
          ColdStartModel ColdStart = linear_cold_start, AccelerationScheme Accel = five_point_acceleration>
class series : public detail::hybrid_base<series<Engine, B, G, Shift, Controller, Rules, ColdStart, Accel>,
                                          series_params<Shift, Controller, Rules, ColdStart>, Engine, B, Rules> {
  using base = detail::hybrid_base<series, series_params<Shift, Controller, Rules, ColdStart>, Engine, B, Rules>;

 public:
  using engine_type = Engine;
  using battery_type = B;
  using gearbox_type = G;
  using state_type = series_state;
  using output_type = series_output;
  using acceleration = Accel;
  using typename base::params;

  /// @throws data_error if a parameter is out of range.
  series(params p, Engine engine, map_motor motor, B battery, G gearbox)
      : base(std::move(p), std::move(engine), std::move(battery), "series"), motor_(std::move(motor)),
        gearbox_(gearbox) {
    gearbox_.validate(units::to_rpm(motor_.max_speed()));
    this->p_.common.generator.validate();
    const auto& cm = this->p_.common;
    this->need(cm.motor_ratio > 0.0, "motor_ratio", cm.motor_ratio);
    this->need(cm.regen_limit_W >= 0.0, "regen_limit_W", cm.regen_limit_W);
    this->need(cm.engine_power_W >= 0.0, "engine_power_W", cm.engine_power_W);
    this->need(cm.engine_speed_rad_s > 0.0, "engine_speed_rad_s", cm.engine_speed_rad_s);
  }

  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept {
    state_type s;
    s.battery.soc = this->p_.common.initial_soc;
    s.battery_V = this->battery_.nominal_voltage();
    return s;
  }
  [[nodiscard]] output_type step(state_type& s, const drive_cycle& c, std::size_t k) const noexcept {
    return this->p_.rules.step(*this, s, c, k);
  }

  [[nodiscard]] const map_motor& motor() const noexcept { return motor_; }
  [[nodiscard]] const G& gearbox() const noexcept { return gearbox_; }
  [[nodiscard]] const Shift& shift() const noexcept { return this->p_.shift; }

 private:
  map_motor motor_;
  G gearbox_;
};

}  // namespace hevsim
