// Unit tests for vehicle/builder.hpp: the powertrain a spec builds has the
// rated powers and energies the spec asks for, and every value the spec
// leaves out appears as an assumption.
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/io/json_data.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/builder.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

using namespace hevsim;
using namespace hevsim::vehicle;

namespace {
const std::string data_dir = std::string(HEVSIM_TEST_DATA_DIR) + "/../../data";

vehicle_spec spec_of(const char* text) { return io::parse_vehicle(nlohmann::json::parse(text), "test.json"); }

const char* base = R"("test_mass_kg": 1400, "wheel_radius_m": 0.3,
  "road_load": {"drag_coefficient": 0.3, "frontal_area_m2": 2.2, "rolling_coefficient": 0.009})";

std::string with_base(const std::string& rest) { return "{" + std::string(base) + ", " + rest + "}"; }

bool mentions(const built_vehicle& b, const std::string& what) {
  return std::any_of(b.assumptions.begin(), b.assumptions.end(),
                     [&](const std::string& a) { return a.find(what) != std::string::npos; });
}

// Largest full-load power at the curve's nodes of a map file, and its speed (computed here, not by the builder).
std::pair<double, double> reference_peak(const std::string& file) {
  const auto d = io::load_engine_map(data_dir + "/maps/" + file);
  std::pair<double, double> best{0, 0};
  for (Eigen::Index k = 0; k < d.curve_speed_rad_s.size(); ++k)
    best =
        std::max(best, std::pair<double, double>{d.max_torque_Nm[k] * d.curve_speed_rad_s[k], d.curve_speed_rad_s[k]});
  return best;
}
}  // namespace

TEST_CASE("builder: a conventional car gets the rated power and a generic 6-speed automatic") {
  const auto s = spec_of(with_base(R"("id": "c", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 120})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<conventional_car<6>>(b.powertrain));
  const auto& car = std::get<conventional_car<6>>(b.powertrain);
  const auto [p_ref, w_peak] = reference_peak("epa_alpha_gm_2p5_ecotec_lcv.json");
  CHECK(car.drive().engine.max_torque(w_peak) * w_peak == doctest::Approx(120000.0));
  CHECK(car.drive().accessory_W == 500.0);
  CHECK(mentions(b, "accessories: 0.5 kW"));
  CHECK(mentions(b, "generic automatic ratios"));
  CHECK(mentions(b, "idle speed 800 rpm"));
  CHECK(mentions(b, "final drive: efficiency 1 (one driven axle, CO2MPAS)"));
  // An automatic: the converter sized so that the stalled converter absorbs
  // peak torque at 3030 rpm, the box's drag from CO2MPAS's constants for it.
  const auto& box = car.shaft_part<0>();
  const double t_max = car.drive().engine.data().max_torque_Nm.maxCoeff();
  REQUIRE(box.converter.has_value());
  CHECK(box.converter->k_stall_rpm_per_sqrt_Nm * std::sqrt(t_max) == doctest::Approx(3030.0));
  CHECK(box.gearbox.spin_Nm == doctest::Approx(0.0043233434 * t_max + 0.298236141));
  CHECK(box.gearbox.mesh_efficiency == doctest::Approx(0.97936885));
  CHECK(box.idle_rad_s == 0.0);  // decoupled at standstill
  // Warm-up: 60 kJ/K per litre of the scaled engine's displacement.
  CHECK(car.drive().cold_start.heat_capacity_J_per_K ==
        doctest::Approx(60e3 * car.drive().engine.data().displacement_L));
  CHECK(car.drive().fuel_cut_min_rad_s == doctest::Approx(1200.0 * units::rpm));
  CHECK(mentions(b, "torque converter: K at stall"));
  // Its top speed at 120 kW (P·η = F(V)·V) is far above 150 km/h, so top gear
  // is an overdrive: 2000 rpm at 100 km/h, wheel speed (100 / 3.6) / 0.3 m.
  CHECK(top_speed_mps(car.body(), 120000.0 * 0.94) > 150.0 / 3.6);
  CHECK(car.shaft_part<0>().gearbox.input_speed(6, 100.0 / 3.6 / 0.3) == doctest::Approx(2000.0 * units::rpm));
  CHECK(mentions(b, "overdrive top gear"));
  // Its schedule takes top gear from 72.2 km/h: the top gear's engine speed
  // there, 2000 rpm × 72.2 / 100 = 1444 rpm, is the least speed after an
  // upshift (above ALPHA's 1200 rpm floor); downshifts stay at 1100 rpm.
  CHECK(box.shift.up_rpm == doctest::Approx(1444.0));
  CHECK(box.shift.down_rpm == 1100.0);
  CHECK(mentions(b, "top gear from 72.2 km/h"));
}

TEST_CASE("builder: a conventional car geared tall keeps ALPHA's 1200 rpm as its least upshift speed") {
  // Final drive 2.0 and the generic automatic's top gear 0.69: at 72.2 km/h the
  // wheel turns 20.056 / 0.3 = 66.85 rad/s, the engine 66.85 × 2.0 × 0.69 =
  // 92.25 rad/s = 881 rpm, below the floor.
  const auto s = spec_of(with_base(R"("id": "t", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 120}, "final_drive": {"ratio": 2.0})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<conventional_car<6>>(b.powertrain));
  const auto& box = std::get<conventional_car<6>>(b.powertrain).shaft_part<0>();
  CHECK(box.gearbox.input_speed(6, 72.2 / 3.6 / 0.3) == doctest::Approx(881.0 * units::rpm).epsilon(1e-3));
  CHECK(box.shift.up_rpm == 1200.0);
  CHECK(box.shift.down_rpm == 1100.0);
}

TEST_CASE("builder: an engine vehicle slower than 150 km/h has top gear geared for its top speed") {
  // 25 kW: at 150 km/h (41.7 m/s) the road load alone takes about 34 kW
  // (drag 0.5 · 1.2 · 0.66 m² · 41.7² = 687 N, rolling 124 N), so the top
  // speed is below 150 km/h.
  const auto s = spec_of(with_base(R"("id": "s", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 25})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  const auto& car = std::get<conventional_car<6>>(b.powertrain);
  const auto [p_ref, w_peak] = reference_peak("epa_alpha_gm_2p5_ecotec_lcv.json");
  const double v_top = top_speed_mps(car.body(), 25000.0 * 0.94);  // the estimate's 0.94, a lossless final drive
  CHECK(v_top < 150.0 / 3.6);
  // Top gear (0.69) turns the peak-power speed at that top speed.
  CHECK(car.shaft_part<0>().gearbox.input_speed(6, v_top / 0.3) == doctest::Approx(w_peak));
}

TEST_CASE("builder: a power split gets a 30/78 planetary and control scaled to the engine and SoC window") {
  const auto s = spec_of(with_base(R"("id": "p", "architecture": "power_split",
      "engine": {"type": "atkinson", "rated_power_kW": 72}, "motor": {"rated_power_kW": 60},
      "battery": {"energy_kWh": 1.3, "soc_min": 0.4, "soc_max": 0.8}, "final_drive": {"efficiency": 0.95})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<power_split_car>(b.powertrain));
  const auto& car = std::get<power_split_car>(b.powertrain);
  const auto& split = car.drive();
  const auto& fd = car.shaft_part<0>();
  CHECK(split.planetary.sun_teeth == 30);
  CHECK(split.planetary.ring_teeth == 78);
  CHECK(fd.efficiency == 0.95);
  // MG2: the Prius MG2 map (top speed 6000 rpm) at 60 kW; final drive puts
  // 6000 rpm at the top speed 72 kW × 0.95 holds, capped at 180 km/h (50 m/s).
  const double v_top = std::min(top_speed_mps(car.body(), 72000.0 * 0.95), 50.0);
  CHECK(split.mg2.max_speed() == doctest::Approx(6000.0 * units::rpm));
  CHECK(fd.ratio * v_top / 0.3 == doctest::Approx(6000.0 * units::rpm));
  // MG1: the Prius MG1 map with torque × (engine torque / Prius engine torque);
  // the engine is the Mazda map scaled to 72 kW at its own speeds (torque ×
  // 72 kW / its peak power), the Prius engine the one MG1 was paired with.
  const auto [p_mazda, w_mazda] = reference_peak("epa_alpha_mazda_2p0_skyactiv_g.json");
  const double t_mazda = io::load_engine_map(data_dir + "/maps/epa_alpha_mazda_2p0_skyactiv_g.json").max_torque_Nm.maxCoeff();
  const double t_prius = io::load_engine_map(data_dir + "/maps/advisor_fc_prius_jpn_1p5.json").max_torque_Nm.maxCoeff();
  const auto mg1_file = io::load_motor_map(data_dir + "/maps/advisor_gc_prius_jpn_mg1.json");
  CHECK(split.mg1.max_torque(100.0) ==
        doctest::Approx(map_motor(mg1_file).max_torque(100.0) * (t_mazda * 72000.0 / p_mazda) / t_prius));
  // Warm-up by the scaled engine's displacement; a lithium-ion pack, its nominal voltage derived.
  CHECK(split.cold_start.heat_capacity_J_per_K == doctest::Approx(60e3 * split.engine.data().displacement_L));
  CHECK(mentions(b, "the OCV at SoC 0.5 and 25 C"));
  // Control: SoC levels at 1/2, 1/8 and 7/8 of the window 0.4-0.8; engine
  // thresholds 1/6 and 1/12 of 72 kW; correction starts at 0.6 and 0.7.
  const auto& ctl = car.controller().rule;
  CHECK(ctl.soc_target == doctest::Approx(0.6));
  CHECK(ctl.soc_low == doctest::Approx(0.45));
  CHECK(ctl.soc_high == doctest::Approx(0.75));
  CHECK(ctl.engine_on_W == doctest::Approx(12000.0));
  CHECK(ctl.engine_off_W == doctest::Approx(6000.0));
  CHECK(b.soc_start_a == doctest::Approx(0.6));
  CHECK(b.soc_start_b == doctest::Approx(0.7));
}

TEST_CASE("builder: a displacement scales torque at constant BMEP and stretches speed to the rated power") {
  const auto s = spec_of(with_base(R"("id": "d", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 110, "displacement_L": 2.0},
      "gearbox": {"type": "manual", "ratios": [3.6, 2.1, 1.4, 1.0, 0.8], "efficiency": 0.97},
      "final_drive": {"ratio": 3.4, "efficiency": 0.98}, "accessory_kW": 0.3)")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<conventional_car<5>>(b.powertrain));
  const auto& car = std::get<conventional_car<5>>(b.powertrain);
  // 55 kW/L: naturally aspirated, the GM 2.5 L map.
  const auto [p_ref, w_peak] = reference_peak("epa_alpha_gm_2p5_ecotec_lcv.json");
  const double d_ref = io::load_engine_map(data_dir + "/maps/epa_alpha_gm_2p5_ecotec_lcv.json").displacement_L;
  const double k_t = 2.0 / d_ref, k_w = 110000.0 / (p_ref * k_t);
  CHECK(car.drive().engine.max_torque(w_peak * k_w) * w_peak * k_w == doctest::Approx(110000.0));
  CHECK(car.shaft_part<0>().gearbox.final_drive_ratio == 3.4);
  CHECK(car.shaft_part<0>().gearbox.final_drive_efficiency == 0.98);
  // The spec's gear efficiency in every gear, no drag; a manual has no converter.
  CHECK(car.shaft_part<0>().gearbox.mesh_efficiency == 0.97);
  CHECK(car.shaft_part<0>().gearbox.spin_Nm == 0.0);
  CHECK(car.shaft_part<0>().gearbox.spin_Nm_per_rpm == 0.0);
  CHECK_FALSE(car.shaft_part<0>().converter.has_value());
  CHECK(mentions(b, "gearbox: efficiency 0.97 in every gear as given, no drag"));
  CHECK(car.drive().accessory_W == doctest::Approx(300.0));
  CHECK_FALSE(mentions(b, "accessories:"));
  CHECK_FALSE(mentions(b, "final drive: ratio"));
}

TEST_CASE("builder: a battery EV gets the rated motor power and pack energy") {
  const auto s = spec_of(with_base(R"("id": "e", "architecture": "battery_electric",
      "motor": {"rated_power_kW": 150, "max_speed_rpm": 10000},
      "battery": {"energy_kWh": 60, "nominal_voltage_V": 360, "charger_efficiency": 0.88})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<electric_car>(b.powertrain));
  const auto& ev = std::get<electric_car>(b.powertrain);
  CHECK(ev.drive().machine.max_speed() == doctest::Approx(10000.0 * units::rpm));
  double peak = 0.0;
  for (double w = 1.0; w <= ev.drive().machine.max_speed(); w += 1.0) peak = std::max(peak, ev.drive().machine.max_torque(w) * w);
  CHECK(peak == doctest::Approx(150000.0).epsilon(1e-3));  // sampled every rad/s
  // The Saft module's nominal voltage is its OCV at SoC 0.5 and 25 C, (10.554 + 10.848)/2 = 10.701 V:
  // 360 V / 10.701 V = 33.6, so 34 modules, 363.83 V; 60 kWh / 363.83 V = 164.91 A·h.
  const double v_module = 0.5 * (10.554 + 10.848);
  CHECK(ev.battery().nominal_voltage() == doctest::Approx(34.0 * v_module));
  CHECK(ev.battery().capacity_Ah() == doctest::Approx(60000.0 / (34.0 * v_module)));
  CHECK(b.charger_efficiency == 0.88);
  CHECK(mentions(b, "SoC window 0-1"));
  // Each label cycle from the middle of the window (J1634's multi-cycle test averages full to empty).
  CHECK(mentions(b, "from the middle of the SoC window (0.5"));
}

TEST_CASE("builder: a parallel hybrid with the EPA A/B/C road load keeps the coefficients") {
  const auto s = spec_of(R"({"id": "h", "architecture": "parallel_hybrid", "test_mass_kg": 1500,
      "wheel_radius_m": 0.31, "road_load": {"A_lbf": 30, "B_lbf_per_mph": 0.2, "C_lbf_per_mph2": 0.018},
      "engine": {"type": "atkinson", "rated_power_kW": 70}, "motor": {"rated_power_kW": 50},
      "battery": {"energy_kWh": 1.3, "soc_min": 0.4, "soc_max": 0.8}})");
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<parallel_car<6>>(b.powertrain));
  const auto& car = std::get<parallel_car<6>>(b.powertrain);
  REQUIRE(car.body().coastdown);
  CHECK(car.body().coastdown->a_N == doctest::Approx(30.0 * 4.4482216152605));
  CHECK(mentions(b, "road load: A/B/C used as given"));
  CHECK(mentions(b, "nominal voltage 200 V"));
  // The efficient manager placed as the power split's: SoC levels at 1/2,
  // 1/8 and 7/8 of the window 0.4-0.8, start and stop at 1/6 and 1/12 of
  // 70 kW; the SoC correction starts at 1/2 and 3/4 of the window.
  const auto& ctl = car.controller();
  CHECK(ctl.soc_target == doctest::Approx(0.6));
  CHECK(ctl.soc_low == doctest::Approx(0.45));
  CHECK(ctl.soc_high == doctest::Approx(0.75));
  CHECK(ctl.engine_on_W == doctest::Approx(70000.0 / 6.0));
  CHECK(ctl.engine_off_W == doctest::Approx(70000.0 / 12.0));
  CHECK(b.soc_start_a == doctest::Approx(0.6));
  CHECK(b.soc_start_b == doctest::Approx(0.7));
}

TEST_CASE("builder: a diesel reaches its rated power by BMEP at the reference map's speeds") {
  const auto s = spec_of(with_base(R"("id": "d", "architecture": "conventional",
      "engine": {"type": "diesel", "rated_power_kW": 194, "displacement_L": 3.0})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  const auto& car = std::get<conventional_car<6>>(b.powertrain);
  const auto& engine = car.drive().engine;
  const auto tdi = io::load_engine_map(data_dir + "/maps/advisor_fc_ci67_vw_1p9_tdi.json");
  // The speeds are the TDI's; the full-load peak, sampled at the curve's nodes, is the rated 194 kW.
  CHECK(engine.max_speed() == doctest::Approx(tdi.speed_rad_s[tdi.speed_rad_s.size() - 1]));
  double peak = 0.0;
  for (Eigen::Index c = 0; c < tdi.curve_speed_rad_s.size(); ++c)
    peak = std::max(peak, engine.max_torque(tdi.curve_speed_rad_s[c]) * tdi.curve_speed_rad_s[c]);
  CHECK(peak == doctest::Approx(194000.0).epsilon(1e-6));
  CHECK(engine.data().displacement_L == doctest::Approx(3.0));
  CHECK(mentions(b, "then BMEP x"));
}

TEST_CASE("builder: reference machines and the Atkinson engine get current peak efficiencies") {
  const auto s = spec_of(with_base(R"("id": "p", "architecture": "power_split",
      "engine": {"type": "atkinson", "rated_power_kW": 72}, "motor": {"rated_power_kW": 60},
      "battery": {"energy_kWh": 1.3})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  const auto& split = std::get<power_split_car>(b.powertrain).drive();
  // The 1997 Prius maps peak at 0.912 (MG2) and 0.8645 (MG1, its efficiency
  // table: the file's own figures); both are brought to 0.95.
  CHECK(peak_efficiency(map_motor(io::load_motor_map(data_dir + "/maps/advisor_mc_prius_jpn_mg2.json"))) ==
        doctest::Approx(0.912).epsilon(1e-3));
  CHECK(peak_efficiency(split.mg2) == doctest::Approx(0.95));
  CHECK(peak_efficiency(split.mg1) == doctest::Approx(0.95));
  // The Mazda map peaks at 0.3703 (its file's derived figure); the built engine at 0.40.
  CHECK(peak_brake_efficiency(split.engine) == doctest::Approx(0.40));
  CHECK(mentions(b, "for a peak brake efficiency of 0.4 (the map's 0.37)"));
  CHECK(mentions(b, "advisor_mc_prius_jpn_mg2: losses x"));
  CHECK(mentions(b, "for a peak efficiency of 0.95 with its inverter (the map's 0.912)"));
}

TEST_CASE("builder: a gear count without a type is a data_error naming the file and field") {
  const auto s = spec_of(with_base(R"("id": "g", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 90},
      "gearbox": {"type": "automatic", "ratios": [5.0, 4.7, 3.1, 2.6, 2.1, 1.7, 1.3, 1.0, 0.8, 0.7, 0.6]})")
                             .c_str());
  CHECK_THROWS_WITH_AS((void)build_vehicle(s, data_dir),
                       doctest::Contains("test.json: field 'gearbox.ratios' has 11 gears"), data_error);
}

TEST_CASE("builder: displacement and rated power that do not fit the map are rejected") {
  const auto s = spec_of(with_base(R"("id": "x", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 400, "displacement_L": 1.0})")
                             .c_str());
  CHECK_THROWS_WITH_AS((void)build_vehicle(s, data_dir), doctest::Contains("engine.displacement_L"), data_error);
}

TEST_CASE("builder: top speed of a pure C V² body is the cube root of P over C") {
  vehicle_body b;
  b.mass_kg = 1000.0;
  b.coastdown = coastdown_coefficients{0.0, 0.0, 0.4};
  // 0.4 V³ = 40 kW → V³ = 100000 → V = 46.4159 m/s
  CHECK(top_speed_mps(b, 40000.0) == doctest::Approx(46.4159).epsilon(1e-5));
}

TEST_CASE("builder: with_built_vehicle hands f the concrete powertrain") {
  const auto s = spec_of(with_base(R"("id": "w", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 90}, "gearbox": {"type": "manual"})")
                             .c_str());
  const int gears = with_built_vehicle(s, data_dir, [](const auto& pt, const built_vehicle& b) {
    CHECK_FALSE(b.assumptions.empty());
    // Every built vehicle is a composition whose first shaft part is its gearbox (or final drive).
    using G = std::decay_t<decltype(pt.template shaft_part<0>())>;
    if constexpr (requires { G{}.gearbox; decltype(G{}.gearbox)::gear_count; })
      return static_cast<int>(decltype(G{}.gearbox)::gear_count);
    else
      return 0;  // power split: no stepped gearbox
  });
  CHECK(gears == 5);  // the generic manual set
}

TEST_CASE("builder: a CVT car spans its given ratios behind a converter, on the engine's best-efficiency line") {
  const auto s = spec_of(with_base(R"("id": "v", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 110, "displacement_L": 2.0},
      "gearbox": {"type": "cvt", "ratios": [2.8, 0.4]}, "final_drive": {"ratio": 5.0})")
                             .c_str());
  const built_vehicle b = build_vehicle(s, data_dir);
  REQUIRE(std::holds_alternative<cvt_car>(b.powertrain));
  const auto& car = std::get<cvt_car>(b.powertrain);
  const auto& cvt = car.shaft_part<0>().cvt.parameters();
  CHECK(cvt.ratio_min == 0.4);
  CHECK(cvt.ratio_max == 2.8);
  CHECK(cvt.final_drive_ratio == 5.0);
  // CO2MPAS's constants for boxes without a converter, which it applies to CVTs.
  const double t_max = car.drive().engine.data().max_torque_Nm.maxCoeff();
  CHECK(cvt.spin_Nm == doctest::Approx(0.0043233434 * t_max + 0.298236141));
  CHECK(cvt.efficiency == doctest::Approx(0.98951775));
  CHECK(car.shaft_part<1>().converter.k_stall_rpm_per_sqrt_Nm * std::sqrt(t_max) == doctest::Approx(3030.0));
  CHECK(car.shaft_part<1>().lockup_min_speed_mps == doctest::Approx(20.0 / 3.6));
  CHECK(mentions(b, "best-efficiency line"));
  // Driving, the ratio never puts the engine below the converter's lock-up
  // speed (1000 rpm), so that the converter can close from 20 km/h.
  CHECK(car.shaft_part<1>().lockup_min_rpm == 1000.0);
  CHECK(car.shaft_part<0>().policy.min_driving_speed() == doctest::Approx(1000.0 * units::rpm));
  // 20 km/h at 1 kW: the line alone would idle along at 800–850 rpm; the floor holds 1000 rpm.
  const double wheel = 20.0 / 3.6 / 0.3;
  const auto c = car.shaft_part<0>().policy.select(car.shaft_part<0>().cvt, wheel, 1000.0);
  CHECK(car.shaft_part<0>().cvt.input_speed(c.ratio, wheel) >= 1000.0 * units::rpm);
  CHECK(car.shaft_part<0>().cvt.input_speed(c.ratio, wheel) == doctest::Approx(1000.0 * units::rpm));
  CHECK(mentions(b, "never below 1000 rpm (the lock-up speed) when driving"));
  // A CVT file must give two ratios, the first larger.
  CHECK_THROWS_WITH_AS(spec_of(with_base(R"("id": "v", "architecture": "conventional",
      "engine": {"type": "spark_ignition", "rated_power_kW": 110},
      "gearbox": {"type": "cvt", "ratios": [0.4, 2.8]})")
                                   .c_str()),
                       doctest::Contains("a cvt gives its lowest and highest ratio"), data_error);
}
