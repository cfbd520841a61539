// A fuel-cell hybrid composed from parts: the 2016 Toyota Mirai (FASTSim
// database row) on the FTP, HWFET and US06, uncorrected and SoC-corrected,
// with its hydrogen use. See examples/vehicles/toyota_mirai_2016.hpp.
#include "vehicles/toyota_mirai_2016.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] { return std::vector{vehicles::run_mirai_2016()}; },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, vehicles::composed_columns);
        report::print_soc_corrections(os, v);
        vehicles::print_hydrogen(os, v);
      });
}
