// hevsim_cli_check: what the `hevsim` program wrote, against the library
// called directly (load_vehicle → the spec changed in C++, not through the
// program's JSON field setter → build_vehicle → simulate on a cycle file
// loaded by path). Only the built type of the test vehicle is instantiated
// (a 6-speed conventional car), to keep this program quick to compile.
//
//   hevsim_cli_check run-json RECORDS.json VEHICLE.json CYCLE.csv...
//   hevsim_cli_check sweep RESULTS.csv VEHICLE.json CYCLE.csv MASS_KG...
//   hevsim_cli_check label LABEL.json VEHICLE.json UDDS.csv HWFET.csv
//
// Exit 0 if every value matches, 1 with the differences on stderr.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/text_csv.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/builder.hpp>

namespace {

using hevsim::run_result;
using car = hevsim::vehicle::conventional_car<6>;

int failures = 0;

void expect_equal(const std::string& what, double got, double want) {
  if (got == want || (std::isnan(got) && std::isnan(want))) return;
  std::cerr << what << ": program wrote " << got << ", library gives " << want << "\n";
  ++failures;
}
void expect_text(const std::string& what, const std::string& got, const std::string& want) {
  if (got == want) return;
  std::cerr << what << ": program wrote '" << got << "', expected '" << want << "'\n";
  ++failures;
}

/// The library's own run of `spec` on the cycle file `cycle`.
run_result library_run(const hevsim::vehicle::vehicle_spec& spec, const std::string& cycle) {
  const auto built = hevsim::vehicle::build_vehicle(spec, HEVSIM_DATA_DIR);
  const car* pt = std::get_if<car>(&built.powertrain);
  if (!pt) {
    std::cerr << spec.file << ": not built as a 6-speed conventional car; this check handles only that type\n";
    std::exit(1);
  }
  return hevsim::simulate(*pt, hevsim::io::load_cycle(cycle));
}

// By hand from the definitions, not through the program's helpers.
double mpg_by_hand(const run_result& r) { return (r.distance_m / 1609.344) / (r.fuel_L / 3.785411784); }
double l_per_100km_by_hand(const run_result& r) { return r.fuel_L / (r.distance_m / 100000.0); }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw hevsim::data_error(path + ": cannot open file");
  return nlohmann::json::parse(in);
}

int check_run_json(const std::vector<std::string>& a) {
  const nlohmann::json records = read_json(a.at(0));
  const auto spec = hevsim::io::load_vehicle(a.at(1));
  const std::size_t n_cycles = a.size() - 2;
  if (records.size() != n_cycles) {
    std::cerr << a[0] << ": " << records.size() << " records for " << n_cycles << " cycles\n";
    return 1;
  }
  for (std::size_t k = 0; k < n_cycles; ++k) {
    const run_result r = library_run(spec, a[2 + k]);
    const auto& j = records[k];
    const std::string at = a[0] + " record " + std::to_string(k) + " ";
    expect_text(at + "cycle", j.at("cycle").get<std::string>(), r.cycle);
    expect_text(at + "vehicle", j.at("vehicle").get<std::string>(), spec.id);
    expect_equal(at + "fuel_L", j.at("fuel_L").get<double>(), r.fuel_L);
    expect_equal(at + "fuel_J", j.at("fuel_J").get<double>(), r.fuel_J);
    expect_equal(at + "distance_m", j.at("distance_m").get<double>(), r.distance_m);
    expect_equal(at + "balance_residual", j.at("balance_residual").get<double>(), r.balance_residual());
    expect_equal(at + "limits.trace_missed.seconds", j.at("limits").at("trace_missed").at("seconds").get<double>(),
                 r.counters.trace_missed.seconds);
    expect_equal(at + "figures.fuel_MJ", j.at("figures").at("fuel_MJ").get<double>(), r.fuel_J / 1e6);
    // Formula against formula: a few ulps apart at most.
    const double mpg = j.at("figures").at("mpg").get<double>();
    if (!(std::abs(mpg - mpg_by_hand(r)) <= 1e-12 * mpg_by_hand(r))) expect_equal(at + "figures.mpg", mpg, mpg_by_hand(r));
    const double l100 = j.at("figures").at("L_per_100km").get<double>();
    if (!(std::abs(l100 - l_per_100km_by_hand(r)) <= 1e-12 * l_per_100km_by_hand(r)))
      expect_equal(at + "figures.L_per_100km", l100, l_per_100km_by_hand(r));
    if (!(r.fuel_L > 0.0) || !(r.balance_residual() < 1e-9)) {
      std::cerr << at << ": the library's run itself is implausible\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}

int check_sweep(const std::vector<std::string>& a) {
  const hevsim::io::text_table t = hevsim::io::read_text_csv(a.at(0));
  const std::string cycle = a.at(2);
  const std::vector<std::string> masses(a.begin() + 3, a.end());
  if (t.rows.size() != masses.size()) {
    std::cerr << a[0] << ": " << t.rows.size() << " rows, expected " << masses.size() << "\n";
    return 1;
  }
  const std::size_t c_mass = t.require_column("test_mass_kg"), c_cycle = t.require_column("cycle"),
                    c_fuel = t.require_column("fuel_L"), c_mpg = t.require_column("mpg"),
                    c_l100 = t.require_column("L_per_100km"), c_missed = t.require_column("trace_missed_s"),
                    c_res = t.require_column("balance_residual"), c_fail = t.require_column("limits_failed");
  for (std::size_t k = 0; k < masses.size(); ++k) {
    hevsim::vehicle::vehicle_spec spec = hevsim::io::load_vehicle(a.at(1));
    spec.test_mass_kg = std::stod(masses[k]);
    const run_result r = library_run(spec, cycle);
    const auto& row = t.rows[k];
    const std::string at = a[0] + " row " + std::to_string(k + 1) + " ";
    expect_equal(at + "test_mass_kg", std::stod(row[c_mass]), spec.test_mass_kg);
    expect_text(at + "cycle", row[c_cycle], r.cycle);
    expect_equal(at + "fuel_L", std::stod(row[c_fuel]), r.fuel_L);
    expect_equal(at + "trace_missed_s", std::stod(row[c_missed]), r.counters.trace_missed.seconds);
    expect_equal(at + "balance_residual", std::stod(row[c_res]), r.balance_residual());
    const double mpg = std::stod(row[c_mpg]), l100 = std::stod(row[c_l100]);
    if (!(std::abs(mpg - mpg_by_hand(r)) <= 1e-12 * mpg_by_hand(r))) expect_equal(at + "mpg", mpg, mpg_by_hand(r));
    if (!(std::abs(l100 - l_per_100km_by_hand(r)) <= 1e-12 * l_per_100km_by_hand(r)))
      expect_equal(at + "L_per_100km", l100, l_per_100km_by_hand(r));
    expect_text(at + "limits_failed", row[c_fail], "");
    // The grid varies the mass, so must the fuel: rows in grid order.
    if (k > 0 && !(std::stod(row[c_fuel]) > std::stod(t.rows[k - 1][c_fuel]))) {
      std::cerr << at << ": fuel does not rise with mass\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}

int check_label(const std::vector<std::string>& a) {
  const nlohmann::json records = read_json(a.at(0));
  const auto spec = hevsim::io::load_vehicle(a.at(1));
  if (records.size() != 1) {
    std::cerr << a[0] << ": " << records.size() << " records, expected 1\n";
    return 1;
  }
  const auto& j = records[0];
  const double udds = mpg_by_hand(library_run(spec, a.at(2))), hwfet = mpg_by_hand(library_run(spec, a.at(3)));
  auto close = [](const std::string& what, double got, double want) {
    if (!(std::abs(got - want) <= 1e-12 * std::abs(want))) expect_equal(what, got, want);
  };
  close("unadjusted_mpg.city", j.at("unadjusted_mpg").at("city").get<double>(), udds);
  close("unadjusted_mpg.highway", j.at("unadjusted_mpg").at("highway").get<double>(), hwfet);
  // EPA's 2008 formulas and the 55/45 harmonic combination, written out here.
  const double city = 1.0 / (0.003259 + 1.1805 / udds), hwy = 1.0 / (0.001376 + 1.3466 / hwfet);
  close("epa2008_mpg.city", j.at("epa2008_mpg").at("city").get<double>(), city);
  close("epa2008_mpg.highway", j.at("epa2008_mpg").at("highway").get<double>(), hwy);
  close("epa2008_mpg.combined", j.at("epa2008_mpg").at("combined").get<double>(), 1.0 / (0.55 / city + 0.45 / hwy));
  close("epa1985_mpg.city", j.at("epa1985_mpg").at("city").get<double>(), 0.90 * udds);
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::cerr.precision(17);  // two doubles that differ may do so in the 17th digit
  try {
    if (args.size() >= 4 && args[0] == "run-json") return check_run_json({args.begin() + 1, args.end()});
    if (args.size() >= 5 && args[0] == "sweep") return check_sweep({args.begin() + 1, args.end()});
    if (args.size() == 5 && args[0] == "label") return check_label({args.begin() + 1, args.end()});
  } catch (const std::exception& e) {
    std::cerr << "hevsim_cli_check: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: hevsim_cli_check run-json|sweep|label ...\n";
  return 2;
}
