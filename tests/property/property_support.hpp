#pragma once
// Property tests over random vehicles on random segments of the real cycles.
//
// Each case draws, from its own std::mt19937_64 seeded with (suite seed +
// case number), a vehicle (body, engine displacement, motor torque, final
// drive, pack size and SoC window, accessories scaled within physical
// ranges) and a 60–400 s segment of a cycle in data/cycles (sometimes on a
// constant grade), and checks:
//   1. the energy balance closes: |sources − sinks − Δstored| < 1e-9 of the largest;
//   2. the SoC never leaves the pack's window, at any step;
//   3. fuel is never negative, at any step;
//   4. more mass or more drag never takes less road-load energy (aero and
//      rolling, each) on the same segment, and more drag never less positive
//      tractive energy Σ max(0, P_wheel)·dt;
//   5. a second run of the same vehicle is bit-identical (tests/core/sweep_test.cpp
//      also compares vehicles built afresh on other threads).
//
// Why these quantities for 4: the speed trace is imposed (a missed trace is
// booked as `unserved` energy, the speed stays the trace's), so per step
// aero = ½ρ·Cd·A·V³ rises with Cd and ignores mass, rolling = μ·m·g·cosθ·V
// rises with mass and ignores Cd; and since IEEE rounding is monotone, so
// are their sums in the same order, bit for bit. More drag adds a
// non-negative term to every step's wheel power, so the positive part rises
// too. More mass does not: on a decelerating or downhill step the term
// m·(a + g·sinθ)·V is negative, so where drag keeps the wheel power above
// zero a heavier car needs less; over a segment that ends slower or lower
// than it starts even the net wheel energy falls with mass. Fuel and pack
// energy are not monotone either (gear, engine-on and SoC-driven decisions).
//
// A failing case prints its seed: rerun it alone by setting the suite seed
// to that value and the case count to 1.
#include <doctest/doctest.h>

#include "support/vehicles.hpp"

#include <boost/hana/accessors.hpp>
#include <boost/hana/for_each.hpp>
#include <boost/hana/second.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace hevsim_test::property {

/// Every drive cycle in data/cycles (the FTP with its key-on signal), loaded once.
inline const std::vector<drive_cycle>& all_cycles() {
  static const std::vector<drive_cycle> cycles = [] {
    std::vector<drive_cycle> out;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(data_path("cycles")))
      if (e.path().extension() == ".csv" && e.path().stem() != "ftp75_key_on") files.push_back(e.path());
    std::sort(files.begin(), files.end());  // directory order is unspecified; draws must not depend on it
    for (const auto& f : files) {
      io::cycle_options o;
      if (f.stem() == "ftp75") o.key_on_file = data_path("cycles/ftp75_key_on.csv");
      out.push_back(io::load_cycle(f.string(), o));
    }
    return out;
  }();
  return cycles;
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline std::size_t uniform_index(std::mt19937_64& rng, std::size_t lo, std::size_t hi) {  // [lo, hi]
  return std::uniform_int_distribution<std::size_t>(lo, hi)(rng);
}

/// A random 60–400 s piece of a random cycle; a quarter of them on a
/// constant grade within ±4 %.
inline drive_cycle random_segment(std::mt19937_64& rng) {
  const auto& cycles = all_cycles();
  const drive_cycle& src = cycles[uniform_index(rng, 0, cycles.size() - 1)];
  const std::size_t n = std::min(src.size(), uniform_index(rng, 61, 401));  // samples: 60–400 s
  const std::size_t first = uniform_index(rng, 0, src.size() - n);
  drive_cycle c;
  c.name = detail::concat(src.name, "[", first, "+", n, "]");
  c.dt_s = src.dt_s;
  c.speed_mps.assign(src.speed_mps.begin() + first, src.speed_mps.begin() + first + n);
  if (!src.key_on.empty()) c.key_on.assign(src.key_on.begin() + first, src.key_on.begin() + first + n);
  if (uniform(rng, 0, 1) < 0.25) {
    const double g = uniform(rng, -0.04, 0.04);
    c.grade.assign(n, g);
    c.name += detail::concat(" grade ", g);
  }
  return c;
}

/// Random knobs around a base vehicle, within physical ranges.
inline vehicle_knobs random_knobs(std::mt19937_64& rng, const vehicle_knobs& base) {
  vehicle_knobs k = base;
  k.body.mass_kg *= uniform(rng, 0.75, 1.35);
  k.body.drag_coefficient = uniform(rng, 0.22, 0.45);
  k.body.frontal_area_m2 *= uniform(rng, 0.85, 1.15);
  k.body.rolling_coefficient *= uniform(rng, 0.7, 1.5);
  k.accessory_W = uniform(rng, 0.0, 1500.0);
  k.engine_scale = uniform(rng, 0.75, 1.4);
  k.motor_scale = uniform(rng, 0.7, 1.4);
  k.final_drive_scale = uniform(rng, 0.85, 1.15);
  k.pack_scale = uniform(rng, 0.7, 1.5);
  k.pack_strings = uniform(rng, 0, 1) < 0.25 ? 2 : 1;
  k.soc_min = uniform(rng, 0.0, 0.4);
  k.soc_max = uniform(rng, 0.8, 1.0);
  k.initial_soc = uniform(rng, k.soc_min, k.soc_max);
  return k;
}

inline std::string describe(const vehicle_knobs& k) {
  std::ostringstream os;
  os.precision(17);
  os << "mass " << k.body.mass_kg << " kg, Cd " << k.body.drag_coefficient << ", A " << k.body.frontal_area_m2
     << " m2, mu " << k.body.rolling_coefficient << ", accessories " << k.accessory_W << " W, engine x"
     << k.engine_scale << ", motor x" << k.motor_scale << ", final drive x" << k.final_drive_scale << ", pack x"
     << k.pack_scale << " in " << k.pack_strings << " string(s), SoC window [" << k.soc_min << ", " << k.soc_max
     << "] from " << k.initial_soc;
  return os.str();
}

/// Watches every step: the SoC range, the smallest fuel power and the
/// positive tractive energy Σ max(0, P_wheel)·dt.
struct step_watch {
  double soc_min = INFINITY, soc_max = -INFINITY;
  double fuel_min_W = INFINITY;
  double positive_wheel_J = 0.0;
  double sink_min_rel = INFINITY;  ///< smallest sink of any step, relative to that step's scale

  void begin(const drive_cycle&) noexcept {}
  template <class Out>
  void record(const drive_cycle& c, std::size_t, const Out& out) noexcept {
    double wheel_W = 0.0;
    if constexpr (requires { out.point.wheels; }) {  // a composition of parts
      if constexpr (requires { out.point.battery.soc; }) {
        soc_min = std::min(soc_min, out.point.battery.soc);
        soc_max = std::max(soc_max, out.point.battery.soc);
      }
      wheel_W = out.point.wheels.wheel_W;
    } else {
      if constexpr (requires { out.point.soc; }) {
        soc_min = std::min(soc_min, out.point.soc);
        soc_max = std::max(soc_max, out.point.soc);
      }
      wheel_W = out.point.wheel_W;
    }
    fuel_min_W = std::min(fuel_min_W, out.flows.sources.fuel);
    positive_wheel_J += std::max(0.0, wheel_W) * c.dt_s;
    // The second law per account: no sink, core or a part's own, is negative.
    const double scale = 1.0 + out.flows.total_sinks() + std::abs(out.flows.total_stored());
    hevsim::detail::for_each_member(out.flows.sinks, [&](const char*, double v) {
      sink_min_rel = std::min(sink_min_rel, v / scale);
    });
    if constexpr (requires { hevsim::detail::for_each_part_account(out, [](const char*, const char*, double) {}); })
      boost::hana::for_each(out.parts, [&](const auto& book) {
        using B = std::remove_cvref_t<decltype(book)>;
        boost::hana::for_each(boost::hana::accessors<B>(), [&](auto acc) {
          const auto& m = boost::hana::second(acc)(book);
          using M = std::remove_cvref_t<decltype(m)>;
          if constexpr (hevsim::detail::is_part_account<M>::value)
            if constexpr (M::kind == hevsim::account_kind::sink) sink_min_rel = std::min(sink_min_rel, m.W / scale);
        });
      });
  }
  void finish(const run_result&) noexcept {}
};

/// How many cases ran and failed.
struct suite_tally {
  int cases = 0;
  int failed = 0;
  std::size_t steps = 0;  ///< simulated steps, all runs
};

/// Runs `cases` random cases of the vehicle `make(knobs)` around `base`
/// and reports how many ran. `has_pack`: check the SoC window. Stops after
/// 5 failing cases.
template <class Make>
suite_tally check_random_vehicles(std::uint64_t seed, int cases, const vehicle_knobs& base, bool has_pack,
                                  const Make& make) {
  suite_tally tally;
  for (int i = 0; i < cases && tally.failed < 5; ++i) {
    const std::uint64_t case_seed = seed + static_cast<std::uint64_t>(i);
    std::mt19937_64 rng(case_seed);
    const vehicle_knobs k = random_knobs(rng, base);
    const drive_cycle c = random_segment(rng);
    // The heavier or draggier twin: mass, Cd or both raised.
    const int which = static_cast<int>(uniform_index(rng, 0, 2));
    vehicle_knobs more = k;
    if (which != 1) more.body.mass_kg *= 1.0 + uniform(rng, 0.01, 0.3);
    if (which != 0) more.body.drag_coefficient += uniform(rng, 0.005, 0.1);

    INFO("case seed ", case_seed, " (suite seed ", seed, ", case ", i, "): ", describe(k), " on ", c.name);
    bool ok = true;
    auto expect = [&](bool cond, const std::string& what) {
      if (!cond) {
        ok = false;
        FAIL_CHECK(what);
      }
    };

    const auto pt = make(k);
    step_watch w;
    const run_result r = simulate(pt, c, w);
    expect(r.balance_residual() < 1e-9, detail::concat("energy balance residual ", r.balance_residual()));
    expect(w.fuel_min_W >= 0.0 && r.fuel_J >= 0.0, detail::concat("negative fuel: ", w.fuel_min_W, " W"));
    // The thesis rule sets book the original's energy-creating defects as negative losses (counted
    // in energy_created); every other model books no negative loss on any step.
    if (r.variant != "thesis")
      expect(w.sink_min_rel >= -1e-12, detail::concat("a negative loss on some step: ", w.sink_min_rel,
                                                      " of the step's scale"));
    if (has_pack) {
      const double lo = std::min(w.soc_min, r.final_soc), hi = std::max(w.soc_max, r.final_soc);
      expect(lo >= k.soc_min && hi <= k.soc_max,
             detail::concat("SoC ", lo, " … ", hi, " outside the window [", k.soc_min, ", ", k.soc_max, "]"));
    }

    step_watch wm;
    const run_result rm = simulate(make(more), c, wm);
    expect(rm.balance_residual() < 1e-9,
           detail::concat("heavier/draggier twin: balance residual ", rm.balance_residual()));
    expect(rm.ledger.sinks.aero >= r.ledger.sinks.aero && rm.ledger.sinks.rolling >= r.ledger.sinks.rolling,
           detail::concat("more mass or drag took less road-load energy: aero ", r.ledger.sinks.aero, " → ",
                          rm.ledger.sinks.aero, " J, rolling ", r.ledger.sinks.rolling, " → ",
                          rm.ledger.sinks.rolling, " J"));
    // Each account ignores the other parameter: unchanged to the bit.
    if (which == 0) expect(rm.ledger.sinks.aero == r.ledger.sinks.aero, "more mass changed the aerodynamic energy");
    if (which == 1) {
      expect(rm.ledger.sinks.rolling == r.ledger.sinks.rolling, "more drag changed the rolling energy");
      expect(wm.positive_wheel_J >= w.positive_wheel_J,
             detail::concat("more drag took less positive tractive energy: ", w.positive_wheel_J, " → ",
                            wm.positive_wheel_J, " J"));
    }

    const run_result again = simulate(pt, c);
    expect(bit_identical(r, again), "a second run is not bit-identical");

    ++tally.cases;
    tally.steps += 3 * c.size();
    if (!ok) ++tally.failed;
  }
  MESSAGE(tally.cases, " cases, ", tally.steps, " simulated steps");
  return tally;
}

}  // namespace hevsim_test::property
