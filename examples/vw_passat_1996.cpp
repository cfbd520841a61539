// 1996 VW Passat TDI (thesis §4.1): 1474 kg, Cd 0.34, A 1.9 m², μ 0.0065,
// VW 1.9 L TDI map (ADVISOR FC_CI67), 5-speed manual, final drive 4.8.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[0], cycles)};
  });
}
