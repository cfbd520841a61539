#pragma once
/// @file
/// The builder's assumptions log: what `build_vehicle` took where the spec
/// gave nothing (or how it used what the spec gave), as records
/// {field, value, unit, rule} in the order the builder made them. The
/// builder appends to an `assumption_log`; `to_text` renders a record (or
/// the log) as the sentences `built_vehicle::assumptions` holds, so text is
/// made only where text is wanted, from the same record.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <hevsim/core/error.hpp>

namespace hevsim::vehicle {

namespace detail {
using hevsim::detail::concat;

/// v with 3 significant digits, never in exponent form (6000, not 6e+03).
[[nodiscard]] inline std::string fmt(double v) {
  std::ostringstream os;
  if (std::abs(v) >= 1000.0)
    os << std::fixed << std::setprecision(0) << v;
  else
    os << std::setprecision(3) << v;
  return os.str();
}
}  // namespace detail

/// One thing the builder assumed, or one rule it applied to a value the spec
/// gave. Its text is `what`, the value and its unit, then the rule, joined
/// as `rule_join` says ("final drive: efficiency 0.97 (planetary lossless)").
struct assumption {
  /// How the rule follows the value in the text.
  enum class join {
    parentheses,  ///< "what value unit (rule)"
    space,        ///< "what value unit rule"
    comma,        ///< "what value unit, rule"
  };
  /// A scale factor k applied to a reference map or module, written "xk".
  struct factor {
    double k;
  };
  /// What it fills in: the spec's dotted field where there is one
  /// ("final_drive.ratio", "battery.nominal_voltage_V"), else the built
  /// quantity ("warm_up", "gearbox.losses", "control").
  std::string field;
  /// The quantity in the text's words: "final drive: ratio", "accessories:".
  std::string what;
  /// The value: none, a number or a scale factor (written with 3
  /// significant digits, `detail::fmt`; the number itself is kept
  /// unrounded), or a text (a file, a gearbox type, a list of ratios).
  std::variant<std::monostate, double, factor, std::string> value{};
  /// The value's unit ("kW", "rpm", "V"); empty for a ratio, a share or a text.
  std::string unit{};
  /// Why: the rule applied or the source, with the further values it names;
  /// may be empty.
  std::string rule{};
  join rule_join = join::parentheses;
};

/// The record as one sentence.
[[nodiscard]] inline std::string to_text(const assumption& a) {
  std::string t = a.what;
  if (const double* x = std::get_if<double>(&a.value)) {
    t += " " + detail::fmt(*x);
  } else if (const assumption::factor* f = std::get_if<assumption::factor>(&a.value)) {
    t += " x" + detail::fmt(f->k);
  } else if (const std::string* s = std::get_if<std::string>(&a.value)) {
    if (!s->empty()) t += " " + *s;
  }
  if (!a.unit.empty()) t += " " + a.unit;
  if (!a.rule.empty()) {
    switch (a.rule_join) {
      case assumption::join::parentheses: t += " (" + a.rule + ")"; break;
      case assumption::join::space: t += " " + a.rule; break;
      case assumption::join::comma: t += ", " + a.rule; break;
    }
  }
  return t;
}

/// What one build assumed, in the order it did.
struct assumption_log {
  std::vector<assumption> records;

  /// Appends a record.
  void add(assumption a) { records.push_back(std::move(a)); }
  /// Appends the default taken for a field the spec leaves out:
  /// "what value unit (not in the spec)".
  void add_default(std::string field, std::string what, double value, std::string unit) {
    add({.field = std::move(field),
         .what = std::move(what),
         .value = value,
         .unit = std::move(unit),
         .rule = "not in the spec"});
  }
};

/// The log as sentences, one per record, in order.
[[nodiscard]] inline std::vector<std::string> to_text(const assumption_log& log) {
  std::vector<std::string> out;
  out.reserve(log.records.size());
  for (const assumption& a : log.records) out.push_back(to_text(a));
  return out;
}

}  // namespace hevsim::vehicle
