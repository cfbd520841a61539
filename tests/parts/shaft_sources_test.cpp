// Machines on the shaft and sources commanded by name (parts/sources.hpp,
// parts/shaft_machine.hpp, parts/engine_source.hpp, composed.hpp's settle
// pass), each step worked by hand on toy parts:
// - engine: idle 100 rad/s, full load 150 N·m at any speed, fuel 2000 W + 3 × crank power;
// - machine: envelope ±100 N·m at any speed, 90 % efficient both ways
//   (electrical = mechanical / 0.9 driving, × 0.9 generating);
// - final drive: ratio 2, efficiency 0.9 (÷ 0.9 toward the wheels' demand, × 0.9 braking);
// - an ideal pack (terminal = chemical power, no loss);
// - the road: a hand-made road demand, all of it inertia, at a wheel speed of 100 rad/s.
#include <doctest/doctest.h>

#include <hevsim/components/battery.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/parts/bus.hpp>
#include <hevsim/parts/composed.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/clutch.hpp>
#include <hevsim/parts/engine_source.hpp>
#include <hevsim/parts/shaft_machine.hpp>
#include <hevsim/parts/transmission.hpp>
#include <hevsim/parts/wheels.hpp>

#include <cstddef>

using namespace hevsim;
using namespace hevsim::parts;

namespace {

struct toy_engine {
  [[nodiscard]] double idle_speed() const noexcept { return 100.0; }
  [[nodiscard]] double max_torque(double) const noexcept { return 150.0; }
  [[nodiscard]] engine_fuel fuel(double w, double t) const noexcept { return {2000.0 + 3.0 * t * w, false, false}; }
  [[nodiscard]] double fuel_J_per_L() const noexcept { return 3.2e7; }
};

struct toy_machine {
  [[nodiscard]] motor_point run(double w, double t) const noexcept {
    const double m = t * w;
    const double e = m >= 0.0 ? m / 0.9 : m * 0.9;
    return {m, e, e - m, 0.9, false, false};
  }
  [[nodiscard]] double max_torque(double) const noexcept { return 100.0; }
  [[nodiscard]] double min_torque(double) const noexcept { return -100.0; }
};

struct ideal_pack {
  [[nodiscard]] battery_output step(battery_state& s, double p, double dt) const noexcept {
    s.soc -= p * dt / (300.0 * 10.0 * 3600.0);
    battery_output o;
    o.demand_W = o.terminal_W = o.chemical_W = p;
    o.terminal_V = o.ocv_V = 300.0;
    o.current_A = p / 300.0;
    return o;
  }
  [[nodiscard]] double max_discharge_W(const battery_state&) const noexcept { return 1e9; }
  [[nodiscard]] double nominal_voltage() const noexcept { return 300.0; }
  [[nodiscard]] double capacity_Ah() const noexcept { return 10.0; }
};

using toy_p2 = shaft_machine<"p2", toy_machine>;
using toy_p4 = shaft_machine<"p4", toy_machine>;

/// Commands the engine only; every machine keeps its default.
struct engine_only {
  [[maybe_unused]] static constexpr const char* name = "control";
  source_command engine{};
  template <class View>
  [[nodiscard]] source_command command(no_state&, const View&) const noexcept {
    return engine;
  }
};

/// Commands the engine and the rear machine by name, and keeps what it saw of the rear machine.
struct by_name {
  [[maybe_unused]] static constexpr const char* name = "control";
  struct state_type {
    machine_window seen{};
  };
  source_command engine{};
  machine_command rear{};
  template <class View>
  [[nodiscard]] auto command(state_type& s, const View& v) const noexcept {
    auto c = v.commands();
    c.template at<"engine">() = engine;
    c.template at<"p4">() = rear;
    s.seen = v.template window<"p4">();
    return c;
  }
};

// wheels → final drive → P2 machine → K0 → engine.
template <class Control>
using p2_car = composed<wheels, chain<final_drive, toy_p2, disconnect_clutch>, engine_source<toy_engine>,
                        dc_bus<ideal_pack>, Control>;
// wheels → P4 machine (ratio 3) → final drive → P2 machine → K0 → engine.
template <class Control>
using p2_p4_car = composed<wheels, chain<toy_p4, final_drive, toy_p2, disconnect_clutch>, engine_source<toy_engine>,
                           dc_bus<ideal_pack>, Control>;

// The body only checked: the road demand of each step is given by hand.
vehicle_body body() {
  vehicle_body b;
  b.mass_kg = 1500.0;
  return b;
}

template <class Control>
p2_car<Control> make_p2(Control c, toy_p2 p2 = {}) {
  return {{"toy", body(), 0.6}, wheels{}, chain(final_drive{2.0, 0.9}, p2, disconnect_clutch{}),
          engine_source<toy_engine>{}, dc_bus<ideal_pack>(ideal_pack{}), c};
}
template <class Control>
p2_p4_car<Control> make_p2_p4(Control c, toy_p4 p4) {
  return {{"toy", body(), 0.6}, wheels{}, chain(p4, final_drive{2.0, 0.9}, toy_p2{}, disconnect_clutch{}),
          engine_source<toy_engine>{}, dc_bus<ideal_pack>(ideal_pack{}), c};
}

const drive_cycle& one_sample() {
  static const drive_cycle c = [] {
    drive_cycle d;
    d.name = "hand";
    d.dt_s = 1.0;
    d.speed_mps = {10.0};
    return d;
  }();
  return c;
}

// The road asks `wheel_W` at 100 rad/s of the wheels.
road_demand road(double wheel_W, double wheel_rad_s = 100.0) { return {10.0, 0.0, wheel_rad_s, wheel_W, 0.0, 0.0, 0.0}; }

template <class PT>
typename PT::output_type step(const PT& pt, double wheel_W, double wheel_rad_s = 100.0) {
  auto s = pt.initial_state(one_sample());
  return pt.step(s, one_sample(), 0, road(wheel_W, wheel_rad_s));
}

template <class Out>
double residual(const Out& o) {
  double parts_W = 0.0;
  boost::hana::for_each(o.parts, [&](const auto& book) {
    hevsim::detail::for_each_member(book, [&](const char*, const auto& line) {
      if constexpr (requires { line.W; }) parts_W += line.W;
    });
  });
  return o.flows.total_sources() - o.flows.total_sinks() - o.flows.total_stored() - parts_W;
}

}  // namespace

TEST_CASE("P2 on the shaft: the engine delivers its command, the machine takes the rest of the demand at its place") {
  // Wheels 18 kW at 100 rad/s → final drive in: 200 rad/s, 18 000 / 0.9 = 20 000 W (loss 2000 W).
  // Engine coupled (200 >= idle 100): 12 kW = 60 N·m; the machine takes 20 000 − 12 000 = 8000 W = 40 N·m,
  // drawing 8000 / 0.9 = 8888.9 W; fuel 2000 + 3 × 12 000 = 38 000 W.
  const auto pt = make_p2(engine_only{{engine_mode::deliver, 12000.0}});
  const auto o = step(pt, 18000.0);
  const auto& sig = o.point;
  CHECK(boost::hana::at_c<1>(sig.chain).torque_Nm == doctest::Approx(40.0));
  CHECK(boost::hana::at_c<1>(sig.chain).electrical_W == doctest::Approx(8000.0 / 0.9));
  CHECK(boost::hana::at_c<2>(sig.chain).closed == 1.0);
  CHECK(sig.drive.engine_Nm == doctest::Approx(60.0));
  CHECK(sig.drive.engine_rad_s == doctest::Approx(200.0));
  CHECK(sig.drive.fuel_W == doctest::Approx(38000.0));
  CHECK(o.flows.sinks.final_drive == doctest::Approx(2000.0));
  CHECK(o.flows.sinks.machine_loss == doctest::Approx(8000.0 / 0.9 - 8000.0));
  CHECK(sig.battery.terminal_W == doctest::Approx(8000.0 / 0.9));
  CHECK(o.flows.sources.unserved == 0.0);
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(38000.0));
}

TEST_CASE("P2 on the shaft: a charge beyond the machine's envelope throttles the engine back") {
  // Demand at the final drive's input 4500 / 0.9 = 5000 W; the engine is asked 30 kW (150 N·m, its full load):
  // the machine would take −25 000 W = −125 N·m, beyond −100. Cut: the engine delivers 5000 + 100 × 200 = 25 000 W
  // (125 N·m), the machine −100 N·m returning 20 000 × 0.9 = 18 000 W; fuel 2000 + 75 000 = 77 000 W.
  const auto pt = make_p2(engine_only{{engine_mode::deliver, 30000.0}});
  const auto o = step(pt, 4500.0);
  CHECK(boost::hana::at_c<1>(o.point.chain).torque_Nm == doctest::Approx(-100.0));
  CHECK(o.point.drive.engine_Nm == doctest::Approx(125.0));
  CHECK(o.point.drive.fuel_W == doctest::Approx(77000.0));
  CHECK(o.point.battery.terminal_W == doctest::Approx(-18000.0));
  CHECK(boost::hana::at_c<2>(o.parts).torque_limit.hit);  // the machine's book (wheels, chain...)
  CHECK(o.flows.sources.unserved == doctest::Approx(0.0).scale(1.0));
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(77000.0));
}

TEST_CASE("P2 on the shaft: with the engine off the machine alone meets what it can, the wheels keep the rest") {
  // Wheels 27 kW → 30 000 W at 200 rad/s: 150 N·m, beyond 100. The machine gives 20 000 W; the chain is
  // proportional, so the wheels get 27 000 × 20 000 / 30 000 = 18 000 W and 9000 W is not delivered.
  // K0 open, no fuel.
  const auto pt = make_p2(engine_only{});
  const auto o = step(pt, 27000.0);
  CHECK(boost::hana::at_c<1>(o.point.chain).torque_Nm == doctest::Approx(100.0));
  CHECK(o.flows.sources.unserved == doctest::Approx(9000.0));
  CHECK(o.flows.sinks.final_drive == doctest::Approx(2000.0));
  CHECK(boost::hana::at_c<2>(o.point.chain).closed == 0.0);
  CHECK(o.point.drive.fuel_W == 0.0);
  CHECK(boost::hana::at_c<2>(o.parts).torque_limit.hit);
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(30000.0));
}

TEST_CASE("P2 on the shaft: below idle speed a running engine idles declutched and the machine drives") {
  // Wheels 9000 W at 40 rad/s → 10 000 W at 80 rad/s at K0, below idle: the engine idles (fuel 2000 W at
  // no load), K0 open. The machine alone would need 10 000 / 80 = 125 N·m, beyond 100: it gives 8000 W,
  // the wheels get 9000 × 8000 / 10 000 = 7200 W and 1800 W is not delivered.
  const auto pt = make_p2(engine_only{{engine_mode::deliver, 12000.0}});
  const auto o = step(pt, 9000.0, 40.0);
  CHECK(o.point.drive.engine_mode == static_cast<double>(engine_mode::idle));
  CHECK(o.point.drive.engine_rad_s == doctest::Approx(100.0));
  CHECK(o.point.drive.fuel_W == doctest::Approx(2000.0));
  CHECK(boost::hana::at_c<2>(o.point.chain).closed == 0.0);
  CHECK(boost::hana::at_c<1>(o.point.chain).shaft_W == doctest::Approx(8000.0));
  CHECK(o.flows.sources.unserved == doctest::Approx(1800.0));
}

TEST_CASE("shaft_machine: its own gear's loss is booked on its own line") {
  // Ratio 2, gear efficiency 0.8: the machine turns at 400 rad/s; its 8000 W share at the shaft takes
  // 8000 / 0.8 = 10 000 W of the machine (25 N·m), 2000 W lost in the gear, 10 000 / 0.9 drawn.
  toy_p2 p2{toy_machine{}, 2.0, 0.8};
  const auto pt = make_p2(engine_only{{engine_mode::deliver, 12000.0}}, p2);
  const auto o = step(pt, 18000.0);
  const auto& m = boost::hana::at_c<1>(o.point.chain);
  CHECK(m.speed_rad_s == doctest::Approx(400.0));
  CHECK(m.torque_Nm == doctest::Approx(25.0));
  CHECK(m.shaft_W == doctest::Approx(8000.0));
  CHECK(m.electrical_W == doctest::Approx(10000.0 / 0.9));
  CHECK(boost::hana::at_c<2>(o.parts).gear.W == doctest::Approx(2000.0));
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(38000.0));
}

TEST_CASE("sources by name: a rear machine's commanded torque is taken off the demand behind it") {
  // P4 at the wheels, ratio 3: 300 rad/s. Commanded 20 N·m = 6000 W at the wheels; the front carries
  // 18 000 − 6000 = 12 000 W → 13 333.3 W at the final drive's input; the engine 12 kW, the P2 1333.3 W.
  // The manager saw the P4's window before it decided: 300 rad/s, the wheels' 100 rad/s and 18 kW,
  // and 100 N·m × 300 rad/s = 30 kW at most.
  const auto pt = make_p2_p4(by_name{{engine_mode::deliver, 12000.0}, machine_command::torque(20.0)},
                             toy_p4{toy_machine{}, 3.0, 1.0});
  auto s = pt.initial_state(one_sample());
  const auto o = pt.step(s, one_sample(), 0, road(18000.0));
  CHECK(boost::hana::at_c<0>(o.point.chain).shaft_W == doctest::Approx(6000.0));
  CHECK(boost::hana::at_c<0>(o.point.chain).speed_rad_s == doctest::Approx(300.0));
  CHECK(boost::hana::at_c<2>(o.point.chain).shaft_W == doctest::Approx(12000.0 / 0.9 - 12000.0));
  CHECK(o.point.drive.engine_W == doctest::Approx(12000.0));
  CHECK(o.point.battery.terminal_W == doctest::Approx((6000.0 + 12000.0 / 0.9 - 12000.0) / 0.9));
  CHECK(s.control.seen.speed_rad_s == doctest::Approx(300.0));
  CHECK(s.control.seen.shaft_rad_s == doctest::Approx(100.0));
  CHECK(s.control.seen.demand.power_W == doctest::Approx(18000.0));
  CHECK(s.control.seen.max_shaft_W() == doctest::Approx(30000.0));
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(38000.0));
}

TEST_CASE("sources by name: of two machines left to balance, the first from the wheels takes the rest") {
  // Both machines at their default, balance: the P4 at the wheels balances, the P2 passes the shaft on.
  // The engine's 12 kW reaches the wheels through the final drive as 12 000 × 0.9 = 10 800 W; the P4 takes
  // 18 000 − 10 800 = 7200 W, 24 N·m at 300 rad/s; the engine delivers exactly its command.
  const auto pt = make_p2_p4(engine_only{{engine_mode::deliver, 12000.0}}, toy_p4{toy_machine{}, 3.0, 1.0});
  const auto o = step(pt, 18000.0);
  CHECK(boost::hana::at_c<0>(o.point.chain).torque_Nm == doctest::Approx(24.0));
  CHECK(boost::hana::at_c<2>(o.point.chain).torque_Nm == 0.0);
  CHECK(o.point.drive.engine_W == doctest::Approx(12000.0));
  CHECK(o.flows.sinks.final_drive == doctest::Approx(1200.0));
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(38000.0));
}

TEST_CASE("sources by name: a commanded torque beyond the envelope is held at it and counted") {
  const auto pt = make_p2_p4(by_name{{engine_mode::deliver, 12000.0}, machine_command::torque(150.0)},
                             toy_p4{toy_machine{}, 3.0, 1.0});
  const auto o = step(pt, 40000.0);
  CHECK(boost::hana::at_c<0>(o.point.chain).torque_Nm == doctest::Approx(100.0));
  const auto& p4 = boost::hana::at_c<1>(o.parts);  // wheels, then the chain's first part
  CHECK(p4.torque_limit.hit);
  CHECK(p4.torque_limit.excess == doctest::Approx(50.0));
}

TEST_CASE("shaft_machine: unnamed by the manager, braking, it regenerates its brake share") {
  // Wheels −10 kW; brake share 0.3: the P4 takes −3000 W at the wheels (−10 N·m at 300 rad/s). The front
  // carries −7000 W → −6300 W at the final drive's input, which the P2 takes with the engine off.
  toy_p4 p4{toy_machine{}, 3.0, 1.0, machine_command::torque(0.0), 0.3};
  const auto pt = make_p2_p4(engine_only{}, p4);
  const auto o = step(pt, -10000.0);
  CHECK(boost::hana::at_c<0>(o.point.chain).torque_Nm == doctest::Approx(-10.0));
  CHECK(boost::hana::at_c<2>(o.point.chain).shaft_W == doctest::Approx(-6300.0));
  CHECK(o.point.battery.terminal_W == doctest::Approx(-(3000.0 + 6300.0) * 0.9));
  CHECK(o.flows.sinks.brakes == doctest::Approx(0.0).scale(1.0));
  CHECK(residual(o) == doctest::Approx(0.0).epsilon(1e-12).scale(10000.0));
}

TEST_CASE("shaft_machine: a ratio, gear efficiency or brake share out of its range is refused by name") {
  CHECK_THROWS_WITH_AS(make_p2(engine_only{}, toy_p2{toy_machine{}, 1.0, 1.2}),
                       doctest::Contains("shaft_machine 'p2': gear_efficiency"), data_error);
  CHECK_THROWS_WITH_AS(make_p2_p4(engine_only{}, toy_p4{toy_machine{}, 3.0, 1.0, machine_command::torque(0.0), 1.5}),
                       doctest::Contains("shaft_machine 'p4': brake_share"), data_error);
  CHECK_THROWS_WITH_AS(make_p2(engine_only{}, toy_p2{toy_machine{}, 0.0, 1.0}),
                       doctest::Contains("shaft_machine 'p2': ratio"), data_error);
}

TEST_CASE("mild_hybrid_control: at rest it stops the engine only from soc_low up, and braking the engine is motored") {
  // soc_low 0.45, target 0.6, gain 20 kW: driving 10 kW at SoC 0.5 with 300 W of loads asks
  // 10 000 + 300 + 20 000 × 0.1 = 12 300 W.
  const mild_hybrid_control m{};
  const engine_source<toy_engine> engine{};
  drive_cycle c;
  c.name = "hand";
  c.dt_s = 1.0;
  c.speed_mps = {0.0};
  const road_demand rest{};
  auto command = [&](bool moving, double soc, const engine_source_preview& pv) {
    const step_context ctx{c, 0, 1.0, true, rest, moving};
    no_state none;
    return m.command(none, control_view<engine_source<toy_engine>, engine_source_preview>{ctx, soc, pv.in, engine, pv,
                                                                                         300.0});
  };
  const engine_source_preview none{{0.0, 0.0}, 0.0};
  CHECK(command(false, 0.50, none).mode == engine_mode::off);
  CHECK(command(false, 0.40, none).mode == engine_mode::idle);
  const engine_source_preview driving{{200.0, 10000.0}, 30000.0};
  const source_command d = command(true, 0.5, driving);
  CHECK(d.mode == engine_mode::deliver);
  CHECK(d.power_W == doctest::Approx(12300.0));
  const engine_source_preview braking{{200.0, -5000.0}, 30000.0};
  const source_command b = command(true, 0.5, braking);
  CHECK(b.mode == engine_mode::deliver);
  CHECK(b.power_W < -1e9);  // below any closed-throttle power: held there by engine_source
}
