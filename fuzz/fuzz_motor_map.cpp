// libFuzzer target: load_motor_map on arbitrary bytes; accepted data are
// also built into a map_motor (which may reject them with a data_error)
// and run once on the map and once far outside it, both models.
#include <hevsim/components/map_motor.hpp>
#include <hevsim/io/json_data.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hevsim_fuzz::run(data, size, [](std::istream& in) {
    const hevsim::motor_map_data d = hevsim::io::load_motor_map(in, "fuzz.json");
    const hevsim::map_motor m(d);
    (void)m.run(d.speed_rad_s[0], d.torque_Nm[0]);
    (void)m.run<hevsim::motor_model::thesis>(2.0 * m.max_speed() + 1.0, 2.0 * m.map_torque_max() + 1.0);
    (void)m.max_torque(d.curve_speed_rad_s[0]);
  });
}
