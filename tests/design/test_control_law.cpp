#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "andi/design/control_law.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/core/require.hpp"
#include "design/design_cases.hpp"
#include "support/fp_traps.hpp"

using namespace andi::design;
using andi::testing::generate_design;
using andi::testing::GeneratedDesign;
using andi::testing::kEps;
using andi::testing::random_vector;

namespace {

// One generated closed-loop instant: reference, plant and observer states, command, NN output,
// inversion error, disturbance, hedge.
struct Instant {
  Eigen::VectorXd ybar, y_M, E_hat, y_c, nu_ad, Delta, d, nu_h;
};

Instant generate_instant(const ReferenceModel& model, std::uint64_t seed) {
  const Eigen::Index n = model.r.total(), m = model.r.channels();
  return {random_vector(n, seed, 2.0),     random_vector(n, seed + 1, 2.0), random_vector(n, seed + 2),
          random_vector(m, seed + 3, 2.0), random_vector(m, seed + 4),      random_vector(m, seed + 5, 3.0),
          random_vector(m, seed + 6, 0.5), random_vector(m, seed + 7, 4.0)};
}

// Componentwise bound on the rounding of the last-row entries of eq19, eq23, eq29, eq31 at
// this instant: every such entry is a sum of products from K_e (against ybar, y_M, Ehat,
// E and Etilde, which are themselves differences of those), K_r y_c, A_M rows, and the
// matched signals. Higham's bound for a sum of k products is gamma_k = k eps / (1 - k eps)
// times the sum of |products|; k <= 2 r_t + 8 here, and both sides of a comparison round, so
// 2 (2 r_t + 8) eps times S, with S the sum of the absolute terms of either side.
Eigen::VectorXd rounding_bound(const ReferenceModel& model, const MatchingGains& g, const Instant& x) {
  const Eigen::VectorXd states = x.ybar.cwiseAbs() + x.y_M.cwiseAbs() + x.E_hat.cwiseAbs();
  const Eigen::VectorXd S = 2.0 * g.K_e.cwiseAbs() * (2.0 * states) + g.K_r.cwiseAbs() * x.y_c.cwiseAbs() +
                            x.nu_ad.cwiseAbs() + x.Delta.cwiseAbs() + x.d.cwiseAbs() + x.nu_h.cwiseAbs();
  return 2.0 * static_cast<double>(2 * model.r.total() + 8) * kEps * apply_B(model.r, S);
}

// |lhs - rhs| <= bound entrywise; rows without a bound entry (zero) must agree exactly.
bool agree(const Eigen::VectorXd& lhs, const Eigen::VectorXd& rhs, const Eigen::VectorXd& bound) {
  return ((lhs - rhs).cwiseAbs().array() <= bound.array()).all();
}

}  // namespace

// [utest->req~eq30~1]
// [utest->dsn~eq30-gain-solution~1]
TEST_CASE("eq30: A - B K_e = A_M and B K_r = B_M hold bitwise, K_e = blockdiag(a_i), K_r = diag(a_i1)",
          "[design][gains][property]") {
  rc::prop("generated designs", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const IntegratorChain chain = integrator_chain(model.r);
    const MatchingGains gains = matching_gains(model);
    // Exact: B K_e and B K_r copy rows of K_e, K_r (products with the 0/1 entries of B), and the
    // subtraction from A is exact (A is 0 in those rows).
    RC_ASSERT(chain.A - chain.B * gains.K_e == model.A_M);
    RC_ASSERT(chain.B * gains.K_r == model.B_M);
    Eigen::MatrixXd K_e = Eigen::MatrixXd::Zero(model.r.channels(), model.r.total());
    Eigen::MatrixXd K_r = Eigen::MatrixXd::Zero(model.r.channels(), model.r.channels());
    for (Eigen::Index i = 0; i < model.r.channels(); ++i) {
      const Eigen::VectorXd& a = model.channels[static_cast<std::size_t>(i)].a;
      K_e.block(i, model.r.offset(i), 1, a.size()) = a.transpose();
      K_r(i, i) = a(0);
    }
    RC_ASSERT(gains.K_e == K_e);
    RC_ASSERT(gains.K_r == K_r);
  });
}

// [utest->dsn~eq30-gain-solution~1]
TEST_CASE("eq30: a coupled last row is solvable, any other departure from the eq25 form has no solution",
          "[design][gains]") {
  const ReferenceModel model = f15_reference_model();
  Eigen::MatrixXd A_M = model.A_M;
  A_M(2, 0) = -0.5;  // alpha_ddot depends on p_M: still solvable, K_e gains a coupling entry
  const MatchingGains coupled = matching_gains(model.r, A_M, model.B_M);
  CHECK(coupled.K_e(1, 0) == 0.5);
  CHECK(integrator_chain(model.r).A - integrator_chain(model.r).B * coupled.K_e == A_M);

  Eigen::MatrixXd not_companion = model.A_M;
  not_companion(1, 0) = 0.1;  // the alpha row of the pitch block is not the integrator's
  CHECK_THROWS_AS(matching_gains(model.r, not_companion, model.B_M), NoMatchingGainsError);
  CHECK_THROWS_WITH(matching_gains(model.r, not_companion, model.B_M), Catch::Contains("row 2"));
  Eigen::MatrixXd B_M = model.B_M;
  B_M(3, 2) = 1.0;  // a command entering beta itself, not its highest derivative
  CHECK_THROWS_AS(matching_gains(model.r, model.A_M, B_M), NoMatchingGainsError);
  CHECK_THROWS_AS(matching_gains(model.r, Eigen::MatrixXd::Zero(4, 4), model.B_M), DimensionError);
}

// [utest->req~eq28~1]
// [utest->dsn~eq28-gain-norm-bounds~1]
TEST_CASE(
    "eq28: k_em is ||K_e||_2 = max_i ||(a_i1..a_ir_i)||, k_rm is max_i |a_i1|, larger bounds accepted, "
    "smaller refused",
    "[design][gains][property]") {
  rc::prop("generated designs", [] {
    const GeneratedDesign g = generate_design();
    const MatchingGains gains = matching_gains(g.model);
    const GainNormBounds b = gain_norm_bounds(gains);
    double largest_row = 0.0, largest_a1 = 0.0;
    for (const auto& c : g.model.channels) {
      largest_row = std::max(largest_row, c.a.norm());
      largest_a1 = std::max(largest_a1, std::abs(c.a(0)));
    }
    // K_e K_e^T = diag(||a_i||^2): the SVD is accurate to a few eps ||K_e|| (relative, 16 r_t eps).
    RC_ASSERT(std::abs(b.norm_K_e - largest_row) <= 16.0 * static_cast<double>(g.model.r.total()) * kEps * largest_row);
    RC_ASSERT(std::abs(b.norm_K_r - largest_a1) <= 16.0 * static_cast<double>(g.model.r.total()) * kEps * largest_a1);
    RC_ASSERT(b.k_em == b.norm_K_e);
    RC_ASSERT(b.k_rm == b.norm_K_r);
    RC_ASSERT(gain_norm_bounds(gains, 2.0 * b.norm_K_e).k_em == 2.0 * b.norm_K_e);
    try {
      gain_norm_bounds(gains, 0.5 * b.norm_K_e);
      RC_FAIL("a k_em below ||K_e|| was accepted");
    } catch (const DesignError&) {}
  });
  // F-15: roll 1/0.3, pitch and directional ||[9 9]|| = 9 sqrt(2) = 12.73.
  const MatchingGains f15 = matching_gains(f15_reference_model());
  CHECK(gain_norm_bounds(f15).k_em == Approx(9.0 * std::sqrt(2.0)).epsilon(1e-14));
  CHECK(gain_norm_bounds(f15).k_rm == Approx(9.0).epsilon(1e-14));
  const MatchingGains roll = matching_gains(reference_model({ChannelModel::first_order(0.3)}));
  CHECK(gain_norm_bounds(roll).k_em == Approx(10.0 / 3.0).epsilon(1e-15));
  CHECK_THROWS_WITH(gain_norm_bounds(f15, std::nullopt, 8.0), Catch::Contains("k_rm = 8"));
  CHECK_THROWS_AS(gain_norm_bounds(f15, std::nan("")), DesignError);
}

// [utest->req~eq26~1]
// [utest->req~eq27~1]
// [utest->dsn~eq23-hedge-input~1]
TEST_CASE(
    "eq26, eq27: E = y_M - ybar, nu = nu_dc + nu_rm - nu_ad with nu_dc the PD law on Ehat and nu_rm the "
    "unhedged highest derivative of the reference model",
    "[design][pseudocontrol][property]") {
  rc::prop("generated designs and instants", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const MatchingGains gains = matching_gains(model);
    const Instant x = generate_instant(model, g.seed + 11);
    RC_ASSERT(tracking_error(x.y_M, x.ybar) == x.y_M - x.ybar);

    const Pseudocontrol p = pseudocontrol(gains, x.E_hat, x.y_M, x.y_c, x.nu_ad);
    RC_ASSERT(p.nu_ad == x.nu_ad);
    RC_ASSERT(p.nu == p.nu_dc + p.nu_rm - p.nu_ad);
    const Eigen::VectorXd unhedged = reference_model_derivative(model, x.y_M, x.y_c);
    const Eigen::VectorXd hedged = reference_model_derivative(model, x.y_M, x.y_c, x.nu_h);
    for (Eigen::Index i = 0; i < model.r.channels(); ++i) {
      const Eigen::VectorXd& a = model.channels[static_cast<std::size_t>(i)].a;
      const Eigen::Index o = model.r.offset(i), r = model.r.order(i);
      // Sums of r_i + 1 products, two summation orders: 2 (r_i + 1) eps times the |terms|.
      const double tol_dc =
          2.0 * static_cast<double>(r + 1) * kEps * a.cwiseAbs().dot(x.E_hat.segment(o, r).cwiseAbs());
      RC_ASSERT(std::abs(p.nu_dc(i) - a.dot(x.E_hat.segment(o, r))) <= tol_dc);
      const double tol_rm = 2.0 * static_cast<double>(r + 1) * kEps *
                            (std::abs(a(0) * x.y_c(i)) + a.cwiseAbs().dot(x.y_M.segment(o, r).cwiseAbs()));
      RC_ASSERT(std::abs(p.nu_rm(i) - unhedged(model.r.last(i))) <= tol_rm);
      // ... and not the hedged one: the two differ by nu_h_i.
      RC_ASSERT(std::abs(p.nu_rm(i) - (hedged(model.r.last(i)) + x.nu_h(i))) <=
                tol_rm + 2.0 * kEps * std::abs(x.nu_h(i)));
    }
  });
  const MatchingGains gains = matching_gains(f15_reference_model());
  CHECK_THROWS_WITH(pseudocontrol(gains, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(3),
                                  Eigen::VectorXd::Zero(3)),
                    Catch::Contains("Ehat has 4 entries, expected 5") && Catch::Contains("req~eq27~1"));
  CHECK_THROWS_AS(tracking_error(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(3)), DimensionError);
}

// [utest->req~eq29~1]
// [utest->req~eq19~1]
TEST_CASE("eq29: eq27 substituted into eq19 gives eq29", "[design][error-dynamics][property]") {
  rc::prop("generated designs and instants", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const IntegratorChain chain = integrator_chain(model.r);
    const MatchingGains gains = matching_gains(model);
    const Instant x = generate_instant(model, g.seed + 21);
    const Eigen::VectorXd E = tracking_error(x.y_M, x.ybar);
    const Eigen::VectorXd E_tilde = E - x.E_hat;
    const Pseudocontrol p = pseudocontrol(gains, x.E_hat, x.y_M, x.y_c, x.nu_ad);
    const Eigen::VectorXd via_eq19 = output_dynamics(chain, x.ybar, p.nu, x.Delta, x.d);
    const Eigen::VectorXd via_eq29 =
        closed_loop_output_derivative(chain, gains, x.ybar, x.y_c, {x.Delta, x.nu_ad, x.d, E_tilde});
    RC_ASSERT(agree(via_eq19, via_eq29, rounding_bound(model, gains, x)));
    // The check has teeth: dropping the K_e Etilde term moves the result by K_e Etilde.
    const Eigen::VectorXd without_tilde = closed_loop_output_derivative(
        chain, gains, x.ybar, x.y_c, {x.Delta, x.nu_ad, x.d, Eigen::VectorXd::Zero(model.r.total())});
    RC_PRE((gains.K_e * E_tilde).cwiseAbs().maxCoeff() > 1e-6);
    RC_ASSERT(!agree(via_eq19, without_tilde, rounding_bound(model, gains, x)));
  });
}

// [utest->dsn~eq27-error-estimate~1]
TEST_CASE("eq27: with Ehat = E (state feedback) Etilde = 0 and eq29 is A_M ybar + B_M y_c + B (Delta - nu_ad + d)",
          "[design][error-dynamics][property]") {
  rc::prop("generated designs and instants", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const IntegratorChain chain = integrator_chain(model.r);
    const MatchingGains gains = matching_gains(model);
    Instant x = generate_instant(model, g.seed + 31);
    x.E_hat = tracking_error(x.y_M, x.ybar);
    const Pseudocontrol p = pseudocontrol(gains, x.E_hat, x.y_M, x.y_c, x.nu_ad);
    const Eigen::VectorXd lhs = output_dynamics(chain, x.ybar, p.nu, x.Delta, x.d);
    const Eigen::VectorXd rhs = model.A_M * x.ybar + model.B_M * x.y_c + chain.B * (x.Delta - x.nu_ad + x.d);
    RC_ASSERT(agree(lhs, rhs, rounding_bound(model, gains, x)));
  });
}

// [utest->req~eq31~1]
// [utest->dsn~eq31-derivation-check~1]
TEST_CASE("eq31: E_dot from eq23 minus eq29 equals A_M E - B (Delta - nu_ad + d - K_e Etilde)",
          "[design][error-dynamics][property]") {
  rc::prop("generated designs and instants", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const IntegratorChain chain = integrator_chain(model.r);
    const MatchingGains gains = matching_gains(model);
    const Instant x = generate_instant(model, g.seed + 41);
    const Eigen::VectorXd E = tracking_error(x.y_M, x.ybar);
    const MatchedTerms terms{x.Delta, x.nu_ad, x.d, E - x.E_hat};
    const Eigen::VectorXd difference = reference_model_derivative(model, x.y_M, x.y_c) -
                                       closed_loop_output_derivative(chain, gains, x.ybar, x.y_c, terms);
    const Eigen::VectorXd eq31 = tracking_error_derivative(model, gains, E, terms);
    RC_ASSERT(agree(difference, eq31, rounding_bound(model, gains, x)));
    // z = C E: the first entry of each block.
    RC_ASSERT(apply_C(model.r, E) == chain.C * E);
  });
}

// [utest->dsn~eq23-hedge-input~1]
// [utest->req~eq23~1]
TEST_CASE(
    "PCH invariant: with y_M driven by -B nu_h and the plant receiving nu - nu_h, E_dot is the same as without "
    "the hedge, and equals eq31",
    "[design][error-dynamics][hedge][property]") {
  rc::prop("generated designs, instants and hedges", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const IntegratorChain chain = integrator_chain(model.r);
    const MatchingGains gains = matching_gains(model);
    const Instant x = generate_instant(model, g.seed + 51);
    const Eigen::VectorXd E = tracking_error(x.y_M, x.ybar);
    const Pseudocontrol p = pseudocontrol(gains, x.E_hat, x.y_M, x.y_c, x.nu_ad);
    const Eigen::VectorXd bound = rounding_bound(model, gains, x);

    const Eigen::VectorXd with_hedge = reference_model_derivative(model, x.y_M, x.y_c, x.nu_h) -
                                       output_dynamics(chain, x.ybar, p.nu - x.nu_h, x.Delta, x.d);
    const Eigen::VectorXd without_hedge =
        reference_model_derivative(model, x.y_M, x.y_c) - output_dynamics(chain, x.ybar, p.nu, x.Delta, x.d);
    RC_ASSERT(agree(with_hedge, without_hedge, bound));
    const Eigen::VectorXd eq31 = tracking_error_derivative(model, gains, E, {x.Delta, x.nu_ad, x.d, E - x.E_hat});
    RC_ASSERT(agree(with_hedge, eq31, bound));
    // Had only the reference model been hedged (the plant receiving nu), E_dot would carry
    // -B nu_h: the comparison above can tell.
    const Eigen::VectorXd half_hedged =
        reference_model_derivative(model, x.y_M, x.y_c, x.nu_h) - output_dynamics(chain, x.ybar, p.nu, x.Delta, x.d);
    RC_ASSERT(agree(half_hedged, without_hedge - apply_B(model.r, x.nu_h), bound));
    RC_PRE(x.nu_h.cwiseAbs().maxCoeff() > 1e-3);
    RC_ASSERT(!agree(half_hedged, without_hedge, bound));
  });
}

// [utest->dsn~eq30-gain-solution~1]
TEST_CASE(
    "eq30: a B_M of the wrong width, a non-finite A_M or B_M, or a B_M entry off the highest derivatives "
    "is refused with the offending item named",
    "[design][gains]") {
  const ReferenceModel model = f15_reference_model();
  // The rows agree, the columns do not: the second half of the size check.
  CHECK_THROWS_AS(matching_gains(model.r, model.A_M, Eigen::MatrixXd::Zero(5, 2)), DimensionError);
  CHECK_THROWS_WITH(matching_gains(model.r, model.A_M, Eigen::MatrixXd::Zero(5, 2)),
                    Catch::Contains("B_M is 5x2, expected 5x3"));
  CHECK_THROWS_WITH(matching_gains(model.r, Eigen::MatrixXd::Zero(5, 4), model.B_M),
                    Catch::Contains("A_M is 5x4, expected 5x5"));
  Eigen::MatrixXd A_nan = model.A_M;
  A_nan(4, 3) = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd B_inf = model.B_M;
  B_inf(0, 0) = std::numeric_limits<double>::infinity();
  {
    // A NaN and an infinity on purpose, to reach the finiteness check; all_finite uses
    // std::isfinite, but A - A_M downstream would raise FE_INVALID had the check not fired.
    const andi::testing::FpTrapsOff non_finite_input;
    CHECK_THROWS_AS(matching_gains(model.r, A_nan, model.B_M), DesignError);
    CHECK_THROWS_WITH(matching_gains(model.r, A_nan, model.B_M), Catch::Contains("non-finite"));
    CHECK_THROWS_WITH(matching_gains(model.r, model.A_M, B_inf), Catch::Contains("A_M or B_M has a non-finite entry"));
  }
  // A_M of the eq25 form but a command entering the first row of the pitch block (row 2,
  // not a highest derivative): only B_M departs.
  Eigen::MatrixXd B_M = model.B_M;
  B_M(1, 1) = 0.25;
  CHECK_THROWS_AS(matching_gains(model.r, model.A_M, B_M), NoMatchingGainsError);
  CHECK_THROWS_WITH(matching_gains(model.r, model.A_M, B_M), Catch::Contains("row 2 of A_M or B_M"));
}

// [utest->dsn~eq28-gain-norm-bounds~1]
TEST_CASE(
    "eq28: an infinite k_em or k_rm is refused although it is not below the norm, a k_rm above the norm is "
    "kept",
    "[design][gains]") {
  const MatchingGains f15 = matching_gains(f15_reference_model());
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(gain_norm_bounds(f15, inf), DesignError);
  CHECK_THROWS_WITH(gain_norm_bounds(f15, inf), Catch::Contains("k_em = inf") && Catch::Contains("not finite"));
  CHECK_THROWS_WITH(gain_norm_bounds(f15, std::nullopt, inf), Catch::Contains("k_rm = inf"));
  const GainNormBounds b = gain_norm_bounds(f15, std::nullopt, 10.0);
  CHECK(b.k_rm == 10.0);
  CHECK(b.k_em == b.norm_K_e);
}

// [utest->req~eq28~1]
// [utest->req~eq27~1]
TEST_CASE(
    "eq27, eq28: gains with K_e and K_r of different heights, a non-square or an empty K_r are refused "
    "with both sizes named",
    "[design][gains]") {
  const MatchingGains heights{Eigen::MatrixXd::Zero(2, 5), Eigen::MatrixXd::Identity(3, 3)};
  CHECK_THROWS_AS(gain_norm_bounds(heights), DimensionError);
  CHECK_THROWS_WITH(gain_norm_bounds(heights), Catch::Contains("K_e is 2x5 and K_r 3x3"));
  const MatchingGains not_square{Eigen::MatrixXd::Zero(3, 5), Eigen::MatrixXd::Zero(3, 2)};
  CHECK_THROWS_WITH(gain_norm_bounds(not_square),
                    Catch::Contains("K_r 3x2") && Catch::Contains("gain norm bounds (req~eq28~1)"));
  const MatchingGains empty{Eigen::MatrixXd::Zero(0, 5), Eigen::MatrixXd::Zero(0, 0)};
  CHECK_THROWS_WITH(pseudocontrol(empty, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(0),
                                  Eigen::VectorXd::Zero(0)),
                    Catch::Contains("K_r 0x0") && Catch::Contains("pseudocontrol (req~eq27~1)"));
}

// [utest->req~eq27~1]
// [utest->req~eq29~1]
// [utest->req~eq31~1]
TEST_CASE("eq27, eq29, eq31: each wrongly sized signal is refused by name", "[design][error-dynamics]") {
  const ReferenceModel model = f15_reference_model();
  const IntegratorChain chain = integrator_chain(model.r);
  const MatchingGains gains = matching_gains(model);
  const Eigen::VectorXd z5 = Eigen::VectorXd::Zero(5), z3 = Eigen::VectorXd::Zero(3), z2 = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_WITH(pseudocontrol(gains, z5, z3, z3, z3), Catch::Contains("y_M has 3 entries, expected 5"));
  CHECK_THROWS_WITH(pseudocontrol(gains, z5, z5, z2, z3), Catch::Contains("y_c has 2 entries, expected 3"));
  CHECK_THROWS_AS(pseudocontrol(gains, z5, z5, z3, z2), DimensionError);
  CHECK_THROWS_WITH(pseudocontrol(gains, z5, z5, z3, z2), Catch::Contains("nu_ad has 2 entries, expected 3"));

  const MatchedTerms good{z3, z3, z3, z5};
  CHECK(matched_term(gains, good) == z3);
  CHECK_THROWS_WITH(matched_term(gains, {z2, z3, z3, z5}), Catch::Contains("Delta has 2 entries"));
  CHECK_THROWS_WITH(matched_term(gains, {z3, z2, z3, z5}), Catch::Contains("nu_ad has 2 entries"));
  CHECK_THROWS_WITH(matched_term(gains, {z3, z3, z2, z5}), Catch::Contains("d has 2 entries"));
  CHECK_THROWS_WITH(matched_term(gains, {z3, z3, z3, z3}),
                    Catch::Contains("Etilde has 3 entries, expected 5") && Catch::Contains("req~eq29~1"));

  const MatchingGains narrow{Eigen::MatrixXd::Zero(3, 4), gains.K_r};
  CHECK_THROWS_AS(closed_loop_output_derivative(chain, narrow, z5, z3, good), DimensionError);
  CHECK_THROWS_WITH(closed_loop_output_derivative(chain, narrow, z5, z3, good),
                    Catch::Contains("closed-loop output dynamics (req~eq29~1): K_e is 3x4, expected 3x5"));
  CHECK_THROWS_WITH(closed_loop_output_derivative(chain, gains, z3, z3, good), Catch::Contains("ybar has 3 entries"));
  CHECK_THROWS_WITH(closed_loop_output_derivative(chain, gains, z5, z5, good), Catch::Contains("y_c has 5 entries"));
  CHECK_THROWS_WITH(tracking_error_derivative(model, narrow, z5, good),
                    Catch::Contains("tracking-error dynamics (req~eq31~1): K_e is 3x4"));
  CHECK_THROWS_WITH(tracking_error_derivative(model, gains, z3, good), Catch::Contains("E has 3 entries, expected 5"));
  CHECK(tracking_error_derivative(model, gains, z5, good) == z5);
}
