// label: EPA fuel-economy label figures of vehicle files.
//
//   label [--check] [--json FILE] [VEHICLE.json ...]
//
// Builds each vehicle file (hevsim::vehicle::build_vehicle), runs the UDDS
// and HWFET, and prints the unadjusted dynamometer figures beside the 2008
// and 1985 label figures (EPA kWh/mi and MPGe for battery EVs), then each
// vehicle's assumptions. Without files: every data/vehicles/*.json. With
// --check and no files: a few vehicles of each architecture (and the A/B/C
// example), checked for a closed energy balance and physical sanity; the
// tables are not printed; --check also fails a vehicle that misses the trace
// by more than 2 % of its road-load energy (otherwise such vehicles are
// listed under the tables). --json FILE writes one record per vehicle.
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/label_report.hpp"

int main(int argc, char** argv) {
  bool check_only = false;
  std::string json_path;
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--check") == 0)
      check_only = true;
    else if (std::strcmp(argv[a], "--json") == 0 && a + 1 < argc)
      json_path = argv[++a];
    else if (argv[a][0] == '-') {
      std::cerr << "usage: " << argv[0] << " [--check] [--json FILE] [VEHICLE.json ...]\n";
      return 2;
    } else
      files.emplace_back(argv[a]);
  }
  try {
    if (files.empty() && check_only) {
      for (const char* f : {"2016_toyota_corolla_4cyl_2wd", "2020_vw_golf_2_0tdi", "2016_toyota_prius_two_fwd",
                            "2016_kia_optima_hybrid", "2017_chevrolet_bolt", "2022_tesla_model_3_rwd"})
        files.push_back(report::data(std::string("vehicles/") + f + ".json"));
      files.push_back(report::data("vehicles/examples/compact_sedan_abc.json"));
    } else if (files.empty()) {
      files = report::vehicle_files(report::data("vehicles"));
    }
    const auto entries = report::run_labels(files);
    if (!check_only) {
      report::print_labels(std::cout, entries);
      std::cout << "Against FASTSim's published label figures:\n\n";
      (void)report::compare_published(
          std::cout, entries,
          report::load_published_labels(report::data("vehicles/fastsim_published_label_values.csv")));
    }
    if (!json_path.empty()) {
      std::ofstream f(json_path);
      if (!f) {
        std::cerr << "cannot write " << json_path << "\n";
        return 1;
      }
      f << report::labels_json(entries).dump(2) << "\n";
    }
    if (!report::check_labels(entries, std::cerr, check_only)) {
      std::cerr << "check failed\n";
      return 1;
    }
    if (check_only) std::cout << entries.size() << " vehicles: balances closed, figures in range\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
