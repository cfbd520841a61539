// Parameter validation at construction: every domain a parameter's doc
// comment states is enforced with a data_error naming the struct, the field
// and the value.
#include <doctest/doctest.h>

#include <hevsim/components/battery.hpp>
#include <hevsim/components/cold_start.hpp>
#include <hevsim/components/cvt.hpp>
#include <hevsim/components/engine_data.hpp>
#include <hevsim/components/gearbox.hpp>
#include <hevsim/components/map_engine.hpp>
#include <hevsim/components/map_motor.hpp>
#include <hevsim/components/planetary.hpp>
#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>

#include <Eigen/Core>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "support/test_support.hpp"

using hevsim_test::contains;
using hevsim_test::data_error_message;
using hevsim_test::vec;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Runs `f` and checks that it throws a data_error containing every part.
template <class F>
void rejects(F&& f, std::initializer_list<const char*> parts) {
  const std::string msg = data_error_message(f);
  CAPTURE(msg);
  REQUIRE_FALSE(msg.empty());
  for (const char* p : parts) {
    CAPTURE(p);
    CHECK(contains(msg, p));
  }
}

hevsim::engine_map_data small_engine() {
  hevsim::engine_map_data d;
  d.id = "small_engine";
  d.displacement_L = 1.0;
  d.speed_rad_s = vec({100.0, 200.0});
  d.torque_Nm = vec({10.0, 50.0});
  d.fuel_rate_g_per_s = Eigen::MatrixXd::Constant(2, 2, 0.5);
  d.curve_speed_rad_s = vec({100.0, 200.0});
  d.max_torque_Nm = vec({60.0, 60.0});
  d.closed_throttle_torque_Nm = vec({-5.0, -10.0});
  d.lhv_J_per_g = 42600.0;
  d.density_g_per_L = 749.0;
  return d;
}

hevsim::cvt_map_data small_cvt() {
  hevsim::cvt_map_data d;
  d.id = "small_cvt";
  d.ratio = vec({0.5, 2.5});
  d.torque_Nm = vec({10.0, 90.0});
  d.speed_rad_s = vec({100.0, 500.0});
  d.efficiency = Eigen::VectorXd::Constant(8, 0.9);
  return d;
}

hevsim::battery_module_data small_module() {
  hevsim::battery_module_data m;
  m.id = "small_module";
  m.soc = vec({0.0, 1.0});
  m.temperature_C = vec({0.0, 40.0});
  m.ocv_V = Eigen::MatrixXd::Constant(2, 2, 12.0);
  m.r_discharge_ohm = Eigen::MatrixXd::Constant(2, 2, 0.02);
  m.r_charge_ohm = Eigen::MatrixXd::Constant(2, 2, 0.03);
  m.capacity_Ah = vec({12.0, 12.0});
  m.coulombic_efficiency = vec({0.9, 0.9});
  m.min_voltage_V = 9.5;
  m.max_voltage_V = 16.5;
  m.nominal_voltage_V = 12.0;
  return m;
}

}  // namespace

TEST_CASE("validation: linear_cold_start checks initial_factor >= 1 and duration_s > 0") {
  CHECK_NOTHROW(hevsim::linear_cold_start{}.validate());
  CHECK_NOTHROW((hevsim::linear_cold_start{1.0, 1.0}.validate()));  // the edge of the domain
  rejects([] { hevsim::linear_cold_start{0.5, 240.0}.validate(); }, {"linear_cold_start", "initial_factor", "0.5"});
  rejects([] { hevsim::linear_cold_start{2.0, 0.0}.validate(); }, {"linear_cold_start", "duration_s", "is 0"});
  rejects([] { hevsim::linear_cold_start{2.0, not_a_number}.validate(); }, {"duration_s", "nan"});
}

TEST_CASE("validation: thesis_battery checks every parameter domain") {
  using P = hevsim::thesis_battery::params;
  auto build = [](P p) { return [p] { (void)hevsim::thesis_battery(p); }; };
  P p;
  p.nominal_V = inf;
  rejects(build(p), {"thesis_battery", "nominal_V", "inf"});
  p = {};
  p.charge_factor = 0.0;
  rejects(build(p), {"thesis_battery", "charge_factor", "(0)"});
  p = {};
  p.high_soc_charge_factor = -3.0;
  rejects(build(p), {"high_soc_charge_factor", "-3"});
  p = {};
  p.high_soc = 1.5;
  rejects(build(p), {"high_soc", "1.5"});
  p = {};
  p.soc_min = -0.25;
  rejects(build(p), {"soc_min", "-0.25"});
  p = {};
  p.soc_min = 0.5;
  p.soc_max = 0.25;
  rejects(build(p), {"soc_max", "0.25"});
  p = {};
  p.soc_max = 1.25;
  rejects(build(p), {"soc_max", "1.25"});
}

TEST_CASE("validation: rint_battery checks its pack parameters and module data") {
  const hevsim::battery_module_data m = small_module();
  CHECK_NOTHROW((void)hevsim::rint_battery(m, {}));
  using P = hevsim::rint_battery::params;
  rejects([&] { (void)hevsim::rint_battery(m, P{0, 1, 25.0, 0.0, 1.0}); }, {"rint_battery 'small_module'", "series", "(0)"});
  rejects([&] { (void)hevsim::rint_battery(m, P{1, -2, 25.0, 0.0, 1.0}); }, {"parallel", "(-2)"});
  rejects([&] { (void)hevsim::rint_battery(m, P{1, 1, 45.0, 0.0, 1.0}); }, {"temperature", "(45)"});
  rejects([&] { (void)hevsim::rint_battery(m, P{1, 1, not_a_number, 0.0, 1.0}); }, {"temperature", "nan"});
  rejects([&] { (void)hevsim::rint_battery(m, P{1, 1, 25.0, -0.5, 1.0}); }, {"soc_min", "(-0.5)"});
  rejects([&] { (void)hevsim::rint_battery(m, P{1, 1, 25.0, 0.5, 0.5}); }, {"soc_max", "(0.5)"});
  hevsim::battery_module_data bad = small_module();
  bad.capacity_Ah = vec({0.0, 0.0});
  rejects([&] { (void)hevsim::rint_battery(bad, {}); }, {"capacity", "(0)"});
  bad = small_module();
  bad.coulombic_efficiency = vec({1.5, 1.5});
  rejects([&] { (void)hevsim::rint_battery(bad, {}); }, {"coulombic efficiency", "(1.5)"});
  bad = small_module();
  bad.r_charge_ohm.setConstant(-0.5);
  rejects([&] { (void)hevsim::rint_battery(bad, {}); }, {"r_charge", "(-0.5)"});
  bad = small_module();
  bad.max_voltage_V = 9.0;  // below the minimum
  rejects([&] { (void)hevsim::rint_battery(bad, {}); }, {"voltage", "(9)"});
  bad = small_module();
  bad.nominal_voltage_V = 20.0;  // above the maximum
  rejects([&] { (void)hevsim::rint_battery(bad, {}); }, {"nominal voltage", "(20)"});
}

TEST_CASE("validation: pushbelt_cvt checks every parameter domain naming the field") {
  using P = hevsim::pushbelt_cvt::params;
  auto build = [](P p) { return [p] { (void)hevsim::pushbelt_cvt(small_cvt(), p); }; };
  CHECK_NOTHROW(build(P{})());
  P p;
  p.final_drive_ratio = 0.0;
  rejects(build(p), {"pushbelt_cvt 'small_cvt'", "params.final_drive_ratio", "(0)"});
  p = {};
  p.input_gear_ratio = not_a_number;
  rejects(build(p), {"params.input_gear_ratio", "nan"});
  p = {};
  p.ratio_max = inf;
  rejects(build(p), {"params.ratio_max", "inf"});
  p = {};
  p.ratio_min = -1.0;
  rejects(build(p), {"params.ratio_min", "(-1)"});
  p = {};
  p.tolerance_W = 0.0;
  rejects(build(p), {"params.tolerance_W", "(0)"});
  p = {};
  p.max_iterations = 0;
  rejects(build(p), {"params.max_iterations", "(0)"});
  hevsim::cvt_map_data d = small_cvt();
  d.efficiency[6] = 1.25;
  rejects([&] { (void)hevsim::pushbelt_cvt(d, {}); }, {"pushbelt_cvt 'small_cvt'", "flat index 6", "1.25"});
}

TEST_CASE("validation: map_engine checks its data and its idle speed naming the field") {
  CHECK_NOTHROW((void)hevsim::map_engine<>(small_engine(), {80.0}));
  rejects([] { (void)hevsim::map_engine<>(small_engine(), {-80.0}); },
          {"map_engine 'small_engine'", "idle_speed_rad_s", "(-80)"});
  hevsim::engine_map_data d = small_engine();
  d.speed_rad_s = vec({-10.0, 200.0});
  rejects([&] { (void)hevsim::map_engine<>(d, {80.0}); }, {"speed_rad_s", "(-10)"});
  d = small_engine();
  d.density_g_per_L = inf;
  rejects([&] { (void)hevsim::map_engine<>(d, {80.0}); }, {"fuel_density_g_per_L", "inf"});
  d = small_engine();
  d.closed_throttle_torque_Nm = vec({-5.0, 2.0});
  rejects([&] { (void)hevsim::map_engine<>(d, {80.0}); }, {"closed_throttle_torque_Nm", "(2)"});
}

TEST_CASE("validation: map_motor and fixed_efficiency_generator name the field and value") {
  hevsim::motor_map_data d;
  d.id = "small_motor";
  d.speed_rad_s = vec({0.0, 100.0});
  d.torque_Nm = vec({-20.0, 10.0, 20.0});
  d.efficiency = Eigen::MatrixXd::Constant(3, 2, 0.9);
  d.curve_speed_rad_s = vec({0.0, 100.0});
  d.max_torque_Nm = vec({20.0, 20.0});
  d.max_regen_torque_Nm = vec({-20.0, -20.0});
  CHECK_NOTHROW((void)hevsim::map_motor(d));
  hevsim::motor_map_data bad = d;
  bad.overtorque_factor = 0.75;
  rejects([&] { (void)hevsim::map_motor(bad); }, {"map_motor 'small_motor'", "overtorque_factor", "0.75"});
  bad = d;
  bad.efficiency(2, 1) = 0.0;
  rejects([&] { (void)hevsim::map_motor(bad); }, {"map_motor 'small_motor'", "efficiency", "is 0"});
  bad = d;
  bad.max_regen_torque_Nm = vec({-20.0, 5.0});
  rejects([&] { (void)hevsim::map_motor(bad); }, {"map_motor 'small_motor'", "envelope point 1", "max_regen_torque_Nm", "20 and 5"});
  hevsim::fixed_efficiency_generator g;
  CHECK_NOTHROW(g.validate());
  g.coupling = 1.25;
  rejects([&] { g.validate(); }, {"fixed_efficiency_generator", "coupling", "1.25"});
}

TEST_CASE("validation: stepped_gearbox and simple_planetary name the field and value") {
  hevsim::manual_gearbox_5 gb = hevsim::thesis_manual_gearbox();
  gb.final_drive_efficiency = 1.5;
  rejects([&] { gb.validate(6000.0); }, {"gearbox", "final_drive_efficiency", "1.5"});
  gb = hevsim::thesis_manual_gearbox();
  gb.ratio[2] = 0.0;
  rejects([&] { gb.validate(6000.0); }, {"gearbox", "gear 3", "is 0"});
  rejects([] { hevsim::simple_planetary{30, 78, 0.0}.validate(); }, {"simple_planetary", "mesh_efficiency", "0"});
}

TEST_CASE("validation: drive_cycle checks its step and samples naming the cycle and sample") {
  hevsim::drive_cycle c;
  c.name = "check";
  c.speed_mps = {0.0, 1.0, 2.0};
  CHECK_NOTHROW(c.validate());
  c.dt_s = 0.0;
  rejects([&] { c.validate(); }, {"cycle 'check'", "time step", "is 0"});
  c.dt_s = 1.0;
  c.speed_mps[2] = not_a_number;
  rejects([&] { c.validate(); }, {"cycle 'check'", "sample 2", "nan"});
  c.speed_mps[2] = 2.0;
  c.grade = {0.0, inf, 0.0};
  rejects([&] { c.validate(); }, {"grade at sample 1", "inf"});
  c.grade = {0.0};
  rejects([&] { c.validate(); }, {"grade has 1 samples"});
  c.grade.clear();
  c.key_on = {1, 1};
  rejects([&] { c.validate(); }, {"key-on signal has 2 samples"});
}
