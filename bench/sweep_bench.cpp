// Throughput of hevsim::sweep: a 4 × 4 grid of mass × Cd of the
// default-variant Passat on the FTP (with its hot soak) and the HWFET, 32
// vehicle-cycles per iteration, on 1 and 2 threads. Wall-clock time
// (UseRealTime: CPU time of the calling thread would not see the workers);
// items per second = vehicle-cycles per second. Each job builds its vehicle,
// as a real sweep does.
#include <benchmark/benchmark.h>

#include <hevsim/core/sweep.hpp>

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

}  // namespace

// The argument is the sweep's thread count.
BENCHMARK(BM_Sweep_PassatGrid)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
