// Unit tests for components/cold_start.hpp (thesis-model.md §4.1):
// fuel × ((1 − CSP)·t/CST + CSP) while t < CST.
#include <doctest/doctest.h>

#include <hevsim/components/cold_start.hpp>

static_assert(hevsim::ColdStartModel<hevsim::linear_cold_start>);
static_assert(hevsim::ColdStartModel<hevsim::no_cold_start>);

TEST_CASE("linear_cold_start: with CSP 2 and CST 240 s the factor falls from 2 to 1") {
  const hevsim::linear_cold_start c{2.0, 240.0};
  CHECK(c.factor(0.0) == doctest::Approx(2.0));     // CSP
  CHECK(c.factor(60.0) == doctest::Approx(1.75));   // (1 − 2)·60/240 + 2
  CHECK(c.factor(120.0) == doctest::Approx(1.5));   // (1 − 2)·0.5 + 2
  CHECK(c.factor(240.0) == doctest::Approx(1.0));   // t = CST: no penalty
  CHECK(c.factor(1000.0) == doctest::Approx(1.0));  // and none beyond
}

TEST_CASE("linear_cold_start: the default is the thesis's CSP 2 and CST 240 s") {
  const hevsim::linear_cold_start c{};
  CHECK(c.initial_factor == 2.0);
  CHECK(c.duration_s == 240.0);
  CHECK(c.factor(239.0) == doctest::Approx(2.0 - 239.0 / 240.0));  // just before the end
}

TEST_CASE("linear_cold_start: other parameters follow the same line") {
  const hevsim::linear_cold_start c{3.0, 100.0};
  CHECK(c.factor(50.0) == doctest::Approx(2.0));  // (1 − 3)·0.5 + 3
  CHECK(c.factor(100.0) == doctest::Approx(1.0));
}

TEST_CASE("no_cold_start: the factor is always 1") {
  CHECK(hevsim::no_cold_start::factor(0.0) == 1.0);
  CHECK(hevsim::no_cold_start::factor(100.0) == 1.0);
}
