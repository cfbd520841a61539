#pragma once
/// @file
/// An engine-generator set on the bus (the series hybrid's APU): the engine
/// runs off, idling, or at the energy manager's set point; the generator
/// turns its crankshaft power into bus power at a fixed efficiency.
#include <boost/hana/define_struct.hpp>

#include <utility>

#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/engine_use.hpp>
#include <hevsim/parts/part.hpp>

namespace hevsim::parts {

template <class Engine, class Generator = fixed_efficiency_generator, ColdStartModel ColdStart = linear_cold_start>
struct genset {
  static constexpr const char* name = "genset";

  using state_type = engine_run_state;

  Engine engine;
  Generator generator{};
  ColdStart cold_start{};

  using book_type = engine_book;

  struct signals_type {
    BOOST_HANA_DEFINE_STRUCT(signals_type,
      (double, mode),          ///< engine_mode: 0 off, 1 idle, 2 deliver
      (double, engine_rad_s),
      (double, engine_Nm),
      (double, engine_W),
      (double, fuel_W),
      (double, generator_W)    ///< onto the bus
    );
  };

  void validate() const { generator.validate(); }

  /// Runs the engine as commanded; returns the power drawn from the bus
  /// (< 0: the generator supplies it).
  [[nodiscard]] double bus_W(const step_context& ctx, state_type& s, const source_command& cmd,
                             part_io<genset> io) const noexcept {
    auto& b = io.book;
    double w_e = 0.0, t_e = 0.0, fuel = 0.0;
    if (cmd.mode == engine_mode::deliver) {
      w_e = cmd.speed_rad_s;
      t_e = within_full_load(engine, w_e, cmd.power_W / w_e, io.own.torque_limit);  // the set point held at full load
      fuel = running_engine_fuel(engine, cold_start, s, ctx, w_e, t_e, engine_events_of(io.own)).fuel_W;
    } else if (cmd.mode == engine_mode::idle) {
      // The map's no-load fuel at idle (below its torque axis by design: no map edge counted).
      w_e = engine.idle_speed();
      fuel = engine.fuel(w_e, 0.0).fuel_W;
      if (ctx.cycle.cold_start) fuel *= cold_start.factor(s.engine_run_s);
      s.engine_run_s += ctx.dt_s;
      io.own.on.raise();
    }
    const double p_eng = t_e * w_e;
    const double gen = p_eng * generator.efficiency();
    HEVSIM_LOSS(p_eng - gen, p_eng);
    book_engine(b, fuel, p_eng);
    b.flows.sinks.generator_loss += p_eng - gen;
    io.signals.mode = static_cast<double>(cmd.mode);
    io.signals.engine_rad_s = w_e;
    io.signals.engine_Nm = t_e;
    io.signals.engine_W = p_eng;
    io.signals.fuel_W = fuel;
    io.signals.generator_W = gen;
    return -gen;
  }

  [[nodiscard]] double fuel_J_per_L() const noexcept { return engine.fuel_J_per_L(); }
};

}  // namespace hevsim::parts
