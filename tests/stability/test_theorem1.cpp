#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>
#include <vector>

#include "andi/design/f15_channels.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/stability/theorem1.hpp"
#include "stability/stability_cases.hpp"
#include "support/fp_traps.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::stability;
using andi::testing::draw_constants;
using andi::testing::draw_sample;
using andi::testing::generate_stability_case;
using andi::testing::kEps;
using andi::testing::random_matrix;
using andi::testing::StabilityCase;
namespace design = andi::design;
namespace nn = andi::nn;
namespace linalg = andi::linalg;

namespace {

// The F-15 pitch channel alone (m = 1, r = 2; dsn~eq37-per-channel~1): omega_n = 3, zeta = 1.5,
// Q of eq74, an observer inside the window (8, 25.46) of dsn~eq35-observer-error-matrix~1,
// Qtilde = I, Table 1's alpha row (Gamma_v = 5, Gamma_w = 4, kappa = 0.1, n1 = 23, n2 = 10), and
// all NN and disturbance constants zero (the most favourable case for the printed bound).
Theorem1Inputs pitch_channel_inputs() {
  const design::ReferenceModel model = design::reference_model({design::ChannelModel::second_order(3.0, 1.5)});
  Theorem1Inputs in;
  set_linear_design(in, model, design::matching_gains(model), design::observer_design(model, 10.0));
  set_adaptation_gains(in, nn::AdaptationGains::scalar(23, 10, 5.0, 4.0, 0.1, 0.1));
  in.Q = design::second_order_lyapunov_weight(3.0, 1.5);
  in.Q_tilde = Eigen::MatrixXd::Identity(2, 2);
  in.alpha1 = std::sqrt(11.0);
  in.R = 1.0;
  return in;
}

// A random unit vector of size n from a seed.
Eigen::VectorXd unit_vector(Eigen::Index n, std::uint64_t seed) {
  Eigen::VectorXd v = random_matrix(n, 1, seed);
  return v / v.norm();
}

double rel_gap(double a, double b) { return std::abs(a - b) / (std::abs(a) + std::abs(b) + 1e-300); }

}  // namespace

// [utest->req~eq46~1]
// [utest->req~eq45~1]
// [utest->dsn~eq46-positivity~1]
// [utest->req~thm1~1]
// [utest->dsn~eq45-completion-of-squares~1]
TEST_CASE(
    "Theorem 1 hand values: the paper's pitch channel, P of eq32, ||PB||, and no printed, repaired or "
    "quadratic-form bound",
    "[stability][theorem1]") {
  const Theorem1Report r = theorem1(pitch_channel_inputs());
  // eq32 with Q = diag(364.5, 40.5): P = [[222.75, 20.25], [20.25, 4.5]] (dsn~eq46-lambda1-never-real~1).
  CHECK(r.P(0, 0) == Approx(222.75).epsilon(1e-12));
  CHECK(r.P(0, 1) == Approx(20.25).epsilon(1e-12));
  CHECK(r.P(1, 0) == Approx(20.25).epsilon(1e-12));
  CHECK(r.P(1, 1) == Approx(4.5).epsilon(1e-12));
  CHECK(r.constants.b == Approx(std::sqrt(20.25 * 20.25 + 4.5 * 4.5)).epsilon(1e-12));
  CHECK(r.constants.b == Approx(20.744).margin(5e-4));
  CHECK(r.norm_K_e == Approx(9.0 * std::sqrt(2.0)).epsilon(1e-14));
  CHECK(r.constants.k_em == r.norm_K_e);
  CHECK(r.constants.lambda_min_Q == Approx(40.5).epsilon(1e-14));
  CHECK(r.constants.p_a >= r.constants.b);
  CHECK(r.constants.kappa_a == 0.1);
  // dsn~eq46-positivity~1: Lambda_3^2 <= 0.1 - 2 sqrt(11) 20.74 = -137.5 for Table 1's values.
  CHECK(r.printed.Lambda3_sq <= 0.1 - 2.0 * std::sqrt(11.0) * r.constants.b);
  CHECK(r.printed.Lambda3_sq == Approx(-137.5).margin(1e-3));
  // dsn~eq46-lambda1-never-real~1: Lambda_1^2 = 40.5 - 2 p_a k_em <= 40.5 - 528 < 0.
  CHECK(r.printed.Lambda1_sq <= 40.5 - 2.0 * r.constants.b * 9.0 * std::sqrt(2.0));
  CHECK(r.printed.Lambda1_sq < -487.5);
  CHECK(r.repaired.Lambda1_sq < 0.0);
  // With all NN constants zero the two variants agree (the conditions of the printed step hold).
  CHECK(r.printed.Lambda1_sq == r.repaired.Lambda1_sq);
  CHECK(r.printed.Lambda2_sq == r.repaired.Lambda2_sq);
  CHECK(r.printed.Lambda3_sq == r.repaired.Lambda3_sq);
  CHECK(r.printed.c0 == Approx(2.0 * std::sqrt(11.0) * r.constants.p_a).epsilon(1e-14));
  CHECK(r.repaired.c0 == 0.0);
  // Verdicts: no radius exists, so Assumption 5 cannot be evaluated, with the reason.
  for (const UltimateBound* u : {&r.printed_bound, &r.repaired_bound}) {
    CHECK(u->bound_exists.outcome == Outcome::fails);
    CHECK_FALSE(u->lambda.has_value());
    CHECK_FALSE(u->beta.has_value());
    CHECK(u->assumption5.outcome == Outcome::not_evaluable);
    CHECK(std::isnan(u->assumption5.margin));
    CHECK_THAT(u->assumption5.detail,
               Catch::Contains("Lambda_1^2 = ") && Catch::Contains("<= 0: the " + u->name + " theorem gives no bound"));
  }
  CHECK_THAT(r.printed_bound.assumption5.detail, Catch::Contains("the printed theorem gives no bound"));
  for (const auto& radius : r.printed_radii) CHECK_FALSE(radius.has_value());
  // The quadratic form of dsn~eq45-completion-of-squares~1 has no radius either: H22 <= 0 for
  // every second-order channel with a_1 >= 1 (finding recorded in that item).
  CHECK(r.quadratic.H(1, 1) <= 0.0);
  CHECK(r.quadratic.h <= 0.0);
  CHECK(r.quadratic_bound.assumption5.outcome == Outcome::not_evaluable);
  CHECK_THAT(r.quadratic_bound.assumption5.detail,
             Catch::Contains("lambda_min(H) = ") && Catch::Contains("the quadratic-form bound gives no radius"));
  // The observer window of dsn~eq35-observer-error-matrix~1: A - F C Hurwitz at k_obs = 10.
  CHECK(r.observer_error_stable.holds());
  // alpha = lambda_min(M) R^2 with M of n3 = 1 network: 2 + 2 + 11 + 24 * 10 entries.
  CHECK(r.M.rows() == 2 + 2 + 11 + 240);
  CHECK(r.alpha == Approx(r.chi.c1).epsilon(1e-15));
  const std::string text = format_report(r);
  CHECK_THAT(text, Catch::Contains("||PB|| = 20.744") && Catch::Contains("radius repaired") &&
                       Catch::Contains("cannot be evaluated"));
}

// [utest->dsn~eq37-per-channel~1]
TEST_CASE("dsn~eq37-per-channel: each F-15 channel alone gives the block of the stacked P, one network per channel",
          "[stability][theorem1]") {
  const design::ReferenceModel full = design::f15_reference_model();
  const Eigen::MatrixXd Q_full = design::f15_lyapunov_weight(2.0);
  const Eigen::MatrixXd P_full = design::reference_lyapunov_matrix(full, Q_full);
  for (Eigen::Index i = 0; i < 3; ++i) {
    const design::ReferenceModel channel = design::reference_model({full.channels[static_cast<std::size_t>(i)]});
    const Eigen::Index o = full.r.offset(i), n = full.r.order(i);
    Theorem1Inputs in;
    set_linear_design(in, channel, design::matching_gains(channel), design::observer_design(channel, 10.0));
    set_adaptation_gains(in, nn::AdaptationGains::scalar(23, 10, 3.0, 3.0, 0.1, 0.1));
    in.Q = Q_full.block(o, o, n, n);
    in.Q_tilde = Eigen::MatrixXd::Identity(n, n);
    in.alpha1 = std::sqrt(11.0);
    in.gamma1 = 0.01;  // eq16's gamma1 is positive
    in.R = 1.0;
    const Theorem1Report r = theorem1(in);
    CHECK((r.P - P_full.block(o, o, n, n)).norm() <= 1e-12 * P_full.norm());
    CHECK(in.B.cols() == 1);
    CHECK(r.M.rows() == 2 * n + 11 + 24 * 10);
    // dsn~eq46-lambda1-never-real~1 in every channel, first order (roll) included:
    // Lambda_1^2 <= -gamma1 ||PB|| (1 + gamma2 + d_m) (equality for r = 1, where
    // lambda_min(Q) = 2 ||PB|| ||K_e|| exactly).
    const double slack = in.gamma1 * r.constants.b;
    CHECK(r.printed.Lambda1_sq <= -slack * (1.0 - 1e-9));
    CHECK(r.repaired.Lambda1_sq <= -slack * (1.0 - 1e-9));
    if (n == 1) CHECK(r.printed.Lambda1_sq == Approx(-slack).epsilon(1e-9));
  }
}

// [utest->req~eq45~1]
// [utest->req~eqA8~1]
// [utest->req~eqA9~1]
// [utest->req~eqA10~1]
// [utest->req~eqA11~1]
// [utest->req~eq44~1]
// [utest->req~asm5~1]
// [utest->dsn~asm5-numerical-check~1]
// [utest->dsn~eq40-zeta-and-closed-form~1]
TEST_CASE("eq45, eqA8, eqA10, eq44: the radii, beta and Assumption 5 from hand-computed constants",
          "[stability][theorem1]") {
  CompletionOfSquares c;
  c.Lambda1_sq = 4.0;
  c.Lambda2_sq = 9.0;
  c.Lambda3_sq = 1.0;
  c.c0 = 16.0;
  const ClassKBounds chi{0.5, 2.0};
  const auto radii = eqA8_radii(c);
  REQUIRE(radii[0].has_value());
  CHECK(*radii[0] == 2.0);
  CHECK(*radii[1] == Approx(4.0 / 3.0).epsilon(1e-15));
  CHECK(*radii[2] == 4.0);
  CHECK(c.bound(1.0, 1.0, 1.0) == 2.0);

  const UltimateBound ok = completion_radius(c, chi, 10.0);  // lambda = 4, bound sqrt(2/0.5) 4 = 8
  CHECK(ok.bound_exists.holds());
  CHECK(*ok.lambda == 4.0);
  CHECK(*ok.beta == 32.0);
  CHECK(*ok.ultimate_bound == 8.0);
  CHECK(ok.assumption5.holds());
  CHECK(ok.assumption5.margin == 2.0);
  CHECK(ok.beta_below_alpha.holds());
  CHECK(ok.beta_below_alpha.margin == 50.0 - 32.0);

  const UltimateBound short_R = completion_radius(c, chi, 7.0);
  CHECK(short_R.assumption5.outcome == Outcome::fails);
  CHECK(short_R.assumption5.margin == -1.0);
  CHECK(short_R.beta_below_alpha.outcome == Outcome::fails);
  CHECK(short_R.beta_below_alpha.margin == Approx(0.5 * 49.0 - 32.0));
  CHECK_THAT(short_R.assumption5.detail, Catch::Contains("R = 7") && Catch::Contains("= 8"));

  c.Lambda2_sq = -3.2;
  const UltimateBound none = completion_radius(c, chi, 10.0);
  CHECK(none.bound_exists.outcome == Outcome::fails);
  CHECK(none.bound_exists.margin == -3.2);
  CHECK_FALSE(none.lambda.has_value());
  CHECK(none.assumption5.outcome == Outcome::not_evaluable);
  CHECK(none.assumption5.detail == "Lambda_2^2 = -3.2 <= 0: the repaired theorem gives no bound");
  const auto partial = eqA8_radii(c);
  CHECK(partial[0].has_value());
  CHECK_FALSE(partial[1].has_value());
  CHECK(partial[2].has_value());

  CHECK(assumption5(std::nullopt, chi, 1.0, "why").outcome == Outcome::not_evaluable);
  CHECK(assumption5(std::nullopt, chi, 1.0, "why").detail == "why");
  CHECK(chi.ultimate_bound(3.0) == 6.0);
  CHECK(chi.chi1_inverse(chi.chi1(5.0)) == 5.0);
}

// [utest->dsn~eq45-completion-of-squares~1]
TEST_CASE("dsn~eq45-completion-of-squares: H, g, K0 entry by entry and lambda_H the positive root",
          "[stability][theorem1]") {
  TheoremConstants k;
  k.b = 0.5;
  k.b_tilde = 0.25;
  k.p_a = 0.5;
  k.k_em = 2.0;
  k.kappa_a = 3.0;
  k.lambda_min_Q = 10.0;
  k.lambda_min_Q_tilde = 20.0;
  k.alpha1 = 2.0;
  k.alpha2 = 1.0;
  k.gamma1 = 0.4;
  k.gamma2 = 0.6;
  k.d_m = 0.2;
  k.K0 = 1.5;
  const QuadraticFormBound q = quadratic_form_bound(k);
  Eigen::Matrix3d H;
  H << 10.0, -1.0, -0.2,             //
      -1.0, 20.0 - 1.0, -1.5 - 0.2,  //
      -0.2, -1.7, 3.0;
  CHECK((q.H - H).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(q.g(0) == Approx(2.0 * 0.5 * 0.8));
  CHECK(q.g(1) == Approx(2.0 * 0.75 * 1.0 + 2.0 * 0.5 * 0.6 + 2.0 * 0.25 * 0.2));
  CHECK(q.g(2) == 0.0);
  CHECK(q.K0 == 1.5);
  CHECK(q.h == Approx(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(H).eigenvalues().minCoeff()).epsilon(1e-14));
  REQUIRE(q.h > 0.0);
  const UltimateBound u = quadratic_form_radius(q, ClassKBounds{1.0, 4.0}, 100.0);
  REQUIRE(u.lambda.has_value());
  const double s = *u.lambda, gn = q.g.norm();
  CHECK(-q.h * s * s + gn * s + q.K0 == Approx(0.0).margin(1e-12));
  CHECK(*u.ultimate_bound == Approx(2.0 * s).epsilon(1e-15));
  CHECK(u.assumption5.holds());
  // x^T H x >= h ||x||^2 and g^T x <= |g| ||x||: the bound is negative beyond lambda_H.
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Eigen::Vector3d x = unit_vector(3, seed).cwiseAbs() * s * 1.001;
    CHECK(q.bound(x(0), x(1), x(2)) < 0.0);
  }
}

// [utest->req~eq37~1]
// [utest->dsn~eq37-vec-and-norm~1]
// [utest->req~eq38~1]
// [utest->dsn~eq38-quadratic-form~1]
// [utest->req~eqA1~1]
// [utest->dsn~eqA7-frobenius-block-norm~1]
TEST_CASE(
    "eq37, eq38: vec stacks columns, ||zeta||^2 is the sum of the block norms, the trace form equals "
    "zeta^T M zeta",
    "[stability][theorem1][property]") {
  rc::prop("generated designs and compound errors", [] {
    const StabilityCase c = generate_stability_case();
    const Theorem1Report r = theorem1(c.in);
    const Eigen::Index rt = c.g.model.r.total(), m = c.g.model.r.channels();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const andi::stability::ClosedLoopSample s = draw_sample(rt, m, c.n1, c.n2, seed, 1.0, 0.1, 0.5);
    const CompoundError e = compound_error(s.E, s.E_hat, s.ideal, s.estimate);
    const Eigen::VectorXd zeta = compound_error_vector(e);
    RC_ASSERT(zeta.size() == r.M.rows());
    // Column-major vec: entry (i, j) of Wtilde sits at 2 r_t + j (n2 + 1) + i.
    RC_ASSERT(zeta(2 * rt + (c.n2 + 1) * (m - 1) + c.n2) == e.W_tilde(c.n2, m - 1));
    RC_ASSERT(zeta(2 * rt + (c.n2 + 1) * m + (c.n1 + 1) * (c.n2 - 1)) == e.V_tilde(0, c.n2 - 1));
    const CompoundError back = split_compound_error(zeta, rt, c.n1, c.n2, m);
    RC_ASSERT(back.E == e.E && back.E_tilde == e.E_tilde && back.W_tilde == e.W_tilde && back.V_tilde == e.V_tilde);
    // ||zeta||^2 = ||E||^2 + ||Et||^2 + ||Ztilde||_F^2 with ||Ztilde||_F^2 = ||Wt||_F^2 + ||Vt||_F^2.
    const double z2 = nn::weight_error_block(e.W_tilde, e.V_tilde).squaredNorm();
    RC_ASSERT(std::abs(z2 - (e.W_tilde.squaredNorm() + e.V_tilde.squaredNorm())) <= 8 * kEps * z2);
    RC_ASSERT(std::abs(zeta.squaredNorm() - (e.E.squaredNorm() + e.E_tilde.squaredNorm() + z2)) <=
              8 * kEps * zeta.squaredNorm());
    // The trace form and the quadratic form.
    const LyapunovWeights w = lyapunov_weights(r.P, r.P_tilde, c.adaptation.Gamma_w, c.adaptation.Gamma_v);
    const double L_trace = lyapunov_function(e, w), L_quad = lyapunov_function(zeta, r.M);
    RC_ASSERT(L_trace > 0.0);
    RC_ASSERT(rel_gap(L_trace, L_quad) <= 1e-12);
  });
}

// [utest->req~eq42~1]
// [utest->dsn~eq42-argument-swap~1]
// [utest->req~eq43~1]
// [utest->dsn~eq43-class-k-functions~1]
// [utest->req~eq40~1]
// [utest->dsn~eq40-zeta-and-closed-form~1]
// [utest->req~eqA10~1]
TEST_CASE(
    "eq42, eq43: chi1(|zeta|) <= printed lower bound <= L <= printed upper bound <= chi2(|zeta|), c1, c2 are "
    "the extreme eigenvalues of M, attained on its eigenvectors (alpha, beta)",
    "[stability][theorem1][property]") {
  rc::prop("generated designs and compound errors", [] {
    const StabilityCase c = generate_stability_case();
    const Theorem1Report r = theorem1(c.in);
    const Eigen::Index rt = c.g.model.r.total(), m = c.g.model.r.channels();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const andi::stability::ClosedLoopSample s = draw_sample(rt, m, c.n1, c.n2, seed, 1.0, 0.1, 0.5);
    const CompoundError e = compound_error(s.E, s.E_hat, s.ideal, s.estimate);
    const Eigen::VectorXd zeta = compound_error_vector(e);
    const LyapunovWeights w = lyapunov_weights(r.P, r.P_tilde, c.adaptation.Gamma_w, c.adaptation.Gamma_v);
    const double L = lyapunov_function(zeta, r.M), n = zeta.norm();
    const ComponentBounds printed = component_bounds(e, w);
    const double tol = 1e-12 * L;
    RC_ASSERT(r.chi.chi1(n) <= printed.lower + tol);
    RC_ASSERT(printed.lower <= L + tol);
    RC_ASSERT(L <= printed.upper + tol);
    RC_ASSERT(printed.upper <= r.chi.chi2(n) + tol);
    // c1, c2 against the spectrum of the whole M.
    const linalg::SymmetricEigen eig = linalg::symmetric_eigen(r.M);
    const Eigen::Index last = r.M.rows() - 1;
    RC_ASSERT(rel_gap(r.chi.c1, eig.values(0)) <= 1e-12);
    RC_ASSERT(rel_gap(r.chi.c2, eig.values(last)) <= 1e-12);
    // eq40: alpha = min over the sphere of radius R, attained at the eigenvector of c1; eqA10:
    // beta = max over the sphere of radius lambda, attained at the eigenvector of c2.
    const double R = c.in.R, lambda = 0.37 * R;
    RC_ASSERT(rel_gap(lyapunov_function(Eigen::VectorXd(R * eig.vectors.col(0)), r.M), r.alpha) <= 1e-11);
    RC_ASSERT(rel_gap(lyapunov_function(Eigen::VectorXd(lambda * eig.vectors.col(last)), r.M), r.chi.chi2(lambda)) <=
              1e-11);
    for (std::uint64_t k = 0; k < 20; ++k) {
      const Eigen::VectorXd u = unit_vector(zeta.size(), seed + 100 + k);
      RC_ASSERT(lyapunov_function(Eigen::VectorXd(R * u), r.M) >= r.alpha * (1.0 - 1e-12));
      RC_ASSERT(lyapunov_function(Eigen::VectorXd(lambda * u), r.M) <= r.chi.chi2(lambda) * (1.0 + 1e-12));
    }
  });
}

// [utest->req~eq46~1]
// [utest->req~eqA7~1]
// [utest->dsn~eqA7-completion-of-squares~1]
TEST_CASE("eq46: Lambda_1^2 < 0 on every generated design, printed and repaired (dsn~eq46-lambda1-never-real~1)",
          "[stability][theorem1][property]") {
  rc::prop("generated designs", [] {
    const StabilityCase c = generate_stability_case();
    const Theorem1Report r = theorem1(c.in);
    RC_ASSERT(r.printed.Lambda1_sq < 0.0);
    RC_ASSERT(r.repaired.Lambda1_sq < 0.0);
    RC_ASSERT(r.printed_bound.bound_exists.outcome == Outcome::fails);
    RC_ASSERT(r.repaired_bound.assumption5.outcome == Outcome::not_evaluable);
    RC_ASSERT(!r.printed_radii[0].has_value() && !r.repaired_radii[0].has_value());
    // The common radicand Lambda_3^2 is the same in both variants.
    RC_ASSERT(r.printed.Lambda3_sq == r.repaired.Lambda3_sq);
  });
}

// [utest->req~eqA7~1]
// [utest->dsn~eqA7-completion-of-squares~1]
// [utest->req~eq45~1]
TEST_CASE(
    "eqA7: the repaired and printed coefficients agree when the printed step is exact (gamma1 = 1, alpha2 = "
    "alpha1, and d_m = 0 or ||Ptilde B|| <= ||PB||)",
    "[stability][theorem1][property]") {
  rc::prop("random constants", [] {
    nn::SeededUniform draw(*rc::gen::arbitrary<std::uint64_t>());
    TheoremConstants k = draw_constants(draw);
    k.gamma1 = 1.0;
    k.alpha2 = k.alpha1;
    if (*rc::gen::arbitrary<bool>()) {
      k.d_m = 0.0;
    } else {
      k.b_tilde = std::min(k.b_tilde, k.b);
      k.p_a = k.b;
    }
    const CompletionOfSquares p = completion_of_squares(k, CompletionVariant::printed);
    const CompletionOfSquares q = completion_of_squares(k, CompletionVariant::repaired);
    const double scale =
        k.lambda_min_Q + k.lambda_min_Q_tilde + k.K0 +
        10.0 * k.p_a * (k.alpha1 + k.alpha2 + k.k_em + k.gamma1 + k.gamma2 + k.d_m) * (1.0 + k.gamma2 + k.d_m);
    RC_ASSERT(std::abs(p.Lambda1_sq - q.Lambda1_sq) <= 1e-13 * scale);
    RC_ASSERT(std::abs(p.Lambda2_sq - q.Lambda2_sq) <= 1e-13 * scale);
    RC_ASSERT(p.Lambda3_sq == q.Lambda3_sq);
    RC_ASSERT(std::abs(p.c0 - q.c0) <= 1e-13 * scale);
    // Away from those conditions they differ: with gamma1 = 2 the printed c0 exceeds the repaired one.
    TheoremConstants k2 = k;
    k2.gamma1 = 2.0;
    RC_ASSERT(completion_of_squares(k2, CompletionVariant::printed).c0 !=
              completion_of_squares(k2, CompletionVariant::repaired).c0);
  });
}

// [utest->dsn~eq45-completion-of-squares~1]
// [utest->dsn~eq46-positivity~1]
TEST_CASE(
    "lambda_H >= 0 whenever lambda_min(H) > 0, and the quadratic bound is negative beyond it, a "
    "non-positive lambda_min(H) is reported, not a NaN",
    "[stability][theorem1][property]") {
  andi::testing::for_each_seed("random constants", [](std::uint64_t seed) {
    nn::SeededUniform draw(seed);
    const TheoremConstants k = draw_constants(draw);
    const QuadraticFormBound q = quadratic_form_bound(k);
    const ClassKBounds chi{0.1, 10.0};
    const UltimateBound u = quadratic_form_radius(q, chi, 1.0);
    if (q.h > 0.0) {
      REQUIRE(u.bound_exists.holds());
      REQUIRE(u.lambda.has_value());
      REQUIRE(*u.lambda >= 0.0);
      REQUIRE(*u.lambda >= q.g.norm() / q.h);
      for (std::uint64_t s = 0; s < 10; ++s) {
        const Eigen::Vector3d x = unit_vector(3, seed + 1 + s).cwiseAbs() * (*u.lambda * 1.0001 + 1e-12);
        REQUIRE(q.bound(x(0), x(1), x(2)) < 0.0);
      }
    } else {
      REQUIRE(u.bound_exists.outcome == Outcome::fails);
      REQUIRE(!u.lambda.has_value());
      REQUIRE(u.assumption5.outcome == Outcome::not_evaluable);
      REQUIRE(u.assumption5.detail.find("lambda_min(H)") != std::string::npos);
    }
  });
}

// [utest->req~eq44~1]
// [utest->req~asm5~1]
// [utest->dsn~asm5-numerical-check~1]
// [utest->req~eqA11~1]
// [utest->req~eq41~1]
// [utest->req~eq39~1]
// [utest->req~eqA9~1]
TEST_CASE("eq44: Assumption 5 holds exactly when beta < alpha, then Omega_beta lies in Omega_alpha, inside B_R",
          "[stability][theorem1][property]") {
  rc::prop("generated designs, radii lambda and R", [] {
    const StabilityCase c = generate_stability_case();
    const Theorem1Report r = theorem1(c.in);
    const double lambda = *rc::gen::element(1e-3, 0.1, 1.0, 10.0);
    const double factor = *rc::gen::element(0.5, 0.99, 1.01, 2.0);  // R relative to the smallest admissible R
    const double R = factor * r.chi.ultimate_bound(lambda);
    CompletionOfSquares cs;
    cs.Lambda1_sq = cs.Lambda2_sq = cs.Lambda3_sq = 1.0;
    cs.c0 = lambda * lambda;
    const UltimateBound u = completion_radius(cs, r.chi, R);
    RC_ASSERT(u.lambda.has_value() && std::abs(*u.lambda - lambda) <= 1e-15 * lambda);
    RC_ASSERT(u.assumption5.holds() == (factor > 1.0));
    RC_ASSERT(u.beta_below_alpha.holds() == u.assumption5.holds());
    RC_ASSERT(u.ultimate_bound.has_value() && *u.ultimate_bound >= lambda * (1.0 - 1e-15));  // B_lambda in B_R
    const double alpha = r.chi.chi1(R);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    for (std::uint64_t k = 0; k < 30; ++k) {
      // Points of Omega_beta (scaled onto its boundary or inside) and of the ball B_lambda.
      const Eigen::VectorXd v = unit_vector(r.M.rows(), seed + k);
      const double L1 = lyapunov_function(v, r.M);
      const Eigen::VectorXd on_beta = v * std::sqrt(*u.beta / L1) * (1.0 - 1e-12);
      RC_ASSERT(in_level_set(on_beta, r.M, *u.beta));
      RC_ASSERT(in_level_set(Eigen::VectorXd(lambda * v), r.M, *u.beta * (1.0 + 1e-12)));  // B_lambda in Omega_beta
      if (u.assumption5.holds()) {
        RC_ASSERT(in_omega_alpha(on_beta, r.M, R, alpha));
      }
      // Omega_alpha's boundary points lie in B_R (eq41).
      const Eigen::VectorXd on_alpha = v * std::sqrt(alpha / L1) * (1.0 - 1e-12);
      RC_ASSERT(in_ball(on_alpha, R));
      RC_ASSERT(in_omega_alpha(on_alpha, r.M, R, alpha));
    }
  });
}

// [utest->req~eqA3~1]
TEST_CASE("eqA3: lyapunov_derivative equals eqA2's first line, the chain rule along eq31, eq35 and eq13 with Ehat",
          "[stability][theorem1][property]") {
  rc::prop("generated designs and samples", [] {
    const StabilityCase c = generate_stability_case();
    const Theorem1Report r = theorem1(c.in);
    const design::ReferenceModel& model = c.g.model;
    const Eigen::Index rt = model.r.total(), m = model.r.channels();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const andi::stability::ClosedLoopSample s = draw_sample(rt, m, c.n1, c.n2, seed, 1.0, 0.1, 0.5);
    // The right-hand sides from src/andi/design and src/andi/nn.
    const nn::NetworkEvaluation at_ideal = nn::evaluate(s.activation_potentials, s.ideal, s.mu);
    const nn::NetworkEvaluation at_hat = nn::evaluate(s.activation_potentials, s.estimate, s.mu);
    const design::MatchedTerms terms{at_ideal.nu_ad + s.epsilon, at_hat.nu_ad, s.d, s.E - s.E_hat};
    const Eigen::VectorXd E_dot = design::tracking_error_derivative(model, c.gains, s.E, terms);
    const Eigen::VectorXd Et_dot = design::observer_error_derivative(model, c.observer, c.gains, terms);
    const nn::WeightRates rates =
        nn::weight_rates(s.mu, at_hat, nn::training_signal(s.E_hat, r.P, c.in.B), s.estimate, s.initial, c.adaptation);
    const LyapunovWeights w = lyapunov_weights(r.P, r.P_tilde, c.adaptation.Gamma_w, c.adaptation.Gamma_v);
    const Eigen::MatrixXd Wt = s.ideal.W - s.estimate.W, Vt = s.ideal.V - s.estimate.V;
    const double terms_eqA2[] = {2.0 * s.E.dot(r.P * E_dot), 2.0 * terms.E_tilde.dot(r.P_tilde * Et_dot),
                                 -2.0 * (Wt.transpose() * w.Gamma_w_inv * rates.W_dot).trace(),
                                 -2.0 * (Vt.transpose() * w.Gamma_v_inv * rates.V_dot).trace()};
    double eqA2 = 0.0, size = 0.0;
    for (const double t : terms_eqA2) {
      eqA2 += t;
      size += std::abs(t);
    }
    const ErrorDynamics dyn{c.in.A_M, c.in.A_tilde, c.in.B, c.in.K_e, r.P, r.P_tilde};
    const LyapunovDerivative d = lyapunov_derivative(dyn, c.adaptation, s);
    const double dsize = std::abs(d.reference) + std::abs(d.observer) + std::abs(d.weight_cross) +
                         std::abs(d.residual) + std::abs(d.feedback) + std::abs(d.sigma_mod_w) +
                         std::abs(d.sigma_mod_v);
    // Both are sums of O(10^2) products; the Lyapunov residual of P, Ptilde (a few eps ||A|| ||P||)
    // does not enter: eqA3 keeps 2 E^T P A_M E, not -E^T Q E.
    RC_ASSERT(std::abs(eqA2 - d.total) <= 1e-10 * (size + dsize + 1e-300));
  });
}

// [utest->req~thm1~1]
TEST_CASE("Theorem 1's constants alone are theorem1's, bit for bit, and refuse what theorem1 refuses in its first step",
          "[stability][theorem1]") {
  const Theorem1Inputs good = pitch_channel_inputs();
  for (const double q_scale : {1e-3, 1.0, 250.0}) {
    Theorem1Inputs in = good;
    in.Q *= q_scale;
    in.Q_tilde *= 1.0 / q_scale;
    const Theorem1Report full = theorem1(in);
    const TheoremScalars alone = theorem_constants(in);
    CHECK(alone.P == full.P);
    CHECK(alone.P_tilde == full.P_tilde);
    CHECK(alone.norm_K_e == full.norm_K_e);
    const TheoremConstants& a = alone.constants;
    const TheoremConstants& f = full.constants;
    CHECK(std::vector<double>{a.b, a.b_tilde, a.p_a, a.k_em, a.kappa_v, a.kappa_w, a.kappa_a, a.lambda_min_Q,
                              a.lambda_min_Q_tilde, a.alpha1, a.alpha2, a.gamma1, a.gamma2, a.d_m, a.K0} ==
          std::vector<double>{f.b, f.b_tilde, f.p_a, f.k_em, f.kappa_v, f.kappa_w, f.kappa_a, f.lambda_min_Q,
                              f.lambda_min_Q_tilde, f.alpha1, f.alpha2, f.gamma1, f.gamma2, f.d_m, f.K0});
  }
  Theorem1Inputs in = good;
  in.k_em = 1.0;
  CHECK_THROWS_WITH(theorem_constants(in), Catch::Contains("k_em (dsn~eq28-gain-norm-bounds~1) = 1 is below ||K_e||"));
  in = good;
  in.R = 0.0;
  CHECK_THROWS_AS(theorem_constants(in), StabilityInputError);
  in = good;
  in.A_M(1, 1) = 9.0;
  CHECK_THROWS_AS(theorem_constants(in), andi::linalg::NotHurwitzError);
  // The adaptation gains enter M only, not the constants: theorem1 refuses a bad Gamma_w, the first step does not.
  in = good;
  in.Gamma_w(0, 1) = 0.5;
  CHECK_NOTHROW(theorem_constants(in));
  CHECK_THROWS_AS(theorem1(in), StabilityInputError);
}

// [utest->req~thm1~1]
// [utest->dsn~eq38-quadratic-form~1]
TEST_CASE("Theorem 1 inputs that do not fit are typed errors naming the item", "[stability][theorem1]") {
  const Theorem1Inputs good = pitch_channel_inputs();
  REQUIRE_NOTHROW(theorem1(good));
  auto refuse = [](Theorem1Inputs in, const char* needle) {
    CHECK_THROWS_WITH(theorem1(in), Catch::Contains(needle));
    CHECK_THROWS_AS(theorem1(in), StabilityInputError);
  };
  Theorem1Inputs in = good;
  in.R = 0.0;
  refuse(in, "dsn~eq39-radius~1");
  in = good;
  in.R = std::nan("");
  refuse(in, "R (dsn~eq39-radius~1)");
  in = good;
  in.kappa_w = 0.0;
  refuse(in, "kappa_w");
  in = good;
  in.gamma1 = -1.0;
  refuse(in, "gamma1 (req~eq16~1) = -1");
  in = good;
  in.k_em = 1.0;  // below ||K_e|| = 12.7
  refuse(in, "k_em (dsn~eq28-gain-norm-bounds~1) = 1 is below ||K_e||");
  // An infinite or NaN bound is refused as not finite, not as "below ||K_e||".
  in.k_em = std::numeric_limits<double>::infinity();
  refuse(in, "k_em (dsn~eq28-gain-norm-bounds~1) = inf is not a finite number");
  in.k_em = std::nan("");
  refuse(in, "k_em (dsn~eq28-gain-norm-bounds~1) = nan is not a finite number");
  in = good;
  in.Gamma_w(0, 1) = 0.5;
  refuse(in, "Gamma_w (dsn~eq38-quadratic-form~1) is not symmetric");
  in = good;
  in.Gamma_v(3, 3) = -1.0;
  refuse(in, "Gamma_v (dsn~eq38-quadratic-form~1) is not positive definite");
  in = good;
  in.B = Eigen::MatrixXd::Zero(3, 1);
  refuse(in, "req~thm1~1");
  in = good;
  in.Q_tilde = Eigen::MatrixXd::Identity(3, 3);
  refuse(in, "Theorem 1 (req~thm1~1): Qtilde is 3x3, expected 2x2 (req~eq36~1)");
  // A_M not Hurwitz: no P (the Lyapunov solver's typed error).
  in = good;
  in.A_M(1, 1) = 9.0;
  CHECK_THROWS_AS(theorem1(in), andi::linalg::NotHurwitzError);
  // An explicit k_em above ||K_e|| is used as given (eq28).
  in = good;
  in.k_em = 20.0;
  CHECK(theorem1(in).constants.k_em == 20.0);
  CHECK_THROWS_AS(split_compound_error(Eigen::VectorXd::Zero(5), 2, 1, 1, 1), StabilityInputError);
}

// [utest->req~thm1~1]
TEST_CASE(
    "Theorem 1: an empty or non-square A_M, Atilde or Q, a B or K_e that does not fit, a negative or "
    "non-finite constant, or n2 = 0 is a typed error naming the item",
    "[stability][theorem1]") {
  const Theorem1Inputs good = pitch_channel_inputs();
  auto refuse = [](const Theorem1Inputs& in, const std::string& needle) {
    CHECK_THROWS_AS(theorem1(in), StabilityInputError);
    CHECK_THROWS_WITH(theorem1(in), Catch::Contains(needle));
  };
  Theorem1Inputs in = good;
  in.A_M = Eigen::MatrixXd(0, 0);
  refuse(in, "Theorem 1 (req~thm1~1): A_M is empty");
  in = good;
  in.A_M = Eigen::MatrixXd::Zero(2, 3);
  refuse(in, "Theorem 1 (req~thm1~1): A_M is 2x3, expected 2x2 (req~eq23~1)");
  in = good;
  in.A_tilde = Eigen::MatrixXd::Zero(2, 1);
  refuse(in, "Theorem 1 (req~thm1~1): Atilde is 2x1, expected 2x2 (req~eq34~1)");
  in = good;
  in.Q = Eigen::MatrixXd::Identity(3, 3);
  refuse(in, "Theorem 1 (req~thm1~1): Q is 3x3, expected 2x2 (req~eq32~1)");
  in = good;
  in.B = Eigen::MatrixXd::Zero(2, 0);
  refuse(in, "B is 2 x 0 and K_e 1 x 2 for r_t = 2");
  in = good;
  in.K_e = Eigen::MatrixXd::Zero(2, 2);
  refuse(in, "K_e 2 x 2 for r_t = 2");
  in = good;
  in.K_e = Eigen::MatrixXd::Zero(1, 3);
  refuse(in, "K_e 1 x 3 for r_t = 2");
  in = good;
  in.kappa_v = -0.25;
  refuse(in, "kappa_v (req~eq13~1) = -0.25 must be finite and > 0");
  in = good;
  in.gamma2 = -2.0;
  refuse(in, "gamma2 (req~eq16~1) = -2 must be finite and >= 0");
  in = good;
  in.alpha1 = -1.0;
  refuse(in, "alpha1 (req~eq18~1) = -1");
  in = good;
  in.alpha2 = -3.0;
  refuse(in, "alpha2 (req~eq18~1) = -3");
  in = good;
  in.d_m = -0.5;
  refuse(in, "d_m (req~eq22~1) = -0.5");
  in = good;
  in.W_minus_W0_norm = -1.0;
  refuse(in, "||W - W0||_F (req~eq45~1) = -1");
  in = good;
  in.V_minus_V0_norm = -1.0;
  refuse(in, "||V - V0||_F (req~eq45~1) = -1");
  in = good;
  in.alpha2 = std::numeric_limits<double>::infinity();
  refuse(in, "alpha2 (req~eq18~1) = inf must be finite");
  // Gamma_w = (4): symmetric positive definite, but n2 = 0 leaves no hidden neuron.
  in = good;
  in.Gamma_w = Eigen::MatrixXd::Constant(1, 1, 4.0);
  refuse(in, "Gamma_w must be (n2+1) square with n2 >= 1");
}

// [utest->dsn~eq38-quadratic-form~1]
TEST_CASE("Theorem 1: a non-square, empty or non-finite adaptation gain, or an infinite k_em, is refused by name",
          "[stability][theorem1]") {
  const Theorem1Inputs good = pitch_channel_inputs();
  Theorem1Inputs in = good;
  in.Gamma_w = Eigen::MatrixXd::Identity(11, 10);
  CHECK_THROWS_AS(theorem1(in), StabilityInputError);
  CHECK_THROWS_WITH(theorem1(in), Catch::Contains("Gamma_w (dsn~eq38-quadratic-form~1) must be a finite non-empty "
                                                  "square matrix"));
  in = good;
  in.Gamma_v = Eigen::MatrixXd(0, 0);
  CHECK_THROWS_WITH(theorem1(in), Catch::Contains("Gamma_v (dsn~eq38-quadratic-form~1) must be a finite non-empty"));
  in = good;
  in.Gamma_w(4, 4) = std::numeric_limits<double>::quiet_NaN();
  {
    // A NaN on purpose: spd_inverse checks finiteness with std::isfinite before any arithmetic.
    const andi::testing::FpTrapsOff nan_gain;
    CHECK_THROWS_AS(theorem1(in), StabilityInputError);
    CHECK_THROWS_WITH(theorem1(in), Catch::Contains("Gamma_w (dsn~eq38-quadratic-form~1) must be a finite"));
  }
  // An infinite k_em is refused (it is not below ||K_e||, but not finite).
  in = good;
  in.k_em = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(theorem1(in), StabilityInputError);
  CHECK_THROWS_WITH(theorem1(in), Catch::Contains("k_em (dsn~eq28-gain-norm-bounds~1) = inf"));
}

// [utest->req~eq37~1]
// [utest->dsn~eq37-vec-and-norm~1]
TEST_CASE(
    "eq37: blocks of different sizes, and a zeta or sizes that do not fit, are refused with the expected "
    "length named",
    "[stability][theorem1]") {
  const nn::ShlWeights ideal{Eigen::MatrixXd::Zero(3, 2), Eigen::MatrixXd::Zero(3, 1)};
  const Eigen::VectorXd E = Eigen::VectorXd::Ones(2);
  const CompoundError c = compound_error(E, Eigen::VectorXd::Zero(2), ideal, ideal);
  CHECK(c.E_tilde == E);
  const char* const sizes = "E and Ehat, or ideal weights and estimates, differ in size";
  CHECK_THROWS_AS(compound_error(E, Eigen::VectorXd::Zero(3), ideal, ideal), StabilityInputError);
  CHECK_THROWS_WITH(compound_error(E, Eigen::VectorXd::Zero(3), ideal, ideal), Catch::Contains(sizes));
  nn::ShlWeights other = ideal;
  other.W = Eigen::MatrixXd::Zero(4, 1);
  CHECK_THROWS_WITH(compound_error(E, E, ideal, other), Catch::Contains(sizes));
  other = ideal;
  other.W = Eigen::MatrixXd::Zero(3, 2);
  CHECK_THROWS_WITH(compound_error(E, E, ideal, other), Catch::Contains(sizes));
  other = ideal;
  other.V = Eigen::MatrixXd::Zero(2, 2);
  CHECK_THROWS_WITH(compound_error(E, E, ideal, other), Catch::Contains(sizes));
  other = ideal;
  other.V = Eigen::MatrixXd::Zero(3, 3);
  CHECK_THROWS_AS(compound_error(E, E, ideal, other), StabilityInputError);

  CompoundError ragged = c;
  ragged.E_tilde = Eigen::VectorXd::Zero(1);
  CHECK_THROWS_AS(compound_error_vector(ragged), StabilityInputError);
  CHECK_THROWS_WITH(compound_error_vector(ragged), Catch::Contains("E and Etilde differ in size"));

  // r_t = 2, n1 = 2, n2 = 2, n3 = 1: 2 * 2 + 3 * 1 + 3 * 2 = 13 entries.
  const Eigen::VectorXd zeta = Eigen::VectorXd::Zero(13);
  CHECK(split_compound_error(zeta, 2, 2, 2, 1).V_tilde.rows() == 3);
  CHECK_THROWS_WITH(split_compound_error(zeta, 0, 2, 2, 1), Catch::Contains("zeta has 13 entries"));
  CHECK_THROWS_AS(split_compound_error(zeta, 2, -1, 2, 1), StabilityInputError);
  CHECK_THROWS_AS(split_compound_error(zeta, 2, 2, 0, 1), StabilityInputError);
  CHECK_THROWS_WITH(split_compound_error(zeta, 2, 2, 2, 0),
                    Catch::Contains("expected 2 r_t + (n2+1) n3 + (n1+1) n2 = 10"));
}

// [utest->req~eq38~1]
// [utest->dsn~eq38-quadratic-form~1]
// [utest->req~eq43~1]
TEST_CASE(
    "eq38, eq43: a compound error or zeta that does not fit the weights, a Gamma_w of the wrong size, n3 = 0 "
    "or a weight that is not positive definite is refused by name",
    "[stability][theorem1]") {
  const LyapunovWeights w{Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(2, 2),
                          Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3)};
  const CompoundError c{Eigen::VectorXd::Ones(2), Eigen::VectorXd::Ones(2), Eigen::MatrixXd::Ones(3, 1),
                        Eigen::MatrixXd::Ones(3, 2)};
  CHECK(lyapunov_function(c, w) == 13.0);
  const char* const fit = "the compound error does not fit P, Ptilde, Gamma_w, Gamma_v";
  CompoundError bad = c;
  bad.E = Eigen::VectorXd::Ones(3);
  CHECK_THROWS_AS(lyapunov_function(bad, w), StabilityInputError);
  CHECK_THROWS_WITH(lyapunov_function(bad, w), Catch::Contains(fit));
  bad = c;
  bad.E_tilde = Eigen::VectorXd::Ones(1);
  CHECK_THROWS_WITH(lyapunov_function(bad, w), Catch::Contains(fit));
  bad = c;
  bad.W_tilde = Eigen::MatrixXd::Ones(2, 1);
  CHECK_THROWS_WITH(lyapunov_function(bad, w), Catch::Contains(fit));
  bad = c;
  bad.V_tilde = Eigen::MatrixXd::Ones(4, 2);
  CHECK_THROWS_WITH(lyapunov_function(bad, w), Catch::Contains(fit));

  CHECK(quadratic_form_matrix(w, 1, 2).rows() == 13);
  CHECK_THROWS_AS(quadratic_form_matrix(w, 1, 3), StabilityInputError);
  CHECK_THROWS_WITH(quadratic_form_matrix(w, 1, 3),
                    Catch::Contains("Gamma_w is 3 square, expected n2 + 1 = 4, n3 = 1"));
  CHECK_THROWS_WITH(quadratic_form_matrix(w, 0, 2), Catch::Contains("expected n2 + 1 = 3, n3 = 0"));

  const Eigen::MatrixXd M = quadratic_form_matrix(w, 1, 2);
  CHECK(lyapunov_function(compound_error_vector(c), M) == 13.0);
  CHECK_THROWS_AS(lyapunov_function(Eigen::VectorXd::Ones(12), M), StabilityInputError);
  CHECK_THROWS_WITH(lyapunov_function(Eigen::VectorXd::Ones(12), M),
                    Catch::Contains("zeta has 12 entries, M is 13 square"));
  CHECK_THROWS_WITH(lyapunov_function(Eigen::VectorXd::Ones(13), Eigen::MatrixXd::Identity(13, 12)),
                    Catch::Contains("zeta has 13 entries"));

  LyapunovWeights indefinite = w;
  indefinite.P_tilde(1, 1) = -0.5;
  CHECK_THROWS_AS(class_k_bounds(indefinite), StabilityInputError);
  CHECK_THROWS_WITH(class_k_bounds(indefinite), Catch::Contains("class-K bounds (req~eq43~1): lambda_min(M) = -0.5 is "
                                                                "not positive"));
  CHECK_THROWS_WITH(lyapunov_weights(w.P, Eigen::MatrixXd::Identity(2, 3), w.Gamma_w_inv, w.Gamma_v_inv),
                    Catch::Contains("the weights of eq38 (req~eq38~1): Ptilde is 2x3, expected 2x2 (req~eq36~1)"));
  CHECK_THROWS_WITH(lyapunov_weights(Eigen::MatrixXd::Identity(2, 3), w.P_tilde, w.Gamma_w_inv, w.Gamma_v_inv),
                    Catch::Contains("the weights of eq38 (req~eq38~1): P is 2x3, expected 2x2 (req~eq32~1)"));
}

// [utest->req~eqA3~1]
TEST_CASE("eqA3: each signal, weight or matrix of the wrong size is refused", "[stability][theorem1]") {
  const Theorem1Inputs in = pitch_channel_inputs();
  const Theorem1Report r = theorem1(in);
  const ErrorDynamics good{in.A_M, in.A_tilde, in.B, in.K_e, r.P, r.P_tilde};
  const ClosedLoopSample s = draw_sample(2, 1, 23, 10, 5, 1.0, 0.1, 0.5);
  const nn::AdaptationGains gains = nn::AdaptationGains::scalar(23, 10, 5.0, 4.0, 0.1, 0.1);
  const LyapunovDerivative d = lyapunov_derivative(good, gains, s);
  CHECK(d.total == d.reference + d.observer + d.weight_cross + d.residual + d.feedback + d.sigma_mod_w + d.sigma_mod_v);
  const char* const fit = "Lyapunov derivative (req~eqA3~1): signals, weights and matrices do not fit together";
  auto refuse = [&gains, fit](const ErrorDynamics& dyn, const ClosedLoopSample& sample) {
    CHECK_THROWS_AS(lyapunov_derivative(dyn, gains, sample), StabilityInputError);
    CHECK_THROWS_WITH(lyapunov_derivative(dyn, gains, sample), Catch::Contains(fit));
  };
  const Eigen::VectorXd v3 = Eigen::VectorXd::Zero(3), v2 = Eigen::VectorXd::Zero(2);
  ClosedLoopSample bad = s;
  bad.E = v3;
  refuse(good, bad);
  bad = s;
  bad.E_hat = v3;
  refuse(good, bad);
  bad = s;
  bad.epsilon = v2;
  refuse(good, bad);
  bad = s;
  bad.d = v2;
  refuse(good, bad);
  bad = s;
  bad.ideal.W = Eigen::MatrixXd::Zero(11, 2);
  refuse(good, bad);
  bad = s;
  bad.initial.W = Eigen::MatrixXd::Zero(10, 1);
  refuse(good, bad);
  bad = s;
  bad.initial.W = Eigen::MatrixXd::Zero(11, 2);
  refuse(good, bad);
  bad = s;
  bad.initial.V = Eigen::MatrixXd::Zero(23, 10);
  refuse(good, bad);
  bad = s;
  bad.initial.V = Eigen::MatrixXd::Zero(24, 9);
  refuse(good, bad);
  ErrorDynamics dyn = good;
  dyn.P = Eigen::MatrixXd::Identity(3, 3);
  refuse(dyn, s);
  dyn = good;
  dyn.P_tilde = Eigen::MatrixXd::Identity(1, 1);
  refuse(dyn, s);
  dyn = good;
  dyn.A_tilde = Eigen::MatrixXd::Identity(3, 3);
  refuse(dyn, s);
  dyn = good;
  dyn.B = Eigen::MatrixXd::Zero(3, 1);
  refuse(dyn, s);
  dyn = good;
  dyn.K_e = Eigen::MatrixXd::Zero(2, 2);
  refuse(dyn, s);
  dyn = good;
  dyn.K_e = Eigen::MatrixXd::Zero(1, 3);
  refuse(dyn, s);
}

// [utest->req~asm5~1]
// [utest->dsn~asm5-numerical-check~1]
TEST_CASE("eq44: without a radius Assumption 5 cannot be evaluated and says why, the outcome names are fixed",
          "[stability][theorem1]") {
  const ClassKBounds chi{1.0, 4.0};
  const Verdict none = assumption5(std::nullopt, chi, 2.0, "");
  CHECK(none.outcome == Outcome::not_evaluable);
  CHECK(std::isnan(none.margin));
  CHECK(none.detail == "lambda does not exist");
  const Verdict why = assumption5(std::nullopt, chi, 2.0, "Lambda_1^2 <= 0");
  CHECK(why.detail == "Lambda_1^2 <= 0");
  // R = 2 against sqrt(4 / 1) * 0.5 = 1: holds by 1.
  const Verdict holds = assumption5(0.5, chi, 2.0, "");
  CHECK(holds.holds());
  CHECK(holds.margin == 1.0);
  CHECK(std::string(outcome_name(Outcome::holds)) == "holds");
  CHECK(std::string(outcome_name(Outcome::fails)) == "fails");
  CHECK(std::string(outcome_name(Outcome::not_evaluable)) == "cannot be evaluated");
  CHECK(std::string(outcome_name(static_cast<Outcome>(7))) == "?");
}
