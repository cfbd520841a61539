// Unit tests for components/planetary.hpp (simple_planetary), thesis-model.md §4.5.
//
// Two gear sets: the real 1997 Prius set (30 sun, 78 ring teeth) and the
// thesis's set (Ns 50, Np 25, so Nr = Ns + 2·Np = 100). Every expected number
// is worked out by hand below from the Willis relation
//   Ns·ωs + Nr·ωr = (Ns + Nr)·ωc
// and the steady, lossless torque split of a carrier torque Tc
//   Ts = −Tc·Ns/(Ns + Nr),  Tr = −Tc·Nr/(Ns + Nr)
// (torques the shafts put into the set, so a shaft power T·ω > 0 flows into
// the set and T·ω < 0 flows out of it).
#include <doctest/doctest.h>

#include <hevsim/components/planetary.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/core/units.hpp>

#include <cmath>
#include <string>
#include <utility>

#include "support/test_support.hpp"

using hevsim::data_error;
using hevsim::simple_planetary;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {

doctest::Approx rel(double v, double tol = 1e-12) { return doctest::Approx(v).epsilon(tol).scale(0.0); }

constexpr double rpm = hevsim::units::rpm;

const simple_planetary prius{30, 78, 1.0};
const simple_planetary thesis{50, 100, 1.0};

/// |Ps + Pc + Pr| relative to the largest shaft power.
double relative_imbalance(double ps, double pc, double pr) {
  const double scale = std::fmax(std::fabs(ps), std::fmax(std::fabs(pc), std::fabs(pr)));
  return std::fabs(ps + pc + pr) / scale;
}

}  // namespace

TEST_CASE("simple_planetary: the default set is the lossless 1997 Prius set of 30 sun and 78 ring teeth") {
  const simple_planetary p;
  CHECK(p.sun_teeth == 30);
  CHECK(p.ring_teeth == 78);
  CHECK(p.mesh_efficiency == 1.0);
  CHECK(p.ns() == 30.0);
  CHECK(p.nr() == 78.0);
  CHECK_NOTHROW(p.validate());
  CHECK_NOTHROW(thesis.validate());
}

TEST_CASE("simple_planetary: the Prius set with the engine driving and MG1 generating follows Willis and splits 30 to 78") {
  const double wc = 2000.0 * rpm, wr = 1500.0 * rpm, tc = 80.0;
  // ωs = ((30 + 78)·2000 − 78·1500)/30 rpm = (216000 − 117000)/30 = 3300 rpm: forward.
  const double ws = prius.sun_speed(wc, wr);
  CHECK(ws == rel(3300.0 * rpm));
  // Ts = −80·30/108 = −22.2222 N·m, Tr = −80·78/108 = −57.7778 N·m.
  const auto t = prius.split(tc);
  CHECK(t.sun_Nm == rel(-80.0 * 30.0 / 108.0));
  CHECK(t.ring_Nm == rel(-80.0 * 78.0 / 108.0));
  CHECK(t.sun_Nm + t.ring_Nm == rel(-tc));  // the two reactions carry the whole carrier torque
  // Ps = −22.2222·3300 rpm < 0: power leaves the set into MG1, MG1 generates.
  const double ps = t.sun_Nm * ws, pc = tc * wc, pr = t.ring_Nm * wr;
  CHECK(ps == rel(-80.0 * 30.0 / 108.0 * 3300.0 * rpm));
  CHECK(ps < 0.0);
  // Pc = 80·2000 rpm = 16.755 kW into the set, Pr = −57.78·1500 rpm = −9.076 kW out to the ring.
  CHECK(pc == rel(80.0 * 2000.0 * rpm));
  CHECK(pr < 0.0);
  // In N·m·rpm: −73333.3 + 160000 − 86666.7 = 0: the set stores nothing and loses nothing.
  CHECK(relative_imbalance(ps, pc, pr) < 1e-9);
  CHECK(std::fabs(prius.loss_W(tc, wc, wr)) < 1e-9 * pc);
}

TEST_CASE("simple_planetary: the thesis set with the engine driving and MG1 generating follows Willis and splits 50 to 100") {
  const double wc = 2000.0 * rpm, wr = 1500.0 * rpm, tc = 80.0;
  // ωs = (150·2000 − 100·1500)/50 rpm = (300000 − 150000)/50 = 3000 rpm.
  const double ws = thesis.sun_speed(wc, wr);
  CHECK(ws == rel(3000.0 * rpm));
  // Ts = −80·50/150 = −26.6667 N·m, Tr = −80·100/150 = −53.3333 N·m.
  const auto t = thesis.split(tc);
  CHECK(t.sun_Nm == rel(-80.0 / 3.0));
  CHECK(t.ring_Nm == rel(-160.0 / 3.0));
  const double ps = t.sun_Nm * ws, pc = tc * wc, pr = t.ring_Nm * wr;
  CHECK(ps < 0.0);  // −26.67·3000 rpm: MG1 generating
  // In N·m·rpm: −80000 + 160000 − 80000 = 0.
  CHECK(ps == rel(-80000.0 * rpm));
  CHECK(pr == rel(-80000.0 * rpm));
  CHECK(relative_imbalance(ps, pc, pr) < 1e-9);
  CHECK(std::fabs(thesis.loss_W(tc, wc, wr)) < 1e-9 * pc);
}

TEST_CASE("simple_planetary: the Prius set at low carrier and high ring speed turns the sun backwards and MG1 motors") {
  const double wc = 1200.0 * rpm, wr = 3500.0 * rpm, tc = 80.0;
  // ωs = (108·1200 − 78·3500)/30 rpm = (129600 − 273000)/30 = −4780 rpm.
  const double ws = prius.sun_speed(wc, wr);
  CHECK(ws == rel(-4780.0 * rpm));
  const auto t = prius.split(tc);
  // Ps = (−80·30/108)·(−4780 rpm) > 0: power flows from MG1 into the set, MG1 motors.
  const double ps = t.sun_Nm * ws, pc = tc * wc, pr = t.ring_Nm * wr;
  CHECK(ps > 0.0);
  CHECK(ps == rel(80.0 * 30.0 / 108.0 * 4780.0 * rpm));
  // In N·m·rpm: 106222.2 + 96000 − 202222.2 = 0.
  CHECK(pr == rel(-80.0 * 78.0 / 108.0 * 3500.0 * rpm));
  CHECK(relative_imbalance(ps, pc, pr) < 1e-9);
  CHECK(std::fabs(prius.loss_W(tc, wc, wr)) < 1e-9 * std::fabs(pr));
}

TEST_CASE("simple_planetary: the thesis set at low carrier and high ring speed turns the sun backwards and MG1 motors") {
  const double wc = 1200.0 * rpm, wr = 3500.0 * rpm, tc = 80.0;
  // ωs = (150·1200 − 100·3500)/50 rpm = (180000 − 350000)/50 = −3400 rpm.
  const double ws = thesis.sun_speed(wc, wr);
  CHECK(ws == rel(-3400.0 * rpm));
  const auto t = thesis.split(tc);
  const double ps = t.sun_Nm * ws, pc = tc * wc, pr = t.ring_Nm * wr;
  // Ps = (−80/3)·(−3400 rpm) = 90666.7 N·m·rpm > 0: MG1 motoring.
  CHECK(ps > 0.0);
  CHECK(ps == rel(80.0 / 3.0 * 3400.0 * rpm));
  // In N·m·rpm: 90666.7 + 96000 − 186666.7 = 0.
  CHECK(pr == rel(-160.0 / 3.0 * 3500.0 * rpm));
  CHECK(relative_imbalance(ps, pc, pr) < 1e-9);
}

TEST_CASE("simple_planetary: carrier_speed inverts sun_speed for both sets") {
  // By hand: ωc = (30·3300 + 78·1500)/108 = (99000 + 117000)/108 = 2000 rpm.
  CHECK(prius.carrier_speed(3300.0 * rpm, 1500.0 * rpm) == rel(2000.0 * rpm));
  // ωc = (50·(−3400) + 100·3500)/150 = (−170000 + 350000)/150 = 1200 rpm.
  CHECK(thesis.carrier_speed(-3400.0 * rpm, 3500.0 * rpm) == rel(1200.0 * rpm));
  // Round trips on a grid of carrier and ring speeds, including rest and reverse.
  for (const simple_planetary& p : {prius, thesis}) {
    for (double c : {0.0, 83.8, 125.7, 418.9, -50.0}) {
      for (double r : {0.0, 10.0, 366.5, 628.3}) {
        CAPTURE(p.sun_teeth);
        CAPTURE(c);
        CAPTURE(r);
        CHECK(p.carrier_speed(p.sun_speed(c, r), r) == doctest::Approx(c).epsilon(1e-12).scale(1.0));
        // Willis itself: Ns·ωs + Nr·ωr = (Ns + Nr)·ωc.
        CHECK(p.ns() * p.sun_speed(c, r) + p.nr() * r ==
              doctest::Approx((p.ns() + p.nr()) * c).epsilon(1e-12).scale(1.0));
      }
    }
  }
  // With the carrier held (engine stopped) the sun turns −Nr/Ns times the ring: −2.6 for 30/78.
  CHECK(prius.sun_speed(0.0, 100.0) == rel(-260.0));
  CHECK(thesis.sun_speed(0.0, 100.0) == rel(-200.0));
  // With sun and ring at one speed the set turns as a block.
  CHECK(prius.carrier_speed(200.0, 200.0) == rel(200.0));
}

TEST_CASE("simple_planetary: validate rejects a ring no bigger than the sun and a mesh efficiency of 0 or 1.5") {
  const std::string equal = data_error_message([] { simple_planetary{30, 30, 1.0}.validate(); });
  CHECK(contains(equal, "simple_planetary"));
  CHECK(contains(equal, "sun teeth < ring teeth"));
  CHECK_THROWS_AS((simple_planetary{78, 30, 1.0}.validate()), data_error);
  CHECK_THROWS_AS((simple_planetary{0, 78, 1.0}.validate()), data_error);
  CHECK_THROWS_AS((simple_planetary{-30, 78, 1.0}.validate()), data_error);
  const std::string zero = data_error_message([] { simple_planetary{30, 78, 0.0}.validate(); });
  CHECK(contains(zero, "mesh_efficiency"));
  CHECK_THROWS_AS((simple_planetary{30, 78, 1.5}.validate()), data_error);
  CHECK_THROWS_AS((simple_planetary{30, 78, -0.5}.validate()), data_error);
  CHECK_THROWS_AS((simple_planetary{30, 78, std::nan("")}.validate()), data_error);
  // The edges of the valid ranges are accepted: efficiency 1 and just above 0, ring one tooth bigger.
  CHECK_NOTHROW((simple_planetary{30, 78, 1.0}.validate()));
  CHECK_NOTHROW((simple_planetary{30, 78, 0.97}.validate()));
  CHECK_NOTHROW((simple_planetary{30, 31, 1e-6}.validate()));
}

TEST_CASE("simple_planetary: a mesh efficiency of 0.97 scales only the ring torque by 0.97") {
  const simple_planetary lossy{30, 78, 0.97};
  const double tc = 80.0;
  const auto t = lossy.split(tc);
  // Sun torque unchanged: −80·30/108. Ring torque 0.97 of the lossless −80·78/108.
  CHECK(t.sun_Nm == rel(-80.0 * 30.0 / 108.0));
  CHECK(t.ring_Nm == rel(-0.97 * 80.0 * 78.0 / 108.0));
  // Speeds do not depend on the efficiency (kinematics).
  CHECK(lossy.sun_speed(2000.0 * rpm, 1500.0 * rpm) == rel(3300.0 * rpm));
}

// Derivation (Prius set, Tc = 80 N·m, ωc = 2000 rpm, ωr = 1500 rpm, ωs = 3300 rpm): carrier and sun put
// Pc + Ps = 80·2000 − 22.222·3300 = 86666.7 N·m·rpm into the set, the ring takes 0.97·57.778·1500 =
// 84066.7 N·m·rpm out, so 2600 N·m·rpm = (1 − 0.97)·|Tr_lossless·ωr| = 272.3 W is lost:
// loss = Ps + Pc + Pr with Pr = 0.97·Tr_lossless·ωr. (At HEAD 3cda373 loss_W returned −(Ps + Pc + Pr),
// a negative loss; the working tree's header has the sign right and this case holds.)
TEST_CASE("simple_planetary: with a mesh efficiency of 0.97 the loss is 3 % of the lossless ring power") {
  const simple_planetary lossy{30, 78, 0.97};
  for (const auto& speeds : {std::pair{2000.0 * rpm, 1500.0 * rpm}, std::pair{1200.0 * rpm, 3500.0 * rpm}}) {
    const double wc = speeds.first, wr = speeds.second, tc = 80.0;
    const double tr_lossless = -tc * 78.0 / 108.0;
    CAPTURE(wc);
    CAPTURE(wr);
    // loss = (1 − 0.97)·|Tr_lossless·ωr|: at (2000, 1500) rpm 0.03·57.778·1500 rpm = 272.3 W.
    CHECK(lossy.loss_W(tc, wc, wr) == rel((1.0 - 0.97) * std::fabs(tr_lossless * wr), 1e-9));
    CHECK(lossy.loss_W(tc, wc, wr) > 0.0);
  }
}
