#pragma once
/// @file
/// Loading component data from the JSON files in data/ (see data/README.md
/// for their layout): engine fuel maps, motor/generator maps, battery modules.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/core/error.hpp>

namespace hevsim::io {

namespace detail {
using hevsim::detail::concat;

[[nodiscard]] inline nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw data_error(concat(path, ": cannot open file"));
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error& e) {
    throw data_error(concat(path, ": not valid JSON: ", e.what()));
  }
}

[[nodiscard]] inline const nlohmann::json& field(const nlohmann::json& j, const std::string& path, const char* key) {
  if (!j.is_object() || !j.contains(key)) throw data_error(concat(path, ": field '", key, "' missing"));
  return j.at(key);
}

[[nodiscard]] inline double number(const nlohmann::json& j, const std::string& path, const char* key) {
  const auto& v = field(j, path, key);
  if (!v.is_number()) throw data_error(concat(path, ": field '", key, "' must be a number, is ", v.dump()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw data_error(concat(path, ": field '", key, "' is not finite"));
  return x;
}

[[nodiscard]] inline Eigen::VectorXd vector(const nlohmann::json& j, const std::string& path, const char* key) {
  const auto& v = field(j, path, key);
  if (!v.is_array() || v.empty()) throw data_error(concat(path, ": field '", key, "' must be a non-empty array"));
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_number())
      throw data_error(concat(path, ": field '", key, "'[", k, "] must be a number, is ", v[k].dump()));
    out[static_cast<Eigen::Index>(k)] = v[k].get<double>();
  }
  return out;
}

/// A rows × cols matrix from an array of arrays; each row must have `cols` numbers.
[[nodiscard]] inline Eigen::MatrixXd matrix(const nlohmann::json& j, const std::string& path, const char* key,
                                            Eigen::Index rows, Eigen::Index cols) {
  const auto& v = field(j, path, key);
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != rows)
    throw data_error(concat(path, ": field '", key, "' must have ", rows, " rows, has ",
                            v.is_array() ? static_cast<long long>(v.size()) : -1LL));
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& r = v[static_cast<std::size_t>(i)];
    if (!r.is_array() || static_cast<Eigen::Index>(r.size()) != cols)
      throw data_error(concat(path, ": field '", key, "' row ", i, " must have ", cols, " values, has ",
                              r.is_array() ? static_cast<long long>(r.size()) : -1LL));
    for (Eigen::Index c = 0; c < cols; ++c) {
      const auto& x = r[static_cast<std::size_t>(c)];
      if (!x.is_number())
        throw data_error(concat(path, ": field '", key, "'[", i, "][", c, "] must be a number, is ", x.dump()));
      m(i, c) = x.get<double>();
    }
  }
  return m;
}
}  // namespace detail

/// Loads an engine fuel map (kind "engine"): speed_rad_s, torque_Nm,
/// fuel_rate_g_per_s[torque][speed], max_torque_speed_rad_s, max_torque_Nm,
/// closed_throttle_torque_Nm, fuel_lhv_J_per_g, fuel_density_g_per_L,
/// displacement_L, and idle_speed_rad_s (number or null).
/// @throws data_error naming the file and field if one is missing, of the
/// wrong type or shape, or not finite. Axis order and table values are
/// validated again when a map_engine is built from the data.
[[nodiscard]] inline engine_map_data load_engine_map(const std::string& path) {
  using namespace detail;
  const nlohmann::json j = read_json(path);
  const auto& kind = field(j, path, "kind");
  if (kind != "engine") throw data_error(concat(path, ": field 'kind' must be \"engine\", is ", kind.dump()));
  engine_map_data d;
  d.id = field(j, path, "id").get<std::string>();
  d.fuel = j.value("fuel", std::string("unknown"));
  d.displacement_L = number(j, path, "displacement_L");
  d.speed_rad_s = vector(j, path, "speed_rad_s");
  d.torque_Nm = vector(j, path, "torque_Nm");
  d.fuel_rate_g_per_s = matrix(j, path, "fuel_rate_g_per_s", d.torque_Nm.size(), d.speed_rad_s.size());
  d.curve_speed_rad_s = vector(j, path, "max_torque_speed_rad_s");
  d.max_torque_Nm = vector(j, path, "max_torque_Nm");
  d.closed_throttle_torque_Nm = vector(j, path, "closed_throttle_torque_Nm");
  if (d.max_torque_Nm.size() != d.curve_speed_rad_s.size() ||
      d.closed_throttle_torque_Nm.size() != d.curve_speed_rad_s.size())
    throw data_error(concat(path, ": max_torque_Nm (", d.max_torque_Nm.size(), ") and closed_throttle_torque_Nm (",
                            d.closed_throttle_torque_Nm.size(), ") must match max_torque_speed_rad_s (",
                            d.curve_speed_rad_s.size(), ")"));
  d.lhv_J_per_g = number(j, path, "fuel_lhv_J_per_g");
  d.density_g_per_L = number(j, path, "fuel_density_g_per_L");
  if (j.contains("idle_speed_rad_s") && !j["idle_speed_rad_s"].is_null())
    d.idle_speed_rad_s = number(j, path, "idle_speed_rad_s");
  if (!(d.displacement_L > 0.0)) throw data_error(concat(path, ": displacement_L must be > 0, is ", d.displacement_L));
  if (!(d.lhv_J_per_g > 0.0)) throw data_error(concat(path, ": fuel_lhv_J_per_g must be > 0, is ", d.lhv_J_per_g));
  if (!(d.density_g_per_L > 0.0))
    throw data_error(concat(path, ": fuel_density_g_per_L must be > 0, is ", d.density_g_per_L));
  return d;
}

/// Loads a motor or generator map (kind "motor"): speed_rad_s, torque_Nm,
/// efficiency[torque][speed], optional electrical_input_power_W,
/// max_torque_speed_rad_s, max_torque_Nm, max_regen_torque_Nm,
/// overtorque_factor (default 1).
/// @throws data_error naming the file and field if one is missing, of the
/// wrong type or shape.
[[nodiscard]] inline motor_map_data load_motor_map(const std::string& path) {
  using namespace detail;
  const nlohmann::json j = read_json(path);
  const auto& kind = field(j, path, "kind");
  if (kind != "motor") throw data_error(concat(path, ": field 'kind' must be \"motor\", is ", kind.dump()));
  motor_map_data d;
  d.id = field(j, path, "id").get<std::string>();
  d.speed_rad_s = vector(j, path, "speed_rad_s");
  d.torque_Nm = vector(j, path, "torque_Nm");
  d.efficiency = matrix(j, path, "efficiency", d.torque_Nm.size(), d.speed_rad_s.size());
  if (j.contains("electrical_input_power_W"))
    d.electrical_input_W = matrix(j, path, "electrical_input_power_W", d.torque_Nm.size(), d.speed_rad_s.size());
  d.curve_speed_rad_s = vector(j, path, "max_torque_speed_rad_s");
  d.max_torque_Nm = vector(j, path, "max_torque_Nm");
  // A file without a generating envelope (null) gets the motoring one
  // mirrored; that is an assumption, and the loader says so by name.
  if (j.contains("max_regen_torque_Nm") && j["max_regen_torque_Nm"].is_null()) {
    d.max_regen_torque_Nm = -d.max_torque_Nm;
    d.assumptions.push_back("max_regen_torque_Nm is null: mirrored max_torque_Nm");
  } else {
    d.max_regen_torque_Nm = vector(j, path, "max_regen_torque_Nm");
  }
  if (d.max_torque_Nm.size() != d.curve_speed_rad_s.size() || d.max_regen_torque_Nm.size() != d.curve_speed_rad_s.size())
    throw data_error(concat(path, ": max_torque_Nm and max_regen_torque_Nm must match max_torque_speed_rad_s (",
                            d.curve_speed_rad_s.size(), " points)"));
  if (j.contains("overtorque_factor")) d.overtorque_factor = number(j, path, "overtorque_factor");
  return d;
}

/// Loads a battery module (kind "battery_module", ADVISOR Rint data):
/// soc, temperature_C, ocv_V_per_module, r_discharge_ohm_per_module,
/// r_charge_ohm_per_module (rows temperature, columns soc),
/// capacity_Ah_by_temperature, coulombic_efficiency_by_temperature,
/// module_min/max/nominal_voltage_V.
/// @throws data_error naming the file and field if one is missing, of the
/// wrong type or shape.
[[nodiscard]] inline battery_module_data load_battery_module(const std::string& path) {
  using namespace detail;
  const nlohmann::json j = read_json(path);
  const auto& kind = field(j, path, "kind");
  if (kind != "battery_module")
    throw data_error(concat(path, ": field 'kind' must be \"battery_module\", is ", kind.dump()));
  battery_module_data m;
  m.id = field(j, path, "id").get<std::string>();
  m.soc = vector(j, path, "soc");
  m.temperature_C = vector(j, path, "temperature_C");
  const auto nt = m.temperature_C.size(), ns = m.soc.size();
  m.ocv_V = matrix(j, path, "ocv_V_per_module", nt, ns);
  m.r_discharge_ohm = matrix(j, path, "r_discharge_ohm_per_module", nt, ns);
  m.r_charge_ohm = matrix(j, path, "r_charge_ohm_per_module", nt, ns);
  m.capacity_Ah = vector(j, path, "capacity_Ah_by_temperature");
  m.coulombic_efficiency = vector(j, path, "coulombic_efficiency_by_temperature");
  if (m.capacity_Ah.size() != nt || m.coulombic_efficiency.size() != nt)
    throw data_error(concat(path, ": capacity and coulombic efficiency need one value per temperature (", nt, ")"));
  m.min_voltage_V = number(j, path, "module_min_voltage_V");
  m.max_voltage_V = number(j, path, "module_max_voltage_V");
  m.nominal_voltage_V = number(j, path, "module_nominal_voltage_V");
  return m;
}

/// Loads a CVT efficiency map (kind "cvt_efficiency_map"): pulley_ratio,
/// input_torque_Nm, input_speed_rad_s, efficiency_by_ratio[ratio][torque][speed].
/// A pulley-ratio axis given from high to low (as the ADVISOR file lists it)
/// is reversed together with its tables, so that the axis increases; any
/// other order is rejected.
/// @throws data_error naming the file and field if one is missing, of the
/// wrong type or shape, or the ratio axis is not monotonic.
[[nodiscard]] inline cvt_map_data load_cvt_map(const std::string& path) {
  using namespace detail;
  const nlohmann::json j = read_json(path);
  const auto& kind = field(j, path, "kind");
  if (kind != "cvt_efficiency_map")
    throw data_error(concat(path, ": field 'kind' must be \"cvt_efficiency_map\", is ", kind.dump()));
  cvt_map_data d;
  d.id = field(j, path, "id").get<std::string>();
  Eigen::VectorXd ratio = vector(j, path, "pulley_ratio");
  d.torque_Nm = vector(j, path, "input_torque_Nm");
  d.speed_rad_s = vector(j, path, "input_speed_rad_s");
  const auto& e = field(j, path, "efficiency_by_ratio");
  const Eigen::Index nr = ratio.size(), nt = d.torque_Nm.size(), nw = d.speed_rad_s.size();
  if (!e.is_array() || static_cast<Eigen::Index>(e.size()) != nr)
    throw data_error(concat(path, ": field 'efficiency_by_ratio' must have ", nr, " ratio tables"));
  bool decreasing = nr >= 2, increasing = nr >= 2;
  for (Eigen::Index r = 0; r + 1 < nr; ++r) {
    decreasing = decreasing && ratio[r] > ratio[r + 1];
    increasing = increasing && ratio[r] < ratio[r + 1];
  }
  if (!decreasing && !increasing)
    throw data_error(concat(path, ": field 'pulley_ratio' must be strictly monotonic (first values ",
                            nr >= 1 ? ratio[0] : 0.0, ", ", nr >= 2 ? ratio[1] : 0.0, ", ...)"));
  d.ratio.resize(nr);
  d.efficiency.resize(nr * nt * nw);
  for (Eigen::Index r = 0; r < nr; ++r) {
    const Eigen::Index src = decreasing ? nr - 1 - r : r;
    d.ratio[r] = ratio[src];
    const nlohmann::json one = {{"t", e[static_cast<std::size_t>(src)]}};
    const Eigen::MatrixXd m = matrix(one, path + " efficiency_by_ratio[" + std::to_string(src) + "]", "t", nt, nw);
    for (Eigen::Index i = 0; i < nt; ++i)
      for (Eigen::Index w = 0; w < nw; ++w) d.efficiency[(r * nt + i) * nw + w] = m(i, w);
  }
  return d;
}

}  // namespace hevsim::io
