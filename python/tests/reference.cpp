// hevsim_py_reference: the runs the Python tests compare with, computed by
// the library alone: io::load_vehicle → build_vehicle → simulate() with no
// recorder (the module runs with the command line's run_recorder, so this is
// another instantiation of every powertrain's step loop) on a cycle file
// loaded by path.
//
//   hevsim_py_reference [--name NAME] [--key-on KEY_ON.csv] [--cold-start] CYCLE.csv VEHICLE.json...
//
// (JSON array on stdout; the options give the cycle's name, key-on signal
// and cold start, as the module's "ftp75" by name has them.)
//
// Each record: io::run_record (distance_m, fuel_J, fuel_L, balance_residual,
// ledger_J, limits, ...), the vehicle's id and architecture, and "by_hand":
// mpge, kWh_per_mi and delta_soc computed here from the run's totals and
// their definitions, not through io::cycle_figures_of (which the module
// uses), so that the test compares two computations of them.
// nlohmann::json writes doubles in their shortest exact form, so the test
// compares the run's own numbers bit for bit.
#include <nlohmann/json.hpp>

#include <exception>
#include <iostream>
#include <limits>
#include <string>
#include <variant>

#include <hevsim/core/error.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/vehicle/run_records.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/builder.hpp>

namespace {

/// The figures from their definitions (docs/python.md, Result.mpge ...).
nlohmann::json figures_by_hand(const hevsim::run_result& r, hevsim::vehicle::architecture arch,
                               double charger_efficiency) {
  using hevsim::vehicle::architecture;
  constexpr double metres_per_mile = 1609.344;
  constexpr double EV_kWh_per_gallon = 33.705;  // the EPA's MPGe for electricity
  constexpr double J_per_kWh = 3.6e6;
  nlohmann::json f;
  if (arch == architecture::battery_electric) {
    // Battery energy drawn: the ledger's stored.battery is the energy put into
    // the battery (positive = more stored), so drawn = −stored.battery; at the
    // wall: / charger efficiency.
    const double drawn_kWh = -r.ledger.stored.battery / J_per_kWh;
    const double kWh_per_mi = drawn_kWh / charger_efficiency / (r.distance_m / metres_per_mile);
    f["kWh_per_mi"] = kWh_per_mi;
    f["mpge"] = EV_kWh_per_gallon / kWh_per_mi;
  } else {
    // Miles (the run's mile) per gasoline-gallon equivalent (the run's gallon) of the fuel energy.
    f["mpge"] = r.fuel_J > 0.0 ? (r.distance_m / r.conventions.mile_m) / (r.fuel_J / r.conventions.gallon_J)
                               : std::numeric_limits<double>::infinity();
  }
  if (arch != architecture::conventional) f["delta_soc"] = r.final_soc - r.initial_soc;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  hevsim::io::cycle_options options;
  int k = 1;
  for (; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--name" && k + 1 < argc) options.name = argv[++k];
    else if (a == "--key-on" && k + 1 < argc) options.key_on_file = argv[++k];
    else if (a == "--cold-start") options.cold_start = true;
    else break;
  }
  if (argc - k < 2) {
    std::cerr << "usage: hevsim_py_reference [--name NAME] [--key-on KEY_ON.csv] [--cold-start] CYCLE.csv "
                 "VEHICLE.json...\n";
    return 2;
  }
  try {
    const hevsim::drive_cycle cycle = hevsim::io::load_cycle(argv[k], options);
    nlohmann::json out = nlohmann::json::array();
    for (++k; k < argc; ++k) {
      const auto spec = hevsim::io::load_vehicle(argv[k]);
      const auto built = hevsim::vehicle::build_vehicle(spec, HEVSIM_DATA_DIR);
      const hevsim::run_result r =
          std::visit([&](const auto& pt) { return hevsim::simulate(pt, cycle); }, built.powertrain);
      nlohmann::json j = hevsim::io::run_record(r);  // distance, fuel, ledger_J, limits, ...
      j["id"] = spec.id;
      j["architecture"] = hevsim::vehicle::to_string(spec.arch);
      j["cold_start"] = cycle.cold_start;
      j["by_hand"] = figures_by_hand(r, spec.arch, built.charger_efficiency);
      out.push_back(std::move(j));
    }
    std::cout << out.dump() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "hevsim_py_reference: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
