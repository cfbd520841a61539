#pragma once
/// @file
/// Loading component data from the JSON files in data/ (see data/README.md
/// for their layout): engine fuel maps, motor/generator maps, battery
/// modules, CVT efficiency maps. Each loader reads a file, or a stream with
/// a display name, and checks every field it reads against the domain the
/// data structure documents, so a bad file is rejected with a data_error
/// naming the file, the field (with its index) and the value.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <istream>
#include <string>
#include <vector>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>

namespace hevsim::io {

namespace detail {
using hevsim::detail::concat;

/// What a field's numbers may be.
enum class domain {
  any,        ///< any finite number
  nonneg,     ///< >= 0
  positive,   ///< > 0
  nonpos,     ///< <= 0
  unit,       ///< in (0, 1]: efficiencies
  fraction,   ///< in [0, 1]: states of charge
};

[[nodiscard]] inline bool in_domain(domain d, double x) noexcept {
  switch (d) {
    case domain::any: return true;
    case domain::nonneg: return x >= 0.0;
    case domain::positive: return x > 0.0;
    case domain::nonpos: return x <= 0.0;
    case domain::unit: return x > 0.0 && x <= 1.0;
    case domain::fraction: return x >= 0.0 && x <= 1.0;
  }
  return false;
}

[[nodiscard]] inline const char* domain_text(domain d) noexcept {
  switch (d) {
    case domain::any: return "be finite";
    case domain::nonneg: return "be >= 0";
    case domain::positive: return "be > 0";
    case domain::nonpos: return "be <= 0";
    case domain::unit: return "be in (0, 1]";
    case domain::fraction: return "be in [0, 1]";
  }
  return "";
}

/// A JSON value for a message: scalars as written (cut short), containers
/// by size (never dumped whole: a damaged file can nest them deeply).
[[nodiscard]] inline std::string describe(const nlohmann::json& v) {
  if (v.is_array()) return concat("an array of ", v.size());
  if (v.is_object()) return concat("an object of ", v.size(), " fields");
  const std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return s.size() <= 40 ? s : s.substr(0, 40) + "...";
}

/// Parses JSON text; syntax errors (with their line and column) and number
/// overflow become data_errors naming the source.
[[nodiscard]] inline nlohmann::json parse_json(std::istream& in, const std::string& source) {
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw data_error(concat(source, ": not valid JSON: ", e.what()));
  }
}

[[nodiscard]] inline const nlohmann::json& field(const nlohmann::json& j, const std::string& src, const char* key) {
  if (!j.is_object()) throw data_error(concat(src, ": the top level must be an object, is ", describe(j)));
  if (!j.contains(key)) throw data_error(concat(src, ": field '", key, "' missing"));
  return j.at(key);
}

[[nodiscard]] inline std::string text(const nlohmann::json& j, const std::string& src, const char* key) {
  const auto& v = field(j, src, key);
  if (!v.is_string()) throw data_error(concat(src, ": field '", key, "' must be a string, is ", describe(v)));
  return v.get<std::string>();
}

/// Checks `kind` first, so a file of another kind is named as such.
inline void expect_kind(const nlohmann::json& j, const std::string& src, const char* kind) {
  const auto& k = field(j, src, "kind");
  if (k != kind) throw data_error(concat(src, ": field 'kind' must be \"", kind, "\", is ", describe(k)));
}

/// One number of field `label` (`label` includes any index) checked against `d`.
[[nodiscard]] inline double checked(const nlohmann::json& x, const std::string& src, const std::string& label,
                                    domain d) {
  if (!x.is_number()) throw data_error(concat(src, ": field ", label, " must be a number, is ", describe(x)));
  const double v = x.get<double>();
  if (!std::isfinite(v) || !in_domain(d, v))
    throw data_error(concat(src, ": field ", label, " must ", domain_text(d), ", is ", v));
  return v;
}

[[nodiscard]] inline double number(const nlohmann::json& j, const std::string& src, const char* key,
                                   domain d = domain::any) {
  return checked(field(j, src, key), src, concat("'", key, "'"), d);
}

/// A non-empty array of numbers in `d`; an axis (`strictly_increasing`)
/// needs two or more points, each above the one before (never re-sorted).
[[nodiscard]] inline Eigen::VectorXd vector(const nlohmann::json& j, const std::string& src, const char* key,
                                            domain d = domain::any, bool strictly_increasing = false) {
  const auto& v = field(j, src, key);
  const std::size_t need = strictly_increasing ? 2 : 1;
  if (!v.is_array() || v.size() < need)
    throw data_error(concat(src, ": field '", key, "' must be an array of at least ", need, " numbers, is ",
                            describe(v)));
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    out[i] = checked(v[k], src, concat("'", key, "'[", k, "]"), d);
    if (strictly_increasing && k > 0 && !(out[i] > out[i - 1]))
      throw data_error(concat(src, ": field '", key, "' must be strictly increasing: [", k - 1, "] = ", out[i - 1],
                              ", [", k, "] = ", out[i]));
  }
  return out;
}

/// A rows × cols matrix of numbers in `d` from an array of arrays (one per
/// row axis point, each with one value per column axis point). The shape is
/// checked before anything is allocated, so the file bounds the memory used.
[[nodiscard]] inline Eigen::MatrixXd matrix(const nlohmann::json& v, const std::string& src, const std::string& label,
                                            Eigen::Index rows, Eigen::Index cols, domain d = domain::any) {
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != rows)
    throw data_error(concat(src, ": field ", label, " must have ", rows, " rows (one per axis point), is ",
                            describe(v)));
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& r = v[static_cast<std::size_t>(i)];
    if (!r.is_array() || static_cast<Eigen::Index>(r.size()) != cols)
      throw data_error(concat(src, ": field ", label, " row ", i, " must have ", cols, " values, is ", describe(r)));
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& r = v[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < cols; ++c)
      m(i, c) = checked(r[static_cast<std::size_t>(c)], src, concat(label, "[", i, "][", c, "]"), d);
  }
  return m;
}

[[nodiscard]] inline Eigen::MatrixXd matrix(const nlohmann::json& j, const std::string& src, const char* key,
                                            Eigen::Index rows, Eigen::Index cols, domain d = domain::any) {
  return matrix(field(j, src, key), src, concat("'", key, "'"), rows, cols, d);
}

/// A curve over `speed` (same length as it) checked against `d`.
[[nodiscard]] inline Eigen::VectorXd curve(const nlohmann::json& j, const std::string& src, const char* key,
                                           const char* speed_key, Eigen::Index points, domain d) {
  Eigen::VectorXd v = vector(j, src, key, d);
  if (v.size() != points)
    throw data_error(concat(src, ": field '", key, "' has ", v.size(), " values, '", speed_key, "' has ", points));
  return v;
}

/// Runs a stream loader on a file.
template <class Load>
[[nodiscard]] auto from_file(const std::string& path, Load&& load) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw data_error(concat(path, ": cannot open file"));
  reject_utf8_bom(f, path);
  return load(f, path);
}
}  // namespace detail

/// Reads an engine fuel map (kind "engine"): speed_rad_s (axis, >= 0),
/// torque_Nm (axis), fuel_rate_g_per_s[torque][speed] (>= 0),
/// max_torque_speed_rad_s (axis, >= 0) with max_torque_Nm (> 0) and
/// closed_throttle_torque_Nm (<= 0, or null where the source has no
/// motoring data: left empty, and map_engine then refuses the map until one
/// is supplied, e.g. by willans_closed_throttle) on it, fuel_lhv_J_per_g,
/// fuel_density_g_per_L and displacement_L (> 0), optional fuel (text) and
/// idle_speed_rad_s (> 0, or null). An axis has at least 2 strictly
/// increasing points.
/// @throws data_error naming the source, the field and the value if a field
/// is missing, of the wrong type or shape, or outside its domain.
[[nodiscard]] inline engine_map_data load_engine_map(std::istream& in, const std::string& src) {
  using namespace detail;
  const nlohmann::json j = parse_json(in, src);
  expect_kind(j, src, "engine");
  engine_map_data d;
  d.id = text(j, src, "id");
  d.fuel = j.contains("fuel") ? text(j, src, "fuel") : std::string("unknown");
  d.displacement_L = number(j, src, "displacement_L", domain::positive);
  d.speed_rad_s = vector(j, src, "speed_rad_s", domain::nonneg, true);
  d.torque_Nm = vector(j, src, "torque_Nm", domain::any, true);
  d.fuel_rate_g_per_s = matrix(j, src, "fuel_rate_g_per_s", d.torque_Nm.size(), d.speed_rad_s.size(), domain::nonneg);
  d.curve_speed_rad_s = vector(j, src, "max_torque_speed_rad_s", domain::nonneg, true);
  const Eigen::Index nc = d.curve_speed_rad_s.size();
  d.max_torque_Nm = curve(j, src, "max_torque_Nm", "max_torque_speed_rad_s", nc, domain::positive);
  if (!j.contains("closed_throttle_torque_Nm") || !j["closed_throttle_torque_Nm"].is_null())
    d.closed_throttle_torque_Nm = curve(j, src, "closed_throttle_torque_Nm", "max_torque_speed_rad_s", nc, domain::nonpos);
  d.lhv_J_per_g = number(j, src, "fuel_lhv_J_per_g", domain::positive);
  d.density_g_per_L = number(j, src, "fuel_density_g_per_L", domain::positive);
  if (j.contains("idle_speed_rad_s") && !j["idle_speed_rad_s"].is_null())
    d.idle_speed_rad_s = number(j, src, "idle_speed_rad_s", domain::positive);
  return d;
}

/// Loads an engine fuel map from a file (format: see the stream overload).
[[nodiscard]] inline engine_map_data load_engine_map(const std::string& path) {
  return detail::from_file(path, [](std::istream& in, const std::string& src) { return load_engine_map(in, src); });
}

/// Reads a motor or generator map (kind "motor"): speed_rad_s (axis; may be
/// negative for a machine that runs both ways), torque_Nm (axis),
/// efficiency[torque][speed] (in (0, 1]), optional
/// electrical_input_power_W[torque][speed], max_torque_speed_rad_s (axis)
/// with max_torque_Nm (> 0) and max_regen_torque_Nm (<= 0, or null: the
/// motoring curve mirrored, recorded in `assumptions`), optional
/// overtorque_factor (>= 1, default 1).
/// @throws data_error naming the source, the field and the value if a field
/// is missing, of the wrong type or shape, or outside its domain.
[[nodiscard]] inline motor_map_data load_motor_map(std::istream& in, const std::string& src) {
  using namespace detail;
  const nlohmann::json j = parse_json(in, src);
  expect_kind(j, src, "motor");
  motor_map_data d;
  d.id = text(j, src, "id");
  d.speed_rad_s = vector(j, src, "speed_rad_s", domain::any, true);
  d.torque_Nm = vector(j, src, "torque_Nm", domain::any, true);
  const Eigen::Index nt = d.torque_Nm.size(), ns = d.speed_rad_s.size();
  d.efficiency = matrix(j, src, "efficiency", nt, ns, domain::unit);
  if (j.contains("electrical_input_power_W"))
    d.electrical_input_W = matrix(j, src, "electrical_input_power_W", nt, ns);
  d.curve_speed_rad_s = vector(j, src, "max_torque_speed_rad_s", domain::any, true);
  const Eigen::Index nc = d.curve_speed_rad_s.size();
  d.max_torque_Nm = curve(j, src, "max_torque_Nm", "max_torque_speed_rad_s", nc, domain::positive);
  // A file without a generating envelope (null) gets the motoring one
  // mirrored; that is an assumption, and the loader says so by name.
  if (j.contains("max_regen_torque_Nm") && j["max_regen_torque_Nm"].is_null()) {
    d.max_regen_torque_Nm = -d.max_torque_Nm;
    d.assumptions.push_back("max_regen_torque_Nm is null: mirrored max_torque_Nm");
  } else {
    d.max_regen_torque_Nm = curve(j, src, "max_regen_torque_Nm", "max_torque_speed_rad_s", nc, domain::nonpos);
  }
  if (j.contains("overtorque_factor")) {
    d.overtorque_factor = number(j, src, "overtorque_factor");
    if (!(d.overtorque_factor >= 1.0))
      throw data_error(concat(src, ": field 'overtorque_factor' must be >= 1, is ", d.overtorque_factor));
  }
  return d;
}

/// Loads a motor or generator map from a file (format: see the stream overload).
[[nodiscard]] inline motor_map_data load_motor_map(const std::string& path) {
  return detail::from_file(path, [](std::istream& in, const std::string& src) { return load_motor_map(in, src); });
}

/// Reads a battery module (kind "battery_module", ADVISOR Rint data): soc
/// (axis in [0, 1]), temperature_C (axis), ocv_V_per_module (> 0),
/// r_discharge_ohm_per_module and r_charge_ohm_per_module (> 0) as
/// [temperature][soc], capacity_Ah_by_temperature (> 0),
/// coulombic_efficiency_by_temperature (in (0, 1]),
/// module_min_voltage_V (>= 0) < module_nominal_voltage_V <
/// module_max_voltage_V. A module_nominal_voltage_V of null (a file whose
/// source gives none) is the open-circuit voltage at SoC 0.5 and 25 °C
/// (bilinear in the tables; 25 °C must lie on the temperature axis), and
/// nominal_voltage_derived says so.
/// @throws data_error naming the source, the field and the value if a field
/// is missing, of the wrong type or shape, or outside its domain.
[[nodiscard]] inline battery_module_data load_battery_module(std::istream& in, const std::string& src) {
  using namespace detail;
  const nlohmann::json j = parse_json(in, src);
  expect_kind(j, src, "battery_module");
  battery_module_data m;
  m.id = text(j, src, "id");
  m.soc = vector(j, src, "soc", domain::fraction, true);
  m.temperature_C = vector(j, src, "temperature_C", domain::any, true);
  const auto nt = m.temperature_C.size(), ns = m.soc.size();
  m.ocv_V = matrix(j, src, "ocv_V_per_module", nt, ns, domain::positive);
  m.r_discharge_ohm = matrix(j, src, "r_discharge_ohm_per_module", nt, ns, domain::positive);
  m.r_charge_ohm = matrix(j, src, "r_charge_ohm_per_module", nt, ns, domain::positive);
  m.capacity_Ah = curve(j, src, "capacity_Ah_by_temperature", "temperature_C", nt, domain::positive);
  m.coulombic_efficiency = curve(j, src, "coulombic_efficiency_by_temperature", "temperature_C", nt, domain::unit);
  m.min_voltage_V = number(j, src, "module_min_voltage_V", domain::nonneg);
  m.max_voltage_V = number(j, src, "module_max_voltage_V", domain::positive);
  if (j.contains("module_nominal_voltage_V") && j.at("module_nominal_voltage_V").is_null()) {
    const table2d<linear_interp> ocv(src + ".ocv_V_per_module", axis(src + ".temperature_C", m.temperature_C),
                                     axis(src + ".soc", m.soc), m.ocv_V);
    if (!(m.temperature_C[0] <= 25.0 && 25.0 <= m.temperature_C[m.temperature_C.size() - 1]))
      throw data_error(concat(src, ": field 'module_nominal_voltage_V' is null and 25 C is outside 'temperature_C' (",
                              m.temperature_C[0], " to ", m.temperature_C[m.temperature_C.size() - 1],
                              "), so it cannot be derived"));
    m.nominal_voltage_V = ocv(25.0, 0.5).value;
    m.nominal_voltage_derived = true;
  } else {
    m.nominal_voltage_V = number(j, src, "module_nominal_voltage_V", domain::positive);
  }
  if (!(m.min_voltage_V < m.nominal_voltage_V && m.nominal_voltage_V < m.max_voltage_V))
    throw data_error(concat(src, ": fields 'module_min_voltage_V' < 'module_nominal_voltage_V' < "
                                 "'module_max_voltage_V' must hold, are ",
                            m.min_voltage_V, ", ", m.nominal_voltage_V, ", ", m.max_voltage_V));
  return m;
}

/// Loads a battery module from a file (format: see the stream overload).
[[nodiscard]] inline battery_module_data load_battery_module(const std::string& path) {
  return detail::from_file(path, [](std::istream& in, const std::string& src) { return load_battery_module(in, src); });
}

/// Reads a CVT efficiency map (kind "cvt_efficiency_map"): pulley_ratio
/// (> 0, strictly monotonic), input_torque_Nm and input_speed_rad_s (axes,
/// >= 0), efficiency_by_ratio[ratio][torque][speed] (in (0, 1]). A
/// pulley-ratio axis given from high to low (as the ADVISOR file lists it)
/// is reversed together with its tables, so that the axis increases; any
/// other order is rejected.
/// @throws data_error naming the source, the field and the value if a field
/// is missing, of the wrong type or shape, or outside its domain, or the
/// ratio axis is not monotonic.
[[nodiscard]] inline cvt_map_data load_cvt_map(std::istream& in, const std::string& src) {
  using namespace detail;
  const nlohmann::json j = parse_json(in, src);
  expect_kind(j, src, "cvt_efficiency_map");
  cvt_map_data d;
  d.id = text(j, src, "id");
  const Eigen::VectorXd ratio = vector(j, src, "pulley_ratio", domain::positive);
  d.torque_Nm = vector(j, src, "input_torque_Nm", domain::nonneg, true);
  d.speed_rad_s = vector(j, src, "input_speed_rad_s", domain::nonneg, true);
  const Eigen::Index nr = ratio.size(), nt = d.torque_Nm.size(), nw = d.speed_rad_s.size();
  bool decreasing = nr >= 2, increasing = nr >= 2;
  for (Eigen::Index r = 0; r + 1 < nr; ++r) {
    decreasing = decreasing && ratio[r] > ratio[r + 1];
    increasing = increasing && ratio[r] < ratio[r + 1];
  }
  if (!decreasing && !increasing)
    throw data_error(concat(src, ": field 'pulley_ratio' must be strictly monotonic with at least 2 points, is [",
                            ratio[0], nr >= 2 ? concat(", ", ratio[1]) : std::string(), nr > 2 ? ", ...]" : "]"));
  const auto& e = field(j, src, "efficiency_by_ratio");
  if (!e.is_array() || static_cast<Eigen::Index>(e.size()) != nr)
    throw data_error(concat(src, ": field 'efficiency_by_ratio' must have ", nr, " ratio tables, is ", describe(e)));
  // Every table is read (and so checked against the file) before the flat array is allocated.
  std::vector<Eigen::MatrixXd> tables;
  for (Eigen::Index r = 0; r < nr; ++r)
    tables.push_back(matrix(e[static_cast<std::size_t>(r)], src, concat("'efficiency_by_ratio'[", r, "]"), nt, nw,
                            domain::unit));
  d.ratio.resize(nr);
  d.efficiency.resize(nr * nt * nw);
  for (Eigen::Index r = 0; r < nr; ++r) {
    const Eigen::Index from = decreasing ? nr - 1 - r : r;
    d.ratio[r] = ratio[from];
    const Eigen::MatrixXd& m = tables[static_cast<std::size_t>(from)];
    for (Eigen::Index i = 0; i < nt; ++i)
      for (Eigen::Index w = 0; w < nw; ++w) d.efficiency[(r * nt + i) * nw + w] = m(i, w);
  }
  return d;
}

/// Loads a CVT efficiency map from a file (format: see the stream overload).
[[nodiscard]] inline cvt_map_data load_cvt_map(const std::string& path) {
  return detail::from_file(path, [](std::istream& in, const std::string& src) { return load_cvt_map(in, src); });
}

}  // namespace hevsim::io
