#pragma once
/// @file
/// Shaft parts between the wheels and the drive: a stepped gearbox with its
/// final drive and shift policy, and a lossless fixed ratio (a reduction
/// gear between a machine and the gearbox input).
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <utility>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// A stepped gearbox and its final drive. The gear comes from `Shift`,
/// which sees the machine at the drive end (`select`, the configuration
/// phase); `solve` carries the power through both stages, dividing by the
/// efficiency when it flows toward the wheels and multiplying when it flows
/// back; `book` books each stage's loss, input − output.
template <Gearbox G, class Shift>
struct stepped_transmission {
  static constexpr const char* name = "gearbox";
  using state_type = gear_state;

  G gearbox;
  Shift shift{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, gear),
      (double, input_rad_s)  ///< gearbox input-shaft speed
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
    std::size_t g = 1;
    if (ctx.moving) {
      double shaft_load_W = 0.0;
      if constexpr (requires { drive.shaft_load_W(ctx); }) shaft_load_W = drive.shaft_load_W(ctx);
      g = shift.select(gearbox, drive.mover(),
                       shift_query{s.gear, out.speed_rad_s, out.power_W, shaft_load_W, s.since_shift_s, ctx.k});
    }
    note_gear(s, g, ctx.dt_s, io.book.events);
    io.signals.gear = static_cast<double>(g);
  }

  /// Carries a wheel-side demand to the input shaft (pure: a drive may ask
  /// again at another power).
  [[nodiscard]] flow_type solve(const step_context& ctx, const state_type& s, const shaft& out) const noexcept {
    if (!ctx.moving) return {{0.0, 0.0}, 0.0, 0.0};
    const double w_in = gearbox.input_speed(s.gear, out.speed_rad_s);
    const double eta_g = gearbox.gear_efficiency(s.gear, w_in), eta_fd = gearbox.final_drive_efficiency;
    const double p = out.power_W;
    const double fd_in = p >= 0.0 ? p / eta_fd : p * eta_fd;
    const double gb_in = p >= 0.0 ? fd_in / eta_g : fd_in * eta_g;
    return {{w_in, gb_in}, fd_in - p, gb_in - fd_in};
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

/// A push-belt CVT (its map includes the final drive) and its ratio policy.
/// `select` sets the ratio from the crankshaft power the policy must place
/// (the wheel power over 0.9, the policy's own estimate of the belt's
/// efficiency, plus the load on the drive's shaft); `solve` finds the loss by
/// the CVT's fixed-point iteration.
template <class RatioPolicy>
struct cvt_transmission {
  static constexpr const char* name = "cvt";
  using state_type = cvt_state;

  pushbelt_cvt cvt;
  RatioPolicy policy{};

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, ratio),
      (double, input_rad_s)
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
      io.book.events.cvt_ratio_limited = choice.limited;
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
    io.book.events.cvt_not_converged = io.book.events.cvt_not_converged || f.not_converged;
    io.book.events.cvt_map_outside = io.book.events.cvt_map_outside || f.outside_map;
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
