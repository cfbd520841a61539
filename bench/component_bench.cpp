// Cost of one component step: map look-ups (nearest cell and bilinear, on
// a real engine map and on large synthetic maps), the engine's fuel look-up,
// the gear decisions, the CVT loss solve, the two battery models, the
// planetary gear set and the motor map. Each benchmark walks a fixed table
// of operating points spread over the component's range (so that neither
// the branch predictor nor the compiler sees one repeated query) and
// reports time per call; items processed = calls.
//
//   component_bench [--table] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "table_reporter.hpp"
#include "vehicles.hpp"

namespace {

using namespace hevsim;

constexpr std::size_t n_points = 1024;

/// n_points values in [lo, hi], scattered by a fixed low-discrepancy sequence.
std::vector<double> spread(double lo, double hi, double phase = 0.0) {
  std::vector<double> v(n_points);
  const double golden = 0.6180339887498949;
  for (std::size_t i = 0; i < n_points; ++i) {
    const double u = std::fmod(phase + golden * static_cast<double>(i), 1.0);
    v[i] = lo + u * (hi - lo);
  }
  return v;
}

/// Runs `f(i)` for i over the operating-point table, one call per iteration.
template <class F>
void walk(benchmark::State& state, F&& f) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(i));
    i = (i + 1) % n_points;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

const engine_map_data& passat_map() {
  static const engine_map_data d = scale_displacement(
      io::load_engine_map(report::data("maps/advisor_fc_ci67_vw_1p9_tdi.json")), 1.9);
  return d;
}

// A large smooth table on n × n points; `uneven` spaces the axes
// geometrically, so that the axis search cannot guess from the mean spacing.
template <LookupPolicy L>
table2d<L> synthetic_table(Eigen::Index n, bool uneven) {
  Eigen::VectorXd x(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(n - 1);
    x[k] = uneven ? std::pow(1000.0, u) : 1.0 + 999.0 * u;
    y[k] = uneven ? std::pow(500.0, u) : 1.0 + 499.0 * u;
  }
  Eigen::MatrixXd v(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) v(i, j) = std::sin(x[i] * 1e-3) * std::cos(y[j] * 2e-3);
  return table2d<L>("synthetic", axis("x", x), axis("y", y), v);
}

template <LookupPolicy L>
void BM_map_lookup_small(benchmark::State& state) {
  const engine_map_data& d = passat_map();
  const table2d<L> t("fuel", axis("torque", d.torque_Nm, extrapolation::linear), axis("speed", d.speed_rad_s),
                     d.fuel_rate_g_per_s);
  const auto r = spread(0.0, d.torque_Nm.maxCoeff() * 1.05), c = spread(d.speed_rad_s.minCoeff() * 0.9,
                                                                        d.speed_rad_s.maxCoeff(), 0.3);
  walk(state, [&](std::size_t i) { return t(r[i], c[i]).value; });
}

template <LookupPolicy L>
void BM_map_lookup_large(benchmark::State& state) {
  const bool uneven = state.range(0) != 0;
  const table2d<L> t = synthetic_table<L>(200, uneven);
  const auto r = spread(1.0, 1000.0), c = spread(1.0, 500.0, 0.3);
  walk(state, [&](std::size_t i) { return t(r[i], c[i]).value; });
}

template <LookupPolicy L>
void BM_engine_fuel(benchmark::State& state) {
  const map_engine<L> e(passat_map(), {800.0 * units::rpm});
  const auto w = spread(e.idle_speed(), e.max_speed()), t = spread(-30.0, 180.0, 0.3);
  walk(state, [&](std::size_t i) { return e.fuel(w[i], t[i]).fuel_W; });
}

// Gear decisions: the queries of a car between 5 and 35 m/s, demand −20…60 kW.
template <class Shift>
void shift_decision(benchmark::State& state, const Shift& shift) {
  const auto pt = bench::default_passat();
  const auto v = spread(5.0, 35.0), p = spread(-20e3, 60e3, 0.3), since = spread(0.0, 5.0, 0.6);
  const double r = pt.body().wheel_radius_m;
  walk(state, [&](std::size_t i) {
    const shift_query q{1 + i % 5, v[i] / r, p[i], 500.0, since[i], 100};
    return shift.select(pt.shaft_part<0>().gearbox, pt.drive().engine, q);
  });
}
void BM_gear_hysteresis(benchmark::State& state) {
  shift_decision(state, bench::default_passat().shaft_part<0>().shift);
}
void BM_gear_thesis(benchmark::State& state) {
  shift_decision(state, vehicles::thesis_shift_for(vehicles::box::manual5, passat_map().torque_Nm.maxCoeff()));
}

void BM_gear_least_power(benchmark::State& state) {
  const map_motor motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  const least_power_gear gears{series_common{}.motor_ratio};
  const auto gb = thesis_manual_gearbox(3.9);
  const auto v = spread(5.0, 30.0), p = spread(-15e3, 40e3, 0.3), since = spread(0.0, 8.0, 0.6);
  walk(state, [&](std::size_t i) {
    const shift_query q{1 + i % 5, v[i] / 0.33, p[i], 500.0, since[i], 100};
    return gears.select(gb, motor, q);
  });
}

void BM_cvt_solve(benchmark::State& state) {
  const pushbelt_cvt cvt(io::load_cvt_map(report::data("maps/advisor_tx_cvt50_subaru_justy_ecvt.json")), {});
  const auto ratio = spread(0.5, 2.5), wheel = spread(5.0 / 0.33, 30.0 / 0.33, 0.3), p = spread(-10e3, 40e3, 0.6);
  walk(state, [&](std::size_t i) { return cvt.solve(ratio[i], wheel[i], p[i]).loss_W; });
}

template <class B>
void battery_step(benchmark::State& state, const B& pack) {
  const auto p = spread(-15e3, 25e3), soc = spread(0.3, 0.9, 0.3);
  walk(state, [&](std::size_t i) {
    battery_state s{soc[i]};
    return pack.step(s, p[i], 1.0).loss_W;
  });
}
void BM_battery_thesis(benchmark::State& state) { battery_step(state, thesis_battery({324.0, 13.0, 0.52})); }
void BM_battery_rint(benchmark::State& state) {
  battery_step(state, rint_battery(io::load_battery_module(
                                       report::data("batteries/advisor_ess_pb12_hawker_genesis_12ah.json")),
                                   {27, 1, 22.0}));
}

void BM_planetary(benchmark::State& state) {
  const simple_planetary gear{30, 78, 0.98};
  const auto carrier = spread(0.0, 450.0), ring = spread(0.0, 600.0, 0.3), torque = spread(0.0, 100.0, 0.6);
  walk(state, [&](std::size_t i) {
    const auto t = gear.split(torque[i]);
    return gear.sun_speed(carrier[i], ring[i]) * t.sun_Nm + gear.loss_W(torque[i], carrier[i], ring[i]);
  });
}

void BM_motor_run(benchmark::State& state) {
  const map_motor motor(io::load_motor_map(report::data("maps/advisor_mc_pm32ev_uqm_sr218n.json")));
  const auto w = spread(0.0, motor.max_speed()), t = spread(-200.0, 220.0, 0.3);
  walk(state, [&](std::size_t i) { return motor.run(w[i], t[i]).electrical_W; });
}

}  // namespace

BENCHMARK(BM_map_lookup_small<nearest_cell>)->Apply(bench::fastest_too);
BENCHMARK(BM_map_lookup_small<linear_interp>)->Apply(bench::fastest_too);
BENCHMARK(BM_map_lookup_large<nearest_cell>)->ArgName("uneven")->Arg(0)->Arg(1)->Apply(bench::fastest_too);
BENCHMARK(BM_map_lookup_large<linear_interp>)->ArgName("uneven")->Arg(0)->Arg(1)->Apply(bench::fastest_too);
BENCHMARK(BM_engine_fuel<nearest_cell>)->Apply(bench::fastest_too);
BENCHMARK(BM_engine_fuel<linear_interp>)->Apply(bench::fastest_too);
BENCHMARK(BM_gear_hysteresis)->Apply(bench::fastest_too);
BENCHMARK(BM_gear_thesis)->Apply(bench::fastest_too);
BENCHMARK(BM_gear_least_power)->Apply(bench::fastest_too);
BENCHMARK(BM_cvt_solve)->Apply(bench::fastest_too);
BENCHMARK(BM_battery_thesis)->Apply(bench::fastest_too);
BENCHMARK(BM_battery_rint)->Apply(bench::fastest_too);
BENCHMARK(BM_planetary)->Apply(bench::fastest_too);
BENCHMARK(BM_motor_run)->Apply(bench::fastest_too);

int main(int argc, char** argv) { return bench::run_benchmarks(argc, argv); }
