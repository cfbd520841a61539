// The rules that turn spec data into a vehicle_spec, each against a value
// derived by hand or from the unit's definition: the test car list's
// columns (vehicle/test_car.hpp: read_test_cars with and without a
// drive_code column, spec_of, hybrid_spec_of, the generic gear sets) and a
// vehicle file's fields (vehicle/vehicle_json.hpp: every field's key lands in
// the spec in the unit its name says, an absent optional field stays
// absent, a value out of its domain fails naming the field), and the unit
// constants of core/units.hpp these rest on, against their exact
// definitions (international foot and pound of 1959, standard gravity
// 9.80665 m/s^2, the US gallon of 231 cubic inches, the mechanical
// horsepower of 550 ft lbf/s).
#include <doctest/doctest.h>

#include <hevsim/core/error.hpp>
#include <hevsim/core/road_load.hpp>
#include <hevsim/core/units.hpp>
#include <hevsim/io/text_csv.hpp>
#include <hevsim/vehicle/vehicle_json.hpp>
#include <hevsim/vehicle/spec.hpp>
#include <hevsim/vehicle/test_car.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

using namespace hevsim;

namespace {

// Exact definitions (not the library's constants).
constexpr double foot_m = 0.3048;           // international foot, 1959
constexpr double pound_kg = 0.45359237;     // international avoirdupois pound, 1959
constexpr double g_n = 9.80665;             // standard gravity, m/s^2 (CGPM 1901)
constexpr double inch_m = 0.0254;           // international inch
constexpr double mph_mps = 5280.0 * foot_m / 3600.0;            // 0.44704 m/s
constexpr double hp_W = 550.0 * foot_m * pound_kg * g_n;        // 745.69987158227 W
constexpr double rad_s_per_rpm = 2.0 * 3.14159265358979323846 / 60.0;

/// A test car list with a drive_code column (and no measured columns).
const char* header_with_drive =
    "test_vehicle_id,config_number,make,model,fuel,hybrid_type,transmission_code,n_gears,displacement_L,rated_hp,"
    "etw_lb,axle_ratio,n_v_ratio,target_a_lbf,target_b_lbf_per_mph,target_c_lbf_per_mph2,drive_code\n";
/// The same list without it.
const char* header_without_drive =
    "test_vehicle_id,config_number,make,model,fuel,hybrid_type,transmission_code,n_gears,displacement_L,rated_hp,"
    "etw_lb,axle_ratio,n_v_ratio,target_a_lbf,target_b_lbf_per_mph,target_c_lbf_per_mph2\n";

std::vector<vehicle::test_car_row> read(const char* header, const std::string& body) {
  std::istringstream in(std::string(header) + body);
  return vehicle::read_test_cars(io::read_text_csv(in, "cars.csv"));
}

/// A gasoline 6-speed SA sedan: 2.0 L, 200 hp, ETW 3500 lb, axle 3.0, N/V 30
/// rpm/mph, A/B/C 30 / 0.2 / 0.02; fields changed per test.
vehicle::test_car sedan() {
  vehicle::test_car c;
  c.test_vehicle_id = "T1";
  c.config_number = "0";
  c.make = "Make";
  c.model = "Sedan";
  c.file = "cars.csv";
  c.line = 7;
  c.fuel = "gasoline";
  c.transmission_code = "SA";
  c.n_gears = 6;
  c.displacement_L = 2.0;
  c.rated_hp = 200.0;
  c.etw_lb = 3500.0;
  c.axle_ratio = 3.0;
  c.n_v_ratio = 30.0;
  c.a_lbf = 30.0;
  c.b_lbf_per_mph = 0.2;
  c.c_lbf_per_mph2 = 0.02;
  return c;
}

vehicle::test_car hybrid(const char* type, const char* code, std::size_t gears) {
  vehicle::test_car c = sedan();
  c.hybrid_type = type;
  c.transmission_code = code;
  c.n_gears = gears;
  return c;
}

std::string build_error(const vehicle::test_car& c) {
  return hevsim_test::data_error_message([&] { (void)vehicle::spec_of(c); });
}

bool has_note(const vehicle::vehicle_spec& s, const std::string& part) {
  return std::any_of(s.notes.begin(), s.notes.end(),
                     [&](const std::string& n) { return hevsim_test::contains(n, part); });
}

/// r = top ratio · axle · (1 mph in m/s) / (N/V · (1 rpm in rad/s)), from the
/// definitions (not units::).
double radius_of_nv(double top_ratio, double axle, double nv) { return top_ratio * axle * mph_mps / (nv * rad_s_per_rpm); }

/// A parallel hybrid's file with every optional field set, each to a value
/// no other field has.
const char* full_hybrid_json = R"({
  "id": "full", "name": "Full", "architecture": "parallel_hybrid", "test_mass_kg": 1612.5, "wheel_radius_m": 0.317,
  "accessory_kW": 0.45,
  "road_load": {"A_lbf": 25.5, "B_lbf_per_mph": -0.15, "C_lbf_per_mph2": 0.0213},
  "engine": {"type": "atkinson", "rated_power_kW": 91.5, "displacement_L": 1.8, "idle_rpm": 750, "map": "e.csv"},
  "gearbox": {"type": "manual", "ratios": [3.5, 2.0, 1.3, 1.0, 0.8], "efficiency": 0.96},
  "final_drive": {"ratio": 3.9, "efficiency": 0.97},
  "motor": {"rated_power_kW": 33, "max_speed_rpm": 11000, "map": "m.csv"},
  "battery": {"energy_kWh": 1.4, "nominal_voltage_V": 201.6, "max_power_kW": 27.5, "soc_min": 0.2, "soc_max": 0.8,
              "charger_efficiency": 0.9, "module": "cell.csv"}
})";

/// The same hybrid with only the required fields.
const char* bare_hybrid_json = R"({
  "id": "bare", "architecture": "parallel_hybrid", "test_mass_kg": 1600, "wheel_radius_m": 0.32,
  "road_load": {"drag_coefficient": 0.29, "frontal_area_m2": 2.25, "rolling_coefficient": 0.0085},
  "engine": {"type": "spark_ignition", "rated_power_kW": 90},
  "motor": {"rated_power_kW": 30},
  "battery": {"energy_kWh": 1.5}
})";

}  // namespace

// ---------------------------------------------------------------- units

TEST_CASE("spec units: the pound, the mile, the mph and the US gallon are their exact definitions") {
  // 1 lb = 0.45359237 kg exactly (international yard and pound agreement, 1959).
  CHECK(units::lb == pound_kg);
  // 1 mile = 5280 ft x 0.3048 m = 1609.344 m; 1 mph = 1609.344 m / 3600 s = 0.44704 m/s.
  CHECK(units::mile == doctest::Approx(5280.0 * foot_m).epsilon(1e-15));
  CHECK(units::mile == 1609.344);
  CHECK(units::mph == doctest::Approx(units::mile / 3600.0).epsilon(1e-15));
  // 1 US gallon = 231 in^3 = 231 x 0.0254^3 m^3 = 3.785411784e-3 m^3 = 3.785411784 L.
  CHECK(units::us_gallon == doctest::Approx(231.0 * inch_m * inch_m * inch_m * 1000.0).epsilon(1e-15));
  CHECK(units::us_gallon == 3.785411784);
}

TEST_CASE("spec units: the horsepower is 550 ft lbf/s and the lbf is 1 lb under standard gravity") {
  // 1 lbf = 0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N (exact).
  CHECK(pound_kg * g_n == doctest::Approx(4.4482216152605).epsilon(1e-15));
  // road_load's own lbf (from_lbf_mph) is that one: 1 lbf -> 4.4482216152605 N.
  CHECK(coastdown_coefficients::from_lbf_mph(1.0, 0.0, 0.0).a_N == doctest::Approx(pound_kg * g_n).epsilon(1e-15));
  // 1 hp = 550 ft lbf/s = 550 x 0.3048 m x 4.4482216152605 N / s = 167.64 x 4.4482216152605 = 745.69987158227 W
  // (the mechanical horsepower; the metric one, 75 kgf m/s, is 735.49875 W).
  CHECK(units::hp == doctest::Approx(hp_W).epsilon(1e-15));
  CHECK(units::hp == doctest::Approx(745.69987158227).epsilon(1e-13));
}

TEST_CASE("spec units: rpm, kW and kWh") {
  // 1 rev/min = 2 pi rad / 60 s; 3000 rpm = 100 pi rad/s = 314.159265 rad/s.
  CHECK(units::rpm == doctest::Approx(rad_s_per_rpm).epsilon(1e-15));
  CHECK(units::from_rpm(3000.0) == doctest::Approx(314.15926535897932).epsilon(1e-15));
  CHECK(units::to_rpm(100.0 * 3.14159265358979323846) == doctest::Approx(3000.0).epsilon(1e-15));
  // 1 kW = 1000 W; 1 kWh = 1000 W x 3600 s = 3.6e6 J.
  CHECK(units::kW == 1000.0);
  CHECK(units::kWh == 1000.0 * 3600.0);
}

// ---------------------------------------------------------------- read_test_cars

TEST_CASE("spec list: the drive_code column reads F, R, A, 4 and P, one axle for F and R, both for A, 4 and P") {
  // The rule of spec_of's doc comment: final drive on both axles where the drive code is A, 4 or P.
  const auto rows = read(header_with_drive,
                         "T1,0,Make,Front,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,F\n"
                         "T2,0,Make,Rear,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,R\n"
                         "T3,0,Make,Awd,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,A\n"
                         "T4,0,Make,Fwd4,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,4\n"
                         "T5,0,Make,Part,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,P\n");
  REQUIRE(rows.size() == 5);
  const char* codes[] = {"F", "R", "A", "4", "P"};
  const bool awd[] = {false, false, true, true, true};
  for (std::size_t k = 0; k < 5; ++k) {
    INFO("drive code ", codes[k]);
    REQUIRE_MESSAGE(rows[k].car, rows[k].error);
    CHECK(rows[k].car->drive_code == codes[k]);
    CHECK(rows[k].line == k + 2);
    CHECK_FALSE(rows[k].car->ftp_mpg.has_value());  // no measured columns in this list
    const vehicle::vehicle_spec s = vehicle::spec_of(*rows[k].car);
    CHECK(s.final_drive.all_wheel_drive == awd[k]);
    CHECK(*s.final_drive.ratio == 3.0);
  }
}

TEST_CASE("spec list: a bad drive code fails its row naming the column and the value") {
  // "X" and "AWD" are not codes; a blank code is not one either once the column is there.
  const auto rows = read(header_with_drive,
                         "T1,0,Make,Front,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,F\n"
                         "T2,0,Make,Odd,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,X\n"
                         "T3,0,Make,Odd,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,AWD\n"
                         "T4,0,Make,Odd,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02,\n");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].car);
  CHECK_FALSE(rows[1].car);
  CHECK(rows[1].error == "cars.csv: line 3: column 'drive_code' ('X') is not F, R, A, 4 or P");
  CHECK_FALSE(rows[2].car);
  CHECK(hevsim_test::contains(rows[2].error, "column 'drive_code' ('AWD')"));
  CHECK_FALSE(rows[3].car);
  CHECK(hevsim_test::contains(rows[3].error, "line 5: column 'drive_code'"));
  CHECK(rows[1].test_vehicle_id == "T2");  // the failed row keeps its id
}

TEST_CASE("spec list: without a drive_code column every car has one driven axle") {
  const auto rows = read(header_without_drive, "T1,0,Make,Sedan,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02\n");
  REQUIRE(rows.size() == 1);
  REQUIRE(rows[0].car);
  CHECK(rows[0].car->drive_code.empty());
  CHECK_FALSE(vehicle::spec_of(*rows[0].car).final_drive.all_wheel_drive);
}

TEST_CASE("spec list: fuel, hybrid type, gear count and road-load signs are checked per row") {
  // The stated domains of read_test_cars: fuel gasoline/diesel; hybrid blank/MHEV/HEV/PHEV; n_gears a whole
  // number 1..12; A >= 0, C >= 0, B of either sign (a coast-down fit).
  const auto rows = read(header_without_drive,
                         "T1,0,M,a,petrol,,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02\n"
                         "T2,0,M,b,gasoline,FHEV,SA,6,2.0,200,3500,3.0,30,30,0.2,0.02\n"
                         "T3,0,M,c,gasoline,,SA,13,2.0,200,3500,3.0,30,30,0.2,0.02\n"
                         "T4,0,M,d,gasoline,,SA,6.5,2.0,200,3500,3.0,30,30,0.2,0.02\n"
                         "T5,0,M,e,gasoline,,SA,6,2.0,200,3500,3.0,30,-1,0.2,0.02\n"
                         "T6,0,M,f,gasoline,,SA,6,2.0,200,3500,3.0,30,30,0.2,-0.01\n"
                         "T7,0,M,g,diesel,,M,12,2.0,200,3500,3.0,30,0,-0.4,0\n");
  REQUIRE(rows.size() == 7);
  CHECK(hevsim_test::contains(rows[0].error, "column 'fuel' ('petrol')"));
  CHECK(hevsim_test::contains(rows[1].error, "column 'hybrid_type' ('FHEV')"));
  CHECK(hevsim_test::contains(rows[2].error, "column 'n_gears' ('13')"));
  CHECK(hevsim_test::contains(rows[3].error, "column 'n_gears' ('6.5')"));
  CHECK(hevsim_test::contains(rows[4].error, "column 'target_a_lbf' ('-1')"));
  CHECK(hevsim_test::contains(rows[5].error, "column 'target_c_lbf_per_mph2' ('-0.01')"));
  REQUIRE_MESSAGE(rows[6].car, rows[6].error);  // 12 gears, A = C = 0 and a negative B are all in range
  CHECK(rows[6].car->n_gears == 12);
  CHECK(rows[6].car->b_lbf_per_mph == -0.4);
}

// ---------------------------------------------------------------- spec_of

TEST_CASE("spec of a car: test mass, rated power, A/B/C, names and fuel by the stated rules") {
  const vehicle::test_car c = sedan();
  const vehicle::vehicle_spec s = vehicle::spec_of(c);
  CHECK(s.id == "T1/0");
  CHECK(s.name == "Make Sedan");
  CHECK(s.file == "cars.csv: line 7");
  CHECK(s.arch == vehicle::architecture::conventional);
  CHECK(s.notes.empty());
  // ETW 3500 lb x 0.45359237 kg/lb = 1587.573295 kg.
  CHECK(s.test_mass_kg == doctest::Approx(1587.573295).epsilon(1e-14));
  // 200 hp x 745.69987158227 W/hp = 149139.974 W = 149.139974 kW (mechanical hp, derived above).
  REQUIRE(s.engine);
  CHECK(s.engine->rated_power_kW == doctest::Approx(200.0 * hp_W / 1000.0).epsilon(1e-14));
  CHECK(s.engine->rated_power_kW == doctest::Approx(149.139974316454).epsilon(1e-13));
  CHECK(*s.engine->displacement_L == 2.0);
  CHECK(s.engine->kind == vehicle::engine_kind::spark_ignition);
  // The target coefficients carried as given, in lbf, lbf/mph and lbf/mph^2.
  REQUIRE(s.road_load.abc);
  CHECK_FALSE(s.road_load.cd_crr);
  CHECK(s.road_load.abc->a_lbf == 30.0);
  CHECK(s.road_load.abc->b_lbf_per_mph == 0.2);
  CHECK(s.road_load.abc->c_lbf_per_mph2 == 0.02);
  // A diesel row gets the diesel map, whatever its specific power.
  vehicle::test_car d = sedan();
  d.fuel = "diesel";
  CHECK(vehicle::spec_of(d).engine->kind == vehicle::engine_kind::diesel);
}

TEST_CASE("spec of a car: the gearbox kind follows the transmission code, an unknown code fails naming it") {
  // A, SA: automatic (converter); M, AM, AMS: manual-like (no converter); CVT, SCV: cvt.
  struct expect {
    const char* code;
    vehicle::gearbox_kind kind;
  };
  const expect cases[] = {{"A", vehicle::gearbox_kind::automatic}, {"SA", vehicle::gearbox_kind::automatic},
                          {"M", vehicle::gearbox_kind::manual},    {"AM", vehicle::gearbox_kind::manual},
                          {"AMS", vehicle::gearbox_kind::manual},  {"CVT", vehicle::gearbox_kind::cvt},
                          {"SCV", vehicle::gearbox_kind::cvt}};
  for (const expect& e : cases) {
    INFO("code ", e.code);
    vehicle::test_car c = sedan();
    c.transmission_code = e.code;
    const vehicle::vehicle_spec s = vehicle::spec_of(c);
    CHECK(s.gearbox.kind == e.kind);
    CHECK(s.gearbox_given);
    CHECK(s.gearbox.ratios.size() == (e.kind == vehicle::gearbox_kind::cvt ? 2u : 6u));
  }
  for (const char* bad : {"AV", "DCT", "sa", "OT", ""}) {
    INFO("code '", bad, "'");
    vehicle::test_car c = sedan();
    c.transmission_code = bad;
    const std::string m = build_error(c);
    CHECK(hevsim_test::contains(m, "cars.csv: line 7: "));
    CHECK(hevsim_test::contains(m, std::string("transmission_code '") + bad + "'"));
  }
}

TEST_CASE("spec of a car: the CVT spans 0.67 x 7 down to 0.67") {
  // modern_top_gear_ratio 0.67 and modern_cvt_spread 7: {4.69, 0.67}.
  vehicle::test_car c = sedan();
  c.transmission_code = "CVT";
  c.n_gears = 1;
  const vehicle::vehicle_spec s = vehicle::spec_of(c);
  REQUIRE(s.gearbox.ratios.size() == 2);
  CHECK(s.gearbox.ratios[0] == doctest::Approx(4.69).epsilon(1e-14));
  CHECK(s.gearbox.ratios[1] == doctest::Approx(0.67).epsilon(1e-14));
}

TEST_CASE("spec of a car: the wheel radius makes top gear turn the engine at the N/V ratio") {
  // Axle 3.0, N/V 30 rpm/mph, top 0.67: r = 0.67 x 3.0 x 0.44704 / (30 x 2 pi / 60)
  //   = 0.8985504 / pi = 0.28601748 m; for a CVT (same top ratio) the same.
  const vehicle::vehicle_spec s = vehicle::spec_of(sedan());
  CHECK(s.wheel_radius_m == doctest::Approx(0.28601747555).epsilon(1e-10));
  vehicle::test_car cvt = sedan();
  cvt.transmission_code = "SCV";
  cvt.n_gears = 1;
  CHECK(vehicle::spec_of(cvt).wheel_radius_m == doctest::Approx(0.28601747555).epsilon(1e-10));
  // Axle 3.5, N/V 40, 10 gears: 0.67 x 3.5 x 0.44704 / (40 x 2 pi / 60) = 1.0483088 / 4.1887902 = 0.25026529 m.
  vehicle::test_car b = sedan();
  b.axle_ratio = 3.5;
  b.n_v_ratio = 40.0;
  b.n_gears = 10;
  CHECK(vehicle::spec_of(b).wheel_radius_m == doctest::Approx(radius_of_nv(0.67, 3.5, 40.0)).epsilon(1e-12));
  CHECK(vehicle::spec_of(b).wheel_radius_m == doctest::Approx(0.25026529111).epsilon(1e-10));
}

TEST_CASE("spec of a car: a mild hybrid is conventional with a note, a gear count without a set fails") {
  vehicle::test_car m = sedan();
  m.hybrid_type = "MHEV";
  const vehicle::vehicle_spec s = vehicle::spec_of(m);
  CHECK(s.arch == vehicle::architecture::conventional);
  CHECK_FALSE(s.motor);
  CHECK_FALSE(s.battery);
  CHECK(s.engine->kind == vehicle::engine_kind::spark_ignition);  // not turned Atkinson
  CHECK(has_note(s, "MHEV: built as a conventional car"));
  vehicle::test_car three = sedan();
  three.n_gears = 3;
  const std::string e = build_error(three);
  CHECK(hevsim_test::contains(e, "cars.csv: line 7: n_gears 3: no generic gear set for 3 gears"));
}

// ---------------------------------------------------------------- modern_gear_ratios

TEST_CASE("spec gear sets: each count 4 to 10 is geometric from 0.67 x spread to 0.67 with the documented spread") {
  // Spreads of the doc comment: 4 -> 4.0, 5 -> 4.5, 6 -> 6.0, 7 -> 6.0, 8 -> 7.0, 9 -> 9.8, 10 -> 7.3.
  // Gear k (0 = first) = 0.67 x spread^((n-1-k)/(n-1)). A middle gear each:
  //   4: k 1, 0.67 x 4^(2/3)   = 0.67 x 2.5198421 = 1.6882942
  //   5: k 2, 0.67 x 4.5^(1/2) = 0.67 x 2.1213203 = 1.4212846
  //   6: k 2, 0.67 x 6^(3/5)   = 0.67 x 2.9301561 = 1.9632046
  //   7: k 3, 0.67 x 6^(1/2)   = 0.67 x 2.4494897 = 1.6411581
  //   8: k 3, 0.67 x 7^(4/7)   = 0.67 x 3.0402771 = 2.0369856
  //   9: k 4, 0.67 x 9.8^(1/2) = 0.67 x 3.1304952 = 2.0974318
  //  10: k 4, 0.67 x 7.3^(5/9) = 0.67 x 3.0173370 = 2.0216158
  struct expect {
    std::size_t n;
    double spread, mid;
  };
  const expect cases[] = {{4, 4.0, 1.6882942}, {5, 4.5, 1.4212846}, {6, 6.0, 1.9632046}, {7, 6.0, 1.6411581},
                          {8, 7.0, 2.0369856}, {9, 9.8, 2.0974318}, {10, 7.3, 2.0216158}};
  for (const expect& e : cases) {
    INFO(e.n, " gears");
    CHECK(vehicle::modern_gear_spread(e.n) == e.spread);
    const std::vector<double> r = vehicle::modern_gear_ratios(e.n);
    REQUIRE(r.size() == e.n);
    CHECK(r.front() == doctest::Approx(0.67 * e.spread).epsilon(1e-13));
    CHECK(r.back() == doctest::Approx(0.67).epsilon(1e-13));
    CHECK(r[(e.n - 1) / 2] == doctest::Approx(e.mid).epsilon(1e-7));
    const double step = std::pow(e.spread, 1.0 / static_cast<double>(e.n - 1));
    for (std::size_t k = 1; k < e.n; ++k) CHECK(r[k - 1] / r[k] == doctest::Approx(step).epsilon(1e-12));
  }
}

TEST_CASE("spec gear sets: 3 and 11 gears have no set and fail saying so") {
  CHECK(vehicle::modern_gear_spread(3) == 0.0);
  CHECK(vehicle::modern_gear_spread(11) == 0.0);
  CHECK(vehicle::modern_gear_spread(1) == 0.0);
  CHECK(hevsim_test::data_error_message([] { (void)vehicle::modern_gear_ratios(3); }) ==
        "no generic gear set for 3 gears (4 to 10 are known)");
  CHECK(hevsim_test::data_error_message([] { (void)vehicle::modern_gear_ratios(11); }) ==
        "no generic gear set for 11 gears (4 to 10 are known)");
}

// ---------------------------------------------------------------- hybrid_spec_of

TEST_CASE("spec of a hybrid: a CVT code or one gear is a power split with MG2 0.7 x engine, 1.5 kWh, r 0.33 m") {
  // Engine 200 hp = 149.139974 kW: MG2 = 0.7 x 149.139974 = 104.397982 kW.
  const double engine_kW = 200.0 * hp_W / 1000.0;
  for (const vehicle::test_car& c :
       {hybrid("HEV", "CVT", 1), hybrid("HEV", "SCV", 1), hybrid("HEV", "A", 1), hybrid("PHEV", "SA", 1)}) {
    INFO(c.hybrid_type, " ", c.transmission_code, " ", c.n_gears);
    const vehicle::vehicle_spec s = vehicle::spec_of(c);
    CHECK(s.arch == vehicle::architecture::power_split);
    REQUIRE(s.motor);
    CHECK(s.motor->rated_power_kW == doctest::Approx(104.397982021518).epsilon(1e-12));
    CHECK(s.motor->rated_power_kW == doctest::Approx(0.7 * engine_kW).epsilon(1e-14));
    REQUIRE(s.battery);
    CHECK(s.battery->energy_kWh == 1.5);
    CHECK(s.wheel_radius_m == 0.33);  // the list's N/V does not fix a split's engine speed
    CHECK(*s.final_drive.ratio == 3.0);
    CHECK_FALSE(s.gearbox_given);  // the planetary is the transmission
    CHECK(has_note(s, "hybrid: power split"));
    CHECK(s.engine->rated_power_kW == doctest::Approx(engine_kW).epsilon(1e-14));
  }
}

TEST_CASE("spec of a hybrid: on a stepped box a parallel hybrid, motor 0.3 x engine (HEV) or 0.5 x engine (PHEV)") {
  // Engine 149.139974 kW: HEV motor 0.3 x = 44.741992 kW, PHEV 0.5 x = 74.569987 kW; pack 1.5 kWh either way.
  const double engine_kW = 200.0 * hp_W / 1000.0;
  const vehicle::vehicle_spec hev = vehicle::spec_of(hybrid("HEV", "SA", 10));
  CHECK(hev.arch == vehicle::architecture::parallel_hybrid);
  CHECK(hev.motor->rated_power_kW == doctest::Approx(0.3 * engine_kW).epsilon(1e-14));
  CHECK(hev.motor->rated_power_kW == doctest::Approx(44.7419922949363).epsilon(1e-12));
  CHECK(hev.battery->energy_kWh == 1.5);
  CHECK(has_note(hev, "hybrid: parallel"));
  CHECK_FALSE(has_note(hev, "PHEV"));
  const vehicle::vehicle_spec phev = vehicle::spec_of(hybrid("PHEV", "SA", 8));
  CHECK(phev.arch == vehicle::architecture::parallel_hybrid);
  CHECK(phev.motor->rated_power_kW == doctest::Approx(0.5 * engine_kW).epsilon(1e-14));
  CHECK(phev.motor->rated_power_kW == doctest::Approx(74.569987158227).epsilon(1e-12));
  CHECK(phev.battery->energy_kWh == 1.5);
  CHECK(has_note(phev, "PHEV: run charge-sustaining"));
  // A PHEV power split also gets the note (and MG2's 0.7 share, not the parallel 0.5).
  const vehicle::vehicle_spec psplit = vehicle::spec_of(hybrid("PHEV", "CVT", 1));
  CHECK(has_note(psplit, "PHEV: run charge-sustaining"));
  CHECK(psplit.motor->rated_power_kW == doctest::Approx(0.7 * engine_kW).epsilon(1e-14));
}

TEST_CASE("spec of a hybrid: a parallel hybrid's box is the generic set of its kind, the radius from N/V") {
  // A, SA -> automatic; M, AM, AMS -> manual; ratios = modern_gear_ratios(n); radius as for a conventional car:
  // axle 3.0, N/V 30: 0.28601748 m (worked above).
  struct expect {
    const char* code;
    vehicle::gearbox_kind kind;
  };
  const expect cases[] = {{"A", vehicle::gearbox_kind::automatic},
                          {"SA", vehicle::gearbox_kind::automatic},
                          {"M", vehicle::gearbox_kind::manual},
                          {"AM", vehicle::gearbox_kind::manual},
                          {"AMS", vehicle::gearbox_kind::manual}};
  for (const expect& e : cases) {
    INFO("code ", e.code);
    const vehicle::vehicle_spec s = vehicle::spec_of(hybrid("HEV", e.code, 6));
    CHECK(s.arch == vehicle::architecture::parallel_hybrid);
    CHECK(s.gearbox_given);
    CHECK(s.gearbox.kind == e.kind);
    REQUIRE(s.gearbox.ratios.size() == 6);
    CHECK(s.gearbox.ratios.front() == doctest::Approx(0.67 * 6.0).epsilon(1e-13));
    CHECK(s.gearbox.ratios.back() == doctest::Approx(0.67).epsilon(1e-13));
    CHECK(s.wheel_radius_m == doctest::Approx(0.28601747555).epsilon(1e-10));
    CHECK(*s.final_drive.ratio == 3.0);
  }
  // A parallel hybrid with no generic set fails naming the car's file, line and gear count.
  const std::string m = build_error(hybrid("HEV", "SA", 3));
  CHECK(hevsim_test::contains(m, "cars.csv: line 7: n_gears 3: no generic gear set"));
}

TEST_CASE("spec of a hybrid: the engine is Atkinson up to 70 kW/L and stays spark ignition above") {
  // 2.0 L, 187 hp = 187 x 0.745699872 = 139.44588 kW: 69.72 kW/L, not boosted -> Atkinson.
  // 2.0 L, 189 hp = 140.93728 kW: 70.47 kW/L, boosted -> spark ignition. Both for a split and a parallel hybrid.
  for (const char* code : {"CVT", "SA"}) {
    INFO("code ", code);
    vehicle::test_car na = hybrid("HEV", code, std::string(code) == "CVT" ? 1u : 8u);
    na.rated_hp = 187.0;
    vehicle::test_car boosted = na;
    boosted.rated_hp = 189.0;
    CHECK(vehicle::spec_of(na).engine->kind == vehicle::engine_kind::atkinson);
    CHECK(vehicle::spec_of(boosted).engine->kind == vehicle::engine_kind::spark_ignition);
  }
  // The threshold itself is strict: exactly 70 kW/L is not boosted.
  CHECK_FALSE(vehicle::is_boosted(140.0, 2.0));
  CHECK(vehicle::is_boosted(140.2, 2.0));
  // A conventional car keeps spark ignition at any specific power.
  vehicle::test_car conv = sedan();
  conv.rated_hp = 100.0;
  CHECK(vehicle::spec_of(conv).engine->kind == vehicle::engine_kind::spark_ignition);
}

// ---------------------------------------------------------------- vehicle_json

TEST_CASE("spec file: every field lands in the spec in the unit its key names, unconverted") {
  // The spec keeps the file's units (spec.hpp): kg, m, kW, L, rpm, lbf, lbf/mph, lbf/mph^2, kWh, V, SoC fractions.
  const vehicle::vehicle_spec s = io::parse_vehicle(nlohmann::json::parse(full_hybrid_json), "full.json");
  CHECK(s.file == "full.json");
  CHECK(s.name == "Full");
  CHECK(s.arch == vehicle::architecture::parallel_hybrid);
  CHECK(s.test_mass_kg == 1612.5);
  CHECK(s.wheel_radius_m == 0.317);
  CHECK(*s.accessory_kW == 0.45);
  REQUIRE(s.road_load.abc);
  CHECK(s.road_load.abc->a_lbf == 25.5);
  CHECK(s.road_load.abc->b_lbf_per_mph == -0.15);  // a negative B is a legal coast-down fit
  CHECK(s.road_load.abc->c_lbf_per_mph2 == 0.0213);
  REQUIRE(s.engine);
  CHECK(s.engine->kind == vehicle::engine_kind::atkinson);
  CHECK(s.engine->rated_power_kW == 91.5);
  CHECK(*s.engine->displacement_L == 1.8);
  CHECK(*s.engine->idle_rpm == 750.0);  // rpm, not rad/s
  CHECK(*s.engine->map == "e.csv");
  CHECK(s.gearbox.kind == vehicle::gearbox_kind::manual);
  CHECK(s.gearbox.ratios == std::vector<double>{3.5, 2.0, 1.3, 1.0, 0.8});
  CHECK(*s.gearbox.efficiency == 0.96);
  CHECK(*s.final_drive.ratio == 3.9);
  CHECK(*s.final_drive.efficiency == 0.97);
  REQUIRE(s.motor);
  CHECK(s.motor->rated_power_kW == 33.0);
  CHECK(*s.motor->max_speed_rpm == 11000.0);  // rpm, not rad/s
  CHECK(*s.motor->map == "m.csv");
  REQUIRE(s.battery);
  CHECK(s.battery->energy_kWh == 1.4);  // kWh, not J
  CHECK(*s.battery->nominal_voltage_V == 201.6);
  CHECK(*s.battery->max_power_kW == 27.5);
  CHECK(*s.battery->soc_min == 0.2);
  CHECK(*s.battery->soc_max == 0.8);
  CHECK(*s.battery->charger_efficiency == 0.9);
  CHECK(*s.battery->module == "cell.csv");
}

TEST_CASE("spec file: an optional field left out stays absent, for the builder to fill in and note") {
  const vehicle::vehicle_spec s = io::parse_vehicle(nlohmann::json::parse(bare_hybrid_json), "bare.json");
  CHECK(s.name == "bare");
  CHECK_FALSE(s.accessory_kW);
  REQUIRE(s.road_load.cd_crr);
  CHECK_FALSE(s.road_load.abc);
  CHECK(s.road_load.cd_crr->drag_coefficient == 0.29);
  CHECK(s.road_load.cd_crr->frontal_area_m2 == 2.25);
  CHECK(s.road_load.cd_crr->rolling_coefficient == 0.0085);
  CHECK_FALSE(s.engine->displacement_L);
  CHECK_FALSE(s.engine->idle_rpm);
  CHECK_FALSE(s.engine->map);
  CHECK_FALSE(s.gearbox_given);
  CHECK(s.gearbox.ratios.empty());
  CHECK_FALSE(s.gearbox.efficiency);
  CHECK_FALSE(s.final_drive.ratio);
  CHECK_FALSE(s.final_drive.efficiency);
  CHECK_FALSE(s.final_drive.all_wheel_drive);
  CHECK_FALSE(s.motor->max_speed_rpm);
  CHECK_FALSE(s.motor->map);
  CHECK_FALSE(s.battery->nominal_voltage_V);
  CHECK_FALSE(s.battery->max_power_kW);
  CHECK_FALSE(s.battery->soc_min);
  CHECK_FALSE(s.battery->soc_max);
  CHECK_FALSE(s.battery->charger_efficiency);
  CHECK_FALSE(s.battery->module);
  CHECK(s.notes.empty());
}

TEST_CASE("spec file: the domain edges are in: SoC 0 and 1, accessory 0, efficiency 1, A and C 0") {
  // soc_min in [0, 1), soc_max in (0, 1], accessory_kW >= 0, efficiencies in (0, 1], A >= 0, C >= 0.
  nlohmann::json j = nlohmann::json::parse(full_hybrid_json);
  j["battery"]["soc_min"] = 0.0;
  j["battery"]["soc_max"] = 1.0;
  j["accessory_kW"] = 0.0;
  j["gearbox"]["efficiency"] = 1.0;
  j["road_load"]["A_lbf"] = 0.0;
  j["road_load"]["C_lbf_per_mph2"] = 0.0;
  const vehicle::vehicle_spec s = io::parse_vehicle(j, "edge.json");
  CHECK(*s.battery->soc_min == 0.0);
  CHECK(*s.battery->soc_max == 1.0);
  CHECK(*s.accessory_kW == 0.0);
  CHECK(*s.gearbox.efficiency == 1.0);
  CHECK(s.road_load.abc->a_lbf == 0.0);
  CHECK(s.road_load.abc->c_lbf_per_mph2 == 0.0);
}

TEST_CASE("spec file: a value out of its domain fails naming the field and the domain") {
  // Each domain as documented in spec.hpp / vehicle_json.hpp.
  struct bad {
    std::vector<std::string> path;
    nlohmann::json value;  // an integer where the message shows one
    const char* message;
  };
  const bad cases[] = {
      {{"test_mass_kg"}, 0, "field 'test_mass_kg' must be > 0, is 0"},
      {{"wheel_radius_m"}, -0.3, "field 'wheel_radius_m' must be > 0, is -0.3"},
      {{"accessory_kW"}, -0.1, "field 'accessory_kW' must be >= 0, is -0.1"},
      {{"road_load", "A_lbf"}, -1, "field 'road_load.A_lbf' must be >= 0, is -1"},
      {{"road_load", "C_lbf_per_mph2"}, -0.01, "field 'road_load.C_lbf_per_mph2' must be >= 0, is -0.01"},
      {{"engine", "rated_power_kW"}, 0, "field 'engine.rated_power_kW' must be > 0, is 0"},
      {{"engine", "displacement_L"}, -1.8, "field 'engine.displacement_L' must be > 0, is -1.8"},
      {{"engine", "idle_rpm"}, 0, "field 'engine.idle_rpm' must be > 0, is 0"},
      {{"gearbox", "efficiency"}, 0, "field 'gearbox.efficiency' must be in (0, 1], is 0"},
      {{"final_drive", "ratio"}, 0, "field 'final_drive.ratio' must be > 0, is 0"},
      {{"final_drive", "efficiency"}, 1.01, "field 'final_drive.efficiency' must be in (0, 1], is 1.01"},
      {{"motor", "rated_power_kW"}, -33, "field 'motor.rated_power_kW' must be > 0, is -33"},
      {{"motor", "max_speed_rpm"}, 0, "field 'motor.max_speed_rpm' must be > 0, is 0"},
      {{"battery", "energy_kWh"}, 0, "field 'battery.energy_kWh' must be > 0, is 0"},
      {{"battery", "nominal_voltage_V"}, -201.6, "field 'battery.nominal_voltage_V' must be > 0, is -201.6"},
      {{"battery", "max_power_kW"}, 0, "field 'battery.max_power_kW' must be > 0, is 0"},
      {{"battery", "soc_min"}, 1, "field 'battery.soc_min' must be in [0, 1), is 1"},
      {{"battery", "soc_min"}, -0.01, "field 'battery.soc_min' must be in [0, 1), is -0.01"},
      {{"battery", "soc_max"}, 0, "field 'battery.soc_max' must be in (0, 1], is 0"},
      {{"battery", "soc_max"}, 1.05, "field 'battery.soc_max' must be in (0, 1], is 1.05"},
      {{"battery", "charger_efficiency"}, 1.2, "field 'battery.charger_efficiency' must be in (0, 1], is 1.2"},
  };
  for (const bad& b : cases) {
    INFO(b.message);
    nlohmann::json j = nlohmann::json::parse(full_hybrid_json);
    nlohmann::json* at = &j;
    for (const std::string& p : b.path) at = &(*at)[p];
    *at = b.value;
    const std::string m = hevsim_test::data_error_message([&] { (void)io::parse_vehicle(j, "bad.json"); });
    CHECK(m == std::string("bad.json: ") + b.message);
  }
  // The SoC window must not be empty: soc_min 0.8 = soc_max 0.8 is rejected naming both.
  nlohmann::json j = nlohmann::json::parse(full_hybrid_json);
  j["battery"]["soc_min"] = 0.8;
  const std::string m = hevsim_test::data_error_message([&] { (void)io::parse_vehicle(j, "bad.json"); });
  CHECK(hevsim_test::contains(m, "field 'battery.soc_min' must be below battery.soc_max (0.8), is 0.8"));
}
