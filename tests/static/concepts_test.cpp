// Compile-time checks of the component concepts: every model satisfies its
// concept, and look-alikes that miss a requirement do not.
#include <doctest/doctest.h>

#include <hevsim/hevsim.hpp>
#include <hevsim/thesis/conventional.hpp>

#include <type_traits>

namespace {
using namespace hevsim;

// Positive cases.
static_assert(LookupPolicy<linear_interp> && LookupPolicy<nearest_cell>);
static_assert(AccelerationScheme<five_point_acceleration> && AccelerationScheme<backward_difference_acceleration>);
static_assert(ColdStartModel<linear_cold_start> && ColdStartModel<no_cold_start>);
static_assert(Gearbox<manual_gearbox_5> && Gearbox<automatic_gearbox_4>);

using thesis_car = conventional<map_engine<nearest_cell>, manual_gearbox_5, thesis_shift, thesis_conventional_rules>;
using default_car = conventional_vehicle<map_engine<linear_interp>, automatic_gearbox_4, hysteresis_shift,
                                         no_cold_start, backward_difference_acceleration>;
static_assert(Powertrain<thesis_car> && Powertrain<default_car>);
static_assert(std::is_trivially_copyable_v<default_car::state_type>);
static_assert(std::is_trivially_copyable_v<default_car::output_type>);

// The per-step types stay trivially copyable: no hidden ownership on the hot path.
static_assert(std::is_trivially_copyable_v<conventional_state>);
static_assert(std::is_trivially_copyable_v<thesis_car::output_type>);
static_assert(std::is_trivially_copyable_v<energy_accounts>);

// Negative cases: each misses one requirement.
struct not_a_lookup {};
static_assert(!LookupPolicy<not_a_lookup>);

struct throwing_acceleration {  // at() may throw
  static double at(const drive_cycle&, std::size_t) { return 0.0; }
};
static_assert(!AccelerationScheme<throwing_acceleration>);

struct cold_start_without_factor {};
static_assert(!ColdStartModel<cold_start_without_factor>);

struct gearbox_without_final_drive {
  static constexpr std::size_t gear_count = 1;
  double input_speed(std::size_t, double) const noexcept { return 0.0; }
  double gear_efficiency(std::size_t, double) const noexcept { return 1.0; }
};
static_assert(!Gearbox<gearbox_without_final_drive>);

struct powertrain_with_throwing_step {
  using state_type = conventional_state;
  using output_type = thesis_car::output_type;
  state_type initial_state(const drive_cycle&) const { return {}; }
  output_type step(state_type&, const drive_cycle&, std::size_t) const { return {}; }  // not noexcept
  reporting_units conventions() const { return {}; }
  std::string vehicle_id() const { return {}; }
  std::string variant_name() const { return {}; }
  double fuel_J_per_L() const { return 1.0; }
};
static_assert(!Powertrain<powertrain_with_throwing_step>);
}  // namespace

TEST_CASE("concepts: models satisfy their concepts and look-alikes do not") {
  CHECK(true);  // the static_asserts above are the test; this case makes it visible in CTest
}
