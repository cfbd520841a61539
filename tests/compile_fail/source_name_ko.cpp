// compile_fail.source_name: a manager that commands a source by a name no part of the
// composition has ("p5" where the chain holds "p4") must be refused at compile time by
// source_commands::at's static_assert, not run as a command to nothing. Twin of _ok.cpp.
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/clutch.hpp>
#include <hevsim/parts/engine_source.hpp>
#include <hevsim/parts/shaft_machine.hpp>
#include <hevsim/parts/transmission.hpp>

namespace hp = hevsim::parts;

struct rear_only {
  static constexpr const char* name = "control";
  template <class View>
  [[nodiscard]] auto command(hp::no_state&, const View& v) const noexcept {
    auto c = v.commands();
    c.template at<"p5">() = hp::machine_command::torque(10.0);
    return c;
  }
};

using car = hp::composed<hp::wheels,
                         hp::chain<hp::shaft_machine<"p4">, hp::final_drive, hp::shaft_machine<"p2">,
                                   hp::disconnect_clutch>,
                         hp::engine_source<hevsim::map_engine<hevsim::linear_interp>>,
                         hp::dc_bus<hevsim::thesis_battery, hp::bus_accessories>, rear_only>;

// Never run: the call instantiates composed and its step, so the static_asserts in
// both are evaluated.
void instantiate(const car& c, car::state_type& s, const hevsim::drive_cycle& cycle) { (void)c.step(s, cycle, 0); }
