#pragma once
/// @file
/// What a run does with a demand the vehicle cannot meet. simulate()'s own
/// policy is *limit and count*: every component holds its demand at its
/// limit, the step reports it in `step_events`, and `run_counters` adds up
/// steps, seconds, the worst excess and the energy involved, so the result
/// always shows them. `fail_on_limits` is the other policy: a recorder
/// wrapper that stops the run with `run_failed` at the first step that hits
/// one of a chosen set of limits, naming the time, the step, the limit and
/// its size.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>

namespace hevsim {

/// The limits a step can hit where the demand could not be met as asked.
enum class limit_kind : std::uint8_t {
  trace_missed,    ///< power not delivered to the wheels or loads, W
  engine_torque,   ///< demand above the engine's full-load torque, excess N·m
  motor_torque,    ///< demand beyond the motor's torque envelope, excess N·m
  battery_power,   ///< pack asked for more than it can deliver or accept (power or voltage limit), W
  soc,             ///< the step would have left the SoC window (shortfall W)
  engine_speed,    ///< engine outside its speed range
  mg1_speed,       ///< generator (MG1) beyond its speed limit
  mg2_speed,       ///< motor (MG2) beyond its speed limit
  cvt_ratio,       ///< the ratio policy wanted a ratio outside the CVT's range
  engine_map_edge, ///< engine look-up outside its map, held at the edge
  motor_map_edge,  ///< motor look-up outside its map (or a thesis fallback)
  cvt_map_edge,    ///< CVT look-up outside its map, held at the edge
  part_limit,      ///< a limit a part declared for itself (part_ledger.hpp), in its unit
};

inline constexpr std::size_t limit_kind_count = 13;

/// Name of a limit, as messages print it.
[[nodiscard]] constexpr const char* limit_name(limit_kind k) noexcept {
  constexpr const char* names[limit_kind_count] = {
      "trace missed",      "engine torque limit", "motor torque limit", "battery power limit",
      "SoC limit",         "engine speed limit",  "MG1 speed limit",    "MG2 speed limit",
      "CVT ratio limit",   "engine map edge",     "motor map edge",     "CVT map edge",
      "part limit"};
  return names[static_cast<std::size_t>(k)];
}

/// A set of limit kinds.
class limit_set {
 public:
  constexpr limit_set() noexcept = default;
  constexpr limit_set(std::initializer_list<limit_kind> kinds) noexcept {
    for (limit_kind k : kinds) bits_ |= bit(k);
  }
  /// Every kind.
  [[nodiscard]] static constexpr limit_set all() noexcept {
    limit_set s;
    s.bits_ = (1u << limit_kind_count) - 1u;
    return s;
  }
  /// Every kind where a demand was refused (all but the map edges, where
  /// the demand was met from data held at the edge).
  [[nodiscard]] static constexpr limit_set demands() noexcept {
    return all().without(limit_kind::engine_map_edge).without(limit_kind::motor_map_edge).without(limit_kind::cvt_map_edge);
  }
  [[nodiscard]] constexpr limit_set without(limit_kind k) const noexcept {
    limit_set s = *this;
    s.bits_ &= ~bit(k);
    return s;
  }
  [[nodiscard]] constexpr bool contains(limit_kind k) const noexcept { return (bits_ & bit(k)) != 0; }

 private:
  static constexpr std::uint32_t bit(limit_kind k) noexcept { return 1u << static_cast<unsigned>(k); }
  std::uint32_t bits_ = 0;
};

/// One limit a step hit and by how much (0 where the event has no size).
struct limit_hit {
  limit_kind kind;
  double size;       ///< in `unit`
  const char* unit;  ///< "W", "N·m" or "" (no size)
  const char* part_event = nullptr;  ///< part_limit: the event's name in its part's book
};

/// The first limit of `which` that a step hit, in limit_kind order, or none.
[[nodiscard]] constexpr std::optional<limit_hit> first_limit(const step_events& e,
                                                             limit_set which = limit_set::all()) noexcept {
  const std::pair<bool, limit_hit> checks[limit_kind_count] = {
      {e.unserved_W > 0.0, {limit_kind::trace_missed, e.unserved_W, "W"}},
      {e.engine_torque_limited, {limit_kind::engine_torque, e.engine_torque_excess_Nm, "N·m"}},
      {e.motor_torque_limited, {limit_kind::motor_torque, e.motor_torque_excess_Nm, "N·m"}},
      {e.battery_power_limited, {limit_kind::battery_power, e.battery_shortfall_W, "W"}},
      {e.soc_limited, {limit_kind::soc, e.battery_shortfall_W, "W"}},
      {e.engine_speed_violation, {limit_kind::engine_speed, 0.0, ""}},
      {e.mg1_speed_violation, {limit_kind::mg1_speed, 0.0, ""}},
      {e.mg2_speed_violation, {limit_kind::mg2_speed, 0.0, ""}},
      {e.cvt_ratio_limited, {limit_kind::cvt_ratio, 0.0, ""}},
      {e.engine_map_clamped, {limit_kind::engine_map_edge, 0.0, ""}},
      {e.motor_map_outside, {limit_kind::motor_map_edge, 0.0, ""}},
      {e.cvt_map_outside, {limit_kind::cvt_map_edge, 0.0, ""}},
  };
  for (const auto& [hit, what] : checks)
    if (hit && which.contains(what.kind)) return what;
  return std::nullopt;
}

/// A run stopped by `fail_on_limits`: where and which limit.
class run_failed : public std::runtime_error {
 public:
  run_failed(const drive_cycle& c, std::size_t step, limit_hit hit)
      : std::runtime_error(message(c, step, hit)), time_s_(c.dt_s * static_cast<double>(step)), step_(step), hit_(hit) {}

  [[nodiscard]] double time_s() const noexcept { return time_s_; }
  [[nodiscard]] std::size_t step() const noexcept { return step_; }
  [[nodiscard]] const limit_hit& hit() const noexcept { return hit_; }

 private:
  static std::string message(const drive_cycle& c, std::size_t step, const limit_hit& h) {
    const std::string size = *h.unit ? detail::concat(" by ", h.size, " ", h.unit) : std::string();
    const std::string part = h.part_event ? detail::concat(" '", h.part_event, "'") : std::string();
    return detail::concat("run failed: cycle '", c.name, "' at t = ", c.dt_s * static_cast<double>(step), " s (step ",
                          step, "): ", limit_name(h.kind), part, size);
  }
  double time_s_;
  std::size_t step_;
  limit_hit hit_;
};

/// The *fail the run* policy: a recorder that hands every step to `inner`
/// and then throws run_failed if the step hit a limit in `which`. Wrap a
/// recorder you keep by reference with `fail_on_limits<trace_recorder&>`.
template <class Recorder = no_recorder>
class fail_on_limits {
 public:
  explicit fail_on_limits(Recorder inner = Recorder{}, limit_set which = limit_set::demands())
      : inner_(std::forward<Recorder>(inner)), which_(which) {}

  void begin(const drive_cycle& c) { inner_.begin(c); }
  /// @throws run_failed at the first step with a limit in the set (after
  /// the inner recorder has seen that step).
  template <class Out>
  void record(const drive_cycle& c, std::size_t k, const Out& out) {
    inner_.record(c, k, out);
    if (const std::optional<limit_hit> hit = first_limit(out.events, which_)) throw run_failed(c, k, *hit);
    if constexpr (requires { detail::first_part_limit(out.parts, std::declval<double&>()); }) {
      double excess = 0.0;
      if (which_.contains(limit_kind::part_limit))
        if (const char* name = detail::first_part_limit(out.parts, excess))
          throw run_failed(c, k, limit_hit{limit_kind::part_limit, excess, "", name});
    }
  }
  void finish(const run_result& r) { inner_.finish(r); }

  [[nodiscard]] Recorder& inner() noexcept { return inner_; }
  [[nodiscard]] limit_set limits() const noexcept { return which_; }

 private:
  Recorder inner_;
  limit_set which_;
};

}  // namespace hevsim
