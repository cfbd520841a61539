// Dynamic programming of a hybrid's energy management (issue 16): the
// optimal UDDS of each composed hybrid whose drive holds an engine (the
// measured 1997 Prius, the FutureCar 1998's default parallel, the P2
// example), at 201 SoC points × 50 candidate commands (off and 49 engine
// powers), one solve and its replay (`passes = 1`), on 1 and 2 threads.
// Reports wall time per optimal run, the stage evaluations per second and
// the replayed fuel.
//
//   dp_bench [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <hevsim/parts/optimal_control.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "table_reporter.hpp"
#include "vehicles.hpp"

namespace {

using namespace hevsim;

constexpr std::size_t soc_points = 201;
constexpr std::size_t power_levels = 49;

/// The candidate set for the drive: the line's speed where the drive takes
/// one from the command (a power split), else the shaft's.
template <class PT>
auto candidates_for(const PT& pt) {
  const best_efficiency_line line(pt.drive().engine);
  if constexpr (requires { pt.drive().planetary; })
    return dp::power_levels<dp::line_speed>{line.max_power_W(), power_levels, {line}};
  else
    return dp::power_levels<>{line.max_power_W(), power_levels, {}};
}

template <class PT>
void register_dp(const std::string& name, PT pt, std::shared_ptr<const drive_cycle> udds) {
  auto held = std::make_shared<const PT>(std::move(pt));
  for (std::size_t threads : {1, 2}) {
    benchmark::RegisterBenchmark(
        ("dp/" + name + "/udds/soc" + std::to_string(soc_points) + "_u" + std::to_string(power_levels + 1) +
         "/threads:" + std::to_string(threads))
            .c_str(),
        [held, udds, threads](benchmark::State& s) {
          const prepared_cycle<typename PT::acceleration> pc(*udds, held->body());
          const double soc = held->parameters().initial_soc;
          dp::optimal_options o;
          o.grid = {soc - 0.15, soc + 0.15, soc_points};
          o.passes = 1;
          o.solver.threads = threads;
          const auto cand = candidates_for(*held);
          double fuel_J = 0.0;
          for (auto _ : s) {
            const auto r = dp::optimal_run(*held, cand, pc, o);
            // On the result: passed the double itself (Benchmark 1.7.1, GCC 12 -O3),
            // the counter below read garbage.
            benchmark::DoNotOptimize(r);
            fuel_J = r.run.fuel_J;
          }
          // Stage evaluations of the backward pass: every grid point × candidate × step.
          const double evaluations = static_cast<double>(soc_points * cand.count() * udds->size());
          s.counters["stages_per_s"] = benchmark::Counter(evaluations, benchmark::Counter::kIsIterationInvariantRate);
          s.counters["fuel_MJ"] = fuel_J / 1e6;
        })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Apply(bench::fastest_too);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const auto udds = std::make_shared<const drive_cycle>(report::cycle("udds"));
  auto one = [&](const std::string& name, auto pt) {
    using PT = decltype(pt);
    if constexpr (requires(const PT& p) {
                    p.with_control(dp::planned_control<dp::power_levels<>>{});
                    p.drive().engine;
                  })
      register_dp(name, std::move(pt), udds);
  };
  bench::for_each_power_split(one);
  bench::for_each_parallel(one);
  bench::for_each_composed(one);
  return bench::run_benchmarks(argc, argv);
}
