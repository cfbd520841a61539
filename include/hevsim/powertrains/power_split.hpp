#pragma once
/// @file
/// The power-split hybrid as a composition of parts (the 1997 Toyota Prius
/// from its measured parts): engine on the carrier of a planetary gear set,
/// generator (MG1) on the sun, motor (MG2) and the final drive on the ring;
/// battery and accessories on the electric bus. The engine speed is the
/// extra degree of freedom: the controller sets it and MG1 holds it.
/// `power_split_hybrid`: wheels and brakes → final drive → the planetary
/// drive (engine on the carrier on its best-efficiency line within the
/// engine's and MG1's speed windows, measured MG1 and MG2 maps and
/// envelopes) → the bus with the accessories and the battery, under
/// `best_line_control`. The thesis's hand-written power split and its rule
/// set are in thesis/power_split.hpp.
#include <limits>
#include <string>
#include <utility>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/ledger.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/planetary_drive.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hevsim {

/// Parameters shared by `power_split_hybrid` and the thesis's `power_split` (thesis/power_split.hpp).
struct power_split_common {
  simple_planetary planetary{};
  double final_drive_ratio = 3.93;
  double final_drive_efficiency = 1.0;
  double initial_soc = 0.6;
  double engine_max_speed_rad_s = 4000.0 * units::rpm;
  double mg1_max_speed_rad_s = 5500.0 * units::rpm;
};

/// The default controller: the engine on its best-efficiency line.
struct best_line_split {
  best_efficiency_line line{};
  double soc_target = 0.6;
  double soc_low = 0.45;
  double soc_high = 0.75;
  double charge_gain_W = 50000.0;     ///< charge request per unit of SoC below target, W
  double launch_speed_mps = 12.5 * units::mph;  ///< electric below this unless the SoC is low
  double engine_on_W = 7000.0;        ///< start when the request exceeds this
  double engine_off_W = 3500.0;       ///< stop when it falls below this
  double min_switch_s = 5.0;          ///< least time between starts and stops
};

/// The default power split as a composition of parts.
template <class Engine, class Generator, Battery B, EngineColdStart ColdStart = linear_cold_start,
          AccelerationScheme Accel = five_point_acceleration>
using power_split_hybrid =
    parts::composed<parts::wheels, parts::chain<parts::final_drive>,
                    parts::planetary_drive<Engine, Generator, map_motor, ColdStart>,
                    parts::dc_bus<B, parts::bus_accessories>, parts::best_line_control<best_line_split>, Accel>;

/// The numbers a `power_split_hybrid` is built from.
template <EngineColdStart ColdStart = linear_cold_start>
struct power_split_hybrid_params {
  std::string vehicle_id;
  vehicle_body body;
  double accessory_W = 500.0;  ///< on the bus, W; >= 0
  power_split_common common{};
  best_line_split controller{};
  ColdStart cold_start{};
};

/// Builds a `power_split_hybrid` part by part.
/// @throws data_error if a parameter is out of range.
template <AccelerationScheme Accel = five_point_acceleration, class Engine, class Generator, Battery B,
          EngineColdStart ColdStart>
[[nodiscard]] power_split_hybrid<Engine, Generator, B, ColdStart, Accel> make_power_split_hybrid(
    const power_split_hybrid_params<ColdStart>& p, Engine engine, Generator mg1, map_motor mg2, B battery) {
  const power_split_common& cm = p.common;
  // At rest means a ring speed below 1e-6 rad/s.
  return {{p.vehicle_id, p.body, cm.initial_soc},
          parts::wheels{std::numeric_limits<double>::infinity(), 1e-6 / cm.final_drive_ratio},
          parts::chain(parts::final_drive{cm.final_drive_ratio, cm.final_drive_efficiency}),
          parts::planetary_drive<Engine, Generator, map_motor, ColdStart>{
              std::move(engine), std::move(mg1), std::move(mg2), cm.planetary, cm.engine_max_speed_rad_s,
              cm.mg1_max_speed_rad_s, p.cold_start},
          parts::dc_bus(std::move(battery), parts::bus_accessories{p.accessory_W}),
          parts::best_line_control<best_line_split>{p.controller}};
}

}  // namespace hevsim
