#pragma once
/// @file
/// An electric machine's torque envelope at one speed, and the one way the
/// parts and shift policies ask a machine for it.
#include <concepts>

namespace hevsim {

/// A machine's intermittent torque limits at one speed, N·m.
struct torque_envelope {
  double min_Nm;  ///< generating limit (<= 0)
  double max_Nm;  ///< motoring limit (> 0)
};

/// A machine's envelope at a speed: its own envelope() where it has one
/// (map_motor finds both limits with one search of their speed axis),
/// otherwise min_torque and max_torque, so a machine type needs only those.
template <class M>
[[nodiscard]] torque_envelope envelope_of(const M& m, double speed_rad_s) noexcept {
  if constexpr (requires {
                  { m.envelope(speed_rad_s) } noexcept -> std::same_as<torque_envelope>;
                })
    return m.envelope(speed_rad_s);
  else
    return {m.min_torque(speed_rad_s), m.max_torque(speed_rad_s)};
}

}  // namespace hevsim
