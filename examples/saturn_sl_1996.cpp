// 1996 Saturn SL coupe (thesis §4.1): 1300 kg, Cd 0.29, A 1.9 m², μ 0.0075,
// Saturn 1.9 L DOHC map (ADVISOR FC_SI95), 5-speed manual, final drive 4.8.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[2], cycles)};
  });
}
