// Unit tests for core/soc_correction.hpp on synthetic runs whose results are
// built by hand, so that the exact answer is known: fuel per metre exactly
// linear in ΔSoC for the two-run linear correction (SAE J1711), and a ΔSoC
// that is a known function of the initial SoC for the zero-ΔSoC iteration.
#include <doctest/doctest.h>

#include <hevsim/core/results.hpp>
#include <hevsim/core/soc_correction.hpp>
#include <hevsim/core/units.hpp>

#include <cmath>
#include <vector>

using namespace hevsim;

namespace {

doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

constexpr double F0 = 2000.0;  // J/m at ΔSoC = 0 (the answer to recover)
constexpr double K = 8000.0;   // J/m per unit ΔSoC (more fuel when the run banks charge)

/// A run from `soc` ending with ΔSoC = 0.5·(0.6 − soc), distance 10 km + 10 km·soc (so the
/// per-metre normalisation matters), fuel (F0 + K·ΔSoC)·distance, thesis reporting units.
run_result linear_run(double soc) {
  run_result r;
  r.conventions = {units::mile_thesis, units::gasoline_gallon_thesis_J};
  r.initial_soc = soc;
  r.final_soc = soc + 0.5 * (0.6 - soc);
  r.distance_m = 10000.0 + 10000.0 * soc;
  r.fuel_J = (F0 + K * (r.final_soc - r.initial_soc)) * r.distance_m;
  r.ledger.sources.fuel = r.fuel_J;
  return r;
}

/// A run from `soc` with ΔSoC = gain·(0.6 − soc): battery energy change ΔSoC·1e7 J
/// (stored > 0 when the run ends fuller), fuel `fuel` J.
run_result zero_delta_run(double soc, double gain, double fuel) {
  run_result r;
  r.initial_soc = soc;
  r.final_soc = soc + gain * (0.6 - soc);
  r.distance_m = 10000.0;
  r.fuel_J = fuel;
  r.ledger.sources.fuel = fuel;
  r.ledger.stored.battery = (r.final_soc - r.initial_soc) * 1e7;
  return r;
}

}  // namespace

TEST_CASE("linear_soc_correction: two runs straddling zero delta SoC recover the consumption at zero") {
  std::vector<double> asked;
  const linear_soc_result r = linear_soc_correction(
      [&](double soc) {
        asked.push_back(soc);
        return linear_run(soc);
      },
      0.80, 0.50);
  REQUIRE(asked.size() == 2);  // exactly two real runs, at the two SoCs asked for
  CHECK(asked[0] == 0.80);
  CHECK(asked[1] == 0.50);
  CHECK(r.valid);
  // ΔSoC_a = 0.5·(0.6 − 0.8) = −0.1, ΔSoC_b = 0.5·(0.6 − 0.5) = +0.05: they straddle 0.
  CHECK(r.a.delta_soc() == rel(-0.1));
  CHECK(r.b.delta_soc() == rel(0.05));
  CHECK(r.interpolated);
  // y_a = 2000 − 800 = 1200 J/m, y_b = 2000 + 400 = 2400 J/m; the line through them is 2000 at 0.
  CHECK(r.fuel_J_per_m == rel(F0));
  // mpge = miles per gallon in the run's conventions: (1/1609 mi/m) / (2000 J/m / 121 640 832 J/gal)
  const double gallon = 3.6e6 * 0.0002928 * 115400.0;  // 121.64 MJ (thesis §3)
  CHECK(r.mpge == rel(gallon / (2000.0 * 1609.0)));   // ≈ 37.80 mpge
  CHECK(r.mpge == rel(37.8001342449, 1e-9));  // 121640832 / 3218000
  // And the EPA units would give a different number: the conventions are the run's.
  CHECK(r.mpge != rel(units::gasoline_gallon_epa_J / (2000.0 * units::mile)));
}

TEST_CASE("linear_soc_correction: two runs on the same side of zero extrapolate and say so") {
  // From 0.8 and 0.7: ΔSoC = −0.1 and −0.05, both discharging.
  const linear_soc_result r = linear_soc_correction(linear_run, 0.80, 0.70);
  CHECK(r.valid);
  CHECK_FALSE(r.interpolated);
  CHECK(r.fuel_J_per_m == rel(F0));  // exactly linear data: extrapolation is exact too
}

TEST_CASE("linear_soc_correction: two runs with the same delta SoC are not valid") {
  const linear_soc_result r = linear_soc_correction(linear_run, 0.70, 0.70);
  CHECK_FALSE(r.valid);
  CHECK(r.fuel_J_per_m == 0.0);
  CHECK(r.mpge == 0.0);
}

TEST_CASE("zero_delta_soc: the fixed point converges to 0.6 when delta SoC is half the distance to it") {
  // s_{n+1} = s_n + 0.5·(0.6 − s_n): the error to 0.6 halves each run, 0.2 at the start.
  // ratio = ΔSoC·1e7/1e8 = −0.05·e. |ratio| < 1e-4 needs e < 0.002: e_8 = 0.2/2⁷ = 0.0015625.
  int runs = 0;
  const zero_delta_result z = zero_delta_soc(
      [&](double s) {
        ++runs;
        return zero_delta_run(s, 0.5, 1e8);
      },
      0.80, 1e-4);
  CHECK(z.converged);
  CHECK(z.iterations == 8);
  CHECK(runs == 8);
  CHECK(z.initial_soc == rel(0.6 + 0.2 / 128.0));  // 0.6015625
  CHECK(std::abs(z.ratio) < 1e-4);
  CHECK(z.ratio == rel(-0.05 * 0.2 / 128.0, 1e-6));
  CHECK(z.run.initial_soc == z.initial_soc);
}

TEST_CASE("zero_delta_soc: with the default tolerance it stops at the second run from 0.75") {
  // Run 1 from 0.75: ΔSoC = −0.075, |ratio| = 0.0075 ≥ 0.005 → start at 0.675.
  // Run 2 from 0.675: ΔSoC = −0.0375, |ratio| = 0.00375 < 0.005 → converged.
  const zero_delta_result z = zero_delta_soc([](double s) { return zero_delta_run(s, 0.5, 1e8); }, 0.75);
  CHECK(z.converged);
  CHECK(z.iterations == 2);
  CHECK(z.initial_soc == rel(0.675));
  CHECK(std::abs(z.ratio) < 0.005);
}

TEST_CASE("zero_delta_soc: an overshooting run switches to bisection and still converges") {
  // ΔSoC = 1.5·(0.6 − s), ratio = 0.15·(0.6 − s). From 0.8: ΔSoC −0.3 → 0.5; ΔSoC +0.15 → bracket
  // [0.5, 0.8] → 0.65; ΔSoC −0.075 (|ratio| 0.0075) → [0.5, 0.65] → 0.575; |ratio| 0.00375 < 0.005.
  const zero_delta_result z = zero_delta_soc([](double s) { return zero_delta_run(s, 1.5, 1e8); }, 0.80);
  CHECK(z.converged);
  CHECK(z.iterations == 4);
  CHECK(z.initial_soc == rel(0.575));
}

TEST_CASE("zero_delta_soc: a run without fuel stops after one iteration unconverged") {
  int runs = 0;
  const zero_delta_result z = zero_delta_soc(
      [&](double s) {
        ++runs;
        return zero_delta_run(s, 0.5, 0.0);
      },
      0.80);
  CHECK(runs == 1);
  CHECK(z.iterations == 1);
  CHECK_FALSE(z.converged);
  CHECK(z.initial_soc == 0.80);
  CHECK(z.ratio == 0.0);
}

TEST_CASE("zero_delta_soc: a run that never balances stops at max_iterations unconverged") {
  // ΔSoC always −0.1 whatever the start: the start walks down to the 0.05 clamp and stays.
  const zero_delta_result z = zero_delta_soc(
      [](double s) {
        run_result r;
        r.initial_soc = s;
        r.final_soc = s - 0.1;
        r.distance_m = 1.0;
        r.fuel_J = 1e8;
        r.ledger.stored.battery = -0.1 * 1e7;
        return r;
      },
      0.80, 0.005, 6);
  CHECK_FALSE(z.converged);
  CHECK(z.iterations == 6);
  CHECK(z.initial_soc == rel(0.3));  // 0.8 → 0.7 → 0.6 → 0.5 → 0.4 → 0.3 for the 6th run
}
