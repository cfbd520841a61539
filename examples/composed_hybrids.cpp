// Architectures the thesis did not have, each one `using` declaration of
// parts: a P0 48 V mild hybrid, a P1, a P2 and a P3 parallel hybrid with a
// 6-speed automatic, a P2 + P4 through-the-road plug-in, a power split with
// a rear machine, a series hybrid with an ultracapacitor beside its battery,
// and a two-motor series-parallel hybrid with a lock-up clutch, on the FTP, HWFET
// and US06, uncorrected and SoC-corrected. See examples/vehicles/
// architectures.hpp and composed_hybrids.hpp.
#include "vehicles/composed_hybrids.hpp"

int main(int argc, char** argv) {
  return report::example_main(
      argc, argv, [] {
        return std::vector{vehicles::run_p0_mild_hybrid(),  vehicles::run_p1_hybrid(),
                           vehicles::run_p2_hybrid(),       vehicles::run_p3_hybrid(),
                           vehicles::run_p2_p4_plug_in(),   vehicles::run_split_p4_hybrid(),
                           vehicles::run_series_ucap_hybrid(), vehicles::run_two_motor_hybrid()};
      },
      [](std::ostream& os, const report::vehicle_report& v) {
        report::print_table(os, v, vehicles::composed_columns);
        report::print_soc_corrections(os, v);
      });
}
