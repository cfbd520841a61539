// The Saturn SL with manual, automatic and push-belt CVT side by side on
// every thesis cycle (thesis §3.3.3, §4.4). See
// examples/vehicles/saturn_transmissions.hpp.
#include "vehicles/saturn_transmissions.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] { return std::vector{vehicles::run_saturn_transmissions()}; },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, vehicles::saturn_transmission_columns);
      });
}
