#pragma once
/// @file
/// Loading drive cycles from CSV: `time_s,speed_mps` with optional
/// `key_on` and `grade` columns, or a separate `time_s,key_on` file.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <optional>
#include <string>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>

namespace hevsim::io {

/// Options for load_cycle.
struct cycle_options {
  std::string name;                    ///< cycle name; default: file stem
  std::optional<std::string> key_on_file;  ///< a `time_s,key_on` file on the same time grid
  bool cold_start = false;             ///< the run starts with a cold engine
};

namespace detail {
inline std::string stem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = s.find_last_of('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

/// Checks the time column: starts at 0, increases, and sits on a uniform
/// grid t_k = k·dt (relative 1e-6); returns the step.
inline double uniform_step(const csv_table& t, int col) {
  using hevsim::detail::concat;
  if (t.rows.size() < 2) throw data_error(concat(t.path, ": needs at least 2 samples, has ", t.rows.size()));
  const double t0 = t.rows[0][col];
  if (t0 != 0.0)
    throw data_error(concat(t.path, ": line ", t.line_of_row[0], ": time_s must start at 0, starts at ", t0));
  const double dt = t.rows[1][col] - t0;
  for (std::size_t k = 1; k < t.rows.size(); ++k) {
    const double step = t.rows[k][col] - t.rows[k - 1][col];
    if (!(step > 0.0))
      throw data_error(concat(t.path, ": line ", t.line_of_row[k], ": time_s not increasing (", t.rows[k - 1][col],
                              " then ", t.rows[k][col], ")"));
    // k·dt can overflow to inf, and inf would pass the tolerance test.
    const double expected = static_cast<double>(k) * dt;
    if (!std::isfinite(expected) || !(std::abs(t.rows[k][col] - expected) <= 1e-6 * expected + 1e-9))
      throw data_error(concat(t.path, ": line ", t.line_of_row[k], ": time step not uniform: time_s = ",
                              t.rows[k][col], ", expected ", expected, " (step ", dt, " s)"));
  }
  return dt;
}

inline std::uint8_t key_value(const csv_table& t, std::size_t k, int col) {
  const double v = t.rows[k][col];
  if (v != 0.0 && v != 1.0)
    throw data_error(hevsim::detail::concat(t.path, ": line ", t.line_of_row[k], ": key_on must be 0 or 1, is ", v));
  return static_cast<std::uint8_t>(v);
}
}  // namespace detail

/// Reads a drive cycle from CSV text; `source` names it in messages and,
/// without `opt.name`, gives the cycle its name (the stem). Columns:
/// `time_s` (uniform, from 0, any step), `speed_mps` (>= 0), optional
/// `key_on` (0/1) and `grade` (rise/run); no others.
/// @throws data_error naming the source, line, column and value on any
/// problem: missing or unknown columns, non-numeric or non-finite fields,
/// ragged rows, a non-uniform or non-increasing time, negative speed, a
/// key-on file that does not match the cycle's time grid.
[[nodiscard]] inline drive_cycle load_cycle(std::istream& in, const std::string& source,
                                            const cycle_options& opt = {}) {
  using hevsim::detail::concat;
  const csv_table t = read_csv(in, source);
  const int ct = t.column("time_s"), cv = t.column("speed_mps");
  std::string header;
  for (const std::string& h : t.header) header += (header.empty() ? "" : ",") + h;
  if (ct < 0 || cv < 0)
    throw data_error(concat(source, ": line ", t.header_line, ": header must have columns time_s and speed_mps, is ",
                            detail::quoted(header)));
  for (const std::string& h : t.header)
    if (h != "time_s" && h != "speed_mps" && h != "key_on" && h != "grade")
      throw data_error(concat(source, ": line ", t.header_line, ": unknown column ", detail::quoted(h),
                              " (a cycle has time_s, speed_mps, key_on, grade)"));
  drive_cycle c;
  c.name = opt.name.empty() ? detail::stem(source) : opt.name;
  c.cold_start = opt.cold_start;
  c.dt_s = detail::uniform_step(t, ct);
  c.speed_mps.reserve(t.rows.size());
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const double v = t.rows[k][cv];
    if (v < 0.0) throw data_error(concat(source, ": line ", t.line_of_row[k], ": speed_mps must be >= 0, is ", v));
    c.speed_mps.push_back(v);
  }
  if (const int ck = t.column("key_on"); ck >= 0)
    for (std::size_t k = 0; k < t.rows.size(); ++k) c.key_on.push_back(detail::key_value(t, k, ck));
  if (const int cg = t.column("grade"); cg >= 0)
    for (const auto& r : t.rows) c.grade.push_back(r[cg]);
  if (opt.key_on_file) {
    if (!c.key_on.empty()) throw data_error(concat(source, ": has a key_on column and a key-on file was also given"));
    const csv_table kt = read_csv(*opt.key_on_file);
    const int kt_t = kt.column("time_s"), kt_k = kt.column("key_on");
    if (kt_t < 0 || kt_k < 0)
      throw data_error(concat(*opt.key_on_file, ": line ", kt.header_line, ": header must have columns time_s and key_on"));
    if (kt.rows.size() != t.rows.size())
      throw data_error(concat(*opt.key_on_file, ": ", kt.rows.size(), " samples, cycle ", source, " has ", t.rows.size()));
    for (std::size_t k = 0; k < kt.rows.size(); ++k) {
      if (std::abs(kt.rows[k][kt_t] - t.rows[k][ct]) > 1e-9)
        throw data_error(concat(*opt.key_on_file, ": line ", kt.line_of_row[k], ": time_s ", kt.rows[k][kt_t],
                                " does not match the cycle's ", t.rows[k][ct]));
      c.key_on.push_back(detail::key_value(kt, k, kt_k));
    }
  }
  c.validate();
  return c;
}

/// Loads a drive cycle from a CSV file (format: see the stream overload).
/// @throws data_error if the file cannot be opened, or as the stream overload.
[[nodiscard]] inline drive_cycle load_cycle(const std::string& path, const cycle_options& opt = {}) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw data_error(hevsim::detail::concat(path, ": cannot open file"));
  reject_utf8_bom(f, path);
  return load_cycle(f, path, opt);
}

}  // namespace hevsim::io
