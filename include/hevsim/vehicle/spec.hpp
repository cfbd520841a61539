#pragma once
/// @file
/// A vehicle as data: what a spec sheet says about it. The builder
/// (vehicle/builder.hpp) turns a `vehicle_spec` into one of the library's
/// powertrains; every optional field it has to fill in becomes an
/// assumption written into the result. The JSON form is read by
/// vehicle/vehicle_json.hpp (keys carry their units: `test_mass_kg`, ...).
#include <optional>
#include <string>
#include <vector>

#include <hevsim/core/road_load.hpp>

namespace hevsim::vehicle {

/// Specific power above which a spark-ignition engine is taken to be
/// boosted, kW/L (95 hp/L): at the 6000 to 6500 rpm of a production
/// engine's rated power it needs a BMEP of about 14 bar, which naturally
/// aspirated engines (10 to 12 bar there) do not reach.
inline constexpr double boosted_kW_per_L = 70.0;
/// Whether an engine of this rated power and displacement is boosted (see boosted_kW_per_L).
[[nodiscard]] constexpr bool is_boosted(double rated_power_kW, double displacement_L) noexcept {
  return rated_power_kW / displacement_L > boosted_kW_per_L;
}

/// Which powertrain the builder composes.
enum class architecture {
  conventional,      ///< engine → clutch → stepped gearbox → final drive
  parallel_hybrid,   ///< engine and motor on one shaft ahead of a stepped gearbox
  battery_electric,  ///< battery → motor → single reduction
  power_split,       ///< engine on a planetary's carrier, MG1 on the sun, MG2 and the wheels on the ring
};

enum class engine_kind { spark_ignition, atkinson, diesel };
enum class gearbox_kind { manual, automatic, single_speed, cvt };

/// Road load: either Cd·A/Crr or the EPA target coefficients (exactly one).
struct road_load_spec {
  struct drag_rolling {
    double drag_coefficient;     ///< Cd; >= 0
    double frontal_area_m2;      ///< m²; > 0
    double rolling_coefficient;  ///< Crr; >= 0
  };
  struct target_coefficients {
    double a_lbf;           ///< A, lbf; >= 0
    double b_lbf_per_mph;   ///< B, lbf/mph; finite
    double c_lbf_per_mph2;  ///< C, lbf/mph²; >= 0
  };
  std::optional<drag_rolling> cd_crr;
  std::optional<target_coefficients> abc;
};

struct engine_spec {
  engine_kind kind = engine_kind::spark_ignition;
  double rated_power_kW = 0.0;           ///< > 0
  std::optional<double> displacement_L;  ///< > 0; scales torque at constant BMEP, speed then fits the power
  std::optional<double> idle_rpm;        ///< > 0
  std::optional<std::string> map;        ///< file under data/maps/; default by kind
};

struct gearbox_spec {
  gearbox_kind kind = gearbox_kind::automatic;
  std::vector<double> ratios;        ///< input/output per gear, each > 0; empty: a generic set for the kind;
                                     ///< a cvt: its lowest and highest ratio, [low gear, overdrive]
  std::optional<double> efficiency;  ///< every gear, (0, 1]
};

struct final_drive_spec {
  std::optional<double> ratio;       ///< > 0; default: fits top gear to the top speed
  std::optional<double> efficiency;  ///< (0, 1]
  bool all_wheel_drive = false;      ///< both axles driven (a second differential)
};

struct motor_spec {
  double rated_power_kW = 0.0;          ///< peak (intermittent) shaft power, > 0
  std::optional<double> max_speed_rpm;  ///< > 0; default: the reference map's
  std::optional<std::string> map;       ///< file under data/maps/
};

struct battery_spec {
  double energy_kWh = 0.0;                   ///< nominal energy, > 0
  std::optional<double> nominal_voltage_V;   ///< > 0
  std::optional<double> max_power_kW;        ///< > 0
  std::optional<double> soc_min;             ///< [0, 1)
  std::optional<double> soc_max;             ///< (soc_min, 1]
  std::optional<double> charger_efficiency;  ///< wall → battery, (0, 1]; battery EVs
  std::optional<std::string> module;         ///< file under data/batteries/
};

/// One vehicle. Which parts are required depends on the architecture:
/// conventional needs `engine`; parallel_hybrid and power_split `engine`,
/// `motor` (power_split: MG2, the traction machine), `battery`;
/// battery_electric `motor` and `battery` and no engine. power_split has no
/// gearbox (the planetary is the transmission).
struct vehicle_spec {
  std::string id;    ///< short name, e.g. "2016_toyota_corolla"
  std::string name;  ///< display name
  std::string file;  ///< where it was read from (for messages); may be empty
  architecture arch = architecture::conventional;
  double test_mass_kg = 0.0;    ///< > 0
  double wheel_radius_m = 0.0;  ///< > 0
  road_load_spec road_load;
  std::optional<double> accessory_kW;  ///< >= 0
  std::optional<engine_spec> engine;
  gearbox_spec gearbox;
  bool gearbox_given = false;  ///< false: the whole gearbox is generic
  final_drive_spec final_drive;
  std::optional<motor_spec> motor;
  std::optional<battery_spec> battery;
  std::vector<std::string> notes;  ///< free text carried from the file (e.g. the converter's assumptions)
};

[[nodiscard]] inline const char* to_string(architecture a) noexcept {
  switch (a) {
    case architecture::conventional:
      return "conventional";
    case architecture::parallel_hybrid:
      return "parallel_hybrid";
    case architecture::battery_electric:
      return "battery_electric";
    case architecture::power_split:
      return "power_split";
  }
  return "?";
}
[[nodiscard]] inline const char* to_string(engine_kind k) noexcept {
  switch (k) {
    case engine_kind::spark_ignition:
      return "spark_ignition";
    case engine_kind::atkinson:
      return "atkinson";
    case engine_kind::diesel:
      return "diesel";
  }
  return "?";
}
[[nodiscard]] inline const char* to_string(gearbox_kind k) noexcept {
  switch (k) {
    case gearbox_kind::manual:
      return "manual";
    case gearbox_kind::automatic:
      return "automatic";
    case gearbox_kind::single_speed:
      return "single_speed";
    case gearbox_kind::cvt:
      return "cvt";
  }
  return "?";
}

}  // namespace hevsim::vehicle
