// The 1997 Toyota Prius in the thesis's configuration (thesis §4.4):
// FUDS, HWFET, US06, Japan 10-15 and 45/70 mph, uncorrected and
// SoC-corrected, next to the thesis's numbers, with the component operating
// ranges. See examples/vehicles/toyota_prius_1997.hpp.
#include "vehicles/toyota_prius_1997.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] { return std::vector{vehicles::run_prius_1997()}; },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, vehicles::prius_columns);
        report::print_soc_corrections(os, v);
        vehicles::print_prius_ranges(os, v, 6000, 5500, 7500);
      });
}
