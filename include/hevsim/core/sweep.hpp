#pragma once
/// @file
/// Sweeps: many independent runs (parameter sets × cycles) spread over the
/// machine's cores.
///
/// - `run_sweep(n, job, options)` runs `job(0) … job(n − 1)` on a pool of
///   threads and returns their results in index order.
/// - `sweep(variants, cycles, make_powertrain, options)` runs every variant
///   on every cycle: `make_powertrain(variant)` builds a powertrain, and
///   `simulate()` runs it with no recorder.
///
/// Determinism: each job writes only its own result slot and the pool hands
/// out indices, never data, so as long as a job's result depends on its
/// index alone (no shared mutable state, no clocks, no unseeded random
/// numbers) the results are the same, bit for bit, on any number of threads.
/// simulate() and the library's powertrains meet that: a powertrain is
/// const while it runs and each run owns its state.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <ranges>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/prepared_cycle.hpp>
#include <hevsim/core/results.hpp>
#include <hevsim/core/simulate.hpp>

namespace hevsim {

/// How a sweep runs.
struct sweep_options {
  /// Worker threads; 0 = std::thread::hardware_concurrency() (1 if the
  /// platform does not say). Never more threads than jobs; with 1 the jobs
  /// run on the calling thread and no thread is started.
  unsigned threads = 0;
  /// Called as progress(done, total) after each job that succeeds, with
  /// done = 1, 2, …, total in order, always on the calling thread (so it
  /// need not be thread-safe). A failed job is never counted, and once the
  /// calling thread has learnt of a failure it makes no more calls. If it
  /// throws, the sweep stops (running jobs finish, no new one starts) and
  /// the exception propagates unchanged. Empty: no reports.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// A sweep job threw. what() names the job's index and repeats the original
/// message; the original exception itself is nested (std::rethrow_if_nested,
/// or catch std::nested_exception), so a data_error stays a data_error.
class sweep_error : public std::runtime_error {
 public:
  sweep_error(std::size_t job, const std::string& what) : std::runtime_error(what), job_(job) {}
  /// Index of the failed job passed to run_sweep (for sweep(): variant × cycle count + cycle).
  [[nodiscard]] std::size_t job_index() const noexcept { return job_; }

 private:
  std::size_t job_;
};

/// The thread count a sweep of `jobs` jobs uses for `requested` threads
/// (0 = hardware concurrency): at least 1, at most max(jobs, 1).
[[nodiscard]] inline unsigned sweep_thread_count(unsigned requested, std::size_t jobs) noexcept {
  unsigned n = requested != 0 ? requested : std::thread::hardware_concurrency();
  if (n == 0) n = 1;
  if (jobs < n) n = static_cast<unsigned>(std::max<std::size_t>(jobs, 1));
  return n;
}

/// Runs `job(i)` for every i in [0, n_jobs) on `options.threads` threads and
/// returns the results with result[i] = job(i).
///
/// `job` is called concurrently from several threads through one shared
/// const reference: it must be safe to call that way (read shared inputs,
/// write nothing shared). Its result type must be move-constructible; it
/// need not be default-constructible.
///
/// @throws sweep_error if a job throws: the sweep stops starting jobs,
/// waits for the running ones, and reports the failed job with the lowest
/// index (the same one on any thread count, since every lower index was
/// started before it), its exception nested. An exception from
/// `options.progress` propagates as is, after the workers have stopped.
/// @throws std::system_error if a thread cannot be started (after the
/// threads already started have stopped).
template <class Job>
  requires std::invocable<const Job&, std::size_t>
[[nodiscard]] auto run_sweep(std::size_t n_jobs, const Job& job, const sweep_options& options = {})
    -> std::vector<std::invoke_result_t<const Job&, std::size_t>> {
  using result_type = std::invoke_result_t<const Job&, std::size_t>;
  static_assert(!std::is_void_v<result_type>, "run_sweep: a job must return its result (not void)");
  static_assert(std::is_move_constructible_v<result_type>, "run_sweep: a job's result must be move-constructible");

  std::vector<std::optional<result_type>> slots(n_jobs);
  auto collect = [&] {
    std::vector<result_type> out;
    out.reserve(n_jobs);
    for (auto& s : slots) out.push_back(std::move(*s));
    return out;
  };
  auto wrap = [](std::size_t i, std::exception_ptr e) {
    std::string msg = "unknown exception";
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      msg = x.what();
    } catch (...) {
    }
    // Nest the original: rethrow it, then throw the sweep_error from inside its handler.
    try {
      std::rethrow_exception(e);
    } catch (...) {
      std::throw_with_nested(sweep_error(i, detail::concat("sweep: job ", i, " failed: ", msg)));
    }
  };

  const unsigned n_threads = sweep_thread_count(options.threads, n_jobs);
  if (n_threads == 1) {
    for (std::size_t i = 0; i < n_jobs; ++i) {
      try {
        slots[i].emplace(job(i));
      } catch (...) {
        wrap(i, std::current_exception());
      }
      if (options.progress) options.progress(i + 1, n_jobs);
    }
    return collect();
  }

  // Shared by the workers: the next index to hand out, the stop flag, and
  // (under the mutex) the count of finished jobs and the first failure.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;
  std::condition_variable cv;
  std::size_t done = 0;
  unsigned running = n_threads;
  std::size_t failed_index = n_jobs;
  std::exception_ptr failure;

  auto worker = [&] {
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) break;
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n_jobs) break;
      std::exception_ptr e;
      try {
        slots[i].emplace(job(i));
      } catch (...) {
        e = std::current_exception();
      }
      const std::lock_guard lock(m);
      if (e) {
        stop.store(true, std::memory_order_relaxed);
        if (i < failed_index) {
          failed_index = i;
          failure = e;
        }
      } else {
        ++done;
      }
      if (options.progress) cv.notify_one();
    }
    const std::lock_guard lock(m);
    --running;
    cv.notify_one();
  };

  std::exception_ptr progress_failure;
  {
    std::vector<std::jthread> pool;
    pool.reserve(n_threads);
    try {
      for (unsigned t = 0; t < n_threads; ++t) pool.emplace_back(worker);
    } catch (...) {
      stop.store(true);
      throw;  // the started threads see the stop flag and are joined by ~jthread
    }
    // The calling thread reports progress, one call per finished job;
    // without a callback it just waits for the workers to join.
    if (options.progress) {
      std::size_t reported = 0;
      std::unique_lock lock(m);
      for (;;) {
        cv.wait(lock, [&] { return done > reported || running == 0; });
        const std::size_t now = done;
        const bool finished = running == 0;
        const bool quiet = failure || progress_failure;
        lock.unlock();
        if (!quiet) {
          try {
            while (reported < now) options.progress(++reported, n_jobs);
          } catch (...) {
            progress_failure = std::current_exception();
            stop.store(true);
          }
        }
        reported = now;
        lock.lock();
        if (finished) break;
      }
    }
  }  // workers joined here
  if (progress_failure) std::rethrow_exception(progress_failure);
  if (failure) wrap(failed_index, failure);
  return collect();
}

/// Results of sweep(): every variant on every cycle, variant-major.
struct sweep_results {
  std::size_t variant_count = 0;
  std::size_t cycle_count = 0;
  std::vector<run_result> runs;  ///< runs[v · cycle_count + c]

  /// The run of variant `v` on cycle `c` (v < variant_count, c < cycle_count).
  [[nodiscard]] const run_result& at(std::size_t v, std::size_t c) const { return runs.at(v * cycle_count + c); }
};

namespace detail {
template <class C>
inline constexpr bool is_prepared_cycle = false;
template <class A>
inline constexpr bool is_prepared_cycle<prepared_cycle<A>> = true;
}  // namespace detail

/// Runs `make_powertrain(variants[v])` on `cycles[c]` for every v and c,
/// one job per (v, c), and returns the runs variant-major (see
/// sweep_results). `make_powertrain` is called once per job, on a worker
/// thread, through a const reference: it must return a Powertrain (or a
/// const reference to one built before the sweep, so that no job copies
/// maps) and be safe to call concurrently (load maps and other shared data
/// once, before the sweep, and capture them by const reference).
/// `cycles` are drive cycles or cycles prepared for the variants' one body
/// (prepared_cycle: a sweep over the powertrain then computes the road load
/// once, not once per job).
/// @throws data_error naming the cycle if a cycle is invalid (checked before
/// any job starts); sweep_error as run_sweep does, naming the job (a
/// variant whose body is not the prepared one fails its job).
template <class Variants, class MakePowertrain, class Cycle>
  requires std::ranges::random_access_range<const Variants> && std::ranges::sized_range<const Variants> &&
           std::invocable<const MakePowertrain&, std::ranges::range_reference_t<const Variants>> &&
           (std::same_as<Cycle, drive_cycle> || detail::is_prepared_cycle<Cycle>)
[[nodiscard]] sweep_results sweep(const Variants& variants, const std::vector<Cycle>& cycles,
                                  const MakePowertrain& make_powertrain, const sweep_options& options = {}) {
  using powertrain_type =
      std::remove_cvref_t<std::invoke_result_t<const MakePowertrain&, std::ranges::range_reference_t<const Variants>>>;
  static_assert(Powertrain<powertrain_type>, "sweep: make_powertrain(variant) must return a Powertrain");
  if constexpr (std::same_as<Cycle, drive_cycle>)
    for (const auto& c : cycles) c.validate();  // a prepared cycle was validated when prepared
  sweep_results out;
  out.variant_count = static_cast<std::size_t>(std::ranges::size(variants));
  out.cycle_count = cycles.size();
  const auto first = std::ranges::begin(variants);
  out.runs = run_sweep(
      out.variant_count * out.cycle_count,
      [&](std::size_t i) {
        const auto v = static_cast<std::ranges::range_difference_t<const Variants>>(i / out.cycle_count);
        return simulate(make_powertrain(first[v]), cycles[i % out.cycle_count]);
      },
      options);
  return out;
}

}  // namespace hevsim
