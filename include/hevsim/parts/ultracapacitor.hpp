#pragma once
/// @file
/// An ultracapacitor on the bus beside the battery, behind a DC/DC
/// converter of its own: a storage whose state is its voltage. It shaves
/// the battery's peaks: of the bus's demand it delivers what lies above
/// `battery_peak_W` and absorbs what lies below −`battery_regen_W`; in
/// between it moves `restore_W` toward its target voltage (discharging
/// above it, charging below). The battery settles the rest (bus.hpp).
///
/// The cell model: capacitance C in series with a resistance R. Over a step
/// of dt at a constant current I the voltage falls by I·dt/C, the energy
/// ½CV² by I·V̄·dt (V̄ the step's mean voltage), and the terminal delivers
/// I·V̄ − I²R. So the terminal power P fixes I by P = I·V − I²·R' with
/// R' = R + dt/(2C), exactly. Its window: the voltage stays in
/// [min_voltage_V, max_voltage_V] and P at most V²/(4R'); a share it
/// cannot take is left to the battery and counted (`limited`).
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>

#include <hevsim/core/part_ledger.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

struct ultracapacitor {
  static constexpr const char* name = "ucap";

  double capacitance_F = 24.0;        ///< > 0 (e.g. 125 cells of 3000 F in series)
  double resistance_ohm = 0.036;      ///< >= 0
  double min_voltage_V = 170.0;       ///< > 0
  double max_voltage_V = 337.0;       ///< > min_voltage_V
  double initial_voltage_V = 300.0;   ///< in [min, max]
  double target_voltage_V = 300.0;    ///< where `restore_W` pulls it; in [min, max]
  double converter_efficiency = 0.95; ///< its DC/DC, both ways; (0, 1]
  double battery_peak_W = 15000.0;    ///< the battery's share of a discharge, W; >= 0
  double battery_regen_W = 10000.0;   ///< the battery's share of a charge, W; >= 0
  double restore_W = 1000.0;          ///< toward the target between the peaks, W; >= 0

  struct state_type {
    double voltage_V = 0.0;
  };
  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, voltage_V),
      (double, current_A),  ///< > 0 discharging
      (double, bus_W)       ///< delivered to the bus (< 0 taken from it)
    );
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_storage, stored),  ///< ½CV²: its change, W
      (part_sink, loss),       ///< in its resistance, W
      (part_sink, converter),  ///< in its DC/DC, W
      (part_count, limited)    ///< steps where its window cut its share
    );
  };

  void validate() const {
    auto fail = [](const char* f, double v) {
      return data_error(hevsim::detail::concat("ultracapacitor: ", f, " out of range (", v, ")"));
    };
    if (!(capacitance_F > 0.0) || !std::isfinite(capacitance_F)) throw fail("capacitance_F", capacitance_F);
    if (!(resistance_ohm >= 0.0) || !std::isfinite(resistance_ohm)) throw fail("resistance_ohm", resistance_ohm);
    if (!(min_voltage_V > 0.0 && min_voltage_V < max_voltage_V)) throw fail("min_voltage_V", min_voltage_V);
    if (!(initial_voltage_V >= min_voltage_V && initial_voltage_V <= max_voltage_V))
      throw fail("initial_voltage_V", initial_voltage_V);
    if (!(target_voltage_V >= min_voltage_V && target_voltage_V <= max_voltage_V))
      throw fail("target_voltage_V", target_voltage_V);
    if (!(converter_efficiency > 0.0 && converter_efficiency <= 1.0))
      throw fail("converter_efficiency", converter_efficiency);
    if (!(battery_peak_W >= 0.0)) throw fail("battery_peak_W", battery_peak_W);
    if (!(battery_regen_W >= 0.0)) throw fail("battery_regen_W", battery_regen_W);
    if (!(restore_W >= 0.0)) throw fail("restore_W", restore_W);
  }

  [[nodiscard]] state_type initial_state() const noexcept { return {initial_voltage_V}; }

  /// The share it takes of the bus's `demand_W` (> 0 discharging), W: what
  /// it delivers to the bus (< 0 absorbs). Beyond the battery's shares, at
  /// most the demand's part beyond them; between them, at most `restore_W`
  /// toward its target (charging from the bus, or discharging into a
  /// positive demand).
  [[nodiscard]] double take(const step_context& ctx, state_type& s, double demand_W,
                            part_io<ultracapacitor> io) const noexcept {
    const double v = s.voltage_V, dt = ctx.dt_s, r2 = resistance_ohm + dt / (2.0 * capacitance_F);
    double want = 0.0;  // at the bus
    if (demand_W > battery_peak_W) want = demand_W - battery_peak_W;
    else if (demand_W < -battery_regen_W) want = demand_W + battery_regen_W;
    else if (v > target_voltage_V) want = std::min(restore_W, std::max(demand_W, 0.0));
    else if (v < target_voltage_V) want = -restore_W;
    // At the cells, through the converter; the current from P = I·V − I²·R'.
    double p = want >= 0.0 ? want / converter_efficiency : want * converter_efficiency;
    const double p_max = v * v / (4.0 * r2);
    bool limited = p > p_max;
    p = std::min(p, p_max);
    double i = r2 > 0.0 ? (v - std::sqrt(std::max(v * v - 4.0 * r2 * p, 0.0))) / (2.0 * r2) : p / v;
    const double i_hi = (v - min_voltage_V) * capacitance_F / dt, i_lo = (v - max_voltage_V) * capacitance_F / dt;
    if (i > i_hi || i < i_lo) {
      limited = true;
      i = std::clamp(i, i_lo, i_hi);
      p = i * v - i * i * r2;
    }
    const double delivered = p >= 0.0 ? p * converter_efficiency : p / converter_efficiency;
    const double esr_W = i * i * resistance_ohm;
    s.voltage_V = v - i * dt / capacitance_F;
    HEVSIM_LOSS(esr_W, p);
    HEVSIM_LOSS(p - delivered, p);
    io.own.stored.W += -(p + esr_W);
    io.own.loss.W += esr_W;
    io.own.converter.W += p - delivered;
    if (limited && want != 0.0) io.own.limited.raise();
    io.signals.voltage_V = s.voltage_V;
    io.signals.current_A = i;
    io.signals.bus_W = delivered;
    return delivered;
  }
};

}  // namespace hevsim::parts
