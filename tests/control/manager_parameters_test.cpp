// Parameter tests for the rule-based energy managers and schedules
// (parts/control.hpp, parts/planetary_drive.hpp, control/thermostat.hpp, control/load_following.hpp,
// control/shift.hpp, control/cvt_ratio.hpp) and of the builder's
// place_in_window (vehicle/build/sizing.hpp): for each parameter, its value moves
// the manager's decision the way the parameter's definition says, at an
// operating point worked by hand. Every manager is called directly on a
// hand-made view (step, SoC, demand, drive, preview, loads), never through a
// cycle. The defaults' own decisions are tested in the other files of
// tests/control; here each parameter is moved off its default.
//
// Shared inputs, by hand:
// - "peaked" engine: idle 100 rad/s, speeds 100 and 200 rad/s, full load
//   50 N·m flat, efficiency 0.25 / 0.35 / 0.30 at 10 / 30 / 50 N·m at both
//   speeds (fuel linear in torque between rows). Its best-efficiency torque
//   is the 30 N·m row at every speed; its best-efficiency line puts a power
//   P at P / 30 N·m within [100, 200] rad/s (fuel = P / η(T), and η peaks at
//   30 N·m), and its largest power on the line is 50 N·m × 200 rad/s = 10 kW.
// - every manager step is dt = 1 s unless the subcase says otherwise, with
//   500 W of bus loads.
#include <doctest/doctest.h>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/control/load_following.hpp>
#include <hevsim/control/shift.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/parts/control.hpp>
#include <hevsim/parts/planetary_drive.hpp>
#include <hevsim/powertrains/power_split.hpp>
#include <hevsim/vehicle/builder.hpp>

#include <array>
#include <cstddef>
#include <string>

#include "support/test_support.hpp"

using namespace hevsim;
using hevsim_test::vec;
using units::from_rpm;

namespace {

/// The "peaked" engine of the header, with the efficiencies of its three
/// torque rows given (so a second engine can peak elsewhere).
map_engine<linear_interp> peaked_engine(std::array<double, 3> eta = {0.25, 0.35, 0.30}) {
  engine_map_data d;
  d.id = "peaked";
  d.fuel = "gasoline";
  d.displacement_L = 1.0;
  d.speed_rad_s = vec({100.0, 200.0});
  d.torque_Nm = vec({10.0, 30.0, 50.0});
  d.fuel_rate_g_per_s.resize(3, 2);
  const double lhv = 40000.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      d.fuel_rate_g_per_s(i, j) = d.torque_Nm[i] * d.speed_rad_s[j] / eta[static_cast<std::size_t>(i)] / lhv;
  d.curve_speed_rad_s = vec({100.0, 200.0});
  d.max_torque_Nm = vec({50.0, 50.0});
  d.closed_throttle_torque_Nm = vec({-5.0, -8.0});
  d.lhv_J_per_g = lhv;
  d.density_g_per_L = 750.0;
  return map_engine<linear_interp>(d, {100.0});
}

/// What every manager reads of a step: the same member names as the
/// powertrains' control_view.
template <class Drive, class Preview>
struct view {
  const parts::step_context& ctx;
  double soc;
  const Drive& drive;
  Preview preview;
  double loads_W;
  /// A machine's window by name, where the hand-made drive has machines.
  template <parts::fixed_name N>
  [[nodiscard]] parts::machine_window window() const noexcept {
    return drive.window(preview);
  }
};

/// One step of a manager on a hand-made view.
struct stepper {
  drive_cycle cycle{"flat", 1.0, {0.0, 10.0, 10.0}, {}, {}, false};
  road_demand road{};
  double dt_s = 1.0;
  bool key = true;
  bool moving = true;
  double loads_W = 500.0;

  stepper() { road.speed_mps = 10.0; }

  template <class M, class Drive, class Preview>
  parts::source_command ask(const M& m, typename M::state_type& s, double soc, const Drive& d, Preview p) const {
    const parts::step_context ctx{cycle, 1, dt_s, key, road, moving};
    return m.command(s, view<Drive, Preview>{ctx, soc, d, p, loads_W});
  }
};

parts::engine_switch running() { return {true, 1e9}; }       // on, free to stop
parts::engine_switch just_started() { return {true, 0.0}; }  // on, switched this instant
parts::engine_switch just_stopped() { return {false, 0.0}; } // off, switched this instant

// --- efficient_parallel_control's drive and preview ---------------------------
struct flat_motor {
  [[nodiscard]] double max_torque(double) const noexcept { return 100.0; }
};
struct coupler_preview {
  coupler_preview(double w = 200.0, double p = 0.0) : shaft_rad_s(w), shaft_W(p), in{w, p} {}
  double shaft_rad_s;
  double shaft_W;
  parts::shaft in;  // the same shaft, as an engine_source's preview names it
};
struct coupler {
  flat_motor motor{};
  double motor_ratio = 2.0;  // motor speed 2 × shaft: 100 N·m × 400 rad/s = 40 kW at 200 rad/s
  /// The machine "motor" on the shaft, as a composition shows it to its manager.
  [[nodiscard]] parts::machine_window window(const coupler_preview& p) const noexcept {
    parts::machine_window w;
    w.shaft_rad_s = p.shaft_rad_s;
    w.speed_rad_s = p.shaft_rad_s * motor_ratio;
    w.max_Nm = motor.max_torque(w.speed_rad_s);
    w.min_Nm = -w.max_Nm;
    w.demand = p.in;
    w.turning = true;
    return w;
  }
};

// --- best_line_control's drive and preview ------------------------------------
struct split_drive {
  simple_planetary planetary{30, 78, 1.0};  // a stopped carrier: sun = −78/30 · ring = −2.6 · ring
  double mg1_max_speed_rad_s = 1000.0;
};
struct split_preview {
  double ring_rad_s = 100.0;  // |sun| 260 rad/s with the engine stopped: no MG1 over-speed
  double ring_W = 0.0;
};

// --- p2_control's and two_motor_control's preview ------------------------------
struct no_drive {};
struct shaft_preview {
  parts::shaft in{};
};
struct engine_drive {
  map_engine<linear_interp> engine = peaked_engine();
};
struct two_motor_preview {
  parts::shaft in{};
  double locked_engine_rad_s = 200.0;  // full load 50 N·m: 10 kW there
};

}  // namespace

// =============================================================================
// engine_switch
// =============================================================================

TEST_CASE("engine_switch: min_switch_s is a time in seconds and forced switches ignore it") {
  // Hand: since_switch_s grows by dt each step; an unforced switch happens on
  // the first step where it reaches min_switch_s (>=), so after
  // ceil(min_switch_s / dt) steps.
  auto steps_to_stop = [](double min_s, double dt) {
    parts::engine_switch s = just_started();
    int n = 0;
    while (s.engine_on && n < 100) {
      (void)s.step(false, false, dt, min_s);
      ++n;
    }
    return n;
  };
  SUBCASE("a longer least time keeps the engine longer") {
    CHECK(steps_to_stop(5.0, 1.0) == 5);  // since = 1, 2, 3, 4 (< 5) on; 5 >= 5 off
    CHECK(steps_to_stop(2.0, 1.0) == 2);  // since = 1 on; 2 off
    CHECK(steps_to_stop(0.0, 1.0) == 1);  // no least time: off at once
  }
  SUBCASE("the least time is in seconds, not in steps") {
    CHECK(steps_to_stop(2.0, 0.5) == 4);  // since = 0.5, 1.0, 1.5 on; 2.0 off (four half-second steps)
    CHECK(steps_to_stop(2.0, 0.25) == 8);
  }
  SUBCASE("a forced switch happens at once") {
    parts::engine_switch s = just_started();
    CHECK_FALSE(s.step(false, true, 1.0, 5.0));  // 1 s after the start, forced off
    CHECK(s.since_switch_s == 0.0);              // the clock restarts
    CHECK(s.step(true, true, 1.0, 5.0));         // forced on again 1 s later
  }
  SUBCASE("no switch when the wish equals the state") {
    parts::engine_switch s = running();
    CHECK(s.step(true, false, 1.0, 5.0));
    CHECK(s.since_switch_s == 1e9 + 1.0);  // clock only advances
  }
}

// =============================================================================
// efficient_parallel_control (parts/control.hpp)
// =============================================================================

TEST_CASE("efficient_parallel_control: each parameter moves the decision its way") {
  // Hand: request = max(demand, 0) + 500 W + charge_gain_W·(soc_target − SoC);
  // a running engine delivers max(request, best torque × shaft speed); with
  // the peaked engine and the shaft at 200 rad/s that floor is 30 × 200 = 6 kW.
  // The motor carries 100 N·m × 400 rad/s = 40 kW, above every demand here.
  const stepper st;
  const coupler d;
  parts::efficient_parallel_control c;  // defaults: 0.6 (0.45-0.75), 50 kW/SoC, on 7 kW, off 3.5 kW, 5 s
  c.best_torque = best_torque_curve(peaked_engine());
  auto ask = [&](const parts::efficient_parallel_control& m, parts::engine_switch& s, double soc, double shaft_W,
                 double w = 200.0) { return st.ask(m, s, soc, d, coupler_preview{w, shaft_W}); };

  SUBCASE("engine_on_W: starts only on a request above it") {
    // SoC at target: request = 6500 + 500 + 0 = 7000 W exactly: not above 7000.
    parts::engine_switch s;
    CHECK(ask(c, s, 0.6, 6500.0).mode == engine_mode::off);
    auto lower = c;
    lower.engine_on_W = 6900.0;  // 7000 > 6900: starts, delivers the 7000 W request (above the 6 kW floor)
    parts::engine_switch t;
    const auto on = ask(lower, t, 0.6, 6500.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(7000.0));
    auto higher = c;
    higher.engine_on_W = 7200.0;  // 7100 W: starts at the default 7000, not at 7200
    parts::engine_switch u, v;
    CHECK(ask(c, u, 0.6, 6600.0).mode == engine_mode::deliver);
    CHECK(ask(higher, v, 0.6, 6600.0).mode == engine_mode::off);
  }
  SUBCASE("engine_off_W: a running engine stops on a request below it") {
    // Request 4000 + 500 = 4500 W: above 3500, the engine runs at its 6 kW floor.
    parts::engine_switch s = running();
    const auto keep = ask(c, s, 0.6, 4000.0);
    CHECK(keep.mode == engine_mode::deliver);
    CHECK(keep.power_W == doctest::Approx(6000.0));
    auto higher = c;
    higher.engine_off_W = 5000.0;  // 4500 < 5000: stops
    parts::engine_switch t = running();
    CHECK(ask(higher, t, 0.6, 4000.0).mode == engine_mode::off);
  }
  SUBCASE("soc_target and charge_gain_W: the charge term is gain x (target - SoC)") {
    // Running, demand 10 kW at SoC 0.5: 10000 + 500 + 50000·0.1 = 15 500 W.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.5, 10000.0).power_W == doctest::Approx(15500.0));
    auto target = c;
    target.soc_target = 0.7;  // 10000 + 500 + 50000·0.2 = 20 500 W
    parts::engine_switch t = running();
    CHECK(ask(target, t, 0.5, 10000.0).power_W == doctest::Approx(20500.0));
    auto gain = c;
    gain.charge_gain_W = 20000.0;  // 10000 + 500 + 20000·0.1 = 12 500 W
    parts::engine_switch u = running();
    CHECK(ask(gain, u, 0.5, 10000.0).power_W == doctest::Approx(12500.0));
    // Above the target the term discharges: SoC 0.7, demand 15 kW: 15000 + 500 − 50000·0.1 = 10 500 W.
    parts::engine_switch w = running();
    CHECK(ask(c, w, 0.7, 15000.0).power_W == doctest::Approx(10500.0));
    auto none = c;
    none.charge_gain_W = 0.0;  // no charge term: 15 500 W at any SoC
    parts::engine_switch x = running();
    CHECK(ask(none, x, 0.7, 15000.0).power_W == doctest::Approx(15500.0));
  }
  SUBCASE("soc_low: below it the engine runs at once whatever the request") {
    // SoC 0.5, demand 1 kW: request 1000 + 500 + 50000·0.1 = 6500 W < 7000: electric at the default 0.45.
    parts::engine_switch s = just_stopped();
    CHECK(ask(c, s, 0.5, 1000.0).mode == engine_mode::off);
    auto higher = c;
    higher.soc_low = 0.55;  // 0.5 < 0.55: forced on although it stopped this instant
    parts::engine_switch t = just_stopped();
    const auto on = ask(higher, t, 0.5, 1000.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(6500.0));  // the request, above the 6 kW floor
  }
  SUBCASE("soc_high: above it a running engine stops") {
    // Running at SoC 0.7, demand 10 kW: request 10000 + 500 − 5000 = 5500 W, above the stop level.
    parts::engine_switch s = running();
    const auto keep = ask(c, s, 0.7, 10000.0);
    CHECK(keep.mode == engine_mode::deliver);  // 0.7 is not above 0.75
    CHECK(keep.power_W == doctest::Approx(6000.0));  // floor 6 kW > 5.5 kW
    auto lower = c;
    lower.soc_high = 0.65;  // 0.7 > 0.65: stops
    parts::engine_switch t = running();
    CHECK(ask(lower, t, 0.7, 10000.0).mode == engine_mode::off);
  }
  SUBCASE("min_switch_s: the least time before an unforced stop") {
    // Started this instant; request 2000 + 500 = 2500 W < 3500 asks for a stop every step.
    auto count_on = [&](const parts::efficient_parallel_control& m, const stepper& at) {
      parts::engine_switch s = just_started();
      int n = 0;
      while (at.ask(m, s, 0.6, d, coupler_preview{200.0, 2000.0}).mode == engine_mode::deliver && n < 100) ++n;
      return n;
    };
    CHECK(count_on(c, st) == 4);  // since 1..4 s < 5 s: runs; 5 s: stops
    auto shorter = c;
    shorter.min_switch_s = 2.0;
    CHECK(count_on(shorter, st) == 1);  // 1 s: runs; 2 s: stops
    // In seconds: with half-second steps, 2 s is four steps (0.5, 1.0, 1.5 run; 2.0 stops).
    stepper half = st;
    half.dt_s = 0.5;
    CHECK(count_on(shorter, half) == 3);
  }
  SUBCASE("best_torque: the floor is the best-efficiency torque times the shaft speed") {
    // Request 4000 + 500 = 4500 W. At 200 rad/s the floor is 30·200 = 6000 W, at 100 rad/s 30·100 = 3000 W.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.6, 4000.0, 200.0).power_W == doctest::Approx(6000.0));
    parts::engine_switch t = running();
    CHECK(ask(c, t, 0.6, 4000.0, 100.0).power_W == doctest::Approx(4500.0));
    // An engine whose efficiency rises to full load (0.25, 0.30, 0.35): best torque 50 N·m,
    // floor 50·200 = 10 000 W.
    auto full = c;
    full.best_torque = best_torque_curve(peaked_engine({0.25, 0.30, 0.35}));
    CHECK(full.best_torque.torque_at(200.0) == doctest::Approx(50.0));
    parts::engine_switch u = running();
    CHECK(ask(full, u, 0.6, 4000.0, 200.0).power_W == doctest::Approx(10000.0));
  }
}

// =============================================================================
// best_line_control<best_line_split> (parts/planetary_drive.hpp)
// =============================================================================

TEST_CASE("best_line_control: each parameter of best_line_split moves the decision its way") {
  // Hand: request = max(ring_W, 0) + 500 W + charge_gain_W·(soc_target − SoC);
  // the power asked is clamp(request, engine_off_W, 10 kW: the line's largest
  // power), at the line's speed for it (P / 30 N·m within 100-200 rad/s).
  // Road speed 10 m/s (above the 12.5 mph = 5.588 m/s launch speed).
  const stepper st;
  const split_drive d;
  best_line_split rule;  // defaults: 0.6 (0.45-0.75), 50 kW/SoC, on 7 kW, off 3.5 kW, 5 s
  rule.line = best_efficiency_line(peaked_engine());
  REQUIRE(rule.line.max_power_W() == doctest::Approx(10000.0));
  const parts::best_line_control<best_line_split> c{rule};
  auto with = [&](auto change) {
    best_line_split r = rule;
    change(r);
    return parts::best_line_control<best_line_split>{r};
  };
  auto ask = [&](const parts::best_line_control<best_line_split>& m, parts::engine_switch& s, double soc,
                 double ring_W, const stepper& at, double ring_rad_s = 100.0) {
    return at.ask(m, s, soc, d, split_preview{ring_rad_s, ring_W});
  };

  SUBCASE("engine_on_W: starts on a request above it, at the line's speed") {
    // SoC 0.6, ring 4 kW: request 4500 W < 7000: electric.
    parts::engine_switch s;
    CHECK(ask(c, s, 0.6, 4000.0, st).mode == engine_mode::off);
    const auto lower = with([](best_line_split& r) { r.engine_on_W = 4000.0; });
    parts::engine_switch t;
    const auto on = ask(lower, t, 0.6, 4000.0, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(4500.0));
    CHECK(on.speed_rad_s == doctest::Approx(150.0));  // 4500 W / 30 N·m (a grid speed of the line)
  }
  SUBCASE("engine_off_W: the stop level and the least power asked") {
    // Running, ring 3.5 kW: request 4000 W >= 3500: runs; with the stop level at 4500 it stops.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.6, 3500.0, st).mode == engine_mode::deliver);
    const auto higher = with([](best_line_split& r) { r.engine_off_W = 4500.0; });
    parts::engine_switch t = running();
    CHECK(ask(higher, t, 0.6, 3500.0, st).mode == engine_mode::off);
    // Forced on at SoC 0.40 with gain 10 kW: request 0 + 500 + 10000·0.2 = 2500 W,
    // raised to the stop level: 3500 W, or 3000 W with the level at 3000.
    const auto low_gain = with([](best_line_split& r) { r.charge_gain_W = 10000.0; });
    parts::engine_switch u;
    CHECK(ask(low_gain, u, 0.40, 0.0, st).power_W == doctest::Approx(3500.0));
    const auto lower = with([](best_line_split& r) {
      r.charge_gain_W = 10000.0;
      r.engine_off_W = 3000.0;
    });
    parts::engine_switch v;
    CHECK(ask(lower, v, 0.40, 0.0, st).power_W == doctest::Approx(3000.0));
  }
  SUBCASE("the line: the power asked is capped at its largest power, at its top speed") {
    // Running, ring 19.5 kW: request 20 kW > 10 kW: 10 kW, which needs 50 N·m at 200 rad/s.
    parts::engine_switch s = running();
    const auto top = ask(c, s, 0.6, 19500.0, st);
    CHECK(top.power_W == doctest::Approx(10000.0));
    CHECK(top.speed_rad_s == doctest::Approx(200.0));
  }
  SUBCASE("soc_low: below it the engine runs at once") {
    // Stopped this instant, SoC 0.5, ring 0: request 500 + 5000 = 5500 W < 7000: electric.
    parts::engine_switch s = just_stopped();
    CHECK(ask(c, s, 0.5, 0.0, st).mode == engine_mode::off);
    const auto higher = with([](best_line_split& r) { r.soc_low = 0.55; });
    parts::engine_switch t = just_stopped();
    const auto on = ask(higher, t, 0.5, 0.0, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(5500.0));
  }
  SUBCASE("soc_high: above it a running engine stops") {
    // Running at SoC 0.7, ring 10 kW: request 10000 + 500 − 5000 = 5500 W.
    parts::engine_switch s = running();
    const auto keep = ask(c, s, 0.7, 10000.0, st);
    CHECK(keep.mode == engine_mode::deliver);
    CHECK(keep.power_W == doctest::Approx(5500.0));
    const auto lower = with([](best_line_split& r) { r.soc_high = 0.65; });
    parts::engine_switch t = running();
    CHECK(ask(lower, t, 0.7, 10000.0, st).mode == engine_mode::off);
  }
  SUBCASE("soc_target and charge_gain_W: the charge term is gain x (target - SoC)") {
    // Running at SoC 0.5, ring 2 kW: 2000 + 500 + 50000·0.1 = 7500 W.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.5, 2000.0, st).power_W == doctest::Approx(7500.0));
    const auto target = with([](best_line_split& r) { r.soc_target = 0.64; });  // + 50000·0.14 = 9500 W
    parts::engine_switch t = running();
    CHECK(ask(target, t, 0.5, 2000.0, st).power_W == doctest::Approx(9500.0));
    const auto gain = with([](best_line_split& r) { r.charge_gain_W = 30000.0; });  // + 30000·0.1 = 5500 W
    parts::engine_switch u = running();
    CHECK(ask(gain, u, 0.5, 2000.0, st).power_W == doctest::Approx(5500.0));
  }
  SUBCASE("launch_speed_mps: below it the car starts electrically") {
    // Road 5 m/s, SoC 0.6, ring 9 kW: request 9500 W > 7000, but 5 m/s < 12.5 mph = 5.588 m/s.
    stepper slow;
    slow.road.speed_mps = 5.0;
    parts::engine_switch s;
    CHECK(ask(c, s, 0.6, 9000.0, slow).mode == engine_mode::off);
    const auto lower = with([](best_line_split& r) { r.launch_speed_mps = 4.0; });
    parts::engine_switch t;
    CHECK(ask(lower, t, 0.6, 9000.0, slow).mode == engine_mode::deliver);
  }
  SUBCASE("min_switch_s: the least time before an unforced stop") {
    // Started this instant; ring 0, SoC 0.6: request 500 W < 3500 asks for a stop.
    parts::engine_switch s = just_started();
    CHECK(ask(c, s, 0.6, 0.0, st).mode == engine_mode::deliver);  // 1 s < 5 s
    const auto shorter = with([](best_line_split& r) { r.min_switch_s = 1.0; });
    parts::engine_switch t = just_started();
    CHECK(ask(shorter, t, 0.6, 0.0, st).mode == engine_mode::off);  // 1 s >= 1 s
  }
  SUBCASE("MG1's top speed: a stopped engine that would over-speed MG1 starts at once") {
    // Ring 400 rad/s: sun = −2.6·400 = −1040 rad/s, |1040| > 1000; ring 300: 780 < 1000.
    parts::engine_switch s = just_stopped();
    CHECK(ask(c, s, 0.6, 0.0, st, 300.0).mode == engine_mode::off);
    parts::engine_switch t = just_stopped();
    CHECK(ask(c, t, 0.6, 0.0, st, 400.0).mode == engine_mode::deliver);
  }
}

// =============================================================================
// p2_control (parts/control.hpp)
// =============================================================================

TEST_CASE("p2_control: each parameter moves the decision its way") {
  // Hand: starts when the shaft demand exceeds ev_max_W; a running engine
  // stops only when the demand is below engine_off_W AND the SoC is above
  // soc_target; it delivers max(max(demand, 0) + 500 W + gain·(target − SoC), 0).
  const stepper st;
  const no_drive d;
  const parts::p2_control c;  // defaults: target 0.6, low 0.45, 50 kW/SoC, start 15 kW, stop 8 kW, 5 s
  auto ask = [&](const parts::p2_control& m, parts::engine_switch& s, double soc, double demand_W) {
    return st.ask(m, s, soc, d, shaft_preview{{100.0, demand_W}});
  };

  SUBCASE("ev_max_W: electric up to it") {
    parts::engine_switch s;
    CHECK(ask(c, s, 0.6, 14000.0).mode == engine_mode::off);  // 14 kW < 15 kW
    auto lower = c;
    lower.ev_max_W = 13000.0;
    parts::engine_switch t;
    const auto on = ask(lower, t, 0.6, 14000.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(14500.0));  // 14000 + 500 + 0
  }
  SUBCASE("engine_off_W: a running engine stops below it when the SoC is above target") {
    // Running, demand 7 kW, SoC 0.7: 7000 < 8000 and 0.7 > 0.6: stops.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.7, 7000.0).mode == engine_mode::off);
    auto lower = c;
    lower.engine_off_W = 6000.0;  // 7000 is not below 6000: runs, 7000 + 500 − 50000·0.1 = 2500 W
    parts::engine_switch t = running();
    const auto on = ask(lower, t, 0.7, 7000.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(2500.0));
  }
  SUBCASE("soc_target: below it a running engine keeps running, and it sets the charge term") {
    // Running, demand 7 kW, SoC 0.55 < 0.6: runs, 7000 + 500 + 50000·0.05 = 10 000 W.
    parts::engine_switch s = running();
    const auto on = ask(c, s, 0.55, 7000.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(10000.0));
    auto lower = c;
    lower.soc_target = 0.5;  // 0.55 > 0.5: stops
    parts::engine_switch t = running();
    CHECK(ask(lower, t, 0.55, 7000.0).mode == engine_mode::off);
  }
  SUBCASE("soc_low: below it the engine runs at once") {
    parts::engine_switch s = just_stopped();
    CHECK(ask(c, s, 0.5, 0.0).mode == engine_mode::off);  // 0.5 is not below 0.45
    auto higher = c;
    higher.soc_low = 0.55;
    parts::engine_switch t = just_stopped();
    const auto on = ask(higher, t, 0.5, 0.0);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(5500.0));  // 0 + 500 + 50000·0.1
  }
  SUBCASE("charge_gain_W: the charge term is gain x (target - SoC), and the power never negative") {
    // Running, demand 20 kW, SoC 0.5: 20000 + 500 + 50000·0.1 = 25 500 W.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.5, 20000.0).power_W == doctest::Approx(25500.0));
    auto gain = c;
    gain.charge_gain_W = 20000.0;  // 20000 + 500 + 2000
    parts::engine_switch t = running();
    CHECK(ask(gain, t, 0.5, 20000.0).power_W == doctest::Approx(22500.0));
    parts::engine_switch u = running();
    CHECK(ask(c, u, 0.8, 20000.0).power_W == doctest::Approx(10500.0));  // 20000 + 500 − 50000·0.2
    // SoC 0.62, demand 9 kW (not below 8 kW: runs), gain 500 kW: 9000 + 500 − 10 000 < 0 → 0.
    auto big = c;
    big.charge_gain_W = 500000.0;
    parts::engine_switch w = running();
    const auto zero = ask(big, w, 0.62, 9000.0);
    CHECK(zero.mode == engine_mode::deliver);
    CHECK(zero.power_W == 0.0);
  }
  SUBCASE("min_switch_s: the least time before an unforced stop") {
    // Started this instant, demand 0 at SoC 0.7: asks for a stop.
    parts::engine_switch s = just_started();
    CHECK(ask(c, s, 0.7, 0.0).mode == engine_mode::deliver);  // 1 s < 5 s
    auto shorter = c;
    shorter.min_switch_s = 1.0;
    parts::engine_switch t = just_started();
    CHECK(ask(shorter, t, 0.7, 0.0).mode == engine_mode::off);
  }
}

// =============================================================================
// two_motor_control<best_efficiency_line> (parts/control.hpp)
// =============================================================================

TEST_CASE("two_motor_control: each parameter moves the decision its way") {
  // Hand: request = max(demand, 0) + 500 W + gain·(target − SoC); asked
  // clamp(request, engine_off_W, 10 kW) at the line's speed (P / 30 N·m in
  // 100-200 rad/s); the clutch closes at road speed >= lockup_speed_mps when
  // the locked speed is at least idle (100 rad/s) and the power needs at most
  // lockup_max_load of full load there (50 N·m × 200 rad/s = 10 kW).
  stepper st;
  st.road.speed_mps = 20.0;  // above 70 km/h = 19.44 m/s
  const engine_drive d;
  parts::two_motor_control<best_efficiency_line> c;  // 0.6 (0.45-0.75), 50 kW/SoC, on 12 kW, off 5 kW, 5 s
  c.line = best_efficiency_line(d.engine);
  auto ask = [&](const parts::two_motor_control<best_efficiency_line>& m, parts::engine_switch& s, double soc,
                 double demand_W, const stepper& at, double w_lock = 200.0) {
    return at.ask(m, s, soc, d, two_motor_preview{{100.0, demand_W}, w_lock});
  };

  SUBCASE("engine_on_W: starts on a request above it") {
    parts::engine_switch s;
    CHECK(ask(c, s, 0.6, 4000.0, st).mode == engine_mode::off);  // 4500 W < 12 kW
    auto lower = c;
    lower.engine_on_W = 4000.0;
    parts::engine_switch t;
    const auto on = ask(lower, t, 0.6, 4000.0, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(5000.0));  // 4500 W raised to the 5 kW stop level
  }
  SUBCASE("engine_off_W: the stop level and the least power asked") {
    // Running, demand 4 kW: 4500 W < 5000: stops; with the level at 4000 it runs at 4500 W, 150 rad/s.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.6, 4000.0, st).mode == engine_mode::off);
    auto lower = c;
    lower.engine_off_W = 4000.0;
    parts::engine_switch t = running();
    const auto on = ask(lower, t, 0.6, 4000.0, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(4500.0));
    CHECK(on.speed_rad_s == doctest::Approx(150.0));
    // Forced at SoC 0.40 with gain 10 kW: 500 + 2000 = 2500 W, raised to the stop level 5000 (or 3000).
    auto forced = c;
    forced.charge_gain_W = 10000.0;
    parts::engine_switch u;
    CHECK(ask(forced, u, 0.40, 0.0, st).power_W == doctest::Approx(5000.0));
    forced.engine_off_W = 3000.0;
    parts::engine_switch v;
    CHECK(ask(forced, v, 0.40, 0.0, st).power_W == doctest::Approx(3000.0));
  }
  SUBCASE("soc_low: below it the engine runs at once") {
    parts::engine_switch s = just_stopped();
    CHECK(ask(c, s, 0.5, 0.0, st).mode == engine_mode::off);  // 500 + 5000 = 5500 W < 12 kW
    auto higher = c;
    higher.soc_low = 0.55;
    parts::engine_switch t = just_stopped();
    const auto on = ask(higher, t, 0.5, 0.0, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(5500.0));
  }
  SUBCASE("soc_high: above it a running engine stops") {
    // Running at SoC 0.7, demand 10 kW: 10000 + 500 − 5000 = 5500 W >= 5000.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.7, 10000.0, st).mode == engine_mode::deliver);
    auto lower = c;
    lower.soc_high = 0.65;
    parts::engine_switch t = running();
    CHECK(ask(lower, t, 0.7, 10000.0, st).mode == engine_mode::off);
  }
  SUBCASE("soc_target and charge_gain_W: the charge term is gain x (target - SoC)") {
    // Running at SoC 0.5, demand 1 kW: 1000 + 500 + 50000·0.1 = 6500 W.
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.5, 1000.0, st).power_W == doctest::Approx(6500.0));
    auto target = c;
    target.soc_target = 0.64;  // + 50000·0.14 = 8500 W
    parts::engine_switch t = running();
    CHECK(ask(target, t, 0.5, 1000.0, st).power_W == doctest::Approx(8500.0));
    auto gain = c;
    gain.charge_gain_W = 80000.0;  // + 80000·0.1 = 9500 W
    parts::engine_switch u = running();
    CHECK(ask(gain, u, 0.5, 1000.0, st).power_W == doctest::Approx(9500.0));
  }
  SUBCASE("min_switch_s: the least time before an unforced stop") {
    parts::engine_switch s = just_started();
    CHECK(ask(c, s, 0.6, 0.0, st).mode == engine_mode::deliver);  // 500 W < 5 kW, but 1 s < 5 s
    auto shorter = c;
    shorter.min_switch_s = 1.0;
    parts::engine_switch t = just_started();
    CHECK(ask(shorter, t, 0.6, 0.0, st).mode == engine_mode::off);
  }
  SUBCASE("lockup_max_load: the clutch closes only where the power needs at most that share of full load") {
    // Running, demand 6 kW: 6500 W; locked at 200 rad/s full load is 10 kW: 6500 <= 0.9·10000 = 9000.
    parts::engine_switch s = running();
    const auto locked = ask(c, s, 0.6, 6000.0, st);
    CHECK(locked.power_W == doctest::Approx(6500.0));
    CHECK(locked.couple);
    auto lighter = c;
    lighter.lockup_max_load = 0.6;  // 6500 > 6000: series
    parts::engine_switch t = running();
    const auto series = ask(lighter, t, 0.6, 6000.0, st);
    CHECK(series.mode == engine_mode::deliver);
    CHECK_FALSE(series.couple);
    // At 150 rad/s full load is 50·150 = 7500 W: 6500 <= 0.9·7500 = 6750 locks; at 0.8 (6000) it does not.
    parts::engine_switch u = running();
    CHECK(ask(c, u, 0.6, 6000.0, st, 150.0).couple);
    auto eighty = c;
    eighty.lockup_max_load = 0.8;
    parts::engine_switch v = running();
    CHECK_FALSE(ask(eighty, v, 0.6, 6000.0, st, 150.0).couple);
    // The locked speed must reach idle (100 rad/s): stop level 1 kW, demand 2.5 kW: 3000 W, which is
    // below 0.9·50·100 = 4500 W at 100 rad/s (locked) and below 0.9·50·90 = 4050 W at 90 (not locked).
    auto light = c;
    light.engine_off_W = 1000.0;
    parts::engine_switch w = running(), x = running();
    CHECK(ask(light, w, 0.6, 2500.0, st, 100.0).couple);
    CHECK_FALSE(ask(light, x, 0.6, 2500.0, st, 90.0).couple);
  }
  SUBCASE("lockup_speed_mps: engine drive only from that road speed") {
    parts::engine_switch s = running();
    CHECK(ask(c, s, 0.6, 6000.0, st).couple);  // 20 m/s >= 19.44 m/s
    auto faster = c;
    faster.lockup_speed_mps = 25.0;
    parts::engine_switch t = running();
    CHECK_FALSE(ask(faster, t, 0.6, 6000.0, st).couple);
    stepper exact = st;
    exact.road.speed_mps = 25.0;  // 25 >= 25: locked
    parts::engine_switch u = running();
    CHECK(ask(faster, u, 0.6, 6000.0, exact).couple);
  }
}

// =============================================================================
// thermostat_control (parts/control.hpp) and its thermostat
// =============================================================================

TEST_CASE("thermostat_control: on_soc, off_soc, power and speed set points") {
  // Hand (control/thermostat.hpp): starts (idle, counter reset) below on_soc;
  // delivers once the counter exceeds warmup_steps; above off_soc the flag
  // drops (idle); the last cool-down step and key-off are off for the manager.
  const stepper st;
  const no_drive d;
  parts::thermostat_control c;  // on 0.60, off 0.80, 19 warm-up steps, 16 kW, 2300 rpm
  auto ask = [&](const parts::thermostat_control& m, thermostat_state& s, double soc, const stepper& at) {
    return at.ask(m, s, soc, d, shaft_preview{});
  };
  SUBCASE("on_soc: the engine starts below it") {
    thermostat_state s;
    CHECK(ask(c, s, 0.65, st).mode == engine_mode::off);  // 0.65 is not below 0.60
    auto higher = c;
    higher.rule.on_soc = 0.70;
    thermostat_state t;
    CHECK(ask(higher, t, 0.65, st).mode == engine_mode::idle);  // warm-up begins
    CHECK(t.start_flag);
  }
  SUBCASE("off_soc: a delivering engine stops above it") {
    thermostat_state s{true, 20};  // warmed up
    CHECK(ask(c, s, 0.78, st).mode == engine_mode::deliver);  // 0.78 is not above 0.80
    auto lower = c;
    lower.rule.off_soc = 0.75;
    thermostat_state t{true, 20};
    CHECK(ask(lower, t, 0.78, st).mode == engine_mode::idle);  // flag drops, cool-down begins
    CHECK_FALSE(t.start_flag);
  }
  SUBCASE("power_W, speed_rad_s and warmup_steps: the set point once warm") {
    auto quick = c;
    quick.rule.warmup_steps = 0;  // counter 0 → 1 idle, then 1 > 0 delivers
    quick.power_W = 20000.0;
    quick.speed_rad_s = from_rpm(3000.0);
    thermostat_state s;
    CHECK(ask(quick, s, 0.5, st).mode == engine_mode::idle);
    const auto on = ask(quick, s, 0.5, st);
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == 20000.0);
    CHECK(on.speed_rad_s == doctest::Approx(3000.0 * 2.0 * 3.14159265358979323846 / 60.0));
    // The defaults: 16 kW at 2300 rpm = 2300·2π/60 = 240.855 rad/s.
    CHECK(c.power_W == 16000.0);
    CHECK(c.speed_rad_s == doctest::Approx(240.855).epsilon(1e-5));
  }
  SUBCASE("the last cool-down step and key-off are off") {
    thermostat_state s{false, 1};  // one cool-down step left: the thermostat says last_cooldown
    thermostat_state probe = s;
    REQUIRE(c.rule.decide(probe, 0.7) == engine_mode::last_cooldown);
    CHECK(ask(c, s, 0.7, st).mode == engine_mode::off);
    thermostat_state t{false, 2};  // two left: the first is an ordinary idle step
    CHECK(ask(c, t, 0.7, st).mode == engine_mode::idle);
    stepper off = st;
    off.key = false;
    thermostat_state u{true, 20};
    CHECK(ask(c, u, 0.7, off).mode == engine_mode::off);
  }
}

// =============================================================================
// load_following_control<semi_load_following> (control/load_following.hpp)
// =============================================================================

TEST_CASE("load_following_control: each parameter of semi_load_following moves the power its way") {
  // Hand (thesis §5.3): p = load_fraction·demand + CRG, capped at
  // cap·ω with cap = low_speed_cap_Nm below cap_speed_rpm, cap_Nm at and
  // above; CRG = (charge_target_soc − SoC)·charge_gain_W + charge_offset_W.
  // ω in rad/s = rpm·2π/60: 1000 rpm 104.720, 1600 rpm 167.552, 3000 rpm 314.159.
  const stepper st;
  const no_drive d;
  const parts::load_following_control<> c;
  auto ask = [&](const parts::load_following_control<>& m, load_following_state& s, double demand_W, double rpm,
                 const stepper& at) { return at.ask(m, s, 0.7, d, coupler_preview{from_rpm(rpm), demand_W}); };
  auto warm = [](double charge_W) {
    load_following_state s;
    s.thermo = {true, 20};  // counter 20 > 19: delivers
    s.charge_W = charge_W;
    return s;
  };
  SUBCASE("load_fraction: the engine's share of the demand") {
    load_following_state s = warm(5000.0);
    CHECK(ask(c, s, 10000.0, 3000.0, st).power_W == doctest::Approx(13000.0));  // 0.8·10000 + 5000
    auto half = c;
    half.rule.load_fraction = 0.5;
    load_following_state t = warm(5000.0);
    CHECK(ask(half, t, 10000.0, 3000.0, st).power_W == doctest::Approx(10000.0));  // 0.5·10000 + 5000
  }
  SUBCASE("charge_target_soc, charge_gain_W, charge_offset_W: the charge term CRG") {
    load_following_state s;
    c.update(s, 0.6);
    CHECK(s.charge_W == doctest::Approx(19000.0));  // 0.2·70000 + 5000
    auto target = c;
    target.rule.charge_target_soc = 0.7;
    target.update(s, 0.6);
    CHECK(s.charge_W == doctest::Approx(12000.0));  // 0.1·70000 + 5000
    auto gain = c;
    gain.rule.charge_gain_W = 30000.0;
    gain.update(s, 0.6);
    CHECK(s.charge_W == doctest::Approx(11000.0));  // 0.2·30000 + 5000
    auto offset = c;
    offset.rule.charge_offset_W = 0.0;
    offset.update(s, 0.6);
    CHECK(s.charge_W == doctest::Approx(14000.0));  // 0.2·70000 + 0
    // The term enters the next command: 0.8·10000 + 14 000 = 22 000 W at 3000 rpm (cap 31.4 kW).
    s.thermo = {true, 20};
    CHECK(ask(offset, s, 10000.0, 3000.0, st).power_W == doctest::Approx(22000.0));
  }
  SUBCASE("cap_speed_rpm: below it the low torque cap") {
    // 1600 rpm: asked 0.8·10000 + 19 700 = 27 700 W; cap 100·167.552 = 16 755 W.
    load_following_state s = warm(19700.0);
    CHECK(ask(c, s, 10000.0, 1600.0, st).power_W == doctest::Approx(100.0 * from_rpm(1600.0)));
    CHECK(from_rpm(1600.0) == doctest::Approx(167.552).epsilon(1e-5));
    auto higher = c;
    higher.rule.cap_speed_rpm = 2000.0;  // 1600 < 2000: 40·167.552 = 6702.1 W
    load_following_state t = warm(19700.0);
    CHECK(ask(higher, t, 10000.0, 1600.0, st).power_W == doctest::Approx(6702.06).epsilon(1e-5));
  }
  SUBCASE("low_speed_cap_Nm: the cap below cap_speed_rpm") {
    load_following_state s = warm(19700.0);
    CHECK(ask(c, s, 10000.0, 1000.0, st).power_W == doctest::Approx(4188.79).epsilon(1e-5));  // 40·104.720
    auto more = c;
    more.rule.low_speed_cap_Nm = 60.0;
    load_following_state t = warm(19700.0);
    CHECK(ask(more, t, 10000.0, 1000.0, st).power_W == doctest::Approx(6283.19).epsilon(1e-5));  // 60·104.720
  }
  SUBCASE("cap_Nm: the cap at and above cap_speed_rpm") {
    load_following_state s = warm(19700.0);
    CHECK(ask(c, s, 10000.0, 3000.0, st).power_W == doctest::Approx(27700.0));  // under 100·314.159
    auto less = c;
    less.rule.cap_Nm = 80.0;
    load_following_state t = warm(19700.0);
    CHECK(ask(less, t, 10000.0, 3000.0, st).power_W == doctest::Approx(25132.7).epsilon(1e-5));  // 80·314.159
  }
  SUBCASE("thermo: the thermostat's levels decide when the engine runs") {
    load_following_state s;
    CHECK(ask(c, s, 10000.0, 3000.0, st).mode == engine_mode::off);  // SoC 0.7 is not below 0.60
    auto higher = c;
    higher.rule.thermo.on_soc = 0.75;
    load_following_state t;
    CHECK(ask(higher, t, 10000.0, 3000.0, st).mode == engine_mode::idle);  // 0.7 < 0.75: warm-up
    stepper off = st;
    off.key = false;
    load_following_state u = warm(19700.0);
    CHECK(ask(c, u, 10000.0, 3000.0, off).mode == engine_mode::off);
  }
}

// =============================================================================
// thesis_shift and hysteresis_shift (control/shift.hpp)
// =============================================================================

namespace {

/// thesis_shift on the thesis manual gearbox in gear g at an input speed of
/// `rpm` carrying `torque` N·m (output power T·ω_in).
std::size_t thesis_at(const thesis_shift& r, std::size_t g, double rpm, double torque, std::size_t step = 10) {
  const auto gb = thesis_manual_gearbox();
  const double w = from_rpm(rpm) / (gb.final_drive_ratio * gb.ratio[g - 1]);
  return r.select(gb, 0, shift_query{g, w, torque * from_rpm(rpm), 0.0, 100.0, step});
}

// The hysteresis tests' engine and gearbox (as in shift_test.cpp): full load
// 100 N·m flat, idle 800 rpm; gears 3, 2, 1, final drive 1, each gear 0.9 and
// the final drive 0.9 efficient (0.81 of the input reaches the wheels).
map_engine<linear_interp> flat_engine() {
  engine_map_data d;
  d.id = "flat";
  d.displacement_L = 1.5;
  d.speed_rad_s = vec({50.0, 700.0});
  d.torque_Nm = vec({10.0, 50.0});
  d.fuel_rate_g_per_s.resize(2, 2);
  d.fuel_rate_g_per_s << 0.2, 1.0, 0.6, 3.0;
  d.curve_speed_rad_s = vec({50.0, 700.0});
  d.max_torque_Nm = vec({100.0, 100.0});
  d.closed_throttle_torque_Nm = vec({-10.0, -10.0});
  d.lhv_J_per_g = 42600.0;
  d.density_g_per_L = 740.0;
  return {d, {from_rpm(800.0)}};
}
stepped_gearbox<3> three_gears() { return {{3.0, 2.0, 1.0}, {0.0, 0.0, 0.0}, {0.9, 0.9, 0.9}, 1.0, 0.9}; }

}  // namespace

TEST_CASE("thesis_shift: each threshold moves the choice its way") {
  // Hand: gear 3 at 2000 rpm with 135 N·m: no lugging (> 800), no over-speed
  // (< 6000), not high (<= 0.8·180 = 144), not low (>= 0.7·180 = 126): holds.
  thesis_shift r;
  r.torque_ref_Nm = 180.0;
  CHECK(thesis_at(r, 3, 2000.0, 135.0) == 3);
  SUBCASE("lug_rpm") {
    auto q = r;
    q.lug_rpm = 2100.0;  // 2000 < 2100: down
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 2);
  }
  SUBCASE("overspeed_rpm") {
    auto q = r;
    q.overspeed_rpm = 1900.0;  // 2000 > 1900: up
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 4);
  }
  SUBCASE("k_high") {
    auto q = r;
    q.k_high = 0.7;  // 135 > 0.7·180 = 126: down
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 2);
  }
  SUBCASE("k_low") {
    auto q = r;
    q.k_low = 0.78;  // 135 < 0.78·180 = 140.4 (and not > 144): up
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 4);
  }
  SUBCASE("torque_ref_Nm scales both torque thresholds") {
    auto q = r;
    q.torque_ref_Nm = 160.0;  // high 128 < 135: down
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 2);
    q.torque_ref_Nm = 200.0;  // high 160, low 140 > 135: up
    CHECK(thesis_at(q, 3, 2000.0, 135.0) == 4);
  }
  SUBCASE("hold_steps") {
    auto q = r;
    q.hold_steps = 10;  // step 10 <= 10: first gear
    CHECK(thesis_at(q, 3, 2000.0, 135.0, 10) == 1);
    CHECK(thesis_at(q, 3, 2000.0, 135.0, 11) == 3);
  }
}

TEST_CASE("hysteresis_shift: each threshold moves the choice its way") {
  // Hand: input torque in gear g = (P_out / 0.81 + 500 W) / ω_in.
  const auto gb = three_gears();
  const auto e = flat_engine();
  const hysteresis_shift h;  // up 1500 rpm / 0.6, down 1100 rpm / 0.9, dwell 2 s, over-speed 6000 rpm
  auto sel = [&](const hysteresis_shift& r, std::size_t g, double wheel, double p, double since) {
    return r.select(gb, e, shift_query{g, wheel, p, 500.0, since, 100});
  };
  SUBCASE("up_rpm: up only if the next gear turns at least that fast") {
    const double w = from_rpm(1400.0) / 2.0;  // gear 2 would turn at 1400 rpm (gear 1 at 2100)
    CHECK(sel(h, 1, w, 0.0, 5.0) == 1);        // 1400 < 1500
    auto lower = h;
    lower.up_rpm = 1300.0;  // 1400 >= 1300, torque 500/146.6 = 3.4 N·m <= 60: up
    CHECK(sel(lower, 1, w, 0.0, 5.0) == 2);
  }
  SUBCASE("down_rpm: down when the engine turns slower") {
    const double w = from_rpm(1200.0) / 2.0;  // gear 2 at 1200 rpm; gear 3 would be at 600 < 1500
    CHECK(sel(h, 2, w, 0.0, 5.0) == 2);        // 1200 is not below 1100
    auto higher = h;
    higher.down_rpm = 1300.0;
    CHECK(sel(higher, 2, w, 0.0, 5.0) == 1);
  }
  SUBCASE("k_up: up only if the next gear needs at most that share of full load") {
    // Gear 2 at 2000 rpm = 209.44 rad/s, 9 kW out: (11111.1 + 500)/209.44 = 55.4 N·m.
    const double w = from_rpm(2000.0) / 2.0;
    CHECK(sel(h, 1, w, 9000.0, 5.0) == 2);  // 55.4 <= 60
    auto lower = h;
    lower.k_up = 0.5;  // 55.4 > 50: stays
    CHECK(sel(lower, 1, w, 9000.0, 5.0) == 1);
  }
  SUBCASE("k_down: down when the gear needs more than that share of full load") {
    // Gear 2 at 2000 rpm, 13 kW out: (16049.4 + 500)/209.44 = 79.0 N·m; gear 3 at 1000 rpm < 1500.
    const double w = from_rpm(2000.0) / 2.0;
    CHECK(sel(h, 2, w, 13000.0, 5.0) == 2);  // 79.0 <= 90
    auto lower = h;
    lower.k_down = 0.75;  // 79.0 > 75: down
    CHECK(sel(lower, 2, w, 13000.0, 5.0) == 1);
  }
  SUBCASE("dwell_s: no unforced shift within it") {
    const double w = from_rpm(2000.0) / 2.0;  // gear 2 would turn at 2000 rpm, light load: up once free
    CHECK(sel(h, 1, w, 0.0, 1.0) == 1);        // 1 s < 2 s
    auto shorter = h;
    shorter.dwell_s = 0.5;
    CHECK(sel(shorter, 1, w, 0.0, 1.0) == 2);
  }
  SUBCASE("overspeed_rpm: forced up above it, even in the dwell time") {
    const double w = from_rpm(5000.0) / 3.0;  // gear 1 at 5000 rpm = 523.6 rad/s
    CHECK(sel(h, 1, w, 0.0, 0.5) == 1);        // 5000 < 6000 and in the dwell time
    auto lower = h;
    lower.overspeed_rpm = 4500.0;
    CHECK(sel(lower, 1, w, 0.0, 0.5) == 2);
  }
}

// =============================================================================
// least_power_gear (control/shift.hpp)
// =============================================================================

namespace {

/// A machine with ±80 N·m at every speed up to 1000 rad/s whose electrical
/// power is the mechanical power plus 10 W per rad/s (a drag loss): the
/// slowest feasible gear draws least.
struct drag_machine {
  struct point {
    double electrical_W;
  };
  [[nodiscard]] double max_torque(double) const noexcept { return 80.0; }
  [[nodiscard]] double min_torque(double) const noexcept { return -80.0; }
  [[nodiscard]] double max_speed() const noexcept { return 1000.0; }
  [[nodiscard]] point run(double w, double t) const noexcept { return {t * w + 10.0 * w}; }
};

}  // namespace

TEST_CASE("least_power_gear: machine_ratio, dwell_s and min_gain move the choice their way") {
  // Hand: wheel 100 rad/s, 8100 W out, so 8100 / 0.81 = 10 000 W at the
  // gearbox input in every gear; the machine turns at 100·ratio·machine_ratio
  // with ratios 3, 2, 1 and draws 10 000 + 10·ω.
  const auto gb = three_gears();
  const drag_machine m;
  auto sel = [&](const least_power_gear& r, std::size_t g, double since) {
    return r.select(gb, m, shift_query{g, 100.0, 8100.0, 0.0, since, 100});
  };
  SUBCASE("machine_ratio: the speeds, hence which gears fit the torque limit") {
    // Ratio 1: gear 3 at 100 rad/s needs 100 N·m > 80 (infeasible); gear 2: 200 rad/s, 50 N·m,
    // 12 000 W; gear 1: 300 rad/s, 13 000 W. From gear 1: 12 000 < 13 000·0.97: gear 2.
    CHECK(sel(least_power_gear{1.0, 5.0, 0.03}, 1, 10.0) == 2);
    // Ratio 2: gear 3 at 200 rad/s, 50 N·m, 12 000 W; gear 2 14 000; gear 1 16 000: gear 3.
    CHECK(sel(least_power_gear{2.0, 5.0, 0.03}, 1, 10.0) == 3);
  }
  SUBCASE("min_gain: the least saving that leaves a feasible gear") {
    // Ratio 2, in gear 2 (14 000 W); gear 3 draws 12 000 W, a 14.3 % saving.
    CHECK(sel(least_power_gear{2.0, 5.0, 0.03}, 2, 10.0) == 3);  // 12 000 < 14 000·0.97 = 13 580
    CHECK(sel(least_power_gear{2.0, 5.0, 0.10}, 2, 10.0) == 3);  // 12 000 < 12 600
    CHECK(sel(least_power_gear{2.0, 5.0, 0.20}, 2, 10.0) == 2);  // 12 000 is not below 11 200
  }
  SUBCASE("dwell_s: a feasible gear is kept for that long") {
    CHECK(sel(least_power_gear{2.0, 5.0, 0.03}, 2, 1.0) == 2);  // 1 s < 5 s
    CHECK(sel(least_power_gear{2.0, 0.5, 0.03}, 2, 1.0) == 3);  // 1 s >= 0.5 s
  }
}

// =============================================================================
// thesis_cvt_ratio and best_efficiency_ratio (control/cvt_ratio.hpp)
// =============================================================================

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

/// The thesis's Justy push-belt CVT (data/maps/advisor_tx_cvt50_subaru_justy_ecvt.json):
/// input speed = wheel · 3.84 · 1.48 · ratio = wheel · 5.6832 · ratio, ratio 0.46-2.6.
pushbelt_cvt justy() { return pushbelt_cvt(io::load_cvt_map(data_dir + "/maps/advisor_tx_cvt50_subaru_justy_ecvt.json"), {}); }

/// Past the hold, steady at `ratio` (no consecutive decreases: the step is not doubled).
cvt_state steady(double ratio) {
  cvt_state s;
  s.ratio = ratio;
  s.history = {ratio, ratio, ratio, ratio, ratio};
  s.moving_steps = 10;
  return s;
}

}  // namespace

TEST_CASE("thesis_cvt_ratio: each threshold moves the ratio its way") {
  // Hand: ratio 1.5 at wheel 20 rad/s turns the input at 20·5.6832·1.5 =
  // 170.5 rad/s = 1628 rpm (inside 800-5000); with torque_ref 171.6 N·m the
  // torque threshold is 0.8·171.6 = 137.28 N·m.
  const pushbelt_cvt cvt = justy();
  thesis_cvt_ratio r;
  r.torque_ref_Nm = 171.6;
  auto next = [&](const thesis_cvt_ratio& q, double torque, cvt_state s = steady(1.5)) {
    return q.select(cvt, s, 20.0, torque);
  };
  CHECK(next(r, 130.0) == doctest::Approx(1.45));  // no rule matches: down by 0.05
  SUBCASE("lug_rpm") {
    auto q = r;
    q.lug_rpm = 1700.0;  // 1628 < 1700 and 1.5 < 2.6: up
    CHECK(next(q, 130.0) == doctest::Approx(1.55));
  }
  SUBCASE("overspeed_rpm") {
    CHECK(next(r, 150.0) == doctest::Approx(1.55));  // 150 > 137.28: up
    auto q = r;
    q.overspeed_rpm = 1600.0;  // 1628 > 1600: down first
    CHECK(next(q, 150.0) == doctest::Approx(1.45));
  }
  SUBCASE("k_torque") {
    auto q = r;
    q.k_torque = 0.7;  // 130 > 0.7·171.6 = 120.12: up
    CHECK(next(q, 130.0) == doctest::Approx(1.55));
  }
  SUBCASE("torque_ref_Nm") {
    auto q = r;
    q.torque_ref_Nm = 150.0;  // 130 > 0.8·150 = 120: up
    CHECK(next(q, 130.0) == doctest::Approx(1.55));
  }
  SUBCASE("step") {
    auto q = r;
    q.step = 0.1;
    CHECK(next(q, 130.0) == doctest::Approx(1.40));
    CHECK(next(q, 150.0) == doctest::Approx(1.60));
  }
  SUBCASE("hold_steps") {
    auto q = r;
    q.hold_steps = 11;  // 10 moving steps: the history length 11 is not past 11: the maximum ratio
    CHECK(next(q, 130.0) == 2.6);
    q.hold_steps = 10;
    CHECK(next(q, 130.0) == doctest::Approx(1.45));
  }
}

TEST_CASE("best_efficiency_ratio: the driving floor lifts the engine only when above the line") {
  // Hand: the peaked engine's line puts 4500 W at 4500 / 30 = 150 rad/s; wheel
  // 20 rad/s gives 113.664 rad/s per unit ratio. With no positive power the
  // target is idle, 100 rad/s, whatever the floor.
  const auto e = peaked_engine();
  const pushbelt_cvt cvt = justy();
  const double per_ratio = 20.0 * 3.84 * 1.48;
  const best_efficiency_ratio none(e);
  CHECK(none.select(cvt, 20.0, 4500.0).ratio == doctest::Approx(150.0 / per_ratio));
  SUBCASE("a floor below the line changes nothing") {
    const best_efficiency_ratio low(e, 120.0);
    CHECK(low.select(cvt, 20.0, 4500.0).ratio == doctest::Approx(150.0 / per_ratio));
  }
  SUBCASE("a floor above the line holds the engine at the floor") {
    const best_efficiency_ratio high(e, 180.0);
    const auto c = high.select(cvt, 20.0, 4500.0);
    CHECK(c.ratio == doctest::Approx(180.0 / per_ratio));  // 1.5836
    CHECK_FALSE(c.limited);
    CHECK(cvt.input_speed(c.ratio, 20.0) >= 180.0);
  }
  SUBCASE("coasting and braking aim at idle whatever the floor") {
    const best_efficiency_ratio high(e, 180.0);
    CHECK(high.select(cvt, 20.0, 0.0).ratio == doctest::Approx(100.0 / per_ratio));
    CHECK(high.select(cvt, 20.0, -3000.0).ratio == doctest::Approx(100.0 / per_ratio));
  }
}

// =============================================================================
// place_in_window (vehicle/build/sizing.hpp, included by vehicle/builder.hpp)
// =============================================================================

namespace {
struct levels {
  double soc_target = 0.0, soc_low = 0.0, soc_high = 0.0;
  double engine_on_W = 0.0, engine_off_W = 0.0, charge_gain_W = 0.0;
};
}  // namespace

TEST_CASE("place_in_window: levels at their place in the SoC window, powers as shares of rated power") {
  // Hand (the rule's comment): target at the window's middle, low and high
  // 1/8 of the window in from its ends; on above 1/6 and off below 1/12 of
  // the rated power; charge gain = rated power per unit SoC.
  SUBCASE("window 0.3-0.9, 60 kW") {
    levels m;
    vehicle::detail::place_in_window(m, 0.3, 0.9, 60000.0);
    CHECK(m.soc_target == doctest::Approx(0.6));    // 0.3 + 0.6/2
    CHECK(m.soc_low == doctest::Approx(0.375));     // 0.3 + 0.6/8
    CHECK(m.soc_high == doctest::Approx(0.825));    // 0.9 − 0.6/8
    CHECK(m.engine_on_W == doctest::Approx(10000.0));  // 60 000 / 6
    CHECK(m.engine_off_W == doctest::Approx(5000.0));  // 60 000 / 12
    CHECK(m.charge_gain_W == doctest::Approx(60000.0));
  }
  SUBCASE("the Prius window 0.4-0.8 gives best_line_split's default levels") {
    best_line_split m;
    vehicle::detail::place_in_window(m, 0.4, 0.8, 43000.0);
    CHECK(m.soc_target == doctest::Approx(0.6));
    CHECK(m.soc_low == doctest::Approx(0.45));
    CHECK(m.soc_high == doctest::Approx(0.75));
    CHECK(m.engine_on_W == doctest::Approx(7166.67).epsilon(1e-5));   // 43 000 / 6
    CHECK(m.engine_off_W == doctest::Approx(3583.33).epsilon(1e-5));  // 43 000 / 12
  }
  SUBCASE("the placed levels drive efficient_parallel_control") {
    // Window 0.3-0.9, 60 kW: on above 10 kW. Stopped, SoC 0.6 (target), shaft 200 rad/s:
    // demand 9 kW → 9500 W: electric; 9.6 kW → 10 100 W: starts.
    parts::efficient_parallel_control c;
    c.best_torque = best_torque_curve(peaked_engine());
    vehicle::detail::place_in_window(c, 0.3, 0.9, 60000.0);
    const stepper st;
    const coupler d;
    parts::engine_switch s, t;
    CHECK(st.ask(c, s, 0.6, d, coupler_preview{200.0, 9000.0}).mode == engine_mode::off);
    CHECK(st.ask(c, t, 0.6, d, coupler_preview{200.0, 9600.0}).mode == engine_mode::deliver);
    // Running at SoC 0.80 (below 0.825), demand 20 kW: 20 500 − 60000·0.2 = 8500 W >= 5000: on;
    // at SoC 0.83 (above 0.825; 20 500 − 13 800 = 6700 W) it stops.
    parts::engine_switch u = running(), v = running();
    const auto on = st.ask(c, u, 0.80, d, coupler_preview{200.0, 20000.0});
    CHECK(on.mode == engine_mode::deliver);
    CHECK(on.power_W == doctest::Approx(8500.0));
    CHECK(st.ask(c, v, 0.83, d, coupler_preview{200.0, 20000.0}).mode == engine_mode::off);
  }
}
