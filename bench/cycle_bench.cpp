// Per-cycle cost of whole vehicles: every example vehicle and variant as the
// examples compose it, on UDDS and HWFET, with the totals-only recorder (the
// run's result) and with the full per-step trace. Reports real time per
// cycle and steps per second (items processed).
//
// Baselines for the default Passat on the same cycles: the composed vehicle
// (also on the cycle prepared once for its body), the same physics as one
// hand-written loop, the same composition with
// engine, gearbox and shift schedule behind virtual interfaces, and the
// speed-of-light loop (the least a conventional step does; with --table
// every row's time is also given as a ratio to it on the same cycle).
// Before any timing, the program checks that the first three give the same
// numbers and aborts if not.
//
//   cycle_bench [--table] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "baselines.hpp"
#include "table_reporter.hpp"
#include "thesis_vehicles.hpp"

namespace {

using namespace hevsim;

template <class Recorder, class PT>
void run_cycle(benchmark::State& state, const PT& pt, const drive_cycle& c) {
  for (auto _ : state) {
    Recorder rec;
    run_result r = simulate(pt, c, rec);
    benchmark::DoNotOptimize(r.fuel_J);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.size()));
}

template <class PT>
void register_vehicle(const std::string& name, PT pt, const std::vector<std::shared_ptr<drive_cycle>>& cycles) {
  auto held = std::make_shared<const PT>(std::move(pt));
  for (const auto& c : cycles) {
    benchmark::RegisterBenchmark(("cycle/" + name + "/" + c->name + "/totals").c_str(),
                                 [held, c](benchmark::State& s) { run_cycle<no_recorder>(s, *held, *c); })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
    benchmark::RegisterBenchmark(("cycle/" + name + "/" + c->name + "/trace").c_str(),
                                 [held, c](benchmark::State& s) { run_cycle<trace_recorder>(s, *held, *c); })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
  }
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "cycle_bench: baseline check failed: %s\n", what.c_str());
  std::abort();
}

// Bit-for-bit: the baselines repeat the composed vehicle's arithmetic.
void expect_same(const char* what, double composed, double baseline) {
  if (composed != baseline)
    fail(std::string(what) + ": composed " + std::to_string(composed) + ", baseline " + std::to_string(baseline));
}

void check_hand_written(const run_result& r, const bench::hand_written_totals& h) {
  const auto& l = r.ledger;
  expect_same("fuel_J", r.fuel_J, h.fuel_J);
  expect_same("unserved_J", l.sources.unserved, h.unserved_J);
  expect_same("aero_J", l.sinks.aero, h.aero_J);
  expect_same("rolling_J", l.sinks.rolling, h.rolling_J);
  expect_same("brakes_J", l.sinks.brakes, h.brakes_J);
  expect_same("engine_loss_J", l.sinks.fuel_converter_loss, h.engine_loss_J);
  expect_same("clutch_J", l.sinks.clutch, h.clutch_J);
  expect_same("gearbox_J", l.sinks.gearbox, h.gearbox_J);
  expect_same("final_drive_J", l.sinks.final_drive, h.final_drive_J);
  expect_same("accessories_J", l.sinks.accessories, h.accessories_J);
  expect_same("kinetic_J", l.stored.kinetic, h.kinetic_J);
  expect_same("potential_J", l.stored.potential, h.potential_J);
  expect_same("distance_m", r.distance_m, h.distance_m);
  expect_same("fuel_converter_J", r.fuel_converter_J, h.fuel_converter_J);
  auto steps = [&](const char* name) {
    const named_counter* c = r.parts.counter(name);
    if (!c) fail(std::string("no part counter '") + name + "'");
    return static_cast<double>(c->counter.steps);
  };
  expect_same("shifts", steps("gearbox.shifts"), static_cast<double>(h.shifts));
  expect_same("shift reversals", steps("gearbox.shift_reversals"), static_cast<double>(h.shift_reversals));
  expect_same("torque limit", steps("engine.torque_limit"), static_cast<double>(h.torque_limited));
  expect_same("map extrapolated", steps("engine.map_extrapolated"), static_cast<double>(h.map_extrapolated));
  expect_same("map clamped", steps("engine.map_edge"), static_cast<double>(h.map_clamped));
  expect_same("engine on", steps("engine.on"), static_cast<double>(h.engine_on));
}

void check_virtual(const run_result& r, const run_result& v) {
  expect_same("fuel_J", r.fuel_J, v.fuel_J);
  expect_same("distance_m", r.distance_m, v.distance_m);
  expect_same("fuel_converter_J", r.fuel_converter_J, v.fuel_converter_J);
  expect_same("total sinks", r.ledger.total_sinks(), v.ledger.total_sinks());
  const named_counter *rs = r.parts.counter("gearbox.shifts"), *vs = v.parts.counter("gearbox.shifts");
  if (!rs || !vs) fail("no part counter 'gearbox.shifts'");
  expect_same("shifts", static_cast<double>(rs->counter.steps), static_cast<double>(vs->counter.steps));
}

void register_baselines(const std::vector<std::shared_ptr<drive_cycle>>& cycles) {
  auto composed = std::make_shared<const vehicles::default_conventional<manual_gearbox_5>>(bench::default_passat());
  auto hand = std::make_shared<const bench::hand_written_passat>(*composed);
  auto virt = std::make_shared<const bench::virtual_passat_type>(bench::make_virtual_passat(*composed));
  auto light = std::make_shared<const bench::speed_of_light>(*composed);
  for (const auto& c : cycles) {
    const run_result r = simulate(*composed, *c);
    check_hand_written(r, hand->run(*c));
    check_virtual(r, simulate(*virt, *c));
    const std::string suffix = "/" + c->name;
    benchmark::RegisterBenchmark(("baseline/composed" + suffix).c_str(),
                                 [composed, c](benchmark::State& s) { run_cycle<no_recorder>(s, *composed, *c); })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
    benchmark::RegisterBenchmark(("baseline/hand_written" + suffix).c_str(),
                                 [hand, c](benchmark::State& s) {
                                   for (auto _ : s) {
                                     const bench::hand_written_totals t = hand->run(*c);
                                     benchmark::DoNotOptimize(t.fuel_J);
                                   }
                                   s.SetItemsProcessed(static_cast<std::int64_t>(s.iterations() * c->size()));
                                 })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
    // The composed vehicle on the cycle prepared once for its body (prepared_cycle).
    auto prepared = std::make_shared<const prepared_cycle<>>(*c, composed->body());
    if (simulate(*composed, *prepared).fuel_J != r.fuel_J) fail("prepared cycle: fuel differs from the plain run");
    benchmark::RegisterBenchmark(("baseline/composed_prepared" + suffix).c_str(),
                                 [composed, prepared](benchmark::State& s) {
                                   for (auto _ : s) {
                                     const run_result run = simulate(*composed, *prepared);
                                     benchmark::DoNotOptimize(run.fuel_J);
                                   }
                                   s.SetItemsProcessed(static_cast<std::int64_t>(s.iterations() * prepared->cycle().size()));
                                 })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
    // Same order of magnitude as the car it is drawn from, or the loop is not doing the work.
    const double light_J = light->run(*c);
    if (!(light_J > 0.3 * r.fuel_J && light_J < 3.0 * r.fuel_J))
      fail("speed of light fuel " + std::to_string(light_J) + " J against the composed " + std::to_string(r.fuel_J));
    benchmark::RegisterBenchmark(("baseline/speed_of_light" + suffix).c_str(),
                                 [light, c](benchmark::State& s) {
                                   for (auto _ : s) {
                                     const double fuel_J = light->run(*c);
                                     benchmark::DoNotOptimize(fuel_J);
                                   }
                                   s.SetItemsProcessed(static_cast<std::int64_t>(s.iterations() * c->size()));
                                 })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
    benchmark::RegisterBenchmark(("baseline/virtual" + suffix).c_str(),
                                 [virt, c](benchmark::State& s) { run_cycle<no_recorder>(s, *virt, *c); })
        ->Unit(benchmark::kMicrosecond)
        ->Apply(bench::fastest_too);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::shared_ptr<drive_cycle>> cycles{std::make_shared<drive_cycle>(report::cycle("udds")),
                                                         std::make_shared<drive_cycle>(report::cycle("hwfet"))};
  register_baselines(cycles);
  bench::for_each_vehicle([&](const std::string& name, auto pt) { register_vehicle(name, std::move(pt), cycles); });
  return bench::run_benchmarks(argc, argv);
}
