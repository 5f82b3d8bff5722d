#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "support/fp_traps.hpp"
#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "flightcontrol/allocation_cases.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
using andi::aircraft::units::rad_from_deg;
using andi::testing::draw_effectiveness;
using andi::testing::kEps;
namespace e = andi::flightcontrol::effector;

namespace {

// Margins over many magnitudes, with the edge cases 0, the smallest subnormal and the largest
// double, so that "no NaN for any nonnegative input" is exercised.
rc::Gen<double> nonnegative_margin() {
  return rc::gen::oneOf(rc::gen::element(0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e300,
                                         std::numeric_limits<double>::max()),
                        rc::gen::map(rc::gen::inRange(0, 1000001), [](int k) { return 1e-3 * k; }),
                        rc::gen::map(rc::gen::inRange(-300, 301), [](int k) { return std::ldexp(1.0, k); }));
}

}  // namespace

// [utest->req~eq65~1]
// [utest->dsn~eq65-degenerate-margins~1]
TEST_CASE("eq65: the three branches, both junctions, and the degenerate margins", "[flightcontrol][scheduling][eq65]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  CHECK(thrust_vector_schedule(0.4, 1.0) == 0.0);  // L_TV < L_aero / 2
  CHECK(thrust_vector_schedule(0.5, 1.0) == 0.0);  // junction: 2 - 2
  CHECK(thrust_vector_schedule(0.75, 1.0) == Approx(2.0 / 3.0).epsilon(2.0 * kEps));
  CHECK(thrust_vector_schedule(1.0, 1.0) == 1.0);  // junction: 2 - 1
  CHECK(thrust_vector_schedule(3.0, 1.0) == 1.0);  // L_TV > L_aero
  CHECK(thrust_vector_schedule(7.0, 8.0) == 2.0 - 8.0 / 7.0);
  // dsn~eq65-degenerate-margins~1: no vectoring margin gives 0, also when both vanish (the
  // printed middle branch would be 2 - 0/0); no aerodynamic margin with some vectoring gives 1.
  CHECK(thrust_vector_schedule(0.0, 0.0) == 0.0);
  CHECK(thrust_vector_schedule(0.0, 5.0) == 0.0);
  CHECK(thrust_vector_schedule(1e-300, 0.0) == 1.0);
  // Negative or non-finite margins are typed errors naming the margin.
  CHECK_THROWS_AS(thrust_vector_schedule(-1e-9, 1.0), SchedulingInputError);
  CHECK_THROWS_WITH(thrust_vector_schedule(1.0, std::nan("")),
                    Catch::Contains("aerodynamic") && Catch::Contains("req~eq65~1"));
  CHECK_THROWS_WITH(thrust_vector_schedule(INFINITY, 1.0), Catch::Contains("thrust-vector"));
}

// [utest->req~eq65~1]
// [utest->dsn~eq65-degenerate-margins~1]
TEST_CASE("eq65: S lies in [0, 1], is monotone in L_TV and antitone in L_aero, for any nonnegative margins",
          "[flightcontrol][scheduling][eq65][property]") {
  rc::prop("margins from 0 to DBL_MAX", [] {
    const double tv1 = *nonnegative_margin(), tv2 = *nonnegative_margin(), aero1 = *nonnegative_margin(),
                 aero2 = *nonnegative_margin();
    const double s = thrust_vector_schedule(tv1, aero1);
    RC_ASSERT(s >= 0.0);
    RC_ASSERT(s <= 1.0);  // also false for NaN
    // Exactly monotone, also in floating point: the middle branch is 2 - fl(aero / tv).
    const double tv_lo = std::min(tv1, tv2), tv_hi = std::max(tv1, tv2);
    RC_ASSERT(thrust_vector_schedule(tv_lo, aero1) <= thrust_vector_schedule(tv_hi, aero1));
    const double aero_lo = std::min(aero1, aero2), aero_hi = std::max(aero1, aero2);
    RC_ASSERT(thrust_vector_schedule(tv1, aero_lo) >= thrust_vector_schedule(tv1, aero_hi));
  });
}

// [utest->req~eq65~1]
TEST_CASE("eq65: S depends on the margins only through their ratio, and is continuous in it",
          "[flightcontrol][scheduling][eq65][property]") {
  rc::prop("margins in (0, 10], a common factor in [1e-3, 1e3], a perturbation", [] {
    andi::nn::SeededUniform draw(*rc::gen::arbitrary<std::uint64_t>());
    const double aero = draw.next(1e-3, 10.0), tv = aero * draw.next(0.0, 2.0);
    const double s = thrust_vector_schedule(tv, aero);
    // A power-of-two factor scales both margins exactly: the same ratio, the same S.
    const int k = *rc::gen::inRange(-100, 101);
    RC_ASSERT(thrust_vector_schedule(std::ldexp(tv, k), std::ldexp(aero, k)) == s);
    // Any other factor rounds each scaled margin once (eps/2 each): aero/tv moves by at most
    // ~1.5 eps relative, i.e. 3 eps absolute with aero/tv <= 2; 4 eps allows the final rounding.
    const double c = std::exp(draw.next(std::log(1e-3), std::log(1e3)));
    RC_ASSERT(std::abs(thrust_vector_schedule(c * tv, c * aero) - s) <= 4.0 * kEps);
    // Continuity: the slope of S in rho = tv/aero is at most 4 (1/rho^2 at rho = 1/2, fig6), so
    // |dS| <= 4 |d tv| / aero, plus one rounding of each S (2 eps).
    const double tv2 = std::max(0.0, tv + aero * draw.next(-0.01, 0.01));
    RC_ASSERT(std::abs(thrust_vector_schedule(tv2, aero) - s) <= 4.0 * std::abs(tv2 - tv) / aero + 2.0 * kEps);
  });
}

// [utest->req~fig6~1]
TEST_CASE("fig6: S against the margin ratio: tabulated values, corner values and slopes",
          "[flightcontrol][scheduling][fig6]") {
  // rho and S(rho) = 0 | 2 - 1/rho | 1, the values written out by hand.
  const std::pair<double, double> table[] = {{0.0, 0.0},  {0.25, 0.0},      {0.5, 0.0}, {0.625, 0.4}, {0.75, 2.0 / 3.0},
                                             {0.8, 0.75}, {0.9, 8.0 / 9.0}, {1.0, 1.0}, {1.25, 1.0},  {2.0, 1.0}};
  for (const auto& [rho, expected] : table) {
    INFO("rho = " << rho);
    // 1/rho and the subtraction are each rounded once: 2 eps of a result <= 1.
    CHECK(std::abs(thrust_vector_schedule_of_ratio(rho) - expected) <= 2.0 * kEps);
  }
  // Slopes by one-sided differences with h = 1e-6: the truncation error is 8h = 8e-6 at
  // rho = 1/2 (S = 4h/(1 + 2h) / h) and h at rho = 1, the rounding eps/h = 2e-10.
  const double h = 1e-6;
  CHECK(std::abs((thrust_vector_schedule_of_ratio(0.5 + h) - thrust_vector_schedule_of_ratio(0.5)) / h - 4.0) <= 1e-5);
  CHECK(std::abs((thrust_vector_schedule_of_ratio(1.0) - thrust_vector_schedule_of_ratio(1.0 - h)) / h - 1.0) <= 2e-6);
  CHECK(thrust_vector_schedule_of_ratio(0.5 - h) == 0.0);  // flat below the corner
  CHECK(thrust_vector_schedule_of_ratio(1.0 + h) == 1.0);  // flat above
}

// [utest->dsn~eq65-moment-margins~1]
TEST_CASE("eq65 margins: at centred effectors they are the peak moments of Table 2's travel",
          "[flightcontrol][scheduling][margins][property]") {
  andi::testing::for_each_seed("B_hat with eq60's pattern", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const EffectivenessMatrix B = draw_effectiveness(draw);
    const MomentMargins m = moment_margins(B, EffectorVector::Zero());
    const double a = rad_from_deg(20.0), s = rad_from_deg(25.0), r = rad_from_deg(30.0), n = rad_from_deg(20.0);
    // Sums of two products: 3 eps relative.
    const auto near = [](double x, double y) { return std::abs(x - y) <= 3.0 * kEps * std::abs(y); };
    REQUIRE(near(m.roll.aero_rad_s2, std::abs(B(0, e::aileron)) * a + std::abs(B(0, e::differential_stabilator)) * s));
    REQUIRE(near(m.roll.thrust_vector_rad_s2, 2.0 * std::abs(B(0, e::nozzle_pitch_left)) * n));
    REQUIRE(near(m.pitch.aero_rad_s2, std::abs(B(1, e::stabilator)) * s));
    REQUIRE(near(m.pitch.thrust_vector_rad_s2, 2.0 * std::abs(B(1, e::nozzle_pitch_left)) * n));
    REQUIRE(near(m.yaw.aero_rad_s2, std::abs(B(2, e::rudder)) * r));
    REQUIRE(near(m.yaw.thrust_vector_rad_s2, 2.0 * std::abs(B(2, e::nozzle_yaw_left)) * n));
  });
}

// [utest->dsn~eq65-moment-margins~1]
TEST_CASE("eq65 margins: the travel left from deflected estimates, the yaw chord the pitch angle leaves",
          "[flightcontrol][scheduling][margins]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  EffectivenessMatrix B = EffectivenessMatrix::Zero();
  B(0, e::aileron) = 4.0;
  B(0, e::differential_stabilator) = 1.0;
  B(0, e::nozzle_pitch_left) = 0.5;
  B(0, e::nozzle_pitch_right) = -0.5;
  B(1, e::stabilator) = -2.0;
  B(1, e::nozzle_pitch_left) = B(1, e::nozzle_pitch_right) = -1.0;
  B(2, e::differential_stabilator) = -0.3;  // not routed to yaw by T_a: no part of N_aero
  B(2, e::rudder) = -0.6;
  B(2, e::nozzle_yaw_left) = B(2, e::nozzle_yaw_right) = -0.8;
  EffectorVector u = EffectorVector::Zero();
  u[e::aileron] = rad_from_deg(-25.0);  // beyond the limit: no travel left, not negative
  u[e::stabilator] = rad_from_deg(10.0);
  u[e::differential_stabilator] = rad_from_deg(-5.0);  // surfaces at 5 and 15 deg: 10 deg left
  u[e::rudder] = rad_from_deg(12.0);
  u[e::nozzle_pitch_left] = rad_from_deg(12.0);    // 8 deg of pitch left, chord 16 deg
  u[e::nozzle_yaw_left] = rad_from_deg(-10.0);     // 6 deg of yaw left
  u[e::nozzle_pitch_right] = rad_from_deg(-20.0);  // none of either
  const MomentMargins m = moment_margins(B, u);
  const double tol = 8.0 * kEps;
  CHECK(m.roll.aero_rad_s2 == Approx(1.0 * rad_from_deg(10.0)).epsilon(tol));
  CHECK(m.roll.thrust_vector_rad_s2 == Approx(0.5 * rad_from_deg(8.0)).epsilon(tol));
  CHECK(m.pitch.aero_rad_s2 == Approx(2.0 * rad_from_deg(10.0)).epsilon(tol));
  CHECK(m.pitch.thrust_vector_rad_s2 == Approx(1.0 * rad_from_deg(8.0)).epsilon(tol));
  CHECK(m.yaw.aero_rad_s2 == Approx(0.6 * rad_from_deg(18.0)).epsilon(tol));
  CHECK(m.yaw.thrust_vector_rad_s2 == Approx(0.8 * rad_from_deg(6.0)).epsilon(tol));

  // A differential tail whose roll effectiveness has the wrong sign (as at high alpha) adds no
  // roll margin; nor does a right nozzle whose entry has the left one's sign (T_a deflects it
  // with -S_p).
  EffectivenessMatrix against = B;
  against(0, e::differential_stabilator) = -1.0;
  against(0, e::nozzle_pitch_right) = 0.5;
  u[e::nozzle_pitch_right] = 0.0;
  const MomentMargins m_against = moment_margins(against, u);
  CHECK(m_against.roll.aero_rad_s2 == 0.0);
  CHECK(m_against.roll.thrust_vector_rad_s2 == Approx(0.5 * rad_from_deg(8.0)).epsilon(tol));
  CHECK(m_against.pitch.aero_rad_s2 == m.pitch.aero_rad_s2);

  EffectorVector bad = u;
  bad[e::rudder] = std::nan("");
  CHECK_THROWS_WITH(moment_margins(B, bad), Catch::Contains("delta_r") && Catch::Contains("dsn~eq65-moment-margins~1"));
  EffectivenessMatrix bad_B = B;
  bad_B(1, e::nozzle_pitch_right) = INFINITY;
  CHECK_THROWS_AS(moment_margins(bad_B, u), SchedulingInputError);
}

// [utest->dsn~eq65-moment-margins~1]
// [utest->req~eq65~1]
TEST_CASE("eq65 margins: as the aileron runs out of travel the roll vectoring comes in (Section VI's reading)",
          "[flightcontrol][scheduling][margins]") {
  EffectivenessMatrix B = EffectivenessMatrix::Zero();
  B(0, e::aileron) = 2.0;
  B(0, e::nozzle_pitch_left) = 0.5;
  B(0, e::nozzle_pitch_right) = -0.5;
  B(1, e::stabilator) = -2.0;
  B(2, e::rudder) = -0.6;
  // Peak roll: aileron 2 * 20 deg = 40 deg/s^2-rad, nozzles 2 * 0.5 * 20 deg = 20: rho = 1/2.
  double previous = -1.0;
  for (double aileron_deg = 0.0; aileron_deg <= 20.0; aileron_deg += 1.0) {
    EffectorVector u = EffectorVector::Zero();
    u[e::aileron] = rad_from_deg(aileron_deg);
    const ThrustVectorSchedules s = thrust_vector_schedules(moment_margins(B, u));
    INFO("aileron " << aileron_deg << " deg: S_p = " << s.roll);
    CHECK(s.roll >= previous);  // nondecreasing as the aileron margin shrinks
    previous = s.roll;
    CHECK(s.pitch == 0.0);  // no pitch vectoring effectiveness: no pitch margin, S = 0
  }
  CHECK(thrust_vector_schedules(moment_margins(B, EffectorVector::Zero())).roll == 0.0);  // rho = 1/2
  EffectorVector half = EffectorVector::Zero();
  half[e::aileron] = rad_from_deg(10.0);  // aileron margin 20: rho = 1
  // aero = 2 (20 - 10) deg and tv = 20 deg agree to the rounding of the subtraction.
  CHECK(thrust_vector_schedules(moment_margins(B, half)).roll == Approx(1.0).margin(4.0 * kEps));
}
