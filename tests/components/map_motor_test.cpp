// Unit tests for components/map_motor.hpp on the ADVISOR UQM SR218N map
// (data/maps/advisor_mc_pm32ev_uqm_sr218n.json): the measured model reads
// the electrical-power map, the thesis model follows thesis-model.md §4.1/§4.2
// (|T| on the positive-torque rows 5…225 N·m, nearest cell by midpoints with
// the printed band defects, ×1.1 because the top torque 225 > 200 N·m, then
// clipped to [0.78, 0.95]; P_e = P_m + |P_m|·(1 − η)). Expected table entries
// are read from the JSON directly with nlohmann::json.
#include <doctest/doctest.h>

#include <hevsim/components/map_motor.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/json_data.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "support/test_support.hpp"

using namespace hevsim;

namespace {

const std::string sr218_path = std::string(HEVSIM_DATA_DIR) + "/maps/advisor_mc_pm32ev_uqm_sr218n.json";

doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

nlohmann::json sr218_json() {
  std::ifstream f(sr218_path);
  REQUIRE(f.good());
  return nlohmann::json::parse(f);
}

/// Index of `value` in a JSON number array (exact match), or -1.
int index_of(const nlohmann::json& a, double value) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].get<double>() == value) return static_cast<int>(k);
  return -1;
}

map_motor sr218() { return map_motor(io::load_motor_map(sr218_path)); }

}  // namespace

// ---------------------------------------------------------------- measured model

TEST_CASE("map_motor: the measured model at a motoring grid point returns the map's electrical power") {
  const nlohmann::json j = sr218_json();
  const int i = index_of(j["torque_Nm"], 50.0), jj = index_of(j["speed_rpm"], 3000.0);
  REQUIRE(i >= 0);
  REQUIRE(jj >= 0);
  const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(jj);
  const double w = j["speed_rad_s"][ju].get<double>(), t = j["torque_Nm"][iu].get<double>();
  const double pe_table = j["electrical_input_power_W"][iu][ju].get<double>();  // ≈ 16981.58 W
  const map_motor m = sr218();
  const motor_point p = m.run(w, t);
  CHECK(p.mechanical_W == rel(t * w));        // 50 N·m × 314.159 rad/s ≈ 15707.96 W
  CHECK(p.electrical_W == rel(pe_table));     // bilinear look-up at a node returns the node
  CHECK(p.loss_W == rel(pe_table - t * w));   // electrical − mechanical
  CHECK(p.loss_W > 0.0);
  CHECK(p.efficiency == rel(t * w / pe_table));  // implied η = P_m/P_e ≈ 0.925
  CHECK_FALSE(p.outside_map);
  CHECK_FALSE(p.clipped);
}

TEST_CASE("map_motor: the measured model at a generating grid point returns less power than the shaft gives") {
  const nlohmann::json j = sr218_json();
  const int i = index_of(j["torque_Nm"], -50.0), jj = index_of(j["speed_rpm"], 3000.0);
  REQUIRE(i >= 0);
  REQUIRE(jj >= 0);
  const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(jj);
  const double w = j["speed_rad_s"][ju].get<double>(), t = -50.0;
  const double pe_table = j["electrical_input_power_W"][iu][ju].get<double>();  // ≈ −14434.34 W
  const motor_point p = sr218().run(w, t);
  CHECK(p.mechanical_W == rel(t * w));        // −15707.96 W into the shaft
  CHECK(p.electrical_W == rel(pe_table));
  CHECK(p.electrical_W < 0.0);                // returned to the bus
  CHECK(std::abs(p.electrical_W) < std::abs(t * w));  // and less than the shaft power
  CHECK(p.loss_W == rel(pe_table - t * w));
  CHECK(p.loss_W > 0.0);
  CHECK(p.efficiency == rel(pe_table / (t * w)));  // P_e/P_m when generating
}

TEST_CASE("map_motor: the measured model interpolates bilinearly between grid points") {
  const nlohmann::json j = sr218_json();
  const auto& pe = j["electrical_input_power_W"];
  const auto i50 = static_cast<std::size_t>(index_of(j["torque_Nm"], 50.0));
  const auto i75 = static_cast<std::size_t>(index_of(j["torque_Nm"], 75.0));
  const auto j30 = static_cast<std::size_t>(index_of(j["speed_rpm"], 3000.0));
  const auto j35 = static_cast<std::size_t>(index_of(j["speed_rpm"], 3500.0));
  // Midpoint of the cell (62.5 N·m, 3250 rpm): the mean of its four corners.
  const double expected = 0.25 * (pe[i50][j30].get<double>() + pe[i50][j35].get<double>() +
                                  pe[i75][j30].get<double>() + pe[i75][j35].get<double>());
  const double w = 0.5 * (j["speed_rad_s"][j30].get<double>() + j["speed_rad_s"][j35].get<double>());
  CHECK(sr218().run(w, 62.5).electrical_W == rel(expected));
}

TEST_CASE("map_motor: the measured model without a power map uses P_m over eta motoring and P_m times eta generating") {
  const nlohmann::json j = sr218_json();
  motor_map_data d = io::load_motor_map(sr218_path);
  d.electrical_input_W.reset();
  const map_motor m(d);
  const auto ju = static_cast<std::size_t>(index_of(j["speed_rpm"], 3000.0));
  const auto ip = static_cast<std::size_t>(index_of(j["torque_Nm"], 50.0));
  const auto in = static_cast<std::size_t>(index_of(j["torque_Nm"], -50.0));
  const double w = j["speed_rad_s"][ju].get<double>();
  const double eta_p = j["efficiency"][ip][ju].get<double>(), eta_n = j["efficiency"][in][ju].get<double>();  // 0.925
  const motor_point mot = m.run(w, 50.0);
  CHECK(mot.electrical_W == rel(50.0 * w / eta_p));
  CHECK(mot.efficiency == rel(eta_p));
  const motor_point gen = m.run(w, -50.0);
  CHECK(gen.electrical_W == rel(-50.0 * w * eta_n));
  CHECK(gen.loss_W == rel(50.0 * w * (1.0 - eta_n)));
}

TEST_CASE("map_motor: the measured model flags a look-up outside the map's axes") {
  const map_motor m = sr218();
  CHECK(m.run(800.0, 10.0).outside_map);   // above 785.4 rad/s (7500 rpm)
  CHECK(m.run(300.0, 240.0).outside_map);  // above the 225 N·m row
  CHECK(m.run(300.0, -240.0).outside_map); // below the −225 N·m row
  CHECK_FALSE(m.run(300.0, 100.0).outside_map);
}

TEST_CASE("map_motor: above its top speed the measured model holds the edge's efficiency and creates no energy") {
  const map_motor m = sr218();
  const double w_top = 7500.0 * 2.0 * units::pi / 60.0;  // 785.4 rad/s, the speed axis's last point
  for (double t : {50.0, -50.0, 150.0, -150.0}) {
    CAPTURE(t);
    const motor_point edge = m.run(w_top, t), beyond = m.run(1.3 * w_top, t);
    // P_e(T, 1.3 ω_top) = 1.3 · P_e(T, ω_top): the same P_e/P_m as at the edge.
    CHECK(beyond.electrical_W == rel(1.3 * edge.electrical_W));
    CHECK(beyond.electrical_W / beyond.mechanical_W == rel(edge.electrical_W / edge.mechanical_W));
    CHECK(beyond.loss_W >= 0.0);  // the edge's own loss, scaled: never negative
    CHECK(beyond.outside_map);
  }
}

// ---------------------------------------------------------------- thesis model

TEST_CASE("map_motor: the thesis model at 170 N·m and 1600 rpm reads the 175 N·m 1500 rpm cell times 1.1") {
  const nlohmann::json j = sr218_json();
  // Positive rows t1..t10 = 5, 25, 50, …, 225. 170 lies in ((150+175)/2, (175+200)/2] = (162.5, 187.5]
  // → row 175. Speed 1600 rpm lies in ((1200+1500)/2, (1500+2000)/2] = (1350, 1750] → column 1500 rpm.
  const auto ir = static_cast<std::size_t>(index_of(j["torque_Nm"], 175.0));
  const auto jc = static_cast<std::size_t>(index_of(j["speed_rpm"], 1500.0));
  const double eta_cell = j["efficiency"][ir][jc].get<double>();  // 0.82
  CHECK(eta_cell == 0.82);
  const double eta = eta_cell * 1.1;  // top torque 225 > 200: ×1.1 → 0.902, inside [0.78, 0.95]
  const double w = 1600.0 * 2.0 * units::pi / 60.0, t = 170.0;
  const double pm = t * w;                      // ≈ 28483.8 W
  const double pe = pm + std::abs(pm) * (1.0 - eta);  // = P_m·(2 − η) ≈ 31275.2 W
  const motor_point p = sr218().run<motor_model::thesis>(w, t);
  CHECK(p.efficiency == rel(0.902));
  CHECK(p.mechanical_W == rel(pm));
  CHECK(p.electrical_W == rel(pe));
  CHECK(p.electrical_W == rel(pm * 1.098));
  CHECK(p.loss_W == rel(pm * 0.098));
  CHECK_FALSE(p.clipped);
  CHECK_FALSE(p.outside_map);
}

TEST_CASE("map_motor: the thesis model generating at minus 170 N·m uses the same cell on the absolute torque") {
  const double w = 1600.0 * 2.0 * units::pi / 60.0, t = -170.0;
  const double pm = t * w;                            // ≈ −28483.8 W
  const double eta = 0.82 * 1.1;                      // |T| → same cell as above, 0.902
  const double pe = pm + std::abs(pm) * (1.0 - eta);  // = P_m·η ≈ −25692.4 W
  const motor_point p = sr218().run<motor_model::thesis>(w, t);
  CHECK(p.efficiency == rel(eta));
  CHECK(p.electrical_W == rel(pe));
  CHECK(p.electrical_W == rel(pm * 0.902));
  CHECK(p.electrical_W < 0.0);
  CHECK(std::abs(p.electrical_W) < std::abs(pm));
  CHECK(p.loss_W == rel(std::abs(pm) * 0.098));
}

TEST_CASE("map_motor: the thesis model at 50 N·m and 3000 rpm is clipped to 0.95") {
  // Row 50 (band (37.5, 62.5]), column 3000 rpm (band (2750, 3250]): η = 0.925 × 1.1 = 1.0175 → 0.95.
  const double w = 3000.0 * 2.0 * units::pi / 60.0;
  const motor_point p = sr218().run<motor_model::thesis>(w, 50.0);
  CHECK(p.efficiency == rel(0.95));
  CHECK(p.clipped);
  CHECK(p.electrical_W == rel(50.0 * w * 1.05));  // P_m + 0.05·P_m
}

TEST_CASE("map_motor: the thesis model reads the last speed column between 600 and 1350 rpm") {
  // The printed band search starts at k = 3: 1200 rpm falls in the band ((0+1200)/2, (1200+1500)/2]
  // that no k tests, so the column is s13 = 7500 rpm. 10 N·m is in row t1 = 5 (≤ (5+25)/2 = 15, > 5).
  const nlohmann::json j = sr218_json();
  const auto ir = static_cast<std::size_t>(index_of(j["torque_Nm"], 5.0));
  const double eta_last = j["efficiency"][ir][12].get<double>();  // 0.775 at 7500 rpm (0.805 at 1200)
  const double w = 1200.0 * 2.0 * units::pi / 60.0;
  const motor_point p = sr218().run<motor_model::thesis>(w, 10.0);
  CHECK(p.efficiency == rel(eta_last * 1.1));  // 0.8525
  CHECK(p.electrical_W == rel(10.0 * w * (2.0 - eta_last * 1.1)));
  CHECK_FALSE(p.clipped);
}

TEST_CASE("map_motor: the thesis model falls back to 0.35 in the 15 to 37.5 N·m band and clips it to 0.78") {
  // 30 N·m: not ≤ 15 and in no tested band → 0.35 × 1.1 = 0.385 → clipped up to 0.78, flagged.
  const double w = 3000.0 * 2.0 * units::pi / 60.0;
  const motor_point p = sr218().run<motor_model::thesis>(w, 30.0);
  CHECK(p.efficiency == rel(0.78));
  CHECK(p.clipped);
  CHECK(p.outside_map);
  CHECK(p.electrical_W == rel(30.0 * w * 1.22));
  // Below 500 rpm: 0.02 × 1.1 → clipped to 0.78 too.
  const double w_low = 400.0 * 2.0 * units::pi / 60.0;
  const motor_point q = sr218().run<motor_model::thesis>(w_low, 100.0);
  CHECK(q.efficiency == rel(0.78));
  CHECK(q.outside_map);
}

// ---------------------------------------------------------------- envelopes and scaling

TEST_CASE("map_motor: the intermittent torque envelope is the continuous one times the overtorque factor") {
  const map_motor m = sr218();
  CHECK(m.max_torque(0.0) == rel(150.0 * 1.65625));    // 248.4375 N·m
  CHECK(m.min_torque(0.0) == rel(-150.0 * 1.65625));   // −248.4375 N·m
  const double w3000 = 3000.0 * 2.0 * units::pi / 60.0;
  CHECK(m.max_torque(w3000) == rel(112.0 * 1.65625));  // 185.5 N·m
  const double w2750 = 2750.0 * 2.0 * units::pi / 60.0;  // halfway 2500 (137) → 3000 (112)
  CHECK(m.max_torque(w2750) == rel(124.5 * 1.65625));
  CHECK(m.min_torque(w2750) == rel(-124.5 * 1.65625));
  CHECK(m.map_torque_max() == 225.0);
  CHECK(m.max_speed() == rel(7500.0 * 2.0 * units::pi / 60.0));
}

TEST_CASE("map_motor: envelope gives both limits at a speed, and envelope_of falls back to min and max torque") {
  const map_motor m = sr218();
  const double w2750 = 2750.0 * 2.0 * units::pi / 60.0;  // halfway 2500 (137) → 3000 (112), as above
  const torque_envelope e = m.envelope(w2750);
  CHECK(e.max_Nm == rel(124.5 * 1.65625));
  CHECK(e.min_Nm == rel(-124.5 * 1.65625));
  // The one search must give exactly what the two separate look-ups give,
  // on the axis, between points and beyond both ends.
  for (const double w : {-10.0, 0.0, 100.0, w2750, 700.0, m.max_speed(), 2.0 * m.max_speed()}) {
    const torque_envelope ew = envelope_of(m, w);
    CHECK(ew.max_Nm == m.max_torque(w));
    CHECK(ew.min_Nm == m.min_torque(w));
  }
  // A machine type with only min_torque and max_torque (no envelope()).
  struct bare_machine {
    double min_torque(double w) const noexcept { return -w; }
    double max_torque(double w) const noexcept { return 2.0 * w; }
  };
  const torque_envelope b = envelope_of(bare_machine{}, 3.0);
  CHECK(b.min_Nm == -3.0);
  CHECK(b.max_Nm == 6.0);
}

TEST_CASE("map_motor: scale_torque by one third divides the torque axis, envelopes and power map by 3") {
  const nlohmann::json j = sr218_json();
  const motor_map_data d = io::load_motor_map(sr218_path);
  const motor_map_data s = scale_torque(d, 1.0 / 3.0);
  for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i)  // the 0 N·m row stays 0: absolute floor here
    CHECK(s.torque_Nm[i] == doctest::Approx(d.torque_Nm[i] / 3.0).epsilon(1e-12));
  CHECK(s.torque_Nm[s.torque_Nm.size() - 1] == rel(75.0));
  for (Eigen::Index k = 0; k < d.max_torque_Nm.size(); ++k) {
    CHECK(s.max_torque_Nm[k] == rel(d.max_torque_Nm[k] / 3.0));
    CHECK(s.max_regen_torque_Nm[k] == rel(d.max_regen_torque_Nm[k] / 3.0));
  }
  REQUIRE(s.electrical_input_W.has_value());
  const auto iu = static_cast<std::size_t>(index_of(j["torque_Nm"], 50.0));
  const auto ju = static_cast<std::size_t>(index_of(j["speed_rpm"], 3000.0));
  CHECK((*s.electrical_input_W)(static_cast<Eigen::Index>(iu), static_cast<Eigen::Index>(ju)) == rel(j["electrical_input_power_W"][iu][ju].get<double>() / 3.0));
  CHECK((s.efficiency.array() == d.efficiency.array()).all());  // unchanged
  const map_motor m(s);
  const double w = j["speed_rad_s"][ju].get<double>();
  const motor_point p = m.run(w, 50.0 / 3.0);
  CHECK(p.electrical_W == rel(j["electrical_input_power_W"][iu][ju].get<double>() / 3.0));
  CHECK(p.mechanical_W == rel(50.0 / 3.0 * w));
  CHECK(m.max_torque(0.0) == rel(50.0 * 1.65625));
  CHECK(m.map_torque_max() == rel(75.0));
  CHECK_THROWS_AS((void)scale_torque(d, 0.0), data_error);
  CHECK_THROWS_AS((void)scale_torque(d, -1.0), data_error);
}

TEST_CASE("map_motor: the thesis model on the map scaled to 75 N·m applies no 1.1 factor") {
  // Scaled rows 5/3, 25/3, …, 75. 170/3 ≈ 56.7 lies in ((150+175)/6, (175+200)/6] = (54.2, 62.5]
  // → row 175/3, column 1500 rpm at 1600 rpm → 0.82, top torque 75 ≤ 200: no ×1.1.
  const map_motor m(scale_torque(io::load_motor_map(sr218_path), 1.0 / 3.0));
  const double w = 1600.0 * 2.0 * units::pi / 60.0;
  const motor_point p = m.run<motor_model::thesis>(w, 170.0 / 3.0);
  CHECK(p.efficiency == rel(0.82));
  CHECK(p.electrical_W == rel(170.0 / 3.0 * w * 1.18));
}

TEST_CASE("map_motor: the constructor rejects an efficiency outside 0 to 1 naming the machine") {
  motor_map_data d = io::load_motor_map(sr218_path);
  d.efficiency(3, 4) = 1.2;
  const std::string msg = hevsim_test::data_error_message([&] { (void)map_motor(d); });
  CHECK(hevsim_test::contains(msg, "advisor_mc_pm32ev_uqm_sr218n"));
  CHECK(hevsim_test::contains(msg, "efficiency"));
  motor_map_data o = io::load_motor_map(sr218_path);
  o.overtorque_factor = 0.5;
  CHECK_THROWS_AS((void)map_motor(o), data_error);
}

// ---------------------------------------------------------------- current machines: scale_losses, peak_efficiency

namespace {

/// A hand machine: torque −100/0/50/100 N·m × speed 0/100/200 rad/s, η 0.9
/// everywhere but 0.93 at (100 N·m, 100 rad/s) and 0.99 at (100 N·m,
/// 200 rad/s), which lies outside the envelope (100, 100, 50 N·m at 0, 100,
/// 200 rad/s; generating the mirror image).
motor_map_data hand_machine() {
  motor_map_data m;
  m.id = "hand";
  m.torque_Nm = hevsim_test::vec({-100.0, 0.0, 50.0, 100.0});
  m.speed_rad_s = hevsim_test::vec({0.0, 100.0, 200.0});
  m.efficiency = Eigen::MatrixXd::Constant(4, 3, 0.9);
  m.efficiency(3, 1) = 0.93;
  m.efficiency(3, 2) = 0.99;
  m.curve_speed_rad_s = hevsim_test::vec({0.0, 100.0, 200.0});
  m.max_torque_Nm = hevsim_test::vec({100.0, 100.0, 50.0});
  m.max_regen_torque_Nm = hevsim_test::vec({-100.0, -100.0, -50.0});
  return m;
}

}  // namespace

TEST_CASE("scale_losses: the efficiency table gives k times the loss, motoring and generating") {
  motor_map_data d = hand_machine();
  d.efficiency(3, 1) = 0.9;
  const map_motor m(scale_losses(d, 0.5));
  // Motoring 100 N·m at 100 rad/s: 10 kW, loss 10 000·(1/0.9 − 1) = 1111.1 W before, 555.6 W after.
  const motor_point p = m.run(100.0, 100.0);
  CHECK(p.loss_W == rel(0.5 * 10000.0 * (1.0 / 0.9 - 1.0)));
  CHECK(p.efficiency == rel(1.0 / (1.0 + 0.5 * (1.0 / 0.9 - 1.0))));  // 0.947368
  // Generating −100 N·m at 100 rad/s: loss 10 000·(1 − 0.9) = 1000 W before, 500 W after (η 0.95).
  const motor_point g = m.run(100.0, -100.0);
  CHECK(g.loss_W == rel(500.0));
  CHECK(g.electrical_W == rel(-9500.0));
}

TEST_CASE("scale_losses: the electrical table keeps its mechanical power and k times its loss") {
  motor_map_data d = hand_machine();
  Eigen::MatrixXd pe(4, 3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) pe(i, j) = d.torque_Nm[i] * d.speed_rad_s[j] + 300.0;  // 300 W at every point
  d.electrical_input_W = pe;
  const map_motor m(scale_losses(d, 0.25));
  CHECK(m.run(100.0, 100.0).electrical_W == rel(10000.0 + 75.0));
  CHECK(m.run(200.0, -50.0).electrical_W == rel(-10000.0 + 75.0));
  CHECK(m.run(100.0, 0.0).loss_W == rel(75.0));  // spinning loss at zero torque scales too
}

TEST_CASE("scale_losses: a factor outside 0 < k <= 1 is rejected with the machine's id") {
  CHECK(hevsim_test::contains(hevsim_test::data_error_message([] { (void)scale_losses(hand_machine(), 0.0); }),
                              "scale_losses(hand)"));
  CHECK_THROWS_AS((void)scale_losses(hand_machine(), 1.5), data_error);
}

TEST_CASE("peak_efficiency: the best point inside the envelopes, not the one beyond them") {
  // 0.99 at (100 N·m, 200 rad/s) is beyond the 50 N·m envelope there; 0.93 at 100 rad/s is inside.
  CHECK(peak_efficiency(map_motor(hand_machine())) == rel(0.93));
}
