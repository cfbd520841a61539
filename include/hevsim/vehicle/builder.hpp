#pragma once
/// @file
/// From a `vehicle_spec` to a powertrain. Architectures are different types,
/// so the result is a `std::variant` of the powertrains the builder can
/// make (`built_powertrain`); `with_built_vehicle(spec, data_dir, f)` builds
/// and calls `f(powertrain, built)` with the concrete type, so that `f` can
/// simulate it. All use the library's physical ("default") rule sets.
///
/// What the builder does, and writes into `built_vehicle::assumptions`
/// whenever a value did not come from the spec:
/// - engine: the reference map for its kind (spark ignition: ALPHA's GM 2.5 L,
///   or its Ford 2.7 L EcoBoost when boosted; Atkinson: ALPHA's Mazda 2.0 L
///   SKYACTIV-G; diesel: VW 1.9 L TDI), torque (and fuel rate) scaled so
///   that the full-load power equals the rated power (constant BMEP, so the
///   displacement follows). With a displacement, torque is scaled to it and
///   the speed axis stretched so that the power still fits (a diesel's BMEP
///   is raised at the reference speeds instead, `scale_bmep`);
/// - motor: the UQM PowerPhase 100 map, speed scaled to `max_speed_rpm`
///   (when given) and torque so that the peak power is the rated power; a
///   reference machine map (no `motor.map`) has its losses scaled to a
///   current machine's peak efficiency (`machine_peak_efficiency`), and the
///   reference Atkinson engine its fuel to a current hybrid engine's
///   (`atkinson_peak_efficiency`);
/// - battery: Saft lithium-ion modules (ADVISOR Rint data), as many in
///   series as the nominal voltage needs (default 200 V hybrids, 350 V EVs),
///   module capacity scaled so the pack holds the rated energy, resistance
///   scaled so that the Rint power limit at mid-window SoC is the rated pack
///   power (default: motor rated power / 0.9);
/// - gearbox: a generic set of ratios for the type. Final drive: engine cars
///   whose top speed at rated power is at least 150 km/h get an overdrive
///   top gear, 2000 rpm at 100 km/h (the cruise gearing of current cars);
///   slower engine vehicles, and EVs, get the ratio at which top gear
///   reaches the engine's speed of peak power (the motor's top speed) at
///   the top speed the rated power holds on the level;
/// - parallel-hybrid control: `parts::efficient_parallel_control` (engine
///   off at rest, braking and at low request, never below its
///   best-efficiency torque when running), its levels placed in the SoC
///   window and its powers scaled to the engine as the power split's;
/// - power split: see `detail::power_split_for` (Toyota-type planetary,
///   Prius MG1/MG2 maps scaled, engine on its best-efficiency line).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/torque_converter.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/powertrains/electric.hpp>
#include <hevsim/powertrains/parallel.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle {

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
  std::vector<std::string> assumptions;         ///< one sentence each
  double charger_efficiency = 1.0;              ///< battery EVs: wall → battery, (0, 1]
  double soc_start_a = 0.0, soc_start_b = 0.0;  ///< hybrids: the two starts of the linear SoC correction
};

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

/// Generic gear sets when the spec gives none (typical of current cars).
inline const std::vector<double>& generic_ratios(gearbox_kind k) {
  static const std::vector<double> manual{3.45, 1.94, 1.29, 0.97, 0.78};
  static const std::vector<double> automatic{4.15, 2.37, 1.56, 1.16, 0.86, 0.69};
  static const std::vector<double> single{1.0};
  static const std::vector<double> cvt{2.8, 0.4};  // [low, overdrive]: a spread of 7, as current belt and chain CVTs
  return k == gearbox_kind::manual      ? manual
         : k == gearbox_kind::automatic ? automatic
         : k == gearbox_kind::cvt       ? cvt
                                        : single;
}
/// Generic gear efficiency by gearbox type when the spec gives none.
[[nodiscard]] constexpr double generic_gear_efficiency(gearbox_kind k) noexcept {
  return k == gearbox_kind::automatic ? 0.94 : 0.97;
}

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

/// Full-load power curve maximum of an engine map: {power W, speed rad/s}.
[[nodiscard]] inline std::pair<double, double> peak_power(const engine_map_data& d) {
  std::pair<double, double> best{0.0, 0.0};
  for (Eigen::Index k = 0; k < d.curve_speed_rad_s.size(); ++k) {
    const double p = d.max_torque_Nm[k] * d.curve_speed_rad_s[k];
    if (p > best.first) best = {p, d.curve_speed_rad_s[k]};
  }
  return best;
}
/// Peak (intermittent) motoring power of a machine map, W.
[[nodiscard]] inline double peak_power(const motor_map_data& d) {
  double best = 0.0;
  for (Eigen::Index k = 0; k < d.curve_speed_rad_s.size(); ++k)
    best = std::max(best, d.max_torque_Nm[k] * d.overtorque_factor * d.curve_speed_rad_s[k]);
  return best;
}

/// An engine with torque × k_torque and speed × k_speed: the efficiency at a
/// scaled point equals the source's (fuel rate × k_torque·k_speed).
/// @pre k_torque > 0, k_speed > 0.
[[nodiscard]] inline engine_map_data scale_engine(const engine_map_data& src, double k_torque, double k_speed) {
  engine_map_data d = scale_displacement(src, src.displacement_L * k_torque);
  d.speed_rad_s *= k_speed;
  d.curve_speed_rad_s *= k_speed;
  d.fuel_rate_g_per_s *= k_speed;
  if (d.idle_speed_rad_s) *d.idle_speed_rad_s *= k_speed;
  return d;
}
/// A machine with torque × k_torque and speed × k_speed (electrical power ×
/// both), efficiency unchanged at scaled points.
[[nodiscard]] inline motor_map_data scale_motor(motor_map_data m, double k_torque, double k_speed) {
  m = scale_torque(std::move(m), k_torque);
  m.speed_rad_s *= k_speed;
  m.curve_speed_rad_s *= k_speed;
  if (m.electrical_input_W) *m.electrical_input_W *= k_speed;
  return m;
}

/// The vehicle's body, with A/B/C coefficients when the spec gives them.
[[nodiscard]] inline vehicle_body body_of(const vehicle_spec& s) {
  vehicle_body b;
  b.mass_kg = s.test_mass_kg;
  b.wheel_radius_m = s.wheel_radius_m;
  if (s.road_load.abc) {
    const auto& r = *s.road_load.abc;
    b.coastdown = coastdown_coefficients::from_lbf_mph(r.a_lbf, r.b_lbf_per_mph, r.c_lbf_per_mph2);
  } else {
    b.drag_coefficient = s.road_load.cd_crr->drag_coefficient;
    b.frontal_area_m2 = s.road_load.cd_crr->frontal_area_m2;
    b.rolling_coefficient = s.road_load.cd_crr->rolling_coefficient;
  }
  return b;
}

namespace detail {
/// Bisection of [lo, hi], `iterations` halvings; `below(x)` says the root
/// lies above x. Returns the last interval's midpoint.
template <class Below>
[[nodiscard]] double bisect(double lo, double hi, int iterations, Below below) {
  for (int it = 0; it < iterations; ++it) {
    const double mid = 0.5 * (lo + hi);
    (below(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace detail

/// Top speed on the level: where power_W equals the road-load power, m/s
/// (bisection on [0, 150] m/s; road-load power rises with speed).
[[nodiscard]] inline double top_speed_mps(const vehicle_body& b, double power_W) {
  const coastdown_coefficients c = b.coastdown ? *b.coastdown : coastdown_of(b);
  if (c.force_N(150.0) * 150.0 < power_W) return 150.0;
  return detail::bisect(0.0, 150.0, 100, [&](double v) { return c.force_N(v) * v < power_W; });
}

namespace detail {
using hevsim::detail::concat;

/// v with 3 significant digits, never in exponent form (6000, not 6e+03).
[[nodiscard]] inline std::string fmt(double v) {
  std::ostringstream os;
  if (std::abs(v) >= 1000.0)
    os << std::fixed << std::setprecision(0) << v;
  else
    os << std::setprecision(3) << v;
  return os.str();
}

template <std::size_t N>
[[nodiscard]] stepped_gearbox<N> make_gearbox(const std::vector<double>& ratios, double eff, double fd, double fd_eff) {
  stepped_gearbox<N> g;
  for (std::size_t k = 0; k < N; ++k) {
    g.ratio[k] = ratios[k];
    g.efficiency_slope[k] = 0.0;
    g.efficiency_intercept[k] = eff;
  }
  g.final_drive_ratio = fd;
  g.final_drive_efficiency = fd_eff;
  return g;
}

/// A gearbox with drag and mesh losses `c` (co2mpas_gearbox_losses, or the
/// spec's efficiency in every gear and no drag where it gives one).
template <std::size_t N>
[[nodiscard]] spin_mesh_gearbox<N> make_loss_gearbox(const std::vector<double>& ratios, const gearbox_loss_constants& c,
                                                     double fd, double fd_eff) {
  spin_mesh_gearbox<N> g;
  for (std::size_t k = 0; k < N; ++k) g.ratio[k] = ratios[k];
  g.spin_Nm = c.spin_Nm;
  g.spin_Nm_per_rpm = c.spin_Nm_per_rpm;
  g.mesh_efficiency = c.mesh_efficiency;
  g.final_drive_ratio = fd;
  g.final_drive_efficiency = fd_eff;
  return g;
}

/// A built box's losses: the spec's gear efficiency in every gear and no
/// drag where it gives one, else CO2MPAS's constants for the engine's peak
/// torque, with or without a converter.
[[nodiscard]] inline gearbox_loss_constants gearbox_losses_for(const vehicle_spec& s, double max_torque_Nm,
                                                              bool converter) noexcept {
  return s.gearbox.efficiency ? gearbox_loss_constants{0.0, 0.0, *s.gearbox.efficiency}
                              : co2mpas_gearbox_losses(max_torque_Nm, converter);
}

/// The BMEP factor k at which `scale_bmep` gives an engine map the full-load
/// peak power `p_W`: the peak over the curve's nodes of (k·(T_max + T_f) −
/// T_f)·ω rises with k, so bisection on [0.1, 10] finds it.
[[nodiscard]] inline double bmep_factor_for(const engine_map_data& d, double p_W) noexcept {
  const auto peak_at = [&](double k) {
    double best = 0.0;
    for (Eigen::Index c = 0; c < d.curve_speed_rad_s.size(); ++c) {
      const double t_f = -d.closed_throttle_torque_Nm[c];
      best = std::max(best, (k * (d.max_torque_Nm[c] + t_f) - t_f) * d.curve_speed_rad_s[c]);
    }
    return best;
  };
  return bisect(0.1, 10.0, 60, [&](double k) { return peak_at(k) < p_W; });
}

/// The warm-up of a built engine (the constants above, by its displacement).
[[nodiscard]] inline thermal_warm_up warm_up_for(const engine_map_data& e, std::vector<std::string>& notes) {
  thermal_warm_up w;
  w.heat_capacity_J_per_K = engine_heat_capacity_J_per_K_per_L * e.displacement_L;
  w.heat_fraction = engine_warm_up_heat_fraction;
  w.cold_fmep_Pa = engine_cold_fmep_Pa;
  w.displacement_m3 = e.displacement_L * 1e-3;
  w.cool_time_s = engine_cool_time_s;
  notes.push_back(concat("warm-up: ", fmt(w.heat_capacity_J_per_K / 1000.0), " kJ/K from ", fmt(w.ambient_C), " to ",
                         fmt(w.warm_C), " C on ", fmt(w.heat_fraction * 100.0), " % of the fuel heat; cold friction ",
                         fmt(w.cold_fmep_Pa / 1e5), " bar at ambient"));
  return w;
}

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


/// Engine data for the spec: reference map scaled to the rated power.
inline engine_map_data engine_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                  std::vector<std::string>& notes) {
  const engine_spec& e = *s.engine;
  const bool boosted =
      e.kind == engine_kind::spark_ignition && e.displacement_L && is_boosted(e.rated_power_kW, *e.displacement_L);
  const char* by_kind = e.kind == engine_kind::diesel     ? ref.diesel
                        : e.kind == engine_kind::atkinson ? ref.atkinson
                        : boosted                         ? ref.turbocharged
                                                          : ref.spark_ignition;
  const std::string rel = e.map ? "maps/" + *e.map : std::string(by_kind);
  if (!e.map)
    notes.push_back(concat("engine: reference map ", rel, " (for ",
                           boosted ? concat("boosted spark_ignition engines, above ", fmt(boosted_kW_per_L), " kW/L")
                                   : concat(to_string(e.kind), " engines"),
                           ")"));
  engine_map_data src = io::load_engine_map(data_dir + "/" + rel);
  if (src.closed_throttle_torque_Nm.size() == 0) {
    src = willans_closed_throttle(std::move(src));
    notes.push_back("engine: closed-throttle torque from the map's Willans line (zero fuel), the map has no motoring data");
  }
  const double p_ref = peak_power(src).first, p_rated = e.rated_power_kW * units::kW;
  engine_map_data d;
  if (e.displacement_L && e.kind == engine_kind::diesel) {
    // A diesel's rated speed is bounded by its combustion (current light-duty
    // diesels peak at 3500 to 4200 rpm, as the reference 1990s TDI does): a
    // higher rating is a higher BMEP at the same speeds, with the friction of
    // its displacement.
    const engine_map_data by_d = scale_displacement(src, *e.displacement_L);
    const double k = bmep_factor_for(by_d, p_rated);
    if (!(k >= 0.5 && k <= 3.0))
      throw data_error(concat(s.file, ": fields 'engine.rated_power_kW' (", e.rated_power_kW,
                              ") and 'engine.displacement_L' (", *e.displacement_L,
                              ") would need the reference map's BMEP × ", k, " (outside 0.5 to 3)"));
    // The idle speed is not used by the scaling; map_engine only needs one.
    d = scale_bmep(map_engine<linear_interp>(by_d, {by_d.idle_speed_rad_s.value_or(800.0 * units::rpm)}), k);
    notes.push_back(concat("engine: torque scaled x", fmt(by_d.displacement_L / src.displacement_L), " to ",
                           fmt(*e.displacement_L), " L (constant BMEP), then BMEP x", fmt(k),
                           " at the reference speeds to reach ", fmt(e.rated_power_kW), " kW (friction as the displacement's)"));
  } else if (e.displacement_L) {
    const double k_t = *e.displacement_L / src.displacement_L, k_w = p_rated / (p_ref * k_t);
    if (!(k_w >= 0.5 && k_w <= 2.0))
      throw data_error(concat(s.file, ": fields 'engine.rated_power_kW' (", e.rated_power_kW,
                              ") and 'engine.displacement_L' (", *e.displacement_L,
                              ") would need the reference map's speed × ", k_w, " (outside 0.5 to 2)"));
    notes.push_back(concat("engine: torque scaled x", fmt(k_t), " to ", fmt(*e.displacement_L),
                           " L (constant BMEP), speed x", fmt(k_w), " to reach ", fmt(e.rated_power_kW), " kW"));
    d = scale_engine(src, k_t, k_w);
  } else {
    const double k_t = p_rated / p_ref;
    notes.push_back(concat("engine: torque and fuel rate scaled x", fmt(k_t), " from ", fmt(p_ref / units::kW),
                           " kW to ", fmt(e.rated_power_kW), " kW at the reference speeds (displacement taken as ",
                           fmt(src.displacement_L * k_t), " L)"));
    d = scale_engine(src, k_t, 1.0);
  }
  if (e.idle_rpm) {
    d.idle_speed_rad_s = *e.idle_rpm * units::rpm;
  } else if (!d.idle_speed_rad_s) {
    d.idle_speed_rad_s = 800.0 * units::rpm;
    notes.push_back("engine: idle speed 800 rpm (not in the spec or the map)");
  } else {
    notes.push_back(concat("engine: idle speed ", fmt(units::to_rpm(*d.idle_speed_rad_s)), " rpm from the map"));
  }
  if (!e.map && e.kind == engine_kind::atkinson) {
    // The reference map stands in for a current hybrid engine's shape; its level is that engine's.
    const double peak = peak_brake_efficiency(map_engine<linear_interp>(d, {*d.idle_speed_rad_s}));
    d.fuel_rate_g_per_s *= peak / atkinson_peak_efficiency;
    notes.push_back(concat("engine: fuel rate x", fmt(peak / atkinson_peak_efficiency), " for a peak brake efficiency of ",
                           fmt(atkinson_peak_efficiency), " (the map's ", fmt(peak), "), a current hybrid engine's"));
  }
  return d;
}

/// A reference machine map with its losses scaled so that it peaks at
/// machine_peak_efficiency (unchanged if it already does better). The
/// factor is found by bisection: a motoring and a generating point respond
/// differently to it (η' = 1/(1 + k(1/η − 1)) against 1 − k(1 − η)), so the
/// peak may move between them.
inline motor_map_data current_machine(motor_map_data m, std::vector<std::string>& notes) {
  const double peak = peak_efficiency(map_motor(m));
  if (!(peak < machine_peak_efficiency)) return m;
  // The peak falls as k rises: above the target near 0, below it at 1.
  const double k = bisect(0.0, 1.0, 40, [&](double x) {
    return peak_efficiency(map_motor(scale_losses(m, x))) > machine_peak_efficiency;
  });
  notes.push_back(concat("machine ", m.id, ": losses x", fmt(k), " for a peak efficiency of ",
                         fmt(machine_peak_efficiency), " with its inverter (the map's ", fmt(peak), "), a current machine's"));
  return scale_losses(std::move(m), k);
}

/// Motor map for the spec: reference map scaled to the rated power (and speed).
inline motor_map_data motor_for(const vehicle_spec& s, const std::string& data_dir, const char* reference_map,
                                std::vector<std::string>& notes) {
  const motor_spec& m = *s.motor;
  const std::string rel = m.map ? "maps/" + *m.map : std::string(reference_map);
  const motor_map_data src = io::load_motor_map(data_dir + "/" + rel);
  const double top = src.speed_rad_s[src.speed_rad_s.size() - 1];
  const double k_w = m.max_speed_rpm ? *m.max_speed_rpm * units::rpm / top : 1.0;
  const double k_t = m.rated_power_kW * units::kW / (peak_power(src) * k_w);
  notes.push_back(
      concat("motor: ", m.map ? "" : "reference ", "map ", rel, " scaled to ", fmt(m.rated_power_kW),
             " kW peak (torque x", fmt(k_t), ", speed x", fmt(k_w),
             m.max_speed_rpm ? ")" : concat(", top speed ", fmt(units::to_rpm(top)), " rpm as the map's)")));
  motor_map_data scaled = scale_motor(src, k_t, k_w);
  return m.map ? scaled : current_machine(std::move(scaled), notes);
}

/// Rint pack for the spec.
inline rint_battery battery_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                std::vector<std::string>& notes, double default_V, double default_soc_min,
                                double default_soc_max, double motor_W) {
  const battery_spec& b = *s.battery;
  const std::string rel = b.module ? "batteries/" + *b.module : std::string(ref.battery_module);
  battery_module_data mod = io::load_battery_module(data_dir + "/" + rel);
  const double volts = b.nominal_voltage_V.value_or(default_V);
  if (!b.nominal_voltage_V)
    notes.push_back(concat("battery: nominal voltage ", fmt(default_V), " V (not in the spec)"));
  if (mod.nominal_voltage_derived)
    notes.push_back(concat("battery: module nominal voltage ", fmt(mod.nominal_voltage_V), " V, the OCV at SoC 0.5 and ",
                           "25 C (", rel, " gives none)"));
  const int series = std::max(1, static_cast<int>(std::lround(volts / mod.nominal_voltage_V)));
  const double pack_V = series * mod.nominal_voltage_V;
  const double want_Ah = b.energy_kWh * 1000.0 / pack_V;
  rint_battery::params p;
  p.series = series;
  const double k = want_Ah / rint_battery(mod, p).capacity_Ah();  // the module's capacity at the pack's 25 °C
  p.soc_min = b.soc_min.value_or(default_soc_min);
  p.soc_max = b.soc_max.value_or(default_soc_max);
  if (!b.soc_min || !b.soc_max)
    notes.push_back(concat("battery: SoC window ", fmt(p.soc_min), "-", fmt(p.soc_max), " (",
                           !b.soc_min && !b.soc_max ? "neither end" : "one end", " in the spec)"));
  if (!(p.soc_min < p.soc_max))
    throw data_error(concat(s.file, ": battery SoC window is empty: soc_min ", p.soc_min, ", soc_max ", p.soc_max));
  // Capacity × k (a bigger cell of the same chemistry); resistance ÷ k_r,
  // chosen so that the pack's Rint power limit at mid-window SoC is the
  // rated pack power (the module's own power-to-energy ratio would leave a
  // small hybrid pack far below it).
  const battery_state mid{0.5 * (p.soc_min + p.soc_max)};
  mod.capacity_Ah *= k;
  const double p_unit = rint_battery(mod, p).max_discharge_W(mid);  // at the module's own resistance
  const double target_W = b.max_power_kW ? *b.max_power_kW * units::kW : motor_W / 0.9;
  const double k_r = target_W / p_unit;
  mod.r_discharge_ohm /= k_r;
  mod.r_charge_ohm /= k_r;
  rint_battery pack(mod, p);
  notes.push_back(
      concat("battery: Rint pack of ", series, " x ", mod.id, " modules (", fmt(pack_V), " V), module capacity x",
             fmt(k), " (", fmt(want_Ah), " Ah for ", fmt(b.energy_kWh), " kWh), resistance / ", fmt(k_r), " for a ",
             fmt(target_W / units::kW), " kW power limit ",
             b.max_power_kW ? "(battery.max_power_kW)" : "(motor rated power / 0.9: no battery.max_power_kW)",
             " at SoC ", fmt(mid.soc)));
  return pack;
}

/// Ratios, gear efficiency and final drive for a powertrain whose top gear
/// should reach `shaft_speed` (rad/s) at the top speed `power_W` holds.
struct driveline {
  std::vector<double> ratios;
  double gear_efficiency, final_drive, final_drive_efficiency;
};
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

/// `overdrive`: an engine drives the wheels, so top gear may be an overdrive
/// (see overdrive_rpm_at_100kmh); otherwise (EVs) top gear reaches
/// `shaft_speed` at the top speed.
/// `loss_model`: the gearbox's losses come from a drag and mesh model
/// (make_loss_gearbox), whose constants (CO2MPAS's) go with CO2MPAS's final
/// drive: lossless on one driven axle, 0.98 with two; `gear_efficiency` is
/// then only the top-speed estimate's.
inline driveline driveline_for(const vehicle_spec& s, gearbox_kind default_kind, double shaft_speed, double power_W,
                               double top_speed_cap_mps, bool overdrive, std::vector<std::string>& notes,
                               bool loss_model = false) {
  driveline d{};
  const gearbox_kind kind = s.gearbox_given ? s.gearbox.kind : default_kind;
  if (!s.gearbox_given) notes.push_back(concat("gearbox: ", to_string(kind), " (type not in the spec)"));
  d.ratios = s.gearbox.ratios.empty() ? generic_ratios(kind) : s.gearbox.ratios;
  if (s.gearbox.ratios.empty() && kind != gearbox_kind::single_speed) {
    std::string r;
    for (double x : d.ratios) r += (r.empty() ? "" : ", ") + fmt(x);
    notes.push_back(concat("gearbox: generic ", to_string(kind), " ratios ", r));
  }
  d.gear_efficiency = s.gearbox.efficiency.value_or(generic_gear_efficiency(kind));
  if (!s.gearbox.efficiency && !loss_model)
    notes.push_back(concat("gearbox: efficiency ", fmt(d.gear_efficiency), " in every gear"));
  const double fd_default = loss_model ? (s.final_drive.all_wheel_drive ? 0.98 : 1.0) : 0.97;
  d.final_drive_efficiency = s.final_drive.efficiency.value_or(fd_default);
  if (!s.final_drive.efficiency)
    notes.push_back(concat("final drive: efficiency ", fmt(fd_default),
                           loss_model ? (s.final_drive.all_wheel_drive ? " (two driven axles, CO2MPAS)"
                                                                       : " (one driven axle, CO2MPAS)")
                                      : ""));
  if (s.final_drive.ratio) {
    d.final_drive = *s.final_drive.ratio;
    return d;
  }
  const vehicle_body b = body_of(s);
  const double v =
      std::min(top_speed_mps(b, power_W * d.gear_efficiency * d.final_drive_efficiency), top_speed_cap_mps);
  if (overdrive && v >= overdrive_min_top_speed_kmh * units::kmh) {
    // A car whose top speed is far above highway speeds is geared for cruise,
    // not for top speed: its top gear is an overdrive that keeps the engine
    // near 2000 rpm at 100 km/h (low speed, high load: the efficient part of
    // the map), and it reaches top speed in a lower gear.
    const double w_wheel = 100.0 * units::kmh / s.wheel_radius_m;
    d.final_drive = overdrive_rpm_at_100kmh * units::rpm / w_wheel / d.ratios.back();
    notes.push_back(concat("final drive: ratio ", fmt(d.final_drive), " so that top gear turns ",
                           fmt(overdrive_rpm_at_100kmh), " rpm at 100 km/h (overdrive top gear: top speed at ",
                           "rated power ", fmt(v / units::kmh), " km/h, at least ", fmt(overdrive_min_top_speed_kmh),
                           ")"));
    return d;
  }
  d.final_drive = shaft_speed / (v / s.wheel_radius_m) / d.ratios.back();
  notes.push_back(concat("final drive: ratio ", fmt(d.final_drive), " so that top gear turns ",
                         fmt(units::to_rpm(shaft_speed)), " rpm at ", fmt(v / units::kmh), " km/h",
                         v < top_speed_cap_mps ? " (top speed at rated power)" : " (speed cap)"));
  return d;
}

/// A hybrid manager's levels and powers for a SoC window [lo, hi] and an
/// engine of rated power p_W. The Prius's defaults (43 kW, window 0.4-0.8)
/// keep their place in the window (target at its middle, low and high levels
/// 1/8 in from its ends) and their share of the rated power (start above
/// about 1/6, stop below 1/12: below such loads an engine runs far from its
/// efficient region, so the car drives electrically instead; charge gain
/// the rated power per unit SoC).
template <class Manager>
void place_in_window(Manager& m, double lo, double hi, double p_W) noexcept {
  const double w = hi - lo;
  m.soc_target = lo + 0.5 * w;
  m.soc_low = lo + 0.125 * w;
  m.soc_high = lo + 0.875 * w;
  m.engine_on_W = p_W / 6.0;
  m.engine_off_W = p_W / 12.0;
  m.charge_gain_W = p_W;
}

/// A power-split hybrid after the Toyota Hybrid System: planetary with 30
/// sun and 78 ring teeth (the tooth counts of Toyota's and Ford's
/// power-split transaxles), engine on the carrier, MG1 on the sun, MG2 and
/// the final drive on the ring. MG1 is the Prius MG1 map with its torque
/// scaled like the engine's (it must react Ns/(Ns+Nr) of the engine torque,
/// so it keeps the Prius's torque margin); MG2 the Prius MG2 map scaled to
/// the motor's rated power; final drive so that MG2's top speed is reached
/// at the top speed the engine's rated power holds (capped at 180 km/h);
/// control: engine on the best-efficiency line (`best_line_split`).
inline power_split_car power_split_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                       double acc_W, double& soc_a, double& soc_b, std::vector<std::string>& notes) {
  const engine_map_data e = engine_for(s, data_dir, ref, notes);
  const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
  const map_motor mg2(motor_for(s, data_dir, ref.split_mg2, notes));
  const engine_map_data toyota = io::load_engine_map(data_dir + "/" + ref.split_mg1_engine);
  const double k_mg1 = e.max_torque_Nm.maxCoeff() / toyota.max_torque_Nm.maxCoeff();
  motor_map_data mg1_data = scale_torque(io::load_motor_map(data_dir + "/" + ref.split_mg1), k_mg1);
  mg1_data.electrical_input_W.reset();  // the file's electrical power is lossless: use its efficiency table
  const map_motor mg1(current_machine(std::move(mg1_data), notes));
  const rint_battery pack = battery_for(s, data_dir, ref, notes, 200.0, 0.4, 0.8, s.motor->rated_power_kW * units::kW);

  power_split_common cm;
  cm.planetary = {30, 78, 1.0};
  cm.final_drive_efficiency = s.final_drive.efficiency.value_or(0.97);
  if (!s.final_drive.efficiency) notes.push_back("final drive: efficiency 0.97 (planetary lossless)");
  const double p_e = peak_power(e).first;
  const double v = std::min(top_speed_mps(body_of(s), p_e * cm.final_drive_efficiency), 180.0 * units::kmh);
  cm.final_drive_ratio = s.final_drive.ratio.value_or(mg2.max_speed() / (v / s.wheel_radius_m));
  if (!s.final_drive.ratio)
    notes.push_back(concat("final drive: ratio ", fmt(cm.final_drive_ratio), " so that MG2 turns its top speed ",
                           fmt(units::to_rpm(mg2.max_speed())), " rpm at ", fmt(v / units::kmh), " km/h"));
  cm.engine_max_speed_rad_s = e.speed_rad_s[e.speed_rad_s.size() - 1];
  cm.mg1_max_speed_rad_s = mg1.max_speed();
  const double lo = s.battery->soc_min.value_or(0.4), hi = s.battery->soc_max.value_or(0.8), w = hi - lo;
  cm.initial_soc = lo + 0.5 * w;
  soc_a = cm.initial_soc;
  soc_b = lo + 0.75 * w;

  best_line_split ctl;
  ctl.line = best_efficiency_line(engine);
  place_in_window(ctl, lo, hi, p_e);
  notes.push_back(concat("power split: planetary 30/78, MG1 = Prius MG1 map, torque x", fmt(k_mg1),
                         " (as the engine's); engine on the best-efficiency line, on above ",
                         fmt(ctl.engine_on_W / 1000.0), " kW and off below ", fmt(ctl.engine_off_W / 1000.0),
                         " kW of demand (1/6 and 1/12 of rated power), SoC target ", fmt(ctl.soc_target), " (low ",
                         fmt(ctl.soc_low), ", high ", fmt(ctl.soc_high), "), charge gain ", fmt(p_e / 1000.0),
                         " kW per unit SoC; fuel economy SoC-corrected from starts at ", fmt(soc_a), " and ",
                         fmt(soc_b)));
  return make_power_split_hybrid(power_split_hybrid_params<thermal_warm_up>{s.id, body_of(s), acc_W, cm, ctl,
                                                                             warm_up_for(e, notes)},
                                 engine, mg1, mg2,
                                 pack);
}

/// The CVT car for the spec: a drag_cvt spanning the driveline's [low,
/// overdrive] ratios with losses `gl`, its ratio on the engine's
/// best-efficiency line but never below the lock-up speed when driving,
/// behind the converter (lock-up above cvt_lockup_min_kmh and
/// cvt_lockup_min_rpm).
inline cvt_car cvt_car_for(const vehicle_spec& s, const map_engine<linear_interp>& engine, const driveline& dl,
                           const gearbox_loss_constants& gl, const torque_converter& converter,
                           const thermal_warm_up& warm, double acc_W, const vehicle_body& body) {
  if (dl.ratios.size() != 2 || !(dl.ratios[0] > dl.ratios[1]))
    throw data_error(concat(s.file, ": field 'gearbox.ratios': a cvt needs its lowest and highest ratio, [low gear, ",
                            "overdrive], first larger; has ", dl.ratios.size(), " values"));
  drag_cvt::params cp;
  cp.final_drive_ratio = dl.final_drive;
  cp.ratio_min = dl.ratios[1];
  cp.ratio_max = dl.ratios[0];
  cp.efficiency = gl.mesh_efficiency * dl.final_drive_efficiency;
  cp.spin_Nm = gl.spin_Nm;
  cp.spin_Nm_per_rpm = gl.spin_Nm_per_rpm;
  parts::converter_coupling tc{converter, cvt_lockup_min_kmh * units::kmh, cvt_lockup_min_rpm,
                               converter_stalled_at_rest ? engine.idle_speed() : 0.0};
  using T = parts::cvt_transmission<best_efficiency_ratio, drag_cvt>;
  return cvt_car({s.id, body, 0.0}, parts::wheels{},
                 parts::chain<T, parts::converter_coupling>(
                     T{drag_cvt(cp), best_efficiency_ratio(engine, cvt_lockup_min_rpm * units::rpm)}, tc),
                 parts::engine_drive<map_engine<linear_interp>, thermal_warm_up>{
                     engine, acc_W, warm, engine_fuel_cut_min_rpm * units::rpm},
                 parts::no_bus{}, parts::no_control{});
}

inline double accessory_W_for(const vehicle_spec& s, std::vector<std::string>& notes) {
  if (!s.accessory_kW) notes.push_back("accessories: 0.5 kW (not in the spec)");
  return s.accessory_kW.value_or(0.5) * units::kW;
}

}  // namespace detail

/// Builds the powertrain a spec describes. `data_dir` is hevsim's data/
/// folder (maps and batteries are read from it).
/// @throws data_error naming the file and field if the spec cannot be built
/// (a gear count the builder has no type for, an inconsistent power and
/// displacement, a reference file that does not load, a parameter a
/// powertrain rejects).
[[nodiscard]] inline built_vehicle build_vehicle(const vehicle_spec& s, const std::string& data_dir,
                                                 const reference_files& ref = {}) {
  using detail::concat;
  std::vector<std::string> notes;
  const vehicle_body body = body_of(s);
  if (s.road_load.abc) {
    const drag_and_rolling eq = drag_and_rolling_of(*body.coastdown, body);
    notes.push_back(concat("road load: A/B/C used as given (equivalent Crr ", detail::fmt(eq.rolling_coefficient),
                           ", Cd*A ", detail::fmt(eq.drag_area_m2), " m2; B booked with rolling resistance, a negative B shared with aero)"));
  }
  const double acc_W = detail::accessory_W_for(s, notes);
  std::optional<built_powertrain> pt;
  double charger_efficiency = 1.0, soc_a = 0.0, soc_b = 0.0;
  try {
    if (s.arch == architecture::conventional) {
      const engine_map_data e = detail::engine_for(s, data_dir, ref, notes);
      const auto [p, w_peak] = peak_power(e);
      const detail::driveline dl =
          detail::driveline_for(s, gearbox_kind::automatic, w_peak, p, 1e9, true, notes, true);
      const gearbox_kind kind = s.gearbox_given ? s.gearbox.kind : gearbox_kind::automatic;
      const bool cvt = kind == gearbox_kind::cvt;
      // Current automatics and CVTs start through a converter; manuals and dual-clutch boxes do not.
      const bool automatic = kind == gearbox_kind::automatic || cvt;
      const double t_max = e.max_torque_Nm.maxCoeff();
      std::optional<torque_converter> converter;
      if (automatic) converter = generic_torque_converter(t_max);
      const parts::lockup_schedule lockup{};
      const thermal_warm_up warm = detail::warm_up_for(e, notes);
      // CO2MPAS's constants for boxes without a converter are the ones it applies to CVTs.
      const gearbox_loss_constants gl = detail::gearbox_losses_for(s, t_max, automatic && !cvt);
      const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
      // The schedule's engine speeds follow the gearing (top_gear_min_speed_kmh).
      const double shift_up_rpm =
          std::max(alpha_upshift_min_rpm, units::to_rpm(top_gear_min_speed_kmh * units::kmh / s.wheel_radius_m *
                                                        dl.final_drive * dl.ratios.back()));
      if (cvt) {
        pt = detail::cvt_car_for(s, engine, dl, gl, *converter, warm, acc_W, body);
      } else {
        pt = detail::by_gear_count(
            dl.ratios.size(),
            [&](auto n) -> built_powertrain {
              constexpr std::size_t N = decltype(n)::value;
              conventional_vehicle_params<hysteresis_shift, thermal_warm_up> pp{s.id, body, acc_W, {}, warm};
              pp.shift.overspeed_rpm = units::to_rpm(e.speed_rad_s[e.speed_rad_s.size() - 1]);
              pp.shift.up_rpm = shift_up_rpm;
              pp.shift.down_rpm = alpha_downshift_rpm;
              return make_geared_conventional_vehicle(
                  pp, engine, detail::make_loss_gearbox<N>(dl.ratios, gl, dl.final_drive, dl.final_drive_efficiency),
                  converter, lockup, engine_fuel_cut_min_rpm * units::rpm, converter_stalled_at_rest);
            },
            s, supported_gear_counts{});
      }
      if (s.gearbox.efficiency) {
        notes.push_back(concat("gearbox: efficiency ", detail::fmt(*s.gearbox.efficiency),
                               " in every gear as given, no drag"));
      } else {
        notes.push_back(concat("gearbox: drag ", detail::fmt(gl.spin_Nm), " N*m + ",
                               detail::fmt(gl.spin_Nm_per_rpm * 1000.0), " N*m per 1000 rpm, mesh efficiency ",
                               detail::fmt(gl.mesh_efficiency), " (CO2MPAS hot constants for ", detail::fmt(t_max),
                               " N*m peak torque, ", automatic && !cvt ? "with" : "without",
                               " a torque converter", cvt ? ", which CO2MPAS applies to CVTs" : "", ")"));
      }
      if (converter)
        notes.push_back(concat("torque converter: K at stall ", detail::fmt(converter->k_stall_rpm_per_sqrt_Nm),
                               " rpm/sqrt(N*m) (peak torque absorbed at ",
                               detail::fmt(converter_stall_rpm_at_peak_torque), " rpm), CO2MPAS curve; lock-up ",
                               cvt ? concat("above ", detail::fmt(cvt_lockup_min_kmh), " km/h and ")
                                   : concat("from gear ", lockup.from_gear, " "),
                               "above ", detail::fmt(lockup.min_rpm), " rpm"));
      notes.push_back(concat("fuel cut-off in overrun down to ", detail::fmt(engine_fuel_cut_min_rpm), " rpm"));
      if (cvt)
        notes.push_back(concat("ratio: the engine on its best-efficiency line for the demanded power, never below ",
                               detail::fmt(cvt_lockup_min_rpm),
                               " rpm (the lock-up speed) when driving, within the CVT's range"));
      else
        notes.push_back(concat("shift: hysteresis schedule, top gear from ", detail::fmt(top_gear_min_speed_kmh),
                               " km/h (up from ", detail::fmt(shift_up_rpm), " rpm, at least ",
                               detail::fmt(alpha_upshift_min_rpm), "; down below ", detail::fmt(alpha_downshift_rpm),
                               " rpm), start-stop not modelled"));
      if (converter && !converter_stalled_at_rest) notes.push_back("at rest the converter is decoupled (neutral idle)");
    } else if (s.arch == architecture::parallel_hybrid) {
      const engine_map_data e = detail::engine_for(s, data_dir, ref, notes);
      const thermal_warm_up warm = detail::warm_up_for(e, notes);
      const map_motor motor(detail::motor_for(s, data_dir, ref.motor, notes));
      const rint_battery pack =
          detail::battery_for(s, data_dir, ref, notes, 200.0, 0.4, 0.8, s.motor->rated_power_kW * units::kW);
      const auto [p, w_peak] = peak_power(e);
      const detail::driveline dl = detail::driveline_for(s, gearbox_kind::automatic, w_peak, p, 1e9, true, notes);
      const double engine_top = e.speed_rad_s[e.speed_rad_s.size() - 1];
      parallel_common cm;
      cm.motor_ratio = motor.max_speed() / engine_top;
      cm.regen_limit_W = std::min(s.motor->rated_power_kW, s.battery->max_power_kW.value_or(1e9)) * units::kW;
      const double lo = s.battery->soc_min.value_or(0.4), hi = s.battery->soc_max.value_or(0.8), w = hi - lo;
      const map_engine<linear_interp> engine(e, {*e.idle_speed_rad_s});
      // The box's drag and mesh losses as a conventional car's without a converter (the coupler's clutch launches).
      const gearbox_loss_constants gl = detail::gearbox_losses_for(s, e.max_torque_Nm.maxCoeff(), false);
      parts::efficient_parallel_control ctl;
      detail::place_in_window(ctl, lo, hi, p);
      ctl.best_torque = best_torque_curve(engine);
      cm.initial_soc = ctl.soc_target;
      soc_a = cm.initial_soc;
      soc_b = lo + 0.75 * w;
      notes.push_back(concat("control: engine efficient (off at rest, braking and below ", detail::fmt(ctl.engine_off_W / units::kW),
                             " kW of request, on above ", detail::fmt(ctl.engine_on_W / units::kW),
                             " kW, never below its best-efficiency torque), SoC target ", detail::fmt(ctl.soc_target),
                             " (low ", detail::fmt(ctl.soc_low), ", high ", detail::fmt(ctl.soc_high), "), charge gain ",
                             detail::fmt(p / units::kW), " kW per unit SoC; motor on the engine shaft at ratio ",
                             detail::fmt(cm.motor_ratio), "; fuel economy SoC-corrected from starts at ",
                             detail::fmt(soc_a), " and ", detail::fmt(soc_b)));
      pt = detail::by_gear_count(
          dl.ratios.size(),
          [&](auto n) -> built_powertrain {
            constexpr std::size_t N = decltype(n)::value;
            parallel_hybrid_params<hysteresis_shift, parts::efficient_parallel_control, thermal_warm_up> pp{
                s.id, body, acc_W, cm, {}, ctl, warm};
            pp.shift.overspeed_rpm = units::to_rpm(engine_top);
            return make_parallel_hybrid(
                pp, engine, motor, pack, detail::make_loss_gearbox<N>(dl.ratios, gl, dl.final_drive, dl.final_drive_efficiency));
          },
          s, supported_gear_counts{});
    } else if (s.arch == architecture::power_split) {
      pt = detail::power_split_for(s, data_dir, ref, acc_W, soc_a, soc_b, notes);
    } else {
      const map_motor motor(detail::motor_for(s, data_dir, ref.motor, notes));
      const rint_battery pack =
          detail::battery_for(s, data_dir, ref, notes, 350.0, 0.0, 1.0, s.motor->rated_power_kW * units::kW);
      const detail::driveline dl =
          detail::driveline_for(s, gearbox_kind::single_speed, motor.max_speed(), s.motor->rated_power_kW * units::kW,
                                180.0 * units::kmh, false, notes);
      electric_vehicle_params<least_power_gear> ep{s.id, body, acc_W};
      ep.motor_ratio = 1.0;
      ep.regen_limit_W = std::min(s.motor->rated_power_kW, s.battery->max_power_kW.value_or(1e9)) * units::kW;
      // SAE J1634's multi-cycle test drives a full pack empty, so its energy per
      // cycle is that of the window's middle, not of a full pack (whose
      // charge limit blocks regeneration on the first cycles only).
      ep.initial_soc = 0.5 * (s.battery->soc_min.value_or(0.0) + s.battery->soc_max.value_or(1.0));
      ep.shift = least_power_gear{1.0};
      charger_efficiency = s.battery->charger_efficiency.value_or(0.9);
      if (!s.battery->charger_efficiency) notes.push_back("battery: charger efficiency 0.9 (wall to battery)");
      notes.push_back(concat("EV: each cycle from the middle of the SoC window (", detail::fmt(ep.initial_soc),
                             ", the average of a multi-cycle test from full to empty); consumption = battery "
                             "energy drawn / charger efficiency"));
      pt = make_electric_vehicle(
          ep, motor, pack,
          detail::make_gearbox<1>(dl.ratios, dl.gear_efficiency, dl.final_drive, dl.final_drive_efficiency));
    }
  } catch (const data_error& e) {
    const std::string what = e.what();
    if (!s.file.empty() && what.rfind(s.file, 0) != 0) throw data_error(concat(s.file, ": ", what));
    throw;
  }
  return built_vehicle{std::move(*pt), std::move(notes), charger_efficiency, soc_a, soc_b};
}

/// Builds the spec and calls `f(powertrain, built)` with the powertrain's
/// concrete type; returns what `f` returns (the same type for every powertrain).
/// @throws data_error as build_vehicle.
template <class F>
auto with_built_vehicle(const vehicle_spec& s, const std::string& data_dir, F&& f) {
  const built_vehicle b = build_vehicle(s, data_dir);
  return std::visit([&](const auto& pt) { return f(pt, b); }, b.powertrain);
}

}  // namespace hevsim::vehicle
