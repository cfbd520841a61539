// simulate() does not touch the heap once a vehicle and a cycle are set up:
// a counting replacement of the global operator new counts every allocation
// made while a flag is set, around the step loop (from the recorder's
// begin() to its finish()) and around the whole simulate() call, for every
// example vehicle and variant (bench/thesis_vehicles.hpp lists them, composed
// as the examples do).
//
// Replacing the global allocator affects the whole program, so this file is
// built into its own test executable (hevsim_allocation_tests), not into
// hevsim_tests.
#include <doctest/doctest.h>

#include <hevsim/core/recorder.hpp>
#include <hevsim/core/simulate.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "bench/thesis_vehicles.hpp"

namespace {

std::atomic<bool> counting{false};
std::atomic<std::size_t> allocations{0};

/// Counts the allocations made while it lives.
class allocation_count {
 public:
  allocation_count() {
    allocations = 0;
    counting = true;
  }
  ~allocation_count() { counting = false; }
  [[nodiscard]] std::size_t value() const { return allocations; }
};

void* counted_malloc(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

// The replaceable forms that the others forward to by default; array, sized
// and nothrow forms reach these. Aligned forms are left alone (nothing here
// over-aligns).
void* operator new(std::size_t n) { return counted_malloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace hevsim;

/// A totals-only recorder that counts the allocations of the step loop:
/// simulate() calls begin() just before it sets up the state and runs the
/// steps; counting stops at the last step's record().
struct loop_allocation_recorder {
  std::size_t* loop_allocations;
  void begin(const drive_cycle&) {
    allocations = 0;
    counting = true;
  }
  template <class Out>
  void record(const drive_cycle& c, std::size_t k, const Out&) noexcept {
    if (k + 1 == c.size()) {
      counting = false;
      *loop_allocations = allocations;
    }
  }
  void finish(const run_result&) noexcept {}
};

/// Allocations simulate() makes to name the lines parts keep for themselves:
/// one per non-empty list (accounts, counters), and each long name.
std::size_t part_line_allocations(const run_result& r);

/// Allocations that copying `s` into a std::string needs: one if it is
/// longer than the string's own buffer (the small-string optimisation), none otherwise.
std::size_t string_copy_allocations(const std::string& s) { return s.size() > std::string().capacity() ? 1 : 0; }

drive_cycle first_samples(const drive_cycle& c, std::size_t n) {
  drive_cycle out = c;
  out.speed_mps.resize(n);
  return out;
}

std::size_t part_line_allocations(const run_result& r) {
  std::size_t n = (r.parts.accounts.empty() ? 0 : 1) + (r.parts.counters.empty() ? 0 : 1);
  for (const auto& a : r.parts.accounts) n += string_copy_allocations(a.name);
  for (const auto& c : r.parts.counters) n += string_copy_allocations(c.name);
  return n;
}

}  // namespace

TEST_CASE("allocation: the counting allocator sees a heap allocation") {
  std::size_t n = 0;
  {
    const allocation_count count;
    std::vector<double> v(1000);
    n = count.value();
  }
  CHECK(n == 1);
}

TEST_CASE("allocation: the step loop of every example vehicle allocates nothing") {
  const drive_cycle udds = report::cycle("udds");
  std::size_t vehicles = 0;
  bench::for_each_vehicle([&](const std::string& name, const auto& pt) {
    CAPTURE(name);
    std::size_t in_loop = 999;
    const run_result r = simulate(pt, udds, loop_allocation_recorder{&in_loop});
    CHECK(in_loop == 0);
    CHECK(r.distance_m > 0.0);  // the loop ran
    ++vehicles;
  });
  CHECK(vehicles >= 15);
}

TEST_CASE("allocation: simulate allocates only for the names it copies into its result") {
  const drive_cycle udds = report::cycle("udds");
  bench::for_each_vehicle([&](const std::string& name, const auto& pt) {
    CAPTURE(name);
    std::size_t expected = string_copy_allocations(pt.vehicle_id()) + string_copy_allocations(pt.variant_name()) +
                           string_copy_allocations(udds.name);
    std::size_t n = 999;
    {
      const allocation_count count;
      const run_result r = simulate(pt, udds);
      n = count.value();
      expected += part_line_allocations(r);
    }
    CHECK(n == expected);
  });
}

TEST_CASE("allocation: the full trace allocates per run and not per step") {
  const drive_cycle udds = report::cycle("udds");
  const drive_cycle start = first_samples(udds, 20);
  const auto pt = bench::default_passat();
  auto count_run = [&](const drive_cycle& c) {
    trace_recorder trace;
    const allocation_count count;
    const run_result r = simulate(pt, c, trace);
    return count.value();
  };
  CHECK(count_run(udds) == count_run(start));
}
