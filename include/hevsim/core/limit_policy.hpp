#pragma once
/// @file
/// What a run does with a demand the vehicle cannot meet. simulate()'s own
/// policy is *limit and count*: every component holds its demand at its
/// limit, the step reports it (the vehicle's own limits in `step_events`,
/// a component's in its part's book), and the counters add up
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
#include <type_traits>
#include <utility>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/results.hpp>

namespace hevsim {

/// The limits a step can hit where the demand could not be met as asked:
/// the vehicle's own (the trace, the storage), and those its parts declare
/// (core/part_ledger.hpp: a component's torque, speed or ratio limit, a
/// look-up held at its map's edge), named by the part.
enum class limit_kind : std::uint8_t {
  trace_missed,    ///< power not delivered to the wheels or loads, W
  battery_power,   ///< the storage asked for more than it can deliver or accept (power or voltage limit), W
  soc,             ///< the step would have left the SoC window (shortfall W)
  part_limit,      ///< a demand a part refused (its `part_limit` event), in the part's unit
  part_edge,       ///< a part's look-up held at its data's edge (its `part_edge` event)
};

inline constexpr std::size_t limit_kind_count = 5;

/// Name of a limit, as messages print it (a part's own limit adds its name).
[[nodiscard]] constexpr const char* limit_name(limit_kind k) noexcept {
  constexpr const char* names[limit_kind_count] = {"trace missed", "battery power limit", "SoC limit", "part limit",
                                                   "map edge"};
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
  [[nodiscard]] static constexpr limit_set demands() noexcept { return all().without(limit_kind::part_edge); }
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
  double size;       ///< in `unit` (a part's limit: in the unit its book documents)
  const char* unit;  ///< "W", or "" (no size, or a part's own unit)
  std::string part_event{};  ///< part_limit, part_edge: "<part>.<event>"
};

/// The first of the vehicle's own limits in `which` that a step hit, in limit_kind order, or none.
[[nodiscard]] inline std::optional<limit_hit> first_limit(const step_events& e, limit_set which = limit_set::all()) {
  if (e.unserved_W > 0.0 && which.contains(limit_kind::trace_missed))
    return limit_hit{limit_kind::trace_missed, e.unserved_W, "W"};
  if (e.battery_power_limited && which.contains(limit_kind::battery_power))
    return limit_hit{limit_kind::battery_power, e.battery_shortfall_W, "W"};
  if (e.soc_limited && which.contains(limit_kind::soc)) return limit_hit{limit_kind::soc, e.battery_shortfall_W, "W"};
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
    // A part's own limit is sized in the unit its book documents.
    const std::string size = *h.unit                                 ? detail::concat(" by ", h.size, " ", h.unit)
                             : !h.part_event.empty() && h.size != 0.0 ? detail::concat(" by ", h.size)
                                                                      : std::string();
    const std::string part = h.part_event.empty() ? std::string() : detail::concat(" '", h.part_event, "'");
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
    if constexpr (requires { out.parts; Out::part_book_names(); }) {
      // Allocation-free unless a part's event fires.
      auto part_event = [&](auto kind, limit_kind lk) {
        constexpr event_kind K = decltype(kind)::value;
        if (which_.contains(lk) && detail::any_part_event<K>(out.parts)) {
          double excess = 0.0;
          std::string name = detail::first_part_event<K>(out.parts, Out::part_book_names(), excess);
          throw run_failed(c, k, limit_hit{lk, excess, "", std::move(name)});
        }
      };
      part_event(std::integral_constant<event_kind, event_kind::limit>{}, limit_kind::part_limit);
      part_event(std::integral_constant<event_kind, event_kind::edge>{}, limit_kind::part_edge);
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
