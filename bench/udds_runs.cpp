// Runs one vehicle of bench::for_each_vehicle (or one of the three Passat
// baselines) a given number of times over the UDDS, for instruction counts
// under callgrind (scripts/instructions): the count of 3 runs minus that of
// 1 run, halved, is the cost of one run without set-up and map loading.
//
//   udds_runs --list          the names, one a line
//   udds_runs NAME [RUNS]     simulates NAME RUNS times (default 1), prints the summed fuel (J)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "baselines.hpp"
#include "thesis_vehicles.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: udds_runs --list | NAME [RUNS]\n");
    return 2;
  }
  const std::string want = argv[1];
  const bool list = want == "--list";
  const int runs = argc > 2 ? std::atoi(argv[2]) : 1;
  if (!list && runs < 1) {
    std::fprintf(stderr, "udds_runs: RUNS must be >= 1, is '%s'\n", argv[2]);
    return 2;
  }
  const hevsim::drive_cycle udds = report::cycle("udds");
  double fuel_J = 0.0;
  bool found = false;
  auto each = [&](const std::string& name, auto&& run_once) {
    if (list) std::printf("%s\n", name.c_str());
    if (name != want) return;
    found = true;
    for (int i = 0; i < runs; ++i) fuel_J += run_once();
  };
  bench::for_each_vehicle([&](const std::string& name, const auto& pt) {
    each(name, [&] { return hevsim::simulate(pt, udds).fuel_J; });
  });
  const auto passat = bench::default_passat();
  const bench::hand_written_passat hand(passat);
  each("baseline/hand_written", [&] { return hand.run(udds).fuel_J; });
  const auto virt = bench::make_virtual_passat(passat);
  each("baseline/virtual", [&] { return hevsim::simulate(virt, udds).fuel_J; });
  const bench::speed_of_light light(passat);
  each("baseline/speed_of_light", [&] { return light.run(udds); });
  if (list) return 0;
  if (!found) {
    std::fprintf(stderr, "udds_runs: no vehicle '%s' (see --list)\n", want.c_str());
    return 2;
  }
  std::printf("%.17g\n", fuel_J);
  return 0;
}
