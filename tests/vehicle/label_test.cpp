// Unit tests for vehicle/label.hpp: the EPA label formulas against values
// worked out by hand (the arithmetic is in the comments).
#include <doctest/doctest.h>

#include <hevsim/vehicle/label.hpp>

namespace lb = hevsim::label;

TEST_CASE("label: 2008 city formula on a 30 mpg UDDS") {
  // 1.1805 / 30 = 0.03935; + 0.003259 = 0.042609; 1 / 0.042609 = 23.46922...
  CHECK(lb::city_2008(30.0) == doctest::Approx(23.469220).epsilon(1e-7));
}

TEST_CASE("label: 2008 highway formula on a 40 mpg HWFET") {
  // 1.3466 / 40 = 0.033665; + 0.001376 = 0.035041; 1 / 0.035041 = 28.53800...
  CHECK(lb::highway_2008(40.0) == doctest::Approx(28.537998).epsilon(1e-7));
}

TEST_CASE("label: 1985 factors are 0.90 city and 0.78 highway") {
  CHECK(lb::city_1985(30.0) == doctest::Approx(27.0));
  CHECK(lb::highway_1985(40.0) == doctest::Approx(31.2));
}

TEST_CASE("label: combined is the 55/45 harmonic mean") {
  // 1 / (0.55/30 + 0.45/40) = 1 / (0.0183333 + 0.01125) = 1 / 0.0295833 = 33.80282
  CHECK(lb::combined_mpg(30.0, 40.0) == doctest::Approx(33.802817).epsilon(1e-7));
  // Equal city and highway: combined equals both.
  CHECK(lb::combined_mpg(25.0, 25.0) == doctest::Approx(25.0));
}

TEST_CASE("label: a fuel label keeps the unadjusted values beside both methods") {
  const lb::fuel_label l = lb::fuel_label_from(30.0, 40.0);
  CHECK(l.unadjusted.city == 30.0);
  CHECK(l.unadjusted.highway == 40.0);
  CHECK(l.unadjusted.combined == doctest::Approx(33.802817).epsilon(1e-7));
  // 1 / (0.55/23.469220 + 0.45/28.537998) = 25.50799
  CHECK(l.epa2008.combined == doctest::Approx(25.507992).epsilon(1e-7));
  // 1 / (0.55/27 + 0.45/31.2) = 28.74104
  CHECK(l.epa1985.combined == doctest::Approx(28.741044).epsilon(1e-7));
}

TEST_CASE("label: electric figures divide by 0.7 and average kWh per mile 55/45") {
  const lb::electric_label l = lb::electric_label_from(0.2, 0.3);
  // 0.2 / 0.7 = 0.285714, 0.3 / 0.7 = 0.428571; 0.55·0.285714 + 0.45·0.428571 = 0.35
  CHECK(l.label_kWh_per_mi.city == doctest::Approx(0.2857142857));
  CHECK(l.label_kWh_per_mi.highway == doctest::Approx(0.4285714286));
  CHECK(l.label_kWh_per_mi.combined == doctest::Approx(0.35));
  CHECK(l.unadjusted_kWh_per_mi.combined == doctest::Approx(0.245));  // 0.55·0.2 + 0.45·0.3
  // 33.705 / 0.285714 = 117.9675; 33.705 / 0.35 = 96.3
  CHECK(l.label_mpge.city == doctest::Approx(117.9675));
  CHECK(l.label_mpge.combined == doctest::Approx(96.3));
}

TEST_CASE("label: mpg from litres and metres") {
  // 10 miles on 1 US gallon: 16093.44 m, 3.785411784 L.
  CHECK(lb::mpg_of(16093.44, 3.785411784) == doctest::Approx(10.0));
}
