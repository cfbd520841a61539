// Today's layouts composed from parts (examples/vehicles/architectures.hpp):
// each runs the FTP-75, SoC-corrected (SAE J1711: two runs interpolated to
// ΔSoC = 0), with its energy balance closed, and keeps the rules its parts
// and manager state, checked step by step on the signals:
// - K0 is closed exactly when the engine delivers, and then the engine turns
//   with the shaft behind it (P2, P3);
// - a rear machine regenerates its brake share of the braking at its place,
//   and takes its electric share of the demand while the engine is off
//   (P2 + P4, power split + P4), wherever its envelope allows;
// - a mild hybrid (P0, P1) stops its engine at rest and its launch clutch
//   slips only below its least speed; the P0's DC/DC loses 500 / 0.92 − 500 W
//   each second the key is on;
// - the series hybrid's ultracapacitor keeps the pack at its 15 kW share
//   of a discharge wherever its own window allows.
#include <doctest/doctest.h>

#include "vehicles/architectures.hpp"

#include <cmath>
#include <cstring>
#include <string>

using namespace hevsim;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

const drive_cycle& ftp75() {
  static const drive_cycle c = [] {
    io::cycle_options o;
    o.key_on_file = data_dir + "/cycles/ftp75_key_on.csv";
    return io::load_cycle(data_dir + "/cycles/ftp75.csv", o);
  }();
  return c;
}

// A recorded signal of one step, by part and name.
template <class Point>
double signal(const Point& p, const char* part, const char* name) {
  double out = std::nan("");
  p.for_each_signal([&](const char* pt, const char* n, double v) {
    if (std::strcmp(pt, part) == 0 && std::strcmp(n, name) == 0) out = v;
  });
  return out;
}

// J1711 from 0.5 and 0.7: a charge-sustaining manager charges from the low
// start and depletes from the high one, so ΔSoC = 0 lies between the runs.
template <class PT>
void check_soc_corrected(const PT& pt) {
  const auto lin = linear_soc_correction([&](double soc) { return simulate(pt.with_initial_soc(soc), ftp75()); }, 0.5, 0.7);
  CHECK(lin.valid);
  CHECK(lin.interpolated);
  CHECK(lin.a.delta_soc() > 0.0);
  CHECK(lin.b.delta_soc() < 0.0);
  CHECK(lin.a.balance_residual() < 1e-9);
  CHECK(lin.b.balance_residual() < 1e-9);
  CHECK(lin.fuel_J_per_m > 0.0);
  // Corrected fuel lies between the two runs' (the line is interpolated).
  const double fa = lin.a.fuel_J / lin.a.distance_m, fb = lin.b.fuel_J / lin.b.distance_m;
  CHECK(lin.fuel_J_per_m >= std::min(fa, fb));
  CHECK(lin.fuel_J_per_m <= std::max(fa, fb));
}

// K0 closed ⇔ the engine delivers; then the engine turns at `shaft_part`'s `shaft_signal`.
template <class PT>
void check_k0(const PT& pt, const char* shaft_part, const char* shaft_signal) {
  auto s = pt.initial_state(ftp75());
  int coupled = 0;
  for (std::size_t k = 0; k < ftp75().size(); ++k) {
    const auto o = pt.step(s, ftp75(), k);
    const bool closed = signal(o.point, "k0", "closed") == 1.0;
    const bool delivers = signal(o.point, "engine", "engine_mode") == static_cast<double>(engine_mode::deliver);
    REQUIRE(closed == delivers);
    if (closed) {
      ++coupled;
      CHECK(signal(o.point, "engine", "engine_rad_s") == doctest::Approx(signal(o.point, shaft_part, shaft_signal)));
    }
  }
  CHECK(coupled > 100);  // the engine drives through K0 for a good part of the cycle
}

// The rear machine at the wheels: braking, its brake share; driving with the
// engine off (no fuel on `engine_part`'s signals), `electric_share`.
template <class PT>
void check_rear_shares(const PT& pt, const char* engine_part, double brake_share, double electric_share) {
  auto s = pt.initial_state(ftp75());
  int braking = 0, electric = 0, engine_on = 0;
  for (std::size_t k = 0; k < ftp75().size(); ++k) {
    const auto o = pt.step(s, ftp75(), k);
    const double at_wheels = signal(o.point, "wheels", "wheel_W") + signal(o.point, "wheels", "brakes_W");
    const double rear = signal(o.point, "p4", "shaft_W");
    const double torque = signal(o.point, "p4", "torque_Nm");
    const double w = signal(o.point, "p4", "speed_rad_s");
    const map_motor& m = pt.template shaft_part<0>().machine;
    const bool within = w > 0.0 && torque < m.max_torque(w) - 1e-9 && torque > m.min_torque(w) + 1e-9;
    if (!within) continue;
    if (at_wheels < 0.0) {
      ++braking;
      CHECK(rear == doctest::Approx(brake_share * at_wheels).epsilon(1e-9).scale(1.0));
    } else if (at_wheels > 0.0 && signal(o.point, engine_part, "fuel_W") == 0.0) {
      ++electric;
      CHECK(rear == doctest::Approx(electric_share * at_wheels).epsilon(1e-9).scale(1.0));
    } else if (at_wheels > 0.0) {
      ++engine_on;
      CHECK(rear == 0.0);  // the engine runs: the rear machine idles at its default, no torque
    }
  }
  CHECK(braking > 100);
  CHECK(electric > 20);
  CHECK(engine_on > 100);
}

// At rest with the key on and the SoC at least 0.45, the engine is off; the launch clutch slips only
// below 1000 rpm at the gearbox input.
template <class PT>
void check_mild(const PT& pt) {
  auto s = pt.initial_state(ftp75());
  int stopped = 0, slipping = 0;
  for (std::size_t k = 0; k < ftp75().size(); ++k) {
    const double soc = s.battery.soc;
    const auto o = pt.step(s, ftp75(), k);
    if (ftp75().key_is_on(k) && ftp75().speed_mps[k] == 0.0 && soc >= 0.45 && signal(o.point, "wheels", "wheel_W") == 0.0) {
      ++stopped;
      CHECK(signal(o.point, "engine", "fuel_W") == 0.0);
    }
    if (signal(o.point, "clutch", "slip_W") > 0.0) {
      ++slipping;
      CHECK(signal(o.point, "gearbox", "input_rad_s") < 1000.0 * units::rpm);
    }
  }
  CHECK(stopped > 100);
  CHECK(slipping > 10);
}

}  // namespace

TEST_CASE("architectures: the P0 48 V mild hybrid runs the FTP-75 SoC-corrected, stop-start and its DC/DC by hand") {
  const auto pt = vehicles::make_p0_mild_hybrid(data_dir);
  check_soc_corrected(pt);
  check_mild(pt);
  const run_result r = simulate(pt, ftp75());
  double key_on_s = 0.0;
  for (std::size_t k = 0; k < ftp75().size(); ++k) key_on_s += ftp75().key_is_on(k) ? ftp75().dt_s : 0.0;
  const auto* loss = r.parts.account("dcdc.loss");
  REQUIRE(loss != nullptr);
  CHECK(loss->J == doctest::Approx((500.0 / 0.92 - 500.0) * key_on_s));
}

TEST_CASE("architectures: the P1 mild hybrid runs the FTP-75 SoC-corrected, with stop-start") {
  const auto pt = vehicles::make_p1_hybrid(data_dir);
  check_soc_corrected(pt);
  check_mild(pt);
}

TEST_CASE("architectures: the series hybrid with an ultracapacitor runs the FTP-75 SoC-corrected, the pack at its share") {
  const auto pt = vehicles::make_series_ucap_hybrid(data_dir);
  check_soc_corrected(pt);
  auto s = pt.initial_state(ftp75());
  int shaved = 0;
  for (std::size_t k = 0; k < ftp75().size(); ++k) {
    const auto o = pt.step(s, ftp75(), k);
    const double v = signal(o.point, "ucap", "voltage_V");
    CHECK(v >= 170.0 - 1e-9);
    CHECK(v <= 337.0 + 1e-9);
    const bool limited = boost::hana::at_c<5>(o.parts).limited.hit;  // wheels, reduction, machine, accessories, genset, ucap
    if (signal(o.point, "ucap", "bus_W") > 1001.0 && !limited && !o.events.battery_power_limited) {
      ++shaved;  // beyond what restoring its voltage explains: a peak shaved
      CHECK(signal(o.point, "battery", "terminal_W") == doctest::Approx(15000.0));
    }
  }
  CHECK(shaved > 10);
}

TEST_CASE("architectures: the P2 runs the FTP-75 SoC-corrected, K0 closed exactly while the engine delivers") {
  const auto pt = vehicles::make_p2_hybrid(data_dir);
  check_soc_corrected(pt);
  check_k0(pt, "p2", "speed_rad_s");  // the P2 machine turns with the gearbox input (ratio 1)
}

TEST_CASE("architectures: the P3 runs the FTP-75 SoC-corrected, the engine at the gearbox input when coupled") {
  const auto pt = vehicles::make_p3_hybrid(data_dir);
  check_soc_corrected(pt);
  check_k0(pt, "gearbox", "input_rad_s");
}

TEST_CASE("architectures: the P2 + P4 plug-in runs the FTP-75 SoC-corrected, its rear machine on its shares") {
  const auto pt = vehicles::make_p2_p4_plug_in(data_dir);
  check_soc_corrected(pt);
  check_k0(pt, "p2", "speed_rad_s");
  check_rear_shares(pt, "engine", 0.3, 0.5);
}

TEST_CASE("architectures: the power split with a rear machine runs the FTP-75 SoC-corrected, its rear machine on its shares") {
  const auto pt = vehicles::make_split_p4_hybrid(data_dir);
  check_soc_corrected(pt);
  check_rear_shares(pt, "split", 0.3, 0.3);
}
