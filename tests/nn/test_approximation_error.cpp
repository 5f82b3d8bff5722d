#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <functional>
#include <limits>

#include "andi/nn/approximation_error.hpp"
#include "support/numeric.hpp"
#include "support/random.hpp"

using namespace andi::nn;
using andi::testing::random_matrix;

// [utest->req~eq15~1]
// [utest->dsn~eq15-residual-definition~1]
TEST_CASE("eq15: exact difference = linear part - w, to rounding, for any weights and input", "[nn][eq15][property]") {
  rc::prop("Taylor identity", [] {
    const auto n1 = *rc::gen::inRange<Eigen::Index>(0, 8);
    const auto n2 = *rc::gen::inRange<Eigen::Index>(1, 12);
    const auto n3 = *rc::gen::inRange<Eigen::Index>(1, 4);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const double scale = *rc::gen::element(0.1, 1.0, 5.0);
    const Eigen::VectorXd a = draw_activation_potentials(n2, seed);
    const ShlWeights ideal{random_matrix(n1 + 1, n2, seed + 1, scale), random_matrix(n2 + 1, n3, seed + 2, scale)};
    const ShlWeights estimate{random_matrix(n1 + 1, n2, seed + 3, scale), random_matrix(n2 + 1, n3, seed + 4, scale)};
    Eigen::VectorXd mu = random_matrix(n1 + 1, 1, seed + 5, 3.0);
    mu(0) = 1.0;
    const TaylorExpansion t = taylor_expansion(a, ideal, estimate, mu);
    // Each side is a sum of products of terms bounded by the weights' and mu's sizes; the
    // rounding error of such sums is a small multiple of eps times the sum of magnitudes.
    const double magnitude = t.exact.cwiseAbs().sum() + t.linear.cwiseAbs().sum() + t.residual_w.cwiseAbs().sum() +
                             (ideal.W.cwiseAbs().sum() + estimate.W.cwiseAbs().sum()) *
                                 (1.0 + (ideal.V.cwiseAbs().sum() + estimate.V.cwiseAbs().sum()) * mu.cwiseAbs().sum());
    const double tol = 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
    RC_ASSERT((t.exact - (t.linear - t.residual_w)).cwiseAbs().maxCoeff() <= tol);
  });
}

// [utest->req~eq15~1]
TEST_CASE("eq15: with What = W, w is second order in Vtilde^T mu", "[nn][eq15]") {
  const Eigen::VectorXd a = draw_activation_potentials(6, 5);
  const ShlWeights ideal{random_matrix(4, 6, 6), random_matrix(7, 2, 7)};
  const Eigen::MatrixXd direction = random_matrix(4, 6, 8);
  Eigen::VectorXd mu = random_matrix(4, 1, 9, 2.0);
  mu(0) = 1.0;
  double previous = 0.0;
  // w = c t^2 + O(t^3): halving t divides w by 4 (1 + O(t)); at t <= 1e-2 the third-order
  // share is below 1 % for weights of order one.
  for (const double t : {1e-2, 5e-3, 2.5e-3, 1.25e-3}) {
    const ShlWeights estimate{ideal.V - t * direction, ideal.W};
    const double w = taylor_expansion(a, ideal, estimate, mu).residual_w.norm();
    if (previous > 0.0) CHECK(previous / w == Approx(4.0).epsilon(0.01));
    previous = w;
  }
}

// [utest->req~eq15~1]
TEST_CASE("eq15: the exact gradients of g^T exact and g^T w agree with central differences", "[nn][eq15][property]") {
  rc::prop("gradients of eq15's terms", [] {
    const auto n1 = *rc::gen::inRange<Eigen::Index>(0, 6);
    const auto n2 = *rc::gen::inRange<Eigen::Index>(1, 8);
    const auto n3 = *rc::gen::inRange<Eigen::Index>(1, 3);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const double scale = *rc::gen::element(0.1, 1.0, 3.0);
    const Eigen::VectorXd a = draw_activation_potentials(n2, seed);
    const ShlWeights ideal{random_matrix(n1 + 1, n2, seed + 1, scale), random_matrix(n2 + 1, n3, seed + 2, scale)};
    const Eigen::VectorXd g = random_matrix(n3, 1, seed + 6);
    // The variables u = (mu, vec Wtilde, vec Vtilde), the estimate ideal - (Wtilde, Vtilde).
    const Eigen::Index nm = n1 + 1, nw = ideal.W.size(), nv = ideal.V.size();
    Eigen::VectorXd u(nm + nw + nv);
    u << random_matrix(nm, 1, seed + 5, 3.0), random_matrix(nw, 1, seed + 3, scale),
        random_matrix(nv, 1, seed + 4, scale);
    u(0) = 1.0;
    const auto estimate_at = [&](const Eigen::VectorXd& v) {
      return ShlWeights{ideal.V - v.tail(nv).reshaped(nm, n2), ideal.W - v.segment(nm, nw).reshaped(n2 + 1, n3)};
    };
    const auto pack = [&](const TaylorGradient& d) {
      Eigen::VectorXd out(u.size());
      out << d.mu, d.W_tilde.reshaped(), d.V_tilde.reshaped();
      return out;
    };
    const ShlWeights estimate = estimate_at(u);
    const Eigen::VectorXd mu = u.head(nm);
    // One evaluation's rounding: each entry of exact and w within 64 eps times the magnitude of
    // the eq15 identity test above, so g^T of it within |g|_1 times that.
    const TaylorExpansion t = taylor_expansion(a, ideal, estimate, mu);
    const double magnitude = t.exact.cwiseAbs().sum() + t.linear.cwiseAbs().sum() + t.residual_w.cwiseAbs().sum() +
                             (ideal.W.cwiseAbs().sum() + estimate.W.cwiseAbs().sum()) *
                                 (1.0 + (ideal.V.cwiseAbs().sum() + estimate.V.cwiseAbs().sum()) * mu.cwiseAbs().sum());
    const double rounding = 64.0 * andi::testing::kEps * magnitude * g.cwiseAbs().sum();
    const double h = 1e-5;  // about eps^(1/3), where truncation and rounding balance
    const std::function<double(const Eigen::VectorXd&)> exact_of = [&](const Eigen::VectorXd& v) {
      return g.dot(taylor_expansion(a, ideal, estimate_at(v), v.head(nm)).exact);
    };
    const std::function<double(const Eigen::VectorXd&)> residual_of = [&](const Eigen::VectorXd& v) {
      return g.dot(taylor_expansion(a, ideal, estimate_at(v), v.head(nm)).residual_w);
    };
    for (const bool residual : {false, true}) {
      const Eigen::VectorXd analytic =
          pack(residual ? residual_gradient(a, ideal, estimate, mu, g) : exact_gradient(a, ideal, estimate, mu, g));
      const andi::testing::GradientCheck check =
          andi::testing::central_difference_check(residual ? residual_of : exact_of, u, h, rounding);
      RC_ASSERT(((analytic - check.difference).cwiseAbs().array() <= check.tolerance.array()).all());
      // The check is sharp: an error in one term of the derivation moves entries by about the
      // magnitude times |g|_1, a million times the tolerance.
      RC_ASSERT(check.tolerance.maxCoeff() <= 1e-6 * magnitude * g.cwiseAbs().sum());
    }
  });
}

// [utest->req~eq17~1]
TEST_CASE("eq17: Ztilde is block diagonal and its Frobenius norm is the root of the sum of squares", "[nn][eq17]") {
  const Eigen::MatrixXd Wt = random_matrix(11, 1, 1);
  const Eigen::MatrixXd Vt = random_matrix(24, 10, 2);
  const Eigen::MatrixXd Z = weight_error_block(Wt, Vt);
  CHECK(Z.rows() == 35);
  CHECK(Z.cols() == 11);
  CHECK(Z.topRightCorner(11, 10).isZero(0.0));
  CHECK(Z.bottomLeftCorner(24, 1).isZero(0.0));
  const double z = weight_error_norm(Wt, Vt);
  CHECK(z == Approx(Z.norm()).epsilon(1e-15));
  CHECK(z >= Wt.norm());
  CHECK(z >= Vt.norm());
  CHECK(z <= Wt.norm() + Vt.norm());
}

// [utest->req~eq16~1]
// [utest->dsn~eq16-gamma-constants~1]
TEST_CASE("eq16: the constants on hand values", "[nn][eq16]") {
  const ResidualBoundConstants c = residual_bound_constants({0.5, 2.0, 3.0, 4.0, 0.25, 9});
  CHECK(c.gamma1 == Approx(0.5 / 4.0 * 2.0 * 5.0));
  CHECK(c.gamma2 == Approx(0.25 + 3.0 * 4.0));
  CHECK_THROWS_AS(residual_bound_constants({0.5, -1.0, 3.0, 4.0, 0.0, 9}), NetworkInputError);
}

// [utest->req~eq18~1]
// [utest->dsn~eq18-bound-derivation~1]
TEST_CASE("eq18: the constants on hand values, and both sides evaluated", "[nn][eq18]") {
  const ApproximationBoundConstants c = approximation_bound_constants(10, 2.0, 0.5);
  CHECK(c.alpha1 == Approx(std::sqrt(11.0)));
  CHECK(c.alpha2 == Approx(4.0 * std::sqrt(11.0) + 0.5));
  CHECK(c.alpha2_tight == Approx(2.0 * std::sqrt(10.0) + 0.5));

  // Ideal = estimate: lhs is ||epsilon|| and rhs is alpha2.
  const Eigen::VectorXd a = draw_activation_potentials(10, 1);
  const ShlWeights w{random_matrix(3, 10, 2), random_matrix(11, 1, 3)};
  const Eigen::Vector3d mu(1.0, 0.5, -0.5);
  const BoundSides sides = approximation_bound(a, w, w, mu, Eigen::VectorXd::Constant(1, 0.3), c);
  CHECK(sides.lhs == Approx(0.3));
  CHECK(sides.rhs == Approx(c.alpha2));
  CHECK(sides.holds());
}

// [utest->req~eq15~1]
TEST_CASE(
    "eq15: ideal weights, estimates and mu of different sizes, and a g that does not fit the outputs, are "
    "refused with the sizes named",
    "[nn][eq15]") {
  const Eigen::VectorXd a = draw_activation_potentials(2, 1);
  const ShlWeights w{random_matrix(3, 2, 2), random_matrix(3, 1, 3)};
  const Eigen::Vector3d mu(1.0, 0.5, -0.5);
  const char* const sizes = "approximation error (req~eq15~1): ideal weights, estimates and mu have different sizes";
  for (const ShlWeights& other : {ShlWeights{random_matrix(4, 2, 4), w.W}, ShlWeights{random_matrix(3, 3, 4), w.W},
                                  ShlWeights{w.V, random_matrix(4, 1, 5)}, ShlWeights{w.V, random_matrix(3, 2, 5)}}) {
    CHECK_THROWS_AS(taylor_expansion(a, w, other, mu), NetworkInputError);
    CHECK_THROWS_WITH(taylor_expansion(a, w, other, mu), Catch::Contains(sizes));
  }
  CHECK_THROWS_WITH(taylor_expansion(a, w, w, Eigen::Vector2d(1.0, 0.5)), Catch::Contains(sizes));
  CHECK(taylor_expansion(a, w, w, mu).exact.isZero(0.0));
  const Eigen::Vector2d g(1.0, 2.0);
  CHECK_THROWS_AS(exact_gradient(a, w, w, mu, g), NetworkInputError);
  CHECK_THROWS_WITH(
      exact_gradient(a, w, w, mu, g),
      Catch::Contains("eq15 gradient (req~eq15~1): the weight vector g has 2 entries, the network 1 outputs"));
  CHECK_THROWS_WITH(residual_gradient(a, w, w, mu, g), Catch::Contains("g has 2 entries"));
}

// [utest->dsn~eq16-gamma-constants~1]
// [utest->req~eq18~1]
TEST_CASE("eq16, eq18: a NaN or infinite bound in eq16, and n2 = 0 or a negative or NaN bound in eq18, are refused",
          "[nn][eq16][eq18]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  // With the traps on: the checks use std::isgreaterequal and std::isfinite.
  CHECK_THROWS_AS(residual_bound_constants({nan, 2.0, 3.0, 4.0, 0.25, 9}), NetworkInputError);
  CHECK_THROWS_WITH(
      residual_bound_constants({0.5, 2.0, 3.0, inf, 0.25, 9}),
      Catch::Contains("eq16 constants (dsn~eq16-gamma-constants~1): bounds must be finite and non-negative"));
  CHECK_THROWS_AS(residual_bound_constants({0.5, 2.0, 3.0, 4.0, -0.25, 9}), NetworkInputError);
  const char* const eq18 = "eq18 constants (req~eq18~1): need n2 >= 1, finite W* >= 0, finite eps_m >= 0";
  CHECK_THROWS_AS(approximation_bound_constants(0, 2.0, 0.5), NetworkInputError);
  CHECK_THROWS_WITH(approximation_bound_constants(0, 2.0, 0.5), Catch::Contains(eq18));
  CHECK_THROWS_WITH(approximation_bound_constants(10, -2.0, 0.5), Catch::Contains(eq18));
  CHECK_THROWS_WITH(approximation_bound_constants(10, 2.0, nan), Catch::Contains(eq18));
  // An infinite W* or eps_m would make alpha_2 infinite: no bound, so refused like the others.
  CHECK_THROWS_WITH(approximation_bound_constants(10, inf, 0.5), Catch::Contains(eq18));
  CHECK_THROWS_WITH(approximation_bound_constants(10, 2.0, inf), Catch::Contains(eq18));
}
