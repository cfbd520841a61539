// Unit tests for control/thermostat.hpp against the printed program's order
// (thesis-model.md §5.2): on below 0.60, 20 idle warm-up steps before the
// engine delivers, off above 0.80 with that step idle, 19 more idle cool-down
// steps, one last zero-fuel cool-down step, then off.
#include <doctest/doctest.h>

#include <hevsim/control/thermostat.hpp>

#include <vector>

using namespace hevsim;

static_assert(is_running(engine_mode::idle));
static_assert(is_running(engine_mode::deliver));
static_assert(is_running(engine_mode::last_cooldown));
static_assert(!is_running(engine_mode::off));

TEST_CASE("thermostat: above the on threshold from the default state the engine stays off") {
  const thermostat t;  // on 0.60, off 0.80, warm-up 19
  thermostat_state s;
  for (double soc : {0.80, 0.70, 0.60, 0.95}) CHECK(t.decide(s, soc) == engine_mode::off);  // 0.60 is not < 0.60
  CHECK_FALSE(s.start_flag);
  CHECK(s.counter == 0);
}

TEST_CASE("thermostat: from 0.59 SoC the first 20 decisions idle and the 21st delivers") {
  const thermostat t;
  thermostat_state s;
  // Step 1: SoC < 0.60 with the flag down → counter reset to 0, flag up; counter 0 ≤ 19 → ++ and idle.
  // Steps 1..20 take the counter 0 → 20 and idle; step 21 sees 20 > 19 and delivers.
  for (int k = 1; k <= 20; ++k) {
    CAPTURE(k);
    CHECK(t.decide(s, 0.59) == engine_mode::idle);
    CHECK(s.counter == k);
    CHECK(s.start_flag);
  }
  CHECK(t.decide(s, 0.59) == engine_mode::deliver);
  CHECK(s.counter == 20);  // delivering leaves the counter alone
  // It keeps delivering while 0.60 ≤ SoC ≤ 0.80.
  for (double soc : {0.65, 0.75, 0.80}) CHECK(t.decide(s, soc) == engine_mode::deliver);
}

TEST_CASE("thermostat: above 0.80 the flag drops with an idle step then 19 idle steps and one last cool-down step") {
  const thermostat t;
  thermostat_state s;
  for (int k = 0; k < 21; ++k) (void)t.decide(s, 0.59);  // 20 idle + 1 deliver, counter 20
  REQUIRE(s.counter == 20);
  // SoC > 0.80: flag drops, this step idles; counter still 20, so not the last step.
  CHECK(t.decide(s, 0.81) == engine_mode::idle);
  CHECK_FALSE(s.start_flag);
  CHECK(s.counter == 20);
  // Flag down, counter > 0: count down and idle. 20 → 1 is 19 idle steps,
  std::vector<engine_mode> modes;
  for (int k = 0; k < 21; ++k) modes.push_back(t.decide(s, 0.81));
  for (int k = 0; k < 19; ++k) {
    CAPTURE(k);
    CHECK(modes[static_cast<std::size_t>(k)] == engine_mode::idle);
  }
  // then 1 → 0 leaves flag and counter both 0 while running: the last (zero-fuel) cool-down step,
  CHECK(modes[19] == engine_mode::last_cooldown);
  // then off.
  CHECK(modes[20] == engine_mode::off);
  CHECK(s.counter == 0);
  CHECK(t.decide(s, 0.70) == engine_mode::off);
}

TEST_CASE("thermostat: a SoC below 0.60 during the cool-down restarts the warm-up from zero") {
  const thermostat t;
  thermostat_state s;
  for (int k = 0; k < 21; ++k) (void)t.decide(s, 0.59);
  (void)t.decide(s, 0.81);                                  // flag drops, counter 20
  for (int k = 0; k < 5; ++k) (void)t.decide(s, 0.81);      // counter 20 → 15
  REQUIRE(s.counter == 15);
  // SoC < 0.60 with the flag down: counter reset to 0, flag up, then ++ → 1 and idle.
  CHECK(t.decide(s, 0.55) == engine_mode::idle);
  CHECK(s.start_flag);
  CHECK(s.counter == 1);
  for (int k = 2; k <= 20; ++k) CHECK(t.decide(s, 0.55) == engine_mode::idle);
  CHECK(t.decide(s, 0.55) == engine_mode::deliver);
}

TEST_CASE("thermostat: a shorter warm-up delivers after warmup plus 1 idle steps") {
  thermostat t;
  t.warmup_steps = 2;  // delivers once the counter exceeds 2: 3 idle steps first
  thermostat_state s;
  CHECK(t.decide(s, 0.5) == engine_mode::idle);
  CHECK(t.decide(s, 0.5) == engine_mode::idle);
  CHECK(t.decide(s, 0.5) == engine_mode::idle);
  CHECK(t.decide(s, 0.5) == engine_mode::deliver);
}

TEST_CASE("engine_never_on: the engine is always off whatever the SoC") {
  const engine_never_on c;
  thermostat_state s;
  for (double soc : {0.0, 0.1, 0.59, 0.6, 0.8, 0.81, 1.0}) CHECK(c.decide(s, soc) == engine_mode::off);
  CHECK_FALSE(s.start_flag);
  CHECK(s.counter == 0);
}
