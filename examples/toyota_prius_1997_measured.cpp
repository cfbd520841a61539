// The Japanese 1997 Prius rebuilt from its measured parts (ADVISOR data),
// with the engine on its best-efficiency line, on the thesis's cycles, with
// the component operating ranges. See examples/vehicles/toyota_prius_1997.hpp.
#include "vehicles/toyota_prius_1997.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] { return std::vector{vehicles::run_prius_1997_measured()}; },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, vehicles::prius_measured_columns);
        report::print_soc_corrections(os, v);
        vehicles::print_prius_ranges(os, v, 4000, 5500, 6000);
      });
}
