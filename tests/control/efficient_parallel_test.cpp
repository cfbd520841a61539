// Unit tests for parts::efficient_parallel_control (parts/control.hpp) and
// best_torque_curve (control/cvt_ratio.hpp): each decision of the manager
// on a hand-made view, and the best-efficiency torque of a hand map whose
// efficiency peaks at its middle torque row.
#include <doctest/doctest.h>

#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/parts/control.hpp>

#include "support/test_support.hpp"

using namespace hevsim;
using hevsim_test::vec;

namespace {

/// Efficiency 0.25, 0.35 and 0.30 at 10, 30 and 50 N·m at both speeds
/// (fuel W = T·ω/η; LHV 40 000 J/g), full load 50 N·m: between rows the
/// fuel is linear in torque, so η = T·ω/fuel is monotone on each segment
/// and the best torque is the middle row's, 30 N·m, at every speed.
map_engine<linear_interp> peaked_engine() {
  engine_map_data d;
  d.id = "peaked";
  d.fuel = "gasoline";
  d.displacement_L = 1.0;
  d.speed_rad_s = vec({100.0, 200.0});
  d.torque_Nm = vec({10.0, 30.0, 50.0});
  d.fuel_rate_g_per_s.resize(3, 2);
  const double lhv = 40000.0;
  const double eta[3] = {0.25, 0.35, 0.30};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) d.fuel_rate_g_per_s(i, j) = d.torque_Nm[i] * d.speed_rad_s[j] / eta[i] / lhv;
  d.curve_speed_rad_s = vec({100.0, 200.0});
  d.max_torque_Nm = vec({50.0, 50.0});
  d.closed_throttle_torque_Nm = vec({-5.0, -8.0});
  d.lhv_J_per_g = lhv;
  d.density_g_per_L = 750.0;
  return map_engine<linear_interp>(d, {100.0});
}

/// A motor whose envelope is 100 N·m at every speed.
struct flat_motor {
  [[nodiscard]] double max_torque(double) const noexcept { return 100.0; }
};
struct fake_drive {
  flat_motor motor{};
  double motor_ratio = 2.0;
};
struct fake_preview {
  fake_preview(double w = 200.0, double p = 0.0) : shaft_rad_s(w), shaft_W(p), in{w, p} {}
  double shaft_rad_s;
  double shaft_W;
  parts::shaft in;  // the same shaft, as an engine_source's preview names it
};

/// What the manager reads of a step.
struct fake_view {
  const parts::step_context& ctx;
  double soc;
  const fake_drive& drive;
  fake_preview preview;
  double loads_W;
  /// The machine "motor" on the shaft: 100 N·m at twice the shaft's speed.
  template <parts::fixed_name N>
  [[nodiscard]] parts::machine_window window() const noexcept {
    parts::machine_window w;
    w.shaft_rad_s = preview.shaft_rad_s;
    w.speed_rad_s = preview.shaft_rad_s * drive.motor_ratio;
    w.max_Nm = drive.motor.max_torque(w.speed_rad_s);
    w.min_Nm = -w.max_Nm;
    w.demand = preview.in;
    w.turning = true;
    return w;
  }
};

struct fixture {
  drive_cycle cycle{"flat", 1.0, {0.0, 10.0, 10.0}, {}, {}, false};
  road_demand road{};
  fake_drive drive{};

  /// The manager's command for a view at `soc` with `shaft_W` demanded at 200 rad/s.
  parts::source_command ask(const parts::efficient_parallel_control& c, parts::efficient_parallel_control::state_type& s,
                            double soc, double shaft_W, bool moving = true, bool key = true) const {
    const parts::step_context ctx{cycle, 1, 1.0, key, road, moving};
    return c.command(s, fake_view{ctx, soc, drive, {200.0, shaft_W}, 500.0});
  }
};

/// The manager with round numbers: target 0.6 (0.45-0.75), 10 kW/unit SoC,
/// on above 7 kW, off below 3.5 kW, 5 s between switches, best torque 30 N·m.
parts::efficient_parallel_control manager() {
  parts::efficient_parallel_control c;
  c.best_torque = best_torque_curve(peaked_engine());
  c.charge_gain_W = 10000.0;
  return c;
}

}  // namespace

TEST_CASE("best_torque_curve: the torque of best efficiency at each speed, within full load") {
  const best_torque_curve b(peaked_engine());
  CHECK(b.torque_at(100.0) == doctest::Approx(30.0));
  CHECK(b.torque_at(150.0) == doctest::Approx(30.0));
  CHECK(b.torque_at(200.0) == doctest::Approx(30.0));
}

TEST_CASE("efficient_parallel_control: off below the start request, on above it at the request") {
  const fixture f;
  const auto c = manager();
  parts::efficient_parallel_control::state_type s;
  // Request = 6000 + 500 W of loads + 10 000·(0.6 − 0.6) = 6.5 kW < 7 kW: electric.
  CHECK(f.ask(c, s, 0.6, 6000.0).mode == engine_mode::off);
  // 9.5 kW > 7 kW: the engine starts and delivers the request (above its
  // best-efficiency power 30 N·m × 200 rad/s = 6 kW).
  const parts::source_command on = f.ask(c, s, 0.6, 9000.0);
  CHECK(on.mode == engine_mode::deliver);
  CHECK(on.power_W == doctest::Approx(9500.0));
}

TEST_CASE("efficient_parallel_control: a running engine never delivers less than its best-efficiency torque") {
  const fixture f;
  const auto c = manager();
  parts::efficient_parallel_control::state_type s;
  REQUIRE(f.ask(c, s, 0.6, 9000.0).mode == engine_mode::deliver);
  // 4000 + 500 W = 4.5 kW: above the stop level, below 30 N·m × 200 rad/s = 6 kW.
  const parts::source_command low = f.ask(c, s, 0.6, 4000.0);
  CHECK(low.mode == engine_mode::deliver);
  CHECK(low.power_W == doctest::Approx(6000.0));
}

TEST_CASE("efficient_parallel_control: stops below the stop request only after the least switch time") {
  const fixture f;
  const auto c = manager();
  parts::efficient_parallel_control::state_type s;
  REQUIRE(f.ask(c, s, 0.6, 9000.0).mode == engine_mode::deliver);
  // 2.5 kW < 3.5 kW, but 1 s after the start: keeps running (4 s more to wait).
  for (int k = 1; k < 5; ++k) CHECK(f.ask(c, s, 0.6, 2000.0).mode == engine_mode::deliver);
  CHECK(f.ask(c, s, 0.6, 2000.0).mode == engine_mode::off);  // 5 s after the start
}

TEST_CASE("efficient_parallel_control: braking, rest and key-off stop the engine at once") {
  const fixture f;
  const auto c = manager();
  parts::efficient_parallel_control::state_type s;
  REQUIRE(f.ask(c, s, 0.6, 9000.0).mode == engine_mode::deliver);
  CHECK(f.ask(c, s, 0.6, -5000.0).mode == engine_mode::off);  // the motor regenerates alone
  REQUIRE(f.ask(c, s, 0.6, 20000.0).mode == engine_mode::off);  // 1 s later: an unforced start waits
  parts::efficient_parallel_control::state_type t;
  REQUIRE(f.ask(c, t, 0.6, 9000.0).mode == engine_mode::deliver);
  CHECK(f.ask(c, t, 0.6, 9000.0, true, false).mode == engine_mode::off);  // key off
  parts::efficient_parallel_control::state_type r;
  CHECK(f.ask(c, r, 0.6, 0.0, false).mode == engine_mode::off);  // at rest
}

TEST_CASE("efficient_parallel_control: a low SoC or a demand beyond the motor starts the engine at once") {
  const fixture f;
  const auto c = manager();
  parts::efficient_parallel_control::state_type s;
  REQUIRE(f.ask(c, s, 0.6, -5000.0).mode == engine_mode::off);  // a stop: the switch clock restarts
  // SoC 0.40 < 0.45: forced on; request 1000 + 500 + 10 000·0.2 = 3.5 kW, below the 6 kW floor.
  const parts::source_command low_soc = f.ask(c, s, 0.40, 1000.0);
  CHECK(low_soc.mode == engine_mode::deliver);
  CHECK(low_soc.power_W == doctest::Approx(6000.0));
  parts::efficient_parallel_control::state_type t;
  REQUIRE(f.ask(c, t, 0.6, -5000.0).mode == engine_mode::off);
  // The motor gives at most 100 N·m × 400 rad/s = 40 kW: 41 kW needs the engine now.
  CHECK(f.ask(c, t, 0.6, 41000.0).mode == engine_mode::deliver);
}

TEST_CASE("efficient_parallel_control: validate names an inconsistent level") {
  auto c = manager();
  c.soc_low = 0.7;
  CHECK_THROWS_AS(c.validate(), data_error);
  auto d = manager();
  d.engine_off_W = 8000.0;
  CHECK_THROWS_AS(d.validate(), data_error);
}
