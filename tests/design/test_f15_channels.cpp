#include <catch2/catch.hpp>

#include <cmath>
#include <unsupported/Eigen/KroneckerProduct>

#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/linalg/spectra.hpp"
#include "design/design_cases.hpp"
#include "support/fp_traps.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::design;
namespace linalg = andi::linalg;
using andi::testing::kEps;
using andi::testing::random_vector;

namespace {

// Forward-error bound of a Lyapunov solve: residual <= 10 n eps ||A|| ||P|| (Bartels-Stewart,
// as in tests/linalg), times ||L^-1|| = 1 / sigma_min(I (x) A^T + A^T (x) I).
double lyapunov_forward_bound(const Eigen::MatrixXd& A, const Eigen::MatrixXd& P) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd K =
      Eigen::kroneckerProduct(I, A.transpose()).eval() + Eigen::kroneckerProduct(A.transpose(), I).eval();
  return 10.0 * static_cast<double>(n) * kEps * A.norm() * P.norm() / linalg::singular_values(K)(n * n - 1);
}

// eq74's closed form of P for A_M = [0 1; -wn^2 -2 zeta wn], Q = diag(zeta wn^5, zeta wn^3).
Eigen::Matrix2d closed_form_P(double wn, double zeta) {
  Eigen::Matrix2d P;
  P << std::pow(wn, 4) * (0.5 + zeta * zeta), 0.5 * zeta * std::pow(wn, 3), 0.5 * zeta * std::pow(wn, 3), 0.5 * wn * wn;
  return P;
}

}  // namespace

// [utest->req~eq73~1]
// [utest->req~eq71~1]
TEST_CASE("eq73: K_P = omega_n^2, K_D = 2 zeta omega_n through eq30, 9 and 9 for the paper's values",
          "[design][f15][property]") {
  const PdGains paper = pd_gains(3.0, 1.5);
  CHECK(paper.K_P == 9.0);
  CHECK(paper.K_D == 9.0);
  andi::testing::for_each_seed("omega_n in [0.5, 10], zeta in [0.2, 3]", [](std::uint64_t seed) {
    andi::nn::SeededUniform draw(seed);
    const double wn = draw.next(0.5, 10.0), zeta = draw.next(0.2, 3.0);
    const PdGains g = pd_gains(wn, zeta);
    REQUIRE(g.K_P == wn * wn);
    REQUIRE(g.K_D == 2.0 * zeta * wn);
    // The reference poles are the roots of s^2 + K_D s + K_P.
    const ReferenceModel model = reference_model({ChannelModel::second_order(wn, zeta)});
    REQUIRE(model.A_M == (Eigen::Matrix2d() << 0.0, 1.0, -g.K_P, -g.K_D).finished());
  });
  CHECK_THROWS_AS(pd_gains(0.0, 1.5), DesignError);
}

// [utest->req~eq71~1]
// [utest->dsn~eq71-observer-estimate~1]
TEST_CASE(
    "eq71: the F-15 K_e is blockdiag(1/tau, [K_P K_D], [K_P K_D]) and nu_dc = K_e Ehat from the 5-state "
    "observer driven by (p_M - p_s, alpha_M - alpha, beta_M - beta)",
    "[design][f15]") {
  const ReferenceModel model = f15_reference_model();
  const MatchingGains gains = matching_gains(model);
  Eigen::MatrixXd K_e = Eigen::MatrixXd::Zero(3, 5);
  K_e(0, 0) = 1.0 / 0.3;
  K_e.block(1, 1, 1, 2) << 9.0, 9.0;
  K_e.block(2, 3, 1, 2) << 9.0, 9.0;
  CHECK(gains.K_e == K_e);
  CHECK(gains.K_r == Eigen::Vector3d(1.0 / 0.3, 9.0, 9.0).asDiagonal().toDenseMatrix());
  const IntegratorChain chain = integrator_chain(model.r);
  CHECK(chain.A - chain.B * gains.K_e == model.A_M);  // eq30 for both channel types

  // A few frames of the observer on a measured error, then the PD law on its state.
  const ObserverDesign observer = observer_design(model, 3.0);
  const Eigen::VectorXd y_M = (Eigen::VectorXd(5) << 0.05, 0.6, 0.1, 0.02, -0.01).finished();
  const Eigen::Vector3d y(0.03, 0.55, 0.01);  // p_s, alpha, beta
  Eigen::VectorXd E_hat = Eigen::VectorXd::Zero(5);
  for (int k = 0; k < 5; ++k) E_hat = observer_step(model, observer, E_hat, measured_error(model.r, y_M, y), 0.01);
  REQUIRE(E_hat.size() == 5);
  const Pseudocontrol p = pseudocontrol(gains, E_hat, y_M, Eigen::Vector3d(0.1, 0.7, 0.0), Eigen::Vector3d::Zero());
  // Pitch: 9 e + 9 e_dot, two products and a sum.
  CHECK(std::abs(p.nu_dc(kPitchChannel) - (9.0 * E_hat(1) + 9.0 * E_hat(2))) <=
        4.0 * kEps * 9.0 * E_hat.segment(1, 2).cwiseAbs().sum());
  CHECK(std::abs(p.nu_dc(kRollChannel) - E_hat(0) / 0.3) <= 4.0 * kEps * std::abs(E_hat(0) / 0.3));
  CHECK(E_hat(2) != 0.0);  // the derivative estimate is not measured, the observer supplies it
}

// [utest->dsn~eq71-roll-channel~1]
TEST_CASE("dsn~eq71-roll-channel: the scalar roll blocks, P_p = Q_p tau / 2, and the roll pseudocontrol",
          "[design][f15]") {
  const double tau = 0.3;
  const ReferenceModel model = f15_reference_model();
  const IntegratorChain chain = integrator_chain(model.r);
  const MatchingGains gains = matching_gains(model);
  CHECK(chain.A(0, 0) == 0.0);
  CHECK(chain.B(0, 0) == 1.0);
  CHECK(chain.C(0, 0) == 1.0);
  CHECK(model.A_M(0, 0) == Approx(-10.0 / 3.0).epsilon(2 * kEps));  // 1/0.3 rounds within an ulp of 10/3
  CHECK(model.A_M(0, 0) == -(1.0 / tau));
  CHECK(model.B_M(0, 0) == 1.0 / tau);
  CHECK(gains.K_e(0, 0) == 1.0 / tau);
  CHECK(gains.K_r(0, 0) == 1.0 / tau);
  for (const double Q_p : {1.0 / tau, 1.0 / (tau * tau), 7.0}) {
    const Eigen::MatrixXd P = reference_lyapunov_matrix(model, f15_lyapunov_weight(Q_p));
    CHECK(P(0, 0) == Approx(Q_p * tau / 2.0).epsilon(8 * kEps));
  }
  // nu_p = K_e,p Ehat_p + (p_c - p_M) / tau - nu_ad,p = p_M_dot (unhedged) + K_e,p Ehat_p - nu_ad,p.
  const Eigen::VectorXd y_M = (Eigen::VectorXd(5) << 0.2, 0.0, 0.0, 0.0, 0.0).finished();
  const Eigen::VectorXd E_hat = (Eigen::VectorXd(5) << 0.05, 0.0, 0.0, 0.0, 0.0).finished();
  const Eigen::Vector3d y_c(0.5, 0.0, 0.0), nu_ad(0.1, 0.0, 0.0);
  const Pseudocontrol p = pseudocontrol(gains, E_hat, y_M, y_c, nu_ad);
  CHECK(p.nu(0) == Approx(0.05 / tau + (0.5 - 0.2) / tau - 0.1).epsilon(8 * kEps));
  CHECK(p.nu(0) == Approx(reference_model_derivative(model, y_M, y_c)(0) + 0.05 / tau - 0.1).epsilon(8 * kEps));
}

// [utest->req~eq74~1]
// [utest->dsn~eq74-q-value~1]
// [utest->req~eq32~1]
TEST_CASE("eq74: Q = diag(364.5, 40.5), P = [[222.75, 20.25], [20.25, 4.5]], ||P B|| = 20.74 for the pitch channel",
          "[design][f15]") {
  const Eigen::MatrixXd Q = second_order_lyapunov_weight(3.0, 1.5);
  CHECK(Q(0, 0) == 364.5);  // 1.5 * 243, exact in binary
  CHECK(Q(0, 0) != 364.3);  // the printed value
  CHECK(Q(1, 1) == 40.5);
  CHECK(Q(0, 1) == 0.0);
  CHECK(Q(1, 0) == 0.0);

  const ReferenceModel model = f15_reference_model();
  const Eigen::MatrixXd P = reference_lyapunov_matrix(model, f15_lyapunov_weight(1.0 / 0.3));
  const Eigen::MatrixXd P_pitch = P.block(1, 1, 2, 2);
  const Eigen::MatrixXd A_pitch = model.A_M.block(1, 1, 2, 2);
  const double bound = lyapunov_forward_bound(A_pitch, P_pitch);
  INFO("forward-error bound " << bound);
  CHECK((P_pitch - (Eigen::Matrix2d() << 222.75, 20.25, 20.25, 4.5).finished()).cwiseAbs().maxCoeff() <= bound);
  CHECK((P.block(3, 3, 2, 2) - P_pitch).cwiseAbs().maxCoeff() == 0.0);  // same channel design, same solve
  // Exactly block-diagonal (solved per channel).
  CHECK(P.block(0, 1, 1, 4).isZero(0.0));
  CHECK(P.block(1, 3, 2, 2).isZero(0.0));

  const Eigen::VectorXd PB = (P * integrator_chain(model.r).B).col(kPitchChannel);
  CHECK(PB.segment(1, 2).isApprox(Eigen::Vector2d(20.25, 4.5), 1e-14));
  CHECK(PB.segment(1, 2).norm() == Approx(std::sqrt(20.25 * 20.25 + 4.5 * 4.5)).epsilon(1e-14));
  CHECK(PB.segment(1, 2).norm() == Approx(20.74).margin(0.005));  // the paper's two decimals
  CHECK(std::abs(PB.segment(1, 2).norm() - 20.744) < 5e-4);
}

// [utest->req~eq74~1]
TEST_CASE("eq74: the closed form of P over generated omega_n and zeta", "[design][f15][property]") {
  andi::testing::for_each_seed("omega_n in [0.5, 10], zeta in [0.2, 3]", [](std::uint64_t seed) {
    andi::nn::SeededUniform draw(seed);
    const double wn = draw.next(0.5, 10.0), zeta = draw.next(0.2, 3.0);
    const ReferenceModel model = reference_model({ChannelModel::second_order(wn, zeta)});
    const Eigen::MatrixXd Q = second_order_lyapunov_weight(wn, zeta);
    // zeta wn^5 and zeta wn^3, to the rounding of a product of six factors.
    REQUIRE(std::abs(Q(0, 0) - zeta * std::pow(wn, 5)) <= 8.0 * kEps * Q(0, 0));
    REQUIRE(std::abs(Q(1, 1) - zeta * std::pow(wn, 3)) <= 8.0 * kEps * Q(1, 1));
    const Eigen::MatrixXd P = reference_lyapunov_matrix(model, Q);
    const Eigen::Matrix2d expected = closed_form_P(wn, zeta);
    // The closed form itself is rounded too: a few eps of its entries.
    const double tol = lyapunov_forward_bound(model.A_M, P) + 8.0 * kEps * expected.norm();
    REQUIRE((P - expected).cwiseAbs().maxCoeff() <= tol);
    // P B = wn^2 / 2 (zeta wn, 1).
    REQUIRE(std::abs(P(1, 1) - 0.5 * wn * wn) <= tol);
  });
}

// [utest->dsn~eq74-roll-channel-q~1]
TEST_CASE("dsn~eq74-roll-channel-q: the roll weight is a required, positive argument", "[design][f15]") {
  const Eigen::MatrixXd Q = f15_lyapunov_weight(2.5);
  CHECK(Q(0, 0) == 2.5);
  CHECK(Q.block(1, 1, 2, 2) == second_order_lyapunov_weight(3.0, 1.5));
  CHECK(Q.block(3, 3, 2, 2) == second_order_lyapunov_weight(3.0, 1.5));
  CHECK((Q.array() != 0.0).count() == 5);
  CHECK_THROWS_WITH(f15_lyapunov_weight(0.0),
                    Catch::Contains("Q_roll = 0") && Catch::Contains("dsn~eq74-roll-channel-q~1"));
  CHECK_THROWS_AS(f15_lyapunov_weight(-1.0), DesignError);
  {
    // A NaN on purpose: the check's ordered comparison (Q_roll > 0) raises FE_INVALID, as IEEE 754
    // says it must, so the runner's trap is off for this call (dsn~test-fp-traps~1, finding F4).
    const andi::testing::FpTrapsOff nan_input;
    CHECK_THROWS_AS(f15_lyapunov_weight(std::nan("")), DesignError);
  }
  CHECK_THROWS_AS(second_order_lyapunov_weight(3.0, 0.0), DesignError);
}

// [utest->req~eq72~1]
// [utest->dsn~eq72-error-dynamics-form~1]
TEST_CASE(
    "eq72: the second-order blocks of eq31, the printed B(nu - Delta) is B_e(nu_ad - Delta) with d = 0 and "
    "Etilde = 0, and is not true for the full nu",
    "[design][f15][property]") {
  andi::testing::for_each_seed("random errors and signals", [](std::uint64_t seed) -> bool {
    const ReferenceModel model = f15_reference_model();
    const MatchingGains gains = matching_gains(model);
    const Eigen::VectorXd E = random_vector(5, seed, 0.5);
    const Eigen::VectorXd Delta = random_vector(3, seed + 1, 5.0), nu_ad = random_vector(3, seed + 2, 5.0);
    const Eigen::VectorXd d = random_vector(3, seed + 3), E_tilde = random_vector(5, seed + 4, 0.2);
    const Eigen::Vector2d B_e(0.0, 1.0);
    // Terms of size <= 9 * 0.5 * 2 + 5 + 5 + 1 + 9 * 0.2 * 2 < 30; a few roundings.
    const double tol = 16.0 * kEps * 30.0;
    for (const Eigen::Index i : {kPitchChannel, kDirectionalChannel}) {
      const Eigen::Index o = model.r.offset(i);
      const Eigen::Matrix2d A_Mi = (Eigen::Matrix2d() << 0.0, 1.0, -9.0, -9.0).finished();
      const Eigen::Vector2d E_i = E.segment(o, 2);
      // General form: A_Mi E_i - B_e (Delta_i - nu_ad,i + d_i - K_e,i Etilde_i).
      const Eigen::VectorXd full = tracking_error_derivative(model, gains, E, {Delta, nu_ad, d, E_tilde});
      const double w = Delta(i) - nu_ad(i) + d(i) - 9.0 * (E_tilde(o) + E_tilde(o + 1));
      REQUIRE((full.segment(o, 2) - (A_Mi * E_i - B_e * w)).cwiseAbs().maxCoeff() <= tol);
      // The printed form with nu = nu_ad, d = 0, Etilde = 0.
      const Eigen::VectorXd printed =
          tracking_error_derivative(model, gains, E, {Delta, nu_ad, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(5)});
      REQUIRE((printed.segment(o, 2) - (A_Mi * E_i + B_e * (nu_ad(i) - Delta(i)))).cwiseAbs().maxCoeff() <= tol);
    }
    // With nu the full pseudocontrol of eq27 the printed form is wrong: nu cancels in E_dot.
    const Eigen::VectorXd y_M = random_vector(5, seed + 5), E_hat = random_vector(5, seed + 6, 0.5);
    const Pseudocontrol p = pseudocontrol(gains, E_hat, y_M, random_vector(3, seed + 7), nu_ad);
    const Eigen::VectorXd printed =
        tracking_error_derivative(model, gains, E, {Delta, nu_ad, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(5)});
    if (!(std::abs(p.nu(kPitchChannel) - nu_ad(kPitchChannel)) > 1e-6))
      return false;  // the case does not apply: draw another
    REQUIRE(std::abs(printed(2) - (model.A_M.row(2).dot(E) + p.nu(kPitchChannel) - Delta(kPitchChannel))) > 1e-9);
    return true;
  });
}
