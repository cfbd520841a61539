// Rule-by-rule tests for vehicle/builder.hpp: for each rule the builder
// applies to a spec (which reference map, how it is scaled, the idle speed,
// the machine and pack sizing, the final drive, the gear sets, the converter
// and gearbox losses, the shift schedule, the warm-up, the hybrid and EV
// defaults) the built powertrain is checked against a value worked out here,
// by hand (the arithmetic is in the comments) or from the rule's own source:
// the constant's doc comment in vehicle/build/catalogue.hpp, or the data file (data/maps/...,
// data/batteries/...), read here and reduced by this file's own code. Each
// default the builder fills in must appear among the assumptions exactly when
// the spec leaves it out. builder_test.cpp covers the rest (rated powers,
// the power split, the CVT with given ratios); this file does not repeat it.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/builder.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <variant>

using namespace hevsim;
using namespace hevsim::vehicle;

namespace {
const std::string data_dir = std::string(HEVSIM_TEST_DATA_DIR) + "/../../data";

// Unit factors written out here (not taken from core/units.hpp).
constexpr double pi = 3.14159265358979323846;
constexpr double rad_s_per_rpm = 2.0 * pi / 60.0;
constexpr double mps_per_kmh = 1.0 / 3.6;

vehicle_spec spec_of(const std::string& text) {
  return io::parse_vehicle(nlohmann::json::parse(text), "rules.json");
}

// A 1400 kg car on 0.3 m wheels, Cd 0.3 × 2.2 m², Crr 0.009.
std::string car(const std::string& rest) {
  return R"({"test_mass_kg": 1400, "wheel_radius_m": 0.3,
    "road_load": {"drag_coefficient": 0.3, "frontal_area_m2": 2.2, "rolling_coefficient": 0.009}, )" +
         rest + "}";
}

bool mentions(const built_vehicle& b, const std::string& what) {
  return std::any_of(b.assumptions.begin(), b.assumptions.end(),
                     [&](const std::string& a) { return a.find(what) != std::string::npos; });
}

engine_map_data engine_file(const std::string& name) { return io::load_engine_map(data_dir + "/maps/" + name); }

// The full-load curve's largest power over its nodes, and the speed of it.
struct curve_peak {
  double power_W = 0.0, speed_rad_s = 0.0;
};
curve_peak peak_of(const engine_map_data& d) {
  curve_peak best;
  for (Eigen::Index k = 0; k < d.curve_speed_rad_s.size(); ++k) {
    const double p = d.max_torque_Nm[k] * d.curve_speed_rad_s[k];
    if (p > best.power_W) best = {p, d.curve_speed_rad_s[k]};
  }
  return best;
}
double top_of(const engine_map_data& d) { return d.speed_rad_s[d.speed_rad_s.size() - 1]; }

// Peak brake efficiency over the map's grid nodes at or below full load:
// T·ω / (fuel rate · LHV), computed from the data (not map_engine's own figure).
double scanned_peak_brake_efficiency(const engine_map_data& d) {
  double best = 0.0;
  for (Eigen::Index j = 0; j < d.speed_rad_s.size(); ++j) {
    const double w = d.speed_rad_s[j];
    // Full load at w, linear between the curve's nodes.
    Eigen::Index c = 0;
    while (c + 2 < d.curve_speed_rad_s.size() && d.curve_speed_rad_s[c + 1] < w) ++c;
    const double x = std::clamp((w - d.curve_speed_rad_s[c]) / (d.curve_speed_rad_s[c + 1] - d.curve_speed_rad_s[c]),
                                0.0, 1.0);
    const double t_max = (1.0 - x) * d.max_torque_Nm[c] + x * d.max_torque_Nm[c + 1];
    for (Eigen::Index i = 0; i < d.torque_Nm.size(); ++i) {
      const double t = d.torque_Nm[i], f = d.fuel_rate_g_per_s(i, j);
      if (t > 0.0 && w > 0.0 && t <= t_max * (1.0 + 1e-12) && f > 0.0)
        best = std::max(best, t * w / (f * d.lhv_J_per_g));
    }
  }
  return best;
}

// Peak efficiency of a machine scanned over its operating range: speeds 5 %
// to 100 % of its top speed, torques 5 % to 100 % of its envelope, motoring
// and generating (efficiency as map_motor::run reports it).
double scanned_peak_efficiency(const map_motor& m) {
  double best = 0.0;
  for (int a = 5; a <= 100; ++a) {
    const double w = m.max_speed() * a / 100.0;
    for (int b = 5; b <= 100; b += 1) {
      best = std::max(best, m.run(w, m.max_torque(w) * b / 100.0).efficiency);
      best = std::max(best, m.run(w, m.min_torque(w) * b / 100.0).efficiency);
    }
  }
  return best;
}

// Largest motoring power of a machine, sampled every 0.5 rad/s.
double sampled_peak_power(const map_motor& m) {
  double best = 0.0;
  for (double w = 0.5; w <= m.max_speed(); w += 0.5) best = std::max(best, m.max_torque(w) * w);
  return best;
}

// Whether a 1 s step at `watts` (> 0 discharging) from `soc` would leave the pack's SoC window.
bool leaves_window(const rint_battery& pack, double soc, double watts) {
  battery_state s{soc};
  return pack.step(s, watts, 1.0).soc_limited;
}
// The window is [lo, hi]: a discharge from lo and a charge from hi leave it,
// the same steps 0.005 inside do not.
void check_window(const rint_battery& pack, double lo, double hi) {
  CHECK(leaves_window(pack, lo, 1000.0));
  CHECK_FALSE(leaves_window(pack, lo + 0.005, 1000.0));
  CHECK(leaves_window(pack, hi, -1000.0));
  CHECK_FALSE(leaves_window(pack, hi - 0.005, -1000.0));
}

// The Saft 6 Ah module's nominal voltage, which its file does not give: the
// OCV at SoC 0.5 and 25 °C, between the 25 °C row's 10.554 V (SoC 0.4) and
// 10.848 V (SoC 0.6) of data/batteries/advisor_ess_li7_saft_6ah_liion.json.
constexpr double saft_module_V = 0.5 * (10.554 + 10.848);  // 10.701 V
}  // namespace

// ---------------------------------------------------------------------------
// Which reference engine map a spec gets
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: a spark-ignition engine at 69 kW/L gets the naturally aspirated GM 2.5 L map") {
  // 138 kW / 2.0 L = 69 kW/L, not above boosted_kW_per_L (70): the GM 2.5 L.
  // Its file: displacement 2.5 L, full load peaking at 246.48 N·m, peak power
  // 135.9 kW at 628.3 rad/s (6000 rpm). Built: torque × 2.0 / 2.5 = 0.8
  // (197.2 N·m; the Ford's 491.9 × 2.0 / 2.7 would be 364.4), speed ×
  // 138 / (135.9 × 0.8) = 1.269, so peak power at 628.3 × 1.269 rad/s.
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "na69", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 138, "displacement_L": 2.0})")),
                                        data_dir);
  const auto& e = std::get<conventional_car<6>>(b.powertrain).drive().engine.data();
  const double k_t = 2.0 / gm.displacement_L, k_w = 138000.0 / (peak_of(gm).power_W * k_t);
  CHECK(gm.displacement_L == 2.5);
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(gm.max_torque_Nm.maxCoeff() * 0.8));
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(197.186).epsilon(1e-4));
  CHECK(peak_of(e).speed_rad_s == doctest::Approx(peak_of(gm).speed_rad_s * k_w));
  CHECK(peak_of(e).power_W == doctest::Approx(138000.0));
  CHECK(mentions(b, "engine: reference map maps/epa_alpha_gm_2p5_ecotec_lcv.json (for spark_ignition engines)"));
}

TEST_CASE("builder rules: a spark-ignition engine at exactly 70 kW/L is not boosted") {
  // boosted_kW_per_L: boosted strictly above 70 kW/L; 140 kW / 2.0 L = 70.0
  // (exact in binary) stays on the GM map: torque × 2.0 / 2.5.
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "na70", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 140, "displacement_L": 2.0})")),
                                        data_dir);
  const auto& e = std::get<conventional_car<6>>(b.powertrain).drive().engine.data();
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(gm.max_torque_Nm.maxCoeff() * 0.8));
  CHECK(e.id == gm.id);
}

TEST_CASE("builder rules: a spark-ignition engine at 71 kW/L gets the boosted Ford 2.7 L EcoBoost map") {
  // 142 kW / 2.0 L = 71 kW/L > 70: the Ford 2.7 L. Its file: displacement
  // 2.7 L, full load peaking at 491.93 N·m, peak power 233.3 kW at 575.6
  // rad/s (5497 rpm). Built: torque × 2.0 / 2.7 = 0.7407 (364.4 N·m), speed
  // × 142 / (233.3 × 0.7407) = 0.8218, so the speed axis ends at 575.6 ×
  // 0.8218 = 473.1 rad/s.
  const auto ford = engine_file("epa_alpha_ford_2p7_ecoboost.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "t71", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 142, "displacement_L": 2.0})")),
                                        data_dir);
  const auto& engine = std::get<conventional_car<6>>(b.powertrain).drive().engine;
  const auto& e = engine.data();
  const double k_t = 2.0 / 2.7, k_w = 142000.0 / (peak_of(ford).power_W * k_t);
  CHECK(ford.displacement_L == 2.7);
  CHECK(e.id == ford.id);
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(ford.max_torque_Nm.maxCoeff() * k_t));
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(364.391).epsilon(1e-4));
  CHECK(engine.max_speed() == doctest::Approx(top_of(ford) * k_w));
  CHECK(peak_of(e).power_W == doctest::Approx(142000.0));
  CHECK(mentions(b, "(for boosted spark_ignition engines, above 70 kW/L)"));
}

TEST_CASE("builder rules: a spark-ignition engine without a displacement is never boosted") {
  // 250 kW with no displacement: the boosted test needs a displacement, so
  // the GM map, torque (and fuel rate) × 250 / 135.9 at its own speeds; the
  // displacement follows at constant BMEP, 2.5 L × the same factor.
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "big", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 250})")),
                                        data_dir);
  const auto& engine = std::get<conventional_car<6>>(b.powertrain).drive().engine;
  const auto& e = engine.data();
  const double k = 250000.0 / peak_of(gm).power_W;  // 1.839
  CHECK(e.id == gm.id);
  CHECK(engine.max_speed() == doctest::Approx(top_of(gm)));
  CHECK(units::to_rpm(engine.max_speed()) == doctest::Approx(6000.0).epsilon(1e-4));
  CHECK(peak_of(e).speed_rad_s == doctest::Approx(peak_of(gm).speed_rad_s));
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(gm.max_torque_Nm.maxCoeff() * k));
  CHECK(e.displacement_L == doctest::Approx(2.5 * k));
  // Fuel rate × k at every node: the efficiency at a scaled point is the source's.
  const Eigen::Index i = e.torque_Nm.size() / 2, j = e.speed_rad_s.size() / 2;
  CHECK(e.torque_Nm[i] == doctest::Approx(gm.torque_Nm[i] * k));
  CHECK(e.fuel_rate_g_per_s(i, j) == doctest::Approx(gm.fuel_rate_g_per_s(i, j) * k));
  CHECK(mentions(b, "(for spark_ignition engines)"));
}

TEST_CASE("builder rules: an atkinson engine gets the Mazda 2.0 L map with its fuel scaled to a 0.40 peak") {
  // The Mazda SKYACTIV-G file: 2.0 L, peak power 103.6 kW at 576.0 rad/s
  // (5500 rpm), top speed the same. 80 kW without displacement: torque ×
  // 80 / 103.6 at its speeds; then the fuel rate × (its peak efficiency,
  // 0.370, scanned here from the file) / atkinson_peak_efficiency (0.40).
  const auto mazda = engine_file("epa_alpha_mazda_2p0_skyactiv_g.json");
  const double peak_ref = scanned_peak_brake_efficiency(mazda);
  CHECK(peak_ref == doctest::Approx(0.3703).epsilon(2e-3));  // the file's derived_peak_brake_efficiency
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "atk", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& engine = std::get<parallel_car<6>>(b.powertrain).drive().engine;
  const auto& e = engine.data();
  const double k_t = 80000.0 / peak_of(mazda).power_W;
  CHECK(e.id == mazda.id);
  CHECK(units::to_rpm(engine.max_speed()) == doctest::Approx(5500.0).epsilon(1e-4));
  CHECK(e.max_torque_Nm.maxCoeff() == doctest::Approx(mazda.max_torque_Nm.maxCoeff() * k_t));
  const Eigen::Index i = e.torque_Nm.size() / 2, j = e.speed_rad_s.size() / 2;
  CHECK(e.fuel_rate_g_per_s(i, j) == doctest::Approx(mazda.fuel_rate_g_per_s(i, j) * k_t * peak_ref / 0.40));
  CHECK(scanned_peak_brake_efficiency(e) == doctest::Approx(0.40).epsilon(1e-6));
  CHECK(mentions(b, "(for atkinson engines)"));
}

TEST_CASE("builder rules: a spark-ignition engine keeps its reference map's efficiency") {
  // The fuel scaling to 0.40 is for the Atkinson map only: a scaled GM map
  // peaks where the GM file does (scaling keeps the efficiency at scaled points).
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "si", "architecture": "parallel_hybrid",
      "engine": {"type": "spark_ignition", "rated_power_kW": 90}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& e = std::get<parallel_car<6>>(b.powertrain).drive().engine.data();
  CHECK(scanned_peak_brake_efficiency(e) == doctest::Approx(scanned_peak_brake_efficiency(gm)).epsilon(1e-9));
  CHECK_FALSE(mentions(b, "for a peak brake efficiency"));
}

TEST_CASE("builder rules: a diesel without displacement gets the VW 1.9 L TDI at its own speeds") {
  // The TDI file: peak power 66.8 kW at 418.9 rad/s (4000 rpm), speed axis
  // to 471.2 rad/s (4500 rpm). 100 kW: torque × 100 / 66.8 = 1.497.
  const auto tdi = engine_file("advisor_fc_ci67_vw_1p9_tdi.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "dsl", "architecture": "conventional",
      "engine": {"type": "diesel", "rated_power_kW": 100})")),
                                        data_dir);
  const auto& engine = std::get<conventional_car<6>>(b.powertrain).drive().engine;
  const double k = 100000.0 / peak_of(tdi).power_W;
  CHECK(engine.data().id == tdi.id);
  CHECK(units::to_rpm(engine.max_speed()) == doctest::Approx(4500.0).epsilon(1e-4));
  CHECK(units::to_rpm(peak_of(engine.data()).speed_rad_s) == doctest::Approx(4000.0).epsilon(1e-4));
  CHECK(engine.data().max_torque_Nm.maxCoeff() == doctest::Approx(tdi.max_torque_Nm.maxCoeff() * k));
  CHECK(mentions(b, "(for diesel engines)"));
}

TEST_CASE("builder rules: an explicit engine.map is used, its idle kept and no Atkinson fuel scaling") {
  // engine.map = the Prius 1.5 L: its file's speed axis ends at 418.9 rad/s
  // (4000 rpm), its idle is 125.66 rad/s (1200 rpm), peak power 42.7 kW.
  // 50 kW, no displacement: torque × 50 / 42.7 at its speeds.
  const auto prius = engine_file("advisor_fc_prius_jpn_1p5.json");
  REQUIRE(prius.idle_speed_rad_s);
  CHECK(*prius.idle_speed_rad_s == doctest::Approx(1200.0 * rad_s_per_rpm));
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "map", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 50, "map": "advisor_fc_prius_jpn_1p5.json"})")),
                                        data_dir);
  const auto& engine = std::get<conventional_car<6>>(b.powertrain).drive().engine;
  CHECK(engine.data().id == prius.id);
  CHECK(units::to_rpm(engine.max_speed()) == doctest::Approx(4000.0).epsilon(1e-4));
  CHECK(engine.data().max_torque_Nm.maxCoeff() ==
        doctest::Approx(prius.max_torque_Nm.maxCoeff() * 50000.0 / peak_of(prius).power_W));
  CHECK(engine.idle_speed() == doctest::Approx(1200.0 * rad_s_per_rpm));
  CHECK(mentions(b, "engine: idle speed 1200 rpm from the map"));
  CHECK_FALSE(mentions(b, "engine: reference map"));

  // An Atkinson engine on an explicit map keeps the map's efficiency: the
  // scaling to 0.40 stands in for a current engine only where the reference map does.
  const auto mazda = engine_file("epa_alpha_mazda_2p0_skyactiv_g.json");
  const built_vehicle a = build_vehicle(spec_of(car(R"("id": "amap", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80, "map": "epa_alpha_mazda_2p0_skyactiv_g.json"},
      "motor": {"rated_power_kW": 40}, "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& ea = std::get<parallel_car<6>>(a.powertrain).drive().engine.data();
  CHECK(scanned_peak_brake_efficiency(ea) == doctest::Approx(scanned_peak_brake_efficiency(mazda)).epsilon(1e-9));
  CHECK_FALSE(mentions(a, "for a peak brake efficiency"));
}

// ---------------------------------------------------------------------------
// Engine scaling
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: with a displacement the torque follows it and the speed axis stretches to the rating") {
  // GM map, 2.0 L, 100 kW (50 kW/L): torque × 2.0 / 2.5 = 0.8; speed ×
  // 100 / (135.9 × 0.8) = 0.9196; the fuel rate at a node × 0.8 × 0.9196
  // (power × both, efficiency kept); the speed axis and the curve's speeds × 0.9196.
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "disp", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100, "displacement_L": 2.0})")),
                                        data_dir);
  const auto& e = std::get<conventional_car<6>>(b.powertrain).drive().engine.data();
  const double k_t = 0.8, k_w = 100000.0 / (peak_of(gm).power_W * k_t);
  CHECK(k_w == doctest::Approx(0.9196).epsilon(1e-3));
  CHECK(e.displacement_L == doctest::Approx(2.0));
  CHECK(top_of(e) == doctest::Approx(top_of(gm) * k_w));
  CHECK(e.curve_speed_rad_s[1] == doctest::Approx(gm.curve_speed_rad_s[1] * k_w));
  CHECK(e.torque_Nm[e.torque_Nm.size() - 1] == doctest::Approx(gm.torque_Nm[gm.torque_Nm.size() - 1] * k_t));
  const Eigen::Index i = e.torque_Nm.size() / 2, j = e.speed_rad_s.size() / 2;
  CHECK(e.fuel_rate_g_per_s(i, j) == doctest::Approx(gm.fuel_rate_g_per_s(i, j) * k_t * k_w));
  CHECK(peak_of(e).power_W == doctest::Approx(100000.0));
  CHECK(mentions(b, "speed x0.92"));
}

TEST_CASE("builder rules: the speed stretch is bounded to 0.5 to 2") {
  // GM map at 2.0 L: k_w = P / (135.93 kW × 0.8) = P / 108.74 kW, so 0.5 at
  // 54.37 kW: 53 kW needs 0.487 (rejected), 56 kW 0.515 (built).
  auto si = [](double kW, double L) {
    return spec_of(car(R"("id": "b", "architecture": "conventional", "engine": {"type": "spark_ignition",
        "rated_power_kW": )" + std::to_string(kW) + R"(, "displacement_L": )" + std::to_string(L) + "}"));
  };
  CHECK_THROWS_WITH_AS((void)build_vehicle(si(53.0, 2.0), data_dir), doctest::Contains("(outside 0.5 to 2)"),
                       data_error);
  CHECK_NOTHROW((void)build_vehicle(si(56.0, 2.0), data_dir));
  // Ford map (boosted) at 1.0 L: k_w = P / (233.28 kW / 2.7) = P / 86.40 kW,
  // so 2 at 172.8 kW: 170 kW needs 1.968 (built), 176 kW 2.037 (rejected).
  CHECK_NOTHROW((void)build_vehicle(si(170.0, 1.0), data_dir));
  CHECK_THROWS_WITH_AS((void)build_vehicle(si(176.0, 1.0), data_dir), doctest::Contains("(outside 0.5 to 2)"),
                       data_error);
}

TEST_CASE("builder rules: a diesel with a displacement raises its BMEP at the TDI's speeds, bounded to 0.5 to 3") {
  // scale_bmep: at each curve node the full load becomes k·(T + T_f) − T_f
  // with T_f the closed-throttle (friction) torque, negated, both first
  // scaled to the displacement (× 3.0 / 1.9). P(k), the largest such power
  // over the nodes, is computed here from the TDI file; a spec rated P(k)
  // needs the factor k.
  const auto tdi = engine_file("advisor_fc_ci67_vw_1p9_tdi.json");
  const double kd = 3.0 / tdi.displacement_L;
  REQUIRE(tdi.closed_throttle_torque_Nm.size() == tdi.curve_speed_rad_s.size());
  auto full_load = [&](double k, Eigen::Index c) {
    const double t = tdi.max_torque_Nm[c] * kd, t_f = -tdi.closed_throttle_torque_Nm[c] * kd;
    return k * (t + t_f) - t_f;
  };
  auto power_at = [&](double k) {
    double best = 0.0;
    for (Eigen::Index c = 0; c < tdi.curve_speed_rad_s.size(); ++c)
      best = std::max(best, full_load(k, c) * tdi.curve_speed_rad_s[c]);
    return best;
  };
  auto diesel = [](double W) {
    std::ostringstream os;
    os << std::setprecision(17) << W / 1000.0;
    return spec_of(car(R"("id": "d", "architecture": "conventional", "engine": {"type": "diesel",
        "rated_power_kW": )" + os.str() + R"(, "displacement_L": 3.0})"));
  };
  // k = 2.5: built, each node's full load as the formula, speeds the TDI's.
  const built_vehicle b = build_vehicle(diesel(power_at(2.5)), data_dir);
  const auto& engine = std::get<conventional_car<6>>(b.powertrain).drive().engine;
  CHECK(engine.max_speed() == doctest::Approx(top_of(tdi)));
  for (Eigen::Index c = 0; c < tdi.curve_speed_rad_s.size(); ++c)
    CHECK(engine.data().max_torque_Nm[c] == doctest::Approx(full_load(2.5, c)).epsilon(1e-6));
  CHECK(engine.data().displacement_L == doctest::Approx(3.0));
  // The bounds: 0.5 and 3.
  CHECK_NOTHROW((void)build_vehicle(diesel(power_at(2.9)), data_dir));
  CHECK_THROWS_WITH_AS((void)build_vehicle(diesel(power_at(3.1)), data_dir), doctest::Contains("(outside 0.5 to 3)"),
                       data_error);
  CHECK_NOTHROW((void)build_vehicle(diesel(power_at(0.55)), data_dir));
  CHECK_THROWS_WITH_AS((void)build_vehicle(diesel(power_at(0.45)), data_dir), doctest::Contains("(outside 0.5 to 3)"),
                       data_error);
}

// ---------------------------------------------------------------------------
// Idle speed
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: the spec's idle_rpm is the engine's idle speed in rad/s") {
  // 650 rpm × 2π / 60 = 68.068 rad/s, whatever the speed stretch (GM map at
  // 2.0 L, 100 kW: speed × 0.92) and whatever the map gives (the Prius map's
  // 1200 rpm); no idle assumption then.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "idle", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100, "displacement_L": 2.0, "idle_rpm": 650})")),
                                        data_dir);
  CHECK(std::get<conventional_car<6>>(b.powertrain).drive().engine.idle_speed() == doctest::Approx(68.0678).epsilon(1e-5));
  CHECK_FALSE(mentions(b, "idle speed"));
  const built_vehicle p = build_vehicle(spec_of(car(R"("id": "idle2", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 50, "map": "advisor_fc_prius_jpn_1p5.json",
                 "idle_rpm": 700})")),
                                        data_dir);
  CHECK(std::get<conventional_car<6>>(p.powertrain).drive().engine.idle_speed() ==
        doctest::Approx(700.0 * rad_s_per_rpm));
  CHECK_FALSE(mentions(p, "idle speed"));
  // In a parallel hybrid as well.
  const built_vehicle h = build_vehicle(spec_of(car(R"("id": "idle3", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80, "idle_rpm": 1000}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  CHECK(std::get<parallel_car<6>>(h.powertrain).drive().engine.idle_speed() ==
        doctest::Approx(1000.0 * rad_s_per_rpm));
}

TEST_CASE("builder rules: without idle_rpm the idle is 800 rpm, or the map's stretched with its speeds") {
  // The GM map has no idle: 800 rpm = 83.776 rad/s.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "i800", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100, "displacement_L": 2.0})")),
                                        data_dir);
  CHECK(std::get<conventional_car<6>>(b.powertrain).drive().engine.idle_speed() == doctest::Approx(83.7758).epsilon(1e-5));
  CHECK(mentions(b, "engine: idle speed 800 rpm (not in the spec or the map)"));
  // The Prius map at 1.5 L (its own displacement: torque × 1) and 50 kW:
  // speed × 50 / 42.71 = 1.1706, its 1200 rpm idle with it (1404.7 rpm).
  const auto prius = engine_file("advisor_fc_prius_jpn_1p5.json");
  const built_vehicle p = build_vehicle(spec_of(car(R"("id": "imap", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 50, "displacement_L": 1.5,
                 "map": "advisor_fc_prius_jpn_1p5.json"})")),
                                        data_dir);
  const double k_w = 50000.0 / peak_of(prius).power_W;
  CHECK(std::get<conventional_car<6>>(p.powertrain).drive().engine.idle_speed() ==
        doctest::Approx(1200.0 * rad_s_per_rpm * k_w));
  CHECK(mentions(p, "from the map"));
}

// ---------------------------------------------------------------------------
// Motors
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: a reference motor map keeps its top speed and reaches 0.95 peak efficiency") {
  // UQM PowerPhase 100: speed axis to 460.8 rad/s (4400 rpm), table peak
  // 0.94 (its file's peak_efficiency_in_table). No max_speed_rpm: top speed
  // the map's; losses scaled so the machine peaks at machine_peak_efficiency 0.95.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "ev", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 120}, "battery": {"energy_kWh": 50})")),
                                        data_dir);
  const auto& m = std::get<electric_car>(b.powertrain).drive().machine;
  CHECK(units::to_rpm(m.max_speed()) == doctest::Approx(4400.0).epsilon(1e-6));
  CHECK(sampled_peak_power(m) == doctest::Approx(120000.0).epsilon(2e-3));
  CHECK(scanned_peak_efficiency(m) == doctest::Approx(0.95).epsilon(0.003));
  CHECK(mentions(b, "top speed 4400 rpm as the map's"));
  CHECK(mentions(b, "motor: reference map"));
}

TEST_CASE("builder rules: an explicit motor.map is scaled to the rating but keeps its losses") {
  // The same UQM file named in the spec: no loss scaling, so the machine
  // peaks at its table's 0.94; max_speed_rpm 9000 honoured (942.5 rad/s).
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "evm", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 120, "max_speed_rpm": 9000, "map": "advisor_mc_pm100_uqm_powerphase100.json"},
      "battery": {"energy_kWh": 50})")),
                                        data_dir);
  const auto& m = std::get<electric_car>(b.powertrain).drive().machine;
  CHECK(m.max_speed() == doctest::Approx(9000.0 * rad_s_per_rpm));
  CHECK(sampled_peak_power(m) == doctest::Approx(120000.0).epsilon(2e-3));
  CHECK(scanned_peak_efficiency(m) == doctest::Approx(0.94).epsilon(0.003));
  CHECK(scanned_peak_efficiency(m) < 0.945);
  CHECK_FALSE(mentions(b, "motor: reference map"));
  CHECK_FALSE(mentions(b, "as the map's"));
  CHECK_FALSE(mentions(b, "losses x"));
}

TEST_CASE("builder rules: a parallel hybrid's motor ratio is motor top speed over engine top speed") {
  // max_speed_rpm 12000; the Mazda map's top speed is 5500 rpm:
  // motor_ratio = 12000 / 5500 = 2.1818. The motor's peak power is the rated 40 kW.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "ph", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40, "max_speed_rpm": 12000},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& car_ = std::get<parallel_car<6>>(b.powertrain);
  const auto& motor = car_.shaft_part<2>();  // gearbox, launch clutch, the motor on the shaft
  CHECK(motor.machine.max_speed() == doctest::Approx(12000.0 * rad_s_per_rpm));
  CHECK(sampled_peak_power(motor.machine) == doctest::Approx(40000.0).epsilon(2e-3));
  CHECK(motor.ratio == doctest::Approx(12000.0 / 5500.0).epsilon(1e-5));
  // The engine's overspeed in the shift schedule: its map's top, 5500 rpm.
  CHECK(car_.shaft_part<0>().shift.overspeed_rpm == doctest::Approx(5500.0).epsilon(1e-5));
}

// ---------------------------------------------------------------------------
// Battery packs
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: a hybrid pack by default: 200 V, window 0.4 to 0.8, power motor / 0.9") {
  // 200 V / 10.701 V = 18.69, rounded to 19 modules (203.32 V); 1.5 kWh /
  // 203.32 V = 7.378 Ah; Rint limit at mid-window SoC 0.6 = 40 kW / 0.9 =
  // 44.44 kW. Regeneration limit min(motor 40 kW, no pack rating) = 40 kW.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "hp", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& h = std::get<parallel_car<6>>(b.powertrain);
  const auto& pack = h.battery();
  CHECK(pack.nominal_voltage() == doctest::Approx(19.0 * saft_module_V));
  CHECK(pack.capacity_Ah() * pack.nominal_voltage() == doctest::Approx(1500.0));
  CHECK(pack.max_discharge_W(battery_state{0.6}) == doctest::Approx(40000.0 / 0.9));
  check_window(pack, 0.4, 0.8);
  CHECK(h.wheels().regen_limit_W == doctest::Approx(40000.0));
  // SoC correction from the middle and 3/4 of the window: 0.6 and 0.7; the run starts at the middle.
  CHECK(b.soc_start_a == doctest::Approx(0.6));
  CHECK(b.soc_start_b == doctest::Approx(0.7));
  CHECK(h.parameters().initial_soc == doctest::Approx(0.6));
  CHECK(mentions(b, "battery: nominal voltage 200 V (not in the spec)"));
  CHECK(mentions(b, "battery: SoC window 0.4-0.8 (neither end in the spec)"));
  CHECK(mentions(b, "(motor rated power / 0.9: no battery.max_power_kW)"));
}

TEST_CASE("builder rules: a hybrid pack as the spec gives it, and the regeneration limit is the smaller power") {
  // 300 V / 10.701 V = 28.03 → 28 modules (299.63 V); window 0.3-0.9, middle
  // 0.6: the Rint limit there is the given 30 kW; regeneration min(40, 30) = 30 kW.
  // SoC correction from 0.3 + 0.5·0.6 = 0.6 and 0.3 + 0.75·0.6 = 0.75.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "hg", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 2.0, "nominal_voltage_V": 300, "max_power_kW": 30, "soc_min": 0.3, "soc_max": 0.9})")),
                                        data_dir);
  const auto& h = std::get<parallel_car<6>>(b.powertrain);
  CHECK(h.battery().nominal_voltage() == doctest::Approx(28.0 * saft_module_V));
  CHECK(h.battery().capacity_Ah() * h.battery().nominal_voltage() == doctest::Approx(2000.0));
  CHECK(h.battery().max_discharge_W(battery_state{0.6}) == doctest::Approx(30000.0));
  check_window(h.battery(), 0.3, 0.9);
  CHECK(h.wheels().regen_limit_W == doctest::Approx(30000.0));
  CHECK(b.soc_start_a == doctest::Approx(0.6));
  CHECK(b.soc_start_b == doctest::Approx(0.75));
  CHECK(h.controller().soc_target == doctest::Approx(0.6));
  CHECK_FALSE(mentions(b, "battery: nominal voltage"));
  CHECK_FALSE(mentions(b, "battery: SoC window"));
  CHECK(mentions(b, "(battery.max_power_kW)"));
  // A pack rated above the motor: the motor's 40 kW limits regeneration.
  const built_vehicle big = build_vehicle(spec_of(car(R"("id": "hb", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 2.0, "max_power_kW": 80})")),
                                          data_dir);
  CHECK(std::get<parallel_car<6>>(big.powertrain).wheels().regen_limit_W == doctest::Approx(40000.0));
  CHECK(std::get<parallel_car<6>>(big.powertrain).battery().max_discharge_W(battery_state{0.6}) ==
        doctest::Approx(80000.0));
}

TEST_CASE("builder rules: a power split's SoC correction starts at the middle and 3/4 of its window") {
  // Window 0.5-0.7: 0.5 + 0.5·0.2 = 0.6 and 0.5 + 0.75·0.2 = 0.65, the run
  // from the middle. Its pack by default 200 V: 19 modules.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "ps", "architecture": "power_split",
      "engine": {"type": "atkinson", "rated_power_kW": 72}, "motor": {"rated_power_kW": 60},
      "battery": {"energy_kWh": 1.3, "soc_min": 0.5, "soc_max": 0.7})")),
                                        data_dir);
  const auto& ps = std::get<power_split_car>(b.powertrain);
  CHECK(b.soc_start_a == doctest::Approx(0.6));
  CHECK(b.soc_start_b == doctest::Approx(0.65));
  CHECK(ps.parameters().initial_soc == doctest::Approx(0.6));
  CHECK(ps.battery().nominal_voltage() == doctest::Approx(19.0 * saft_module_V));
  check_window(ps.battery(), 0.5, 0.7);
  CHECK(mentions(b, "final drive: efficiency 0.97 (planetary lossless)"));
}

TEST_CASE("builder rules: an EV pack by default: 350 V, window 0 to 1, charger 0.9, each cycle from mid-window") {
  // 350 V / 10.701 V = 32.71 → 33 modules (353.13 V); window 0-1, middle 0.5:
  // Rint limit there 100 kW / 0.9 = 111.1 kW; regeneration the motor's 100 kW.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "evd", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})")),
                                        data_dir);
  const auto& ev = std::get<electric_car>(b.powertrain);
  CHECK(ev.battery().nominal_voltage() == doctest::Approx(33.0 * saft_module_V));
  CHECK(ev.battery().capacity_Ah() * ev.battery().nominal_voltage() == doctest::Approx(40000.0));
  CHECK(ev.battery().max_discharge_W(battery_state{0.5}) == doctest::Approx(100000.0 / 0.9));
  CHECK(ev.wheels().regen_limit_W == doctest::Approx(100000.0));
  CHECK(ev.parameters().initial_soc == doctest::Approx(0.5));
  CHECK(b.charger_efficiency == doctest::Approx(0.9));
  CHECK(mentions(b, "battery: nominal voltage 350 V (not in the spec)"));
  CHECK(mentions(b, "battery: SoC window 0-1 (neither end in the spec)"));
  CHECK(mentions(b, "battery: charger efficiency 0.9 (wall to battery)"));
  // One end given, soc_min 0.2: window 0.2-1, the cycle from 0.6; pack
  // rated 60 kW, below the motor: regeneration 60 kW.
  const built_vehicle one = build_vehicle(spec_of(car(R"("id": "ev1", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40, "soc_min": 0.2, "max_power_kW": 60})")),
                                          data_dir);
  const auto& ev1 = std::get<electric_car>(one.powertrain);
  CHECK(ev1.parameters().initial_soc == doctest::Approx(0.6));
  CHECK(ev1.wheels().regen_limit_W == doctest::Approx(60000.0));
  CHECK(ev1.battery().max_discharge_W(battery_state{0.6}) == doctest::Approx(60000.0));
  check_window(ev1.battery(), 0.2, 1.0 - 1e-9);
  CHECK(mentions(one, "battery: SoC window 0.2-1 (one end in the spec)"));
}

// ---------------------------------------------------------------------------
// Final drive
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: a built conventional car's final drive is lossless on one axle, 0.98 on two") {
  // driveline_for with the drag and mesh model (CO2MPAS's constants): the
  // final drive 1.0 with one driven axle, 0.98 with two; a given value wins.
  auto conventional = [](bool awd, const char* fd) {
    vehicle_spec s = spec_of(car(std::string(R"("id": "fd", "architecture": "conventional",
        "engine": {"type": "spark_ignition", "rated_power_kW": 120})") + fd));
    s.final_drive.all_wheel_drive = awd;
    return s;
  };
  const built_vehicle one = build_vehicle(conventional(false, ""), data_dir);
  const built_vehicle two = build_vehicle(conventional(true, ""), data_dir);
  const built_vehicle given = build_vehicle(conventional(true, R"(, "final_drive": {"efficiency": 0.96})"), data_dir);
  CHECK(std::get<conventional_car<6>>(one.powertrain).shaft_part<0>().gearbox.final_drive_efficiency == 1.0);
  CHECK(std::get<conventional_car<6>>(two.powertrain).shaft_part<0>().gearbox.final_drive_efficiency == 0.98);
  CHECK(std::get<conventional_car<6>>(given.powertrain).shaft_part<0>().gearbox.final_drive_efficiency == 0.96);
  CHECK(mentions(two, "final drive: efficiency 0.98 (two driven axles, CO2MPAS)"));
  CHECK_FALSE(mentions(given, "final drive: efficiency"));
}

TEST_CASE("builder rules: an EV gets a 0.97 final drive whatever the axles") {
  // Outside the drag and mesh model (an EV's single reduction at a fixed
  // efficiency) the default is 0.97, one axle or two.
  for (const bool awd : {false, true}) {
    vehicle_spec e = spec_of(car(R"("id": "efd", "architecture": "battery_electric",
        "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})"));
    e.final_drive.all_wheel_drive = awd;
    const built_vehicle be = build_vehicle(e, data_dir);
    CHECK(std::get<electric_car>(be.powertrain).shaft_part<0>().gearbox.final_drive_efficiency == 0.97);
    CHECK(mentions(be, "final drive: efficiency 0.97"));
  }
}

TEST_CASE("builder rules: a fast car's top gear is an overdrive, 2000 rpm at 100 km/h") {
  // Generic manual, top gear 0.78. 100 km/h on 0.3 m wheels: 27.778 / 0.3 =
  // 92.593 rad/s; 2000 rpm = 209.44 rad/s; final drive 209.44 / 92.593 /
  // 0.78 = 2.9000.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "od", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 120}, "gearbox": {"type": "manual"})")),
                                        data_dir);
  const auto& gb = std::get<conventional_car<5>>(b.powertrain).shaft_part<0>().gearbox;
  CHECK(gb.final_drive_ratio == doctest::Approx(2.9).epsilon(1e-4));
  // A parallel hybrid too (generic automatic, top gear 0.69): 209.44 / 92.593 / 0.69 = 3.2782.
  const built_vehicle h = build_vehicle(spec_of(car(R"("id": "odh", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  CHECK(std::get<parallel_car<6>>(h.powertrain).shaft_part<0>().gearbox.final_drive_ratio ==
        doctest::Approx(3.2782).epsilon(1e-4));
}

TEST_CASE("builder rules: a slow manual car's top gear reaches peak-power speed at its top speed") {
  // 25 kW: top speed below 150 km/h (builder_test). The estimate's power is
  // rated × the manual's generic gear efficiency 0.97 × the lossless final
  // drive; top gear 0.78 turns the GM map's peak-power speed (6000 rpm) there.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "slow", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 25}, "gearbox": {"type": "manual"})")),
                                        data_dir);
  const auto& c = std::get<conventional_car<5>>(b.powertrain);
  const double v = top_speed_mps(c.body(), 25000.0 * 0.97 * 1.0);
  CHECK(v < 150.0 * mps_per_kmh);
  CHECK(c.shaft_part<0>().gearbox.final_drive_ratio ==
        doctest::Approx(6000.0 * rad_s_per_rpm / (v / 0.3) / 0.78).epsilon(1e-4));
}

TEST_CASE("builder rules: an EV's final drive puts the motor's top speed at its top speed, capped at 180 km/h") {
  // Single speed 1.0, gear and final drive 0.97 each. 30 kW: top speed at
  // 30 kW × 0.97 × 0.97 (below 180 km/h); UQM top speed 4400 rpm = 460.77 rad/s.
  const built_vehicle slow = build_vehicle(spec_of(car(R"("id": "evs", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 30}, "battery": {"energy_kWh": 20})")),
                                           data_dir);
  const auto& s = std::get<electric_car>(slow.powertrain);
  const double v = top_speed_mps(s.body(), 30000.0 * 0.97 * 0.97);
  CHECK(v < 50.0);
  CHECK(s.shaft_part<0>().gearbox.final_drive_ratio ==
        doctest::Approx(4400.0 * rad_s_per_rpm / (v / 0.3)).epsilon(1e-5));
  // 200 kW could pass 180 km/h = 50 m/s: capped, 460.77 / (50 / 0.3) = 2.7646.
  const built_vehicle fast = build_vehicle(spec_of(car(R"("id": "evf", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 200}, "battery": {"energy_kWh": 80})")),
                                           data_dir);
  CHECK(std::get<electric_car>(fast.powertrain).shaft_part<0>().gearbox.final_drive_ratio ==
        doctest::Approx(2.7646).epsilon(1e-4));
  CHECK(mentions(fast, "(speed cap)"));
  // A given ratio is used as it is.
  const built_vehicle given = build_vehicle(spec_of(car(R"("id": "evg", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40}, "final_drive": {"ratio": 9.1})")),
                                            data_dir);
  CHECK(std::get<electric_car>(given.powertrain).shaft_part<0>().gearbox.final_drive_ratio == 9.1);
  CHECK_FALSE(mentions(given, "final drive: ratio"));
}

// ---------------------------------------------------------------------------
// Gear sets, converter, gearbox losses
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: generic gear sets by gearbox kind") {
  // generic_ratios: manual 3.45 1.94 1.29 0.97 0.78; automatic 4.15 2.37 1.56
  // 1.16 0.86 0.69; cvt [2.8, 0.4]; an EV's single reduction 1.0 at 0.97.
  const built_vehicle m = build_vehicle(spec_of(car(R"("id": "gm", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100}, "gearbox": {"type": "manual"})")),
                                        data_dir);
  const std::array<double, 5> manual{3.45, 1.94, 1.29, 0.97, 0.78};
  CHECK(std::get<conventional_car<5>>(m.powertrain).shaft_part<0>().gearbox.ratio == manual);
  CHECK(mentions(m, "gearbox: generic manual ratios 3.45, 1.94, 1.29, 0.97, 0.78"));
  const built_vehicle a = build_vehicle(spec_of(car(R"("id": "ga", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100})")),
                                        data_dir);
  const std::array<double, 6> automatic{4.15, 2.37, 1.56, 1.16, 0.86, 0.69};
  CHECK(std::get<conventional_car<6>>(a.powertrain).shaft_part<0>().gearbox.ratio == automatic);
  CHECK(mentions(a, "gearbox: automatic (type not in the spec)"));
  const built_vehicle c = build_vehicle(spec_of(car(R"("id": "gc", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100}, "gearbox": {"type": "cvt"})")),
                                        data_dir);
  REQUIRE(std::holds_alternative<cvt_car>(c.powertrain));
  const auto& cvt = std::get<cvt_car>(c.powertrain);
  CHECK(cvt.shaft_part<0>().cvt.parameters().ratio_max == 2.8);
  CHECK(cvt.shaft_part<0>().cvt.parameters().ratio_min == 0.4);
  // Overdrive final drive for the CVT's 0.4: 209.44 / 92.593 / 0.4 = 5.6549; a converter (automatics and CVTs).
  CHECK(cvt.shaft_part<0>().cvt.parameters().final_drive_ratio == doctest::Approx(5.6549).epsilon(1e-4));
  CHECK(mentions(c, "torque converter: K at stall"));
  // Its variator's losses: CO2MPAS's constants without a converter (which
  // CO2MPAS applies to CVTs), behind the lossless final drive of one axle.
  const double tc = cvt.drive().engine.data().max_torque_Nm.maxCoeff();
  CHECK(cvt.shaft_part<0>().cvt.parameters().efficiency == doctest::Approx(0.98951775 * 1.0));
  CHECK(cvt.shaft_part<0>().cvt.parameters().spin_Nm_per_rpm == doctest::Approx(2.4526e-06 * tc + 5.15957e-05));
  const built_vehicle e = build_vehicle(spec_of(car(R"("id": "ge", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})")),
                                        data_dir);
  const auto& g1 = std::get<electric_car>(e.powertrain).shaft_part<0>().gearbox;
  CHECK(g1.ratio[0] == 1.0);
  CHECK(g1.efficiency_intercept[0] == 0.97);
  CHECK(g1.efficiency_slope[0] == 0.0);
  CHECK(mentions(e, "gearbox: efficiency 0.97 in every gear"));
  CHECK_FALSE(mentions(e, "gearbox: generic"));
}

TEST_CASE("builder rules: a manual has no converter and CO2MPAS's losses without one, an automatic with one") {
  // co2mpas_gearbox_losses (data/transmissions/automatic_transmission_facts.json):
  // spin 0.0043233434·T + 0.298236141 N·m either way; per rpm 2.4526e-6·T +
  // 5.15957e-5 without a converter (mesh 0.98951775), + 1.547871e-4 with
  // one (mesh 0.97936885), T the engine's peak torque.
  const built_vehicle m = build_vehicle(spec_of(car(R"("id": "cm", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100}, "gearbox": {"type": "manual"})")),
                                        data_dir);
  const auto& mc = std::get<conventional_car<5>>(m.powertrain);
  const double t = mc.drive().engine.data().max_torque_Nm.maxCoeff();
  CHECK_FALSE(mc.shaft_part<0>().converter.has_value());
  CHECK(mc.shaft_part<0>().gearbox.spin_Nm == doctest::Approx(0.0043233434 * t + 0.298236141));
  CHECK(mc.shaft_part<0>().gearbox.spin_Nm_per_rpm == doctest::Approx(2.4526e-06 * t + 5.15957e-05));
  CHECK(mc.shaft_part<0>().gearbox.mesh_efficiency == doctest::Approx(0.98951775));
  CHECK_FALSE(mentions(m, "torque converter: K at stall"));
  CHECK(mentions(m, "without a torque converter"));
  const built_vehicle a = build_vehicle(spec_of(car(R"("id": "ca", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100}, "gearbox": {"type": "automatic"})")),
                                        data_dir);
  const auto& ac = std::get<conventional_car<6>>(a.powertrain);
  const double ta = ac.drive().engine.data().max_torque_Nm.maxCoeff();
  REQUIRE(ac.shaft_part<0>().converter.has_value());
  CHECK(ac.shaft_part<0>().gearbox.spin_Nm_per_rpm == doctest::Approx(2.4526e-06 * ta + 0.0001547871));
  // The generic converter: CO2MPAS's torque ratio, 1.9 at stall falling
  // linearly to 1 at ν = 0.87 (at ν = 0.4: 1.9 − 0.9·0.4/0.87 = 1.48621), 1 beyond.
  const auto& tc = *ac.shaft_part<0>().converter;
  for (std::size_t k = 0; k < tc.speed_ratio.size(); ++k) {
    const double nu = tc.speed_ratio[k];
    CHECK(tc.torque_ratio[k] == doctest::Approx(nu < 0.87 ? 1.9 - 0.9 * nu / 0.87 : 1.0));
  }
  CHECK(tc.speed_ratio[4] == 0.4);
  CHECK(tc.torque_ratio[4] == doctest::Approx(1.48621).epsilon(1e-5));
  CHECK(tc.capacity.front() == 1.0);
  CHECK(tc.capacity.back() == 0.0);
  // A parallel hybrid's box: no converter (its clutch launches), CO2MPAS's constants without one.
  const built_vehicle h = build_vehicle(spec_of(car(R"("id": "ch", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const auto& hc = std::get<parallel_car<6>>(h.powertrain);
  const double th = hc.drive().engine.data().max_torque_Nm.maxCoeff();
  CHECK(hc.shaft_part<0>().gearbox.spin_Nm_per_rpm == doctest::Approx(2.4526e-06 * th + 5.15957e-05));
  CHECK(hc.shaft_part<0>().gearbox.mesh_efficiency == doctest::Approx(0.98951775));
}

// ---------------------------------------------------------------------------
// Shift schedule
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: the upshift speed is the top gear's engine speed at 72.2 km/h, at least 1200 rpm") {
  // Generic manual, top gear 0.78, on 0.3 m wheels; 72.2 km/h = 20.056 m/s,
  // wheel 66.852 rad/s.
  auto manual = [](double fd) {
    return build_vehicle(spec_of(car(R"("id": "sh", "architecture": "conventional",
        "engine": {"type": "spark_ignition", "rated_power_kW": 100, "displacement_L": 2.0},
        "gearbox": {"type": "manual"}, "final_drive": {"ratio": )" + std::to_string(fd) + "}")),
                         data_dir);
  };
  // Short, 4.5: engine 66.852 × 4.5 × 0.78 = 234.65 rad/s = 2240.8 rpm.
  const built_vehicle s = manual(4.5);
  const auto& ss = std::get<conventional_car<5>>(s.powertrain).shaft_part<0>().shift;
  CHECK(ss.up_rpm == doctest::Approx(72.2 * mps_per_kmh / 0.3 * 4.5 * 0.78 / rad_s_per_rpm));
  CHECK(ss.up_rpm == doctest::Approx(2240.8).epsilon(1e-4));
  CHECK(ss.down_rpm == 1100.0);
  // Overspeed: the map's top speed, GM 6000 rpm × the stretch 100 / (135.9 × 0.8) = 0.9196: 5518 rpm.
  const auto gm = engine_file("epa_alpha_gm_2p5_ecotec_lcv.json");
  CHECK(ss.overspeed_rpm == doctest::Approx(6000.0 * 100000.0 / (peak_of(gm).power_W * 0.8)).epsilon(1e-4));
  // Tall, 2.2: 66.852 × 2.2 × 0.78 = 114.72 rad/s = 1095.5 rpm, below ALPHA's 1200.
  const built_vehicle t = manual(2.2);
  const auto& ts = std::get<conventional_car<5>>(t.powertrain).shaft_part<0>().shift;
  CHECK(ts.up_rpm == 1200.0);
  CHECK(ts.down_rpm == 1100.0);
}

// ---------------------------------------------------------------------------
// Warm-up and accessories
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: the warm-up is 60 kJ/K per litre, 30 % of the fuel heat, 1 bar cold, 3600 s to cool") {
  // 2.0 L: 120 kJ/K, displacement 0.002 m³.
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "wu", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100, "displacement_L": 2.0})")),
                                        data_dir);
  const auto& w = std::get<conventional_car<6>>(b.powertrain).drive().cold_start;
  CHECK(w.heat_capacity_J_per_K == doctest::Approx(120000.0));
  CHECK(w.heat_fraction == 0.3);
  CHECK(w.cold_fmep_Pa == doctest::Approx(1.0e5));
  CHECK(w.displacement_m3 == doctest::Approx(0.002));
  CHECK(w.cool_time_s == 3600.0);
  CHECK(mentions(b, "warm-up: 120 kJ/K from 25 to 90 C on 30 % of the fuel heat; cold friction 1 bar at ambient"));
  // A parallel hybrid's Mazda engine at 80 kW: displacement 2.0 × 80 / 103.6 L.
  const auto mazda = engine_file("epa_alpha_mazda_2p0_skyactiv_g.json");
  const built_vehicle h = build_vehicle(spec_of(car(R"("id": "wuh", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                        data_dir);
  const double d = 2.0 * 80000.0 / peak_of(mazda).power_W;
  const auto& wh = std::get<parallel_car<6>>(h.powertrain).drive().cold_start;
  CHECK(wh.heat_capacity_J_per_K == doctest::Approx(60e3 * d));
  CHECK(wh.displacement_m3 == doctest::Approx(d * 1e-3));
}

TEST_CASE("builder rules: accessories 0.5 kW unless given, on an EV's bus as on a car's crankshaft") {
  const built_vehicle d = build_vehicle(spec_of(car(R"("id": "acc", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})")),
                                        data_dir);
  CHECK(std::get<electric_car>(d.powertrain).bus_part<0>().power_W == 500.0);
  const built_vehicle g = build_vehicle(spec_of(car(R"("id": "acc2", "architecture": "battery_electric",
      "accessory_kW": 1.2, "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})")),
                                        data_dir);
  CHECK(std::get<electric_car>(g.powertrain).bus_part<0>().power_W == doctest::Approx(1200.0));
  CHECK(mentions(d, "accessories: 0.5 kW (not in the spec)"));
  CHECK_FALSE(mentions(g, "accessories:"));
}

// ---------------------------------------------------------------------------
// Assumptions: present exactly when the spec leaves the value out
// ---------------------------------------------------------------------------

TEST_CASE("builder rules: a conventional car's defaults are noted exactly when the spec leaves them out") {
  const built_vehicle bare = build_vehicle(spec_of(car(R"("id": "a0", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100})")),
                                           data_dir);
  const built_vehicle full = build_vehicle(spec_of(car(R"("id": "a1", "architecture": "conventional",
      "accessory_kW": 0.4,
      "engine": {"type": "spark_ignition", "rated_power_kW": 50, "idle_rpm": 750, "map": "advisor_fc_prius_jpn_1p5.json"},
      "gearbox": {"type": "automatic", "ratios": [4.0, 2.4, 1.5, 1.1, 0.9, 0.7], "efficiency": 0.95},
      "final_drive": {"ratio": 3.7, "efficiency": 0.97})")),
                                           data_dir);
  for (const char* what : {"accessories:", "engine: reference map", "engine: idle speed", "(type not in the spec)",
                           "gearbox: generic", "final drive: efficiency", "final drive: ratio", "gearbox: drag"}) {
    CAPTURE(what);
    CHECK(mentions(bare, what));
    CHECK_FALSE(mentions(full, what));
  }
  CHECK(mentions(full, "gearbox: efficiency 0.95 in every gear as given, no drag"));
  CHECK_FALSE(mentions(bare, "as given"));
}

TEST_CASE("builder rules: an EV's defaults are noted exactly when the spec leaves them out") {
  const built_vehicle bare = build_vehicle(spec_of(car(R"("id": "e0", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 100}, "battery": {"energy_kWh": 40})")),
                                           data_dir);
  const built_vehicle full = build_vehicle(spec_of(car(R"("id": "e1", "architecture": "battery_electric",
      "accessory_kW": 0.4,
      "motor": {"rated_power_kW": 100, "max_speed_rpm": 9000, "map": "advisor_mc_pm100_uqm_powerphase100.json"},
      "battery": {"energy_kWh": 40, "nominal_voltage_V": 360, "max_power_kW": 120, "soc_min": 0.05, "soc_max": 0.95,
                  "charger_efficiency": 0.88},
      "gearbox": {"type": "single_speed", "efficiency": 0.96}, "final_drive": {"ratio": 9.0, "efficiency": 0.97})")),
                                           data_dir);
  for (const char* what : {"accessories:", "motor: reference map", "as the map's", "battery: nominal voltage",
                           "battery: SoC window", "no battery.max_power_kW", "charger efficiency 0.9",
                           "(type not in the spec)", "gearbox: efficiency", "final drive: efficiency",
                           "final drive: ratio"}) {
    CAPTURE(what);
    CHECK(mentions(bare, what));
    CHECK_FALSE(mentions(full, what));
  }
  CHECK(std::get<electric_car>(full.powertrain).shaft_part<0>().gearbox.efficiency_intercept[0] == 0.96);
  CHECK(full.charger_efficiency == 0.88);
}

TEST_CASE("builder rules: a parallel hybrid's defaults are noted exactly when the spec leaves them out") {
  const built_vehicle bare = build_vehicle(spec_of(car(R"("id": "h0", "architecture": "parallel_hybrid",
      "engine": {"type": "atkinson", "rated_power_kW": 80}, "motor": {"rated_power_kW": 40},
      "battery": {"energy_kWh": 1.5})")),
                                           data_dir);
  const built_vehicle full = build_vehicle(spec_of(car(R"("id": "h1", "architecture": "parallel_hybrid",
      "accessory_kW": 0.4,
      "engine": {"type": "atkinson", "rated_power_kW": 80, "idle_rpm": 900, "map": "epa_alpha_mazda_2p0_skyactiv_g.json"},
      "motor": {"rated_power_kW": 40, "max_speed_rpm": 10000, "map": "advisor_mc_pm100_uqm_powerphase100.json"},
      "battery": {"energy_kWh": 1.5, "nominal_voltage_V": 250, "max_power_kW": 45, "soc_min": 0.35, "soc_max": 0.85},
      "gearbox": {"type": "automatic", "ratios": [4.0, 2.4, 1.5, 1.1, 0.9, 0.7], "efficiency": 0.95},
      "final_drive": {"ratio": 3.7, "efficiency": 0.97})")),
                                           data_dir);
  for (const char* what : {"accessories:", "engine: reference map", "engine: idle speed", "motor: reference map",
                           "as the map's", "battery: nominal voltage", "battery: SoC window",
                           "no battery.max_power_kW", "(type not in the spec)", "gearbox: generic",
                           "final drive: efficiency", "final drive: ratio"}) {
    CAPTURE(what);
    CHECK(mentions(bare, what));
    CHECK_FALSE(mentions(full, what));
  }
}

// ---------------------------------------------------------------------------
// The assumptions log: records, rendered to the assumption list
// ---------------------------------------------------------------------------

namespace {
// The record of `field`; fails the test if there is not exactly one.
const assumption& record_of(const built_vehicle& b, const std::string& field) {
  const auto n = std::count_if(b.log.records.begin(), b.log.records.end(),
                               [&](const assumption& a) { return a.field == field; });
  REQUIRE_MESSAGE(n == 1, field);
  return *std::find_if(b.log.records.begin(), b.log.records.end(),
                       [&](const assumption& a) { return a.field == field; });
}
}  // namespace

TEST_CASE("builder rules: an assumption's text is its words, value, unit and rule, joined as it says") {
  using join = assumption::join;
  CHECK(to_text({.field = "accessory_kW", .what = "accessories:", .value = 0.5, .unit = "kW",
                 .rule = "not in the spec"}) == "accessories: 0.5 kW (not in the spec)");
  CHECK(to_text({.field = "f", .what = "speed", .value = 6000.4, .unit = "rpm", .rule = "from the map",
                 .rule_join = join::space}) == "speed 6000 rpm from the map");
  CHECK(to_text({.field = "f", .what = "module", .value = 10.7012, .unit = "V", .rule = "derived",
                 .rule_join = join::comma}) == "module 10.7 V, derived");
  CHECK(to_text({.field = "f", .what = "torque scaled", .value = assumption::factor{1.23456}, .rule = "to 2 L",
                 .rule_join = join::space}) == "torque scaled x1.23 to 2 L");
  CHECK(to_text({.field = "f", .what = "gearbox:", .value = "manual", .rule = "type not in the spec"}) ==
        "gearbox: manual (type not in the spec)");
  CHECK(to_text({.field = "f", .what = "at rest decoupled", .rule = "neutral idle"}) ==
        "at rest decoupled (neutral idle)");
  CHECK(to_text({.field = "f", .what = "final drive: efficiency", .value = 0.97}) == "final drive: efficiency 0.97");
}

TEST_CASE("builder rules: the assumption list is the text of the log's records, which keep the values") {
  const built_vehicle b = build_vehicle(spec_of(car(R"("id": "log", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 100})")),
                                        data_dir);
  REQUIRE(b.log.records.size() == b.assumptions.size());
  CHECK(to_text(b.log) == b.assumptions);
  const assumption& acc = record_of(b, "accessory_kW");
  CHECK(std::get<double>(acc.value) == 0.5);
  CHECK(acc.unit == "kW");
  CHECK(acc.rule == "not in the spec");
  CHECK(std::get<std::string>(record_of(b, "gearbox.type").value) == "automatic");
  // The final drive's record holds the built ratio itself, not its 3 digits.
  const auto& gb = std::get<conventional_car<6>>(b.powertrain).shaft_part<0>().gearbox;
  CHECK(std::get<double>(record_of(b, "final_drive.ratio").value) == gb.final_drive_ratio);
  CHECK(std::get<double>(record_of(b, "final_drive.efficiency").value) == gb.final_drive_efficiency);
  // The GM map scaled by power: torque × 100 kW / its peak power.
  const double k = 100e3 / peak_of(engine_file("epa_alpha_gm_2p5_ecotec_lcv.json")).power_W;
  CHECK(std::get<assumption::factor>(record_of(b, "engine.scaling").value).k == doctest::Approx(k));
  // A spec that gives a value leaves no record of it.
  const built_vehicle g = build_vehicle(spec_of(car(R"("id": "log2", "architecture": "conventional",
      "accessory_kW": 0.4, "engine": {"type": "spark_ignition", "rated_power_kW": 100})")),
                                        data_dir);
  CHECK(std::none_of(g.log.records.begin(), g.log.records.end(),
                     [](const assumption& a) { return a.field == "accessory_kW"; }));
}
