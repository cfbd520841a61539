#pragma once
/// @file
/// The thesis's series hybrid (and, with the engine never on, its battery
/// EV, thesis/electric.hpp), hand-written: engine → generator → electric
/// bus ← battery; bus → motor → (ratio) → stepped gearbox → final drive →
/// wheels, accessories on the bus, stepped by a rule set.
/// `thesis_series_rules`: the printed SER module step by step (§5.2):
/// gearbox chosen from |Pt| on the motor's map, motor electrical power
/// Pm + |Pm|(1 − η) with the thesis look-up, engine speed following the
/// battery voltage, 3000 W idle fuel, hard-coded soak and cold start. The
/// default series hybrid is a composition of parts, `series_hybrid`
/// (powertrains/series.hpp).
#include <boost/hana/at.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/tuple.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/series.hpp>
#include <hevsim/thesis/electric_bus.hpp>
#include <hevsim/thesis/events.hpp>
#include <hevsim/thesis/hybrid_base.hpp>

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
  double fuel_converter_W = 0.0;
  double machine_electrical_W = 0.0;
  boost::hana::tuple<thesis_events::engine_book, thesis_events::gearbox_book, thesis_events::motor_book> parts{};
  static constexpr std::array<const char*, 3> part_book_names() noexcept { return {"engine", "gearbox", "motor"}; }
  [[nodiscard]] thesis_events::engine_book& engine_events() noexcept { return boost::hana::at_c<0>(parts); }
  [[nodiscard]] thesis_events::gearbox_book& gearbox_events() noexcept { return boost::hana::at_c<1>(parts); }
  [[nodiscard]] thesis_events::motor_book& motor_events() noexcept { return boost::hana::at_c<2>(parts); }
};

struct series_state {
  gear_state drive{};
  double engine_run_s = 0.0;   ///< engine running time (thesis: running steps), s
  thermostat_state engine{};
  battery_state battery{};
  double battery_V = 0.0;      ///< last step's terminal voltage (thesis engine-speed rule)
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
    note_gear(s.drive, gear, c.dt_s, out.gearbox_events().events());
    const double loss = d.wheel_speed >= 0.01 ? std::abs(p_t) * (1.0 - eta) : 0.0;
    const double w_m = w_in * cm.motor_ratio;
    const double t_m = w_m < 0.01 ? 100.0 : (p_t + loss) / w_m;
    const motor_point mp = pt.motor().template run<motor_model::thesis>(w_m, t_m);
    out.motor_events().map_edge.raise_if(mp.outside_map);
    out.motor_events().efficiency_clipped.raise_if(mp.clipped);

    // 6. Alternator and bus.
    const double gen_e = p_eng * cm.generator.efficiency();
    const battery_output b = book_bus(pt.battery(), s.battery, mp.electrical_W, acc, gen_e, c.dt_s, out);
    s.battery_V = b.terminal_V;

    out.engine_events().on.raise_if(fuel > 0.0);
    out.events.fuel_free_output = p_eng > 0.0 && fuel == 0.0;
    out.fuel_converter_W = p_eng;
    out.machine_electrical_W = mp.electrical_W;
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
    f.sinks.fuel_converter_loss = fuel - p_eng;
    f.sinks.generator_loss = p_eng - gen_e;
    f.sinks.machine_loss = mp.electrical_W - mp.mechanical_W;
    f.sinks.gearbox = mp.mechanical_W - p_t;  // = the thesis's loss while moving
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
