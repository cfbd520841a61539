#pragma once
// Today's hybrid layouts, each one `using` declaration of parts with no
// drive code of its own: a machine's position is where it is placed in the
// shaft chain (parts/shaft_machine.hpp), and the energy manager commands
// each source by its name (parts/sources.hpp).
//
// - P0 48 V mild hybrid: a belt starter-generator on the crank, a 48 V pack,
//   a DC/DC converter feeding the 12 V accessories (written here, with its
//   own ledger line: a new part needs no library file), stop-start;
// - P1: the machine on the crank, the launch clutch between it and the gearbox;
// - P2: the machine on the gearbox input, the engine behind the disconnect
//   clutch K0 (what parts/p2_drive.hpp once wrote by hand);
// - P3: the machine on the gearbox output, the engine behind K0 at its input;
// - P2 + P4 plug-in: the P2 layout on the front axle, a second machine on
//   the rear axle (through the road);
// - a power split with a rear machine (the e-Four layout);
// - a series hybrid with a battery and an ultracapacitor on one bus;
// - the two-motor series-parallel hybrid: MG2 balancing on the wheels'
//   reduction, a lock-up gear and clutch, the engine with MG1 on its shaft
//   (what parts/two_motor_drive.hpp once wrote by hand).
//
// Illustrative mid-size cars from the maps in data/ (no particular car),
// the same body, engines, gear sets and packs as composed_hybrids.hpp's P2
// and as the measured 1997 Prius; the machines' gears put their top speed
// at 180 km/h. Included by the report and by the tests, so it takes the
// data directory as an argument.
#include <hevsim/hevsim.hpp>
#include <hevsim/parts/clutch.hpp>
#include <hevsim/parts/engine_source.hpp>
#include <hevsim/parts/shaft_machine.hpp>
#include <hevsim/parts/ultracapacitor.hpp>

#include <limits>
#include <optional>
#include <string>

namespace vehicles {

using namespace hevsim;

/// A DC/DC converter feeding the 12 V accessories from the bus it hangs on:
/// the accessories' power drawn at `efficiency`, its loss on its own line.
struct dc_dc_12v {
  static constexpr const char* name = "dcdc";
  double accessories_W = 500.0;  ///< 12 V loads while the key is on, W; >= 0
  double efficiency = 0.92;      ///< (0, 1]

  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_sink, loss)  ///< conversion loss, W
    );
  };
  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, input_W)  ///< drawn from the bus it hangs on
    );
  };

  void validate() const {
    if (!(accessories_W >= 0.0) || !std::isfinite(accessories_W))
      throw data_error(detail::concat("dc_dc_12v: accessories_W must be >= 0, is ", accessories_W));
    if (!(efficiency > 0.0 && efficiency <= 1.0))
      throw data_error(detail::concat("dc_dc_12v: efficiency must be in (0, 1], is ", efficiency));
  }

  /// A bus load: what it draws, W.
  [[nodiscard]] double bus_W(const parts::step_context& ctx, parts::no_state&,
                             parts::part_io<dc_dc_12v> io) const noexcept {
    const double out = ctx.key ? accessories_W : 0.0;
    const double in = out / efficiency;
    HEVSIM_LOSS(in - out, in);
    io.book.flows.sinks.accessories += out;
    io.own.loss.W += in - out;
    io.signals.input_W = in;
    return in;
  }
};

/// P0: wheels → 6-speed automatic → launch clutch → the crank, with the belt starter-generator; a 48 V bus.
using p0_mild_hybrid = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>, parts::launch_clutch,
                 parts::shaft_machine<"p0">>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, dc_dc_12v>,
    parts::mild_hybrid_control>;

/// P1: wheels → 6-speed automatic → launch clutch → the machine on the crank → the engine.
using p1_hybrid = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>, parts::launch_clutch,
                 parts::shaft_machine<"p1">>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::mild_hybrid_control>;

/// P2: wheels → 6-speed automatic → the machine on its input shaft → K0 → the engine; the machine on the bus.
using p2_hybrid = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>, parts::shaft_machine<"p2">,
                 parts::disconnect_clutch>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::p2_control>;

/// P3: wheels → final drive → the machine on the gearbox output → 6-speed automatic → K0 → the engine.
using p3_hybrid = parts::composed<
    parts::wheels,
    parts::chain<parts::final_drive, parts::shaft_machine<"p3">,
                 parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>, parts::disconnect_clutch>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::p2_control>;

/// P2 + P4: the rear machine at the wheels (its own reduction), the front's P2 chain behind it.
using p2_p4_plug_in = parts::composed<
    parts::wheels,
    parts::chain<parts::shaft_machine<"p4">, parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>,
                 parts::shaft_machine<"p2">, parts::disconnect_clutch>,
    parts::engine_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::rear_axle_control<"p4", parts::p2_control>>;

/// Power split + P4: the rear machine at the wheels, the front's final drive and planetary behind it.
using split_p4_hybrid =
    parts::composed<parts::wheels, parts::chain<parts::shaft_machine<"p4">, parts::final_drive>,
                    parts::planetary_drive<map_engine<linear_interp>, map_motor, map_motor>,
                    parts::dc_bus<rint_battery, parts::bus_accessories>,
                    parts::rear_axle_control<"p4", parts::best_line_control<best_line_split>>>;

/// What may be varied around each example (the property tests' knobs);
/// the defaults are the examples themselves.
struct architecture_options {
  std::optional<vehicle_body> body{};  ///< the example's own when unset
  double accessory_W = 500.0;         ///< on the bus, W
  double engine_scale = 1.0;          ///< displacement × this, at constant BMEP
  double motor_scale = 1.0;           ///< every machine's torque × this
  double final_drive_scale = 1.0;     ///< final-drive ratio × this
  double pack_scale = 1.0;            ///< modules in series × this
  int pack_strings = 1;               ///< parallel strings × this
  double soc_min = 0.0, soc_max = 1.0;  ///< the pack's SoC window
  double initial_soc = 0.6;
};

/// Series with an ultracapacitor: wheels → reduction → the traction machine; on the bus the
/// accessories, the genset and the ultracapacitor beside the battery.
using series_ucap_hybrid = parts::composed<
    parts::wheels, parts::chain<parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>>,
    parts::electric_machine<map_motor>,
    parts::dc_bus<rint_battery, parts::bus_accessories, parts::genset<map_engine<linear_interp>>,
                  parts::ultracapacitor>,
    parts::thermostat_control>;

/// Two-motor: wheels → reduction → MG2 → lock-up gear → lock-up clutch → the engine with MG1.
using two_motor_hybrid = parts::composed<
    parts::wheels,
    parts::chain<parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>, parts::shaft_machine<"mg2">,
                 parts::fixed_ratio, parts::disconnect_clutch>,
    parts::engine_generator_source<map_engine<linear_interp>>, parts::dc_bus<rint_battery, parts::bus_accessories>,
    parts::two_motor_control<best_efficiency_line>>;

namespace detail_architectures {

inline std::string path(const std::string& data_dir, const std::string& rel) { return data_dir + "/" + rel; }

inline vehicle_body midsize(const architecture_options& o) {
  if (o.body) return *o.body;
  vehicle_body b;
  b.mass_kg = 1650.0;
  b.drag_coefficient = 0.28;
  b.frontal_area_m2 = 2.3;
  b.rolling_coefficient = 0.008;
  b.wheel_radius_m = 0.32;
  return b;
}

/// The 2.0 L engine of composed_hybrids.hpp's P2 (the Saturn map at constant BMEP).
inline map_engine<linear_interp> saturn_2l(const std::string& d, const architecture_options& o) {
  return {scale_displacement(io::load_engine_map(path(d, "maps/advisor_fc_si95_saturn_1p9_dohc.json")), 2.0 * o.engine_scale),
          {800.0 * units::rpm}};
}

inline map_motor machine(const std::string& d, const char* file, double torque_scale, const architecture_options& o) {
  return map_motor(scale_torque(io::load_motor_map(path(d, std::string("maps/") + file)), torque_scale * o.motor_scale));
}

/// `series` modules of `file` per string, scaled by the options.
inline rint_battery pack(const std::string& d, const char* file, int series, int strings, const architecture_options& o) {
  rint_battery::params p{static_cast<int>(series * o.pack_scale + 0.5), strings * o.pack_strings, 25.0};
  p.soc_min = o.soc_min;
  p.soc_max = o.soc_max;
  return rint_battery(io::load_battery_module(path(d, std::string("batteries/") + file)), p);
}

/// The generic 6-speed automatic; `final_drive` 1 when the final drive is a part of its own.
inline stepped_gearbox<6> six_speed(double final_drive_ratio, double final_drive_efficiency) {
  stepped_gearbox<6> gb;
  gb.ratio = {4.15, 2.37, 1.56, 1.16, 0.86, 0.69};
  gb.efficiency_slope.fill(0.0);
  gb.efficiency_intercept.fill(0.97);
  gb.final_drive_ratio = final_drive_ratio;
  gb.final_drive_efficiency = final_drive_efficiency;
  return gb;
}

/// The final drive putting 1830 rpm in sixth at 100 km/h (composed_hybrids.hpp's P2).
inline double p2_final_drive(const vehicle_body& body) {
  return 1830.0 * units::rpm / (100.0 * units::kmh / body.wheel_radius_m * 0.69);
}

/// A machine gear putting `m`'s top speed at 180 km/h for a shaft turning
/// `shaft_per_wheel` times the wheels.
inline double machine_ratio(const map_motor& m, const vehicle_body& body, double shaft_per_wheel) {
  return m.max_speed() / (180.0 * units::kmh / body.wheel_radius_m * shaft_per_wheel);
}


}  // namespace detail_architectures

/// P0: the P2's engine and gears; the UQM SR218N map at a quarter of its
/// torque as the belt starter-generator (its top speed at the engine's);
/// 4 × 2 Saft Li-ion modules (about 43 V, 14 Ah); the 12 V accessories behind
/// a 92 % DC/DC converter.
inline p0_mild_hybrid make_p0_mild_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor bsg = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 0.25, o);
  const stepped_gearbox<6> gb = six_speed(p2_final_drive(body) * o.final_drive_scale, 0.98);
  gb.validate(units::to_rpm(engine.max_speed()));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(engine.max_speed());
  const parts::shaft_machine<"p0"> p0{bsg, bsg.max_speed() / engine.max_speed(), 0.95};
  return {{"p0_mild_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::launch_clutch{1000.0 * units::rpm}, p0),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(pack(data_dir, "advisor_ess_li7_saft_6ah_liion.json", 4, 2, o), dc_dc_12v{o.accessory_W, 0.92}),
          parts::mild_hybrid_control{}};
}

/// P1: the P2's engine, gears and pack; the UQM SR218N map at 0.4 of its torque on the crank.
inline p1_hybrid make_p1_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor motor = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 0.4, o);
  const stepped_gearbox<6> gb = six_speed(p2_final_drive(body) * o.final_drive_scale, 0.98);
  gb.validate(units::to_rpm(std::min(engine.max_speed(), motor.max_speed())));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(std::min(engine.max_speed(), motor.max_speed()));
  return {{"p1_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::launch_clutch{1000.0 * units::rpm}, parts::shaft_machine<"p1">{motor}),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W}),
          parts::mild_hybrid_control{}};
}

/// P2: the Saturn 1.9 L map at 2.0 L, the UQM SR218N with its torque × 1.2,
/// 40 Prius NiMH modules (288 V, 1.7 kWh).
inline p2_hybrid make_p2_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor motor = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 1.2, o);
  const stepped_gearbox<6> gb = six_speed(p2_final_drive(body) * o.final_drive_scale, 0.98);
  gb.validate(units::to_rpm(engine.max_speed()));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(engine.max_speed());
  return {{"p2_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::shaft_machine<"p2">{motor}, parts::disconnect_clutch{}),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W}),
          parts::p2_control{}};
}

inline p3_hybrid make_p3_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor motor = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 1.2, o);
  const double fd = p2_final_drive(body) * o.final_drive_scale;
  const stepped_gearbox<6> gb = six_speed(1.0, 1.0);
  gb.validate(units::to_rpm(engine.max_speed()));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(engine.max_speed());
  const parts::shaft_machine<"p3"> p3{motor, machine_ratio(motor, body, fd), 0.97};
  return {{"p3_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::final_drive{fd, 0.98}, p3,
                       parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::disconnect_clutch{}),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W}),
          parts::p2_control{}};
}

/// The plug-in's pack: 32 × 3 Saft 6 Ah Li-ion modules (about 345 V, 7 kWh).
inline p2_p4_plug_in make_p2_p4_plug_in(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor front = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 1.2, o);
  const map_motor rear = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 1.0, o);
  const stepped_gearbox<6> gb = six_speed(p2_final_drive(body) * o.final_drive_scale, 0.98);
  gb.validate(units::to_rpm(engine.max_speed()));
  hysteresis_shift shift;
  shift.overspeed_rpm = units::to_rpm(std::min(engine.max_speed(), front.max_speed()));
  const parts::shaft_machine<"p4"> p4{rear, machine_ratio(rear, body, 1.0), 0.97, parts::machine_command::torque(0.0),
                                      0.3};
  parts::rear_axle_control<"p4", parts::p2_control> control;
  control.electric_share = 0.5;
  return {{"p2_p4_plug_in_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(p4, parts::stepped_transmission<stepped_gearbox<6>, hysteresis_shift>{gb, shift},
                       parts::shaft_machine<"p2">{front}, parts::disconnect_clutch{}),
          parts::engine_source<map_engine<linear_interp>>{engine},
          parts::dc_bus(pack(data_dir, "advisor_ess_li7_saft_6ah_liion.json", 32, 3, o),
                        parts::bus_accessories{o.accessory_W}),
          control};
}

/// The measured 1997 Prius's parts (examples/vehicles/toyota_prius_1997.hpp)
/// with a rear machine: the UQM SR218N map at half its torque.
inline split_p4_hybrid make_split_p4_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const engine_map_data prius = io::load_engine_map(path(data_dir, "maps/advisor_fc_prius_jpn_1p5.json"));
  const engine_map_data engine_data = scale_displacement(prius, prius.displacement_L * o.engine_scale);
  const map_engine<linear_interp> engine(engine_data, {*engine_data.idle_speed_rad_s});
  motor_map_data mg1_data = io::load_motor_map(path(data_dir, "maps/advisor_gc_prius_jpn_mg1.json"));
  mg1_data.electrical_input_W.reset();  // lossless in the file: use the efficiency table (as the Prius example)
  const map_motor mg1(scale_torque(mg1_data, o.engine_scale));
  const map_motor mg2 = machine(data_dir, "advisor_mc_prius_jpn_mg2.json", 1.0, o);
  const map_motor rear = machine(data_dir, "advisor_mc_pm32ev_uqm_sr218n.json", 0.5, o);
  vehicle_body body;
  body.mass_kg = 1368.0 + 60.0;  // the Prius and a rear machine with its reduction
  body.drag_coefficient = 0.30;
  body.frontal_area_m2 = 1.746;
  body.rolling_coefficient = 0.009;
  body.wheel_radius_m = 0.287;
  if (o.body) body = *o.body;
  const double fd = 3.93 * o.final_drive_scale;
  parts::rear_axle_control<"p4", parts::best_line_control<best_line_split>> control;
  control.front.rule.line = best_efficiency_line(engine);
  control.electric_share = 0.3;
  const parts::shaft_machine<"p4"> p4{rear, machine_ratio(rear, body, 1.0), 0.97, parts::machine_command::torque(0.0),
                                      0.3};
  return {{"split_p4_hybrid_example", body, o.initial_soc},
          parts::wheels{std::numeric_limits<double>::infinity(), 1e-6 / fd},
          parts::chain(p4, parts::final_drive{fd, 1.0}),
          parts::planetary_drive<map_engine<linear_interp>, map_motor, map_motor>{
              engine, mg1, mg2, simple_planetary{30, 78, 1.0}, 4000.0 * units::rpm, 5500.0 * units::rpm, {}},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W + 200.0}),
          control};
}

/// The series hybrid: the P2's 2.0 L engine as the genset (25 kW at 2500 rpm,
/// 90 % alternator and rectifier), the UQM PowerPhase 100 traction machine,
/// 40 Prius NiMH modules, and 125 cells of 3000 F / 0.29 mΩ in series (24 F,
/// 36 mΩ, 170–337 V) behind a 95 % DC/DC converter, taking what the pack
/// would deliver beyond 15 kW or absorb beyond 10 kW.
inline series_ucap_hybrid make_series_ucap_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const auto engine = saturn_2l(data_dir, o);
  const map_motor motor = machine(data_dir, "advisor_mc_pm100_uqm_powerphase100.json", 1.0, o);
  const double reduction = machine_ratio(motor, body, 1.0) * o.final_drive_scale;
  const stepped_gearbox<1> gb{{1.0}, {0.0}, {0.97}, reduction, 1.0};
  gb.validate(units::to_rpm(motor.max_speed()));
  parts::thermostat_control control;
  control.rule.on_soc = 0.55;
  control.rule.off_soc = 0.7;
  control.power_W = 25000.0 * o.engine_scale;
  control.speed_rad_s = 2500.0 * units::rpm;
  return {{"series_ucap_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>{gb, least_power_gear{1.0}}),
          parts::electric_machine<map_motor>{motor},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W},
                        parts::genset<map_engine<linear_interp>>{engine, fixed_efficiency_generator{0.92, 0.98, 1.0}, {}},
                        parts::ultracapacitor{}),
          control};
}

/// Two-motor: the Prius 1.5 L Atkinson map scaled to 2.0 L, the Prius MG1
/// map with its torque × 2.0/1.5, the UQM PowerPhase 100 map as MG2, the
/// reduction putting MG2's top speed at 180 km/h and the lock-up gear the
/// engine at 2000 rpm at 100 km/h; 40 Prius NiMH modules.
inline two_motor_hybrid make_two_motor_hybrid(const std::string& data_dir, const architecture_options& o = {}) {
  using namespace detail_architectures;
  const vehicle_body body = midsize(o);
  const engine_map_data prius = io::load_engine_map(path(data_dir, "maps/advisor_fc_prius_jpn_1p5.json"));
  const map_engine<linear_interp> engine(scale_displacement(prius, 2.0 * o.engine_scale), {*prius.idle_speed_rad_s});
  motor_map_data mg1_data = io::load_motor_map(path(data_dir, "maps/advisor_gc_prius_jpn_mg1.json"));
  mg1_data.electrical_input_W.reset();  // lossless in the file: use the efficiency table (as the Prius example)
  const map_motor mg1(scale_torque(mg1_data, 2.0 * o.engine_scale / 1.5));
  const map_motor mg2 = machine(data_dir, "advisor_mc_pm100_uqm_powerphase100.json", 1.0, o);
  const double reduction_ratio = mg2.max_speed() * body.wheel_radius_m / (180.0 * units::kmh) * o.final_drive_scale;
  const stepped_gearbox<1> reduction{{1.0}, {0.0}, {0.97}, reduction_ratio, 1.0};
  reduction.validate(units::to_rpm(mg2.max_speed()));
  const double mg2_at_100 = 100.0 * units::kmh / body.wheel_radius_m * reduction_ratio;
  parts::two_motor_control<best_efficiency_line> control;
  control.line = best_efficiency_line(engine);
  return {{"two_motor_hybrid_example", body, o.initial_soc},
          parts::wheels{},
          parts::chain(parts::stepped_transmission<stepped_gearbox<1>, least_power_gear>{reduction, least_power_gear{1.0}},
                       parts::shaft_machine<"mg2">{mg2}, parts::fixed_ratio{2000.0 * units::rpm / mg2_at_100},
                       parts::disconnect_clutch{}),
          parts::engine_generator_source<map_engine<linear_interp>>{engine, mg1, 1.0, engine.max_speed(), {}},
          parts::dc_bus(pack(data_dir, "advisor_ess_nimh6_prius_insight.json", 40, 1, o),
                        parts::bus_accessories{o.accessory_W}),
          control};
}

}  // namespace vehicles
