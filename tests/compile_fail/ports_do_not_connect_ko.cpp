// compile_fail.ports_do_not_connect: a bus source whose bus_W takes a bare set point
// (double) instead of the energy manager's source_command is neither a BusSource nor a
// BusLoad: composed's BusPart static_assert must refuse it. Twin of _ok.cpp.
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/electric_machine.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hp = hevsim::parts;

struct range_extender {
  static constexpr const char* name = "range_extender";
  // Power drawn from the bus (< 0: supplied).
  [[nodiscard]] double bus_W(const hp::step_context&, hp::no_state&, double set_point_W,
                             hp::part_io<range_extender>) const noexcept {
    return -set_point_W;
  }
};

using car = hp::composed<hp::wheels,
                         hp::chain<hp::stepped_transmission<hevsim::stepped_gearbox<1>, hevsim::least_power_gear>>,
                         hp::electric_machine<hevsim::map_motor>,
                         hp::dc_bus<hevsim::thesis_battery, hp::bus_accessories, range_extender>, hp::no_control>;

// Never run: the call instantiates composed and its step, so the static_asserts in
// both are evaluated.
void instantiate(const car& c, car::state_type& s, const hevsim::drive_cycle& cycle) { (void)c.step(s, cycle, 0); }
