// libFuzzer target: load_engine_map on arbitrary bytes; accepted data are
// also built into a map_engine (which may reject them with a data_error)
// and looked up once inside and once outside the map.
#include <hevsim/components/map_engine.hpp>
#include <hevsim/io/json_data.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    const hevsim::engine_map_data d = hevsim::io::load_engine_map(in, "fuzz.json");
    const hevsim::map_engine<> e(d, {d.idle_speed_rad_s.value_or(100.0)});
    (void)e.fuel(d.speed_rad_s[0], d.torque_Nm[0]);
    (void)e.fuel(2.0 * e.max_speed() + 1.0, -1.0);
    (void)e.max_torque(d.curve_speed_rad_s[0]);
  });
}
