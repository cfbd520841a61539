// Unit tests for core/sweep.hpp: results in input order, bit-identical on
// 1, 2 and 4 threads (and equal to plain serial simulate() calls), failing
// jobs reported by index with the original exception nested, and the
// progress callback's calls counted.
#include <doctest/doctest.h>

#include <hevsim/core/sweep.hpp>

#include "support/test_support.hpp"
#include "support/vehicles.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace hevsim;

namespace {

/// A small grid of Passat bodies (mass × Cd) on two short real cycles.
struct passat_grid {
  std::vector<vehicle_body> bodies;
  std::vector<drive_cycle> cycles{io::load_cycle(hevsim_test::data_path("cycles/hwfet.csv")),
                                  io::load_cycle(hevsim_test::data_path("cycles/us06.csv"))};
  passat_grid() {
    for (double m : {1200.0, 1474.0, 1700.0})
      for (double cd : {0.28, 0.34}) bodies.push_back(hevsim_test::body(m, cd, 1.9, 0.0065));
  }
};

hevsim_test::conv_manual_default passat_with(const vehicle_body& b) {
  hevsim_test::vehicle_knobs k = hevsim_test::passat_knobs();
  k.body = b;
  return hevsim_test::make_conv_manual<hevsim_test::conv_manual_default>(k);
}

sweep_options threads(unsigned n) {
  sweep_options o;
  o.threads = n;
  return o;
}

/// A value that cannot be default-constructed: results need not be.
struct tagged {
  explicit tagged(std::size_t v) : value(v) {}
  std::size_t value;
};

}  // namespace

TEST_CASE("run_sweep: results come back in input order even when later jobs finish first") {
  for (unsigned n : {1u, 2u, 4u}) {
    CAPTURE(n);
    const std::size_t jobs = 12;
    const auto r = run_sweep(
        jobs,
        [&](std::size_t i) {
          // Early jobs take longest, so with several threads they finish last.
          std::this_thread::sleep_for(std::chrono::milliseconds(2 * (jobs - i)));
          return tagged(i * i);
        },
        threads(n));
    REQUIRE(r.size() == jobs);
    for (std::size_t i = 0; i < jobs; ++i) CHECK(r[i].value == i * i);
  }
}

TEST_CASE("run_sweep: no jobs give no results and no progress calls") {
  int calls = 0;
  sweep_options o = threads(4);
  o.progress = [&](std::size_t, std::size_t) { ++calls; };
  CHECK(run_sweep(0, [](std::size_t i) { return i; }, o).empty());
  CHECK(calls == 0);
}

TEST_CASE("run_sweep: thread count 0 means the hardware concurrency and never exceeds the job count") {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  CHECK(sweep_thread_count(0, 1000) == hw);
  CHECK(sweep_thread_count(8, 3) == 3);
  CHECK(sweep_thread_count(2, 100) == 2);
  CHECK(sweep_thread_count(4, 0) == 1);
}

TEST_CASE("run_sweep: two threads run two jobs at the same time") {
  // Jobs 0 and 1 each wait for the other to start: only possible on two threads.
  std::atomic<int> started{0};
  const auto r = run_sweep(
      2,
      [&](std::size_t) {
        ++started;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (started.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
        return started.load() >= 2;
      },
      threads(2));
  CHECK(r[0]);
  CHECK(r[1]);
}

TEST_CASE("sweep: a grid of vehicles is bit-identical on 1 and 2 and 4 threads and equals serial runs") {
  const passat_grid g;
  const auto one = sweep(g.bodies, g.cycles, passat_with, threads(1));
  const auto two = sweep(g.bodies, g.cycles, passat_with, threads(2));
  const auto four = sweep(g.bodies, g.cycles, passat_with, threads(4));
  REQUIRE(one.runs.size() == g.bodies.size() * g.cycles.size());
  REQUIRE(two.runs.size() == one.runs.size());
  REQUIRE(four.runs.size() == one.runs.size());
  CHECK(one.variant_count == g.bodies.size());
  CHECK(one.cycle_count == g.cycles.size());
  for (std::size_t v = 0; v < g.bodies.size(); ++v)
    for (std::size_t c = 0; c < g.cycles.size(); ++c) {
      CAPTURE(v);
      CAPTURE(c);
      // Variant-major order: run (v, c) is variant v's vehicle on cycle c, as a plain call gives it.
      const run_result serial = simulate(passat_with(g.bodies[v]), g.cycles[c]);
      CHECK(hevsim_test::bit_identical(one.at(v, c), serial));
      CHECK(hevsim_test::bit_identical(two.at(v, c), serial));
      CHECK(hevsim_test::bit_identical(four.at(v, c), serial));
      CHECK(one.at(v, c).cycle == g.cycles[c].name);
    }
  // The grid really varies: the heaviest, draggiest body burns more than the lightest, sleekest.
  CHECK(one.at(5, 0).fuel_J > one.at(0, 0).fuel_J);
}

TEST_CASE("sweep: over cycles prepared for one body it equals the sweep over the plain cycles bit for bit") {
  // A powertrain sweep: one body, three accessory loads; the road load of
  // each cycle is computed once for that body instead of once per job.
  const passat_grid g;
  const std::vector<double> accessories_W{300.0, 500.0, 900.0};
  const auto with_accessories = [](double acc_W) {
    hevsim_test::vehicle_knobs k = hevsim_test::passat_knobs();
    k.accessory_W = acc_W;
    return hevsim_test::make_conv_manual<hevsim_test::conv_manual_default>(k);
  };
  const vehicle_body body = with_accessories(0.0).body();
  std::vector<prepared_cycle<>> prepared;
  for (const drive_cycle& c : g.cycles) prepared.emplace_back(c, body);
  const auto plain = sweep(accessories_W, g.cycles, with_accessories, threads(2));
  const auto fast = sweep(accessories_W, prepared, with_accessories, threads(2));
  REQUIRE(fast.runs.size() == plain.runs.size());
  for (std::size_t i = 0; i < plain.runs.size(); ++i) {
    CAPTURE(i);
    CHECK(hevsim_test::bit_identical(fast.runs[i], plain.runs[i]));
  }
  CHECK(plain.at(2, 0).fuel_J > plain.at(0, 0).fuel_J);  // more accessory load, more fuel
  // A variant with another body fails its job, naming the field.
  const auto heavier = [](double) { return passat_with(hevsim_test::body(1700, 0.34, 1.9, 0.0065)); };
  try {
    (void)sweep(accessories_W, prepared, heavier, threads(1));
    FAIL("expected a sweep_error");
  } catch (const sweep_error& e) {
    CHECK(hevsim_test::contains(e.what(), "mass_kg"));
  }
}

TEST_CASE("sweep: an invalid cycle is rejected before any job runs") {
  passat_grid g;
  g.cycles[1].speed_mps[3] = -1.0;
  g.cycles[1].name = "broken";
  std::atomic<int> built{0};
  const std::string msg = hevsim_test::data_error_message([&] {
    (void)sweep(
        g.bodies, g.cycles,
        [&](const vehicle_body& b) {
          ++built;
          return passat_with(b);
        },
        threads(2));
  });
  CHECK(hevsim_test::contains(msg, "cycle 'broken'"));
  CHECK(hevsim_test::contains(msg, "sample 3"));
  CHECK(built.load() == 0);
}

TEST_CASE("run_sweep: a failing job is reported by its index with the original exception nested") {
  for (unsigned n : {1u, 2u, 4u}) {
    CAPTURE(n);
    try {
      (void)run_sweep(
          40,
          [&](std::size_t i) -> int {
            // Jobs 13 and 29 fail; 13 has the lowest index, whatever the thread count.
            if (i == 13 || i == 29) throw data_error(detail::concat("bad variant ", i));
            return static_cast<int>(i);
          },
          threads(n));
      FAIL("no exception");
    } catch (const sweep_error& e) {
      CHECK(e.job_index() == 13);
      CHECK(hevsim_test::contains(e.what(), "job 13"));
      CHECK(hevsim_test::contains(e.what(), "bad variant 13"));
      // The original exception, type and all, is nested.
      CHECK_THROWS_WITH_AS(std::rethrow_if_nested(e), "bad variant 13", data_error);
    }
  }
}

TEST_CASE("run_sweep: a job throwing something that is not a std::exception is still reported") {
  try {
    (void)run_sweep(
        3,
        [](std::size_t i) -> int {
          if (i == 1) throw 42;
          return 0;
        },
        threads(2));
    FAIL("no exception");
  } catch (const sweep_error& e) {
    CHECK(e.job_index() == 1);
    CHECK(hevsim_test::contains(e.what(), "unknown exception"));
    CHECK_THROWS_AS(std::rethrow_if_nested(e), int);
  }
}

TEST_CASE("run_sweep: progress is called once per job in order and on the calling thread") {
  for (unsigned n : {1u, 2u, 4u}) {
    CAPTURE(n);
    const std::size_t jobs = 25;
    std::vector<std::size_t> seen;
    bool same_thread = true, same_total = true;
    const auto caller = std::this_thread::get_id();
    sweep_options o = threads(n);
    o.progress = [&](std::size_t done, std::size_t total) {
      seen.push_back(done);
      same_thread = same_thread && std::this_thread::get_id() == caller;
      same_total = same_total && total == jobs;
    };
    (void)run_sweep(jobs, [](std::size_t i) { return i; }, o);
    REQUIRE(seen.size() == jobs);
    for (std::size_t i = 0; i < jobs; ++i) CHECK(seen[i] == i + 1);
    CHECK(same_thread);
    CHECK(same_total);
  }
}

TEST_CASE("run_sweep: progress stops at a failure and never reports the failed job as done") {
  for (unsigned n : {1u, 2u}) {
    CAPTURE(n);
    std::size_t calls = 0, last = 0;
    sweep_options o = threads(n);
    o.progress = [&](std::size_t done, std::size_t) {
      ++calls;
      last = done;
    };
    CHECK_THROWS_AS((void)run_sweep(
                        10,
                        [](std::size_t i) -> int {
                          if (i == 4) throw std::runtime_error("job 4 fails");
                          return 0;
                        },
                        o),
                    sweep_error);
    // Job 4 never succeeded: at most the other nine are counted.
    CHECK(calls == last);
    CHECK(last <= 9);
    if (n == 1) CHECK(last == 4);  // serially: jobs 0–3 done, then the failure
  }
}

TEST_CASE("run_sweep: an exception from the progress callback propagates unchanged") {
  for (unsigned n : {1u, 2u}) {
    CAPTURE(n);
    sweep_options o = threads(n);
    o.progress = [](std::size_t done, std::size_t) {
      if (done == 3) throw std::logic_error("stop at 3");
    };
    CHECK_THROWS_WITH_AS((void)run_sweep(20, [](std::size_t i) { return i; }, o), "stop at 3", std::logic_error);
  }
}
