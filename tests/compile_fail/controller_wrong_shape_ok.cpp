// compile_ok.controller_wrong_shape: an energy manager whose command(state, view) is
// noexcept and returns a source_command models EnergyManager. Twin of _ko.cpp, whose
// command may throw: nothing else would refuse it, only the EnergyManager
// static_assert in composed::step.
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/electric_machine.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hp = hevsim::parts;

struct hold_off {
  static constexpr const char* name = "control";
  template <class View>
  [[nodiscard]] hp::source_command command(hp::no_state&, const View&) const noexcept {
    return {};
  }
};

using car = hp::composed<hp::wheels,
                         hp::chain<hp::stepped_transmission<hevsim::stepped_gearbox<1>, hevsim::least_power_gear>>,
                         hp::electric_machine<hevsim::map_motor>,
                         hp::dc_bus<hevsim::thesis_battery, hp::bus_accessories>, hold_off>;

// Never run: the call instantiates composed and its step, so the static_asserts in
// both are evaluated.
void instantiate(const car& c, car::state_type& s, const hevsim::drive_cycle& cycle) { (void)c.step(s, cycle, 0); }
