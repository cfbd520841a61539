#pragma once
/// @file
/// Reading a vehicle file (JSON) into a `vehicle::vehicle_spec`. Strict: an
/// unknown key, a missing required key, a value of the wrong type or outside
/// its domain is a `data_error` naming the file, the field (dotted path) and
/// the value. Nothing is defaulted here; the builder fills in what is
/// optional and says so.
///
/// Layout (units in the key names):
/// ```json
/// {
///   "id": "my_car", "name": "My car", "architecture": "conventional",
///   "test_mass_kg": 1400, "wheel_radius_m": 0.31, "accessory_kW": 0.7,
///   "road_load": {"drag_coefficient": 0.3, "frontal_area_m2": 2.2, "rolling_coefficient": 0.009},
///   "engine": {"type": "spark_ignition", "rated_power_kW": 100},
///   "gearbox": {"type": "automatic", "ratios": [4.1, 2.4, 1.5, 1.1, 0.9, 0.7], "efficiency": 0.95},
///   "final_drive": {"ratio": 3.6, "efficiency": 0.97}
/// }
/// ```
/// `road_load` is either {drag_coefficient, frontal_area_m2,
/// rolling_coefficient} or the EPA target coefficients {A_lbf,
/// B_lbf_per_mph, C_lbf_per_mph2}. Hybrids and EVs add `motor`
/// {rated_power_kW, max_speed_rpm?, map?} and `battery` {energy_kWh,
/// nominal_voltage_V?, max_power_kW?, soc_min?, soc_max?,
/// charger_efficiency?, module?}. "architecture" is "conventional",
/// "parallel_hybrid", "power_split" (no `gearbox`: the planetary is the
/// transmission; `motor` is MG2) or "battery_electric". `notes` (array of strings) and `source`
/// (any JSON) are carried along unread by the builder.
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>
#include <hevsim/vehicle/spec.hpp>

namespace hevsim::io {

namespace vehicle_detail {

/// A JSON value for a message: scalars as written (cut short), containers by size.
[[nodiscard]] inline std::string describe(const nlohmann::json& v) {
  if (v.is_array()) return hevsim::detail::concat("an array of ", v.size());
  if (v.is_object()) return hevsim::detail::concat("an object of ", v.size(), " fields");
  const std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return s.size() <= 40 ? s : s.substr(0, 40) + "...";
}

/// Reads one JSON object whose keys must all be in `allowed`.
class strict_object {
 public:
  /// @throws data_error if `j` is not an object or has a key not in `allowed`.
  strict_object(const nlohmann::json& j, std::string file, std::string path, std::initializer_list<const char*> allowed)
      : j_(j), file_(std::move(file)), path_(std::move(path)) {
    if (!j_.is_object())
      fail(path_.empty() ? std::string("the file") : "field '" + path_ + "'", "must be a JSON object, is ",
           describe(j_));
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail("unknown field '" + name(it.key()) + "'", "(allowed here: ", list, ")");
      }
    }
  }

  [[nodiscard]] bool has(const char* key) const { return j_.contains(key); }
  [[nodiscard]] const nlohmann::json& at(const char* key) const {
    if (!has(key)) fail("required field '" + name(key) + "'", "missing");
    return j_.at(key);
  }
  [[nodiscard]] std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  /// A number in a domain described by `ok` and `domain` (e.g. "> 0").
  template <class Ok>
  [[nodiscard]] double number(const char* key, Ok ok, const char* domain) const {
    const nlohmann::json& v = at(key);
    if (!v.is_number()) fail("field '" + name(key) + "'", "must be a number, is ", describe(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || !ok(x)) fail("field '" + name(key) + "'", "must be ", domain, ", is ", describe(v));
    return x;
  }
  template <class Ok>
  [[nodiscard]] std::optional<double> optional_number(const char* key, Ok ok, const char* domain) const {
    if (!has(key)) return std::nullopt;
    return number(key, ok, domain);
  }
  [[nodiscard]] double positive(const char* key) const {
    return number(
        key, [](double x) { return x > 0.0; }, "> 0");
  }
  [[nodiscard]] std::optional<double> optional_positive(const char* key) const {
    return optional_number(
        key, [](double x) { return x > 0.0; }, "> 0");
  }
  [[nodiscard]] std::optional<double> optional_efficiency(const char* key) const {
    return optional_number(
        key, [](double x) { return x > 0.0 && x <= 1.0; }, "in (0, 1]");
  }
  [[nodiscard]] std::string string(const char* key) const {
    const nlohmann::json& v = at(key);
    if (!v.is_string() || v.get<std::string>().empty())
      fail("field '" + name(key) + "'", "must be a non-empty string, is ", describe(v));
    return v.get<std::string>();
  }
  [[nodiscard]] std::optional<std::string> optional_string(const char* key) const {
    if (!has(key)) return std::nullopt;
    return string(key);
  }
  /// One of `choices`, returned as its index.
  [[nodiscard]] std::size_t choice(const char* key, std::initializer_list<const char*> choices) const {
    const std::string s = string(key);
    std::size_t k = 0;
    std::string list;
    for (const char* c : choices) {
      if (s == c) return k;
      ++k;
      list += std::string(list.empty() ? "\"" : ", \"") + c + "\"";
    }
    fail("field '" + name(key) + "'", "must be one of ", list, ", is \"", s, "\"");
  }
  [[nodiscard]] strict_object object(const char* key, std::initializer_list<const char*> allowed) const {
    return strict_object(at(key), file_, name(key), allowed);
  }

  template <class... Parts>
  [[noreturn]] void fail(const std::string& what, const Parts&... parts) const {
    throw data_error(hevsim::detail::concat(file_, ": ", what, " ", parts...));
  }

 private:
  const nlohmann::json& j_;
  std::string file_, path_;
};

}  // namespace vehicle_detail

/// Parses a vehicle from JSON already in memory; `file` names it in messages.
/// @throws data_error naming the file, field and value on any unknown key,
/// missing required key, wrong type, value outside its domain, or a part
/// missing (or present) that the architecture needs (or forbids).
[[nodiscard]] inline vehicle::vehicle_spec parse_vehicle(const nlohmann::json& j, const std::string& file) {
  using namespace vehicle;
  using vehicle_detail::describe;
  using vehicle_detail::strict_object;
  const strict_object top(j, file, "",
                          {"id", "name", "architecture", "test_mass_kg", "wheel_radius_m", "accessory_kW", "road_load",
                           "engine", "gearbox", "final_drive", "motor", "battery", "notes", "source"});
  vehicle_spec s;
  s.file = file;
  s.id = top.string("id");
  s.name = top.optional_string("name").value_or(s.id);
  s.arch = static_cast<architecture>(
      top.choice("architecture", {"conventional", "parallel_hybrid", "battery_electric", "power_split"}));
  s.test_mass_kg = top.positive("test_mass_kg");
  s.wheel_radius_m = top.positive("wheel_radius_m");
  s.accessory_kW = top.optional_number(
      "accessory_kW", [](double x) { return x >= 0.0; }, ">= 0");

  const nlohmann::json& rl = top.at("road_load");
  if (rl.is_object() && rl.contains("A_lbf")) {
    const strict_object r = top.object("road_load", {"A_lbf", "B_lbf_per_mph", "C_lbf_per_mph2"});
    s.road_load.abc =
        road_load_spec::target_coefficients{r.number(
                                                "A_lbf", [](double x) { return x >= 0.0; }, ">= 0"),
                                            r.number(
                                                "B_lbf_per_mph", [](double) { return true; }, "finite"),
                                            r.number(
                                                "C_lbf_per_mph2", [](double x) { return x >= 0.0; }, ">= 0")};
  } else {
    const strict_object r = top.object("road_load", {"drag_coefficient", "frontal_area_m2", "rolling_coefficient"});
    s.road_load.cd_crr =
        road_load_spec::drag_rolling{r.number(
                                         "drag_coefficient", [](double x) { return x >= 0.0; }, ">= 0"),
                                     r.positive("frontal_area_m2"),
                                     r.number(
                                         "rolling_coefficient", [](double x) { return x >= 0.0; }, ">= 0")};
  }

  if (top.has("engine")) {
    const strict_object e = top.object("engine", {"type", "rated_power_kW", "displacement_L", "idle_rpm", "map"});
    engine_spec es;
    es.kind = static_cast<engine_kind>(e.choice("type", {"spark_ignition", "atkinson", "diesel"}));
    es.rated_power_kW = e.positive("rated_power_kW");
    es.displacement_L = e.optional_positive("displacement_L");
    es.idle_rpm = e.optional_positive("idle_rpm");
    es.map = e.optional_string("map");
    s.engine = es;
  }
  if (top.has("gearbox")) {
    const strict_object g = top.object("gearbox", {"type", "ratios", "efficiency"});
    s.gearbox_given = true;
    s.gearbox.kind = static_cast<gearbox_kind>(g.choice("type", {"manual", "automatic", "single_speed", "cvt"}));
    s.gearbox.efficiency = g.optional_efficiency("efficiency");
    if (g.has("ratios")) {
      const nlohmann::json& r = g.at("ratios");
      if (!r.is_array() || r.empty()) g.fail("field 'gearbox.ratios'", "must be a non-empty array, is ", describe(r));
      for (std::size_t k = 0; k < r.size(); ++k) {
        if (!r[k].is_number() || !std::isfinite(r[k].get<double>()) || !(r[k].get<double>() > 0.0))
          g.fail(hevsim::detail::concat("field 'gearbox.ratios[", k, "]'"), "must be a number > 0, is ",
                 describe(r[k]));
        s.gearbox.ratios.push_back(r[k].get<double>());
      }
    }
  }
  if (top.has("final_drive")) {
    const strict_object f = top.object("final_drive", {"ratio", "efficiency"});
    s.final_drive.ratio = f.optional_positive("ratio");
    s.final_drive.efficiency = f.optional_efficiency("efficiency");
  }
  if (top.has("motor")) {
    const strict_object m = top.object("motor", {"rated_power_kW", "max_speed_rpm", "map"});
    s.motor = motor_spec{m.positive("rated_power_kW"), m.optional_positive("max_speed_rpm"), m.optional_string("map")};
  }
  if (top.has("battery")) {
    const strict_object b = top.object("battery", {"energy_kWh", "nominal_voltage_V", "max_power_kW", "soc_min",
                                                   "soc_max", "charger_efficiency", "module"});
    battery_spec bs;
    bs.energy_kWh = b.positive("energy_kWh");
    bs.nominal_voltage_V = b.optional_positive("nominal_voltage_V");
    bs.max_power_kW = b.optional_positive("max_power_kW");
    bs.soc_min = b.optional_number(
        "soc_min", [](double x) { return x >= 0.0 && x < 1.0; }, "in [0, 1)");
    bs.soc_max = b.optional_number(
        "soc_max", [](double x) { return x > 0.0 && x <= 1.0; }, "in (0, 1]");
    if (bs.soc_min && bs.soc_max && !(*bs.soc_min < *bs.soc_max))
      b.fail("field 'battery.soc_min'", "must be below battery.soc_max (", describe(b.at("soc_max")), "), is ",
             describe(b.at("soc_min")));
    bs.charger_efficiency = b.optional_efficiency("charger_efficiency");
    bs.module = b.optional_string("module");
    s.battery = bs;
  }
  if (top.has("notes")) {
    const nlohmann::json& n = top.at("notes");
    if (!n.is_array()) top.fail("field 'notes'", "must be an array of strings, is ", describe(n));
    for (const auto& x : n) {
      if (!x.is_string()) top.fail("field 'notes'", "must hold strings only, has ", describe(x));
      s.notes.push_back(x.get<std::string>());
    }
  }

  // Parts each architecture needs, and parts it cannot use.
  const bool needs_engine = s.arch != architecture::battery_electric;
  const bool needs_electric = s.arch != architecture::conventional;
  const char* arch = to_string(s.arch);
  if (needs_engine && !s.engine) top.fail("required field 'engine'", "missing (architecture \"", arch, "\")");
  if (!needs_engine && s.engine) top.fail("field 'engine'", "not allowed for architecture \"", arch, "\"");
  for (const char* part : {"motor", "battery"}) {
    if (needs_electric && !top.has(part))
      top.fail(std::string("required field '") + part + "'", "missing (architecture \"", arch, "\")");
    if (!needs_electric && top.has(part))
      top.fail(std::string("field '") + part + "'", "not allowed for architecture \"", arch, "\"");
  }
  if (s.arch == architecture::power_split && top.has("gearbox"))
    top.fail("field 'gearbox'", "not allowed for architecture \"power_split\" (the planetary is the transmission)");
  if (s.gearbox_given) {
    const bool single = s.gearbox.kind == gearbox_kind::single_speed;
    if (s.arch == architecture::battery_electric && !single)
      top.fail("field 'gearbox.type'", "must be \"single_speed\" for architecture \"battery_electric\", is \"",
               to_string(s.gearbox.kind), "\"");
    if (s.arch != architecture::battery_electric && single)
      top.fail("field 'gearbox.type'", "\"single_speed\" is only for architecture \"battery_electric\"");
    if (single && s.gearbox.ratios.size() > 1)
      top.fail("field 'gearbox.ratios'", "a single_speed gearbox has one ratio, given ", s.gearbox.ratios.size());
    const bool cvt = s.gearbox.kind == gearbox_kind::cvt;
    if (cvt && s.arch != architecture::conventional)
      top.fail("field 'gearbox.type'", "\"cvt\" is only for architecture \"conventional\"");
    if (cvt && !s.gearbox.ratios.empty() && (s.gearbox.ratios.size() != 2 || !(s.gearbox.ratios[0] > s.gearbox.ratios[1])))
      top.fail("field 'gearbox.ratios'", "a cvt gives its lowest and highest ratio, [low gear, overdrive] with the "
               "first larger, given ", s.gearbox.ratios.size(), " values");
  }
  return s;
}

/// A vehicle file's JSON, as load_vehicle reads it (parse_vehicle then gives
/// the spec; the front ends' --set grids change the JSON first).
/// @throws data_error "FILE: cannot open file" or "FILE: not valid JSON: ...".
[[nodiscard]] inline nlohmann::json read_vehicle_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw data_error(hevsim::detail::concat(path, ": cannot open file"));
  reject_utf8_bom(in, path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw data_error(hevsim::detail::concat(path, ": not valid JSON: ", e.what()));
  }
}

/// Loads a vehicle file: read_vehicle_json, then parse_vehicle.
/// @throws data_error as parse_vehicle, or if the file cannot be read or is not JSON.
[[nodiscard]] inline vehicle::vehicle_spec load_vehicle(const std::string& path) {
  return parse_vehicle(read_vehicle_json(path), path);
}

}  // namespace hevsim::io
