// docs/design.md §5.8, "Writing a machine, a storage, a converter and a
// manager": the code of each example is compiled and run here, and a test
// checks that every C++ block of that section is, line for line, in this
// file or in examples/vehicles/architectures.hpp (the converter), so the
// document cannot drift from code that compiles.
#include <doctest/doctest.h>

#include "vehicles/architectures.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// design.md: machine
/// A machine of one efficiency at every operating point, within a torque
/// envelope: an ElectricMachineModel, so shaft_machine places it anywhere.
struct constant_efficiency_machine {
  double max_torque_Nm = 150.0;  ///< > 0, both ways
  double efficiency = 0.9;       ///< (0, 1]

  [[nodiscard]] hevsim::motor_point run(double w, double t) const noexcept {
    const double mech = t * w;
    const double elec = mech >= 0.0 ? mech / efficiency : mech * efficiency;
    return {mech, elec, elec - mech, efficiency, false, false};
  }
  [[nodiscard]] double max_torque(double) const noexcept { return max_torque_Nm; }
  [[nodiscard]] double min_torque(double) const noexcept { return -max_torque_Nm; }
};
static_assert(hevsim::parts::ElectricMachineModel<constant_efficiency_machine>);
// A rear axle machine on a 9:1 reduction of 97 %, regenerating 30 % of the braking.
using rear_machine = hevsim::parts::shaft_machine<"p4", constant_efficiency_machine>;
// design.md: end

// design.md: storage
/// An ideal flywheel beside the battery (a BusStorage): it takes what the
/// bus asks beyond `battery_W` either way, while it holds energy, losing
/// `loss_fraction` of what passes.
struct flywheel {
  static constexpr const char* name = "flywheel";
  double capacity_J = 500e3;    ///< > 0
  double battery_W = 10000.0;   ///< the battery's share either way, W; >= 0
  double loss_fraction = 0.05;  ///< [0, 1)

  struct state_type {
    double energy_J = 250e3;
  };
  struct book_type {
    BOOST_HANA_DEFINE_STRUCT(book_type, (hevsim::part_storage, stored), (hevsim::part_sink, loss));
  };

  [[nodiscard]] double take(const hevsim::parts::step_context& ctx, state_type& s, double demand_W,
                            hevsim::parts::part_io<flywheel> io) const noexcept {
    const double want = demand_W > battery_W ? demand_W - battery_W : demand_W < -battery_W ? demand_W + battery_W : 0.0;
    // At the rotor: more than delivered when discharging, less than taken when charging.
    const double rotor = want >= 0.0 ? want / (1.0 - loss_fraction) : want * (1.0 - loss_fraction);
    const double held = std::clamp(rotor * ctx.dt_s, s.energy_J - capacity_J, s.energy_J) / ctx.dt_s;
    const double delivered = held >= 0.0 ? held * (1.0 - loss_fraction) : held / (1.0 - loss_fraction);
    s.energy_J -= held * ctx.dt_s;
    io.own.stored.W += -held;
    io.own.loss.W += held - delivered;
    return delivered;
  }
};
static_assert(hevsim::parts::BusStorage<flywheel> && hevsim::parts::BusPart<flywheel>);
// design.md: end

// design.md: manager
/// A manager of a P2 with a rear machine: the engine as p2_control decides;
/// the rear machine drives alone below `rear_only_W` at its place and
/// regenerates all it can (its own default is left for nothing).
struct rear_first {
  static constexpr const char* name = "control";
  using state_type = hevsim::parts::engine_switch;

  hevsim::parts::p2_control front{};
  double rear_only_W = 6000.0;  ///< W

  template <class View>
  [[nodiscard]] auto command(state_type& s, const View& v) const noexcept {
    auto c = v.commands();                     // every source at its default
    const auto& rear = v.template window<"p4">();  // its speed, envelope and the demand at its place
    const double demand = rear.demand.power_W;
    if (demand > 0.0 && demand <= rear_only_W && rear.max_shaft_W() >= demand) {
      c.template at<"p4">() = hevsim::parts::machine_command::torque(rear.torque_for(demand));
      s.step(false, true, v.ctx.dt_s, front.min_switch_s);  // the engine stops (or stays off)
      c.template at<"engine">() = {};
    } else {
      c.template at<"engine">() = front.command(s, v);
      if (demand < 0.0) c.template at<"p4">() = hevsim::parts::machine_command::torque(rear.torque_for(demand));
    }
    return c;
  }
};
// design.md: end

using hybrid_with_rear = hevsim::parts::composed<
    hevsim::parts::wheels,
    hevsim::parts::chain<rear_machine, hevsim::parts::stepped_transmission<hevsim::stepped_gearbox<6>, hevsim::hysteresis_shift>,
                         hevsim::parts::shaft_machine<"p2">, hevsim::parts::disconnect_clutch>,
    hevsim::parts::engine_source<hevsim::map_engine<hevsim::linear_interp>>,
    hevsim::parts::dc_bus<hevsim::rint_battery, vehicles::dc_dc_12v, flywheel>, rear_first>;

const std::string data_dir = HEVSIM_DATA_DIR;

// The P2 example of architectures.hpp with this file's rear machine, flywheel and manager.
hybrid_with_rear make_hybrid_with_rear() {
  const auto p2 = vehicles::make_p2_hybrid(data_dir);
  const auto& gearbox = p2.shaft_part<0>();
  rear_machine rear{constant_efficiency_machine{}, 9.0, 0.97, hevsim::parts::machine_command::torque(0.0), 0.3};
  return {p2.parameters(),
          hevsim::parts::wheels{},
          hevsim::parts::chain(rear, gearbox, p2.shaft_part<1>(), hevsim::parts::disconnect_clutch{}),
          p2.drive(),
          hevsim::parts::dc_bus(p2.battery(), vehicles::dc_dc_12v{}, flywheel{}),
          rear_first{}};
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("writing parts: a machine model, a storage, a converter and a manager compose and run the UDDS") {
  const auto car = make_hybrid_with_rear();
  const hevsim::drive_cycle udds = hevsim::io::load_cycle(data_dir + "/cycles/udds.csv");
  const hevsim::run_result r = hevsim::simulate(car, udds);
  double key_on_s = 0.0;
  for (std::size_t k = 0; k < udds.size(); ++k) key_on_s += udds.key_is_on(k) ? udds.dt_s : 0.0;
  CHECK(r.balance_residual() < 1e-12);
  // The flywheel's ledger: what left its rotor went to the bus or was lost (over the run, with its own lines).
  const auto* stored = r.parts.account("flywheel.stored");
  const auto* loss = r.parts.account("flywheel.loss");
  REQUIRE(stored != nullptr);
  REQUIRE(loss != nullptr);
  CHECK(loss->J >= 0.0);
  CHECK(r.parts.account("p4.gear")->J > 0.0);  // the rear machine worked through its reduction
  CHECK(r.parts.account("dcdc.loss")->J == doctest::Approx((500.0 / 0.92 - 500.0) * key_on_s));
}

TEST_CASE("writing parts: every C++ block of design.md §5.8 is code compiled here or in architectures.hpp") {
  const std::string root = std::string(HEVSIM_TEST_DATA_DIR) + "/../..";
  const auto doc = lines_of(root + "/docs/design.md");
  std::vector<std::string> code = lines_of(__FILE__);
  const auto arch = lines_of(root + "/examples/vehicles/architectures.hpp");
  code.insert(code.end(), arch.begin(), arch.end());
  auto begin = std::find(doc.begin(), doc.end(), "### 5.8 Writing a machine, a storage, a converter and a manager");
  REQUIRE(begin != doc.end());
  auto end = std::find_if(begin + 1, doc.end(), [](const std::string& l) { return l.rfind("## ", 0) == 0 || l.rfind("### ", 0) == 0; });
  int blocks = 0;
  for (auto it = begin; it != end; ++it) {
    if (*it != "```cpp") continue;
    ++blocks;
    auto close = std::find(it + 1, end, "```");
    REQUIRE(close != end);
    // The block's lines, in order and contiguous, somewhere in the code.
    const std::vector<std::string> block(it + 1, close);
    const bool found = std::search(code.begin(), code.end(), block.begin(), block.end()) != code.end();
    INFO("block starting: ", block.empty() ? std::string() : block.front());
    CHECK(found);
    it = close;
  }
  CHECK(blocks == 4);
}
