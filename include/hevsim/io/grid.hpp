#pragma once
/// @file
/// `--set` grids over a vehicle file, as the `hevsim sweep` command line and
/// the Python module's `hevsim.grid` expand them:
/// `parse_set("road_load.C_lbf_per_mph2=0.01:0.02:3")`, values "a:b:n" (n
/// evenly spaced from a to b, both included), "v" or "v1,v2,..."; `parse_sets`
/// (several, no path twice); `grid_size`/`grid_point` walk the full factorial
/// (first axis slowest); `set_json_field` writes one value at a dotted path
/// ("engine.rated_power_kW", "gearbox.ratios[0]") that must already exist;
/// `for_each_grid_spec` gives every point's JSON and its name for messages.
///
/// Every error is a `data_error` naming the option or file, the field and the value.
#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <utility>
#include <string>
#include <system_error>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim::io {

// ---------------------------------------------------------------------------
// --set grids
// ---------------------------------------------------------------------------

/// Most values one "a:b:n" axis may have (a typing error such as 1200:1800:1300
/// would otherwise start a sweep of days).
inline constexpr std::size_t max_axis_values = 100000;

/// One --set axis: a dotted path into the vehicle JSON and its values.
struct grid_axis {
  std::string path;                   ///< "road_load.C_lbf_per_mph2", "gearbox.ratios[0]"
  std::vector<nlohmann::json> values; ///< numbers, strings or booleans, in the order given
};

namespace cli_detail {
/// The whole of `s` as a finite double, or nothing.
[[nodiscard]] inline std::optional<double> to_number(const std::string& s) {
  double v = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  const auto [end, ec] = std::from_chars(first, last, v);
  if (s.empty() || ec != std::errc{} || end != last || !std::isfinite(v)) return std::nullopt;
  return v;
}
/// Where a string stops being UTF-8: the first byte of the broken sequence
/// (`sequence`; everything before it is UTF-8) and the byte at fault
/// (`byte`, == the string's size for a sequence cut short at its end).
struct utf8_error {
  std::size_t sequence = 0, byte = 0;
};
/// The first place where `s` is not well-formed UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), or nothing if it is. A
/// --set value becomes a JSON string, which must be UTF-8.
[[nodiscard]] inline std::optional<utf8_error> invalid_utf8(const std::string& s) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = byte(i);
    std::size_t n = 0;                   // continuation bytes
    unsigned char lo = 0x80, hi = 0xBF;  // range of the first continuation byte
    if (c < 0x80) n = 0;
    else if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c == 0xE0) n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) n = 2;
    else if (c == 0xED) n = 2, hi = 0x9F;  // not U+D800..U+DFFF
    else if (c >= 0xEE && c <= 0xEF) n = 2;
    else if (c == 0xF0) n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 3;
    else if (c == 0xF4) n = 3, hi = 0x8F;  // not above U+10FFFF
    else return utf8_error{i, i};
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return utf8_error{i, i + k};
      const unsigned char b = byte(i + k);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return utf8_error{i, i + k};
    }
    i += n + 1;
  }
  return std::nullopt;
}
/// The whole of `s` as a count >= 1, or nothing.
[[nodiscard]] inline std::optional<std::size_t> to_count(const std::string& s) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || n < 1) return std::nullopt;
  return n;
}
/// A list item: a number if it reads as one, true/false, else the text as a string.
[[nodiscard]] inline nlohmann::json to_value(const std::string& item) {
  if (const auto v = to_number(item)) return *v;
  if (item == "true") return true;
  if (item == "false") return false;
  return item;
}
/// `v` as the shortest text that reads back as the same double; "inf",
/// "-inf" or "nan" as such.
[[nodiscard]] inline std::string shortest_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
[[nodiscard]] inline const char* type_name(const nlohmann::json& v) {
  return v.is_number() ? "a number" : v.is_string() ? "a string" : v.is_boolean() ? "a boolean" : v.type_name();
}
}  // namespace cli_detail

/// The values of one --set: "a:b:n" (n >= 1 numbers evenly spaced from a to
/// b, both ends included; n = 1 needs a = b), "v", or "v1,v2,...". List items
/// that read as numbers are numbers, "true"/"false" booleans, anything else a
/// string. `option` names the --set in messages.
/// @throws data_error naming `option` and the text on an empty value or item,
/// a range whose ends are not numbers, whose count is not an integer in
/// [1, max_axis_values], or n = 1 with a != b.
[[nodiscard]] inline std::vector<nlohmann::json> parse_grid_values(const std::string& option,
                                                                   const std::string& text) {
  using hevsim::detail::concat;
  if (text.empty()) throw data_error(concat(option, ": no value after '='"));
  std::vector<nlohmann::json> out;
  if (text.find(':') != std::string::npos) {
    const auto c1 = text.find(':'), c2 = text.find(':', c1 + 1);
    if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
      throw data_error(concat(option, ": range '", text, "' must be FROM:TO:COUNT"));
    const std::string a = text.substr(0, c1), b = text.substr(c1 + 1, c2 - c1 - 1), n = text.substr(c2 + 1);
    const auto from = cli_detail::to_number(a), to = cli_detail::to_number(b);
    if (!from) throw data_error(concat(option, ": range '", text, "': FROM '", a, "' is not a finite number"));
    if (!to) throw data_error(concat(option, ": range '", text, "': TO '", b, "' is not a finite number"));
    const auto count = cli_detail::to_count(n);
    if (!count || *count > max_axis_values)
      throw data_error(concat(option, ": range '", text, "': COUNT '", n, "' must be an integer from 1 to ",
                              max_axis_values));
    if (*count == 1) {
      if (*from != *to)
        throw data_error(concat(option, ": range '", text, "': COUNT 1 needs FROM = TO (which end was meant?)"));
      out.emplace_back(*from);
      return out;
    }
    // a + (b − a)·k/(n − 1), the last one b exactly (no drift past the end).
    for (std::size_t k = 0; k + 1 < *count; ++k)
      out.emplace_back(*from + (*to - *from) * static_cast<double>(k) / static_cast<double>(*count - 1));
    out.emplace_back(*to);
    return out;
  }
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw data_error(concat(option, ": empty item in '", text, "'"));
    out.push_back(cli_detail::to_value(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

/// One --set argument, "PATH=VALUES" (VALUES as parse_grid_values).
/// @throws data_error naming the argument if it is not UTF-8 (it goes into
/// JSON), if there is no '=' or no path, or as parse_grid_values.
[[nodiscard]] inline grid_axis parse_set(const std::string& arg) {
  if (const auto bad = cli_detail::invalid_utf8(arg)) {
    // Only the part before the broken sequence: the message may end up in JSON.
    char hex[8] = "end";
    if (bad->byte < arg.size()) std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(arg[bad->byte]));
    throw data_error(hevsim::detail::concat("--set '", arg.substr(0, bad->sequence), "...': not valid UTF-8 at byte ",
                                            bad->byte, " (", hex, "); a value goes into the vehicle's JSON, which is UTF-8"));
  }
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw data_error(hevsim::detail::concat("--set '", arg, "': must be FIELD=VALUES (e.g. test_mass_kg=1200:1800:13)"));
  grid_axis a;
  a.path = arg.substr(0, eq);
  a.values = parse_grid_values("--set " + a.path, arg.substr(eq + 1));
  return a;
}

/// The --set arguments `args`, in order (parse_set each).
/// @throws data_error as parse_set, or naming the path if two give the same
/// path (the second would silently win, or double the grid with a repeat).
[[nodiscard]] inline std::vector<grid_axis> parse_sets(const std::vector<std::string>& args) {
  std::vector<grid_axis> out;
  for (const auto& arg : args) {
    grid_axis a = parse_set(arg);
    for (const auto& b : out)
      if (b.path == a.path)
        throw data_error(hevsim::detail::concat("--set ", a.path, ": given twice (each field may be set once)"));
    out.push_back(std::move(a));
  }
  return out;
}

/// Most points a grid may have (each is a build and a run per cycle: a
/// million take hours on a few cores).
inline constexpr std::size_t max_grid_points = 1000000;

/// Number of points of the full factorial over `axes` (1 for no axes).
/// @throws data_error if it is more than max_grid_points.
[[nodiscard]] inline std::size_t grid_size(const std::vector<grid_axis>& axes) {
  std::size_t n = 1;
  std::string sizes;
  for (const auto& a : axes) {
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(a.values.size());
    // n <= max_grid_points before each product, so no list that fits in memory overflows it.
    n *= a.values.size();
    if (n > max_grid_points)
      throw data_error(hevsim::detail::concat("--set: the grid has more than ", max_grid_points, " points (", sizes,
                                              " values so far)"));
  }
  return n;
}

/// The values of point `i` of the full factorial, one per axis: the first
/// axis varies slowest, the last fastest (as nested loops in --set order).
/// @pre i < grid_size(axes).
[[nodiscard]] inline std::vector<nlohmann::json> grid_point(const std::vector<grid_axis>& axes, std::size_t i) {
  std::vector<nlohmann::json> out(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const std::size_t n = axes[k].values.size();
    out[k] = axes[k].values[i % n];
    i /= n;
  }
  return out;
}

namespace cli_detail {
/// One step of a dotted path: a field name or an array index.
struct path_step {
  bool is_index = false;
  std::string key;
  std::size_t index = 0;
};

template <class... Parts>
[[noreturn]] void path_error(const std::string& file, const std::string& option, const std::string& path,
                             const Parts&... parts) {
  throw data_error(hevsim::detail::concat(file, ": ", option, " ", path, ": ", parts...));
}

/// "a.b[2].c" → a, b, [2], c.
/// @throws data_error (through path_error) on an empty name, a stray '.', or a bad index.
[[nodiscard]] inline std::vector<path_step> split_path(const std::string& file, const std::string& option,
                                                       const std::string& path) {
  std::vector<path_step> out;
  if (path.empty()) path_error(file, option, path, "empty field path");
  std::size_t p = 0;
  while (p < path.size()) {
    if (path[p] == '[') {
      const auto close = path.find(']', p);
      if (close == std::string::npos) path_error(file, option, path, "'[' without ']'");
      const std::string text = path.substr(p + 1, close - p - 1);
      path_step s;
      s.is_index = true;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s.index);
      if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
        path_error(file, option, path, "index '", text, "' is not a non-negative integer");
      out.push_back(s);
      p = close + 1;
      if (p < path.size() && path[p] != '.' && path[p] != '[')
        path_error(file, option, path, "'.' or '[' expected after ']'");
    } else {
      const auto stop = path.find_first_of(".[", p);
      path_step s;
      s.key = path.substr(p, stop == std::string::npos ? std::string::npos : stop - p);
      if (s.key.empty()) path_error(file, option, path, "empty field name at character ", p + 1);
      out.push_back(s);
      p = stop == std::string::npos ? path.size() : stop;
    }
    if (p < path.size() && path[p] == '.') {
      ++p;
      if (p == path.size()) path_error(file, option, path, "ends with '.'");
      if (path[p] == '.' || path[p] == '[') path_error(file, option, path, "empty field name at character ", p + 1);
    }
  }
  return out;
}
}  // namespace cli_detail

/// Sets the value at `path` ("a.b", "a.b[2]", "a[0].b") in `j`, which must
/// already hold a value of the same kind there (number, string or boolean):
/// a grid changes a vehicle file, it does not add fields. `file` and
/// `option` name the file and the --set in messages.
/// @throws data_error naming the file, the path and the missing field, the
/// index out of range, or the value and the kind the file has there.
inline void set_json_field(nlohmann::json& j, const std::string& path, const nlohmann::json& value,
                           const std::string& file, const std::string& option = "--set") {
  using cli_detail::path_error;
  nlohmann::json* at = &j;
  std::string walked;  // the part of the path resolved so far, for messages
  for (const auto& s : cli_detail::split_path(file, option, path)) {
    const std::string where = walked.empty() ? std::string("the file's top level") : "'" + walked + "'";
    if (s.is_index) {
      if (!at->is_array()) path_error(file, option, path, where, " is not an array");
      if (s.index >= at->size()) path_error(file, option, path, "no element [", s.index, "]: ", where, " has ", at->size());
      at = &(*at)[s.index];
      walked += "[" + std::to_string(s.index) + "]";
      continue;
    }
    if (!at->is_object()) path_error(file, option, path, where, " is not an object");
    if (!at->contains(s.key)) {
      std::string fields;
      for (auto it = at->begin(); it != at->end(); ++it) fields += (fields.empty() ? "" : ", ") + it.key();
      path_error(file, option, path, "no field '", s.key, "' in ", where, " (fields there: ", fields, ")");
    }
    at = &(*at)[s.key];
    walked += (walked.empty() ? "" : ".") + s.key;
  }
  if (at->is_object() || at->is_array())
    path_error(file, option, path, "is ", at->is_object() ? "an object" : "an array",
               " in the file; --set sets numbers, strings or booleans");
  const bool same_kind = (at->is_number() && value.is_number()) || (at->is_string() && value.is_string()) ||
                         (at->is_boolean() && value.is_boolean());
  if (!same_kind)
    path_error(file, option, path, "value ", value.dump(), " is ", cli_detail::type_name(value), ", the file has ",
               cli_detail::type_name(*at), " there (", at->dump(), ")");
  *at = value;
}

/// A grid value as text for a point's name: numbers as
/// cli_detail::shortest_number, strings as they are, booleans as JSON.
[[nodiscard]] inline std::string grid_value_text(const nlohmann::json& v) {
  if (v.is_number()) return cli_detail::shortest_number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

/// Calls `f(i, values, json, name)` for every point i of the full factorial
/// over `axes` (in grid_point order): `values` the point's values (one per
/// axis), `json` a copy of `base` with them set (set_json_field), `name`
/// `file` followed by " [path=value, ...]" (just `file` without axes), for
/// the loader's messages. One point at a time, so that a large grid is not
/// held as JSON.
/// @throws data_error as grid_size and set_json_field; whatever `f` throws.
template <class F>
void for_each_grid_spec(const nlohmann::json& base, const std::vector<grid_axis>& axes, const std::string& file,
                        F&& f) {
  const std::size_t n = grid_size(axes);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<nlohmann::json> values = grid_point(axes, i);
    nlohmann::json j = base;
    std::string point;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      set_json_field(j, axes[k].path, values[k], file);
      point += (point.empty() ? "" : ", ") + axes[k].path + "=" + grid_value_text(values[k]);
    }
    f(i, values, j, point.empty() ? file : file + " [" + point + "]");
  }
}

}  // namespace hevsim::io
