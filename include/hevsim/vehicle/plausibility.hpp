#pragma once
/// @file
/// Plausibility of inputs (issue 17): values that the loaders accept (valid
/// numbers in their domain) but that no vehicle, or no ordinary one, has for
/// their units. `check_cycle` and `check_vehicle_spec` return a warning per
/// implausible value naming the likely mistake (km/h in an m/s column, W in a
/// kW field, ...) and throw `data_error` where no road vehicle could have the
/// value. The loaders do not call them (a valid file loads as before); the
/// command line does, after loading, and prints each warning on stderr; the
/// Python module issues each as a `hevsim.InputWarning`. Both put them in
/// `run_result::warnings`.
///
/// Every bound below is a named constant with its physical reason or source;
/// docs/design.md §8 lists them. None of the files in data/vehicles/ and
/// data/cycles/, and none of the 607 cars of the EPA 2022 test list, triggers
/// any (tests/io/plausibility_test.cpp checks).
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::io {

/// One implausible value: where it is and what is wrong with it.
struct input_warning {
  std::string where;    ///< file (or cycle name) and field or column
  std::string message;  ///< the value, the bound and the likely mistake
};

/// The warning as results and records carry it: "WHERE: MESSAGE".
[[nodiscard]] inline std::string to_string(const input_warning& w) { return w.where + ": " + w.message; }
/// Each warning as to_string writes it, in order (what `run_result::warnings` holds).
[[nodiscard]] inline std::vector<std::string> to_strings(const std::vector<input_warning>& ws) {
  std::vector<std::string> out;
  out.reserve(ws.size());
  for (const auto& w : ws) out.push_back(to_string(w));
  return out;
}

/// The bounds. `warn_*`: beyond it a value is implausible (a warning);
/// `error_*`: beyond it no road vehicle has it (data_error).
namespace plausible {

// --- Drive cycles -----------------------------------------------------------

/// Speed, m/s. 70 m/s = 252 km/h: the fastest regulatory cycle, US06, peaks
/// at 35.9 m/s (80.3 mph) and WLTC class 3 at 36.5 m/s (131.3 km/h); a cycle
/// at twice that is most likely km/h or mph in an m/s column.
inline constexpr double warn_speed_mps = 70.0;
/// 150 m/s = 540 km/h: above the record of any road car (~140 m/s, 2019).
inline constexpr double error_speed_mps = 150.0;
/// |acceleration| between samples, m/s². The hardest regulatory cycles reach
/// about 4 m/s² (LA92 −3.9, US06 +3.8); 6 m/s² is beyond all but sports cars.
inline constexpr double warn_accel_mps2 = 6.0;
/// Tyre-road friction (μ ≈ 1, so ≈ 1 g = 9.8 m/s²) bounds what a car can do
/// on its tyres; 15 m/s² (1.5 g) is past it for anything but a drag racer.
inline constexpr double error_accel_mps2 = 15.0;
/// |grade|, rise/run. The steepest public streets are about 0.35 (35 %);
/// beyond that a grade in per cent is likely.
inline constexpr double warn_grade = 0.35;
/// |grade| of 1 is 45°: no road.
inline constexpr double error_grade = 1.0;

// --- Vehicle files -------------------------------------------------------------

/// Test mass, kg: mopeds (~80 kg with rider; data/vehicles' 100 cc motorcycle
/// is 172 kg) to a loaded class-8 truck (36 300 kg, US federal gross limit).
inline constexpr double warn_mass_min_kg = 50.0;
inline constexpr double warn_mass_max_kg = 40000.0;
/// 500 t: above the heaviest road trains (~200 t); grams in a kg field.
inline constexpr double error_mass_max_kg = 500000.0;
/// Wheel (rolling) radius, m: 10-inch scooter wheels (~0.13 m) to truck
/// tyres (~0.55 m); data/vehicles spans 0.28 to 0.51.
inline constexpr double warn_wheel_radius_min_m = 0.1;
inline constexpr double warn_wheel_radius_max_m = 1.0;
/// 2 m: a mining truck's tyre (4 m across) is not a road vehicle's; mm or
/// inches in an m field.
inline constexpr double error_wheel_radius_max_m = 2.0;
/// Rated power of an engine, motor or pack, kW. The most powerful road cars
/// are about 1.5 MW (Rimac Nevera 1.4 MW); data/vehicles tops at 333 kW.
inline constexpr double warn_power_kW = 1500.0;
/// 200 MW: more than the largest ship engines (~80 MW). Not lower: a car's
/// 100 kW written in W (100 000) is a mistake to name, not a file to refuse.
inline constexpr double error_power_kW = 200000.0;
/// Below 1 kW (a bicycle's pedelec motor is 0.25 kW): MW in a kW field?
/// data/vehicles' smallest is 5.9 kW.
inline constexpr double warn_power_min_kW = 1.0;
/// Accessory load, kW: a car's is 0.3 to 1.5 kW, a truck's with air
/// conditioning up to ~10 kW (data/vehicles' largest).
inline constexpr double warn_accessory_kW = 50.0;
/// Engine displacement, L: cars 0.6 to 8 L, class-8 trucks 11 to 16 L.
inline constexpr double warn_displacement_L = 30.0;
/// 200 L: more than a mining truck's (~100 L); cc in an L field.
inline constexpr double error_displacement_L = 200.0;
/// Idle speed, rpm: diesels idle at ~500 to 700, small engines up to ~1500.
inline constexpr double warn_idle_min_rpm = 300.0;
inline constexpr double warn_idle_max_rpm = 2500.0;
/// Motor top speed, rpm: traction motors run to 6 000 to 20 000 rpm (the
/// fastest ~30 000); below 1 000 rad/s is likely.
inline constexpr double warn_motor_speed_min_rpm = 1000.0;
inline constexpr double warn_motor_speed_max_rpm = 40000.0;
/// Battery energy, kWh: hybrids ~1, cars to ~200, trucks to ~1000 (Tesla
/// Semi ~900); data/vehicles spans 0.75 to 98.
inline constexpr double warn_battery_kWh = 1000.0;
/// 10 MWh: Wh in a kWh field (a 75 kWh pack as 75000).
inline constexpr double error_battery_kWh = 10000.0;
/// Pack voltage, V: 12 to 48 V mild hybrids to 800 to 1000 V architectures.
inline constexpr double warn_voltage_V = 1500.0;
/// Drag coefficient: cars 0.2 to 0.4, trucks to ~0.8; a flat plate ~1.2.
inline constexpr double warn_drag_coefficient = 1.3;
/// Cd 3: no body has it; "counts" (Cd × 100) or per cent.
inline constexpr double error_drag_coefficient = 3.0;
/// Frontal area, m²: cars ~2 to 3, class-8 trucks ~10 (2.6 m × 4.1 m).
inline constexpr double warn_frontal_area_m2 = 15.0;
/// 100 m²: ft² (a car's 2.2 m² is 24 ft²) warns; cm² or in² errs.
inline constexpr double error_frontal_area_m2 = 100.0;
/// Rolling coefficient: tyres on asphalt 0.006 to 0.015, gravel ~0.02.
inline constexpr double warn_rolling_coefficient = 0.05;
/// 1: the rolling force would be the weight; kg/t (9 for 0.009) or per cent.
inline constexpr double error_rolling_coefficient = 1.0;
/// EPA target coefficients (lbf, lbf/mph, lbf/mph²). Cars: A 20 to 40,
/// B -0.5 to 0.5, C 0.015 to 0.03; class-8 trucks: A ~500, C ~0.1 to 0.15.
inline constexpr double warn_a_lbf = 1000.0;
/// 20 000 lbf (89 kN): Crr 0.01 of a 900 t vehicle.
inline constexpr double error_a_lbf = 20000.0;
inline constexpr double warn_abs_b_lbf_per_mph = 20.0;
/// C = ρ/2·Cd·A in lbf/mph² (0.027 per m² of Cd·A): 0.3 is Cd·A ≈ 11 m²,
/// past a class-8 truck's (data/vehicles' regional delivery truck, Cd·A
/// 8 m², is 0.22 as C); metric C in N/(m/s)² (a car's ~0.45) warns.
inline constexpr double warn_c_lbf_per_mph2 = 0.3;
/// 5 lbf/mph²: Cd·A ≈ 185 m², no road vehicle.
inline constexpr double error_c_lbf_per_mph2 = 5.0;

/// Specific power (rated power / displacement), kW/L. The 607 cars of the
/// EPA 2022 test list (data/vehicles/epa_test_car_list_2022.csv) span 40
/// (Atkinson hybrids) to 168 (Ferrari 296 GTB); a 1990s truck diesel is
/// ~25, the most boosted road engines ~240 (Koenigsegg Jesko, 1 195 kW from
/// 5.0 L) and Formula 1's 1.6 L V6 ~350. A slipped decimal in the
/// displacement (0.2 for 2.0 L) multiplies it by 10.
inline constexpr double warn_specific_power_min_kW_per_L = 10.0;
inline constexpr double warn_specific_power_max_kW_per_L = 400.0;
/// Gear ratios (input/output). Car first gears are 2.8 to 5.5 (four- to
/// ten-speed boxes), heavy-truck first gears to ~15 (18-speed boxes);
/// overdrive top gears go down to 0.48 (ZF 9HP).
inline constexpr double warn_gear_ratio_max = 20.0;
inline constexpr double warn_gear_ratio_min = 0.3;
/// Final drive ratio: 1.56 to 6.39 over the EPA 2022 test list; battery
/// EVs' single reductions 7 to 12 (Bolt 7.05, Leaf 8.19, Model 3 9.0);
/// trucks' axles 3 to 7.
inline constexpr double warn_final_drive_max = 20.0;
inline constexpr double warn_final_drive_min = 1.0;
/// Engine speed in top gear at 100 km/h, rpm: 1 075 (Lexus LC 500h) to
/// 2 846 (Kia Niro PHEV) over the EPA 2022 test list (its N/V ratios).
/// Below 700 rpm top gear is below idle at highway speed; small motorcycles
/// turn about 9 000 at their top speed.
inline constexpr double warn_top_gear_rpm_at_100kmh_min = 700.0;
inline constexpr double warn_top_gear_rpm_at_100kmh_max = 10000.0;
/// A pack's power over its energy (C-rate, 1/h): battery EVs' packs 2.7 to
/// 5.5, hybrids' 18 to 47 in data/vehicles; power cells for hybrids are
/// rated to about 50 C (the fastest ~100 C). Below 0.25 C a car's pack
/// could not drive it (a 60 kWh pack of 15 kW).
inline constexpr double warn_pack_c_rate_max = 150.0;
inline constexpr double warn_pack_c_rate_min = 0.25;
/// Road-load A over the test weight (A_lbf / weight in lbf: the rolling
/// resistance coefficient the coast-down's constant term amounts to): 0.004
/// (Jeep Cherokee FWD) to 0.019 (Bugatti Chiron Pur Sport) over the EPA 2022
/// test list; tyres on asphalt reach 0.015, gravel 0.02. An A in newtons is
/// 4.45 times the lbf figure (a car's 0.008 becomes 0.036).
inline constexpr double warn_a_over_weight = 0.03;

}  // namespace plausible

namespace plausibility_detail {

/// A value as the shortest text that reads back as it.
[[nodiscard]] inline std::string num(double v) {
  char buf[64];
  const double m = std::abs(v);
  // Plain digits ("100000", not "1e+05") over the range inputs have.
  const auto r = m == 0.0 || (m >= 1e-5 && m < 1e15) ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                                                      : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
/// A derived value, to 3 significant digits (plain digits: "25000", not "2.5e+04").
[[nodiscard]] inline std::string approx(double v) {
  char buf[64];
  const double m = std::abs(v);
  if (std::isfinite(v) && m >= 999.5 && m < 1e15) {  // 999.5 rounds to 1000, not 1e+03
    const double unit = std::pow(10.0, std::floor(std::log10(m)) - 2.0);
    std::snprintf(buf, sizeof buf, "%.0f", std::round(v / unit) * unit);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  }
  return buf;
}
/// " unit", or nothing for a dimensionless value.
[[nodiscard]] inline std::string with_unit(const char* unit) { return *unit ? std::string(" ") + unit : std::string(); }

/// Collects warnings for one input and throws on errors.
class checker {
 public:
  explicit checker(std::string source) : source_(std::move(source)) {}

  /// `value` above `warn` warns, above `error` (if > 0) throws; `what` is
  /// the field or column, `mistake` the likely cause. A value computed from
  /// fields (`derived`) is written to 3 digits, a field's value exactly.
  void above(const std::string& what, double value, const char* unit, double warn, double error,
             const std::string& mistake, bool derived = false) {
    const std::string u = with_unit(unit), v = derived ? approx(value) : num(value);
    if (error > 0.0 && value > error)
      throw data_error(source_ + ": " + what + " is " + v + u + ", above " + num(error) + u +
                       ", which no road vehicle has: " + mistake);
    if (value > warn) add(what, v + u + " is above " + num(warn) + u + " (implausible): " + mistake);
  }
  void below(const std::string& what, double value, const char* unit, double warn, const std::string& mistake,
             bool derived = false) {
    const std::string u = with_unit(unit), v = derived ? approx(value) : num(value);
    if (value < warn) add(what, v + u + " is below " + num(warn) + u + " (implausible): " + mistake);
  }
  void add(const std::string& what, std::string message) {
    out_.push_back({source_ + ": " + what, std::move(message)});
  }
  [[nodiscard]] std::vector<input_warning> take() { return std::move(out_); }

 private:
  std::string source_;
  std::vector<input_warning> out_;
};

}  // namespace plausibility_detail

/// Checks a drive cycle's speeds, accelerations (between samples) and grades
/// against the `plausible` bounds; `name` (the file, or the cycle's name)
/// starts each warning's `where`. One warning per column, at its worst sample.
/// @throws data_error naming the cycle, column, sample, value, bound and
/// likely mistake where a value is beyond what any road vehicle does.
[[nodiscard]] inline std::vector<input_warning> check_cycle(const drive_cycle& c, const std::string& name) {
  using hevsim::detail::concat;
  namespace p = plausible;
  using plausibility_detail::approx;
  plausibility_detail::checker ck(name);
  const auto worst = [](const std::vector<double>& v) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (std::abs(v[i]) > std::abs(v[k])) k = i;
    return k;
  };
  if (!c.speed_mps.empty()) {
    const std::size_t k = worst(c.speed_mps);
    const double v = c.speed_mps[k];
    ck.above(concat("column speed_mps (sample ", k, ", t = ", plausibility_detail::num(static_cast<double>(k) * c.dt_s), " s)"), v, "m/s",
             p::warn_speed_mps, p::error_speed_mps,
             concat("km/h or mph in an m/s column? (", approx(v / 3.6), " m/s if km/h, ", approx(v * 0.44704),
                    " m/s if mph; the fastest regulatory cycle, US06, peaks at 35.9 m/s)"));
  }
  if (c.speed_mps.size() >= 2 && c.dt_s > 0.0) {
    std::vector<double> a(c.speed_mps.size() - 1);
    for (std::size_t k = 0; k + 1 < c.speed_mps.size(); ++k) a[k] = (c.speed_mps[k + 1] - c.speed_mps[k]) / c.dt_s;
    const std::size_t k = worst(a);
    ck.above(concat("|acceleration| between samples ", k, " and ", k + 1, " (t = ",
                    plausibility_detail::num(static_cast<double>(k) * c.dt_s), " s)"),
             std::abs(a[k]), "m/s²", p::warn_accel_mps2, p::error_accel_mps2,
             concat("km/h or mph in an m/s column, or a time step too short (", plausibility_detail::num(c.dt_s),
                    " s)? (tyre-road friction limits a car to about 1 g = 9.8 m/s²)"));
  }
  if (!c.grade.empty()) {
    const std::size_t k = worst(c.grade);
    ck.above(concat("column grade (sample ", k, ")"), std::abs(c.grade[k]), "(rise/run)", p::warn_grade,
             p::error_grade, "a grade in per cent in a rise/run column? (the steepest streets are about 0.35)");
  }
  return ck.take();
}

namespace plausibility_detail {

/// Gear and final-drive ratios, their order, and the engine speed they give
/// in top gear at 100 km/h (where the file gives both).
inline void check_driveline(checker& ck, const vehicle::vehicle_spec& s) {
  using hevsim::detail::concat;
  namespace p = plausible;
  const auto& r = s.gearbox.ratios;
  const bool cvt = s.gearbox.kind == vehicle::gearbox_kind::cvt;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const std::string f = concat("field 'gearbox.ratios[", k, "]'");
    ck.above(f, r[k], "", p::warn_gear_ratio_max, 0.0,
             "an overall ratio (gear × final drive) in a gear field? (car first gears are 2.8 to 5.5, heavy trucks' ~15)");
    ck.below(f, r[k], "", p::warn_gear_ratio_min,
             "output/input instead of input/output? (overdrive top gears go down to about 0.5)");
    // A stepped box's ratios fall from first gear to top (a cvt's two are
    // checked by the loader).
    if (!cvt && k > 0 && !(r[k] < r[k - 1]))
      ck.add(f, concat(num(r[k]), " is not below gear ", k - 1, "'s ", num(r[k - 1]),
                       " (implausible): ratios listed from top gear down, or a repeated gear? (first gear comes "
                       "first, with the largest ratio)"));
  }
  if (s.final_drive.ratio) {
    const double fd = *s.final_drive.ratio;
    ck.above("field 'final_drive.ratio'", fd, "", p::warn_final_drive_max, 0.0,
             "the whole reduction of gear and axle? (axles are 1.5 to 7, EVs' single reductions 7 to 12)");
    ck.below("field 'final_drive.ratio'", fd, "", p::warn_final_drive_min,
             "output/input instead of input/output? (axles are 1.5 to 7)");
    // Not for a power split, whose planetary sets the engine speed.
    const bool geared = s.arch == vehicle::architecture::conventional || s.arch == vehicle::architecture::parallel_hybrid;
    if (geared && s.engine && !r.empty() && s.wheel_radius_m > 0.0) {
      const double top = r.back();
      const double rpm = top * fd * (100.0 * units::kmh / s.wheel_radius_m) / units::rpm;
      const std::string both =
          "fields 'gearbox.ratios', 'final_drive.ratio' and 'wheel_radius_m' (engine speed in top gear at 100 km/h)";
      const std::string why = concat("top gear ", num(top), " × final drive ", num(fd), " on a ",
                                     num(s.wheel_radius_m), " m wheel (cars turn 1 100 to 2 900 rpm at 100 km/h): ");
      ck.above(both, rpm, "rpm", p::warn_top_gear_rpm_at_100kmh_max, 0.0,
               why + "ratios given as overall ratios (gear × final drive)?", true);
      ck.below(both, rpm, "rpm", p::warn_top_gear_rpm_at_100kmh_min,
               why + "a ratio inverted (output/input)?", true);
    }
  }
}

}  // namespace plausibility_detail

/// Checks a vehicle spec's values against the `plausible` bounds; `file`
/// starts each warning's `where` (then "field 'NAME'").
/// @throws data_error naming the file, field, value, bound and likely mistake
/// where a value is beyond what any road vehicle has.
[[nodiscard]] inline std::vector<input_warning> check_vehicle_spec(const vehicle::vehicle_spec& s,
                                                                    const std::string& file) {
  namespace p = plausible;
  plausibility_detail::checker ck(file);
  const auto field = [](const char* f) { return std::string("field '") + f + "'"; };
  const std::string w_in_kw = "W in a kW field? (the most powerful road cars are about 1 500 kW)";
  const std::string mw_in_kw = "MW in a kW field?";

  ck.above(field("test_mass_kg"), s.test_mass_kg, "kg", p::warn_mass_max_kg, p::error_mass_max_kg,
           "g or lb in a kg field? (a loaded class-8 truck is about 36 000 kg)");
  ck.below(field("test_mass_kg"), s.test_mass_kg, "kg", p::warn_mass_min_kg,
           "tonnes in a kg field? (a moped with its rider is about 80 kg)");
  ck.above(field("wheel_radius_m"), s.wheel_radius_m, "m", p::warn_wheel_radius_max_m, p::error_wheel_radius_max_m,
           "mm, cm or inches in an m field, or a diameter? (car tyres are about 0.3 m)");
  ck.below(field("wheel_radius_m"), s.wheel_radius_m, "m", p::warn_wheel_radius_min_m,
           "a rim diameter in inches as m? (car tyres are about 0.3 m)");
  if (s.accessory_kW)
    ck.above(field("accessory_kW"), *s.accessory_kW, "kW", p::warn_accessory_kW, 0.0,
             "W in a kW field? (a car's accessories draw 0.3 to 1.5 kW)");

  if (const auto& r = s.road_load.cd_crr) {
    ck.above(field("road_load.drag_coefficient"), r->drag_coefficient, "", p::warn_drag_coefficient,
             p::error_drag_coefficient, "drag counts (Cd × 100) or per cent? (cars are 0.2 to 0.4, a flat plate ~1.2)");
    ck.above(field("road_load.frontal_area_m2"), r->frontal_area_m2, "m²", p::warn_frontal_area_m2,
             p::error_frontal_area_m2, "ft², in² or cm² in an m² field? (cars are 2 to 3 m², class-8 trucks ~10 m²)");
    ck.above(field("road_load.rolling_coefficient"), r->rolling_coefficient, "", p::warn_rolling_coefficient,
             p::error_rolling_coefficient, "per cent or kg/t in a fraction field? (tyres on asphalt are 0.006 to 0.015)");
  }
  if (const auto& r = s.road_load.abc) {
    ck.above(field("road_load.A_lbf"), r->a_lbf, "lbf", p::warn_a_lbf, p::error_a_lbf,
             "N in an lbf field, or a heavy truck's value? (cars are 20 to 40 lbf, class-8 trucks ~500 lbf)");
    ck.above(field("road_load.B_lbf_per_mph"), std::abs(r->b_lbf_per_mph), "lbf/mph (absolute)",
             p::warn_abs_b_lbf_per_mph, 0.0, "metric units (N/(km/h) or N/(m/s))? (cars are -0.5 to 0.5 lbf/mph)");
    ck.above(field("road_load.C_lbf_per_mph2"), r->c_lbf_per_mph2, "lbf/mph²", p::warn_c_lbf_per_mph2,
             p::error_c_lbf_per_mph2,
             "N/(m/s)² or N/(km/h)² in an lbf/mph² field? (cars are 0.015 to 0.03, class-8 trucks 0.1 to 0.22)");
    // The constant term is rolling resistance: a fraction of the weight.
    const double a_over_weight = r->a_lbf / (s.test_mass_kg / units::lb);
    ck.above("fields 'road_load.A_lbf' and 'test_mass_kg' (A over the weight in lbf)", a_over_weight, "",
             p::warn_a_over_weight, 0.0,
             "A in N in an lbf field, or the mass in tonnes? (A is 0.004 to 0.02 of the weight over the EPA 2022 list)",
             true);
  }
  if (const auto& e = s.engine) {
    ck.above(field("engine.rated_power_kW"), e->rated_power_kW, "kW", p::warn_power_kW, p::error_power_kW, w_in_kw);
    ck.below(field("engine.rated_power_kW"), e->rated_power_kW, "kW", p::warn_power_min_kW, mw_in_kw);
    if (e->displacement_L) {
      ck.above(field("engine.displacement_L"), *e->displacement_L, "L", p::warn_displacement_L,
               p::error_displacement_L, "cc in an L field? (car engines are 0.6 to 8 L, truck engines to 16 L)");
      const double kw_per_l = e->rated_power_kW / *e->displacement_L;
      const std::string both = "fields 'engine.rated_power_kW' and 'engine.displacement_L'";
      ck.above(both, kw_per_l, "kW/L", p::warn_specific_power_max_kW_per_L, 0.0,
               "a slipped decimal in the displacement (0.2 for 2.0 L), or power in W? (road engines make 25 to "
               "240 kW/L)",
               true);
      ck.below(both, kw_per_l, "kW/L", p::warn_specific_power_min_kW_per_L,
               "a displacement in dL or cubic inches, or power in MW? (road engines make 25 to 240 kW/L)", true);
    }
    if (e->idle_rpm) {
      ck.above(field("engine.idle_rpm"), *e->idle_rpm, "rpm", p::warn_idle_max_rpm, 0.0,
               "not an idle speed? (engines idle at 500 to 1 000 rpm)");
      ck.below(field("engine.idle_rpm"), *e->idle_rpm, "rpm", p::warn_idle_min_rpm,
               "rad/s or rev/s in an rpm field? (engines idle at 500 to 1 000 rpm)");
    }
  }
  plausibility_detail::check_driveline(ck, s);
  if (const auto& m = s.motor) {
    ck.above(field("motor.rated_power_kW"), m->rated_power_kW, "kW", p::warn_power_kW, p::error_power_kW, w_in_kw);
    ck.below(field("motor.rated_power_kW"), m->rated_power_kW, "kW", p::warn_power_min_kW, mw_in_kw);
    if (m->max_speed_rpm) {
      ck.above(field("motor.max_speed_rpm"), *m->max_speed_rpm, "rpm", p::warn_motor_speed_max_rpm, 0.0,
               "not a top speed in rpm? (traction motors run to 6 000 to 20 000 rpm)");
      ck.below(field("motor.max_speed_rpm"), *m->max_speed_rpm, "rpm", p::warn_motor_speed_min_rpm,
               "rad/s or rev/s in an rpm field? (traction motors run to 6 000 to 20 000 rpm)");
    }
  }
  if (const auto& b = s.battery) {
    ck.above(field("battery.energy_kWh"), b->energy_kWh, "kWh", p::warn_battery_kWh, p::error_battery_kWh,
             "Wh in a kWh field? (car packs are 1 to 200 kWh)");
    if (b->max_power_kW) {
      ck.above(field("battery.max_power_kW"), *b->max_power_kW, "kW", p::warn_power_kW, p::error_power_kW, w_in_kw);
      ck.below(field("battery.max_power_kW"), *b->max_power_kW, "kW", p::warn_power_min_kW, mw_in_kw);
      const double c_rate = *b->max_power_kW / b->energy_kWh;
      const std::string both = "fields 'battery.max_power_kW' and 'battery.energy_kWh'";
      ck.above(both, c_rate, "C", p::warn_pack_c_rate_max, 0.0,
               "power in W, or energy in MWh? (power over energy: EV packs 2 to 6 C, hybrid packs 15 to 50 C)", true);
      ck.below(both, c_rate, "C", p::warn_pack_c_rate_min,
               "one module's power for the pack's? (power over energy: EV packs 2 to 6 C)", true);
    }
    if (b->nominal_voltage_V)
      ck.above(field("battery.nominal_voltage_V"), *b->nominal_voltage_V, "V", p::warn_voltage_V, 0.0,
               "mV in a V field? (packs are 12 to 1 000 V)");
  }
  return ck.take();
}

}  // namespace hevsim::io
