// 1996 Chevrolet Lumina (thesis §4.1): 1500 kg, Cd 0.30, A 2.05 m², μ 0.0075,
// Saturn 1.9 L DOHC map scaled to 3.4 L, 4-speed automatic, final drive 4.5.
// The scaled torque axis tops 200 N·m, so the thesis variant applies its ×1.1.
// Runs FTP (with soak), HWFET, US06 and 45/70 mph in the thesis and default
// variants and prints them next to the thesis's numbers.
#include "vehicles/thesis_conventional.hpp"

int main(int argc, char** argv) {
  return report::example_main(argc, argv, [] {
    const auto cycles = vehicles::thesis_cycles();
    return std::vector{vehicles::run_conventional(vehicles::thesis_conventional_vehicles()[3], cycles)};
  });
}
