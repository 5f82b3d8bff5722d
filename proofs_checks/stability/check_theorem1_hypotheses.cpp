// Checks of the hypotheses of Theorem 1 on designs of the paper's form (eq25 reference models,
// eq30 gains, pole-placement observers): the printed Lambda_1^2 is never positive
// (dsn~eq46-lambda1-never-real~1), and for every channel of relative degree >= 2 neither
// Lambda_2^2 nor lambda_min(H) of the quadratic form can be positive, whatever Q, Qtilde and F
// (dsn~eq45-completion-of-squares~1); then the Theorem 1 report of the benchmark design with
// its known ideal weights (Assumption 5, dsn~asm5-numerical-check~1).
#include <catch2/catch.hpp>

#include "stability/proof_output.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/sim/wing_rock_run.hpp"
#include "andi/stability/design_search.hpp"
#include "andi/stability/theorem1.hpp"
#include "design/design_cases.hpp"
#include "stability/appendix_steps.hpp"
#include "support/random.hpp"

using namespace andi;

namespace {

using andi::proof::kSeed;
constexpr int kDesigns = 1000;

using proofs::num;
using proofs::report;

// A seeded design: m = 1..3 channels, r_i = 1..4, stable poles (design_cases.hpp), a full
// random SPD Q and Qtilde (coupling the channels), an observer with a drawn k_obs.
struct SeededDesign {
  design::ReferenceModel model;
  design::MatchingGains gains;
  design::ObserverDesign observer;
  Eigen::MatrixXd Q, Q_tilde;
};
SeededDesign seeded_design(std::uint64_t seed) {
  nn::SeededUniform draw(seed);
  const auto m = 1 + static_cast<Eigen::Index>(draw.next() * 3);
  std::vector<design::ChannelModel> channels;
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto r = 1 + static_cast<Eigen::Index>(draw.next() * 4);
    channels.push_back(testing::channel_from_poles(testing::draw_stable_poles(r, draw)));
  }
  design::ReferenceModel model = design::reference_model(channels);
  const double k_obs[] = {1.5, 2.0, 5.0, 10.0, 40.0};
  const double k = k_obs[static_cast<int>(draw.next() * 5)];
  design::MatchingGains gains = design::matching_gains(model);
  design::ObserverDesign observer = design::observer_design(model, k);
  const Eigen::Index n = model.r.total();
  const double q_scale = std::pow(10.0, draw.next(-2.0, 2.0)), qt_scale = std::pow(10.0, draw.next(-2.0, 2.0));
  Eigen::MatrixXd Q = q_scale * testing::random_spd(n, seed + 1, std::pow(10.0, draw.next(0.0, 3.0)));
  Eigen::MatrixXd Q_tilde = qt_scale * testing::random_spd(n, seed + 2, std::pow(10.0, draw.next(0.0, 3.0)));
  return {std::move(model), std::move(gains), std::move(observer), std::move(Q), std::move(Q_tilde)};
}

// The smaller eigenvalue of a symmetric 2x2 matrix in closed form, m - sqrt(h^2 + b^2) with m the
// mean and h the half difference of the diagonal: the grid below evaluates it 800,000 times, and
// an iterative solver there cost the sanitizer tree's unoptimised test code half a minute.
double min_eigenvalue_symmetric_2x2(const Eigen::Matrix2d& S) {
  const double mean = 0.5 * (S(0, 0) + S(1, 1)), half_difference = 0.5 * (S(0, 0) - S(1, 1));
  return mean - std::hypot(half_difference, S(0, 1));
}

stability::Theorem1Inputs inputs_for(const SeededDesign& d, double gamma1) {
  stability::Theorem1Inputs in;
  stability::set_linear_design(in, d.model, d.gains, d.observer);
  stability::set_adaptation_gains(in, nn::AdaptationGains::scalar(2, 3, 1.0, 1.0, 1e3, 1e3));
  in.Q = d.Q;
  in.Q_tilde = d.Q_tilde;
  in.alpha1 = 2.0;
  in.gamma1 = gamma1;
  in.R = 1.0;
  return in;
}

}  // namespace

// [proof->dsn~eq46-lambda1-never-real~1]
// [proof->req~eq46~1]
TEST_CASE(
    "dsn~eq46-lambda1-never-real: lambda_min(Q) <= 2 ||PB|| ||K_e|| on every design of the eq25/eq30 form, "
    "so Lambda_1^2 < 0, printed and repaired",
    "[proof][eq46]") {
  double worst_ratio = 0.0;
  int ratio_failures = 0, identity_failures = 0, lambda1_failures = 0;
  for (int i = 0; i < kDesigns; ++i) {
    const SeededDesign d = seeded_design(kSeed + 7 * static_cast<std::uint64_t>(i));
    const Eigen::MatrixXd P = design::reference_lyapunov_matrix(d.model, d.Q);
    const Eigen::MatrixXd B = design::integrator_chain(d.model.r).B;
    const double b = proof::norm2(P * B), ke = proof::norm2(d.gains.K_e);
    const double lmin = andi::linalg::symmetric_eigenvalues(d.Q).minCoeff();
    const double ratio = lmin / (2.0 * b * ke);
    worst_ratio = std::max(worst_ratio, ratio);
    if (ratio > 1.0 + 1e-9) ++ratio_failures;
    // The identity behind it: v = first entry of channel i, A v = 0, v^T Q v = 2 v^T P B K_e v.
    for (Eigen::Index c = 0; c < d.model.r.channels(); ++c) {
      const Eigen::Index j = d.model.r.offset(c);
      const double lhs = d.Q(j, j), rhs = 2.0 * (P * B * d.gains.K_e)(j, j);
      if (std::abs(lhs - rhs) > 1e-9 * (std::abs(lhs) + P.norm() * d.model.A_M.norm())) ++identity_failures;
    }
    // With the smallest positive gamma1 and every other NN constant zero.
    const stability::Theorem1Report r = stability::theorem1(inputs_for(d, 1e-6));
    if (!(r.printed.Lambda1_sq < 0.0) || !(r.repaired.Lambda1_sq < 0.0)) ++lambda1_failures;
  }
  report("Lambda_1: " + std::to_string(kDesigns) +
         " seeded designs (m <= 3, r_i <= 4, random full Q): max lambda_min(Q) / "
         "(2 ||PB|| ||K_e||) = " +
         num(worst_ratio) + "; ratio > 1 in " + std::to_string(ratio_failures) + ", identity failures " +
         std::to_string(identity_failures) + ", Lambda_1^2 >= 0 in " + std::to_string(lambda1_failures));
  CHECK(ratio_failures == 0);
  CHECK(identity_failures == 0);
  CHECK(lambda1_failures == 0);
}

// [proof->dsn~eq45-completion-of-squares~1]
// [proof->req~eq46~1]
TEST_CASE(
    "for a channel of relative degree r_i >= 2, lambda_min(Qtilde) <= 2 ||Ptilde B|| sqrt(1 + a_ir^2) for every "
    "Qtilde and F: H22 <= 0 when a_i1^2 + .. + a_i(r-1)^2 >= 1 and Lambda_2^2 < 0 when 3 k_em > sqrt(1 + a_ir^2)",
    "[proof][eq45]") {
  int bound_failures = 0, identity_failures = 0, h_cases = 0, h_failures = 0, l2_cases = 0, l2_failures = 0;
  double worst = 0.0;
  for (int i = 0; i < kDesigns; ++i) {
    const SeededDesign d = seeded_design(kSeed + 11 * static_cast<std::uint64_t>(i));
    const Eigen::MatrixXd Pt = linalg::solve_lyapunov_positive_definite(d.observer.A_tilde, d.Q_tilde);
    const Eigen::MatrixXd B = design::integrator_chain(d.model.r).B;
    const double bt = proof::norm2(Pt * B), ke = proof::norm2(d.gains.K_e);
    const double lmin = andi::linalg::symmetric_eigenvalues(d.Q_tilde).minCoeff();
    bool h_applies = false, l2_applies = false;
    for (Eigen::Index c = 0; c < d.model.r.channels(); ++c) {
      const Eigen::Index r = d.model.r.order(c);
      if (r < 2) continue;
      const Eigen::VectorXd& a = d.model.channels[static_cast<std::size_t>(c)].a;
      const double a_r = a(r - 1), lower = a.head(r - 1).squaredNorm();
      // B_i^T Qtilde B_i = -2 (Pt B_i)^T A_M B_i, since C B_i = 0.
      const Eigen::VectorXd Bi = B.col(c);
      const double lhs = Bi.dot(d.Q_tilde * Bi), rhs = -2.0 * (Pt * Bi).dot(d.model.A_M * Bi);
      if (std::abs(lhs - rhs) > 1e-9 * (std::abs(lhs) + Pt.norm() * d.observer.A_tilde.norm())) ++identity_failures;
      const double bound = 2.0 * bt * std::sqrt(1.0 + a_r * a_r);
      worst = std::max(worst, lmin / bound);
      if (lmin > bound * (1.0 + 1e-9)) ++bound_failures;
      if (lower >= 1.0) h_applies = true;
      if (3.0 * ke > std::sqrt(1.0 + a_r * a_r)) l2_applies = true;
    }
    if (!h_applies && !l2_applies) continue;
    const stability::Theorem1Report rep = stability::theorem1(inputs_for(d, 1e-6));
    if (h_applies) {
      ++h_cases;
      if (rep.quadratic.H(1, 1) > 0.0 || rep.quadratic.h > 0.0) ++h_failures;
    }
    if (l2_applies) {
      ++l2_cases;
      if (rep.printed.Lambda2_sq >= 0.0 || rep.repaired.Lambda2_sq >= 0.0) ++l2_failures;
    }
  }
  // How close the bound is: the best Qtilde shape for the benchmark's reference model
  // (omega_n = 2, zeta = 1, k_obs = 40), over Ptilde = [[p11, s], [s, c]] with ||Ptilde B|| = 1.
  const design::ReferenceModel bench = design::reference_model({design::ChannelModel::second_order(2.0, 1.0)});
  const design::ObserverDesign obs = design::observer_design(bench, 40.0);
  double best = 0.0;
  for (int t = 0; t <= 2000; ++t) {
    const double theta = -1.5 + 3.0 * t / 2000.0;
    for (int p = 0; p <= 400; ++p) {
      const double p11 = std::pow(10.0, -1.0 + 7.0 * p / 400.0), s = std::sin(theta), c = std::cos(theta);
      if (c <= 0.0 || p11 * c <= s * s) continue;
      Eigen::Matrix2d Pt;
      Pt << p11, s, s, c;
      const Eigen::Matrix2d Qt = -(obs.A_tilde.transpose() * Pt + Pt * obs.A_tilde);
      best = std::max(best, min_eigenvalue_symmetric_2x2(Qt));
    }
  }
  report("Qtilde bound: " + std::to_string(kDesigns) +
         " seeded designs, max lambda_min(Qtilde) / (2 ||Ptilde B|| "
         "sqrt(1 + a_ir^2)) = " +
         num(worst) + ", failures " + std::to_string(bound_failures) + ", identity failures " +
         std::to_string(identity_failures));
  report("H22 <= 0 predicted for " + std::to_string(h_cases) + " designs: lambda_min(H) > 0 in " +
         std::to_string(h_failures) + "; Lambda_2^2 < 0 predicted for " + std::to_string(l2_cases) +
         " designs: Lambda_2^2 >= 0 in " + std::to_string(l2_failures));
  report("benchmark reference model (a = (4, 4)): best lambda_min(Qtilde) / ||Ptilde B|| over Qtilde = " + num(best) +
         " against the bound 2 sqrt(17) = " + num(2.0 * std::sqrt(17.0)) +
         " and the 2 k_em = " + num(2.0 * std::sqrt(32.0)) + " that H22 > 0 needs");
  CHECK(bound_failures == 0);
  CHECK(identity_failures == 0);
  CHECK(h_cases > kDesigns / 4);
  CHECK(h_failures == 0);
  CHECK(l2_failures == 0);
  CHECK(best <= 2.0 * std::sqrt(17.0) * (1.0 + 1e-9));
  CHECK(best >= 0.99 * 2.0 * std::sqrt(17.0));
}

// [proof->req~asm5~1]
// [proof->dsn~asm5-numerical-check~1]
// [proof->req~thm1~1]
// [proof->req~eq45~1]
TEST_CASE(
    "Theorem 1 on the exact-SHL benchmark design: every quantity, and why no radius and no Assumption 5 "
    "verdict exist",
    "[proof][thm1]") {
  // The design, the ideal weights and the targets of the run (dsn~wing-rock-scenario~1), from
  // its first frame.
  sim::WingRockRunOptions options;
  options.uncertainty = sim::WingRockUncertainty::exact_shl;
  options.duration_s = 0.01;
  std::optional<stability::Theorem1Inputs> in;
  nn::ShlWeights ideal, initial;
  Eigen::VectorXd potentials;
  options.on_frame = [&](const sim::WingRockFrame& f) {
    if (in) return;
    in.emplace();
    stability::set_linear_design(*in, f.design->reference, f.design->gains, f.design->observer);
    stability::set_adaptation_gains(*in, f.adaptive->gains);
    ideal = *f.ideal;
    initial = f.adaptive->initial;
    potentials = f.adaptive->activation_potentials;
  };
  sim::run_wing_rock(options);
  REQUIRE(in.has_value());
  in->Q = design::second_order_lyapunov_weight(2.0, 1.0);
  in->Q_tilde = Eigen::MatrixXd::Identity(2, 2);
  // Closed-form constants (dsn~eq45-worst-case-constants~1): eps_m = 0 (exact SHL), W* = ||W||_F,
  // V* = ||V||_F, alpha of eq18, gamma of eq16 with mu_max for |phi| <= 1 rad, |p| <= 2 rad/s
  // (mu = (1, phi / 0.5, p / 1)), no disturbance. R is not computed here: no radius exists for any R.
  const double W_star = ideal.W.norm(), V_star = ideal.V.norm();
  const nn::ApproximationBoundConstants a = nn::approximation_bound_constants(10, W_star, 0.0);
  const nn::ResidualBoundConstants g =
      nn::residual_bound_constants({potentials.maxCoeff(), 3.0, V_star, W_star, 0.0, 10});
  in->alpha1 = a.alpha1;
  in->alpha2 = a.alpha2;
  in->gamma1 = g.gamma1;
  in->gamma2 = g.gamma2;
  in->d_m = 0.0;
  in->W_minus_W0_norm = (ideal.W - initial.W).norm();
  in->V_minus_V0_norm = (ideal.V - initial.V).norm();
  in->R = 10.0;
  const stability::Theorem1Report r = stability::theorem1(*in);
  std::cout << stability::format_report(r);
  report("Theorem 1 on the benchmark: hypotheses not met: " + r.repaired_bound.bound_exists.detail + "; " +
         r.quadratic_bound.bound_exists.detail);
  CHECK(r.printed_bound.assumption5.outcome == stability::Outcome::not_evaluable);
  CHECK(r.repaired_bound.assumption5.outcome == stability::Outcome::not_evaluable);
  CHECK(r.quadratic_bound.assumption5.outcome == stability::Outcome::not_evaluable);
  CHECK(r.printed.Lambda1_sq < 0.0);
  CHECK(r.printed.Lambda2_sq < 0.0);
  CHECK(r.printed.Lambda3_sq < 0.0);
  CHECK(r.quadratic.H(1, 1) < 0.0);
  CHECK(r.observer_error_stable.holds());
}

// [proof->dsn~thm1-readings-by-relative-degree~1]
TEST_CASE("dsn~thm1-readings-by-relative-degree: which reading of Theorem 1 can give a bound, by relative degree",
          "[proof][thm1]") {
  // One channel per design: r = 1 (pole in [0.1, 10]) or r = 2 (omega_n in [0.2, 5], zeta in
  // [0.3, 1.5]), diagonal Q and Qtilde log-uniform in [1e-3, 1e3], k_obs in [1.5, 100], kappa
  // log-uniform in [1e-2, 1e4], gamma1 in [1e-3, 1], alpha1 = sqrt(n2 + 1) with n2 = 4 (eq18),
  // alpha2 = gamma2 = 1e-3, d_m = 0, ||W - W0|| = ||V - V0|| = 1.
  struct Count {
    int designs = 0, printed = 0, repaired = 0, quadratic = 0;
  };
  Count first, second_obstructed, second_open;
  for (int i = 0; i < 3 * kDesigns; ++i) {
    nn::SeededUniform draw(kSeed + 13 * static_cast<std::uint64_t>(i));
    const bool order_one = i % 2 == 0;
    const design::ChannelModel channel =
        order_one ? design::ChannelModel::first_order(std::pow(10.0, draw.next(-1.0, 1.0)))
                  : design::ChannelModel::second_order(std::pow(10.0, draw.next(-0.7, 0.7)), draw.next(0.3, 1.5));
    const design::ReferenceModel model = design::reference_model({channel});
    const Eigen::Index n = model.r.total();
    Eigen::VectorXd q(n), qt(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      q(j) = std::pow(10.0, draw.next(-3.0, 3.0));
      qt(j) = std::pow(10.0, draw.next(-3.0, 3.0));
    }
    const double kappa = std::pow(10.0, draw.next(-2.0, 4.0));
    stability::Theorem1Inputs in;
    stability::set_linear_design(in, model, design::matching_gains(model),
                                 design::observer_design(model, draw.next(1.5, 100.0)));
    stability::set_adaptation_gains(in, nn::AdaptationGains::scalar(1, 4, 1.0, 1.0, kappa, kappa));
    in.Q = q.asDiagonal();
    in.Q_tilde = qt.asDiagonal();
    in.alpha1 = std::sqrt(5.0);
    in.alpha2 = 1e-3;
    in.gamma1 = draw.next(1e-3, 1.0);
    in.gamma2 = 1e-3;
    in.W_minus_W0_norm = 1.0;
    in.V_minus_V0_norm = 1.0;
    in.R = 1.0;
    const stability::Theorem1Report r = stability::theorem1(in);
    Count& c = order_one ? first : (stability::quadratic_form_obstructed(channel) ? second_obstructed : second_open);
    ++c.designs;
    if (r.printed_bound.lambda) ++c.printed;
    if (r.repaired_bound.lambda) ++c.repaired;
    if (r.quadratic_bound.lambda) ++c.quadratic;
  }
  const auto line = [](const std::string& name, const Count& c) {
    return name + ": " + std::to_string(c.designs) + " designs, a bound exists printed " + std::to_string(c.printed) +
           ", repaired " + std::to_string(c.repaired) + ", quadratic form " + std::to_string(c.quadratic);
  };
  report("readings: " + line("r = 1", first) + "; " + line("r = 2, a_1^2 >= 1", second_obstructed) + "; " +
         line("r = 2, a_1^2 < 1", second_open));
  // Printed and repaired: never, for any relative degree (Lambda_1^2 <= 0).
  CHECK(first.printed + second_obstructed.printed + second_open.printed == 0);
  CHECK(first.repaired + second_obstructed.repaired + second_open.repaired == 0);
  // Quadratic form: never where H22 <= 0 is proved; it can exist for r = 1.
  REQUIRE(second_obstructed.designs > 0);
  CHECK(second_obstructed.quadratic == 0);
  CHECK(first.quadratic > 0);
  // Measured, not proved: outside the obstructed class a second-order channel can have lambda_H
  // (16 of 739 with this seed): the argument of (2) is sufficient for "never", not necessary.
  CHECK(second_open.quadratic > 0);
}
