// The 1997 WVU FutureCar, a series hybrid (thesis §4.2): fuel economy
// uncorrected and SoC-corrected, and electric consumption in EV mode, next
// to the thesis's numbers. See examples/vehicles/wvu_futurecar_1997.hpp.
#include "vehicles/wvu_futurecar_1997.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] { return std::vector{vehicles::run_futurecar_1997(), vehicles::run_futurecar_1997_ev()}; },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, v.quantity == "Wh/mi" ? vehicles::ev_columns : vehicles::futurecar_columns);
        if (!v.derived_records.empty()) report::print_soc_corrections(os, v);
      });
}
