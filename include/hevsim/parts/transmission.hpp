#pragma once
/// @file
/// Shaft parts between the wheels and the drive: a stepped gearbox with its
/// final drive and shift policy, and a lossless fixed ratio (a reduction
/// gear between a machine and the gearbox input).
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <optional>
#include <utility>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/torque_converter.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// The gear `shift` picks for the wheel-side demand `out`, noted in `s`
/// (and its shift counted in `ev`, the part's book). The schedule sees the drive's machine and the
/// load the drive hangs on its own shaft (a conventional car's accessories).
template <Gearbox G, class Shift, class DriveT>
std::size_t select_gear(const G& gearbox, const Shift& shift, const step_context& ctx, gear_state& s,
                        const shaft& out, const DriveT& drive, const shift_events& ev) noexcept {
  std::size_t g = 1;
  if (ctx.moving) {
    double shaft_load_W = 0.0;
    if constexpr (requires { drive.shaft_load_W(ctx); }) shaft_load_W = drive.shaft_load_W(ctx);
    g = shift.select(gearbox, drive.mover(),
                     shift_query{s.gear, out.speed_rad_s, out.power_W, shaft_load_W, s.since_shift_s, ctx.k});
  }
  note_gear(s, g, ctx.dt_s, ev);
  return g;
}

/// A gearbox stage's flow: its input shaft and the two stages' losses.
struct gear_flow {
  shaft in;
  double final_drive_loss_W;
  double gearbox_loss_W;
};

/// Carries `out` through the final drive and gear g: dividing by each
/// efficiency toward the wheels and multiplying when power flows back; a
/// gearbox with a drag torque (spin_mesh_gearbox) adds its drag.
template <Gearbox G>
[[nodiscard]] gear_flow gearbox_flow(const G& gearbox, std::size_t g, const shaft& out) noexcept {
  const double w_in = gearbox.input_speed(g, out.speed_rad_s);
  const double eta_fd = gearbox.final_drive_efficiency;
  const double p = out.power_W;
  const double fd_in = p >= 0.0 ? p / eta_fd : p * eta_fd;
  double gb_in;
  if constexpr (requires { gearbox.input_power_W(g, w_in, fd_in); }) {
    gb_in = gearbox.input_power_W(g, w_in, fd_in);
  } else {
    const double eta_g = gearbox.gear_efficiency(g, w_in);
    gb_in = p >= 0.0 ? fd_in / eta_g : fd_in * eta_g;
  }
  return {{w_in, gb_in}, fd_in - p, gb_in - fd_in};
}

/// A stepped gearbox and its final drive. The gear comes from `Shift`,
/// which sees the machine at the drive end (`select`, the configuration
/// phase); `solve` carries the power through both stages, dividing by the
/// efficiency when it flows toward the wheels and multiplying when it flows
/// back; `book` books each stage's loss, input − output.
template <Gearbox G, class Shift>
struct stepped_transmission {
  static constexpr const char* name = "gearbox";
  using state_type = gear_state;
  /// A spin_mesh_gearbox's drag does not scale with the power carried.
  static constexpr bool affine_losses = requires(const G& g) { g.spin_loss_W(1.0); };

  G gearbox;
  Shift shift{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, gear),
      (double, input_rad_s)  ///< gearbox input-shaft speed
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_count, shifts),          ///< gear changes
      (part_count, shift_reversals)  ///< changes that undo one made within 3 s
    );
  };

  /// One solve: the input-shaft demand and the two stages' losses.
  struct flow_type {
    shaft in;
    double final_drive_loss_W;
    double gearbox_loss_W;
  };

  /// Picks the gear for the wheel-side demand and notes the shift. The
  /// schedule sees the drive's machine, and the load the drive hangs on its
  /// own shaft (a conventional car's accessories).
  template <class DriveT>
  void select(const step_context& ctx, state_type& s, const shaft& out, const DriveT& drive,
              part_io<stepped_transmission> io) const noexcept {
    io.signals.gear = static_cast<double>(
        select_gear(gearbox, shift, ctx, s, out, drive, {io.own.shifts, io.own.shift_reversals}));
  }

  /// Carries a wheel-side demand to the input shaft (pure: a drive may ask
  /// again at another power).
  [[nodiscard]] flow_type solve(const step_context& ctx, const state_type& s, const shaft& out) const noexcept {
    if (!ctx.moving) return {{0.0, 0.0}, 0.0, 0.0};
    const gear_flow f = gearbox_flow(gearbox, s.gear, out);
    return {f.in, f.final_drive_loss_W, f.gearbox_loss_W};
  }

  /// The same flow with nothing carried.
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}, 0.0, 0.0}; }

  void book(const flow_type& f, part_io<stepped_transmission> io) const noexcept {
    HEVSIM_LOSS(f.final_drive_loss_W, f.in.power_W);
    HEVSIM_LOSS(f.gearbox_loss_W, f.in.power_W);
    io.book.flows.sinks.final_drive += f.final_drive_loss_W;
    io.book.flows.sinks.gearbox += f.gearbox_loss_W;
    io.signals.input_rad_s = f.in.speed_rad_s;
  }
};

/// What a converter passes on: the pump shaft, and the fluid's loss.
struct converter_stage {
  shaft pump;
  double loss_W;
};
/// A converter whose turbine carries `turbine`: passed through when the
/// lock-up is closed or in overrun (an open converter in overrun is taken
/// at coupling), otherwise at the pump side of its law. At rest with the
/// key on and an idle speed given, the stalled converter's load at idle
/// (c(0)·(n_idle/K)², all of it lost); with none, nothing.
[[nodiscard]] inline converter_stage through_converter(const torque_converter& tc, bool locked,
                                                       const step_context& ctx, const shaft& turbine,
                                                       double idle_rad_s) noexcept {
  if (!ctx.moving) {
    if (!ctx.key || idle_rad_s <= 0.0) return {{0.0, 0.0}, 0.0};
    const double n = idle_rad_s / (tc.k_stall_rpm_per_sqrt_Nm * units::rpm);
    const double creep_W = tc.capacity.front() * n * n * idle_rad_s;
    return {{idle_rad_s, creep_W}, creep_W};
  }
  if (locked || turbine.power_W <= 0.0) return {turbine, 0.0};
  const converter_point c = tc.pump_side(turbine.speed_rad_s, turbine.power_W / turbine.speed_rad_s);
  const double p_p = c.pump_Nm * c.pump_rad_s;
  return {{c.pump_rad_s, p_p}, p_p - turbine.power_W};
}

/// An automatic's lock-up clutch schedule: closed (converter bypassed) in
/// gear `from_gear` and above once the turbine turns at `min_rpm`, as
/// current calibrations lock up from the low gears to save the slip; open
/// below, so that launches run through the converter.
struct lockup_schedule {
  std::size_t from_gear = 2;  ///< >= 1
  double min_rpm = 1000.0;    ///< turbine speed, rpm; >= 0
  [[nodiscard]] constexpr bool closed(std::size_t gear, double turbine_rad_s) const noexcept {
    return gear >= from_gear && turbine_rad_s >= min_rpm * units::rpm;
  }
};

/// A stepped gearbox and final drive with, ahead of the gearbox, a torque
/// converter and its lock-up clutch (an automatic), or nothing (a manual or
/// dual-clutch box, whose clutch is the engine drive's). With the lock-up
/// open and power flowing to the wheels the converter sets the pump speed
/// for the turbine's speed and torque (torque_converter::pump_side) and
/// loses the difference of pump and turbine power; in overrun, or locked,
/// it passes the shaft through (an open converter in overrun is taken at
/// coupling: its slip there is not modelled). At rest with the key on, an
/// automatic idles in gear (the FTP's idles are driven in Drive, brakes
/// applied): the stalled converter loads the engine at its idle speed with
/// c(0)·(n_idle/K)², all of it lost in the fluid.
template <Gearbox G, class Shift>
struct geared_transmission {
  static constexpr const char* name = "gearbox";
  using state_type = gear_state;
  /// A spin_mesh_gearbox's drag does not scale with the power carried.
  static constexpr bool affine_losses = requires(const G& g) { g.spin_loss_W(1.0); };

  G gearbox;
  Shift shift{};
  std::optional<torque_converter> converter;  ///< none: no converter
  lockup_schedule lockup{};
  double idle_rad_s = 0.0;  ///< the engine's idle speed, for the stalled converter at rest; 0: neutral at rest

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, gear),
      (double, input_rad_s),  ///< gearbox input (turbine) speed
      (double, pump_rad_s),   ///< converter pump speed (= input speed when locked)
      (double, converter_loss_W)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_sink, converter),         ///< slip loss in the converter's fluid
      (part_count, converter_open),   ///< steps driven through an open converter
      (part_count, shifts),           ///< gear changes
      (part_count, shift_reversals)   ///< changes that undo one made within 3 s
    );
  };

  struct flow_type {
    shaft in;  ///< the pump shaft
    double turbine_rad_s;
    double final_drive_loss_W;
    double gearbox_loss_W;
    double converter_loss_W;
  };

  void validate() const {
    if (converter) converter->validate();
    if (!(lockup.from_gear >= 1))
      throw data_error(hevsim::detail::concat("geared_transmission: lockup.from_gear must be >= 1, is ", lockup.from_gear));
    if (!(lockup.min_rpm >= 0.0) || !std::isfinite(lockup.min_rpm))
      throw data_error(hevsim::detail::concat("geared_transmission: lockup.min_rpm must be >= 0, is ", lockup.min_rpm));
    if (!(idle_rad_s >= 0.0) || !std::isfinite(idle_rad_s))
      throw data_error(hevsim::detail::concat("geared_transmission: idle_rad_s must be >= 0, is ", idle_rad_s));
  }

  template <class DriveT>
  void select(const step_context& ctx, state_type& s, const shaft& out, const DriveT& drive,
              part_io<geared_transmission> io) const noexcept {
    io.signals.gear = static_cast<double>(
        select_gear(gearbox, shift, ctx, s, out, drive, {io.own.shifts, io.own.shift_reversals}));
  }

  [[nodiscard]] flow_type solve(const step_context& ctx, const state_type& s, const shaft& out) const noexcept {
    if (!ctx.moving) {
      if (!converter) return {{0.0, 0.0}, 0.0, 0.0, 0.0, 0.0};
      const converter_stage c = through_converter(*converter, false, ctx, {0.0, 0.0}, idle_rad_s);
      return {c.pump, 0.0, 0.0, 0.0, c.loss_W};
    }
    const gear_flow f = gearbox_flow(gearbox, s.gear, out);
    if (!converter) return {f.in, f.in.speed_rad_s, f.final_drive_loss_W, f.gearbox_loss_W, 0.0};
    const converter_stage c =
        through_converter(*converter, lockup.closed(s.gear, f.in.speed_rad_s), ctx, f.in, idle_rad_s);
    return {c.pump, f.in.speed_rad_s, f.final_drive_loss_W, f.gearbox_loss_W, c.loss_W};
  }
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept {
    return {{f.in.speed_rad_s, 0.0}, f.turbine_rad_s, 0.0, 0.0, 0.0};
  }

  void book(const flow_type& f, part_io<geared_transmission> io) const noexcept {
    HEVSIM_LOSS(f.final_drive_loss_W, f.in.power_W);
    HEVSIM_LOSS(f.gearbox_loss_W, f.in.power_W);
    HEVSIM_LOSS(f.converter_loss_W, f.in.power_W);
    io.book.flows.sinks.final_drive += f.final_drive_loss_W;
    io.book.flows.sinks.gearbox += f.gearbox_loss_W;
    io.own.converter.W += f.converter_loss_W;
    if (f.converter_loss_W > 0.0 && f.turbine_rad_s > 0.0) io.own.converter_open.raise();
    io.signals.input_rad_s = f.turbine_rad_s;
    io.signals.pump_rad_s = f.in.speed_rad_s;
    io.signals.converter_loss_W = f.converter_loss_W;
  }
};

/// A torque converter with its lock-up clutch as a shaft part of its own,
/// for a transmission that does not hold one (a CVT): the lock-up closes
/// once the car moves at `lockup_min_speed_mps` and the turbine turns at
/// `lockup_min_rpm`; open, the converter slips by its law (see
/// through_converter, which also gives its load at rest).
struct converter_coupling {
  static constexpr const char* name = "converter";

  torque_converter converter;
  double lockup_min_speed_mps = 20.0 / 3.6;  ///< >= 0
  double lockup_min_rpm = 1000.0;            ///< turbine, rpm; >= 0
  double idle_rad_s = 0.0;  ///< the engine's idle speed, for the stalled converter at rest; 0: neutral at rest

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, pump_rad_s),
      (double, loss_W)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_sink, loss),  ///< slip loss in the fluid
      (part_count, open)  ///< steps driven through the open converter
    );
  };
  struct flow_type {
    shaft in;  ///< the pump shaft
    double loss_W;
    bool driving_open;
  };

  void validate() const {
    converter.validate();
    if (!(lockup_min_speed_mps >= 0.0) || !std::isfinite(lockup_min_speed_mps))
      throw data_error(hevsim::detail::concat("converter_coupling: lockup_min_speed_mps must be >= 0, is ",
                                              lockup_min_speed_mps));
    if (!(lockup_min_rpm >= 0.0) || !std::isfinite(lockup_min_rpm))
      throw data_error(hevsim::detail::concat("converter_coupling: lockup_min_rpm must be >= 0, is ", lockup_min_rpm));
    if (!(idle_rad_s >= 0.0) || !std::isfinite(idle_rad_s))
      throw data_error(hevsim::detail::concat("converter_coupling: idle_rad_s must be >= 0, is ", idle_rad_s));
  }

  [[nodiscard]] flow_type solve(const step_context& ctx, const no_state&, const shaft& out) const noexcept {
    const bool locked = ctx.road.speed_mps >= lockup_min_speed_mps && out.speed_rad_s >= lockup_min_rpm * units::rpm;
    const converter_stage c = through_converter(converter, locked, ctx, out, idle_rad_s);
    return {c.pump, c.loss_W, ctx.moving && c.loss_W > 0.0};
  }
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}, 0.0, false}; }
  void book(const flow_type& f, part_io<converter_coupling> io) const noexcept {
    HEVSIM_LOSS(f.loss_W, f.in.power_W);
    io.own.loss.W += f.loss_W;
    if (f.driving_open) io.own.open.raise();
    io.signals.pump_rad_s = f.in.speed_rad_s;
    io.signals.loss_W = f.loss_W;
  }
};

/// A lossless fixed ratio: source-side speed = ratio × wheel-side speed.
struct fixed_ratio {
  static constexpr const char* name = "ratio";
  double ratio = 1.0;  ///< source-side / wheel-side speed; > 0

  void validate() const {
    if (!(ratio > 0.0) || !std::isfinite(ratio))
      throw data_error(hevsim::detail::concat("fixed_ratio: ratio must be > 0, is ", ratio));
  }

  struct flow_type {
    shaft in;
  };
  [[nodiscard]] flow_type solve(const step_context&, const no_state&, const shaft& out) const noexcept {
    return {{out.speed_rad_s * ratio, out.power_W}};
  }
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}}; }
  void book(const flow_type&, part_io<fixed_ratio>) const noexcept {}
};

/// A CVT (a push-belt with its measured map, which includes the final
/// drive, or a drag_cvt) and its ratio policy.
/// `select` sets the ratio from the crankshaft power the policy must place
/// (the wheel power over 0.9, the policy's own estimate of the belt's
/// efficiency, plus the load on the drive's shaft); `solve` finds the loss by
/// the CVT's fixed-point iteration.
template <class RatioPolicy, class CVT = pushbelt_cvt>
struct cvt_transmission {
  static constexpr const char* name = "cvt";
  using state_type = cvt_state;
  static constexpr bool affine_losses = detail::has_affine_losses<CVT>();

  CVT cvt;
  RatioPolicy policy{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, ratio),
      (double, input_rad_s)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_limit, ratio_limit),     ///< the policy wanted a ratio outside the belt's range
      (part_edge, map_edge),         ///< the loss look-up held at the map's edge
      (part_count, not_converged)    ///< the loss iteration hit its cap
    );
  };

  struct flow_type {
    shaft in;
    double loss_W;
    bool not_converged;
    bool outside_map;
  };

  template <class DriveT>
  void select(const step_context& ctx, state_type& s, const shaft& out, const DriveT& drive,
              part_io<cvt_transmission> io) const noexcept {
    if (ctx.moving) {
      double shaft_load_W = 0.0;
      if constexpr (requires { drive.shaft_load_W(ctx); }) shaft_load_W = drive.shaft_load_W(ctx);
      const auto choice = policy.select(cvt, out.speed_rad_s, std::max(out.power_W, 0.0) / 0.9 + shaft_load_W);
      io.own.ratio_limit.raise_if(choice.limited);
      s.ratio = choice.ratio;
    }
    io.signals.ratio = s.ratio;
  }

  [[nodiscard]] flow_type solve(const step_context& ctx, const state_type& s, const shaft& out) const noexcept {
    if (!ctx.moving) return {{0.0, 0.0}, 0.0, false, false};
    const double w_in = cvt.input_speed(s.ratio, out.speed_rad_s);
    const cvt_flow f = cvt.solve(s.ratio, out.speed_rad_s, out.power_W);
    return {{w_in, f.input_W}, f.loss_W, !f.converged, f.outside_map};
  }
  /// The same flow with nothing carried (the clutch behind it open).
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}, 0.0, false, false}; }
  /// A second solve of the step keeps what the first one reported.
  static void carry_events(const flow_type& before, flow_type& after) noexcept {
    after.not_converged = after.not_converged || before.not_converged;
    after.outside_map = after.outside_map || before.outside_map;
  }

  void book(const flow_type& f, part_io<cvt_transmission> io) const noexcept {
    HEVSIM_LOSS(f.loss_W, f.in.power_W);
    io.book.flows.sinks.gearbox += f.loss_W;  // the CVT map includes its final drive
    io.own.not_converged.raise_if(f.not_converged);
    io.own.map_edge.raise_if(f.outside_map);
    io.signals.input_rad_s = f.in.speed_rad_s;
  }
};

/// A final drive alone (a power split's ring gear to the wheels): a fixed
/// ratio with an efficiency, dividing by it toward the wheels and
/// multiplying when power flows back.
struct final_drive {
  static constexpr const char* name = "final_drive";
  double ratio = 3.93;       ///< drive-side / wheel speed; > 0
  double efficiency = 1.0;   ///< (0, 1]

  struct flow_type {
    shaft in;
    double loss_W;
  };

  void validate() const {
    if (!(ratio > 0.0) || !std::isfinite(ratio))
      throw data_error(hevsim::detail::concat("final_drive: ratio must be > 0, is ", ratio));
    if (!(efficiency > 0.0 && efficiency <= 1.0))
      throw data_error(hevsim::detail::concat("final_drive: efficiency must be in (0, 1], is ", efficiency));
  }
  [[nodiscard]] flow_type solve(const step_context& ctx, const no_state&, const shaft& out) const noexcept {
    if (!ctx.moving) return {{0.0, 0.0}, 0.0};
    const double p = out.power_W;
    const double p_in = p >= 0.0 ? p / efficiency : p * efficiency;
    return {{ratio * out.speed_rad_s, p_in}, p_in - p};
  }
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}, 0.0}; }
  void book(const flow_type& f, part_io<final_drive> io) const noexcept {
    HEVSIM_LOSS(f.loss_W, f.in.power_W);
    io.book.flows.sinks.final_drive += f.loss_W;
  }
};

}  // namespace hevsim::parts
