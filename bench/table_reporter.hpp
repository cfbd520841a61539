#pragma once
// A Google Benchmark reporter that prints one Markdown table row per
// benchmark: the median over the repetitions of CPU time and real time per
// iteration, the coefficient of variation of the CPU time, and items per
// second (steps per second for the cycle benchmarks; Google Benchmark rates
// use CPU time), sorted by name, and where the program has a speed-of-light
// baseline, each row's time as a ratio to it. CPU time is the figure to read
// on a shared machine: time the process spends preempted counts in real time
// only. It is what docs/performance.md quotes. Selected with --table on the command line of
// any bench program that calls run_benchmarks().
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace bench {

class table_reporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& context) override {
    const auto& cpu = context.cpu_info;
    std::printf("%d CPUs, %.0f MHz as Google Benchmark reads it; %s\n\n", cpu.num_cpus, cpu.cycles_per_second / 1e6,
                benchmark::BenchmarkReporter::Context::executable_name);
    return true;
  }

  // Called with each repetition, then with the aggregates: a row is kept
  // for the median (or for the only run when there are no repetitions).
  void ReportRuns(const std::vector<Run>& runs) override {
    const Run* median = nullptr;
    const Run* fastest = nullptr;
    const Run* cv = nullptr;
    for (const Run& r : runs) {
      if (r.error_occurred) {
        rows_.push_back({r.benchmark_name(), "", 0, 0, 0, 0, 0, "error: " + r.error_message});
        return;
      }
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") median = &r;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "cv") cv = &r;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "min") fastest = &r;
      if (r.run_type == Run::RT_Iteration && r.repetitions <= 1) median = &r;
    }
    if (!median) return;
    const auto items = median->counters.find("items_per_second");
    rows_.push_back({median->run_name.str(), benchmark::GetTimeUnitString(median->time_unit),
                     median->GetAdjustedCPUTime(), (fastest ? fastest : median)->GetAdjustedCPUTime(),
                     median->GetAdjustedRealTime(), cv ? cv->cpu_accumulated_time : -1.0,
                     items == median->counters.end() ? -1.0 : items->second.value, ""});
  }

  // The table, sorted by name (random interleaving runs the benchmarks in
  // random order). A row whose name has a path segment equal to a cycle
  // with a speed-of-light row ("baseline/speed_of_light/<cycle>") gets the
  // ratio of its CPU time to that row's: median to median and fastest to
  // fastest. Ratios taken in one run are what the targets are judged by,
  // as the neighbours' load slows both sides alike.
  void Finalize() override {
    std::sort(rows_.begin(), rows_.end(), [](const row& a, const row& b) { return a.name < b.name; });
    std::map<std::string, const row*> light;
    const std::string prefix = "baseline/speed_of_light/";
    for (const row& r : rows_)
      if (r.name.rfind(prefix, 0) == 0 && r.error.empty()) light[r.name.substr(prefix.size())] = &r;
    std::printf("| benchmark | CPU time, median | CPU time, fastest | real time, median | CV | items/s |%s\n",
                light.empty() ? "" : " ratio to speed of light, median | fastest |");
    std::printf("|---|---:|---:|---:|---:|---:|%s\n", light.empty() ? "" : "---:|---:|");
    for (const row& r : rows_) {
      if (!r.error.empty()) {
        std::printf("| %s | %s | | | | |\n", r.name.c_str(), r.error.c_str());
        continue;
      }
      std::string ratios;
      if (!light.empty()) {
        const row* base = nullptr;
        for (std::size_t from = 0; from <= r.name.size() && !base;) {
          const std::size_t to = std::min(r.name.find('/', from), r.name.size());
          const auto it = light.find(r.name.substr(from, to - from));
          if (it != light.end() && it->second->unit == r.unit) base = it->second;
          from = to + 1;
        }
        char buf[64] = " | |";
        if (base) std::snprintf(buf, sizeof buf, " %.2f | %.2f |", r.median / base->median, r.fastest / base->fastest);
        ratios = buf;
      }
      std::printf("| %s | %s %s | %s %s | %s %s | %s | %s |%s\n", r.name.c_str(), fixed(r.median, "%.2f").c_str(),
                  r.unit.c_str(), fixed(r.fastest, "%.2f").c_str(), r.unit.c_str(), fixed(r.real, "%.2f").c_str(),
                  r.unit.c_str(), r.cv < 0.0 ? "" : fixed(r.cv * 100.0, "%.1f %%").c_str(),
                  r.items < 0.0 ? "" : si(r.items).c_str(), ratios.c_str());
    }
    std::fflush(stdout);
  }

 private:
  struct row {
    std::string name, unit;
    double median, fastest, real, cv, items;
    std::string error;
  };
  std::vector<row> rows_;

  static std::string fixed(double v, const char* format) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
  }
  static std::string si(double v) {
    if (v >= 1e9) return fixed(v / 1e9, "%.2f G");
    if (v >= 1e6) return fixed(v / 1e6, "%.2f M");
    if (v >= 1e3) return fixed(v / 1e3, "%.2f k");
    return fixed(v, "%.0f");
  }
};

/// Adds the "min" statistic over the repetitions, the table's fastest
/// column: on a shared machine the noise only ever adds time.
inline void fastest_too(benchmark::internal::Benchmark* b) {
  b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

/// Initializes Google Benchmark, runs what was registered, with the table
/// reporter if "--table" is among the arguments.
inline int run_benchmarks(int argc, char** argv) {
  bool table = false;
  std::vector<char*> args;
  for (int a = 0; a < argc; ++a) {
    if (std::strcmp(argv[a], "--table") == 0) table = true;
    else args.push_back(argv[a]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  if (table) {
    table_reporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace bench
