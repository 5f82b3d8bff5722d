// Numerical checks of the claims of Section III that the proof of Theorem 1 uses: the Taylor
// identity (eq15) and the bounds eq16 and eq18, over generated ideal weights within their
// bounds, estimates anywhere, inputs within mu_max and ideal-network errors within eps_m.
// A failure here would be a finding against the paper (or against our constants), not a
// tolerance to loosen.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "andi/nn/approximation_error.hpp"
#include "support/random.hpp"

using namespace andi::nn;
using andi::testing::random_matrix;

namespace {

// A matrix with Frobenius norm exactly `norm` times a draw in (0, 1].
Eigen::MatrixXd within_norm(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed, double norm) {
  Eigen::MatrixXd M = random_matrix(rows, cols, seed);
  const double fraction = 0.05 + 0.95 * SeededUniform(seed ^ 0xabcdefull).next();
  return M * (fraction * norm / std::max(M.norm(), 1e-300));
}

struct BoundCase {
  Eigen::VectorXd a;
  ShlWeights ideal;
  ShlWeights estimate;
  Eigen::VectorXd mu;
  Eigen::VectorXd epsilon;
  ResidualBoundInputs bounds;
};

BoundCase generate_bound_case() {
  const auto n1 = *rc::gen::inRange<Eigen::Index>(0, 24);
  const auto n2 = *rc::gen::inRange<Eigen::Index>(1, 12);
  const auto n3 = *rc::gen::inRange<Eigen::Index>(1, 4);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  BoundCase c;
  c.bounds.V_star = *rc::gen::element(0.1, 1.0, 10.0);
  c.bounds.W_star = *rc::gen::element(0.1, 1.0, 10.0);
  c.bounds.mu_max = *rc::gen::element(1.0, 3.0, 10.0);
  c.bounds.eps_m = *rc::gen::element(0.0, 0.01, 1.0);
  c.bounds.n2 = n2;
  c.a = draw_activation_potentials(n2, seed);
  c.bounds.a_max = c.a.maxCoeff();
  c.ideal = {within_norm(n1 + 1, n2, seed + 1, c.bounds.V_star), within_norm(n2 + 1, n3, seed + 2, c.bounds.W_star)};
  // Estimates: near the ideal weights or far from them.
  const double spread = *rc::gen::element(1e-3, 0.1, 1.0, 10.0);
  c.estimate = {c.ideal.V + random_matrix(n1 + 1, n2, seed + 3, spread),
                c.ideal.W + random_matrix(n2 + 1, n3, seed + 4, spread)};
  // mu: the bias input 1 and the rest scaled so that ||mu|| <= mu_max.
  c.mu = Eigen::VectorXd::Zero(n1 + 1);
  c.mu(0) = 1.0;
  if (n1 > 0) {
    const double room = std::sqrt(c.bounds.mu_max * c.bounds.mu_max - 1.0);
    c.mu.tail(n1) = within_norm(n1, 1, seed + 5, room);
  }
  c.epsilon = within_norm(n3, 1, seed + 6, c.bounds.eps_m);
  return c;
}

// Rounding allowance on the right-hand side of an inequality between quantities of size rhs.
double rounding(double rhs) { return 1e3 * std::numeric_limits<double>::epsilon() * (1.0 + rhs); }

}  // namespace

// [proof->req~eq15~1]
// [proof->dsn~eq15-residual-definition~1]
TEST_CASE("eq15 holds as an identity with w of dsn~eq15-residual-definition~1", "[proof][eq15][property]") {
  rc::prop("exact = linear - w", [] {
    const BoundCase c = generate_bound_case();
    const TaylorExpansion t = taylor_expansion(c.a, c.ideal, c.estimate, c.mu);
    const double size = t.exact.norm() + t.linear.norm() + t.residual_w.norm();
    RC_ASSERT((t.exact - t.linear + t.residual_w).norm() <= rounding(size));
  });
}

// [proof->req~eq16~1]
// [proof->dsn~eq16-gamma-constants~1]
TEST_CASE("eq16 holds with gamma1, gamma2 of dsn~eq16-gamma-constants~1", "[proof][eq16][property]") {
  rc::prop("||eps - w|| <= gamma1 ||Ztilde||_F + gamma2", [] {
    const BoundCase c = generate_bound_case();
    const BoundSides s = residual_bound(c.a, c.ideal, c.estimate, c.mu, c.epsilon, residual_bound_constants(c.bounds));
    RC_ASSERT(s.lhs <= s.rhs + rounding(s.rhs));
  });
}

// [proof->req~eq18~1]
// [proof->dsn~eq18-bound-derivation~1]
TEST_CASE("eq18 holds with the paper's alpha1, alpha2 and with the tighter alpha2'", "[proof][eq18][property]") {
  rc::prop("||Delta - nu_ad|| <= alpha1 ||Ztilde||_F + alpha2 (and alpha2')", [] {
    const BoundCase c = generate_bound_case();
    ApproximationBoundConstants k = approximation_bound_constants(c.bounds.n2, c.bounds.W_star, c.bounds.eps_m);
    const BoundSides paper = approximation_bound(c.a, c.ideal, c.estimate, c.mu, c.epsilon, k);
    RC_ASSERT(paper.lhs <= paper.rhs + rounding(paper.rhs));
    k.alpha2 = k.alpha2_tight;
    const BoundSides tight = approximation_bound(c.a, c.ideal, c.estimate, c.mu, c.epsilon, k);
    RC_ASSERT(tight.lhs <= tight.rhs + rounding(tight.rhs));
  });
}
