// Unit tests for powertrains/conventional.hpp with a push-belt CVT, composed
// the way examples/vehicles/saturn_transmissions.hpp composes it: the 1996
// Saturn SL (1300 kg, Cd 0.29, A 1.9 m², μ 0.0075, wheel radius 0.33 m), the
// Saturn 1.9 L DOHC map, idle 800 rpm, 500 W of accessories, and the Subaru
// Justy ECVT map with the thesis's final drive 3.84, input gear 1.48 and belt
// ratio 0.46–2.6 (thesis-model.md §4.4). Thesis CVT variant: nearest-cell map,
// thesis_cvt_ratio with the map's top torque row (171.6 N·m), thesis rules.
// Default CVT variant: bilinear map, best-efficiency-line ratio, physical rules.
#include <doctest/doctest.h>

#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/control/cvt_ratio.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/recorder.hpp>
#include <hevsim/core/simulate.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/cycle_io.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/powertrains/conventional.hpp>
#include <hevsim/thesis/conventional.hpp>

#include "support/vehicles.hpp"

#include <cstddef>
#include <string>
#include <vector>

using namespace hevsim;

namespace {

const std::string data_dir = HEVSIM_DATA_DIR;

using cvt_thesis_t = conventional<map_engine<nearest_cell>, pushbelt_cvt, thesis_cvt_ratio, thesis_conventional_rules>;
using cvt_default_t = conventional_vehicle<map_engine<linear_interp>, pushbelt_cvt, best_efficiency_ratio>;

static_assert(Powertrain<cvt_thesis_t>);
static_assert(Powertrain<cvt_default_t>);

const double idle = 800.0 * units::rpm;

vehicle_body saturn_body() {
  vehicle_body b;
  b.mass_kg = 1300.0;
  b.drag_coefficient = 0.29;
  b.frontal_area_m2 = 1.9;
  b.rolling_coefficient = 0.0075;
  b.wheel_radius_m = 0.33;
  b.air_density = 1.2;
  b.gravity = 9.81;
  return b;
}

engine_map_data saturn_map() { return io::load_engine_map(data_dir + "/maps/advisor_fc_si95_saturn_1p9_dohc.json"); }
pushbelt_cvt justy() { return pushbelt_cvt(io::load_cvt_map(data_dir + "/maps/advisor_tx_cvt50_subaru_justy_ecvt.json"), {}); }

cvt_thesis_t thesis_cvt_car() {
  const engine_map_data d = saturn_map();
  thesis_cvt_ratio ratio;
  ratio.torque_ref_Nm = d.torque_Nm.maxCoeff();  // 171.6 N·m
  return cvt_thesis_t({"saturn_sl_1996", saturn_body(), 500.0, ratio, {}, {}}, map_engine<nearest_cell>(d, {idle}),
                      justy());
}
cvt_default_t default_cvt_car() {
  const map_engine<linear_interp> engine(saturn_map(), {idle});
  return make_conventional_vehicle(
      conventional_vehicle_params<best_efficiency_ratio>{"saturn_sl_1996", saturn_body(), 500.0,
                                                         best_efficiency_ratio(engine), {}},
      engine, justy());
}

drive_cycle ftp_with_soak() { return hevsim_test::ftp75_with_soak(); }
drive_cycle data_cycle(const std::string& name) { return io::load_cycle(data_dir + "/cycles/" + name + ".csv"); }

}  // namespace

TEST_CASE("conventional with a CVT closes its energy balance in both variants") {
  const auto t = thesis_cvt_car();
  const auto d = default_cvt_car();
  for (const drive_cycle& c : {ftp_with_soak(), data_cycle("hwfet"), data_cycle("us06")}) {
    CAPTURE(c.name);
    const run_result rt = simulate(t, c);
    const run_result rd = simulate(d, c);
    CHECK(rt.ledger.relative_residual() < 1e-9);  // sources − sinks − Δstored ≈ 0
    CHECK(rd.ledger.relative_residual() < 1e-9);
    CHECK(rt.fuel_J > 0.0);
    CHECK(rd.fuel_J > 0.0);
    // The CVT map includes its final drive: nothing is booked as a separate final-drive loss.
    CHECK(rt.ledger.sinks.final_drive == 0.0);
    CHECK(rd.ledger.sinks.final_drive == 0.0);
    CHECK(rt.ledger.sinks.gearbox > 0.0);
    CHECK(rd.ledger.sinks.gearbox > 0.0);
  }
}

TEST_CASE("conventional with the thesis CVT holds ratio 2.6 for its first five moving steps") {
  const drive_cycle c = ftp_with_soak();
  trace_recorder rec;
  (void)simulate(thesis_cvt_car(), c, rec);
  std::vector<double> ratios;  // the belt ratio of each moving step, in order
  for (std::size_t k = 1; k < rec.rows && ratios.size() < 6; ++k)
    if (rec.at(k, "speed_mps") / 0.33 >= 0.01) ratios.push_back(rec.at(k, "gear"));
  REQUIRE(ratios.size() == 6);
  for (std::size_t n = 0; n < 5; ++n) {
    CAPTURE(n);
    CHECK(ratios[n] == 2.6);
  }
  // Sixth: the rules run with the old ratio 2.6 at the maximum, where only "over-speed"
  // and "otherwise" can match, both down by the undoubled step: 2.6 − 0.05.
  CHECK(ratios[5] == doctest::Approx(2.55).epsilon(1e-12));
}

TEST_CASE("conventional with the thesis CVT books 150 W of transmission loss per step at rest") {
  const auto pt = thesis_cvt_car();
  // 10 s at rest with the key on: steady_speed(0, 10 s, 1 s) has 10 samples (k = 0 … 9).
  const drive_cycle c = steady_speed(0.0, 10.0, 1.0, "standstill");
  REQUIRE(c.size() == 10);
  const run_result r = simulate(pt, c);
  // The thesis loop starts at its second sample: k = 0 books nothing, k = 1 … 9 each book the
  // 150 W rest loss for 1 s: 9 · 150 · 1 = 1350 J.
  CHECK(r.ledger.sinks.gearbox == doctest::Approx(9.0 * 150.0 * 1.0).epsilon(1e-12));
  CHECK(r.ledger.sinks.final_drive == 0.0);
  CHECK(r.ledger.relative_residual() < 1e-9);

  // Step by step: nothing at k = 0, 150 W after, and the ratio history does not advance.
  conventional_state s = pt.initial_state(c);
  const auto o0 = pt.step(s, c, 0);
  CHECK(o0.flows.sinks.gearbox == 0.0);
  for (std::size_t k = 1; k < c.size(); ++k) {
    CAPTURE(k);
    const auto o = pt.step(s, c, k);
    CHECK(o.flows.sinks.gearbox == 150.0);
    // The engine idles for the accessories and the 150 W: 500 + 150 = 650 W at the crankshaft.
    CHECK(o.point.engine_W == doctest::Approx(650.0).epsilon(1e-12));
  }
  CHECK(s.cvt.moving_steps == 0);
  CHECK(s.cvt.ratio == 2.6);
}

TEST_CASE("conventional with the default CVT books no transmission loss at rest") {
  const drive_cycle c = steady_speed(0.0, 10.0, 1.0, "standstill");
  const run_result r = simulate(default_cvt_car(), c);
  // At rest the physical rules do not run the driveline: the engine idles for the
  // accessories alone (500 W on the shaft), the CVT neither turns nor loses power.
  CHECK(r.ledger.sinks.gearbox == 0.0);
  CHECK(r.ledger.sinks.accessories == doctest::Approx(10.0 * 500.0).epsilon(1e-12));  // all 10 samples
  CHECK(r.ledger.relative_residual() < 1e-9);
}

TEST_CASE("conventional with the default CVT keeps the belt ratio within 0.46 to 2.6") {
  const drive_cycle c = data_cycle("us06");
  trace_recorder rec;
  (void)simulate(default_cvt_car(), c, rec);
  for (std::size_t k = 0; k < rec.rows; ++k) {
    if (rec.at(k, "speed_mps") / 0.33 < 1e-3) continue;  // at rest the last ratio is shown
    const double r = rec.at(k, "cvt.ratio");
    CAPTURE(k);
    CHECK(r >= 0.46);
    CHECK(r <= 2.6);
    // The gearbox input speed is wheel speed · 3.84 · 1.48 · ratio.
    CHECK(rec.at(k, "cvt.input_rad_s") ==
          doctest::Approx(rec.at(k, "speed_mps") / 0.33 * 3.84 * 1.48 * r).epsilon(1e-12));
  }
}
