// 1994 Mercury Sable (thesis §4.1): 1633 kg, Cd 0.32, A 2.05 m², μ 0.0075,
// Saturn 1.9 L DOHC map scaled to 3.1 L, 4-speed automatic, final drive 4.5.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[4], cycles)};
  });
}
