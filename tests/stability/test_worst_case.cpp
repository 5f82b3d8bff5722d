#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/stability/worst_case.hpp"
#include "support/numeric.hpp"
#include "support/random.hpp"

using namespace andi;
using namespace andi::stability;

namespace {

// The wing-rock polynomial on phi in [-1, 1] rad, p in [-2, 2] rad/s, with its gradient.
ScalarOnBox wing_rock_on_box() {
  const benchmark::PolynomialUncertainty poly = benchmark::literature_wing_rock();
  ScalarOnBox f;
  f.box.lower = Eigen::Vector2d(-1.0, -2.0);
  f.box.upper = Eigen::Vector2d(1.0, 2.0);
  f.value = [poly](const Eigen::VectorXd& x) { return poly(x(0), x(1)); };
  f.gradient = [poly](const Eigen::VectorXd& x) {
    const double phi = x(0), p = x(1), t1 = poly.theta(0), t2 = poly.theta(1), t3 = poly.theta(2), t4 = poly.theta(3),
                 t5 = poly.theta(4);
    const double sphi = phi > 0 ? 1.0 : (phi < 0 ? -1.0 : 0.0);
    return Eigen::VectorXd(
        Eigen::Vector2d(t1 + t3 * sphi * p + 3 * t5 * phi * phi, t2 + t3 * std::abs(phi) + 2 * t4 * std::abs(p)));
  };
  f.box.input_scale = Eigen::Vector2d(0.5, 1.0);
  return f;
}

}  // namespace

// [utest->req~worst-case-nlp~1]
// [utest->req~worst-case-level-set~1]
TEST_CASE("worst case over Omega_beta: Ipopt's maximum of each block's norm equals the closed form",
          "[stability][ipopt]") {
  const Eigen::MatrixXd M = testing::random_spd(6, 11, 20.0);
  for (const auto& [start, size] : {std::pair<Eigen::Index, Eigen::Index>{0, 2}, {2, 2}, {4, 2}}) {
    const LevelSetExtreme e = max_norm_on_level_set(M, 2.0, start, size, {.starts = 4, .seed = 5});
    INFO("block " << start << ": Ipopt " << e.ipopt << ", closed form " << e.closed_form << ", status "
                  << e.search.best.status_name);
    CHECK(e.search.converged >= 1);
    // Ipopt's KKT tolerance 1e-10 on a problem of order one: the optimum to 1e-6 relative.
    CHECK(e.ipopt == Approx(e.closed_form).epsilon(1e-6));
  }
}

// [utest->req~worst-case-level-set~1]
TEST_CASE("alpha and beta (eq40, eqA10): min and max of L on a sphere equal the eigenvalue forms",
          "[stability][ipopt]") {
  const Eigen::MatrixXd M = testing::random_spd(5, 21, 50.0);
  const SphereExtreme alpha = quadratic_form_on_sphere(M, 0.7, false, {.starts = 6, .seed = 1});
  const SphereExtreme beta = quadratic_form_on_sphere(M, 0.3, true, {.starts = 6, .seed = 2});
  CHECK(alpha.search.converged >= 1);
  CHECK(beta.search.converged >= 1);
  CHECK(alpha.ipopt == Approx(alpha.closed_form).epsilon(1e-6));
  CHECK(beta.ipopt == Approx(beta.closed_form).epsilon(1e-6));
}

// [utest->req~worst-case-ideal-weights~1]
TEST_CASE("ideal weights: a least-squares fit of the wing-rock Delta and the bound eps_m over D",
          "[stability][ipopt]") {
  const ScalarOnBox f = wing_rock_on_box();
  const IdealWeightFit fit =
      fit_ideal_weights(f, nn::draw_activation_potentials(10, 1), {.per_axis = 9, .starts = 2, .seed = 7});
  INFO("rms " << fit.rms_residual << ", eps_m " << fit.eps_m << " (grid " << fit.eps_m_grid << "), fit status "
              << fit.fit.best.status_name << ", " << fit.fit.converged << " of " << fit.fit.runs.size()
              << " converged");
  CHECK(fit.fit.runs.size() == 2);
  // The fit stops at its 400-iteration limit (finding F3: the loss still falls, 0.039 at 400
  // iterations, 0.0032 at 1600, 0.00022 at 6400), so these weights are an iterate, not a minimum;
  // the result says so. eps_m is the bound of these weights all the same.
  CHECK_FALSE(fit.fit_converged());
  CHECK(fit.eps_search.converged >= 1);
  CHECK(fit.eps_m >= fit.eps_m_grid);    // the search starts from the grid's worst points
  CHECK(fit.eps_m >= fit.rms_residual);  // a maximum is at least the RMS
  // The fit is worth having: its residual is a small part of Delta's own size on D
  // (|Delta| reaches 1.8 rad/s^2 at the corners).
  CHECK(fit.rms_residual <= 0.05);
}

// Finding F3 of the robustness report: the fit and the eps_m search took MultiStart::best whether
// or not a start had converged. The fit's statuses are now reported (fit_converged()); an eps_m
// search without a converged start is refused with Ipopt's status, since an unconverged maximum is
// not a bound. An iteration limit of 1 keeps every start from converging.
// [utest->req~robust-ipopt-status~1]
TEST_CASE("ideal weights: an unconverged fit is reported, an eps_m search without a converged start refused",
          "[stability][ipopt][robustness]") {
  const ScalarOnBox f = wing_rock_on_box();
  const Eigen::VectorXd a = nn::draw_activation_potentials(10, 1);
  IdealWeightOptions no_fit;
  no_fit.fit.max_iterations = 1;
  const IdealWeightFit unconverged = fit_ideal_weights(f, a, {.per_axis = 9, .starts = 2, .seed = 7}, no_fit);
  CHECK_FALSE(unconverged.fit_converged());
  CHECK(unconverged.fit.runs.size() == 2);
  for (const auto& run : unconverged.fit.runs) CHECK(run.status_name == "Maximum_Iterations_Exceeded");
  // eps_m is still the bound of the weights it returns: at least the largest residual on the grid.
  CHECK(unconverged.eps_search.converged >= 1);
  CHECK(unconverged.eps_m >= unconverged.eps_m_grid);
  IdealWeightOptions no_eps;
  no_eps.eps_search.max_iterations = 1;
  CHECK_THROWS_AS(fit_ideal_weights(f, a, {.per_axis = 9, .starts = 2, .seed = 7}, no_eps), NlpError);
  CHECK_THROWS_WITH(fit_ideal_weights(f, a, {.per_axis = 9, .starts = 2, .seed = 7}, no_eps),
                    Catch::Contains("eps_m (req~worst-case-ideal-weights~1), maximum of the residual over D: no Ipopt "
                                    "start converged (0 of 8, best status Maximum_Iterations_Exceeded)"));
}

// [utest->req~eq39~1]
// [utest->dsn~eq39-radius~1]
TEST_CASE(
    "eq39: R from D, every zeta of B_R maps into D for every reference state of its box, the level set is "
    "tight, and no R exists when the reference box reaches the edge of D",
    "[stability][ipopt]") {
  // A block-diagonal M of eq38's shape: a 2 x 2 P, a 2 x 2 Ptilde, a weight block.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(7, 7);
  M.topLeftCorner(2, 2) = testing::random_spd(2, 31, 30.0);
  M.block(2, 2, 2, 2) = testing::random_spd(2, 32, 5.0);
  M.bottomRightCorner(3, 3) = 0.2 * Eigen::MatrixXd::Identity(3, 3);
  InputBox D{Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, 1.0)};
  const Eigen::Vector2d y_lo(-0.5, -0.7), y_hi(0.5, 0.8);
  const DomainRadius r = radius_from_domain(M, D, y_lo, y_hi, {.starts = 4, .seed = 9});
  INFO("R = " << r.R << ", closed form " << r.R_closed_form << ", level " << r.level);
  REQUIRE(r.exists);
  CHECK(r.converged == r.runs);
  // Ipopt's KKT tolerance 1e-10 on unit-size extremes: c to 1e-6 relative.
  CHECK(r.level == Approx(r.level_closed_form).epsilon(1e-6));
  CHECK(r.R == Approx(r.R_closed_form).epsilon(1e-6));
  CHECK(r.room(0) == Approx(0.5));
  CHECK(r.room(1) == Approx(1.2));
  // Every zeta with ||zeta|| = R, at every corner of the reference box, maps into D.
  for (std::uint64_t k = 0; k < 500; ++k) {
    const Eigen::VectorXd zeta = r.R * testing::random_matrix(7, 1, 100 + k).normalized();
    for (const double a : {y_lo(0), y_hi(0)}) {
      for (const double b : {y_lo(1), y_hi(1)}) {
        const Eigen::Vector2d ybar = Eigen::Vector2d(a, b) - zeta.head(2);
        CHECK((ybar.array() >= D.lower.array() - 1e-9).all());
        CHECK((ybar.array() <= D.upper.array() + 1e-9).all());
      }
    }
  }
  // The level set is the largest: its extreme point on the limiting axis, scaled by 1.001, leaves D.
  const Eigen::Index k = r.limiting_axis;
  const Eigen::VectorXd direction = M.inverse().col(k);
  const Eigen::VectorXd extreme = direction * std::sqrt(r.level / direction(k));  // E_k = sqrt(c (M^-1)_kk)
  CHECK(extreme.dot(M * extreme) == Approx(r.level).epsilon(1e-12));
  CHECK(1.001 * extreme(k) > r.room(k));
  // A reference bound on the edge of D: no radius.
  CHECK_FALSE(radius_from_domain(M, D, y_lo, Eigen::Vector2d(1.0, 0.8), {.starts = 2, .seed = 9}).exists);
}

// [utest->req~eq16~1]
// [utest->req~eq18~1]
// [utest->dsn~eq45-worst-case-constants~1]
TEST_CASE(
    "eq16 and eq18 worst cases over D and a ball of weight errors: above every sampled point, below the "
    "closed forms, and gamma1 tends to max ||sigma'(V^T mu) V^T mu|| as the ball shrinks",
    "[stability][ipopt]") {
  const benchmark::ShlUncertainty u = benchmark::seeded_shl_uncertainty(10, 1, 1001, 2.0, 1.0, 0.5, 1.0);
  const Eigen::VectorXd& a = u.ideal.activation_potentials;
  const nn::ShlWeights& ideal = u.ideal.weights;
  const InputBox D{Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, 1.0)};
  const double rho = 2.0;
  const ResidualWorstCase w = residual_worst_case(a, ideal, D, 0.0, rho, {.samples = 300, .starts = 4, .seed = 3});
  INFO("gamma1 " << w.gamma1 << " (sampled " << w.gamma1_sampled << ", " << w.gamma_search.best.status_name
                 << "), alpha2 " << w.alpha2 << " (sampled " << w.alpha2_sampled << ", "
                 << w.alpha_search.best.status_name << ")");
  CHECK(w.gamma_search.converged >= 1);
  CHECK(w.alpha_search.converged >= 1);
  CHECK(w.gamma2 == 0.0);  // eps_m = 0: w vanishes at Ztilde = 0
  CHECK(w.gamma1 >= w.gamma1_sampled);
  CHECK(w.alpha2 >= w.alpha2_sampled);
  // Closed forms (dsn~eq16-gamma-constants~1, dsn~eq18-bound-derivation~1): valid bounds, so above
  // the worst case: alpha2 <= sqrt(n2) W* (the tight alpha2'), and at the maximiser of the ratio
  // ||w|| <= gamma1_c z + gamma2_c.
  const double W_star = ideal.W.norm(), V_star = ideal.V.norm(), mu_max = D.mu(D.upper).norm();
  const nn::ResidualBoundConstants closed =
      nn::residual_bound_constants({a.maxCoeff(), mu_max, V_star, W_star, 0.0, 10});
  CHECK(w.alpha2 <= nn::approximation_bound_constants(10, W_star, 0.0).alpha2_tight);
  CHECK(w.gamma1 * w.gamma1_weight_error <= closed.gamma1 * w.gamma1_weight_error + closed.gamma2);
  CHECK(w.W_star_eq18 <= W_star);
  // Sampled cross-check with an independent seed: no sample beats the Ipopt maxima.
  nn::SeededUniform draw(4242);
  const Eigen::Index nz = ideal.W.size() + ideal.V.size();
  for (int s = 0; s < 2000; ++s) {
    const Eigen::Vector2d x(draw.next(-1.0, 1.0), draw.next(-2.0, 2.0));
    Eigen::VectorXd dir(nz);
    for (Eigen::Index k = 0; k < nz; ++k) dir(k) = draw.next(-1.0, 1.0);
    const Eigen::VectorXd zt = dir.normalized() * draw.next(1e-3 * rho, rho);
    nn::ShlWeights est = ideal;
    est.W -= zt.head(ideal.W.size()).reshaped(ideal.W.rows(), ideal.W.cols());
    est.V -= zt.tail(ideal.V.size()).reshaped(ideal.V.rows(), ideal.V.cols());
    const nn::TaylorExpansion t = nn::taylor_expansion(a, ideal, est, D.mu(x));
    // Ipopt's tolerance 1e-9 on values of order one.
    CHECK(t.residual_w.norm() <= w.gamma1 * zt.norm() * (1.0 + 1e-7));
    CHECK(t.exact.norm() <= w.alpha1 * zt.norm() + w.alpha2 + 1e-7);
  }
  // The small-ball limit: w = -Wtilde^T sigma' V^T mu + O(||Ztilde||^2), so gamma1 -> the largest
  // ||sigma'(V^T mu) V^T mu|| over D (here on a 201 x 201 grid, a lower bound of that maximum).
  double first_order = 0.0;
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const Eigen::Vector2d x(-1.0 + i / 100.0, -2.0 + j / 50.0);
      const nn::NetworkEvaluation e = nn::evaluate(a, ideal, D.mu(x));
      first_order = std::max(first_order, (e.hidden.sigma_prime * e.hidden.z).norm());
    }
  }
  const ResidualWorstCase small = residual_worst_case(a, ideal, D, 0.0, 1e-4, {.samples = 300, .starts = 4, .seed = 3});
  INFO("small ball: gamma1 " << small.gamma1 << " against " << first_order);
  // O(rho) from the quadratic term, and the grid's spacing (0.01 rad, 0.02 rad/s) on a smooth maximum.
  CHECK(small.gamma1 == Approx(first_order).epsilon(1e-3));
}

// [utest->req~eq16~1]
// [utest->req~eq18~1]
// [utest->dsn~eq45-worst-case-constants~1]
// [utest->dsn~eq45-worst-case-scaling~1]
TEST_CASE(
    "eq16 and eq18 worst cases: the exact gradients of the ratio and the excess agree with central "
    "differences at seeded points of D x ball",
    "[stability][eq15]") {
  // The benchmark's exact-SHL network (n1 = 2, n2 = 10, n3 = 1) and a seeded one with two outputs.
  const benchmark::ShlUncertainty u = benchmark::seeded_shl_uncertainty(10, 1, 1001, 2.0, 1.0, 0.5, 1.0);
  const Eigen::VectorXd a2 = nn::draw_activation_potentials(5, 77);
  const nn::ShlWeights wide{testing::random_matrix(5, 5, 78, 1.5), testing::random_matrix(6, 2, 79)};
  const InputBox D2{Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, 1.0)};
  const InputBox D4{Eigen::Vector4d(-1.0, -3.0, 0.0, -0.5), Eigen::Vector4d(1.0, 3.0, 2.0, 0.5),
                    Eigen::Vector4d(0.5, 2.0, 1.0, 0.25)};
  struct Network {
    const Eigen::VectorXd& a;
    const nn::ShlWeights& ideal;
    const InputBox& D;
  };
  const double rho = 2.0, h = 1e-5;  // h about eps^(1/3)
  for (const Network& net : {Network{u.ideal.activation_potentials, u.ideal.weights, D2}, Network{a2, wide, D4}}) {
    const Eigen::Index nx = net.D.lower.size(), nz = net.ideal.W.size() + net.ideal.V.size();
    const Eigen::Index n2 = net.a.size(), n3 = net.ideal.W.cols();
    const double alpha1 = std::sqrt(static_cast<double>(n2) + 1.0);
    nn::SeededUniform draw(2024);
    for (int s = 0; s < 20; ++s) {
      // A point as residual_worst_case samples them, the radius from 1e-3 rho (its floor) to rho.
      Eigen::VectorXd v(nx + nz), dir(nz);
      for (Eigen::Index k = 0; k < nx; ++k) v(k) = draw.next(net.D.lower(k), net.D.upper(k));
      for (Eigen::Index k = 0; k < nz; ++k) dir(k) = draw.next(-1.0, 1.0);
      const double radius = rho * std::pow(10.0, -3.0 * draw.next());
      v.tail(nz) = dir.normalized() * radius;
      // One evaluation's rounding: each entry of exact and w within 64 eps times the magnitude of
      // the eq15 identity test (tests/nn), so their norms within sqrt(n3) times that (e); then the
      // ratio within (2 ||w|| e + e^2) / q plus its own sums' (nz + n3 + 2) eps relative, the
      // excess within e plus the same relative part of its two terms.
      nn::ShlWeights estimate = net.ideal;
      estimate.W -= v.segment(nx, net.ideal.W.size()).reshaped(net.ideal.W.rows(), net.ideal.W.cols());
      estimate.V -= v.tail(net.ideal.V.size()).reshaped(net.ideal.V.rows(), net.ideal.V.cols());
      const Eigen::VectorXd mu = net.D.mu(v.head(nx));
      const nn::TaylorExpansion t = nn::taylor_expansion(net.a, net.ideal, estimate, mu);
      const double magnitude =
          t.exact.cwiseAbs().sum() + t.linear.cwiseAbs().sum() + t.residual_w.cwiseAbs().sum() +
          (net.ideal.W.cwiseAbs().sum() + estimate.W.cwiseAbs().sum()) *
              (1.0 + (net.ideal.V.cwiseAbs().sum() + estimate.V.cwiseAbs().sum()) * mu.cwiseAbs().sum());
      const double e = std::sqrt(static_cast<double>(n3)) * 64.0 * testing::kEps * magnitude;
      const double relative = static_cast<double>(nz + n3 + 2) * testing::kEps, q = radius * radius;

      Eigen::VectorXd ratio_gradient, excess_gradient;
      const double ratio = residual_ratio(net.a, net.ideal, net.D, v, &ratio_gradient);
      const double excess = approximation_excess(net.a, net.ideal, net.D, alpha1, v, &excess_gradient);
      CHECK(ratio == residual_ratio(net.a, net.ideal, net.D, v));  // the value does not depend on the gradient
      CHECK(excess == approximation_excess(net.a, net.ideal, net.D, alpha1, v));
      const std::function<double(const Eigen::VectorXd&)> ratio_of = [&](const Eigen::VectorXd& p) {
        return residual_ratio(net.a, net.ideal, net.D, p);
      };
      const std::function<double(const Eigen::VectorXd&)> excess_of = [&](const Eigen::VectorXd& p) {
        return approximation_excess(net.a, net.ideal, net.D, alpha1, p);
      };
      const double w_norm = t.residual_w.norm();
      const testing::GradientCheck ratio_check =
          testing::central_difference_check(ratio_of, v, h, (2.0 * w_norm * e + e * e) / q + relative * ratio);
      const testing::GradientCheck excess_check =
          testing::central_difference_check(excess_of, v, h, e + relative * (t.exact.norm() + alpha1 * radius));
      INFO(
          "point "
          << s << ", ||Ztilde|| " << radius << ": ratio " << ratio << ", largest error/tolerance "
          << ((ratio_gradient - ratio_check.difference).cwiseAbs().cwiseQuotient(ratio_check.tolerance)).maxCoeff()
          << "; excess " << excess << ", "
          << ((excess_gradient - excess_check.difference).cwiseAbs().cwiseQuotient(excess_check.tolerance)).maxCoeff());
      CHECK(((ratio_gradient - ratio_check.difference).cwiseAbs().array() <= ratio_check.tolerance.array()).all());
      CHECK(((excess_gradient - excess_check.difference).cwiseAbs().array() <= excess_check.tolerance.array()).all());
      // The checks are sharp: a wrong term moves entries by about the gradient's size, and the
      // tolerances stay below 1e-3 of it (measured: up to 3e-4; the rounding bound is set by the
      // eq15 terms' magnitude, up to 1e2 times the objectives at these points).
      CHECK(ratio_check.tolerance.maxCoeff() <= 1e-3 * ratio_gradient.cwiseAbs().maxCoeff());
      CHECK(excess_check.tolerance.maxCoeff() <= 1e-3 * excess_gradient.cwiseAbs().maxCoeff());
    }
  }
}
