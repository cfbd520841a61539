#pragma once
/// @file
/// The thesis's parallel hybrid, hand-written: engine and motor on one
/// shaft ahead of a stepped gearbox (the motor through a torque coupler of
/// ratio `motor_ratio`), a clutch that slips below a minimum shaft speed,
/// the battery on the bus with the accessories, stepped by a rule set.
/// `thesis_parallel_rules`: the printed PAR module (§5.3), with the
/// transmission loss counted once (§9 item 3 corrected) and the battery
/// limited beyond its power limit (item 6); the clutch slip is not in the
/// balance, as in the original (its energy is reported beside it). The
/// default parallel hybrid is a composition of parts, `parallel_hybrid`
/// (powertrains/parallel.hpp).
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
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/thesis/electric_bus.hpp>
#include <hevsim/thesis/events.hpp>
#include <hevsim/thesis/hybrid_base.hpp>

namespace hevsim {

struct parallel_point {
  BOOST_HANA_DEFINE_STRUCT(parallel_point,
    (double, accel_mps2),
    (double, wheel_W),
    (double, gear),
    (double, shaft_rad_s),      ///< engine-side shaft speed (>= the clutch's minimum)
    (double, gearbox_in_rad_s),
    (double, engine_mode),
    (double, engine_Nm),
    (double, engine_W),
    (double, fuel_W),
    (double, motor_rad_s),
    (double, motor_Nm),
    (double, motor_elec_W),
    (double, motor_efficiency),
    (double, clutch_slip_W),
    (double, battery_W),
    (double, battery_V),
    (double, battery_A),
    (double, soc),
    (double, brakes_W)
  );
};

struct parallel_output {
  parallel_point point{};
  energy_accounts flows{};
  step_events events{};
  double fuel_converter_W = 0.0;
  double machine_electrical_W = 0.0;
  double unbooked_clutch_slip_W = 0.0;  ///< thesis rules: slip the original kept out of the balance
  boost::hana::tuple<thesis_events::engine_book, thesis_events::gearbox_book, thesis_events::motor_book> parts{};
  static constexpr std::array<const char*, 3> part_book_names() noexcept { return {"engine", "gearbox", "motor"}; }
  [[nodiscard]] thesis_events::engine_book& engine_events() noexcept { return boost::hana::at_c<0>(parts); }
  [[nodiscard]] thesis_events::gearbox_book& gearbox_events() noexcept { return boost::hana::at_c<1>(parts); }
  [[nodiscard]] thesis_events::motor_book& motor_events() noexcept { return boost::hana::at_c<2>(parts); }
};

struct parallel_state {
  gear_state drive{};
  load_following_state control{};
  battery_state battery{};
  double engine_run_s = 0.0;
  double engine_speed = 0.0;  ///< last step's engine speed, rad/s (thesis torque caps)
};

namespace detail {
/// Regeneration limits at the wheels: what the brakes take, and what is left.
inline double regen_limited(double p_w, double v, const parallel_common& cm, double& brakes) noexcept {
  if (p_w < -cm.regen_limit_W) {
    brakes += -p_w - cm.regen_limit_W;
    p_w = -cm.regen_limit_W;
  }
  if (p_w < 0.0 && v < cm.regen_min_speed_mps) {
    brakes += -p_w;
    p_w = 0.0;
  }
  return p_w;
}

}  // namespace detail

/// The printed PAR module (thesis-model.md §5.3).
struct thesis_parallel_rules {
  static constexpr const char* name = "thesis";
  static constexpr reporting_units conventions{units::mile_thesis, units::gasoline_gallon_thesis_J};

  double idle_fuel_W = 3000.0;
  std::size_t soak_first = 1357, soak_last = 1990;
  double cold_start_steps = 240.0;

  template <class PT>
  parallel_output step(const PT& pt, parallel_state& s, const drive_cycle& c, std::size_t k) const noexcept {
    parallel_output out;
    const road_demand d = road_load<typename PT::acceleration>(pt.body(), c, k);
    const auto& cm = pt.common();
    out.point.accel_mps2 = d.accel_mps2;
    out.point.wheel_W = d.wheel_W();
    out.point.soc = s.battery.soc;
    if (k == 0) return out;
    const std::size_t i = k + 1;
    const bool in_soak = i >= soak_first && i <= soak_last;

    double brakes = 0.0;
    const double p_t = detail::regen_limited(d.wheel_W(), d.speed_mps, cm, brakes);
    const double acc = in_soak ? 0.0 : pt.accessory_W();

    // Controller: thermostat on the previous SoC, engine power with the
    // torque cap at the previous step's engine speed.
    const engine_command cmd = pt.controller().decide(s.control, s.battery.soc, p_t, s.engine_speed);
    double p_eng = in_soak ? 0.0 : cmd.power_W;
    double fuel = cmd.mode == engine_mode::idle ? idle_fuel_W : 0.0;

    // Gearbox on |Pt| with the motor's map; shaft held at its minimum speed.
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
    double w_m = w_in * cm.motor_ratio;
    const double w_m_min = cm.min_shaft_speed_rad_s * cm.motor_ratio;
    if (w_m < w_m_min) {
      w_m = w_m_min;
      // The original's side record of the slip (not in its balance).
      out.unbooked_clutch_slip_W = (w_m / cm.motor_ratio - w_in) * (p_t / (2.0 * w_m / cm.motor_ratio));
    }

    // Motor takes the rest; the loss is counted once (§9 item 3 corrected).
    const double p_m = p_t - p_eng + loss;
    const double t_m = p_m / w_m;
    const motor_point mp = pt.motor().template run<motor_model::thesis>(w_m, t_m);
    out.motor_events().map_edge.raise_if(mp.outside_map);
    out.motor_events().efficiency_clipped.raise_if(mp.clipped);

    // Engine on the same shaft.
    const double w_e = w_m / cm.motor_ratio;
    const double t_e = p_eng / w_e;
    if (cmd.mode == engine_mode::deliver && p_eng > 0.0) {
      thesis_lookup_result look = pt.engine().thesis_efficiency(w_e, t_e);
      const bool zero_cell = look.efficiency == 0.0;
      if (zero_cell) look.efficiency = 0.28;  // the callers' replacement for a zero map cell
      out.events.thesis_fallback = zero_cell || look.flag != thesis_lookup_flag::none;
      fuel = p_eng / look.efficiency;
    }
    s.engine_speed = is_running(cmd.mode) ? w_e : 0.0;
    if (fuel > 1.0) s.engine_run_s += 1.0;  // the PAR module counts fuelled steps
    const double n = s.engine_run_s;
    if (c.cold_start && fuel > 1.0 && n < cold_start_steps) fuel *= 2.0 - n / cold_start_steps;

    book_bus(pt.battery(), s.battery, mp.electrical_W, acc, 0.0, c.dt_s, out);
    pt.controller().update(s.control, s.battery.soc);

    out.engine_events().on.raise_if(fuel > 0.0);
    out.fuel_converter_W = p_eng;
    out.machine_electrical_W = mp.electrical_W;
    auto& p = out.point;
    p.gear = static_cast<double>(gear);
    p.shaft_rad_s = w_e;
    p.gearbox_in_rad_s = w_in;
    p.engine_mode = static_cast<double>(cmd.mode);
    p.engine_Nm = t_e;
    p.engine_W = p_eng;
    p.fuel_W = fuel;
    p.motor_rad_s = w_m;
    p.motor_Nm = t_m;
    p.motor_elec_W = mp.electrical_W;
    p.motor_efficiency = mp.efficiency;
    p.clutch_slip_W = out.unbooked_clutch_slip_W;
    p.brakes_W = brakes;

    auto& f = out.flows;
    f.sources.fuel = fuel;
    book_road_load(f, d);
    f.sinks.brakes += brakes;
    f.sinks.fuel_converter_loss = fuel - p_eng;
    f.sinks.machine_loss = mp.electrical_W - mp.mechanical_W;
    f.sinks.gearbox = mp.mechanical_W + p_eng - p_t;  // = the loss while moving
    f.sinks.accessories = acc;
    return out;
  }
};

/// Parameters of a parallel powertrain.
template <class Shift, class Controller, class Rules, class ColdStart>
struct parallel_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the electric bus, W; >= 0
  parallel_common common{};
  Shift shift{};
  Controller controller{};
  Rules rules{};
  ColdStart cold_start{};
};

/// A parallel hybrid as a type.
template <class Engine, Battery B, Gearbox G, class Shift, class Controller, class Rules,
          ColdStartModel ColdStart = linear_cold_start, AccelerationScheme Accel = five_point_acceleration>
class parallel : public detail::hybrid_base<parallel<Engine, B, G, Shift, Controller, Rules, ColdStart, Accel>,
                                            parallel_params<Shift, Controller, Rules, ColdStart>, Engine, B, Rules> {
  using base = detail::hybrid_base<parallel, parallel_params<Shift, Controller, Rules, ColdStart>, Engine, B, Rules>;

 public:
  using engine_type = Engine;
  using battery_type = B;
  using gearbox_type = G;
  using state_type = parallel_state;
  using output_type = parallel_output;
  using acceleration = Accel;
  using typename base::params;

  /// @throws data_error if a parameter is out of range.
  parallel(params p, Engine engine, map_motor motor, B battery, G gearbox)
      : base(std::move(p), std::move(engine), std::move(battery), "parallel"), motor_(std::move(motor)),
        gearbox_(gearbox) {
    gearbox_.validate(units::to_rpm(motor_.max_speed()));
    const auto& cm = this->p_.common;
    this->need(cm.motor_ratio > 0.0, "motor_ratio", cm.motor_ratio);
    this->need(cm.regen_limit_W >= 0.0, "regen_limit_W", cm.regen_limit_W);
    this->need(cm.min_shaft_speed_rad_s > 0.0, "min_shaft_speed_rad_s", cm.min_shaft_speed_rad_s);
  }

  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept {
    state_type s;
    s.battery.soc = this->p_.common.initial_soc;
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
