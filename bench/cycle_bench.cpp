// Per-cycle cost of whole vehicles: the thesis vehicles as the examples
// compose them, on UDDS and HWFET, with the totals-only recorder (the
// run's result) and with the full per-step trace. Reports µs per cycle
// (real time per iteration) and steps per second (items processed).
#include <benchmark/benchmark.h>

#include "vehicles/thesis_conventional.hpp"

namespace {

using namespace hevsim;

const drive_cycle& cycle_named(const std::string& name) {
  static const drive_cycle udds = report::cycle("udds"), hwfet = report::cycle("hwfet");
  return name == "udds" ? udds : hwfet;
}

using default_passat = vehicles::default_conventional<manual_gearbox_5>;
using thesis_passat = vehicles::thesis_conventional<manual_gearbox_5>;

const engine_map_data& passat_map() {
  static const engine_map_data d = io::load_engine_map(report::data("maps/advisor_fc_ci67_vw_1p9_tdi.json"));
  return d;
}

template <class PT, class Recorder>
void run_cycle(benchmark::State& state, const PT& pt, const drive_cycle& c) {
  for (auto _ : state) {
    Recorder rec;
    run_result r = simulate(pt, c, rec);
    benchmark::DoNotOptimize(r.fuel_J);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.size()));
}

void BM_Conventional_Default(benchmark::State& state, const std::string& cycle, bool trace) {
  const auto spec = vehicles::thesis_conventional_vehicles()[0];
  default_passat::params p{spec.id, spec.body, 500.0, {}, {}, {}};
  const default_passat pt(p, map_engine<linear_interp>(passat_map(), {800.0 * units::rpm}), thesis_manual_gearbox());
  if (trace) run_cycle<default_passat, trace_recorder>(state, pt, cycle_named(cycle));
  else run_cycle<default_passat, no_recorder>(state, pt, cycle_named(cycle));
}

void BM_Conventional_Thesis(benchmark::State& state, const std::string& cycle, bool trace) {
  const auto spec = vehicles::thesis_conventional_vehicles()[0];
  thesis_passat::params p{spec.id, spec.body, 500.0, vehicles::thesis_shift_for(vehicles::box::manual5, 179.8), {}, {}};
  const thesis_passat pt(p, map_engine<nearest_cell>(passat_map(), {800.0 * units::rpm}), thesis_manual_gearbox());
  if (trace) run_cycle<thesis_passat, trace_recorder>(state, pt, cycle_named(cycle));
  else run_cycle<thesis_passat, no_recorder>(state, pt, cycle_named(cycle));
}

}  // namespace

BENCHMARK_CAPTURE(BM_Conventional_Default, udds_totals, std::string("udds"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Conventional_Default, udds_trace, std::string("udds"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Conventional_Default, hwfet_totals, std::string("hwfet"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Conventional_Thesis, udds_totals, std::string("udds"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Conventional_Thesis, hwfet_totals, std::string("hwfet"), false)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
