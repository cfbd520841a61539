// Unit tests for parts::limit_at_wheels (parts/part.hpp): the wheel power
// whose demand at the drive is the achievable one, for a chain whose losses
// are proportional to the power and for one with a drag (affine losses),
// on hand-made drivelines whose demand at the drive is known in closed form.
#include <doctest/doctest.h>

#include <hevsim/parts/part.hpp>

using namespace hevsim;

namespace {

/// A chain whose demand at the drive is `drag_W` + wheel power / `eta`
/// (driving): a drag makes it affine, none proportional.
template <bool Affine>
struct fake_driveline {
  static constexpr bool affine_losses = Affine;
  double wheel_power_W;
  double eta = 0.9;
  double drag_W = Affine ? 400.0 : 0.0;
  [[nodiscard]] double wheel_W() const noexcept { return wheel_power_W; }
  parts::shaft resolve(double w) const noexcept { return {100.0, drag_W + w / eta}; }
};

}  // namespace

TEST_CASE("limit_at_wheels: a proportional chain is cut by proportion, the rest not delivered") {
  fake_driveline<false> dl{20000.0};
  parts::step_book b;
  const parts::shaft demand = dl.resolve(dl.wheel_W());  // 22 222.2 W at the drive
  const parts::shaft in = parts::limit_at_wheels(dl, demand, 15000.0, b);
  CHECK(in.power_W == doctest::Approx(15000.0));
  // Wheel power 15 000 × 0.9 = 13 500 W; 6500 W not delivered.
  CHECK(b.flows.sources.unserved == doctest::Approx(6500.0));
}

TEST_CASE("limit_at_wheels: a chain with a drag meets the achievable power exactly after its secant step") {
  fake_driveline<true> dl{20000.0};
  parts::step_book b;
  const parts::shaft demand = dl.resolve(dl.wheel_W());  // 400 + 22 222.2 W
  const parts::shaft in = parts::limit_at_wheels(dl, demand, 15000.0, b);
  CHECK(in.power_W == doctest::Approx(15000.0).epsilon(1e-12));
  // Wheel power (15 000 − 400) × 0.9 = 13 140 W; 6860 W not delivered.
  CHECK(b.flows.sources.unserved == doctest::Approx(6860.0).epsilon(1e-12));
}

TEST_CASE("limit_at_wheels: braking beyond what the drive takes goes to the friction brakes") {
  fake_driveline<true> dl{-20000.0};
  parts::step_book b;
  // Braking: demand at the drive 400 − 20 000/0.9 W (the fake keeps one law for both signs).
  const parts::shaft demand = dl.resolve(dl.wheel_W());
  const parts::shaft in = parts::limit_at_wheels(dl, demand, -10000.0, b);
  CHECK(in.power_W == doctest::Approx(-10000.0).epsilon(1e-12));
  // Wheel power (−10 000 − 400) × 0.9 = −9360 W; 10 640 W to the brakes.
  CHECK(b.flows.sinks.brakes == doctest::Approx(10640.0).epsilon(1e-12));
}
