// Unit tests for components/battery.hpp: the thesis's lead-acid pack
// (thesis-model.md §4.6: Vc = (0.91 + 0.18·SoC)·V_nom, R ×2 charging, ×3
// charging above 80 % SoC, I = (Vc − √(Vc² − 4RP))/2R, limit Vc²/4R) and the
// measured Rint pack built from the ADVISOR Hawker Genesis 12 Ah module.
// Every expected value is computed here from those formulas or from the JSON
// tables read directly with nlohmann::json, never from the library's output.
#include <doctest/doctest.h>

#include <hevsim/components/battery.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/json_data.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "support/test_support.hpp"

using namespace hevsim;

namespace {

const std::string hawker_path = std::string(HEVSIM_DATA_DIR) + "/batteries/advisor_ess_pb12_hawker_genesis_12ah.json";

/// Relative comparison to `tol` (no absolute floor: the values compared are never near 0).
doctest::Approx rel(double v, double tol = 1e-9) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

thesis_battery thesis_pack() { return thesis_battery({324.0, 13.0, 0.52}); }

/// The Hawker module JSON read directly (not through the library).
nlohmann::json hawker_json() {
  std::ifstream f(hawker_path);
  REQUIRE(f.good());
  return nlohmann::json::parse(f);
}

/// Column of the 22 °C row (row 1 of temperature_C = [0, 22, 40]) at soc index m.
double at22(const nlohmann::json& j, const char* key, std::size_t m) { return j[key][1][m].get<double>(); }

rint_battery hawker_pack(double soc_min = 0.0, double soc_max = 1.0) {
  return rint_battery(io::load_battery_module(hawker_path), {27, 1, 22.0, soc_min, soc_max});
}

}  // namespace

static_assert(Battery<thesis_battery>);
static_assert(Battery<rint_battery>);

// ---------------------------------------------------------------- thesis_battery

TEST_CASE("thesis_battery: open-circuit voltage is linear in SoC, 324 V at half charge") {
  const thesis_battery b = thesis_pack();
  CHECK(b.ocv(0.5) == rel(324.0));              // (0.91 + 0.18·0.5)·324 = 1.00·324
  CHECK(b.ocv(0.0) == rel(0.91 * 324.0));       // 294.84 V
  CHECK(b.ocv(1.0) == rel(1.09 * 324.0));       // 353.16 V
  CHECK(b.ocv(0.1) == rel(0.928 * 324.0));      // ≈93 % of nominal at 10 % (spec §4.6)
  CHECK(b.nominal_voltage() == 324.0);
  CHECK(b.capacity_Ah() == 13.0);
}

TEST_CASE("thesis_battery: a 20 kW discharge at half charge follows the Rint quadratic") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.5};
  const double voc = 324.0, r = 0.52, p = 20000.0;
  // I = (Voc − √(Voc² − 4RP)) / 2R = (324 − √(104976 − 41600)) / 1.04 ≈ 69.475 A
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r * p)) / (2.0 * r);
  const battery_output o = b.step(s, p, 1.0);
  CHECK(o.demand_W == p);
  CHECK(o.terminal_W == rel(p));               // within the limit: all of it delivered
  CHECK(o.ocv_V == rel(voc));
  CHECK(o.resistance_ohm == rel(r));           // discharge: R itself
  CHECK(o.current_A == rel(i));                // ≈ 69.475 A
  CHECK(o.current_A == rel(69.4750926529, 1e-9));
  CHECK(o.terminal_V == rel(voc - i * r));     // ≈ 287.873 V
  CHECK(o.loss_W == rel(i * i * r));           // I²R ≈ 2509.93 W
  CHECK(o.chemical_W == rel(i * voc));         // I·Voc ≈ 22509.93 W
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));  // conservation: terminal = chemical − loss
  CHECK(o.terminal_V * o.current_A == rel(p));           // P = V·I at the terminals
  CHECK_FALSE(o.power_limited);
  CHECK_FALSE(o.soc_limited);
  // ΔSoC = −I·dt/3600/13 for dt = 1 s
  CHECK(s.soc == rel(0.5 - i / 3600.0 / 13.0));
}

TEST_CASE("thesis_battery: charging below 80 % SoC doubles the resistance") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.5};
  const double voc = 324.0, r = 2.0 * 0.52, p = -10000.0;  // R_chg = 1.04 Ω
  // I = (Voc − √(Voc² + 4·R·10 kW)) / 2R = (324 − √146576) / 2.08 ≈ −28.294 A
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r * p)) / (2.0 * r);
  const battery_output o = b.step(s, p, 1.0);
  CHECK(o.resistance_ohm == rel(1.04));
  CHECK(b.charge_resistance(0.5) == rel(1.04));
  CHECK(o.current_A < 0.0);
  CHECK(o.current_A == rel(i));
  CHECK(o.terminal_V == rel(voc - i * r));     // ≈ 353.43 V
  CHECK(o.terminal_V > voc);                   // charging lifts the terminal above the OCV
  CHECK(o.terminal_W == rel(p));
  CHECK(o.loss_W == rel(i * i * r));           // I²R, coulombic efficiency 1 for this pack
  CHECK(o.chemical_W == rel(i * voc));         // negative: into storage
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));
  CHECK(s.soc == rel(0.5 - i / 3600.0 / 13.0));  // −I/3600/13 > 0: SoC rises
  CHECK(s.soc > 0.5);
}

TEST_CASE("thesis_battery: charging above 80 % SoC triples the resistance") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.85};
  const double voc = (0.91 + 0.18 * 0.85) * 324.0;  // 344.412 V
  const double r = 3.0 * 0.52, p = -10000.0;         // R_chg = 1.56 Ω
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r * p)) / (2.0 * r);  // ≈ −25.978 A
  const battery_output o = b.step(s, p, 1.0);
  CHECK(o.ocv_V == rel(voc));
  CHECK(o.resistance_ohm == rel(1.56));
  CHECK(o.current_A < 0.0);
  CHECK(o.current_A == rel(i));
  CHECK(o.terminal_V == rel(voc - i * r));     // ≈ 384.94 V
  CHECK(o.terminal_V > voc);
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));
  // The ×3 applies strictly above 80 %: at 0.8 it is still ×2, discharge is always ×1.
  CHECK(b.charge_resistance(0.8) == rel(1.04));
  CHECK(b.charge_resistance(0.81) == rel(1.56));
  battery_state d{0.85};
  CHECK(b.step(d, 1000.0, 1.0).resistance_ohm == rel(0.52));
}

TEST_CASE("thesis_battery: the SoC moves by minus I over 3600 over the capacity each second") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.7};
  const double voc = (0.91 + 0.18 * 0.7) * 324.0;
  const double i1 = (voc - std::sqrt(voc * voc - 4.0 * 0.52 * 5000.0)) / (2.0 * 0.52);
  const battery_output o = b.step(s, 5000.0, 1.0);
  CHECK(o.current_A == rel(i1));
  CHECK(s.soc == rel(0.7 - i1 / 3600.0 / 13.0));  // ΔSoC = −I·1 s/3600/13 Ah
  // Over dt = 10 s the same current moves ten times the charge.
  battery_state s10{0.7};
  (void)b.step(s10, 5000.0, 10.0);
  CHECK(0.7 - s10.soc == rel(10.0 * i1 / 3600.0 / 13.0));
}

TEST_CASE("thesis_battery: a demand of twice Vc squared over 4R is limited to that power and flagged") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.5};
  const double voc = 324.0, r = 0.52;
  const double p_max = voc * voc / (4.0 * r);  // 324²/2.08 ≈ 50469.23 W
  CHECK(b.max_discharge_W(s) == rel(p_max));
  CHECK(p_max == rel(50469.2307692, 1e-9));
  const battery_output o = b.step(s, 2.0 * p_max, 1.0);
  CHECK(o.demand_W == rel(2.0 * p_max));
  CHECK(o.power_limited);
  CHECK(std::isfinite(o.current_A));
  CHECK(std::isfinite(o.terminal_V));
  CHECK(std::isfinite(s.soc));
  CHECK(o.terminal_W == rel(p_max));           // delivers the limit
  CHECK(o.current_A == rel(voc / (2.0 * r)));  // I = Vc/2R ≈ 311.54 A
  CHECK(o.terminal_V == rel(voc / 2.0));       // V = Vc/2 = 162 V
  CHECK(o.loss_W == rel(p_max));               // at the limit, loss equals load
  CHECK(std::abs(o.terminal_W) <= std::abs(o.demand_W));
  CHECK(s.soc == rel(0.5 - voc / (2.0 * r) / 3600.0 / 13.0));
}

TEST_CASE("thesis_battery: zero demand holds the SoC") {
  const thesis_battery b = thesis_pack();
  battery_state s{0.63};
  const battery_output o = b.step(s, 0.0, 1.0);
  CHECK(o.current_A == doctest::Approx(0.0).epsilon(1e-12));  // P = 0 ⇒ I = 0
  CHECK(o.terminal_W == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(o.loss_W == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(s.soc == doctest::Approx(0.63).epsilon(1e-15));
  CHECK_FALSE(o.power_limited);
}

TEST_CASE("thesis_battery: the constructor rejects a negative resistance or capacity with a data_error") {
  thesis_battery::params p{324.0, 13.0, -0.52};
  const std::string m1 = hevsim_test::data_error_message([&] { (void)thesis_battery(p); });
  CHECK(hevsim_test::contains(m1, "resistance_ohm"));
  p = {324.0, -13.0, 0.52};
  const std::string m2 = hevsim_test::data_error_message([&] { (void)thesis_battery(p); });
  CHECK(hevsim_test::contains(m2, "capacity_Ah"));
  p = {324.0, 0.0, 0.52};
  CHECK_THROWS_AS((void)thesis_battery(p), data_error);
  p = {324.0, 13.0, 0.0};
  CHECK_THROWS_AS((void)thesis_battery(p), data_error);
  CHECK_NOTHROW((void)thesis_pack());
}

// ---------------------------------------------------------------- rint_battery

TEST_CASE("rint_battery: the Hawker pack reads OCV and resistance from the module tables times 27") {
  const nlohmann::json j = hawker_json();
  // soc axis = [0, 0.2, 0.4, 0.6, 0.8, 1]: 0.4 is index 2, 0.6 index 3, 0.8 index 4, 1 index 5.
  REQUIRE(j["soc"][2].get<double>() == 0.4);
  REQUIRE(j["soc"][3].get<double>() == 0.6);
  REQUIRE(j["temperature_C"][1].get<double>() == 22.0);
  const rint_battery b = hawker_pack();
  const double ocv04 = at22(j, "ocv_V_per_module", 2), ocv06 = at22(j, "ocv_V_per_module", 3);
  CHECK(ocv04 == 12.161);
  CHECK(b.ocv(0.4) == rel(27.0 * ocv04));                        // 27 × 12.161 = 328.347 V
  CHECK(b.ocv(0.5) == rel(27.0 * 0.5 * (ocv04 + ocv06)));        // midway: 27 × (12.161+12.434)/2
  CHECK(b.ocv(0.5) == rel(27.0 * (12.161 + 12.434) / 2.0));
  // Linear between table points: a quarter of the way from 0.4 to 0.6.
  CHECK(b.ocv(0.45) == rel(27.0 * (ocv04 + 0.25 * (ocv06 - ocv04))));
  // Discharge resistance at 0.5: 27 × (0.023 + 0.026)/2 = 0.6615 Ω (series, 1 string)
  CHECK(b.discharge_resistance(0.5) ==
        rel(27.0 * 0.5 * (at22(j, "r_discharge_ohm_per_module", 2) + at22(j, "r_discharge_ohm_per_module", 3))));
  CHECK(b.discharge_resistance(0.5) == rel(0.6615));
  // Charge resistance at 0.9: 27 × (0.13 + 0.15)/2 = 3.78 Ω
  CHECK(b.charge_resistance(0.9) ==
        rel(27.0 * 0.5 * (at22(j, "r_charge_ohm_per_module", 4) + at22(j, "r_charge_ohm_per_module", 5))));
  CHECK(b.charge_resistance(0.9) == rel(3.78));
  CHECK(b.capacity_Ah() == rel(j["capacity_Ah_by_temperature"][1].get<double>()));  // 12 Ah, one string
  CHECK(b.coulombic_efficiency() == rel(j["coulombic_efficiency_by_temperature"][1].get<double>()));  // 0.9
  CHECK(b.nominal_voltage() == rel(27.0 * j["module_nominal_voltage_V"].get<double>()));  // 324 V
}

TEST_CASE("rint_battery: one located SoC reads the voltage and both resistances of the single look-ups") {
  const rint_battery b = hawker_pack();
  for (double soc : {0.0, 0.13, 0.4, 0.5, 0.9, 1.0}) {
    CAPTURE(soc);
    const rint_battery::at_soc a = b.at(soc);
    CHECK(a.ocv_V == b.ocv(soc));
    CHECK(a.r_discharge_ohm == b.discharge_resistance(soc));
    CHECK(a.r_charge_ohm == b.charge_resistance(soc));
  }
  // By hand at 0.5 (as above): 27 × (12.161 + 12.434) / 2 V and 0.6615 Ω;
  // 0.9: charge resistance 3.78 Ω.
  CHECK(b.at(0.5).ocv_V == rel(27.0 * (12.161 + 12.434) / 2.0));
  CHECK(b.at(0.5).r_discharge_ohm == rel(0.6615));
  CHECK(b.at(0.9).r_charge_ohm == rel(3.78));
  // The power limits agree whether given the state or the located SoC.
  const battery_state s{0.5};
  CHECK(b.max_discharge_W(s) == b.max_discharge_W(b.at(0.5)));
  CHECK(b.max_charge_W(s) == b.max_charge_W(b.at(0.5)));
}

TEST_CASE("rint_battery: parallel strings divide the resistance and multiply the capacity") {
  const rint_battery b(io::load_battery_module(hawker_path), {27, 2, 22.0});
  CHECK(b.discharge_resistance(0.5) == rel(0.6615 / 2.0));  // R_pack = R_mod·27/2
  CHECK(b.capacity_Ah() == rel(24.0));                      // 2 strings × 12 Ah
  CHECK(b.ocv(0.4) == rel(27.0 * 12.161));                  // voltage set by the series count only
}

TEST_CASE("rint_battery: a discharge uses the discharge resistance and no coulombic loss") {
  const rint_battery b = hawker_pack();
  battery_state s{0.5};
  const double voc = 27.0 * (12.161 + 12.434) / 2.0, r = 0.6615, p = 10000.0;
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r * p)) / (2.0 * r);
  const battery_output o = b.step(s, p, 2.0);
  CHECK(o.current_A == rel(i));
  CHECK(o.terminal_V == rel(voc - i * r));
  CHECK(o.loss_W == rel(i * i * r));
  CHECK(o.chemical_W == rel(i * voc));
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));
  CHECK(s.soc == rel(0.5 - i * 2.0 / 3600.0 / 12.0));  // ΔSoC = −I·dt/3600/12, no efficiency on discharge
}

TEST_CASE("rint_battery: the coulombic efficiency of 0.9 is applied to the charge put in") {
  const rint_battery b = hawker_pack();
  battery_state s{0.5};
  const double voc = 27.0 * (12.161 + 12.434) / 2.0;
  const double r = 27.0 * (0.057 + 0.062) / 2.0;  // charge resistance at 0.5: 1.6065 Ω
  const double p = -5000.0, dt = 3.0;
  const double i = (voc - std::sqrt(voc * voc - 4.0 * r * p)) / (2.0 * r);
  const battery_output o = b.step(s, p, dt);
  CHECK(o.resistance_ohm == rel(r));
  CHECK(o.current_A < 0.0);
  CHECK(o.current_A == rel(i));
  CHECK(o.terminal_W == rel(p));
  CHECK(o.terminal_V == rel(voc - i * r));
  CHECK(s.soc == rel(0.5 - 0.9 * i * dt / 3600.0 / 12.0));  // ΔSoC = −0.9·I·dt/3600/12
  CHECK(o.chemical_W == rel(0.9 * i * voc));                // only 90 % of I·Voc reaches storage
  // loss = chemical − terminal = 0.9·I·Voc − I·(Voc − I·R) = I²R + 0.1·|I|·Voc
  CHECK(o.loss_W == rel(i * i * r + 0.1 * std::abs(i) * voc));
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));
}

TEST_CASE("rint_battery: at half charge the 256.5 V floor sets the discharge limit") {
  const rint_battery b = hawker_pack();
  battery_state s{0.5};
  const double voc = 27.0 * (12.161 + 12.434) / 2.0;  // 332.0325 V
  const double r = 0.6615, v_min = 27.0 * 9.5;          // 256.5 V
  REQUIRE(v_min > voc / 2.0);                            // 256.5 > 166.0: the floor binds before Voc²/4R
  // At V = Vmin: I = (Voc − Vmin)/R, P = Vmin·(Voc − Vmin)/R ≈ 29288.11 W
  const double p_lim = v_min * (voc - v_min) / r;
  CHECK(p_lim == rel(29288.1122449, 1e-9));
  CHECK(b.max_discharge_W(s) == rel(p_lim));
  CHECK(p_lim < voc * voc / (4.0 * r));
  const battery_output o = b.step(s, 40000.0, 1.0);
  CHECK(o.power_limited);
  CHECK(o.terminal_W == rel(p_lim));
  CHECK(o.terminal_V == rel(v_min));
  CHECK(o.current_A == rel((voc - v_min) / r));
  CHECK(o.demand_W == 40000.0);
  // Just below the limit: delivered in full, not flagged.
  battery_state s2{0.5};
  const battery_output o2 = b.step(s2, 0.99 * p_lim, 1.0);
  CHECK_FALSE(o2.power_limited);
  CHECK(o2.terminal_W == rel(0.99 * p_lim));
  CHECK(o2.terminal_V > v_min);
}

TEST_CASE("rint_battery: the 445.5 V ceiling sets the charge limit") {
  const rint_battery b = hawker_pack();
  battery_state s{0.5};
  const double voc = 27.0 * (12.161 + 12.434) / 2.0;
  const double r = 27.0 * (0.057 + 0.062) / 2.0, v_max = 27.0 * 16.5;  // 1.6065 Ω, 445.5 V
  // At V = Vmax: I = (Voc − Vmax)/R < 0, P = I·Vmax = −Vmax·(Vmax − Voc)/R ≈ −31465.78 W
  const double p_lim = -v_max * (v_max - voc) / r;
  CHECK(p_lim == rel(-31465.7773109, 1e-9));
  CHECK(b.max_charge_W(s) == rel(p_lim));
  const battery_output o = b.step(s, -50000.0, 1.0);
  CHECK(o.power_limited);
  CHECK(o.terminal_W == rel(p_lim));
  CHECK(o.terminal_V == rel(v_max));
  CHECK(o.current_A == rel((voc - v_max) / r));
  CHECK(std::abs(o.terminal_W) <= std::abs(o.demand_W));
}

TEST_CASE("rint_battery: a discharge that would leave the SoC window stops exactly at soc_min") {
  const rint_battery b = hawker_pack(0.3, 0.9);
  battery_state s{0.3001};
  // 10 kW for 10 s at ~31 A would take ≈ 0.0072 of the 12 Ah: far below 0.3.
  const battery_output o = b.step(s, 10000.0, 10.0);
  CHECK(o.soc_limited);
  CHECK(s.soc == 0.3);
  // The current that lands on the bound: (0.3001 − 0.3)·12 Ah·3600 / 10 s = 0.432 A
  const double i = (0.3001 - 0.3) * 12.0 * 3600.0 / 10.0;
  CHECK(o.current_A == rel(i, 1e-6));
  const double voc = b.ocv(0.3001), r = b.discharge_resistance(0.3001);
  // OCV at 0.3001 from the table: 12.161·27 … interpolated between soc 0.2 and 0.4
  CHECK(voc == rel(27.0 * (11.889 + (0.3001 - 0.2) / 0.2 * (12.161 - 11.889))));
  CHECK(o.terminal_W == rel(i * (voc - i * r), 1e-6));
  CHECK(o.terminal_W < 10000.0);
  CHECK(o.terminal_W == rel(o.chemical_W - o.loss_W));
  // Charging past soc_max likewise stops at 0.9.
  battery_state h{0.8999};
  const battery_output c = b.step(h, -5000.0, 10.0);
  CHECK(c.soc_limited);
  CHECK(h.soc == 0.9);
  // Charge that lands on 0.9: ΔSoC·12·3600/dt = 0.9·|I| ⇒ I = −0.0001·12·3600/10/0.9 = −0.48 A
  CHECK(c.current_A == rel(-0.0001 * 12.0 * 3600.0 / 10.0 / 0.9, 1e-6));
}

TEST_CASE("rint_battery: the constructor rejects a pack of zero modules or a temperature outside the data") {
  const battery_module_data m = io::load_battery_module(hawker_path);
  CHECK_THROWS_AS((void)rint_battery(m, {0, 1, 22.0}), data_error);
  CHECK_THROWS_AS((void)rint_battery(m, {27, 0, 22.0}), data_error);
  const std::string msg = hevsim_test::data_error_message([&] { (void)rint_battery(m, {27, 1, 60.0}); });
  CHECK(hevsim_test::contains(msg, "temperature"));
  battery_module_data bad = m;
  bad.r_discharge_ohm(1, 3) = -0.01;
  CHECK_THROWS_AS((void)rint_battery(bad, {27, 1, 22.0}), data_error);
  bad = m;
  bad.capacity_Ah.setConstant(-12.0);
  CHECK_THROWS_AS((void)rint_battery(bad, {27, 1, 22.0}), data_error);
}
