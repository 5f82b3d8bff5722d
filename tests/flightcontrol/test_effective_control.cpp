#include <catch2/catch.hpp>

#include <cmath>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "flightcontrol/allocation_cases.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
using andi::testing::draw_effectiveness;
using andi::testing::draw_schedules;
using andi::testing::draw_stage1_gain;
using andi::testing::draw_vector;
using andi::testing::kEps;
namespace e = andi::flightcontrol::effector;

namespace {

// One frame of onboard-model values (rad/s^2 for F_hat, A_hat, nu).
struct Frame {
  Eigen::Vector3d nu, F, A;
  Eigen::Matrix3d G;
  EffectivenessMatrix B;
  AllocationMatrix T_a;
};

Frame draw_frame(std::uint64_t seed) {
  andi::nn::SeededUniform draw(seed);
  Frame f;
  f.G = draw_stage1_gain(draw);
  f.B = draw_effectiveness(draw);
  f.T_a = allocation_matrix(draw_schedules(draw));
  f.nu = draw_vector(draw, 10.0);
  f.F = draw_vector(draw, 10.0);
  f.A = draw_vector(draw, 10.0);
  return f;
}

// Rounding allowance of the eq68 residual, in eps per unit of the scale below: forming
// G (B T_a) (inner dimensions 8 and 3: 11), the right side nu - (F + G A) (5), the LU solve
// with partial pivoting (backward error 3n = 9 times a growth of at most 2^(n-1) = 4 for
// n = 3: 36), and this residual's own evaluation G (B (T_a u_e)) + F + G A - nu (16).
constexpr double residual_eps = 11.0 + 5.0 + 36.0 + 16.0;

// |G| |B| |T_a| |u_e| + |F| + |G| |A| + |nu|, per component: the magnitudes the residual's
// terms are rounded against.
Eigen::Vector3d residual_scale(const Frame& f, const Eigen::Vector3d& u_e) {
  return f.G.cwiseAbs() * (f.B.cwiseAbs() * (f.T_a.cwiseAbs() * u_e.cwiseAbs())) + f.F.cwiseAbs() +
         f.G.cwiseAbs() * f.A.cwiseAbs() + f.nu.cwiseAbs();
}

// A frame whose G_hat B_hat T_a is diag(1, -1, yaw) (S = 0, no differential-tail yaw): its
// reciprocal condition number is |yaw| for |yaw| <= 1.
Frame diagonal_frame(double yaw_effectiveness) {
  Frame f;
  f.G = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  f.B = EffectivenessMatrix::Zero();
  f.B(0, e::aileron) = 1.0;
  f.B(1, e::stabilator) = -1.0;
  f.B(2, e::rudder) = -yaw_effectiveness;
  f.T_a = allocation_matrix({});
  f.nu = {0.1, 0.2, 0.3};
  f.F = f.A = Eigen::Vector3d::Zero();
  return f;
}

}  // namespace

// [utest->req~eq68~1]
TEST_CASE("eq68: G_hat B_hat T_a u_e + F_hat + G_hat A_hat reproduces the pseudocontrol to rounding",
          "[flightcontrol][effective-control][eq68][property]") {
  andi::testing::for_each_seed("eq56's G_hat, eq60's B_hat, any S, |nu|, |F|, |A| <= 10 rad/s^2",
                               [](std::uint64_t case_seed) {
                                 const Frame f = draw_frame(case_seed);
                                 const Eigen::Vector3d u_e = effective_control(f.nu, f.F, f.G, f.A, f.B, f.T_a);
                                 const Eigen::Vector3d residual = f.G * (f.B * (f.T_a * u_e)) + f.F + f.G * f.A - f.nu;
                                 const Eigen::Vector3d scale = residual_scale(f, u_e);
                                 for (Eigen::Index i = 0; i < 3; ++i)
                                   REQUIRE(std::abs(residual[i]) <= residual_eps * kEps * scale[i]);
                               });
}

// [utest->req~eq66~1]
// [utest->req~eq67~1]
// [utest->req~eq68~1]
// [utest->req~fig5~1]
TEST_CASE("eq66, eq67, eq68, fig5: the sequential two-stage inversion and the combined solve agree",
          "[flightcontrol][effective-control][eq68][fig5][property]") {
  andi::testing::for_each_seed("eq56's G_hat, eq60's B_hat, any S", [](std::uint64_t case_seed) {
    const Frame f = draw_frame(case_seed);
    const Eigen::Vector3d u1 = paper_form::stage1_acceleration_commands(f.nu, f.F, f.G);
    const Eigen::Vector3d sequential = paper_form::stage2_effective_control(u1, f.A, f.B, f.T_a);
    const paper_form::InvertedAndAllocated combined = paper_form::invert_and_allocate(f.nu, f.F, f.G, f.A, f.B, f.T_a);
    // Each solution has a relative backward error of at most residual_eps eps per component
    // (3x that in the 1-norm); the two differ by at most cond_1 times the sum of both.
    const Eigen::Matrix3d M = f.G * f.B * f.T_a;
    const double cond = 1.0 / reciprocal_condition_number(M);
    const double tolerance = cond * 2.0 * 3.0 * residual_eps * kEps * combined.effective_control.lpNorm<1>();
    REQUIRE((sequential - combined.effective_control).lpNorm<1>() <= tolerance);

    // fig5's intermediate u1 = A + B T_a u_e (eq66) satisfies eq67: F + G u1 = nu.
    const Eigen::Vector3d stage1_residual = f.F + f.G * combined.acceleration_commands - f.nu;
    const Eigen::Vector3d scale = residual_scale(f, combined.effective_control);
    for (Eigen::Index i = 0; i < 3; ++i) REQUIRE(std::abs(stage1_residual[i]) <= residual_eps * kEps * scale[i]);
    // eq63, then fig3.
    REQUIRE(combined.allocated == allocated_effector_commands(f.T_a, combined.effective_control));
    REQUIRE(combined.commands == nozzle_limited_commands(combined.allocated));
  });
}

// [utest->req~eq66~1]
TEST_CASE("eq66: A_hat + B_hat T_a u_e reproduces the stage-2 commands u1",
          "[flightcontrol][effective-control][eq66][property]") {
  andi::testing::for_each_seed("eq60's B_hat, any S, |u1|, |A| <= 10 rad/s^2", [](std::uint64_t case_seed) {
    const Frame f = draw_frame(case_seed);
    const Eigen::Vector3d u1 = f.nu;  // any acceleration command
    const Eigen::Vector3d u_e = paper_form::stage2_effective_control(u1, f.A, f.B, f.T_a);
    const Eigen::Vector3d residual = f.A + f.B * (f.T_a * u_e) - u1;
    // As for eq68 without G_hat: the same allowance bounds it.
    const Eigen::Vector3d scale = f.B.cwiseAbs() * (f.T_a.cwiseAbs() * u_e.cwiseAbs()) + f.A.cwiseAbs() + u1.cwiseAbs();
    for (Eigen::Index i = 0; i < 3; ++i) REQUIRE(std::abs(residual[i]) <= residual_eps * kEps * scale[i]);
  });
}

// [utest->req~eq67~1]
TEST_CASE("eq67: u1 = G_hat^-1 (nu - F_hat) equals eq56's closed-form inverse",
          "[flightcontrol][effective-control][eq67][property]") {
  andi::testing::for_each_seed("eq56's G_hat", [](std::uint64_t case_seed) {
    const Frame f = draw_frame(case_seed);
    const Eigen::Vector3d u1 = paper_form::stage1_acceleration_commands(f.nu, f.F, f.G);
    const Eigen::Vector3d d = f.nu - f.F;
    // G^-1 = [1 0 0; tan(beta) 1 0; 0 0 -1] with tan(beta) = -G(1, 0).
    const Eigen::Vector3d closed_form{d[0], -f.G(1, 0) * d[0] + d[1], -d[2]};
    // Two roundings of d, one product and one sum in the second row: 4 eps of the terms.
    const Eigen::Vector3d scale{std::abs(d[0]), std::abs(f.G(1, 0) * d[0]) + std::abs(d[1]), std::abs(d[2])};
    for (Eigen::Index i = 0; i < 3; ++i)
      REQUIRE(std::abs(u1[i] - closed_form[i]) <= 4.0 * kEps * (scale[i] + f.F.cwiseAbs()[i] + f.nu.cwiseAbs()[i]));
  });
}

// [utest->dsn~eq68-invertibility~1]
TEST_CASE("eq68 invertibility: the reciprocal condition number against closed forms",
          "[flightcontrol][effective-control][eq68]") {
  CHECK(reciprocal_condition_number(Eigen::Vector3d(2.0, 1.0, 0.5).asDiagonal()) == 0.25);
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 1) = 1.0;  // ||M||_1 = 2, M^-1 has -1 there: ||M^-1||_1 = 2
  CHECK(reciprocal_condition_number(shear) == 0.25);
  CHECK(reciprocal_condition_number(Eigen::Matrix3d::Zero()) == 0.0);
  Eigen::Matrix3d rank_two = Eigen::Matrix3d::Identity();
  rank_two(2, 2) = 0.0;
  CHECK(reciprocal_condition_number(rank_two) == 0.0);
}

// [utest->dsn~eq68-invertibility~1]
// [utest->req~eq68~1]
TEST_CASE("eq68 invertibility: accepted just above the threshold, a typed error just below it and when singular",
          "[flightcontrol][effective-control][eq68]") {
  // rcond = |yaw| here, up to the rounding of 1/yaw: 1% either side is far outside it.
  const Frame above = diagonal_frame(1.01 * min_reciprocal_condition);
  const Eigen::Vector3d u_e = effective_control(above.nu, above.F, above.G, above.A, above.B, above.T_a);
  CHECK(u_e[2] == Approx(above.nu[2] / (1.01 * min_reciprocal_condition)).epsilon(4.0 * kEps));
  CHECK(paper_form::stage2_effective_control(above.nu, above.A, above.B, above.T_a).allFinite());

  const Frame below = diagonal_frame(0.99 * min_reciprocal_condition);
  CHECK_THROWS_AS(effective_control(below.nu, below.F, below.G, below.A, below.B, below.T_a), SingularInversionError);
  CHECK_THROWS_WITH(effective_control(below.nu, below.F, below.G, below.A, below.B, below.T_a),
                    Catch::Contains("req~eq68~1") && Catch::Contains("G_hat B_hat T_a") &&
                        Catch::Contains("dsn~eq68-invertibility~1"));
  CHECK_THROWS_AS(paper_form::stage2_effective_control(below.nu, below.A, below.B, below.T_a), SingularInversionError);

  // Exactly singular: the check refuses it before any solve (no inf, no NaN out).
  Frame singular = diagonal_frame(1.0);
  singular.B(1, e::stabilator) = -1.0;
  singular.B(0, e::aileron) = 1.0;
  singular.B(2, e::aileron) = 1.0;  // yaw row = -roll row after G's sign: rank 2
  singular.B(2, e::rudder) = -1e-300;
  CHECK_THROWS_AS(effective_control(singular.nu, singular.F, singular.G, singular.A, singular.B, singular.T_a),
                  SingularInversionError);

  // A singular G_hat in the stage-1 inversion.
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G(2, 2) = 0.0;
  CHECK_THROWS_WITH(paper_form::stage1_acceleration_commands(above.nu, above.F, G),
                    Catch::Contains("req~eq67~1") && Catch::Contains("G_hat"));
}

// [utest->dsn~eq68-invertibility~1]
TEST_CASE("eq68 invertibility: a control effectiveness of the wrong sign is refused even when well conditioned",
          "[flightcontrol][effective-control][eq68]") {
  const Frame wrong_yaw = diagonal_frame(-0.5);  // rudder pushing nose right for delta_r > 0
  CHECK(reciprocal_condition_number(wrong_yaw.G * wrong_yaw.B * wrong_yaw.T_a) == 0.5);
  CHECK_THROWS_WITH(effective_control(wrong_yaw.nu, wrong_yaw.F, wrong_yaw.G, wrong_yaw.A, wrong_yaw.B, wrong_yaw.T_a),
                    Catch::Contains("yaw control effectiveness") && Catch::Contains("< 0"));
  Frame wrong_roll = diagonal_frame(0.5);
  wrong_roll.B(0, e::aileron) = -1.0;
  CHECK_THROWS_WITH(paper_form::stage2_effective_control(wrong_roll.nu, wrong_roll.A, wrong_roll.B, wrong_roll.T_a),
                    Catch::Contains("roll control effectiveness") && Catch::Contains("> 0"));
  // The nozzles can restore a sign the aerodynamic surface has lost (S_beta = 1 here).
  Frame rescued = diagonal_frame(-0.05);
  rescued.B(2, e::nozzle_yaw_left) = rescued.B(2, e::nozzle_yaw_right) = -0.4;
  rescued.T_a = allocation_matrix({0.0, 0.0, 1.0});
  CHECK(effective_control(rescued.nu, rescued.F, rescued.G, rescued.A, rescued.B, rescued.T_a).allFinite());
}

// [utest->req~eq68~1]
TEST_CASE("eq68: non-finite model values are typed errors naming the value",
          "[flightcontrol][effective-control][eq68]") {
  Frame f = diagonal_frame(0.5);
  f.A[1] = std::nan("");
  CHECK_THROWS_AS(effective_control(f.nu, f.F, f.G, f.A, f.B, f.T_a), InversionInputError);
  CHECK_THROWS_WITH(effective_control(f.nu, f.F, f.G, f.A, f.B, f.T_a), Catch::Contains("A_hat(1, 0)"));
}

// [utest->dsn~eq68-unusable-axis~1]
TEST_CASE("dsn~eq68-unusable-axis: usable axes are solved as eq68, an unusable one is held and its row dropped",
          "[flightcontrol][eq68]") {
  andi::nn::SeededUniform draw(20261213);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d G = draw_stage1_gain(draw);
    EffectivenessMatrix B = draw_effectiveness(draw);
    const AllocationMatrix T_a = allocation_matrix(draw_schedules(draw));
    const Eigen::Vector3d nu = draw_vector(draw, 10.0), F = draw_vector(draw, 10.0), A = draw_vector(draw, 10.0);
    const Eigen::Vector3d previous = draw_vector(draw, 0.3);
    const Eigen::Vector3d rhs = nu - (F + G * A);
    const Eigen::Matrix3d M = G * B * T_a;
    // Every axis usable: the strict solve, to the residual allowance of eq68 scaled by the terms.
    const double scale = M.cwiseAbs().maxCoeff() * 1.0 + rhs.cwiseAbs().maxCoeff();
    if (reciprocal_condition_number(M) >= min_reciprocal_condition) {
      const HeldAxisControl all = effective_control_holding_unusable_axes(nu, F, G, A, B, T_a, previous);
      const bool none_held = !all.held[0] && !all.held[1] && !all.held[2];
      if (none_held) {
        const Eigen::Vector3d strict = effective_control(nu, F, G, A, B, T_a);
        CHECK((M * all.u_e - rhs).cwiseAbs().maxCoeff() <= 1e3 * kEps * scale * (1.0 + all.u_e.cwiseAbs().maxCoeff()));
        CHECK((all.u_e - strict).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + strict.cwiseAbs().maxCoeff()));
      }
    }
    // The rudder and yaw nozzles reversed: yaw is held at its previous value, roll and pitch meet
    // their rows of eq68 exactly with the held yaw on the right side.
    EffectivenessMatrix reversed = B;
    reversed.row(2) *= -1.0;
    reversed(2, e::differential_stabilator) = B(2, e::differential_stabilator);
    const HeldAxisControl held = effective_control_holding_unusable_axes(nu, F, G, A, reversed, T_a, previous);
    REQUIRE(held.held[2]);
    CHECK(held.u_e(2) == previous(2));
    if (!held.held[0] && !held.held[1]) {
      const Eigen::Matrix3d Mr = G * reversed * T_a;
      const Eigen::Vector3d residual = Mr * held.u_e - (nu - (F + G * A));
      const double scale_r =
          Mr.cwiseAbs().maxCoeff() * (1.0 + held.u_e.cwiseAbs().maxCoeff()) + rhs.cwiseAbs().maxCoeff();
      CHECK(std::abs(residual(0)) <= 1e3 * kEps * scale_r);
      CHECK(std::abs(residual(1)) <= 1e3 * kEps * scale_r);
    }
  }
}
