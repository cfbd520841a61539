#pragma once
/// @file
/// A hydrogen fuel-cell system as a bus source, and a load-following
/// energy manager for it. The part declares its own ledger lines (the
/// stack's loss, the auxiliaries) and events (a demand above its rating, its
/// starts); the hydrogen it burns is the vehicle's fuel (LHV), so fuel
/// energy, mpge and the balance need nothing new from the core.
///
/// Model: the manager asks for a net power P_net onto the bus. The
/// auxiliaries (air compressor, pumps, fans) take P_aux = base + k·P_gross
/// from the stack's gross output, so P_gross = (P_net + base) / (1 − k). The
/// stack turns hydrogen into gross electrical power at an efficiency read
/// from a curve over the gross power fraction P_gross / P_gross,max
/// (a polarisation curve expressed as LHV efficiency, η = V_cell / 1.253 V
/// at full utilisation), so the hydrogen power is P_gross / η.
/// Losses booked: stack = P_H2 − P_gross, auxiliaries = P_aux.
#include <boost/hana/define_struct.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <utility>

#include <hevsim/core/error.hpp>
#include <hevsim/core/part_ledger.hpp>
#include <hevsim/core/table.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

/// Lower heating value of hydrogen, J/kg (119.96 MJ/kg; 33.3 kWh/kg).
inline constexpr double hydrogen_lhv_J_per_kg = 119.96e6;

/// A fuel-cell system's data.
struct fuel_cell_data {
  std::string id;
  double max_net_W = 0.0;       ///< largest net power onto the bus, W; > 0
  std::vector<double> gross_fraction;  ///< P_gross / P_gross,max, strictly increasing, 0 … 1
  std::vector<double> efficiency;      ///< stack LHV efficiency at each fraction; (0, 1)
  double aux_base_W = 0.0;      ///< auxiliary load whenever the system runs, W; >= 0
  double aux_fraction = 0.0;    ///< auxiliary load per W of gross power; [0, 0.5)
  double lhv_J_per_kg = hydrogen_lhv_J_per_kg;
};

class fuel_cell_stack {
 public:
  static constexpr const char* name = "fuel_cell";

  struct state_type {
    bool running = false;  ///< the system ran in the previous step
  };

  /// The lines the stack keeps for itself.
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type,
      (part_sink, stack_loss),    ///< hydrogen LHV power not turned into gross electrical power
      (part_sink, auxiliaries),   ///< compressor, pumps and fans
      (part_limit, power_limit),  ///< net power asked above the rating; excess in W
      (part_count, starts)        ///< the system started this step
    );
  };

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, net_W),        ///< onto the bus
      (double, gross_W),
      (double, hydrogen_W),   ///< LHV power of the hydrogen used
      (double, hydrogen_g_per_s),
      (double, efficiency)    ///< net system efficiency, net / hydrogen
    );
  };

  /// @throws data_error naming the system and the field if the data are out of range.
  explicit fuel_cell_stack(fuel_cell_data d) : d_(std::move(d)), eta_(check(d_)) {
    max_gross_W_ = (d_.max_net_W + d_.aux_base_W) / (1.0 - d_.aux_fraction);
  }

  /// Delivers the commanded net power (at most the rating); returns the
  /// power drawn from the bus (< 0: supplied).
  [[nodiscard]] double bus_W(const step_context&, state_type& s, const source_command& cmd,
                             part_io<fuel_cell_stack> io) const noexcept {
    const bool on = cmd.mode == engine_mode::deliver;
    double net = 0.0, gross = 0.0, h2 = 0.0, aux = 0.0;
    if (on) {
      net = std::max(cmd.power_W, 0.0);
      if (net > d_.max_net_W) {
        io.own.power_limit.raise(net - d_.max_net_W);
        net = d_.max_net_W;
      }
      gross = (net + d_.aux_base_W) / (1.0 - d_.aux_fraction);
      aux = gross - net;
      h2 = gross / eta_(gross / max_gross_W_).value;
      if (!s.running) io.own.starts.raise();
    }
    s.running = on;
    io.book.flows.sources.fuel += h2;
    io.own.stack_loss.W = h2 - gross;
    io.own.auxiliaries.W = aux;
    HEVSIM_LOSS(h2 - gross, h2);
    HEVSIM_LOSS(aux, gross);
    io.signals.net_W = net;
    io.signals.gross_W = gross;
    io.signals.hydrogen_W = h2;
    io.signals.hydrogen_g_per_s = h2 / d_.lhv_J_per_kg * 1000.0;
    io.signals.efficiency = h2 > 0.0 ? net / h2 : 0.0;
    return -net;
  }

  /// Energy per litre of hydrogen stored at 70 MPa and 15 °C (40.2 g/L), so
  /// that run_result::fuel_L is the tank volume used; kg = fuel_J / LHV.
  [[nodiscard]] double fuel_J_per_L() const noexcept { return d_.lhv_J_per_kg * 0.0402; }
  [[nodiscard]] double max_net_W() const noexcept { return d_.max_net_W; }
  [[nodiscard]] const fuel_cell_data& data() const noexcept { return d_; }
  /// Net system efficiency at a net power, W (0 at or below zero).
  [[nodiscard]] double net_efficiency(double net_W) const noexcept {
    if (!(net_W > 0.0)) return 0.0;
    const double gross = (std::min(net_W, d_.max_net_W) + d_.aux_base_W) / (1.0 - d_.aux_fraction);
    return std::min(net_W, d_.max_net_W) / (gross / eta_(gross / max_gross_W_).value);
  }

 private:
  static table1d<linear_interp> check(const fuel_cell_data& d) {
    auto fail = [&](const char* field, double v) {
      return data_error(hevsim::detail::concat("fuel_cell_stack '", d.id, "': ", field, " out of range (", v, ")"));
    };
    if (!(d.max_net_W > 0.0) || !std::isfinite(d.max_net_W)) throw fail("max_net_W", d.max_net_W);
    if (!(d.aux_base_W >= 0.0) || !std::isfinite(d.aux_base_W)) throw fail("aux_base_W", d.aux_base_W);
    if (!(d.aux_fraction >= 0.0 && d.aux_fraction < 0.5)) throw fail("aux_fraction", d.aux_fraction);
    if (!(d.lhv_J_per_kg > 0.0)) throw fail("lhv_J_per_kg", d.lhv_J_per_kg);
    if (d.gross_fraction.size() != d.efficiency.size() || d.gross_fraction.size() < 2)
      throw data_error(hevsim::detail::concat("fuel_cell_stack '", d.id, "': gross_fraction and efficiency need the ",
                                              "same number (>= 2) of points, have ", d.gross_fraction.size(), " and ",
                                              d.efficiency.size()));
    for (std::size_t i = 0; i < d.efficiency.size(); ++i)
      if (!(d.efficiency[i] > 0.0 && d.efficiency[i] < 1.0))
        throw data_error(hevsim::detail::concat("fuel_cell_stack '", d.id, "': efficiency[", i, "] = ",
                                                d.efficiency[i], " outside (0, 1)"));
    if (!(d.gross_fraction.front() <= 0.0) || !(d.gross_fraction.back() >= 1.0))
      throw data_error(hevsim::detail::concat("fuel_cell_stack '", d.id, "': gross_fraction must span 0 … 1, spans ",
                                              d.gross_fraction.front(), " … ", d.gross_fraction.back()));
    Eigen::VectorXd x(static_cast<Eigen::Index>(d.gross_fraction.size())), y(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      x[i] = d.gross_fraction[static_cast<std::size_t>(i)];
      y[i] = d.efficiency[static_cast<std::size_t>(i)];
    }
    const std::string table = "fuel_cell_stack '" + d.id + "' efficiency";
    return table1d<linear_interp>(table, axis(table + " gross fraction", std::move(x)), std::move(y));
  }

  fuel_cell_data d_;
  table1d<linear_interp> eta_;
  double max_gross_W_ = 0.0;
};

/// Load following for a fuel-cell hybrid: the stack delivers what the bus
/// draws (traction and loads) plus a charge term that pulls the SoC toward
/// its target; below `off_W` it shuts down while the pack can carry the
/// car, but not before it has run `min_on_s` (FASTSim's min_fc_time_on); when
/// on it delivers at least `min_W`, where its efficiency is still near its
/// best. Decides on the SoC at the start of the step.
struct fuel_cell_load_following {
  static constexpr const char* name = "control";

  struct state_type {
    double on_s = 0.0;  ///< time since the stack started, s (0: off)
  };

  double soc_target = 0.6;       ///< (0, 1)
  double charge_gain_W = 50000;  ///< W per unit of SoC error; >= 0
  double off_W = 2000.0;         ///< requests below this shut the stack down (SoC above soc_low), W
  double min_W = 4000.0;         ///< smallest net power while running, W; >= off_W
  double soc_low = 0.45;         ///< below this the stack runs whatever the request
  double min_on_s = 30.0;        ///< once started, it runs at least this long, s; >= 0

  void validate() const {
    auto fail = [](const char* f, double v) {
      return data_error(hevsim::detail::concat("fuel_cell_load_following: ", f, " out of range (", v, ")"));
    };
    if (!(soc_target > 0.0 && soc_target < 1.0)) throw fail("soc_target", soc_target);
    if (!(charge_gain_W >= 0.0)) throw fail("charge_gain_W", charge_gain_W);
    if (!(off_W >= 0.0)) throw fail("off_W", off_W);
    if (!(min_W >= off_W)) throw fail("min_W", min_W);
    if (!(soc_low >= 0.0 && soc_low < soc_target)) throw fail("soc_low", soc_low);
    if (!(min_on_s >= 0.0)) throw fail("min_on_s", min_on_s);
  }

  template <class View>
  [[nodiscard]] source_command command(state_type& s, const View& v) const noexcept {
    const double request = v.traction_W() + v.loads_W + charge_gain_W * (soc_target - v.soc);
    const bool held = s.on_s > 0.0 && s.on_s < min_on_s;
    if (!v.ctx.key || (request < off_W && v.soc >= soc_low && !held)) {
      s.on_s = 0.0;
      return {};
    }
    s.on_s += v.ctx.dt_s;
    return {engine_mode::deliver, std::max(request, min_W), 0.0};
  }
};

}  // namespace hevsim::parts
