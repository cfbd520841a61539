#include <hevsim/core/cycle_stats.hpp>

#include <doctest/doctest.h>

using namespace hevsim;

TEST_CASE("cycle statistics of a hand-made trace") {
  // V = 0 0 1 2 2 2 1 0 m/s at 1 Hz; backward differences a = 0 0 1 1 0 0 -1 -1.
  drive_cycle c;
  c.name = "hand";
  c.speed_mps = {0, 0, 1, 2, 2, 2, 1, 0};
  const cycle_stats s = statistics(c);
  CHECK(s.samples == 8);
  CHECK(s.idle == doctest::Approx(3.0 / 8));          // samples 0, 1, 7
  CHECK(s.accelerating == doctest::Approx(2.0 / 8));  // samples 2, 3
  CHECK(s.decelerating == doctest::Approx(1.0 / 8));  // sample 6 (7 is at rest)
  CHECK(s.cruising == doctest::Approx(2.0 / 8));      // samples 4, 5
  CHECK(s.mean_speed_mps == doctest::Approx(1.0));
  CHECK(s.mean_running_speed_mps == doctest::Approx(8.0 / 5));
  CHECK(s.max_speed_mps == 2.0);
  CHECK(s.max_accel_mps2 == 1.0);
  CHECK(s.max_decel_mps2 == 1.0);
}

TEST_CASE("cycle statistics reject thresholds that are not positive") {
  drive_cycle c;
  c.name = "hand";
  c.speed_mps = {0, 1};
  CHECK_THROWS_WITH_AS((void)statistics(c, {0.0, 0.1}), doctest::Contains("idle_speed_mps 0"), data_error);
}
