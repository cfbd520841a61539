#pragma once
/// @file
/// What the thesis's hybrid powertrain class templates (series, parallel, power
/// split) share: their parameters, engine and battery, the accessors and
/// checks that go with them, and `with_initial_soc` for SoC correction.
#include <string>
#include <utility>

#include <hevsim/core/error.hpp>
#include <hevsim/core/results.hpp>

namespace hevsim::detail {

/// `Derived` is the powertrain (CRTP). `Params` has vehicle_id, body,
/// accessory_W, common (with initial_soc), controller, rules and
/// cold_start; each powertrain adds its own members to it.
template <class Derived, class Params, class Engine, class B, class Rules>
class hybrid_base {
 public:
  using params = Params;

  template <class State>
  [[nodiscard]] double state_of_charge(const State& s) const noexcept {
    return s.battery.soc;
  }
  [[nodiscard]] reporting_units conventions() const noexcept { return Rules::conventions; }
  [[nodiscard]] const std::string& vehicle_id() const noexcept { return p_.vehicle_id; }
  [[nodiscard]] std::string variant_name() const { return Rules::name; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine_.fuel_J_per_L(); }

  [[nodiscard]] const auto& body() const noexcept { return p_.body; }
  [[nodiscard]] const auto& common() const noexcept { return p_.common; }
  [[nodiscard]] const Engine& engine() const noexcept { return engine_; }
  [[nodiscard]] const B& battery() const noexcept { return battery_; }
  [[nodiscard]] const auto& controller() const noexcept { return p_.controller; }
  [[nodiscard]] const auto& cold_start() const noexcept { return p_.cold_start; }
  [[nodiscard]] double accessory_W() const noexcept { return p_.accessory_W; }

  /// A copy that starts from another SoC (the runs of an SoC correction).
  [[nodiscard]] Derived with_initial_soc(double soc) const {
    Derived copy = static_cast<const Derived&>(*this);
    static_cast<hybrid_base&>(copy).p_.common.initial_soc = soc;
    return copy;
  }

 protected:
  /// @throws data_error if the body, the accessory load or the initial SoC is out of range.
  hybrid_base(Params p, Engine engine, B battery, const char* kind)
      : p_(std::move(p)), engine_(std::move(engine)), battery_(std::move(battery)), kind_(kind) {
    p_.body.validate();
    need(p_.accessory_W >= 0.0, "accessory_W", p_.accessory_W);
    need(p_.common.initial_soc >= 0.0 && p_.common.initial_soc <= 1.0, "initial_soc", p_.common.initial_soc);
  }

  /// @throws data_error naming the powertrain, vehicle, field and value unless `ok`.
  void need(bool ok, const char* field, double value) const {
    if (!ok)
      throw data_error(concat(kind_, " '", p_.vehicle_id, "': ", field, " out of range (", value, ")"));
  }

  Params p_;
  Engine engine_;
  B battery_;
  const char* kind_;
};

}  // namespace hevsim::detail
