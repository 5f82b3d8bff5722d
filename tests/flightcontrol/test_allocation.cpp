#include <catch2/catch.hpp>

#include <cmath>

#include "support/fp_traps.hpp"
#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/flightcontrol/allocation.hpp"
#include "flightcontrol/allocation_cases.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
using andi::testing::draw_effectiveness;
using andi::testing::draw_schedules;
using andi::testing::draw_vector;
using andi::testing::kEps;
namespace e = andi::flightcontrol::effector;

namespace {

constexpr double nozzle_radius = andi::aircraft::f15::nozzle_limit.position_rad;  // 20 deg, Table 2

}  // namespace

// [utest->req~eq64~1]
TEST_CASE("eq64: T_a has the printed structure for any scheduling values, and B_hat T_a eq64's 3x3 form",
          "[flightcontrol][allocation][eq64][property]") {
  andi::testing::for_each_seed("S in [0, 1], B_hat with eq60's pattern", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const ThrustVectorSchedules s = draw_schedules(draw);
    const AllocationMatrix T_a = allocation_matrix(s);
    Eigen::Matrix<double, 3, e::count> printed;      // eq64 as printed, before the transpose
    printed << 1, 0, 0.5, 0, s.roll, 0, -s.roll, 0,  //
        0, 1, 0, 0, s.pitch, 0, s.pitch, 0,          //
        0, 0, 0, 1, 0, s.yaw, 0, s.yaw;
    REQUIRE(T_a == printed.transpose());

    const EffectivenessMatrix B = draw_effectiveness(draw);
    const Eigen::Matrix3d BT = B * T_a;
    const double L_a = B(0, e::aileron), L_DT = B(0, e::differential_stabilator), L_TV = B(0, e::nozzle_pitch_left);
    const double M_e = B(1, e::stabilator), M_TV = B(1, e::nozzle_pitch_left);
    const double N_DT = B(2, e::differential_stabilator), N_r = B(2, e::rudder), N_TV = B(2, e::nozzle_yaw_left);
    Eigen::Matrix3d expected;
    expected << L_a + 0.5 * L_DT + 2.0 * s.roll * L_TV, 0, 0,  //
        0, M_e + 2.0 * s.pitch * M_TV, 0,                      //
        0.5 * N_DT, 0, N_r + 2.0 * s.yaw * N_TV;
    // Each entry of B T_a is a sum of at most 8 products, each rounded once, and the formula's
    // own terms are rounded too: the difference is within 8 eps of the sum of the terms'
    // magnitudes (|B| |T_a|). The structural zeros come out as x - x, exactly 0, or (with a
    // fused multiply-add) the rounding error of one product.
    const Eigen::Matrix3d scale = B.cwiseAbs() * T_a.cwiseAbs();
    for (Eigen::Index i = 0; i < 3; ++i) {
      for (Eigen::Index j = 0; j < 3; ++j) REQUIRE(std::abs(BT(i, j) - expected(i, j)) <= 8.0 * kEps * scale(i, j));
    }
  });
}

// [utest->req~eq63~1]
// [utest->req~eq64~1]
TEST_CASE("eq63: u2 = T_a u_e is eq64's explicit formulas, roll makes no symmetric, pitch no differential vectoring",
          "[flightcontrol][allocation][eq63][property]") {
  andi::testing::for_each_seed("S in [0, 1], |u_e| <= 0.5 rad", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const ThrustVectorSchedules s = draw_schedules(draw);
    const Eigen::Vector3d u_e = draw_vector(draw, 0.5);
    const double ac = u_e[0], ec = u_e[1], rc_ = u_e[2];
    const EffectorVector u2 = allocated_effector_commands(allocation_matrix(s), u_e);
    REQUIRE(u2[e::aileron] == ac);
    REQUIRE(u2[e::stabilator] == ec);
    REQUIRE(u2[e::differential_stabilator] == 0.5 * ac);
    REQUIRE(u2[e::rudder] == rc_);
    REQUIRE(u2[e::nozzle_yaw_left] == s.yaw * rc_);
    REQUIRE(u2[e::nozzle_yaw_right] == s.yaw * rc_);
    // Two-term sums: within one rounding of the sum and one of each product (3 eps).
    const double nozzle_scale = std::abs(s.roll * ac) + std::abs(s.pitch * ec);
    REQUIRE(std::abs(u2[e::nozzle_pitch_left] - (s.roll * ac + s.pitch * ec)) <= 3.0 * kEps * nozzle_scale);
    REQUIRE(std::abs(u2[e::nozzle_pitch_right] - (-s.roll * ac + s.pitch * ec)) <= 3.0 * kEps * nozzle_scale);
    // Symmetric part 2 S_alpha delta_ec, differential part 2 S_p delta_ac, each to rounding.
    const double symmetric = u2[e::nozzle_pitch_left] + u2[e::nozzle_pitch_right];
    const double differential = u2[e::nozzle_pitch_left] - u2[e::nozzle_pitch_right];
    REQUIRE(std::abs(symmetric - 2.0 * s.pitch * ec) <= 8.0 * kEps * nozzle_scale);
    REQUIRE(std::abs(differential - 2.0 * s.roll * ac) <= 8.0 * kEps * nozzle_scale);
  });
}

// [utest->req~eq63~1]
TEST_CASE("eq63: the allocation is continuous (Lipschitz) in the scheduling values",
          "[flightcontrol][allocation][eq63][property]") {
  andi::testing::for_each_seed("two schedules, one u_e", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const ThrustVectorSchedules s1 = draw_schedules(draw), s2 = draw_schedules(draw);
    const Eigen::Vector3d u_e = draw_vector(draw, 0.5);
    const EffectorVector d = allocated_effector_commands(allocation_matrix(s1), u_e) -
                             allocated_effector_commands(allocation_matrix(s2), u_e);
    // u2 is linear in S: each nozzle moves by at most |dS_p| |delta_ac| + |dS_alpha| |delta_ec|
    // (pitch) or |dS_beta| |delta_rc| (yaw); plus the rounding of the two evaluations (4 eps of
    // the larger terms, |delta| <= 0.5 rad with S <= 1).
    const double pitch_bound =
        std::abs(s1.roll - s2.roll) * std::abs(u_e[0]) + std::abs(s1.pitch - s2.pitch) * std::abs(u_e[1]);
    const double yaw_bound = std::abs(s1.yaw - s2.yaw) * std::abs(u_e[2]);
    const double rounding = 4.0 * kEps * u_e.cwiseAbs().sum();
    REQUIRE(d.head<4>().isZero(0.0));
    REQUIRE(std::abs(d[e::nozzle_pitch_left]) <= pitch_bound + rounding);
    REQUIRE(std::abs(d[e::nozzle_pitch_right]) <= pitch_bound + rounding);
    REQUIRE(std::abs(d[e::nozzle_yaw_left]) <= yaw_bound + rounding);
    REQUIRE(std::abs(d[e::nozzle_yaw_right]) <= yaw_bound + rounding);
  });
}

// [utest->req~eq63~1]
// [utest->req~eq64~1]
TEST_CASE("eq63, eq64: scheduling values outside [0, 1] and non-finite demands are typed errors naming them",
          "[flightcontrol][allocation][eq63][eq64]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  CHECK_THROWS_AS(allocation_matrix({1.5, 0.0, 0.0}), AllocationInputError);
  CHECK_THROWS_WITH(allocation_matrix({0.0, -0.1, 0.0}), Catch::Contains("S_alpha") && Catch::Contains("-0.1"));
  CHECK_THROWS_WITH(allocation_matrix({0.0, 0.0, std::nan("")}), Catch::Contains("S_beta"));
  CHECK_THROWS_WITH(allocated_effector_commands(allocation_matrix({}), {0.0, INFINITY, 0.0}),
                    Catch::Contains("u_e[1]") && Catch::Contains("req~eq63~1"));
}

// [utest->req~fig3~1]
TEST_CASE(
    "fig3 (controller side): the nozzle commands never leave the 20 deg disc, a fitting pitch demand is met, "
    "the yaw gets what remains",
    "[flightcontrol][allocation][fig3][property]") {
  andi::testing::for_each_seed(
      "T_a u_e with |u_e| <= 0.5 rad (nozzle demands up to 1 rad, inside and outside the disc)",
      [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        const EffectorVector allocated =
            allocated_effector_commands(allocation_matrix(draw_schedules(draw)), draw_vector(draw, 0.5));
        const EffectorVector limited = nozzle_limited_commands(allocated);
        REQUIRE(limited.head<4>() == allocated.head<4>());  // surfaces untouched
        for (const auto& [pitch, yaw] : {std::pair{e::nozzle_pitch_left, e::nozzle_yaw_left},
                                         std::pair{e::nozzle_pitch_right, e::nozzle_yaw_right}}) {
          // In the disc up to the rounding of the two squares and the square root (3 eps).
          REQUIRE(std::hypot(limited[pitch], limited[yaw]) <= nozzle_radius * (1.0 + 3.0 * kEps));
          REQUIRE(std::abs(limited[pitch]) <= nozzle_radius);
          if (std::abs(allocated[pitch]) <= nozzle_radius) {
            REQUIRE(limited[pitch] == allocated[pitch]);
            // The chord sqrt(R^2 - p^2), here in long double from (R - p)(R + p): the library forms it
            // as sqrt(R - p) sqrt(R + p) in double (issue 20), which is within 4 eps of it (R + p and,
            // for p < R/2, R - p rounded, each halved by its square root; both roots and the product
            // rounded). The yaw is the demand clipped to that chord, with the demand's sign.
            const long double R = nozzle_radius;
            const long double p = std::abs(allocated[pitch]);
            const double remaining = static_cast<double>(std::sqrt((R - p) * (R + p)));
            REQUIRE(std::signbit(limited[yaw]) == std::signbit(allocated[yaw]));
            REQUIRE(std::abs(std::abs(limited[yaw]) - std::min(std::abs(allocated[yaw]), remaining)) <=
                    4.0 * kEps * remaining);
          } else {
            REQUIRE(limited[pitch] == std::copysign(nozzle_radius, allocated[pitch]));
            REQUIRE(limited[yaw] == 0.0);
          }
        }
      });
}

// [utest->req~fig3~1]
TEST_CASE("fig3 (controller side): worked cases in degrees", "[flightcontrol][allocation][fig3]") {
  using andi::aircraft::units::rad_from_deg;
  EffectorVector u = EffectorVector::Zero();
  u[e::nozzle_pitch_left] = rad_from_deg(12.0);
  u[e::nozzle_yaw_left] = rad_from_deg(-30.0);  // the chord left by 12 deg is 16 deg
  u[e::nozzle_pitch_right] = rad_from_deg(-25.0);
  u[e::nozzle_yaw_right] = rad_from_deg(5.0);
  u[e::rudder] = rad_from_deg(40.0);  // beyond Table 2, but not the nozzle rule's business
  const EffectorVector limited = nozzle_limited_commands(u);
  CHECK(limited[e::nozzle_pitch_left] == u[e::nozzle_pitch_left]);
  CHECK(limited[e::nozzle_yaw_left] == Approx(rad_from_deg(-16.0)).epsilon(4.0 * kEps));
  CHECK(limited[e::nozzle_pitch_right] == -nozzle_radius);
  CHECK(limited[e::nozzle_yaw_right] == 0.0);
  CHECK(limited[e::rudder] == u[e::rudder]);
}
