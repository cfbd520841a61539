// Unit tests for control/load_following.hpp: the thesis's semi-load-following
// controller for the parallel hybrid (thesis-model.md §5.3) and the
// engine-never-on controller for EV runs.
//
// Defaults as in the 1998 WVU FutureCar: thermostat on below 60 % SoC, off
// above 80 %, 19-step warm-up counter (20 idle decisions, then deliver);
// engine power 0.8·Pt + CRG, CRG = (0.8 − SoC)·70 000 + 5 000 W; torque cap
// 40 N·m below 1500 rpm, 100 N·m at and above.
#include <doctest/doctest.h>

#include <hevsim/control/load_following.hpp>
#include <hevsim/control/thermostat.hpp>
#include <hevsim/core/units.hpp>

using namespace hevsim;

namespace {

constexpr double rpm = units::rpm;  // rad/s per rpm, 2π/60
constexpr double two_pi_over_60 = 2.0 * 3.14159265358979323846 / 60.0;  // the same, by hand

/// A state that has idled through its warm-up at `soc` and delivers from now on.
load_following_state warmed_up(const semi_load_following& c, double soc) {
  load_following_state s;
  for (int k = 0; k < 20; ++k) (void)c.decide(s, soc, 0.0, 3000.0 * rpm);
  c.update(s, soc);
  return s;
}

}  // namespace

TEST_CASE("semi_load_following has the thesis's parameters by default") {
  const semi_load_following c;
  CHECK(c.thermo.on_soc == 0.60);
  CHECK(c.thermo.off_soc == 0.80);
  CHECK(c.thermo.warmup_steps == 19);
  CHECK(c.load_fraction == 0.8);
  CHECK(c.charge_target_soc == 0.8);
  CHECK(c.charge_gain_W == 70000.0);
  CHECK(c.charge_offset_W == 5000.0);
  CHECK(c.cap_speed_rpm == 1500.0);
  CHECK(c.low_speed_cap_Nm == 40.0);
  CHECK(c.cap_Nm == 100.0);
}

TEST_CASE("semi_load_following update sets the charge term from the SoC") {
  const semi_load_following c;
  load_following_state s;
  c.update(s, 0.59);
  CHECK(s.charge_W == doctest::Approx(19700.0).epsilon(1e-12));  // (0.8 − 0.59)·70 000 + 5 000 = 14 700 + 5 000
  c.update(s, 0.8);
  CHECK(s.charge_W == doctest::Approx(5000.0).epsilon(1e-12));  // at the target only the offset
  c.update(s, 0.9);
  CHECK(s.charge_W == doctest::Approx(-2000.0).epsilon(1e-12));  // (0.8 − 0.9)·70 000 + 5 000
}

TEST_CASE("semi_load_following idles for 20 decisions below 60 percent SoC and then delivers") {
  const semi_load_following c;
  load_following_state s;
  const double soc = 0.59, demand = 10000.0, w = 3000.0 * rpm;  // 314.16 rad/s: the 100 N·m cap, 31.4 kW
  c.update(s, soc);  // CRG = 19 700 W
  // Thermostat: 0.59 < 0.60 starts it; the counter climbs 1 … 20 while idling (not > 19).
  for (int k = 1; k <= 20; ++k) {
    CAPTURE(k);
    const engine_command cmd = c.decide(s, soc, demand, w);
    CHECK(cmd.mode == engine_mode::idle);
    CHECK(cmd.power_W == 0.0);
    c.update(s, soc);
  }
  // 21st: counter 20 > 19 → deliver 0.8·10 000 + 19 700 = 27 700 W (below the 31 416 W cap).
  const engine_command cmd = c.decide(s, soc, demand, w);
  CHECK(cmd.mode == engine_mode::deliver);
  CHECK(cmd.power_W == doctest::Approx(0.8 * 10000.0 + 19700.0).epsilon(1e-12));
}

TEST_CASE("semi_load_following caps the engine at 40 N·m below 1500 rpm") {
  const semi_load_following c;
  load_following_state s = warmed_up(c, 0.59);  // CRG = 19 700 W
  // 1000 rpm = 104.72 rad/s: cap 40·104.72 = 4188.8 W, far below 0.8·10 000 + 19 700.
  const engine_command cmd = c.decide(s, 0.59, 10000.0, 1000.0 * rpm);
  CHECK(cmd.mode == engine_mode::deliver);
  CHECK(cmd.power_W == doctest::Approx(40.0 * 1000.0 * two_pi_over_60).epsilon(1e-12));
  // 1400 rpm = 146.61 rad/s: still the low cap, 40·146.61 = 5864.3 W.
  CHECK(c.decide(s, 0.59, 10000.0, 1400.0 * rpm).power_W == doctest::Approx(40.0 * 1400.0 * two_pi_over_60));
}

TEST_CASE("semi_load_following caps the engine at 100 N·m above 1500 rpm") {
  const semi_load_following c;
  load_following_state s = warmed_up(c, 0.59);  // CRG = 19 700 W
  // 1600 rpm = 167.55 rad/s: cap 100·167.55 = 16 755 W < 27 700 W asked.
  const engine_command cmd = c.decide(s, 0.59, 10000.0, 1600.0 * rpm);
  CHECK(cmd.power_W == doctest::Approx(100.0 * 1600.0 * two_pi_over_60).epsilon(1e-12));
  // 3000 rpm = 314.16 rad/s: cap 31 416 W; 27 700 W passes uncapped.
  CHECK(c.decide(s, 0.59, 10000.0, 3000.0 * rpm).power_W == doctest::Approx(27700.0).epsilon(1e-12));
  // Exactly 1500 rpm is not below 1500: the 100 N·m cap, 100·157.08 = 15 708 W.
  CHECK(c.decide(s, 0.59, 10000.0, 1500.0 * rpm).power_W ==
        doctest::Approx(100.0 * 1500.0 * two_pi_over_60).epsilon(1e-12));
}

TEST_CASE("semi_load_following delivers only the charge term when the demand is not positive") {
  const semi_load_following c;
  load_following_state s = warmed_up(c, 0.59);  // CRG = 19 700 W
  for (const double demand : {0.0, -5000.0, -40000.0}) {
    CAPTURE(demand);
    const engine_command cmd = c.decide(s, 0.59, demand, 3000.0 * rpm);
    CHECK(cmd.mode == engine_mode::deliver);
    CHECK(cmd.power_W == doctest::Approx(19700.0).epsilon(1e-12));  // CRG alone, under the 31.4 kW cap
  }
}

TEST_CASE("semi_load_following never asks for negative engine power") {
  const semi_load_following c;
  load_following_state s = warmed_up(c, 0.59);
  s.charge_W = -30000.0;  // a charge term below −0.8·demand
  // 0.8·10 000 − 30 000 = −22 000 W → 0.
  const engine_command cmd = c.decide(s, 0.59, 10000.0, 3000.0 * rpm);
  CHECK(cmd.mode == engine_mode::deliver);
  CHECK(cmd.power_W == 0.0);
}

TEST_CASE("semi_load_following keeps the engine off above 60 percent SoC") {
  const semi_load_following c;
  load_following_state s;
  c.update(s, 0.7);
  for (int k = 0; k < 30; ++k) {
    const engine_command cmd = c.decide(s, 0.7, 20000.0, 3000.0 * rpm);
    CHECK(cmd.mode == engine_mode::off);
    CHECK(cmd.power_W == 0.0);
  }
}

TEST_CASE("parallel_engine_never_on is always off with no power") {
  const parallel_engine_never_on c;
  load_following_state s;
  for (const double soc : {0.0, 0.1, 0.59, 0.9}) {
    for (const double demand : {-20000.0, 0.0, 50000.0}) {
      CAPTURE(soc);
      CAPTURE(demand);
      const engine_command cmd = c.decide(s, soc, demand, 3000.0 * rpm);
      CHECK(cmd.mode == engine_mode::off);
      CHECK(cmd.power_W == 0.0);
      c.update(s, soc);
      CHECK(s.charge_W == 0.0);  // update() leaves the state alone
    }
  }
}
