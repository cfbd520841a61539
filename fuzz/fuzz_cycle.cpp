// libFuzzer target: load_cycle on arbitrary bytes; an accepted cycle must
// also pass its own validation, then the plausibility checks the front ends
// run (io::check_cycle).
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/vehicle/plausibility.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    const hevsim::drive_cycle c = hevsim::io::load_cycle(in, "fuzz.csv");
    c.validate();
    (void)c.distance_m();
    (void)hevsim::io::check_cycle(c, "fuzz.csv");
  });
}
