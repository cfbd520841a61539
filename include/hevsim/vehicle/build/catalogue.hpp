#pragma once
/// @file
/// What the builder makes and the numbers it assumes: the powertrain types a
/// `vehicle_spec` can become (`built_powertrain`), the built vehicle, the
/// reference files it starts from, and the library's default constants,
/// each with its unit and source. The rules that use them are in
/// map_scaling.hpp, sizing.hpp and the architecture builders.
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/powertrains/electric.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle {

// ---------------------------------------------------------------------------
// The powertrains the builder makes
// ---------------------------------------------------------------------------

template <std::size_t Gears>
using conventional_car = geared_conventional_vehicle<map_engine<linear_interp>, spin_mesh_gearbox<Gears>,
                                                     hysteresis_shift, thermal_warm_up>;
template <std::size_t Gears>
using parallel_car = parallel_hybrid<map_engine<linear_interp>, rint_battery, spin_mesh_gearbox<Gears>, hysteresis_shift,
                                     parts::efficient_parallel_control, thermal_warm_up>;
using electric_car = electric_vehicle<rint_battery, stepped_gearbox<1>, least_power_gear>;
using power_split_car = power_split_hybrid<map_engine<linear_interp>, map_motor, rint_battery, thermal_warm_up>;
/// A current CVT car: a drag_cvt on the engine's best-efficiency line behind a
/// torque converter with lock-up, the engine warmed up by a temperature state.
using cvt_car = parts::composed<parts::wheels,
                                parts::chain<parts::cvt_transmission<best_efficiency_ratio, drag_cvt>,
                                             parts::converter_coupling>,
                                parts::engine_drive<map_engine<linear_interp>, thermal_warm_up>, parts::no_bus,
                                parts::no_control>;

/// Gear counts a stepped gearbox may have (each is a type of its own).
using supported_gear_counts = std::index_sequence<4, 5, 6, 7, 8, 9, 10>;

using built_powertrain =
    std::variant<conventional_car<4>, conventional_car<5>, conventional_car<6>, conventional_car<7>,
                 conventional_car<8>, conventional_car<9>, conventional_car<10>, parallel_car<4>, parallel_car<5>,
                 parallel_car<6>, parallel_car<7>, parallel_car<8>, parallel_car<9>, parallel_car<10>,
                 electric_car, power_split_car, cvt_car>;

/// A built vehicle: the powertrain, and what the builder assumed.
struct built_vehicle {
  built_powertrain powertrain;
  std::vector<std::string> assumptions;         ///< one sentence each: `to_text(log)`
  double charger_efficiency = 1.0;              ///< battery EVs: wall → battery, (0, 1]
  double soc_start_a = 0.0, soc_start_b = 0.0;  ///< hybrids: the two starts of the linear SoC correction
  assumption_log log;                           ///< the assumptions as records (field, value, unit, rule)
};

namespace detail {
/// Calls make(std::integral_constant<size_t, N>) for the N that equals n.
template <class Make, std::size_t... N>
[[nodiscard]] built_powertrain by_gear_count(std::size_t n, Make&& make, const vehicle_spec& s,
                                             std::index_sequence<N...>) {
  std::optional<built_powertrain> out;
  ((n == N ? (void)out.emplace(make(std::integral_constant<std::size_t, N>{})) : void()), ...);
  if (!out) {
    std::string list;
    ((list += (list.empty() ? "" : ", ") + std::to_string(N)), ...);
    throw data_error(concat(s.file, ": field 'gearbox.ratios' has ", n, " gears; the builder supports ", list));
  }
  return std::move(*out);
}
}  // namespace detail

// ---------------------------------------------------------------------------
// Reference data
// ---------------------------------------------------------------------------

/// Reference data the builder starts from (files under data/).
struct reference_files {
  /// Naturally aspirated spark ignition: the 2013 GM 2.5 L Ecotec LCV
  /// (direct injection, variable valve timing) of EPA's ALPHA map package.
  const char* spark_ignition = "maps/epa_alpha_gm_2p5_ecotec_lcv.json";
  /// Boosted spark ignition (specific power above boosted_kW_per_L): the
  /// 2015 Ford 2.7 L EcoBoost V6 (twin turbo, direct injection) of ALPHA.
  const char* turbocharged = "maps/epa_alpha_ford_2p7_ecoboost.json";
  /// Atkinson-cycle hybrid engines: the 2014 Mazda 2.0 L SKYACTIV-G (13:1,
  /// peak brake efficiency 0.370) of ALPHA, the most efficient
  /// spark-ignition map in data/ (there is no current Atkinson map).
  const char* atkinson = "maps/epa_alpha_mazda_2p0_skyactiv_g.json";
  const char* diesel = "maps/advisor_fc_ci67_vw_1p9_tdi.json";
  const char* motor = "maps/advisor_mc_pm100_uqm_powerphase100.json";
  const char* split_mg1 = "maps/advisor_gc_prius_jpn_mg1.json";  ///< power_split: MG1 (generator on the sun)
  /// The engine MG1's map was paired with (the Prius 1.5 L): MG1's torque
  /// scales with the ratio of the built engine's peak torque to this one's.
  const char* split_mg1_engine = "maps/advisor_fc_prius_jpn_1p5.json";
  const char* split_mg2 = "maps/advisor_mc_prius_jpn_mg2.json";  ///< power_split: MG2 (traction, on the ring)
  /// Every hybrid and EV pack: the Saft 6 Ah lithium-ion module (ADVISOR Rint data).
  const char* battery_module = "batteries/advisor_ess_li7_saft_6ah_liion.json";
};

// ---------------------------------------------------------------------------
// Defaults where the spec gives nothing
// ---------------------------------------------------------------------------

/// Accessory load of a built vehicle whose spec gives none, kW (on an
/// engine car's crankshaft, on an EV's bus). The builder's own default
/// (docs/design.md §13.2 puts it at 0.3 to 1.0); not fitted.
inline constexpr double default_accessory_kW = 0.5;
/// Idle speed of a built engine when neither the spec nor the map gives
/// one, rpm. The builder's own choice (the thesis variant floors its engine
/// speed at the same 800 rpm); not fitted.
inline constexpr double default_idle_rpm = 800.0;
/// Nominal pack voltage when the spec gives none, V: hybrids (parallel and
/// power split), and battery EVs. The builder's own choices; not fitted.
inline constexpr double hybrid_nominal_voltage_V = 200.0;
inline constexpr double ev_nominal_voltage_V = 350.0;
/// A hybrid's SoC window when the spec gives neither end: the Prius's
/// (the window `detail::place_in_window` keeps its levels' places in).
inline constexpr double hybrid_soc_min = 0.4;
inline constexpr double hybrid_soc_max = 0.8;
/// A battery EV's SoC window when the spec gives neither end: the whole pack.
inline constexpr double ev_soc_min = 0.0;
inline constexpr double ev_soc_max = 1.0;
/// A pack's rated power without `battery.max_power_kW` is the motor's rated
/// power divided by this. The builder's own choice; not fitted.
inline constexpr double pack_power_motor_divisor = 0.9;
/// A battery EV's charger efficiency, wall to battery, when the spec gives
/// none. The builder's own choice; not fitted.
inline constexpr double default_charger_efficiency = 0.9;
/// Final-drive efficiency of a driveline without the drag and mesh loss
/// model (EVs, power splits, and parallel hybrids: see
/// build/parallel_hybrid.hpp), and the one its notes give. The builder's own
/// choice; not fitted.
inline constexpr double default_final_drive_efficiency = 0.97;
/// CO2MPAS's final-drive efficiency that goes with its gearbox drag and mesh
/// constants: lossless on one driven axle, 0.98 with two
/// (data/transmissions/automatic_transmission_facts.json).
inline constexpr double co2mpas_final_drive_efficiency_one_axle = 1.0;
inline constexpr double co2mpas_final_drive_efficiency_two_axles = 0.98;
/// Highest top speed for gearing a vehicle by its traction motor's top
/// speed (EVs, power splits), km/h: faster top speeds at rated power are
/// capped at this one. The builder's own choice; not fitted.
inline constexpr double motor_top_speed_cap_kmh = 180.0;
/// Top-gear engine speed at 100 km/h of an engine car geared for cruise,
/// rpm: the overdrive gearing of light-duty cars since the 2000s (about
/// 1800 to 2300 rpm in top gear at 100 km/h, i.e. an N/V of roughly 30 to 37
/// rpm/mph); the middle of that range.
inline constexpr double overdrive_rpm_at_100kmh = 2000.0;
/// Top speed at rated power from which an engine vehicle gets an overdrive
/// top gear, km/h: cars that can go far faster than highway speeds (130 km/h)
/// are geared for cruise; slower vehicles (small two-wheelers, heavy
/// trucks) need their top gear to reach their top speed.
inline constexpr double overdrive_min_top_speed_kmh = 150.0;

// ---------------------------------------------------------------------------
// Engines, converters, shifting, machines
// ---------------------------------------------------------------------------

/// Warm-up of a built engine (thermal_warm_up), per litre of displacement:
/// the lumped heat capacity of block, head, coolant and oil, J/K per L.
/// FASTSim's thermal model takes 150 kJ/K for a mid-size car's engine by
/// default (its calibrations search 50 to 200 kJ/K; its calibrated 2012
/// Ford Fusion 2.5 L has 194), i.e. 60 kJ/K per L for a 2.5 L engine
/// (physically 20 to 80).
inline constexpr double engine_heat_capacity_J_per_K_per_L = 60e3;
/// Share of the fuel's heat that warms the engine while the thermostat is
/// shut: the heat rejected to the coolant and structure at part load, 25 to
/// 35 % of the fuel energy (the rest leaves as exhaust and brake work).
inline constexpr double engine_warm_up_heat_fraction = 0.3;
/// Extra friction of an engine at the test cell's 25 °C over a warm one,
/// as mean effective pressure, Pa: cold oil roughly doubles the rubbing
/// friction of a warm engine (0.8 to 1.2 bar at low speed), physically 0.6
/// to 1.5 bar.
inline constexpr double engine_cold_fmep_Pa = 1.0e5;
/// Lowest engine speed of fuel cut-off in overrun for a built conventional
/// car, rpm: below it the control unit fires the engine again and lets the
/// car coast on the brakes. Toyota's 1.8 L (1ZZ-FE) resumes fuel below
/// 1200 rpm; rusEFI's defaults resume below 1300 (production calibrations
/// 1000 to 1500). Taken a priori, not fitted (see docs/design.md for the
/// sensitivity).
inline constexpr double engine_fuel_cut_min_rpm = 1200.0;
/// Road speed from which a built conventional car accepts its top gear,
/// km/h: its shift schedule's lowest engine speed after an upshift is the
/// top gear's engine speed at this road speed, in every gear, but not less
/// than ALPHA's 1200 rpm (below it a tall-geared car would run under the
/// converter's lock-up speed); downshifts stay at ALPHA's 1100 rpm. Shift
/// schedules are placed by road speed (manufacturers' recommended upshifts into the top
/// gear of five- and six-speed manuals are at 41 to 50 mph, 66 to 80 km/h),
/// so a car geared short (a high N/V) turns its engine faster in town as
/// well as on the highway. 72 km/h (44.9 mph) is EPA ALPHA's
/// upshift_min_speed of 1200 rpm (data/transmissions/
/// automatic_transmission_facts.json) at the mean N/V of the test car
/// list's 525 gasoline cars, 26.7 rpm/mph: an input of the list, not its
/// measured fuel economy. Physically 65 to 80 km/h.
inline constexpr double top_gear_min_speed_kmh = 72.2;
/// ALPHA's lowest engine speed after an upshift (the floor above) and its
/// downshift speed, rpm.
inline constexpr double alpha_upshift_min_rpm = 1200.0;
inline constexpr double alpha_downshift_rpm = 1100.0;
/// Whether a built automatic loads its engine with the stalled converter
/// at rest. It does not: with ALPHA's converter sizing (peak torque
/// absorbed at 3030 rpm) a stalled converter at idle takes 7 % of peak
/// torque, which on the test car list moves the automatics' FTP bias from
/// about 0 to -5 %; current 8- to 10-speed automatics decouple at
/// standstill (neutral idle). Estimated from the list, see docs/design.md.
inline constexpr bool converter_stalled_at_rest = false;
/// Lowest speed at which a built CVT closes its converter's lock-up, km/h
/// (assumed: CVT calibrations lock up from low speed, about 15 to 25 km/h).
inline constexpr double cvt_lockup_min_kmh = 20.0;
/// Lowest turbine speed at which a built CVT's converter locks up, rpm: the
/// automatics' lock-up speed (parts::lockup_schedule). The CVT's ratio
/// policy holds the engine at no less than this when driving, so that the
/// converter can stay closed: the best-efficiency line alone sits at 800 to
/// 850 rpm up to about 8 kW, where the open converter would slip through
/// city driving (current CVTs hold about 1100 to 1300 rpm, locked from low
/// speed). The floor is the model's own lock-up speed, not a new constant.
inline constexpr double cvt_lockup_min_rpm = parts::lockup_schedule{}.min_rpm;
/// Peak efficiency of a built hybrid's or EV's electric machines with their
/// inverters, where the machine comes from a reference map (the 1997 Prius
/// machines of data/ peak at 0.86 and 0.91, the UQM machines at 0.94):
/// current traction machines peak at 0.94 to 0.97 with their inverters
/// (ORNL's benchmarks of the 2010 and 2017 Prius drives: motor about 0.96,
/// inverter about 0.98 to 0.99). Each reference map keeps its shape and has
/// its losses scaled so that its peak is this (`scale_losses`). Taken a
/// priori, not fitted.
inline constexpr double machine_peak_efficiency = 0.95;
/// Peak brake efficiency of a built hybrid's Atkinson-cycle engine, where
/// it comes from the reference map (SKYACTIV-G, 0.37): the published peaks
/// of current dedicated hybrid engines are 0.40 to 0.41 (Toyota 2ZR-FXE of
/// the 2016 Prius 0.40, A25A-FXS 0.41; Honda's 2.0 L of the Accord hybrid
/// 0.406). The reference map's fuel rate is scaled uniformly to reach it.
/// Taken a priori, not fitted.
inline constexpr double atkinson_peak_efficiency = 0.40;
/// Cooling time constant of a stopped engine, s: a warm engine keeps most
/// of its heat over the FTP's 10-minute soak (physically 0.5 to 2 h).
inline constexpr double engine_cool_time_s = 3600.0;

}  // namespace hevsim::vehicle
