#pragma once
/// @file
/// The builder's engines and machines: the reference map chosen for the spec
/// (`reference_files`) and scaled to its ratings, and the scaling helpers.
/// - engine (`detail::engine_for`): the reference map for its kind (spark
///   ignition: ALPHA's GM 2.5 L, or its Ford 2.7 L EcoBoost when boosted;
///   Atkinson: ALPHA's Mazda 2.0 L SKYACTIV-G; diesel: VW 1.9 L TDI), torque
///   (and fuel rate) scaled so that the full-load power equals the rated
///   power (constant BMEP, so the displacement follows). With a
///   displacement, torque is scaled to it and the speed axis stretched so
///   that the power still fits (a diesel's BMEP is raised at the reference
///   speeds instead, `scale_bmep`); the reference Atkinson engine has its
///   fuel scaled to a current hybrid engine's (`atkinson_peak_efficiency`);
/// - motor (`detail::motor_for`): the UQM PowerPhase 100 map, speed scaled to
///   `max_speed_rpm` (when given) and torque so that the peak power is the
///   rated power; a reference machine map (no `motor.map`) has its losses
///   scaled to a current machine's peak efficiency
///   (`detail::current_machine`, `machine_peak_efficiency`).
#include <algorithm>
#include <string>
#include <utility>

#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/vehicle/build/assumptions.hpp>
#include <hevsim/vehicle/build/catalogue.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::vehicle {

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

namespace detail {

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

/// Engine data for the spec: reference map scaled to the rated power.
inline engine_map_data engine_for(const vehicle_spec& s, const std::string& data_dir, const reference_files& ref,
                                  assumption_log& log) {
  using join = assumption::join;
  const engine_spec& e = *s.engine;
  const bool boosted =
      e.kind == engine_kind::spark_ignition && e.displacement_L && is_boosted(e.rated_power_kW, *e.displacement_L);
  const char* by_kind = e.kind == engine_kind::diesel     ? ref.diesel
                        : e.kind == engine_kind::atkinson ? ref.atkinson
                        : boosted                         ? ref.turbocharged
                                                          : ref.spark_ignition;
  const std::string rel = e.map ? "maps/" + *e.map : std::string(by_kind);
  if (!e.map)
    log.add({.field = "engine.map",
             .what = "engine: reference map",
             .value = rel,
             .rule = boosted ? concat("for boosted spark_ignition engines, above ", fmt(boosted_kW_per_L), " kW/L")
                             : concat("for ", to_string(e.kind), " engines")});
  engine_map_data src = io::load_engine_map(data_dir + "/" + rel);
  if (src.closed_throttle_torque_Nm.size() == 0) {
    src = willans_closed_throttle(std::move(src));
    log.add({.field = "engine.closed_throttle_torque_Nm",
             .what = "engine: closed-throttle torque from the map's Willans line (zero fuel)",
             .rule = "the map has no motoring data",
             .rule_join = join::comma});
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
    log.add({.field = "engine.scaling",
             .what = "engine: torque scaled",
             .value = assumption::factor{by_d.displacement_L / src.displacement_L},
             .rule = concat("to ", fmt(*e.displacement_L), " L (constant BMEP), then BMEP x", fmt(k),
                            " at the reference speeds to reach ", fmt(e.rated_power_kW),
                            " kW (friction as the displacement's)"),
             .rule_join = join::space});
  } else if (e.displacement_L) {
    const double k_t = *e.displacement_L / src.displacement_L, k_w = p_rated / (p_ref * k_t);
    if (!(k_w >= 0.5 && k_w <= 2.0))
      throw data_error(concat(s.file, ": fields 'engine.rated_power_kW' (", e.rated_power_kW,
                              ") and 'engine.displacement_L' (", *e.displacement_L,
                              ") would need the reference map's speed × ", k_w, " (outside 0.5 to 2)"));
    log.add({.field = "engine.scaling",
             .what = "engine: torque scaled",
             .value = assumption::factor{k_t},
             .rule = concat("to ", fmt(*e.displacement_L), " L (constant BMEP), speed x", fmt(k_w), " to reach ",
                            fmt(e.rated_power_kW), " kW"),
             .rule_join = join::space});
    d = scale_engine(src, k_t, k_w);
  } else {
    const double k_t = p_rated / p_ref;
    log.add({.field = "engine.scaling",
             .what = "engine: torque and fuel rate scaled",
             .value = assumption::factor{k_t},
             .rule = concat("from ", fmt(p_ref / units::kW), " kW to ", fmt(e.rated_power_kW),
                            " kW at the reference speeds (displacement taken as ", fmt(src.displacement_L * k_t),
                            " L)"),
             .rule_join = join::space});
    d = scale_engine(src, k_t, 1.0);
  }
  if (e.idle_rpm) {
    d.idle_speed_rad_s = *e.idle_rpm * units::rpm;
  } else if (!d.idle_speed_rad_s) {
    d.idle_speed_rad_s = default_idle_rpm * units::rpm;
    log.add({.field = "engine.idle_rpm",
             .what = "engine: idle speed",
             .value = default_idle_rpm,
             .unit = "rpm",
             .rule = "not in the spec or the map"});
  } else {
    log.add({.field = "engine.idle_rpm",
             .what = "engine: idle speed",
             .value = units::to_rpm(*d.idle_speed_rad_s),
             .unit = "rpm",
             .rule = "from the map",
             .rule_join = join::space});
  }
  if (!e.map && e.kind == engine_kind::atkinson) {
    // The reference map stands in for a current hybrid engine's shape; its level is that engine's.
    const double peak = peak_brake_efficiency(map_engine<linear_interp>(d, {*d.idle_speed_rad_s}));
    d.fuel_rate_g_per_s *= peak / atkinson_peak_efficiency;
    log.add({.field = "engine.fuel_rate",
             .what = "engine: fuel rate",
             .value = assumption::factor{peak / atkinson_peak_efficiency},
             .rule = concat("for a peak brake efficiency of ", fmt(atkinson_peak_efficiency), " (the map's ", fmt(peak),
                            "), a current hybrid engine's"),
             .rule_join = join::space});
  }
  return d;
}

/// A reference machine map with its losses scaled so that it peaks at
/// machine_peak_efficiency (unchanged if it already does better). The
/// factor is found by bisection: a motoring and a generating point respond
/// differently to it (η' = 1/(1 + k(1/η − 1)) against 1 − k(1 − η)), so the
/// peak may move between them.
inline motor_map_data current_machine(motor_map_data m, assumption_log& log) {
  const double peak = peak_efficiency(map_motor(m));
  if (!(peak < machine_peak_efficiency)) return m;
  // The peak falls as k rises: above the target near 0, below it at 1.
  const double k = bisect(0.0, 1.0, 40, [&](double x) {
    return peak_efficiency(map_motor(scale_losses(m, x))) > machine_peak_efficiency;
  });
  log.add({.field = "machine.losses",
           .what = concat("machine ", m.id, ": losses"),
           .value = assumption::factor{k},
           .rule = concat("for a peak efficiency of ", fmt(machine_peak_efficiency), " with its inverter (the map's ",
                          fmt(peak), "), a current machine's"),
           .rule_join = assumption::join::space});
  return scale_losses(std::move(m), k);
}

/// Motor map for the spec: reference map scaled to the rated power (and speed).
inline motor_map_data motor_for(const vehicle_spec& s, const std::string& data_dir, const char* reference_map,
                                assumption_log& log) {
  const motor_spec& m = *s.motor;
  const std::string rel = m.map ? "maps/" + *m.map : std::string(reference_map);
  const motor_map_data src = io::load_motor_map(data_dir + "/" + rel);
  const double top = src.speed_rad_s[src.speed_rad_s.size() - 1];
  const double k_w = m.max_speed_rpm ? *m.max_speed_rpm * units::rpm / top : 1.0;
  const double k_t = m.rated_power_kW * units::kW / (peak_power(src) * k_w);
  log.add({.field = "motor.map",
           .what = m.map ? "motor: map" : "motor: reference map",
           .value = rel,
           .rule = concat("scaled to ", fmt(m.rated_power_kW), " kW peak (torque x", fmt(k_t), ", speed x", fmt(k_w),
                          m.max_speed_rpm ? ")"
                                          : concat(", top speed ", fmt(units::to_rpm(top)), " rpm as the map's)")),
           .rule_join = assumption::join::space});
  motor_map_data scaled = scale_motor(src, k_t, k_w);
  return m.map ? scaled : current_machine(std::move(scaled), log);
}

}  // namespace detail
}  // namespace hevsim::vehicle
