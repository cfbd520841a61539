#pragma once
// A Google Benchmark reporter that prints one Markdown table row per
// benchmark: the median over the repetitions of CPU time and real time per
// iteration, the coefficient of variation of the CPU time, and items per
// second (steps per second for the cycle benchmarks; Google Benchmark rates
// use CPU time). CPU time is the figure to read on a shared machine: time
// the process spends preempted counts in real time only. It is what
// docs/performance.md quotes. Selected with --table on the command line of
// any bench program that calls run_benchmarks().
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace bench {

class table_reporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& context) override {
    const auto& cpu = context.cpu_info;
    std::printf("%d CPUs, %.0f MHz as Google Benchmark reads it; %s\n\n", cpu.num_cpus, cpu.cycles_per_second / 1e6,
                benchmark::BenchmarkReporter::Context::executable_name);
    std::printf("| benchmark | CPU time, median | CPU time, fastest | real time, median | CV | items/s |\n");
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    return true;
  }

  // Called with each repetition, then with the aggregates: a row is printed
  // for the median (or for the only run when there are no repetitions).
  void ReportRuns(const std::vector<Run>& runs) override {
    const Run* median = nullptr;
    const Run* fastest = nullptr;
    const Run* cv = nullptr;
    for (const Run& r : runs) {
      if (r.error_occurred) {
        std::printf("| %s | error: %s | | | |\n", r.benchmark_name().c_str(), r.error_message.c_str());
        return;
      }
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") median = &r;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "cv") cv = &r;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "min") fastest = &r;
      if (r.run_type == Run::RT_Iteration && r.repetitions <= 1) median = &r;
    }
    if (!median) return;
    const char* unit = benchmark::GetTimeUnitString(median->time_unit);
    const auto items = median->counters.find("items_per_second");
    const double best = (fastest ? fastest : median)->GetAdjustedCPUTime();
    std::printf("| %s | %s %s | %s %s | %s %s | %s | %s |\n", median->run_name.str().c_str(),
                fixed(median->GetAdjustedCPUTime(), "%.2f").c_str(), unit, fixed(best, "%.2f").c_str(), unit,
                fixed(median->GetAdjustedRealTime(), "%.2f").c_str(), unit,
                cv ? fixed(cv->cpu_accumulated_time * 100.0, "%.1f %%").c_str() : "",
                items == median->counters.end() ? "" : si(items->second.value).c_str());
    std::fflush(stdout);
  }

 private:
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
