#pragma once
/// @file
/// The thesis's power-split hybrid (the 1997 Toyota Prius), hand-written:
/// engine on the carrier of a planetary gear set, generator (MG1) on the
/// sun, motor (MG2) and the final drive on the ring; battery and
/// accessories on the electric bus, stepped by a rule set. The engine speed
/// is the extra degree of freedom: the controller sets it and MG1 holds it.
/// `thesis_power_split_rules`: the printed PARSER module (§5.4) with the
/// motor's electrical power corrected in both quadrants (§9 item 2) and the
/// battery limited beyond its power limit; it keeps the two defects that
/// create energy (the differential efficiency divides the demand in both
/// directions; the generator efficiency multiplies its power when it
/// motors), books them as negative losses and counts them. The default
/// power split is a composition of parts, `power_split_hybrid`
/// (powertrains/power_split.hpp).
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
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/components/thesis_lookup.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/thesis/electric_bus.hpp>
#include <hevsim/thesis/events.hpp>
#include <hevsim/thesis/hybrid_base.hpp>

namespace hevsim {

/// Operating mode of a power-split step (thesis §5.4 item 9).
enum class split_mode : int { zev = 0, battery_assist = 1, load_levelling = 2 };

struct power_split_point {
  BOOST_HANA_DEFINE_STRUCT(power_split_point,
    (double, accel_mps2),
    (double, wheel_W),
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
    (double, battery_W),
    (double, battery_V),
    (double, battery_A),
    (double, soc),
    (double, brakes_W),
    (double, planetary_check_W)  ///< Ps + Pc + Pr − loss: 0 up to round-off
  );
};

struct power_split_output {
  power_split_point point{};
  energy_accounts flows{};
  step_events events{};
  double fuel_converter_W = 0.0;
  double machine_electrical_W = 0.0;  ///< MG2 + MG1 electrical (thesis Wh/mi basis)
  boost::hana::tuple<thesis_events::engine_book, thesis_events::motor_book, thesis_events::split_book> parts{};
  static constexpr std::array<const char*, 3> part_book_names() noexcept { return {"engine", "mg2", "split"}; }
  [[nodiscard]] thesis_events::engine_book& engine_events() noexcept { return boost::hana::at_c<0>(parts); }
  [[nodiscard]] thesis_events::motor_book& motor_events() noexcept { return boost::hana::at_c<1>(parts); }
  [[nodiscard]] thesis_events::split_book& split_events() noexcept { return boost::hana::at_c<2>(parts); }
};

struct power_split_state {
  battery_state battery{};
  std::array<double, 7> demand_history{};  ///< last wheel powers, newest first (thesis 7-s mean)
  std::size_t steps = 0;
  double charge_W = 0.0;     ///< thesis CRG; default: unused
  double engine_run_s = 0.0;
  bool engine_on = false;    ///< default controller's on/off state
  double since_switch_s = 1e9;
};

/// The printed PARSER module (thesis-model.md §5.4).
struct thesis_power_split_rules {
  static constexpr const char* name = "thesis";
  static constexpr reporting_units conventions{units::mile_thesis, units::gasoline_gallon_thesis_J};

  double regen_limit_W = 35000.0;
  double differential_efficiency = 0.95;
  double engine_off_speed_mps = 5.0;
  double load_limit_W = 40000.0;
  double charge_gain_W = 50000.0;   ///< CRG = (target − SoC)·gain
  double charge_target_soc = 0.7;
  double miller_factor = 1.05;      ///< engine efficiency × this (the thesis's "Miller cycle")
  std::size_t soak_first = 1357, soak_last = 1990;
  double cold_start_steps = 240.0;
  static constexpr double pi_thesis = 3.14159;  ///< as the printed program rounds it

  template <class PT>
  power_split_output step(const PT& pt, power_split_state& s, const drive_cycle& c, std::size_t k) const noexcept {
    power_split_output out;
    const road_demand d = road_load<typename PT::acceleration>(pt.body(), c, k);
    const auto& cm = pt.common();
    const auto& pg = cm.planetary;
    out.point.accel_mps2 = d.accel_mps2;
    out.point.wheel_W = d.wheel_W();
    out.point.soc = s.battery.soc;
    const double p_t = d.wheel_W();
    // The 7-s history includes every sample, the first too.
    for (std::size_t j = s.demand_history.size() - 1; j > 0; --j) s.demand_history[j] = s.demand_history[j - 1];
    s.demand_history[0] = p_t;
    ++s.steps;
    if (k == 0) return out;
    const std::size_t i = k + 1;
    const bool in_soak = i >= soak_first && i <= soak_last;

    // 1. Ring (= MG2) speed and the torque asked of it.
    const double w_t = d.wheel_speed > 0.0 ? d.wheel_speed : 1e-4;
    const double w_r = cm.final_drive_ratio * w_t;
    const double t_n = p_t / (w_r * differential_efficiency);  // divides in both directions (defect kept)

    // 2. Mean demand over the last 7 steps (or the last two early on).
    double p_bar = 0.0;
    if (i > 7) {
      for (double x : s.demand_history) p_bar += x;
      p_bar /= 7.0;
    } else {
      p_bar = 0.5 * (s.demand_history[0] + s.demand_history[1]);
    }

    // 3. Engine speed and power laws.
    const double crg = s.charge_W;
    double w_e = 0.0, p_eng = 0.0;
    if (d.speed_mps >= engine_off_speed_mps) {
      w_e = std::max(800.0 + (crg + 0.7 * p_bar) / 15.0, 750.0) * 2.0 * pi_thesis / 60.0;
      p_eng = p_bar > load_limit_W ? load_limit_W + crg : 0.7 * p_bar + crg;
      if (p_eng < crg) {
        if (crg < 0.0) {
          p_eng = 0.0;
          w_e = 1e-5;
        } else {
          p_eng = crg;
        }
      } else if (p_eng < 0.0) {
        p_eng = 0.0;
        w_e = 1e-5;
      }
    }
    const double t_c = w_e > 0.0 ? p_eng / w_e : 0.0;

    // 4. Planetary: sun speed, torque split, motor takes the rest.
    const double w_s = pg.sun_speed(w_e, w_r);
    const auto split = pg.split(t_c);
    const double t_m = t_n + split.ring_Nm;
    double p_m = t_m * w_r;
    double brakes = 0.0;
    if (p_m < -regen_limit_W) {
      brakes = -p_m - regen_limit_W;
      p_m = -regen_limit_W;
    }
    const double p_s = split.sun_Nm * w_s;

    // 5. Generator (fixed efficiency, also when it motors: defect kept) and motor.
    const double p_gen = p_s * pt.generator().efficiency();
    const motor_point mp = pt.motor().template run<motor_model::thesis>(w_r, t_m);  // |Tm| unclipped
    const double eta_m = mp.efficiency;
    const double pe_m = p_m >= 0.0 ? p_m / eta_m : p_m * eta_m;  // §9 item 2 corrected
    out.motor_events().map_edge.raise_if(mp.outside_map);
    out.motor_events().efficiency_clipped.raise_if(mp.clipped);

    // 6. Engine efficiency ×1.05, at least 0.005.
    double fuel = 0.0;
    if (p_eng > 0.0) {
      thesis_lookup_result look = pt.engine().thesis_efficiency(w_e, t_c);
      const bool zero_cell = look.efficiency == 0.0;
      if (zero_cell) look.efficiency = 0.28;  // the callers' replacement for a zero map cell
      out.events.thesis_fallback = zero_cell || look.flag != thesis_lookup_flag::none;
      fuel = p_eng / std::max(look.efficiency * miller_factor, 0.005);
    }
    // 8. Running time counts fuelled steps; cold start on the cold-start trace.
    if (fuel > 1.0) s.engine_run_s += 1.0;
    const double n = s.engine_run_s;
    if (c.cold_start && fuel > 1.0 && n < cold_start_steps) fuel *= 2.0 - n / cold_start_steps;

    // 7. Bus and battery; next step's charge term.
    const double acc = in_soak ? 0.0 : pt.accessory_W();
    const battery_output b = book_bus(pt.battery(), s.battery, pe_m + p_gen, acc, 0.0, c.dt_s, out);
    s.charge_W = (charge_target_soc - s.battery.soc) * charge_gain_W;

    const split_mode mode = p_eng == 0.0 ? split_mode::zev
                            : b.terminal_W > 0.0 ? split_mode::battery_assist
                                                 : split_mode::load_levelling;
    out.point.mode = static_cast<double>(mode);
    auto& sp = out.split_events();
    sp.mode_zev.raise_if(mode == split_mode::zev);
    sp.mode_battery_assist.raise_if(mode == split_mode::battery_assist);
    sp.mode_load_levelling.raise_if(mode == split_mode::load_levelling);
    out.engine_events().on.raise_if(fuel > 0.0);
    sp.engine_speed.raise_if(p_eng > 0.0 && w_e > cm.engine_max_speed_rad_s);
    sp.mg1_speed.raise_if(std::abs(w_s) > cm.mg1_max_speed_rad_s * (1.0 + 1e-9));  // held exactly at the limit is not over it
    sp.mg2_speed.raise_if(w_r > pt.motor().max_speed());
    out.fuel_converter_W = p_eng;
    out.machine_electrical_W = pe_m + p_gen;

    auto& p = out.point;
    p.engine_rad_s = w_e;
    p.engine_Nm = t_c;
    p.engine_W = p_eng;
    p.fuel_W = fuel;
    p.mg1_rad_s = w_s;
    p.mg1_Nm = split.sun_Nm;
    p.mg1_elec_W = p_gen;
    p.mg2_rad_s = w_r;
    p.mg2_Nm = t_m;
    p.mg2_elec_W = pe_m;
    p.brakes_W = brakes;
    p.planetary_check_W = p_s + t_c * w_e + split.ring_Nm * w_r - pg.loss_W(t_c, w_e, w_r);
    HEVSIM_ASSERT(std::abs(p.planetary_check_W) <= 1e-9 * (1.0 + std::abs(p.engine_W) + std::abs(p.mg1_Nm * p.mg1_rad_s)),
                  "planetary power balance Ps + Pc + Pr = loss");

    auto& f = out.flows;
    f.sources.fuel = fuel;
    book_road_load(f, d);
    f.sinks.brakes += brakes;
    f.sinks.fuel_converter_loss = fuel - p_eng;
    f.sinks.final_drive = t_n * w_r - p_t;   // negative when regenerating: the defect
    f.sinks.generator_loss = p_gen - p_s;    // negative when MG1 motors: the defect
    f.sinks.machine_loss = pe_m - p_m;
    f.sinks.gearbox = pg.loss_W(t_c, w_e, w_r);
    f.sinks.accessories = acc;
    out.events.energy_created_W = std::max(0.0, -f.sinks.final_drive) + std::max(0.0, -f.sinks.generator_loss);
    return out;
  }
};

/// Controller slot for rule sets that carry their own control law (the
/// thesis's PARSER rules).
struct rules_own_control {};

/// Parameters of a power-split powertrain.
template <class Controller, class Rules, class ColdStart>
struct power_split_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the bus, W; >= 0
  power_split_common common{};
  Controller controller{};
  Rules rules{};
  ColdStart cold_start{};
};

/// A power-split hybrid as a type. `Generator` is MG1: a map_motor (measured)
/// or a fixed_efficiency_generator (the thesis's alternator).
template <class Engine, class Generator, Battery B, class Controller, class Rules,
          ColdStartModel ColdStart = linear_cold_start, AccelerationScheme Accel = five_point_acceleration>
class power_split
    : public detail::hybrid_base<power_split<Engine, Generator, B, Controller, Rules, ColdStart, Accel>,
                                 power_split_params<Controller, Rules, ColdStart>, Engine, B, Rules> {
  using base = detail::hybrid_base<power_split, power_split_params<Controller, Rules, ColdStart>, Engine, B, Rules>;

 public:
  using engine_type = Engine;
  using battery_type = B;
  using state_type = power_split_state;
  using output_type = power_split_output;
  using acceleration = Accel;
  using typename base::params;

  /// @throws data_error if a parameter is out of range.
  power_split(params p, Engine engine, Generator mg1, map_motor mg2, B battery)
      : base(std::move(p), std::move(engine), std::move(battery), "power_split"), mg1_(std::move(mg1)),
        mg2_(std::move(mg2)) {
    const auto& cm = this->p_.common;
    cm.planetary.validate();
    this->need(cm.final_drive_ratio > 0.0, "final_drive_ratio", cm.final_drive_ratio);
    this->need(cm.final_drive_efficiency > 0.0 && cm.final_drive_efficiency <= 1.0, "final_drive_efficiency",
               cm.final_drive_efficiency);
  }

  [[nodiscard]] state_type initial_state(const drive_cycle&) const noexcept {
    state_type s;
    s.battery.soc = this->p_.common.initial_soc;
    return s;
  }
  [[nodiscard]] output_type step(state_type& s, const drive_cycle& c, std::size_t k) const noexcept {
    return this->p_.rules.step(*this, s, c, k);
  }

  [[nodiscard]] const Generator& generator() const noexcept { return mg1_; }
  [[nodiscard]] const map_motor& motor() const noexcept { return mg2_; }

 private:
  Generator mg1_;
  map_motor mg2_;
};

}  // namespace hevsim
