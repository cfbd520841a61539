#pragma once
/// @file
/// An electric machine as the drive at the end of a shaft chain (series
/// hybrid, battery EV, fuel-cell car): it meets the shaft demand within its
/// torque envelope and draws (or returns) the electrical power on the bus.
#include <boost/hana/define_struct.hpp>

#include <utility>

#include <hevsim/components/map_motor.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// What an electric machine can do at this step's shaft demand: the
/// operating point within its envelope, and what the envelope cut off.
struct machine_preview {
  double speed_rad_s = 0.0;
  double demand_W = 0.0;          ///< power asked at the shaft
  double torque_Nm = 0.0;         ///< within the envelope
  motor_point point{0, 0, 0, 0, false, false};
  double excess_Nm = 0.0;         ///< demand beyond the envelope, N·m
  double missed_W = 0.0;          ///< driving demand not delivered, W
  double braked_W = 0.0;          ///< braking demand the machine could not absorb, W
  [[nodiscard]] double bus_W() const noexcept { return point.electrical_W; }
};

/// The machine shares the MachineModel concept of map_motor: run(ω, T),
/// max_torque(ω), min_torque(ω).
template <class M>
concept ElectricMachineModel = requires(const M& m, double w, double t) {
  { m.run(w, t) } noexcept -> std::same_as<motor_point>;
  { m.max_torque(w) } noexcept -> std::convertible_to<double>;
  { m.min_torque(w) } noexcept -> std::convertible_to<double>;
};

template <ElectricMachineModel M = map_motor>
struct electric_machine {
  static constexpr const char* name = "motor";

  M machine;

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, speed_rad_s),
      (double, torque_Nm),
      (double, electrical_W),
      (double, efficiency)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_limit, torque_limit),  ///< a torque asked beyond its envelope; excess N·m
      (part_edge, map_edge)        ///< its efficiency look-up outside the map
    );
  };

  /// The machine whose map a shift policy consults.
  [[nodiscard]] const M& mover() const noexcept { return machine; }

  /// Limits phase: the torque envelope at the demanded speed. Beyond it the
  /// machine delivers its limit; `solve` leaves the rest at the wheels.
  [[nodiscard]] machine_preview preview(const step_context& ctx, const shaft& in) const noexcept {
    machine_preview v;
    if (!ctx.moving) return v;
    v.speed_rad_s = in.speed_rad_s;
    v.demand_W = in.power_W;
    v.torque_Nm = in.power_W / in.speed_rad_s;
    const auto [t_lo, t_hi] = envelope_of(machine, v.speed_rad_s);
    if (v.torque_Nm > t_hi) {
      v.excess_Nm = v.torque_Nm - t_hi;
      v.missed_W = (v.torque_Nm - t_hi) * v.speed_rad_s;
      v.torque_Nm = t_hi;
    } else if (v.torque_Nm < t_lo) {
      v.excess_Nm = t_lo - v.torque_Nm;
      v.braked_W = (t_lo - v.torque_Nm) * v.speed_rad_s;
      v.torque_Nm = t_lo;
    }
    v.point = machine.run(v.speed_rad_s, v.torque_Nm);
    return v;
  }

  /// Solve phase: books the operating point; returns the power drawn from
  /// the bus (W, < 0 when generating). A demand beyond the envelope is met
  /// at the envelope: the chain carries only that, and what the wheels
  /// asked beyond it is not delivered (driving) or braked (braking) there.
  template <class Driveline>
  double solve(const step_context& ctx, no_state&, const machine_preview& first, const source_command&, Driveline& dl,
               part_io<electric_machine> io) const noexcept {
    auto& b = io.book;
    machine_preview v = first;
    if (first.excess_Nm > 0.0) {
      io.own.torque_limit.raise(first.excess_Nm);
      const double achievable = first.torque_Nm * first.speed_rad_s;
      if (achievable * first.demand_W > 0.0)
        v = preview(ctx, limit_at_wheels(dl, {first.speed_rad_s, first.demand_W}, achievable, b));
      // Round-off (or a limit of the other sign) can leave a sliver beyond the envelope: booked at the shaft.
    }
    io.own.map_edge.raise_if(v.point.outside_map);
    b.flows.sources.unserved += v.missed_W;
    b.flows.sinks.brakes += v.braked_W;
    const double loss = v.point.electrical_W - v.point.mechanical_W;
    HEVSIM_LOSS(loss, v.point.mechanical_W);
    b.flows.sinks.machine_loss += loss;
    b.machine_electrical_W += v.point.electrical_W;
    io.signals.speed_rad_s = v.speed_rad_s;
    io.signals.torque_Nm = v.torque_Nm;
    io.signals.electrical_W = v.point.electrical_W;
    io.signals.efficiency = v.point.efficiency;
    return v.point.electrical_W;
  }
};

}  // namespace hevsim::parts
