#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "andi/nn/weight_laws.hpp"
#include "andi/core/require.hpp"
#include "support/random.hpp"

using namespace andi::nn;
using andi::testing::random_matrix;
using andi::testing::random_spd;

namespace {

// A generated case: network, estimates, initial guesses, input, training signal, gains.
struct LawCase {
  Eigen::VectorXd a;
  ShlWeights current;
  ShlWeights initial;
  Eigen::VectorXd mu;
  Eigen::RowVectorXd r;
  AdaptationGains gains;
};

LawCase generate_case() {
  const auto n1 = *rc::gen::inRange<Eigen::Index>(0, 7);
  const auto n2 = *rc::gen::inRange<Eigen::Index>(1, 9);
  const auto n3 = *rc::gen::inRange<Eigen::Index>(1, 4);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  LawCase c;
  c.a = draw_activation_potentials(n2, seed);
  c.current = {random_matrix(n1 + 1, n2, seed + 1, 2.0), random_matrix(n2 + 1, n3, seed + 2, 2.0)};
  c.initial = {random_matrix(n1 + 1, n2, seed + 3), random_matrix(n2 + 1, n3, seed + 4)};
  c.mu = random_matrix(n1 + 1, 1, seed + 5, 3.0);
  c.mu(0) = 1.0;  // the bias input
  c.r = random_matrix(1, n3, seed + 6, 5.0);
  c.gains = {random_spd(n1 + 1, seed + 7, 4.0), random_spd(n2 + 1, seed + 8, 4.0),
             0.1 + random_matrix(1, 1, seed + 9)(0, 0) * 0.05, 0.2 + random_matrix(1, 1, seed + 10)(0, 0) * 0.05};
  return c;
}

// f(V, W) = r nu_ad: the scalar whose negative gradient the laws follow.
double r_times_output(const LawCase& c, const ShlWeights& w) { return (c.r * evaluate(c.a, w, c.mu).nu_ad)(0); }

// The central-difference gradient of f with respect to one layer (member V or W), step h.
Eigen::MatrixXd layer_gradient(const LawCase& c, Eigen::MatrixXd ShlWeights::*layer, double h) {
  const Eigen::MatrixXd& at = c.current.*layer;
  Eigen::MatrixXd grad(at.rows(), at.cols());
  for (Eigen::Index i = 0; i < at.rows(); ++i) {
    for (Eigen::Index j = 0; j < at.cols(); ++j) {
      ShlWeights plus = c.current, minus = c.current;
      (plus.*layer)(i, j) += h;
      (minus.*layer)(i, j) -= h;
      grad(i, j) = (r_times_output(c, plus) - r_times_output(c, minus)) / (2 * h);
    }
  }
  return grad;
}

}  // namespace

// [utest->req~eq13~1]
TEST_CASE(
    "eq13: the V law is the negative gradient of r nu_ad plus leakage, the W law is the gradient less "
    "sigma' Vhat^T mu r, plus leakage",
    "[nn][weight-laws][property]") {
  rc::prop("finite-difference gradients, sign and scaling", [] {
    const LawCase c = generate_case();
    const NetworkEvaluation at = evaluate(c.a, c.current, c.mu);
    const WeightRates rates = weight_rates(c.mu, at, c.r, c.current, c.initial, c.gains);

    // Central differences with h = 1e-5; f is smooth with third derivatives bounded by
    // |r| |W| |mu|^3 a^3 (< 5 * 6 * 27 * 0.125 here), so the truncation error is below
    // h^2 / 6 * 1e2 = 2e-9 and rounding below 2 eps |f| / h ~ 1e-10 * |f|.
    const double h = 1e-5;
    const double scale = 1.0 + std::abs(r_times_output(c, c.current));
    const Eigen::MatrixXd grad_V = layer_gradient(c, &ShlWeights::V, h);
    const Eigen::MatrixXd grad_W = layer_gradient(c, &ShlWeights::W, h);
    const Eigen::MatrixXd expected_V_dot = -c.gains.Gamma_v * (grad_V + c.gains.kappa_v * (c.current.V - c.initial.V));
    const Eigen::MatrixXd expected_W_dot = -c.gains.Gamma_w * (grad_W - at.hidden.sigma_prime * at.hidden.z * c.r +
                                                               c.gains.kappa_w * (c.current.W - c.initial.W));
    const double tol_V = 1e-7 * scale * c.gains.Gamma_v.norm();
    const double tol_W = 1e-7 * scale * c.gains.Gamma_w.norm();
    RC_ASSERT((rates.V_dot - expected_V_dot).cwiseAbs().maxCoeff() <= tol_V);
    RC_ASSERT((rates.W_dot - expected_W_dot).cwiseAbs().maxCoeff() <= tol_W);
  });
}

// [utest->req~eq13~1]
TEST_CASE("eq13: the trace identity that eqA2-eqA3 rely on holds for any weight errors",
          "[nn][weight-laws][property]") {
  rc::prop("-tr(Wt^T Gw^-1 What_dot) - tr(Vt^T Gv^-1 Vhat_dot) = r[...] + kappa terms", [] {
    const LawCase c = generate_case();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const Eigen::MatrixXd W_tilde = random_matrix(c.current.W.rows(), c.current.W.cols(), seed);
    const Eigen::MatrixXd V_tilde = random_matrix(c.current.V.rows(), c.current.V.cols(), seed + 1);
    const NetworkEvaluation at = evaluate(c.a, c.current, c.mu);
    const WeightRates rates = weight_rates(c.mu, at, c.r, c.current, c.initial, c.gains);
    const double lhs = -(W_tilde.transpose() * c.gains.Gamma_w.inverse() * rates.W_dot).trace() -
                       (V_tilde.transpose() * c.gains.Gamma_v.inverse() * rates.V_dot).trace();
    const Eigen::VectorXd sigma_term = at.hidden.sigma_bar - at.hidden.sigma_prime * at.hidden.z;
    const double rhs = (c.r * (W_tilde.transpose() * sigma_term +
                               c.current.W.transpose() * at.hidden.sigma_prime * V_tilde.transpose() * c.mu))(0) +
                       c.gains.kappa_w * (W_tilde.transpose() * (c.current.W - c.initial.W)).trace() +
                       c.gains.kappa_v * (V_tilde.transpose() * (c.current.V - c.initial.V)).trace();
    // Rounding only: a few products of matrices of norm <= 10, and inverses of SPD gains with
    // condition number <= 5.
    RC_ASSERT(std::abs(lhs - rhs) <= 1e-10 * (1.0 + std::abs(lhs) + std::abs(rhs)));
  });
}

// [utest->req~eq13~1]
TEST_CASE("eq13: no error and weights at their guesses give zero rates, kappa pulls towards the guesses",
          "[nn][weight-laws]") {
  const Eigen::VectorXd a = draw_activation_potentials(4, 3);
  const ShlWeights guess{random_matrix(3, 4, 11), random_matrix(5, 2, 12)};
  const AdaptationGains gains = AdaptationGains::scalar(2, 4, 5.0, 4.0, 0.1, 0.1);
  const Eigen::Vector3d mu(1.0, 0.3, -0.7);
  const Eigen::RowVector2d zero = Eigen::RowVector2d::Zero();
  const WeightRates at_rest = weight_rates(mu, evaluate(a, guess, mu), zero, guess, guess, gains);
  CHECK(at_rest.V_dot.isZero(0.0));
  CHECK(at_rest.W_dot.isZero(0.0));

  ShlWeights moved = guess;
  moved.W.array() += 1.0;
  const WeightRates leak = weight_rates(mu, evaluate(a, moved, mu), zero, moved, guess, gains);
  CHECK(leak.W_dot.isApprox(Eigen::MatrixXd::Constant(5, 2, -4.0 * 0.1), 1e-15));  // -Gamma_w kappa_w (W - W0)
}

// [utest->dsn~eq13-observer-error~1]
// [utest->dsn~eq13-lyapunov-matrix~1]
TEST_CASE("training signal: Ehat^T P B, one entry per network output", "[nn][weight-laws]") {
  // Two channels, r = (2, 1): Ehat = (e1, e1dot, e2), B picks the last state of each chain.
  const Eigen::Vector3d E_hat(0.1, -0.2, 0.3);
  Eigen::MatrixXd P(3, 3);
  P << 222.75, 20.25, 0.0, 20.25, 4.5, 0.0, 0.0, 0.0, 2.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, 2);
  B(1, 0) = 1.0;
  B(2, 1) = 1.0;
  const Eigen::RowVectorXd r = training_signal(E_hat, P, B);
  REQUIRE(r.size() == 2);
  CHECK(r(0) == Approx(0.1 * 20.25 - 0.2 * 4.5));
  CHECK(r(1) == Approx(0.6));
  CHECK_THROWS_AS(training_signal(Eigen::Vector2d::Zero(), P, B), NetworkInputError);
}

// [utest->dsn~eq13-adaptation-gain-shape~1]
TEST_CASE("gains: SPD matrices of the layer sizes and positive kappas, else refused", "[nn][weight-laws]") {
  const ShlWeights w{Eigen::MatrixXd::Zero(24, 10), Eigen::MatrixXd::Zero(11, 1)};
  const AdaptationGains table1_alpha = AdaptationGains::scalar(23, 10, 5.0, 4.0, 0.1, 0.1);
  CHECK_NOTHROW(validate(table1_alpha, w));
  CHECK(table1_alpha.Gamma_v.isApprox(5.0 * Eigen::MatrixXd::Identity(24, 24)));
  AdaptationGains bad = table1_alpha;
  bad.Gamma_w(0, 1) = 1.0;  // not symmetric
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("Gamma_w must be symmetric positive definite"));
  bad = table1_alpha;
  bad.Gamma_v *= -1.0;
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("Gamma_v"));
  bad = table1_alpha;
  bad.kappa_v = 0.0;
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("kappa_v = 0"));
}

// [utest->dsn~eq13-discrete-update~1]
TEST_CASE("discrete update: forward Euler from the old weights at the frame length", "[nn][weight-laws]") {
  const ShlWeights w{Eigen::MatrixXd::Constant(2, 1, 1.0), Eigen::MatrixXd::Constant(2, 1, -1.0)};
  const WeightRates rates{Eigen::MatrixXd::Constant(2, 1, 3.0), Eigen::MatrixXd::Constant(2, 1, 5.0)};
  const ShlWeights next = euler_step(w, rates, 0.01);
  CHECK(next.V.isApprox(Eigen::MatrixXd::Constant(2, 1, 1.03)));
  CHECK(next.W.isApprox(Eigen::MatrixXd::Constant(2, 1, -0.95)));
  CHECK_THROWS_AS(euler_step(w, rates, 0.0), NetworkInputError);
}

// [utest->dsn~eq13-adaptation-gain-shape~1]
TEST_CASE(
    "gains: a Gamma of the wrong size, not square, not finite or not positive definite, and a kappa_w that "
    "is not positive and finite, are refused naming the layer size",
    "[nn][weight-laws]") {
  const ShlWeights w{Eigen::MatrixXd::Zero(24, 10), Eigen::MatrixXd::Zero(11, 1)};
  const AdaptationGains good = AdaptationGains::scalar(23, 10, 5.0, 4.0, 0.1, 0.1);
  AdaptationGains bad = good;
  bad.Gamma_v = Eigen::MatrixXd::Identity(23, 23);
  CHECK_THROWS_AS(validate(bad, w), NetworkInputError);
  CHECK_THROWS_WITH(validate(bad, w),
                    Catch::Contains("Gamma_v must be symmetric positive definite of size n1 + 1 = 24"));
  bad.Gamma_v = Eigen::MatrixXd::Identity(24, 23);
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("Gamma_v must be symmetric positive definite"));
  bad = good;
  // A NaN gain with the traps on: all_finite is quiet and refuses it before any arithmetic.
  bad.Gamma_v(3, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("Gamma_v must be symmetric positive definite"));
  bad = good;
  bad.Gamma_w = Eigen::MatrixXd::Identity(10, 10);
  CHECK_THROWS_AS(validate(bad, w), NetworkInputError);
  CHECK_THROWS_WITH(validate(bad, w),
                    Catch::Contains("Gamma_w must be symmetric positive definite of size n2 + 1 = 11"));
  bad = good;
  bad.Gamma_w(4, 4) = 0.0;  // symmetric but singular: the Cholesky factorisation fails
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("Gamma_w must be symmetric positive definite"));
  bad = good;
  bad.kappa_w = -0.5;
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("kappa_v = 0.100000 and kappa_w = -0.500000 must be positive"));
  bad = good;
  bad.kappa_v = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validate(bad, w), Catch::Contains("kappa_v = inf"));
  bad = good;
  bad.kappa_w = std::numeric_limits<double>::quiet_NaN();  // std::isgreater: quiet on NaN
  CHECK_THROWS_AS(validate(bad, w), NetworkInputError);
}

// [utest->dsn~eq13-lyapunov-matrix~1]
TEST_CASE("training signal: a P that is not square or a B of another height is refused with the sizes named",
          "[nn][weight-laws]") {
  const Eigen::Vector3d E_hat(0.1, -0.2, 0.3);
  CHECK_THROWS_AS(training_signal(E_hat, Eigen::MatrixXd::Identity(3, 2), Eigen::MatrixXd::Zero(3, 2)),
                  NetworkInputError);
  CHECK_THROWS_WITH(training_signal(E_hat, Eigen::MatrixXd::Identity(3, 2), Eigen::MatrixXd::Zero(3, 2)),
                    Catch::Contains("Ehat has 3 entries, P is 3x2, B has 3 rows"));
  CHECK_THROWS_WITH(training_signal(E_hat, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Zero(2, 2)),
                    Catch::Contains("P is 3x3, B has 2 rows"));
}

// [utest->req~eq13~1]
TEST_CASE(
    "eq13: sizes of mu, r, weights, guesses and gains that disagree are refused, a gain that is not diagonal "
    "multiplies the bracket as a dense matrix",
    "[nn][weight-laws]") {
  // n1 = 1, n2 = 2, n3 = 1.
  const Eigen::Vector2d a(0.2, 0.4);
  const ShlWeights current{random_matrix(2, 2, 11), random_matrix(3, 1, 12)};
  const ShlWeights initial{random_matrix(2, 2, 13), random_matrix(3, 1, 14)};
  const Eigen::Vector2d mu(1.0, 0.7);
  const Eigen::RowVectorXd r = Eigen::RowVectorXd::Constant(1, 0.3);
  const NetworkEvaluation at = evaluate(a, current, mu);
  const AdaptationGains identity = AdaptationGains::scalar(1, 2, 1.0, 1.0, 0.1, 0.2);
  const WeightRates unit = weight_rates(mu, at, r, current, initial, identity);
  // Upper triangular (not symmetric: weight_rates does not validate the gains): the diagonal
  // shortcut must see the entry above the diagonal of column 1.
  AdaptationGains upper = identity;
  upper.Gamma_v(0, 1) = 0.5;
  upper.Gamma_w(1, 2) = -0.25;
  const WeightRates dense = weight_rates(mu, at, r, current, initial, upper);
  // -(G M) = G (-M) exactly: the same products with every sign flipped.
  CHECK(dense.V_dot == upper.Gamma_v * unit.V_dot);
  CHECK(dense.W_dot == upper.Gamma_w * unit.W_dot);
  CHECK(dense.V_dot != unit.V_dot);

  const char* const sizes = "weight law (req~eq13~1): sizes of mu, r, weights, initial guesses and gains disagree";
  const auto refuse = [&](const Eigen::VectorXd& m, const Eigen::RowVectorXd& rr, const ShlWeights& init,
                          const AdaptationGains& g) {
    CHECK_THROWS_AS(weight_rates(m, at, rr, current, init, g), NetworkInputError);
    CHECK_THROWS_WITH(weight_rates(m, at, rr, current, init, g), Catch::Contains(sizes));
  };
  refuse(mu, Eigen::RowVectorXd::Zero(2), initial, identity);
  refuse(Eigen::Vector3d(1.0, 0.7, 0.1), r, initial, identity);
  refuse(mu, r, {Eigen::MatrixXd::Zero(3, 2), initial.W}, identity);
  refuse(mu, r, {Eigen::MatrixXd::Zero(2, 3), initial.W}, identity);
  refuse(mu, r, {initial.V, Eigen::MatrixXd::Zero(2, 1)}, identity);
  refuse(mu, r, {initial.V, Eigen::MatrixXd::Zero(3, 2)}, identity);
  refuse(mu, r, initial, AdaptationGains::scalar(2, 2, 1.0, 1.0, 0.1, 0.2));
  refuse(mu, r, initial, AdaptationGains::scalar(1, 3, 1.0, 1.0, 0.1, 0.2));
}

// [utest->dsn~eq13-discrete-update~1]
TEST_CASE("discrete update: a negative, infinite or NaN frame length is refused with its value", "[nn][weight-laws]") {
  const ShlWeights w{Eigen::MatrixXd::Constant(2, 1, 1.0), Eigen::MatrixXd::Constant(2, 1, -1.0)};
  const WeightRates rates{Eigen::MatrixXd::Constant(2, 1, 3.0), Eigen::MatrixXd::Constant(2, 1, 5.0)};
  CHECK_THROWS_WITH(euler_step(w, rates, -0.01), Catch::Contains("step T = -0.010000 s must be positive"));
  CHECK_THROWS_AS(euler_step(w, rates, std::numeric_limits<double>::infinity()), NetworkInputError);
  CHECK_THROWS_WITH(euler_step(w, rates, std::numeric_limits<double>::infinity()), Catch::Contains("step T = inf"));
  // With the traps on: std::isgreater is quiet on NaN.
  CHECK_THROWS_AS(euler_step(w, rates, std::numeric_limits<double>::quiet_NaN()), NetworkInputError);
}
