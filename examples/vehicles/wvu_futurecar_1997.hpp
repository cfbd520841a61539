#pragma once
// The 1997 WVU FutureCar (thesis §4.2): a series hybrid, 1800 kg, Cd 0.30,
// A 2.05 m², μ 0.005; Saturn 1.9 L DOHC map scaled to 1.6 L at constant
// BMEP on a generator (alternator 0.98 × coupling 0.98 × rectifier 0.96);
// UQM SR218N motor (closest public map to the thesis's SR218H) behind a
// 1.65 ratio and the thesis's 5-speed manual (final drive 3.9, chosen by the
// thesis's rule for a 200–250 N·m map); thermostat control: on below 60 %
// SoC, 16 kW at 2300 rpm, off above 80 %; regen limit 10 kW; start at 80 %.
//
// Variants: thesis (printed SER module, thesis pack), default (physical
// rules, thesis pack), default with 27 × Hawker Genesis 12 Ah modules.
// Fuel economy is also SoC-corrected: two real runs (from 80 % and from
// 58 % SoC) interpolated to ΔSoC = 0, and a zero-ΔSoC iteration.
// EV runs (engine never on) give the electric consumption at the motor.
#include "common/report.hpp"
#include "vehicles/thesis_conventional.hpp"

#include <hevsim/thesis/electric.hpp>
#include <hevsim/thesis/series.hpp>

namespace vehicles {

using namespace hevsim;

template <class Engine, class B, class Shift, class Controller, class Rules>
using futurecar97 = series<Engine, B, manual_gearbox_5, Shift, Controller, Rules>;

/// `extras`: what the caller adds after the rule-based variants (report::no_extras).
template <class Extras = report::no_extras>
report::vehicle_report run_futurecar_1997(const Extras& extras = {}) {
  using report::published;
  report::vehicle_report out{"wvu_futurecar_1997", "1997 WVU FutureCar (series hybrid)", "mpge",
                             {{"ftp75", "FUDS (FTP + soak)", 52.6, 52.0},
                              {"hwfet", "HWFET", 40.9, 40.8},
                              {"us06", "US06", std::nullopt, 31.9},
                              {"steady_45mph", "45 mph", std::nullopt, 62.9},
                              {"steady_75mph", "75 mph", std::nullopt, 39.3}}};

  const auto engine_data =
      scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_si95_saturn_1p9_dohc.json")), 1.6);
  const map_motor motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  const double idle = 800.0 * units::rpm;
  const thesis_battery pack({324.0, 13.0, 0.52});
  const rint_battery hawker(io::load_battery_module(report::data("batteries/advisor_ess_pb12_hawker_genesis_12ah.json")),
                            {27, 1, 22.0});
  const vehicle_body body = thesis_body(1800, 0.30, 2.05, 0.005);
  const double tmax = motor.map_torque_max();  // 225 N·m: final drive 3.9, shift reference
  const auto gearbox = thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);
  const thesis_shift shift = thesis_shift_for(box::manual5, tmax);

  const std::vector<drive_cycle> cycles{report::ftp_with_soak(), report::cycle("hwfet"), report::cycle("us06"),
                                        report::steady_mph(45), report::steady_mph(75)};

  const least_power_gear gears{series_common{}.motor_ratio};
  using thesis_car = futurecar97<map_engine<nearest_cell>, thesis_battery, thesis_shift, thermostat, thesis_series_rules>;
  typename thesis_car::params tp{out.id, body, 500.0, {}, shift, {}, {}, {}};
  const series_hybrid_params<least_power_gear> dp{out.id, body, 500.0, {}, gears, {}, {}};
  // Linear correction from the thesis's start (80 %) and from just below the
  // engine-on threshold (58 %), so that one run ends charged, one depleted.
  report::run_hybrid_variant(out, thesis_car(tp, map_engine<nearest_cell>(engine_data, {idle}), motor, pack, gearbox),
                             cycles, "thesis", 0.80, 0.58);
  const auto d = make_series_hybrid(dp, map_engine<linear_interp>(engine_data, {idle}), motor, pack, gearbox);
  const auto h = make_series_hybrid(dp, map_engine<linear_interp>(engine_data, {idle}), motor, hawker, gearbox);
  report::run_hybrid_variant(out, d, cycles, "default", 0.80, 0.58);
  report::run_hybrid_variant(out, h, cycles, "default Hawker", 0.80, 0.58);
  extras(out, d, "default", 0.80, 0.58);
  extras(out, h, "default Hawker", 0.80, 0.58);
  return out;
}

/// EV runs: the same car with the engine never on (thesis: its series
/// module with the engine off); electric consumption at the motor, Wh/mi.
inline report::vehicle_report run_futurecar_1997_ev() {
  report::vehicle_report out{"wvu_futurecar_1997", "1997 WVU FutureCar, EV mode", "Wh/mi",
                             {{"ftp75", "FUDS (FTP + soak)", 188.0, 168.0},
                              {"hwfet", "HWFET", 149.0, 167.0},
                              {"us06", "US06", std::nullopt, 262.0}}};
  const map_motor motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  const thesis_battery pack({324.0, 13.0, 0.52});
  const vehicle_body body = thesis_body(1800, 0.30, 2.05, 0.005);
  const double tmax = motor.map_torque_max();
  const auto gearbox = thesis_manual_gearbox(tmax > 200.0 && tmax < 250.0 ? 3.9 : 4.8);
  const thesis_shift shift = thesis_shift_for(box::manual5, tmax);
  using thesis_ev = battery_electric<thesis_battery, manual_gearbox_5, thesis_shift, thesis_series_rules>;
  series_common common;
  common.initial_soc = 1.0;  // EV runs start full
  const thesis_ev t({out.id, body, 500.0, common, shift, {}, {}, {}}, no_engine{}, motor, pack, gearbox);
  const auto d = make_electric_vehicle(electric_vehicle_params<least_power_gear>{out.id, body, 500.0, common.motor_ratio, common.regen_limit_W, 1.0,
                                        least_power_gear{common.motor_ratio}},
                                       motor, pack, gearbox);
  for (const auto& c : {report::ftp_with_soak(), report::cycle("hwfet"), report::cycle("us06")}) {
    report::run_into(out, t, c, "thesis EV");
    report::run_into(out, d, c, "default EV");
  }
  return out;
}

inline const report::table_columns futurecar_columns{
    {{"hevsim thesis", "thesis"},
     {"hevsim thesis, SoC-corrected", "thesis corrected"},
     {"hevsim default", "default"},
     {"hevsim default, SoC-corrected", "default corrected"},
     {"hevsim default, zero-ΔSoC", "default zero-ΔSoC"},
     {"default, Hawker pack, SoC-corrected", "default Hawker corrected"}},
    "thesis corrected",
    "default corrected"};

inline const report::table_columns ev_columns{{{"hevsim thesis", "thesis EV"}, {"hevsim default", "default EV"}},
                                              "thesis EV",
                                              "default EV"};

}  // namespace vehicles
