// Throughput of hevsim::sweep: a 4 × 4 grid of mass × Cd of the
// default-variant Passat on the FTP (with its hot soak) and the HWFET, 32
// vehicle-cycles per iteration, on 1 and 2 threads. Wall-clock time
// (UseRealTime: CPU time of the calling thread would not see the workers);
// items per second = vehicle-cycles per second.
//
// - PassatGrid: each job builds its vehicle (a copy of the engine map and
//   gearbox per job), as a sweep written the simplest way does;
// - PassatGrid_Prebuilt: the 16 vehicles built once, outside the timed
//   loop (a sweep that changes only scalars need not copy maps per job);
// - PassatFinalDrive_Prepared: one body, 16 final-drive ratios, the cycles
//   prepared once for that body (prepared_cycle: the road load of every
//   sample shared by all 16 variants).
#include <benchmark/benchmark.h>

#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/sweep.hpp>

#include <utility>
#include <vector>

#include "vehicles/thesis_conventional.hpp"

namespace {

using namespace hevsim;

struct grid {
  std::vector<vehicle_body> bodies;
  std::vector<drive_cycle> cycles{report::ftp_with_soak(), report::cycle("hwfet")};
  engine_map_data map =
      scale_displacement(io::load_engine_map(report::data("maps/advisor_fc_ci67_vw_1p9_tdi.json")), 1.9);
  grid() {
    const vehicle_body base = vehicles::thesis_conventional_vehicles()[0].body;
    for (double mass : {1200.0, 1400.0, 1600.0, 1800.0})
      for (double cd : {0.26, 0.30, 0.34, 0.38}) {
        vehicle_body b = base;
        b.mass_kg = mass;
        b.drag_coefficient = cd;
        bodies.push_back(b);
      }
  }
};

const grid& the_grid() {
  static const grid g;
  return g;
}

void BM_Sweep_PassatGrid(benchmark::State& state) {
  const grid& g = the_grid();
  const map_engine<linear_interp> engine(g.map, {800.0 * units::rpm});
  conventional_vehicle_params<hysteresis_shift> base{"vw_passat_1996", {}, 500.0, {}, {}};
  base.shift.overspeed_rpm = units::to_rpm(g.map.speed_rad_s[g.map.speed_rad_s.size() - 1]);
  sweep_options opt;
  opt.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const sweep_results r = sweep(
        g.bodies, g.cycles,
        [&](const vehicle_body& b) {
          auto p = base;
          p.body = b;
          return make_conventional_vehicle(p, engine, thesis_manual_gearbox());
        },
        opt);
    benchmark::DoNotOptimize(r.runs.back().fuel_J);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * g.bodies.size() * g.cycles.size()));
  state.SetLabel("items = vehicle-cycles");
}

using passat_type = decltype(make_conventional_vehicle(std::declval<conventional_vehicle_params<hysteresis_shift>>(),
                                                        std::declval<map_engine<linear_interp>>(),
                                                        thesis_manual_gearbox()));

void BM_Sweep_PassatGrid_Prebuilt(benchmark::State& state) {
  const grid& g = the_grid();
  const map_engine<linear_interp> engine(g.map, {800.0 * units::rpm});
  conventional_vehicle_params<hysteresis_shift> base{"vw_passat_1996", {}, 500.0, {}, {}};
  base.shift.overspeed_rpm = units::to_rpm(g.map.speed_rad_s[g.map.speed_rad_s.size() - 1]);
  std::vector<passat_type> built;
  for (const vehicle_body& b : g.bodies) {
    auto p = base;
    p.body = b;
    built.push_back(make_conventional_vehicle(p, engine, thesis_manual_gearbox()));
  }
  sweep_options opt;
  opt.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const sweep_results r = sweep(
        built, g.cycles, [](const passat_type& v) -> const passat_type& { return v; }, opt);
    benchmark::DoNotOptimize(r.runs.back().fuel_J);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * g.bodies.size() * g.cycles.size()));
  state.SetLabel("items = vehicle-cycles");
}

void BM_Sweep_PassatFinalDrive_Prepared(benchmark::State& state) {
  const grid& g = the_grid();
  const map_engine<linear_interp> engine(g.map, {800.0 * units::rpm});
  conventional_vehicle_params<hysteresis_shift> base{"vw_passat_1996", vehicles::thesis_conventional_vehicles()[0].body,
                                                     500.0, {}, {}};
  base.shift.overspeed_rpm = units::to_rpm(g.map.speed_rad_s[g.map.speed_rad_s.size() - 1]);
  std::vector<passat_type> built;
  for (int i = 0; i < 16; ++i) {
    manual_gearbox_5 gb = thesis_manual_gearbox();
    gb.final_drive_ratio *= 0.85 + 0.02 * i;
    built.push_back(make_conventional_vehicle(base, engine, gb));
  }
  std::vector<prepared_cycle<>> prepared;
  for (const drive_cycle& c : g.cycles) prepared.emplace_back(c, base.body);
  sweep_options opt;
  opt.threads = static_cast<unsigned>(state.range(0));
  const std::size_t n = built.size() * prepared.size();
  for (auto _ : state) {
    const sweep_results r = sweep(
        built, prepared, [](const passat_type& v) -> const passat_type& { return v; }, opt);
    benchmark::DoNotOptimize(r.runs.back().fuel_J);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.SetLabel("items = vehicle-cycles");
}

}  // namespace

// The argument is the sweep's thread count.
BENCHMARK(BM_Sweep_PassatGrid)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sweep_PassatGrid_Prebuilt)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sweep_PassatFinalDrive_Prepared)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
