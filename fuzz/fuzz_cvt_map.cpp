// libFuzzer target: load_cvt_map on arbitrary bytes; accepted data are
// also built into a pushbelt_cvt (which may reject them with a data_error)
// and solved once.
#include <hevsim/components/cvt.hpp>
#include <hevsim/io/json_data.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    const hevsim::cvt_map_data d = hevsim::io::load_cvt_map(in, "fuzz.json");
    const hevsim::pushbelt_cvt c(d, {});
    (void)c.solve(d.ratio[0], 20.0, 10000.0);
  });
}
