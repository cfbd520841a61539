#pragma once
/// @file
/// Recorders: what simulate() keeps of each step. `no_recorder` keeps
/// nothing (totals only, the run's result); `summary_recorder` keeps the
/// range of every operating-point signal; `trace_recorder` keeps every step
/// and writes it as CSV. A step output provides `point` (a Hana struct of
/// doubles) and `flows` (energy_accounts).
#include <boost/hana/accessors.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/size.hpp>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/part_ledger.hpp>

namespace hevsim {

struct run_result;

/// Keeps nothing: a sweep that needs only totals pays nothing for traces.
struct no_recorder {
  void begin(const drive_cycle&) noexcept {}
  template <class Out>
  void record(const drive_cycle&, std::size_t, const Out&) noexcept {}
  void finish(const run_result&) noexcept {}
};

/// Minimum and maximum of every operating-point signal over the run
/// (the component operating ranges a reader checks against the limits).
struct summary_recorder {
  struct range {
    std::string name;
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
  };
  std::vector<range> ranges;

  void begin(const drive_cycle&) { ranges.clear(); }
  template <class Out>
  void record(const drive_cycle&, std::size_t, const Out& out) {
    if (ranges.empty())
      detail::for_each_signal(out.point, [&](const char* g, const char* name, double) {
        ranges.push_back({detail::signal_name(g, name)});
      });
    std::size_t i = 0;
    detail::for_each_signal(out.point, [&](const char*, const char*, double v) {
      ranges[i].min = std::min(ranges[i].min, v);
      ranges[i].max = std::max(ranges[i].max, v);
      ++i;
    });
  }
  void finish(const run_result&) noexcept {}
};

/// Every step: time, speed, the operating point and the energy flows.
/// Storage is reserved in begin(), so recording does not allocate per step.
struct trace_recorder {
  std::vector<std::string> columns;
  std::vector<double> values;  ///< row-major, columns.size() per step
  std::size_t rows = 0;

  void begin(const drive_cycle& c) {
    columns.clear();
    values.clear();
    rows = 0;
    reserve_ = c.size();
  }
  template <class Out>
  void record(const drive_cycle& c, std::size_t k, const Out& out) {
    if (columns.empty()) {
      columns = {"time_s", "speed_mps"};
      detail::for_each_signal(out.point, [&](const char* g, const char* n, double) {
        columns.push_back(detail::signal_name(g, n));
      });
      auto add = [&](const char* group, const auto& s) {
        detail::for_each_member(s, [&](const char* n, const auto&) { columns.push_back(std::string(group) + n + "_W"); });
      };
      add("source_", out.flows.sources);
      add("sink_", out.flows.sinks);
      add("stored_", out.flows.stored);
      if constexpr (requires { detail::for_each_part_account(out, [](const char*, const char*, double) {}); })
        detail::for_each_part_account(out, [&](const char* part, const char* n, double) {
          columns.push_back(std::string("part_") + part + "." + n + "_W");
        });
      values.reserve(reserve_ * columns.size());
    }
    values.push_back(c.dt_s * static_cast<double>(k));
    values.push_back(c.speed_mps[k]);
    auto push = [&](const char*, const auto& v) { values.push_back(static_cast<double>(v)); };
    detail::for_each_signal(out.point, [&](const char*, const char*, double v) { values.push_back(v); });
    detail::for_each_member(out.flows.sources, push);
    detail::for_each_member(out.flows.sinks, push);
    detail::for_each_member(out.flows.stored, push);
    if constexpr (requires { detail::for_each_part_account(out, [](const char*, const char*, double) {}); })
      detail::for_each_part_account(out, [&](const char*, const char*, double v) { values.push_back(v); });
    ++rows;
  }
  void finish(const run_result&) noexcept {}

  /// Value of column `name` at row `r`; NaN if there is no such column.
  [[nodiscard]] double at(std::size_t r, const std::string& name) const noexcept {
    for (std::size_t j = 0; j < columns.size(); ++j)
      if (columns[j] == name) return values[r * columns.size() + j];
    return std::numeric_limits<double>::quiet_NaN();
  }

  void write_csv(std::ostream& os) const {
    for (std::size_t j = 0; j < columns.size(); ++j) os << (j ? "," : "") << columns[j];
    os << '\n';
    os.precision(10);
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t j = 0; j < columns.size(); ++j) os << (j ? "," : "") << values[r * columns.size() + j];
      os << '\n';
    }
  }
  /// @throws data_error if the file cannot be written.
  void write_csv(const std::string& path) const {
    std::ofstream f(path);
    if (!f) throw data_error(detail::concat("trace_recorder: cannot write '", path, "'"));
    write_csv(f);
  }

 private:
  std::size_t reserve_ = 0;
};

}  // namespace hevsim
