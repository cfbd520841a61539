#pragma once
/// @file
/// `simple_planetary`: a single planetary gear set with three ports, sun,
/// carrier and ring (thesis §4.5). Speeds follow the Willis relation
/// Ns·ωs + Nr·ωr = (Ns + Nr)·ωc; in steady state a carrier torque Tc splits
/// into Ts = −Tc·Ns/(Ns + Nr) on the sun and Tr = −Tc·Nr/(Ns + Nr) on the
/// ring (torques the shafts put into the set; power into the set > 0).
/// Lossless by default (the thesis and ADVISOR); a mesh efficiency below 1
/// reduces the torque handed to the ring and the difference is the loss.
#include <cmath>

#include <hevsim/core/error.hpp>

namespace hevsim {

struct simple_planetary {
  int sun_teeth = 30;           ///< Ns; > 0
  int ring_teeth = 78;          ///< Nr; > Ns
  double mesh_efficiency = 1.0; ///< (0, 1]; carrier-to-ring torque efficiency

  /// @throws data_error if the tooth counts or efficiency are out of range.
  void validate() const {
    if (!(sun_teeth > 0 && ring_teeth > sun_teeth))
      throw data_error(detail::concat("simple_planetary: need 0 < sun teeth < ring teeth, have ", sun_teeth, " and ",
                                      ring_teeth));
    if (!(mesh_efficiency > 0.0 && mesh_efficiency <= 1.0))
      throw data_error(detail::concat("simple_planetary: mesh_efficiency outside (0, 1]: ", mesh_efficiency));
  }

  [[nodiscard]] constexpr double ns() const noexcept { return sun_teeth; }
  [[nodiscard]] constexpr double nr() const noexcept { return ring_teeth; }

  /// Sun speed from carrier and ring speeds (Willis), rad/s.
  [[nodiscard]] constexpr double sun_speed(double carrier, double ring) const noexcept {
    return ((ns() + nr()) * carrier - nr() * ring) / ns();
  }
  /// Carrier speed from sun and ring speeds, rad/s.
  [[nodiscard]] constexpr double carrier_speed(double sun, double ring) const noexcept {
    return (ns() * sun + nr() * ring) / (ns() + nr());
  }

  struct torques {
    double sun_Nm;   ///< Ts
    double ring_Nm;  ///< Tr
  };
  /// Steady torque split of a carrier torque.
  [[nodiscard]] constexpr torques split(double carrier_Nm) const noexcept {
    return {-carrier_Nm * ns() / (ns() + nr()), -carrier_Nm * nr() / (ns() + nr()) * mesh_efficiency};
  }
  /// Power lost in the set, W: the net power the three shafts put in,
  /// Ps + Pc + Pr (0 when lossless; (1 − η)·|Tr·ωr| of the lossless ring
  /// power otherwise).
  [[nodiscard]] constexpr double loss_W(double carrier_Nm, double carrier, double ring) const noexcept {
    const torques t = split(carrier_Nm);
    return t.sun_Nm * sun_speed(carrier, ring) + carrier_Nm * carrier + t.ring_Nm * ring;
  }
};

}  // namespace hevsim
