#pragma once
/// @file
/// The energy ledger: named accounts for every place energy comes from,
/// goes to or is stored, so that each run can prove its balance
/// sources − sinks − Δstored ≈ 0.
#include <boost/hana/accessors.hpp>
#include <boost/hana/define_struct.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/fold_left.hpp>
#include <boost/hana/members.hpp>
#include <boost/hana/first.hpp>
#include <boost/hana/second.hpp>
#include <boost/hana/string.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace hevsim {

namespace detail {
/// Calls f(name, member) for every member of a Hana-defined struct.
template <class S, class F>
void for_each_member(S& s, F&& f) {
  boost::hana::for_each(boost::hana::accessors<std::remove_const_t<S>>(), [&](auto acc) {
    f(boost::hana::to<const char*>(boost::hana::first(acc)), boost::hana::second(acc)(s));
  });
}
/// Calls f(group, name, value) for every recorded signal of a step's
/// operating point: a Hana struct of numbers (group ""), or a composite that
/// provides `for_each_signal(f)` itself (a composed powertrain's point,
/// grouped by part).
template <class P, class F>
void for_each_signal(const P& p, F&& f) {
  if constexpr (requires { p.for_each_signal(f); }) {
    p.for_each_signal(f);
  } else {
    for_each_member(p, [&](const char* n, const auto& v) { f("", n, static_cast<double>(v)); });
  }
}
/// "group.name", or "name" for the ungrouped signals.
inline std::string signal_name(const char* group, const char* name) {
  return *group ? std::string(group) + "." + name : std::string(name);
}
template <class S>
double sum_members(const S& s) noexcept {
  return boost::hana::fold_left(boost::hana::members(s), 0.0, [](double a, double b) { return a + b; });
}
template <class S>
void add_scaled(S& into, const S& from, double k) noexcept {
  boost::hana::for_each(boost::hana::accessors<S>(), [&](auto acc) {
    boost::hana::second(acc)(into) += k * boost::hana::second(acc)(from);
  });
}
}  // namespace detail

/// Where energy enters the system. In a step output: W; in a ledger: J.
struct energy_sources {
  BOOST_HANA_DEFINE_STRUCT(energy_sources,
    (double, fuel),      ///< chemical energy of the fuel burnt (LHV)
    (double, unserved)   ///< demand the powertrain could not deliver (trace missed)
  );
};

/// Where energy leaves the system. In a step output: W; in a ledger: J.
struct energy_sinks {
  BOOST_HANA_DEFINE_STRUCT(energy_sinks,
    (double, aero),           ///< aerodynamic drag
    (double, rolling),        ///< rolling resistance
    (double, brakes),         ///< friction brakes
    (double, fuel_converter_loss),  ///< fuel power not delivered as shaft power (heat, friction)
    (double, clutch),         ///< clutch or torque-converter slip
    (double, gearbox),        ///< gearbox, belt or gear set
    (double, final_drive),    ///< final drive and differential
    (double, accessories),    ///< accessory load
    (double, machine_loss),   ///< electric machines driving or braking the shaft, and their inverters
    (double, generator_loss), ///< generator, alternator and rectifier
    (double, battery_loss)    ///< battery internal resistance
  );
};

/// Change of stored energy (positive = more stored). In a step output: W; in a ledger: J.
struct energy_storage {
  BOOST_HANA_DEFINE_STRUCT(energy_storage,
    (double, kinetic),    ///< m·a·V integrated with the run's acceleration scheme
    (double, potential),  ///< m·g·sinθ·V
    (double, battery)     ///< chemical energy into the battery (−I·Voc·dt)
  );
};

/// One set of accounts; per step in W (flows), per run in J (the ledger).
struct energy_accounts {
  energy_sources sources{};
  energy_sinks sinks{};
  energy_storage stored{};

  /// Adds `flows` (W) held for `dt_s` seconds.
  void add(const energy_accounts& flows, double dt_s) noexcept {
    detail::add_scaled(sources, flows.sources, dt_s);
    detail::add_scaled(sinks, flows.sinks, dt_s);
    detail::add_scaled(stored, flows.stored, dt_s);
  }
  [[nodiscard]] double total_sources() const noexcept { return detail::sum_members(sources); }
  [[nodiscard]] double total_sinks() const noexcept { return detail::sum_members(sinks); }
  [[nodiscard]] double total_stored() const noexcept { return detail::sum_members(stored); }
  /// sources − sinks − Δstored.
  [[nodiscard]] double residual() const noexcept { return total_sources() - total_sinks() - total_stored(); }
  /// |residual| relative to the largest of sources, sinks and |Δstored|
  /// (so that a run with no fuel, an EV, is judged on its own scale).
  [[nodiscard]] double relative_residual() const noexcept {
    const double scale = std::max({total_sources(), total_sinks(), std::abs(total_stored()), 1e-300});
    return std::abs(residual()) / scale;
  }
};

/// The per-run ledger, J.
using energy_ledger = energy_accounts;

}  // namespace hevsim
