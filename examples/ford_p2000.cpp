// Ford P2000 (thesis §4.1): 907 kg, Cd 0.29, A 1.9 m², μ 0.0055, VW 1.9 L TDI map
// (ADVISOR FC_CI67) scaled to 1.2 L at constant BMEP, 5-speed manual, final drive 4.8.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[1], cycles)};
  });
}
