// compile_ok.part_missing_member: a shaft part with every member ShaftPart asks
// for (name, flow_type, solve, free, book) composes. Twin of _ko.cpp, which lacks `free`.
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/electric_machine.hpp>

namespace hp = hevsim::parts;

struct coupling {
  static constexpr const char* name = "coupling";
  struct flow_type {
    hp::shaft in;
  };
  [[nodiscard]] flow_type solve(const hp::step_context&, const hp::no_state&, const hp::shaft& out) const noexcept {
    return {out};
  }
  [[nodiscard]] static flow_type free(const flow_type& f) noexcept { return {{f.in.speed_rad_s, 0.0}}; }
  void book(const flow_type&, hp::part_io<coupling>) const noexcept {}
};

using car = hp::composed<hp::wheels, hp::chain<coupling>, hp::electric_machine<hevsim::map_motor>,
                         hp::dc_bus<hevsim::thesis_battery, hp::bus_accessories>, hp::no_control>;

// Never run: the call instantiates composed and its step, so the static_asserts in
// both are evaluated.
void instantiate(const car& c, car::state_type& s, const hevsim::drive_cycle& cycle) { (void)c.step(s, cycle, 0); }
