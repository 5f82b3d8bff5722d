#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "andi/nn/shl_network.hpp"
#include "andi/stability/direct_bound.hpp"
#include "support/random.hpp"

using namespace andi;
using namespace andi::stability;

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE("direct bound, scalar linear system x_dot = -a x + d, |d| <= d_m, L = p x^2: c* = p (d_m / a)^2",
          "[stability][direct-bound]") {
  const double a = 2.0, d_m = 0.3, p = 5.0;
  // dL/dt = 2 p x (-a x + d) <= -2 p a x^2 + 2 p |x| d_m.
  DirectBoundProblem problem{Eigen::MatrixXd::Constant(1, 1, p),
                             10.0,
                             {},
                             {},
                             [&](const Eigen::VectorXd& z, const Eigen::VectorXd&) {
                               return -2.0 * p * a * z(0) * z(0) + 2.0 * p * std::abs(z(0)) * d_m;
                             },
                             {}};
  const DirectBoundResult r = direct_ultimate_bound(problem);
  const double expected = p * std::pow(d_m / a, 2);
  REQUIRE(r.exists.holds());
  // The rays' bisection ends within 1e-14 R of the crossing; Ipopt's point may violate U >= 0 by
  // its feasibility tolerance 1e-9, i.e. |x| by 1e-9 / |U'(x*)| = 1e-9 / (2 p d_m) = 3e-10, which is
  // 2e-9 of x* = 0.15 and 4e-9 of c*.
  CHECK(r.c_star == Approx(expected).epsilon(1e-8));
  CHECK(r.c_sampled <= r.c_star);
  REQUIRE(r.zeta_bound().has_value());
  CHECK(*r.zeta_bound() == Approx(d_m / a).epsilon(1e-8));
  CHECK(r.alpha == Approx(p * 100.0));

  SECTION("a ball smaller than the set where dL/dt may be positive gives no bound") {
    problem.R = 0.5 * d_m / a;
    const DirectBoundResult small = direct_ultimate_bound(problem);
    CHECK_FALSE(small.exists.holds());
    CHECK(small.rays_reaching_R > 0);
    CHECK_FALSE(small.zeta_bound().has_value());
  }
}

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE("direct bound, linear-in-parameters network with sigma-modification: c* in closed form when a = kappa gamma",
          "[stability][direct-bound]") {
  // e_dot = -a e + Wt^T phi(s) + eps (|eps| <= eps_m), What_dot = gamma (phi e - kappa What), Wt = W* - What,
  // L = e^2 + Wt^T Wt / gamma. The phi terms cancel in dL/dt, which leaves
  // -2 a e^2 + 2 |e| eps_m - 2 kappa |Wt|^2 + 2 kappa Wt^T W*. With u = e, v = Wt / sqrt(gamma) and
  // a = kappa gamma, dL/dt >= 0 is the union of two balls of radius r = sqrt(rho / (2 a)) centred at
  // (+-eps_m / (2a), W* / (2 sqrt(gamma))), rho = eps_m^2 / (2a) + kappa |W*|^2 / 2, and
  // L = u^2 + |v|^2, so c* = (|centre| + r)^2.
  const double kappa = 0.5, gamma = 4.0, a = kappa * gamma, eps_m = 0.7;
  const Eigen::Vector3d W_star(0.8, -1.1, 0.4);
  const auto phi = [](double s) { return Eigen::Vector3d(1.0, s, std::sin(3.0 * s)); };
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(4, 4) / gamma;
  M(0, 0) = 1.0;
  const DirectBoundProblem problem{M,
                                   20.0,
                                   Eigen::VectorXd::Constant(1, -1.0),
                                   Eigen::VectorXd::Constant(1, 1.0),
                                   [&](const Eigen::VectorXd& z, const Eigen::VectorXd& s) {
                                     const double e = z(0);
                                     const Eigen::Vector3d Wt = z.tail(3), What = W_star - Wt, f = phi(s(0));
                                     const double e_dot_known = -a * e + Wt.dot(f);
                                     const Eigen::Vector3d Wt_dot = -gamma * (f * e - kappa * What);
                                     return 2.0 * e * e_dot_known + 2.0 * std::abs(e) * eps_m +
                                            2.0 * Wt.dot(Wt_dot) / gamma;
                                   },
                                   {}};
  const double rho = eps_m * eps_m / (2.0 * a) + kappa * W_star.squaredNorm() / 2.0;
  const double r = std::sqrt(rho / (2.0 * a));
  const double centre = std::hypot(eps_m / (2.0 * a), W_star.norm() / (2.0 * std::sqrt(gamma)));
  const double expected = std::pow(centre + r, 2);
  DirectBoundOptions options;
  options.seed = 7;
  const DirectBoundResult res = direct_ultimate_bound(problem, options);
  std::string runs;
  for (const NlpRun& run : res.ipopt.runs)
    runs.append(run.status_name)
        .append(" L = ")
        .append(std::to_string(-run.f * res.alpha))
        .append(" violation ")
        .append(std::to_string(run.max_violation))
        .append("; ");
  INFO("Ipopt runs: " << runs << "rays " << res.c_sampled << ", expected " << expected);
  REQUIRE(res.exists.holds());
  REQUIRE(res.c_ipopt.has_value());
  // Ipopt's tolerance 1e-10 on the scaled objective, its point pulled into the set along its ray; the
  // rays alone land below the maximum.
  CHECK(res.c_star == Approx(expected).epsilon(1e-7));
  CHECK(res.c_sampled <= expected * (1.0 + 1e-12));
  CHECK(res.c_sampled > 0.5 * expected);
  // The maximiser lies on the boundary of the set: the bound of dL/dt is zero there.
  CHECK(std::abs(res.argmax.ldot_upper) <= 1e-7 * expected * a);
}

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE("direct bound: the worst case of eqA3 over |eps| <= eps_m, |d| <= d_m is attained and never exceeded",
          "[stability][direct-bound]") {
  const Eigen::Index n1 = 2, n2 = 3;
  const Eigen::MatrixXd P = (Eigen::Matrix2d() << 2.0, 0.3, 0.3, 1.0).finished();
  const Eigen::MatrixXd Pt = (Eigen::Matrix2d() << 0.5, -0.1, -0.1, 0.8).finished();
  const Eigen::MatrixXd A_M = (Eigen::Matrix2d() << 0.0, 1.0, -4.0, -4.0).finished();
  const Eigen::MatrixXd A_t = (Eigen::Matrix2d() << -10.0, 1.0, -30.0, -4.0).finished();
  const Eigen::MatrixXd B = Eigen::Vector2d(0.0, 1.0), K_e = (Eigen::RowVector2d() << 4.0, 4.0).finished();
  const ShlLdotModel model{{A_M, A_t, B, K_e, P, Pt},
                           nn::AdaptationGains::scalar(n1, n2, 2.0, 3.0, 0.2, 0.1),
                           nn::draw_activation_potentials(n2, 5),
                           {testing::random_matrix(n1 + 1, n2, 6), testing::random_matrix(n2 + 1, 1, 7)},
                           nn::initial_weights(n1, n2, 1, 8, 0.5),
                           0.3,
                           0.2};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Eigen::VectorXd zeta = testing::random_matrix(4 + (n2 + 1) + (n1 + 1) * n2, 1, 100 + seed);
    const Eigen::VectorXd s = testing::random_matrix(n1, 1, 200 + seed);
    const double worst = shl_ldot_worst_case(model, zeta, s).total;
    ClosedLoopSample c = shl_sample_at(model, zeta, s);
    const double row = (B.transpose() * (P * c.E + Pt * (c.E - c.E_hat)))(0);
    const double scale = 1.0 + std::abs(worst);
    // Attained at eps = -eps_m sign(row), d = -d_m sign(row) ...
    c.epsilon(0) = -model.eps_m * (row > 0.0 ? 1.0 : -1.0);
    c.d(0) = -model.d_m * (row > 0.0 ? 1.0 : -1.0);
    CHECK(std::abs(lyapunov_derivative(model.dynamics, model.gains, c).total - worst) <= 1e-12 * scale);
    // ... and no other admissible eps, d exceeds it.
    for (int k = 0; k < 5; ++k) {
      const Eigen::MatrixXd ed = testing::random_matrix(2, 1, 300 + 10 * seed + static_cast<std::uint64_t>(k));
      c.epsilon(0) = model.eps_m * ed(0, 0);
      c.d(0) = model.d_m * ed(1, 0);
      CHECK(lyapunov_derivative(model.dynamics, model.gains, c).total <= worst + 1e-12 * scale);
    }
  }
}

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE("direct bound: the block bounds of a level set are attained on the block's eigenvector, bad inputs throw",
          "[stability][direct-bound]") {
  const LyapunovWeights w =
      lyapunov_weights(Eigen::MatrixXd::Constant(1, 1, 0.01), Eigen::MatrixXd::Constant(1, 1, 0.05),
                       2.0 * Eigen::MatrixXd::Identity(5, 5), 4.0 * Eigen::MatrixXd::Identity(2, 2));
  const LevelSetBlockBounds b = level_set_block_bounds(w, 9.0);
  CHECK(b.E == Approx(30.0));
  CHECK(b.E_tilde == Approx(std::sqrt(9.0 / 0.05)));
  CHECK(b.Z_tilde == Approx(std::sqrt(9.0 * 4.0)));
  CHECK(b.zeta == Approx(30.0));
  DirectBoundProblem p{Eigen::MatrixXd::Constant(1, 1, -1.0),
                       1.0,
                       {},
                       {},
                       [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return -1.0; },
                       {}};
  CHECK_THROWS_AS(direct_ultimate_bound(p), StabilityInputError);
  p.M(0, 0) = 1.0;
  p.R = 0.0;
  CHECK_THROWS_AS(direct_ultimate_bound(p), StabilityInputError);
  p.R = 1.0;
  p.s_lower = Eigen::VectorXd::Constant(1, 1.0);
  p.s_upper = Eigen::VectorXd::Constant(1, 0.0);
  CHECK_THROWS_AS(direct_ultimate_bound(p), StabilityInputError);
}

namespace {

// A problem of one zeta coordinate and no signals whose bound of dL/dt is -1 everywhere.
DirectBoundProblem direct_bound_refusing_problem() {
  return {Eigen::MatrixXd::Identity(1, 1),
          1.0,
          {},
          {},
          [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return -1.0; },
          {}};
}

}  // namespace

// [utest->dsn~direct-ultimate-bound~1]
// [utest->dsn~test-fp-traps~1]
TEST_CASE(
    "direct bound: an M that is empty, not square, not symmetric or not finite, an R or a box that is not "
    "finite, and a missing bound of dL/dt are refused by name under the FP traps",
    "[stability][direct-bound]") {
  const std::string spd = "direct ultimate bound (dsn~direct-ultimate-bound~1): M must be symmetric positive definite";
  const auto refuse = [](const DirectBoundProblem& p, const std::string& needle) {
    CHECK_THROWS_AS(direct_ultimate_bound(p), StabilityInputError);
    CHECK_THROWS_WITH(direct_ultimate_bound(p), Catch::Contains(needle));
  };
  DirectBoundProblem p = direct_bound_refusing_problem();
  REQUIRE(direct_ultimate_bound(p, {4, 4, 1e-8, 8, 1, {1e-10, 150, 1e-9}}).exists.holds());
  p.M = Eigen::MatrixXd(0, 0);
  refuse(p, spd);
  p.M = Eigen::MatrixXd::Identity(1, 2);
  refuse(p, spd);
  p.M = (Eigen::Matrix2d() << 1.0, 0.5, 0.0, 1.0).finished();
  refuse(p, spd);
  // Non-finite entries with the traps on (dsn~test-fp-traps~1): the check must throw its typed
  // error, not raise FE_INVALID (Eigen's allFinite() computes inf - inf).
  p.M = Eigen::MatrixXd::Constant(1, 1, std::numeric_limits<double>::infinity());
  refuse(p, spd);
  p = direct_bound_refusing_problem();
  p.R = std::numeric_limits<double>::quiet_NaN();
  refuse(p, "R = nan must be positive and finite");
  p.R = std::numeric_limits<double>::infinity();
  refuse(p, "R = inf must be positive and finite");
  p.R = -1.0;
  refuse(p, "R = -1.000000 must be positive and finite");
  const std::string box = "the box D of the signals is inverted, not finite, or its bounds differ in size";
  p = direct_bound_refusing_problem();
  p.s_lower = Eigen::VectorXd::Zero(2);
  p.s_upper = Eigen::VectorXd::Ones(1);
  refuse(p, box);
  p.s_lower = Eigen::VectorXd::Zero(1);
  p.s_upper = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  refuse(p, box);
  p.s_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  p.s_upper = Eigen::VectorXd::Ones(1);
  refuse(p, box);
  // Finite bounds whose width is past double's range: refused by name, not an overflow (SIGFPE
  // under the traps) in the width, the midpoint or a draw inside the box.
  p.s_lower = Eigen::VectorXd::Constant(1, -1e308);
  p.s_upper = Eigen::VectorXd::Constant(1, 1e308);
  refuse(p, "the box D of the signals is wider than double's range");
  // A box at the edge of the range whose width is small: its midpoint must not overflow either.
  p.s_lower = Eigen::VectorXd::Constant(1, 1e308);
  p.s_upper = Eigen::VectorXd::Constant(1, 1e308);
  CHECK(direct_ultimate_bound(p, {4, 4, 1e-8, 8, 1, {1e-10, 150, 1e-9}}).exists.holds());
  p = direct_bound_refusing_problem();
  p.ldot_upper = nullptr;
  refuse(p, "no bound of dL/dt given");
}

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE(
    "direct bound: a start of the wrong size is refused, a zero start and one never inside the set are "
    "dropped, a start outside the set is pulled in to its edge",
    "[stability][direct-bound]") {
  const DirectBoundOptions no_rays{0, 4, 1e-8, 8, 1, {1e-10, 150, 1e-9}};
  DirectBoundProblem p = direct_bound_refusing_problem();
  p.starts = {{Eigen::VectorXd::Ones(2), Eigen::VectorXd(0)}};
  CHECK_THROWS_AS(direct_ultimate_bound(p, no_rays), StabilityInputError);
  CHECK_THROWS_WITH(direct_ultimate_bound(p, no_rays), Catch::Contains("a start has the wrong size"));
  p.starts = {{Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)}};
  CHECK_THROWS_WITH(direct_ultimate_bound(p, no_rays), Catch::Contains("a start has the wrong size"));
  // dL/dt <= -1 everywhere: a start of norm 0 and a start that halves down to 1e-12 without
  // entering the set are both dropped, so there is nothing to maximise and c* = 0.
  p.starts = {{Eigen::VectorXd::Zero(1), Eigen::VectorXd(0)}, {Eigen::VectorXd::Ones(1), Eigen::VectorXd(0)}};
  const DirectBoundResult dropped = direct_ultimate_bound(p, no_rays);
  CHECK(dropped.ipopt.runs.empty());
  CHECK(dropped.c_star == 0.0);
  CHECK(dropped.exists.holds());

  // The set is the unit disc (bound 1 - |zeta|^2) inside R = 4, L = zeta1^2 + 10 zeta2^2: the start
  // (0, 2) is halved to (0, 1), on the edge, and is the only Ipopt start; the maximum of L over the
  // disc is 10 at (0, +-1).
  DirectBoundProblem disc{Eigen::Vector2d(1.0, 10.0).asDiagonal(),
                          4.0,
                          {},
                          {},
                          [](const Eigen::VectorXd& z, const Eigen::VectorXd&) { return 1.0 - z.squaredNorm(); },
                          {{Eigen::Vector2d(0.0, 2.0), Eigen::VectorXd(0)}}};
  const DirectBoundResult r = direct_ultimate_bound(disc, no_rays);
  CHECK(r.rays_reaching_R == 0);
  CHECK(r.ipopt.runs.size() == 1);
  // Ipopt's point, pulled into the disc, is within its tolerance 1e-9 of the edge.
  CHECK(r.c_star == Approx(10.0).epsilon(1e-8));
  CHECK(r.c_star <= 10.0);
  CHECK(r.exists.holds());  // alpha = lambda_min(M) R^2 = 16 > 10
}

// [utest->dsn~direct-ultimate-bound~1]
TEST_CASE(
    "direct bound: the NN sample refuses an input of the wrong size, structural starts without signals hold "
    "the two weight scalings only",
    "[stability][direct-bound]") {
  const Eigen::Index n1 = 2, n2 = 3;
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd A_M = (Eigen::Matrix2d() << 0.0, 1.0, -4.0, -4.0).finished();
  const ShlLdotModel model{{A_M, A_M, Eigen::Vector2d(0.0, 1.0), (Eigen::RowVector2d() << 4.0, 4.0).finished(), P, P},
                           nn::AdaptationGains::scalar(n1, n2, 2.0, 3.0, 0.2, 0.1),
                           nn::draw_activation_potentials(n2, 5),
                           {testing::random_matrix(n1 + 1, n2, 6), testing::random_matrix(n2 + 1, 1, 7)},
                           nn::initial_weights(n1, n2, 1, 8, 0.5),
                           0.0,
                           0.0};
  const Eigen::VectorXd zeta = Eigen::VectorXd::Zero(4 + (n2 + 1) + (n1 + 1) * n2);
  CHECK_THROWS_AS(shl_sample_at(model, zeta, Eigen::VectorXd::Zero(3)), StabilityInputError);
  CHECK_THROWS_WITH(shl_sample_at(model, zeta, Eigen::VectorXd::Zero(3)),
                    Catch::Contains("3 NN inputs given, the network has 2"));
  const auto starts = shl_structural_starts(model, Eigen::VectorXd(0), Eigen::VectorXd(0));
  REQUIRE(starts.size() == 2);
  const Eigen::VectorXd W = (model.ideal.W - model.initial.W).reshaped();
  CHECK(starts[0].first.segment(4, W.size()) == 0.5 * W);
  CHECK(starts[1].first.segment(4, W.size()) == W);
  CHECK(starts[1].second.size() == 0);
}
