// 1994 Mercury Sable AIV, the aluminium-intensive Sable (thesis §4.1): 1534 kg,
// otherwise as the Sable: Saturn map scaled to 3.1 L, 4-speed automatic.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[5], cycles)};
  });
}
