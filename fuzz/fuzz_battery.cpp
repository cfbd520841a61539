// libFuzzer target: load_battery_module on arbitrary bytes; accepted data
// are also built into a one-module rint_battery at the first temperature
// (which may reject them with a data_error) and stepped once each way.
#include <hevsim/components/battery.hpp>
#include <hevsim/io/json_data.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    const hevsim::battery_module_data m = hevsim::io::load_battery_module(in, "fuzz.json");
    hevsim::rint_battery::params p;
    p.temperature_C = m.temperature_C[0];
    const hevsim::rint_battery b(m, p);
    hevsim::battery_state s{0.5};
    (void)b.step(s, 1.0e6, 1.0);
    (void)b.step(s, -1.0e6, 1.0);
  });
}
