#pragma once
// Whole vehicles for tests that need many of them (sweeps, property tests):
// the thesis vehicles composed as examples/vehicles/*.hpp compose them, with
// knobs to scale the body, engine, motor, final drive and pack; their
// thesis variants (the thesis's hand-written powertrains) are in
// support/thesis_vehicles.hpp. Component
// data are loaded once per test run and only read afterwards, so vehicles
// can be built from several threads. Also: a bit-for-bit comparison of two
// runs' results.
#include <hevsim/hevsim.hpp>

#include <boost/hana/at.hpp>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hevsim_test {

// Appended in place: GCC 12 warns (-Warray-bounds, a false positive) on the
// chained operator+ of a temporary once the library is precompiled.
inline std::string data_path(const std::string& rel) {
  std::string path(HEVSIM_DATA_DIR);
  path += '/';
  path += rel;
  return path;
}

/// The component data every builder draws on, loaded on first use.
struct vehicle_data {
  hevsim::engine_map_data tdi = hevsim::io::load_engine_map(data_path("maps/advisor_fc_ci67_vw_1p9_tdi.json"));
  hevsim::engine_map_data saturn = hevsim::io::load_engine_map(data_path("maps/advisor_fc_si95_saturn_1p9_dohc.json"));
  hevsim::engine_map_data prius = hevsim::io::load_engine_map(data_path("maps/advisor_fc_prius_jpn_1p5.json"));
  hevsim::motor_map_data uqm = hevsim::io::load_motor_map(data_path("maps/advisor_mc_pm32ev_uqm_sr218n.json"));
  hevsim::motor_map_data uqm100 = hevsim::io::load_motor_map(data_path("maps/advisor_mc_pm100_uqm_powerphase100.json"));
  hevsim::motor_map_data prius_mg1 = [] {
    auto m = hevsim::io::load_motor_map(data_path("maps/advisor_gc_prius_jpn_mg1.json"));
    m.electrical_input_W.reset();  // lossless in the file: use the efficiency table (as the example)
    return m;
  }();
  hevsim::motor_map_data prius_mg2 = hevsim::io::load_motor_map(data_path("maps/advisor_mc_prius_jpn_mg2.json"));
  hevsim::battery_module_data hawker =
      hevsim::io::load_battery_module(data_path("batteries/advisor_ess_pb12_hawker_genesis_12ah.json"));
  hevsim::battery_module_data nimh =
      hevsim::io::load_battery_module(data_path("batteries/advisor_ess_nimh6_prius_insight.json"));
  hevsim::cvt_map_data justy = hevsim::io::load_cvt_map(data_path("maps/advisor_tx_cvt50_subaru_justy_ecvt.json"));
};

/// Thread-safe after the first call (a function-local static).
inline const vehicle_data& shared_vehicle_data() {
  static const vehicle_data d;
  return d;
}

/// The FTP-75 as tested: cold start, key off during the 10-minute soak.
inline hevsim::drive_cycle ftp75_with_soak() {
  hevsim::io::cycle_options o;
  o.name = "ftp75";
  o.key_on_file = data_path("cycles/ftp75_key_on.csv");
  o.cold_start = true;
  return hevsim::io::load_cycle(data_path("cycles/ftp75.csv"), o);
}

/// The state and the recorded signals of the I-th shaft part of a composed
/// powertrain (wheel side first: 0 is its gearbox or final drive).
template <std::size_t I = 0, class State>
auto& chain_state(State& s) {
  return boost::hana::at_c<I>(s.chain);
}
template <std::size_t I = 0, class Out>
const auto& chain_signals(const Out& o) {
  return boost::hana::at_c<I>(o.point.chain);
}
/// The book of the I-th shaft part in a step's output (the wheels' book comes first).
template <std::size_t I = 0, class Out>
const auto& chain_book(const Out& o) {
  return boost::hana::at_c<1 + I>(o.parts);
}

/// A body with the thesis's wheels, air and gravity.
inline hevsim::vehicle_body body(double mass_kg, double cd, double area_m2, double mu, double wheel_radius_m = 0.33) {
  hevsim::vehicle_body b;
  b.mass_kg = mass_kg;
  b.drag_coefficient = cd;
  b.frontal_area_m2 = area_m2;
  b.rolling_coefficient = mu;
  b.wheel_radius_m = wheel_radius_m;
  return b;
}

/// What a builder varies about its base vehicle. Scales multiply the base
/// vehicle's value; 1 everywhere (and the base body) gives the base vehicle.
struct vehicle_knobs {
  hevsim::vehicle_body body;       ///< the whole body replaces the base vehicle's
  double accessory_W = 500.0;      ///< W; >= 0
  double engine_scale = 1.0;       ///< displacement × this, at constant BMEP; > 0
  double motor_scale = 1.0;        ///< traction-motor torque × this; > 0
  double final_drive_scale = 1.0;  ///< final-drive ratio × this; > 0
  double pack_scale = 1.0;         ///< thesis pack: capacity × this; measured pack: modules in series × this
  int pack_strings = 1;            ///< measured pack: parallel strings; >= 1
  double soc_min = 0.0;            ///< SoC window of the pack, [0, 1]
  double soc_max = 1.0;
  double initial_soc = 0.7;        ///< within [soc_min, soc_max]
};

// ---------------------------------------------------------------------------
// The compositions (one type per architecture and rule set).
// ---------------------------------------------------------------------------

using namespace hevsim;

using conv_manual_default = conventional_vehicle<map_engine<linear_interp>, manual_gearbox_5, hysteresis_shift>;
using conv_automatic_default = conventional_vehicle<map_engine<linear_interp>, automatic_gearbox_4, hysteresis_shift>;
using conv_cvt_default = conventional_vehicle<map_engine<linear_interp>, pushbelt_cvt, best_efficiency_ratio>;
/// A current CVT: a drag_cvt on the best-efficiency line behind a converter with lock-up, warm-up by temperature.
using conv_drag_cvt_default =
    parts::composed<parts::wheels,
                    parts::chain<parts::cvt_transmission<best_efficiency_ratio, drag_cvt>, parts::converter_coupling>,
                    parts::engine_drive<map_engine<linear_interp>, thermal_warm_up>, parts::no_bus,
                    parts::no_control>;
/// A current automatic: 8 speeds with drag and mesh losses behind a torque converter, warm-up by temperature.
using conv_geared_default = geared_conventional_vehicle<map_engine<linear_interp>, spin_mesh_gearbox<8>, hysteresis_shift>;
using series_default = series_hybrid<map_engine<linear_interp>, thesis_battery, manual_gearbox_5, least_power_gear>;
using parallel_default = parallel_hybrid<map_engine<linear_interp>, rint_battery, manual_gearbox_5, hysteresis_shift>;
/// The builder's parallel hybrid: a box with drag and mesh losses, the efficient manager, warm-up by temperature.
using parallel_efficient = parallel_hybrid<map_engine<linear_interp>, rint_battery, spin_mesh_gearbox<5>,
                                           hysteresis_shift, parts::efficient_parallel_control, thermal_warm_up>;
using split_default = power_split_hybrid<map_engine<linear_interp>, map_motor, rint_battery>;
using bev_default = electric_vehicle<rint_battery, manual_gearbox_5, least_power_gear>;
/// A fuel-cell hybrid: one reduction, the motor, the bus with the stack and a NiMH buffer.
using fuel_cell_default =
    parts::composed<parts::wheels, parts::chain<parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>>,
                    parts::electric_machine<map_motor>,
                    parts::dc_bus<rint_battery, parts::bus_accessories, parts::fuel_cell_stack>,
                    parts::fuel_cell_load_following>;
/// A P2 parallel hybrid: 6-speed automatic, engine behind a disconnect clutch, motor on the gearbox input.
using p2_default = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>, parts::shaft_machine<"p2">,
                 parts::disconnect_clutch>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::p2_control>;
/// A two-motor series-parallel hybrid: MG2 on the reduction, a lock-up gear and clutch, the engine with MG1.
using two_motor_default = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>, parts::shaft_machine<"mg2">,
                 parts::fixed_ratio, parts::disconnect_clutch>,
    parts::engine_generator_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::two_motor_control<best_efficiency_line>>;

namespace detail_vehicles {

constexpr double idle = 800.0 * units::rpm;  // thesis idle speed

/// The thesis's final-drive rule (§4.3): 3.9 for a 200–250 N·m map, else 4.8.
inline double thesis_final_drive(double torque_axis_max_Nm) {
  return torque_axis_max_Nm > 200.0 && torque_axis_max_Nm < 250.0 ? 3.9 : 4.8;
}
inline manual_gearbox_5 manual(double torque_axis_max_Nm, const vehicle_knobs& k) {
  return thesis_manual_gearbox(thesis_final_drive(torque_axis_max_Nm) * k.final_drive_scale);
}
inline double top_rpm(const engine_map_data& d) { return units::to_rpm(d.speed_rad_s[d.speed_rad_s.size() - 1]); }

inline thesis_battery thesis_pack(double resistance_ohm, const vehicle_knobs& k) {
  thesis_battery::params p{324.0, 13.0 * k.pack_scale, resistance_ohm};
  p.soc_min = k.soc_min;
  p.soc_max = k.soc_max;
  return thesis_battery(p);
}
inline rint_battery measured_pack(const battery_module_data& m, int base_series, const vehicle_knobs& k) {
  rint_battery::params p{static_cast<int>(base_series * k.pack_scale + 0.5), k.pack_strings, 25.0};
  p.soc_min = k.soc_min;
  p.soc_max = k.soc_max;
  return rint_battery(m, p);
}
inline map_motor uqm_motor(const vehicle_knobs& k) {
  return map_motor(scale_torque(shared_vehicle_data().uqm, k.motor_scale));
}

/// What both FutureCars are built from: the UQM motor, the base motor's
/// top torque (it picks the final drive) and the Saturn map at 1.6 L.
struct futurecar_parts {
  map_motor motor;
  double tmax;
  engine_map_data engine;
};
inline futurecar_parts futurecar(const vehicle_knobs& k) {
  return {uqm_motor(k), shared_vehicle_data().uqm.torque_Nm.maxCoeff(),
          scale_displacement(shared_vehicle_data().saturn, 1.6 * k.engine_scale)};
}

}  // namespace detail_vehicles

// ---------------------------------------------------------------------------
// Builders. Base vehicles: the default knobs below each builder's name. The
// templates' thesis specializations are in support/thesis_vehicles.hpp.
// ---------------------------------------------------------------------------

/// 1996 VW Passat TDI: 1474 kg, Cd 0.34, A 1.9 m², μ 0.0065, 1.9 L TDI.
inline vehicle_knobs passat_knobs() { return {body(1474, 0.34, 1.9, 0.0065)}; }

template <class PT>
PT make_conv_manual(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const engine_map_data d = scale_displacement(shared_vehicle_data().tdi, 1.9 * k.engine_scale);
  conventional_vehicle_params<hysteresis_shift> p{"passat", k.body, k.accessory_W, {}, {}};
  p.shift.overspeed_rpm = top_rpm(d);
  return make_conventional_vehicle(p, map_engine<linear_interp>(d, {idle}), manual(d.torque_Nm.maxCoeff(), k));
}

/// 1996 Chevrolet Lumina: 1500 kg, Cd 0.30, A 2.05 m², μ 0.0075, Saturn map at 3.4 L, 4-speed automatic.
inline vehicle_knobs lumina_knobs() { return {body(1500, 0.30, 2.05, 0.0075)}; }

inline conv_automatic_default make_conv_automatic(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const engine_map_data d = scale_displacement(shared_vehicle_data().saturn, 3.4 * k.engine_scale);
  conventional_vehicle_params<hysteresis_shift> p{"lumina", k.body, k.accessory_W, {}, {}};
  p.shift.overspeed_rpm = top_rpm(d);
  automatic_gearbox_4 g = thesis_automatic_gearbox();
  g.final_drive_ratio *= k.final_drive_scale;
  return make_conventional_vehicle(p, map_engine<linear_interp>(d, {idle}), g);
}

/// The Lumina body with the Saturn map at 2.5 L and an 8-speed automatic
/// (ratios 4.7 … 0.67, final drive 3.2 × the knob) with CO2MPAS's drag, the
/// generic converter, a stalled converter at rest, fuel cut-off down to
/// 1200 rpm and the thermal warm-up.
inline conv_geared_default make_conv_geared(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const engine_map_data d = scale_displacement(shared_vehicle_data().saturn, 2.5 * k.engine_scale);
  thermal_warm_up warm;
  warm.heat_capacity_J_per_K = 60e3 * d.displacement_L;
  warm.displacement_m3 = d.displacement_L * 1e-3;
  conventional_vehicle_params<hysteresis_shift, thermal_warm_up> p{"geared", k.body, k.accessory_W, {}, warm};
  p.shift.overspeed_rpm = top_rpm(d);
  p.shift.up_rpm = 1200.0;
  const double t_max = d.max_torque_Nm.maxCoeff();
  spin_mesh_gearbox<8> g;
  g.ratio = {4.70, 3.13, 2.10, 1.67, 1.29, 1.00, 0.84, 0.67};
  const gearbox_loss_constants c = co2mpas_gearbox_losses(t_max, true);
  g.spin_Nm = c.spin_Nm;
  g.spin_Nm_per_rpm = c.spin_Nm_per_rpm;
  g.mesh_efficiency = c.mesh_efficiency;
  g.final_drive_ratio = 3.2 * k.final_drive_scale;
  return make_geared_conventional_vehicle(p, map_engine<linear_interp>(d, {idle}), g, generic_torque_converter(t_max),
                                          {}, 1200.0 * units::rpm, true);
}

/// The Saturn SL body with the Saturn map at 1.9 L and a drag_cvt (ratios
/// 2.8 … 0.4, final drive 5.5 × the knob, CO2MPAS's drag without a
/// converter) behind the generic converter, stalled at rest, lock-up above
/// 20 km/h; fuel cut-off down to 1200 rpm; the thermal warm-up.
inline conv_drag_cvt_default make_conv_drag_cvt(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const engine_map_data d = scale_displacement(shared_vehicle_data().saturn, 1.9 * k.engine_scale);
  const map_engine<linear_interp> engine(d, {idle});
  const double t_max = d.max_torque_Nm.maxCoeff();
  const gearbox_loss_constants c = co2mpas_gearbox_losses(t_max, false);
  drag_cvt::params cp;
  cp.final_drive_ratio = 5.5 * k.final_drive_scale;
  cp.efficiency = c.mesh_efficiency;
  cp.spin_Nm = c.spin_Nm;
  cp.spin_Nm_per_rpm = c.spin_Nm_per_rpm;
  thermal_warm_up warm;
  warm.heat_capacity_J_per_K = 60e3 * d.displacement_L;
  warm.displacement_m3 = d.displacement_L * 1e-3;
  using T = parts::cvt_transmission<best_efficiency_ratio, drag_cvt>;
  return conv_drag_cvt_default(
      {"drag_cvt", k.body, 0.0}, parts::wheels{},
      parts::chain<T, parts::converter_coupling>(T{drag_cvt(cp), best_efficiency_ratio(engine)},
                                                 {generic_torque_converter(t_max), 20.0 / 3.6, 1000.0, idle}),
      parts::engine_drive<map_engine<linear_interp>, thermal_warm_up>{engine, k.accessory_W, warm, 1200.0 * units::rpm},
      parts::no_bus{}, parts::no_control{});
}

/// 1996 Saturn SL with the Subaru Justy push-belt CVT: 1300 kg, Cd 0.29, A 1.9 m², μ 0.0075.
inline vehicle_knobs saturn_knobs() { return {body(1300, 0.29, 1.9, 0.0075)}; }

inline conv_cvt_default make_conv_cvt_default(const vehicle_knobs& k) {
  const map_engine<linear_interp> engine(scale_displacement(shared_vehicle_data().saturn, 1.9 * k.engine_scale),
                                         {detail_vehicles::idle});
  return make_conventional_vehicle(
      conventional_vehicle_params<best_efficiency_ratio>{"saturn_cvt", k.body, k.accessory_W,
                                                         best_efficiency_ratio(engine), {}},
      engine, pushbelt_cvt(shared_vehicle_data().justy, {}));
}

/// 1997 WVU FutureCar (series): 1800 kg, Cd 0.30, A 2.05 m², μ 0.005, Saturn map at 1.6 L, UQM motor, thesis pack.
inline vehicle_knobs futurecar97_knobs() {
  vehicle_knobs k{body(1800, 0.30, 2.05, 0.005)};
  k.initial_soc = 0.8;
  return k;
}

template <class PT>
PT make_series(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const auto [motor, tmax, d] = futurecar(k);
  series_common common;
  common.initial_soc = k.initial_soc;
  const series_hybrid_params<least_power_gear> p{"futurecar97", k.body, k.accessory_W, common,
                                                 least_power_gear{common.motor_ratio}, {}, {}};
  return make_series_hybrid(p, map_engine<linear_interp>(d, {idle}), motor, thesis_pack(0.52, k), manual(tmax, k));
}

/// The FutureCar 1997 as a battery EV (no engine), with 27 Hawker Genesis 12 Ah modules.
inline vehicle_knobs bev_knobs() {
  vehicle_knobs k{body(1700, 0.30, 2.05, 0.005)};
  k.initial_soc = 0.95;
  return k;
}

inline bev_default make_bev(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const series_common common;
  const double tmax = shared_vehicle_data().uqm.torque_Nm.maxCoeff();
  return make_electric_vehicle(electric_vehicle_params<least_power_gear>{"bev", k.body, k.accessory_W, common.motor_ratio, common.regen_limit_W, k.initial_soc,
                                least_power_gear{common.motor_ratio}},
                               uqm_motor(k), measured_pack(shared_vehicle_data().hawker, 27, k), manual(tmax, k));
}

/// A fuel-cell car like the 2016 Mirai of examples/vehicles/toyota_mirai_2016.hpp: 1884 kg, Cd 0.30,
/// A 2.786 m², μ 0.0076, r 0.334 m; 114 kW stack on FASTSim's H2FC curve; the UQM 100 kW map scaled to
/// 113 kW; 34 NiMH modules; 300 W of accessories. The knobs scale the motor and pack; the stack follows
/// the motor's scale.
inline vehicle_knobs fuel_cell_knobs() {
  vehicle_knobs k{body(1884, 0.30, 2.786, 0.0076, 0.334)};
  k.accessory_W = 300.0;
  k.initial_soc = 0.6;
  return k;
}

inline fuel_cell_default make_fuel_cell(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const motor_map_data& src = shared_vehicle_data().uqm100;
  const map_motor motor(scale_torque(src, 113.0 * units::kW / vehicle::peak_power(src) * k.motor_scale));
  parts::fuel_cell_data fc;
  fc.id = "fastsim_h2fc";
  fc.max_net_W = 114.0 * units::kW * k.motor_scale;
  fc.gross_fraction = {0.0, 0.005, 0.015, 0.04, 0.06, 0.10, 0.14, 0.20, 0.40, 0.60, 0.80, 1.00};
  fc.efficiency = {0.10, 0.30, 0.36, 0.45, 0.50, 0.56, 0.58, 0.60, 0.58, 0.57, 0.55, 0.54};
  fc.aux_base_W = 200.0;  // the part's own auxiliaries exercised too
  fc.aux_fraction = 0.05;
  stepped_gearbox<1> reduction{{1.0}, {0.0}, {0.98}, motor.max_speed() * k.body.wheel_radius_m / (180.0 * units::kmh) *
                                                          k.final_drive_scale, 1.0};
  parts::fuel_cell_load_following control;
  control.soc_target = std::clamp(0.5 * (k.soc_min + k.soc_max), 0.05, 0.95);
  control.soc_low = std::min(control.soc_target - 0.01, k.soc_min + 0.05);
  control.soc_low = std::max(control.soc_low, 0.0);
  return {{"fuel_cell", k.body, k.initial_soc},
          parts::wheels{33.0 * units::kW},
          parts::chain(parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>{reduction, least_power_gear{1.0}}),
          parts::electric_machine<map_motor>{motor},
          parts::dc_bus(measured_pack(shared_vehicle_data().nimh, 34, k), parts::bus_accessories{k.accessory_W},
                        parts::fuel_cell_stack(fc)),
          control};
}

/// The mid-size P2 and two-motor hybrids of examples/vehicles/composed_hybrids.hpp: 1650 kg, Cd 0.28,
/// A 2.3 m², μ 0.008, r 0.32 m, 40 Prius NiMH modules, 500 W of accessories.
inline vehicle_knobs midsize_hybrid_knobs() {
  vehicle_knobs k{body(1650, 0.28, 2.3, 0.008, 0.32)};
  k.initial_soc = 0.6;
  return k;
}

/// The manager's SoC levels inside a random pack window.
template <class Control>
void fit_soc_levels(Control& c, const vehicle_knobs& k) {
  c.soc_target = 0.5 * (k.soc_min + k.soc_max);
  c.soc_low = k.soc_min + 0.25 * (c.soc_target - k.soc_min);
  if constexpr (requires { c.soc_high; }) c.soc_high = k.soc_max - 0.25 * (k.soc_max - c.soc_target);
}

inline p2_default make_p2(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const map_engine<linear_interp> engine(scale_displacement(shared_vehicle_data().saturn, 2.0 * k.engine_scale), {idle});
  const map_motor motor(scale_torque(shared_vehicle_data().uqm, 1.2 * k.motor_scale));
  stepped_gearbox<6> gb;
  gb.ratio = {4.15, 2.37, 1.56, 1.16, 0.86, 0.69};
  gb.efficiency_slope.fill(0.0);
  gb.efficiency_intercept.fill(0.97);
  gb.final_drive_ratio = 3.2 * k.final_drive_scale;
  gb.final_drive_efficiency = 0.98;
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(std::min(engine.max_speed(), motor.max_speed()));
  parts::p2_control control;
  fit_soc_levels(control, k);
  return {{"p2", k.body, k.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::shaft_machine<"p2">{motor}, parts::disconnect_clutch{}),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(measured_pack(shared_vehicle_data().nimh, 40, k), parts::bus_accessories{k.accessory_W}),
          control};
}

inline two_motor_default make_two_motor(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const vehicle_data& v = shared_vehicle_data();
  const map_engine<linear_interp> engine(scale_displacement(v.prius, 2.0 * k.engine_scale), {*v.prius.idle_speed_rad_s});
  const map_motor mg1(scale_torque(v.prius_mg1, 2.0 / 1.5 * k.engine_scale));
  const map_motor mg2(scale_torque(v.uqm100, k.motor_scale));
  const double reduction = mg2.max_speed() * k.body.wheel_radius_m / (180.0 * units::kmh) * k.final_drive_scale;
  const double mg2_at_100 = 100.0 * units::kmh / k.body.wheel_radius_m * reduction;
  parts::two_motor_control<best_efficiency_line> control;
  control.line = best_efficiency_line(engine);
  fit_soc_levels(control, k);
  return {{"two_motor", k.body, k.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>{
                           stepped_gearbox<1>{{1.0}, {0.0}, {0.97}, reduction, 1.0}, least_power_gear{1.0}},
                       parts::shaft_machine<"mg2">{mg2}, parts::fixed_ratio{2000.0 * units::rpm / mg2_at_100},
                       parts::disconnect_clutch{}),
          parts::engine_generator_source<map_engine<linear_interp>>{engine, mg1, 1.0, engine.max_speed(), {}},
          parts::dc_bus(measured_pack(v.nimh, 40, k), parts::bus_accessories{k.accessory_W}),
          control};
}

/// 1998 WVU FutureCar (parallel): 1584 kg, Cd 0.31, A 2.05 m², μ 0.0065, Saturn map at 1.6 L, UQM motor;
/// default rules with 27 Hawker modules, thesis rules with the thesis pack.
inline vehicle_knobs futurecar98_knobs() { return {body(1584, 0.31, 2.05, 0.0065)}; }

template <class PT>
PT make_parallel(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const auto [motor, tmax, d] = futurecar(k);
  parallel_common common;
  common.initial_soc = k.initial_soc;
  parallel_hybrid_params<hysteresis_shift> p{"futurecar98", k.body, k.accessory_W, common, {}, {}, {}};
  p.shift.overspeed_rpm = units::to_rpm(motor.max_speed()) / common.motor_ratio;  // keep the motor in its map
  return make_parallel_hybrid(p, map_engine<linear_interp>(d, {idle}), motor,
                              measured_pack(shared_vehicle_data().hawker, 27, k), manual(tmax, k));
}

/// The FutureCar's parts with the builder's parallel choices: the manual's
/// ratios with CO2MPAS's drag and mesh constants (no converter), the
/// efficient manager on the engine's best-efficiency torque, thermal warm-up.
inline parallel_efficient make_parallel_efficient(const vehicle_knobs& k) {
  using namespace detail_vehicles;
  const map_motor motor = uqm_motor(k);
  const engine_map_data d = scale_displacement(shared_vehicle_data().saturn, 1.6 * k.engine_scale);
  const map_engine<linear_interp> engine(d, {idle});
  const manual_gearbox_5 m = manual(shared_vehicle_data().uqm.torque_Nm.maxCoeff(), k);
  spin_mesh_gearbox<5> g;
  g.ratio = m.ratio;
  const gearbox_loss_constants c = co2mpas_gearbox_losses(d.max_torque_Nm.maxCoeff(), false);
  g.spin_Nm = c.spin_Nm;
  g.spin_Nm_per_rpm = c.spin_Nm_per_rpm;
  g.mesh_efficiency = c.mesh_efficiency;
  g.final_drive_ratio = m.final_drive_ratio;
  g.final_drive_efficiency = m.final_drive_efficiency;
  parallel_common common;
  common.initial_soc = k.initial_soc;
  parts::efficient_parallel_control control;
  control.best_torque = best_torque_curve(engine);
  fit_soc_levels(control, k);
  parallel_hybrid_params<hysteresis_shift, parts::efficient_parallel_control, thermal_warm_up> p{
      "futurecar98_efficient", k.body, k.accessory_W, common, {}, control, {}};
  p.shift.overspeed_rpm = units::to_rpm(motor.max_speed()) / common.motor_ratio;  // keep the motor in its map
  p.cold_start.heat_capacity_J_per_K = 60e3 * d.displacement_L;
  p.cold_start.displacement_m3 = d.displacement_L * 1e-3;
  return make_parallel_hybrid(p, engine, motor, measured_pack(shared_vehicle_data().hawker, 27, k), g);
}

/// 1997 Toyota Prius from its measured parts: 1368 kg, Cd 0.30, A 1.746 m², Crr 0.009, wheel 0.287 m,
/// 40 NiMH modules, 700 W accessories.
inline vehicle_knobs prius_measured_knobs() {
  vehicle_knobs k{body(1368, 0.30, 1.746, 0.009, 0.287), 700.0};
  k.initial_soc = 0.6;
  return k;
}

inline split_default make_split_default(const vehicle_knobs& k) {
  const vehicle_data& v = shared_vehicle_data();
  const engine_map_data d = scale_displacement(v.prius, v.prius.displacement_L * k.engine_scale);
  const map_engine<linear_interp> engine(d, {*d.idle_speed_rad_s});
  power_split_common common;
  common.planetary = {30, 78, 1.0};
  common.final_drive_ratio = 3.93 * k.final_drive_scale;
  common.final_drive_efficiency = 1.0;
  common.initial_soc = k.initial_soc;
  common.engine_max_speed_rad_s = 4000.0 * units::rpm;
  common.mg1_max_speed_rad_s = 5500.0 * units::rpm;
  best_line_split control;
  control.line = best_efficiency_line(engine);
  return make_power_split_hybrid(power_split_hybrid_params<>{"prius_measured", k.body, k.accessory_W, common, control, {}},
                                 engine, map_motor(v.prius_mg1), map_motor(scale_torque(v.prius_mg2, k.motor_scale)),
                                 detail_vehicles::measured_pack(v.nimh, 40, k));
}

// ---------------------------------------------------------------------------

/// True if every number of the two results has the same bits (NaN included).
inline bool bit_identical(const run_result& a, const run_result& b) {
  bool same = a.vehicle == b.vehicle && a.cycle == b.cycle && a.variant == b.variant;
  auto eq = [&](double x, double y) {
    same = same && std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  for (auto [x, y] : {std::pair{a.duration_s, b.duration_s}, {a.distance_m, b.distance_m}, {a.fuel_J, b.fuel_J},
                      {a.fuel_L, b.fuel_L}, {a.fuel_converter_J, b.fuel_converter_J},
                      {a.machine_electrical_J, b.machine_electrical_J}, {a.initial_soc, b.initial_soc},
                      {a.final_soc, b.final_soc}})
    eq(x, y);
  auto ledger_eq = [&](const auto& sa, const auto& sb) {
    std::vector<double> va, vb;
    detail::for_each_member(sa, [&](const char*, double v) { va.push_back(v); });
    detail::for_each_member(sb, [&](const char*, double v) { vb.push_back(v); });
    for (std::size_t i = 0; i < va.size(); ++i) eq(va[i], vb[i]);
  };
  ledger_eq(a.ledger.sources, b.ledger.sources);
  ledger_eq(a.ledger.sinks, b.ledger.sinks);
  ledger_eq(a.ledger.stored, b.ledger.stored);
  std::vector<limit_counter> ca, cb;
  detail::for_each_member(a.counters, [&](const char*, const limit_counter& c) { ca.push_back(c); });
  detail::for_each_member(b.counters, [&](const char*, const limit_counter& c) { cb.push_back(c); });
  for (std::size_t i = 0; i < ca.size(); ++i) {
    same = same && ca[i].steps == cb[i].steps;
    eq(ca[i].seconds, cb[i].seconds);
    eq(ca[i].worst, cb[i].worst);
    eq(ca[i].energy_J, cb[i].energy_J);
  }
  return same;
}

}  // namespace hevsim_test
