// Sample-based checks of the Appendix (spec/a-proof.md) on the benchmark instance of
// dsn~eqA1-proof-check-instance~1: each equality and inequality of eqA1-eqA11 evaluated on both
// sides over seeded loops of 10^4 samples. Where the spec records that a printed step does not
// follow (eqA4's disturbance term, eqA7's constant 2 alpha1 p_a and its gamma coefficients), the
// printed form must show a counterexample (printed with its sample) and the corrected form none.
// A failure of a corrected form is a finding, never a tolerance to loosen.
#include <catch2/catch.hpp>

#include "stability/proof_output.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "andi/design/control_law.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/stability/theorem1.hpp"
#include "stability/appendix_steps.hpp"
#include "stability/stability_cases.hpp"
#include "support/random.hpp"

using namespace andi;
using proof::below_within;
using proof::equal_within;
using proof::Instance;
using proof::SampleQuantities;
using proof::ScalarPoint;
using stability::ClosedLoopSample;

namespace {

constexpr int kSamples = 10000;
using andi::proof::kSeed;

using proofs::num;
using proofs::report;

// Sample i of dsn~eqA1-proof-check-instance~1 for an instance, with gamma1 drawn log-uniformly
// in [1e-2, 10] and weights of a log-uniform scale in [0.1, 3].
struct Drawn {
  ClosedLoopSample s;
  SampleQuantities q;
};
Drawn draw(const Instance& in, std::uint64_t i) {
  nn::SeededUniform u(kSeed ^ (0x9e3779b97f4a7c15ull * (i + 1)));
  const double weight_scale = std::pow(10.0, u.next(-1.0, 0.5));
  const double gamma1 = std::pow(10.0, u.next(-2.0, 1.0));
  Drawn d{testing::draw_sample(in.model.r.total(), in.model.r.channels(), in.n1, in.n2, kSeed + 7919 * i, weight_scale,
                               0.1, in.d_m),
          {}};
  d.q = proof::evaluate_sample(in, d.s, gamma1);
  return d;
}

// The vector field of eq31, eq35 and eq13 (with Ehat) at a sample, as d zeta / dt, and the
// terms of eqA2's first line. `laws_with_E` puts E in place of Ehat in the training signal.
struct FlowAtSample {
  Eigen::VectorXd E_dot, E_tilde_dot;
  nn::WeightRates rates;
  Eigen::VectorXd zeta_dot;
  double line1 = 0.0;
  double line1_size = 0.0;
};
FlowAtSample flow(const Instance& in, const ClosedLoopSample& s, bool laws_with_E = false) {
  FlowAtSample f;
  const nn::NetworkEvaluation at_ideal = nn::evaluate(s.activation_potentials, s.ideal, s.mu);
  const nn::NetworkEvaluation at_hat = nn::evaluate(s.activation_potentials, s.estimate, s.mu);
  const design::MatchedTerms terms{at_ideal.nu_ad + s.epsilon, at_hat.nu_ad, s.d, s.E - s.E_hat};
  f.E_dot = design::tracking_error_derivative(in.model, in.gains, s.E, terms);
  f.E_tilde_dot = design::observer_error_derivative(in.model, in.observer, in.gains, terms);
  f.rates = nn::weight_rates(s.mu, at_hat, nn::training_signal(laws_with_E ? s.E : s.E_hat, in.P, in.B), s.estimate,
                             s.initial, in.adaptation);
  const Eigen::MatrixXd Wt = s.ideal.W - s.estimate.W, Vt = s.ideal.V - s.estimate.V;
  const stability::LyapunovWeights w = in.weights();
  const double t[] = {2.0 * s.E.dot(in.P * f.E_dot), 2.0 * terms.E_tilde.dot(in.P_tilde * f.E_tilde_dot),
                      -2.0 * (Wt.transpose() * w.Gamma_w_inv * f.rates.W_dot).trace(),
                      -2.0 * (Vt.transpose() * w.Gamma_v_inv * f.rates.V_dot).trace()};
  for (const double v : t) {
    f.line1 += v;
    f.line1_size += std::abs(v);
  }
  f.zeta_dot = stability::compound_error_vector({f.E_dot, f.E_tilde_dot, -f.rates.W_dot, -f.rates.V_dot});
  return f;
}

// eqA2's second line: 2 E^T P A_M E - 2 E^T P B g + 2 Et^T Pt At Et - 2 Et^T Pt B g - (the two traces).
double eqA2_line2(const Instance& in, const ClosedLoopSample& s, const FlowAtSample& f) {
  const nn::NetworkEvaluation at_ideal = nn::evaluate(s.activation_potentials, s.ideal, s.mu);
  const nn::NetworkEvaluation at_hat = nn::evaluate(s.activation_potentials, s.estimate, s.mu);
  const Eigen::VectorXd Et = s.E - s.E_hat;
  const Eigen::VectorXd g = at_ideal.nu_ad + s.epsilon - at_hat.nu_ad + s.d - in.gains.K_e * Et;
  const Eigen::MatrixXd Wt = s.ideal.W - s.estimate.W, Vt = s.ideal.V - s.estimate.V;
  const stability::LyapunovWeights w = in.weights();
  return 2.0 * s.E.dot(in.P * in.model.A_M * s.E) - 2.0 * s.E.dot(in.P * in.B * g) +
         2.0 * Et.dot(in.P_tilde * in.observer.A_tilde * Et) - 2.0 * Et.dot(in.P_tilde * in.B * g) -
         2.0 * (Wt.transpose() * w.Gamma_w_inv * f.rates.W_dot).trace() -
         2.0 * (Vt.transpose() * w.Gamma_v_inv * f.rates.V_dot).trace();
}

std::string sample_text(const Drawn& d) {
  std::ostringstream o;
  o.precision(4);
  o << "E = (" << d.s.E.transpose() << "), Etilde = (" << d.q.E_tilde.transpose() << "), ||Ztilde||_F = " << d.q.z
    << ", d = (" << d.s.d.transpose() << ")";
  return o.str();
}

}  // namespace

// [proof->req~eqA1~1]
// [proof->dsn~eqA1-proof-check-instance~1]
// [proof->req~eq37~1]
// [proof->req~eq38~1]
// [proof->req~eq42~1]
// [proof->req~eq43~1]
TEST_CASE("eqA1: the trace form, zeta^T M zeta and an independent sum agree, c1 |zeta|^2 <= L <= c2 |zeta|^2",
          "[proof][eqA1]") {
  const Instance in = proof::benchmark_instance();
  const stability::LyapunovWeights w = in.weights();
  const Eigen::VectorXd eig = andi::linalg::symmetric_eigenvalues(in.M);
  const double c1 = eig(0), c2 = eig(in.M.rows() - 1);
  const stability::ClassKBounds chi = stability::class_k_bounds(w);
  CHECK(equal_within(chi.c1, c1, 1e-12));
  CHECK(equal_within(chi.c2, c2, 1e-12));
  int failures = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const stability::CompoundError c = stability::compound_error(d.s.E, d.s.E_hat, d.s.ideal, d.s.estimate);
    const Eigen::VectorXd zeta = stability::compound_error_vector(c);
    const double L_trace = stability::lyapunov_function(c, w), L_quad = stability::lyapunov_function(zeta, in.M);
    // Independently: sum over the columns of Wt and Vt.
    double L_sum = c.E.dot(in.P * c.E) + c.E_tilde.dot(in.P_tilde * c.E_tilde);
    for (Eigen::Index j = 0; j < c.W_tilde.cols(); ++j) L_sum += c.W_tilde.col(j).dot(c.W_tilde.col(j)) / 5.0;
    for (Eigen::Index j = 0; j < c.V_tilde.cols(); ++j) L_sum += c.V_tilde.col(j).dot(c.V_tilde.col(j)) / 5.0;
    const double n2 = zeta.squaredNorm();
    const bool ok = equal_within(L_trace, L_quad) && equal_within(L_trace, L_sum) && L_trace > 0.0 &&
                    below_within(c1 * n2, L_quad) && below_within(L_quad, c2 * n2);
    if (!ok && failures++ == 0) report("eqA1 fails at sample " + std::to_string(i) + ": " + sample_text(d));
  }
  report("eqA1: " + std::to_string(kSamples) + " samples, " + std::to_string(failures) + " failures; c1 = " + num(c1) +
         ", c2 = " + num(c2));
  CHECK(failures == 0);
}

// [proof->req~eqA2~1]
// [proof->req~eq35~1]
// [proof->req~eq31~1]
TEST_CASE("eqA2: both lines equal the directional derivative of eqA1 along eq31, eq35 and eq13 with Ehat",
          "[proof][eqA2]") {
  const Instance in = proof::benchmark_instance();
  int line_failures = 0, fd_failures = 0;
  double worst_fd = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const FlowAtSample f = flow(in, d.s);
    const double line2 = eqA2_line2(in, d.s, f);
    if (!equal_within(f.line1, line2) && line_failures++ == 0) {
      report("eqA2 line 1 = " + num(f.line1) + " vs line 2 = " + num(line2) + " at " + sample_text(d));
    }
    // Central difference of L = zeta^T M zeta along zeta_dot, step 1e-3 |zeta| / |zeta_dot|; its
    // rounding is a few eps c2 |zeta|^2 / h, below 1e-6 of the Cauchy-Schwarz scale 2 |M zeta| |zeta_dot|.
    const Eigen::VectorXd zeta =
        stability::compound_error_vector(stability::compound_error(d.s.E, d.s.E_hat, d.s.ideal, d.s.estimate));
    const double h = 1e-3 * zeta.norm() / f.zeta_dot.norm();
    const double dq = (stability::lyapunov_function(Eigen::VectorXd(zeta + h * f.zeta_dot), in.M) -
                       stability::lyapunov_function(Eigen::VectorXd(zeta - h * f.zeta_dot), in.M)) /
                      (2.0 * h);
    const double scale = 2.0 * (in.M * zeta).norm() * f.zeta_dot.norm();
    const double gap = std::abs(dq - f.line1) / scale;
    worst_fd = std::max(worst_fd, gap);
    if (gap > 1e-6 && fd_failures++ == 0)
      report("eqA2 difference quotient off by " + num(gap) + " at " + sample_text(d));
  }
  report("eqA2: " + std::to_string(kSamples) + " samples; line 1 vs line 2 failures " + std::to_string(line_failures) +
         "; difference quotient worst relative gap " + num(worst_fd) + " (tolerance 1e-6)");
  CHECK(line_failures == 0);
  CHECK(fd_failures == 0);
}

// [proof->req~eqA3~1]
// [proof->dsn~eqA3-transposes-and-estimate~1]
TEST_CASE(
    "eqA3: lyapunov_derivative equals eqA2 with the laws on Ehat, with E in the laws the identity fails and the "
    "cross term loses its P B part",
    "[proof][eqA3]") {
  const Instance in = proof::benchmark_instance();
  const stability::ErrorDynamics dyn = in.dynamics();
  int failures = 0, with_E_differs = 0, with_E_form_failures = 0;
  std::optional<std::string> first_with_E;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const FlowAtSample f = flow(in, d.s);
    const stability::LyapunovDerivative eqA3 = stability::lyapunov_derivative(dyn, in.adaptation, d.s);
    if (!equal_within(eqA3.total, eqA2_line2(in, d.s, f)) && failures++ == 0) {
      report("eqA3 differs from eqA2 at " + sample_text(d));
    }
    // The laws with E: eqA2 then equals eqA3 + 2 Et^T P B y_l (cross term -2 Et^T Pt B y_l only).
    const FlowAtSample fE = flow(in, d.s, true);
    const double cross_PB = 2.0 * (d.q.E_tilde.transpose() * (in.P * in.B)).dot(d.q.y_l);
    if (!equal_within(fE.line1, eqA3.total)) {
      ++with_E_differs;
      if (!first_with_E) {
        first_with_E = "sample " + std::to_string(i) + ": eqA2 with E in the laws = " + num(fE.line1) +
                       ", eqA3 = " + num(eqA3.total) + " (" + sample_text(d) + ")";
      }
    }
    if (!equal_within(fE.line1, eqA3.total + cross_PB)) ++with_E_form_failures;
  }
  report("eqA3 (laws with Ehat): " + std::to_string(failures) + " failures in " + std::to_string(kSamples));
  report("eqA3 with E in the laws: differs from eqA3 in " + std::to_string(with_E_differs) + " of " +
         std::to_string(kSamples) + " samples, e.g. " + first_with_E.value_or("none"));
  CHECK(failures == 0);
  CHECK(with_E_differs > kSamples / 2);
  CHECK(with_E_form_failures == 0);
}

// [proof->req~eqA4~1]
// [proof->dsn~eqA4-disturbance-term~1]
// [proof->req~eq36~1]
TEST_CASE(
    "eqA4: the corrected bound holds on every sample, the printed disturbance term is violated (constructed "
    "counterexample)",
    "[proof][eqA4]") {
  const Instance in = proof::benchmark_instance();
  const stability::ErrorDynamics dyn = in.dynamics();
  int corrected_failures = 0, printed_violations = 0, identity_failures = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const double eqA3 = stability::lyapunov_derivative(dyn, in.adaptation, d.s).total;
    const double corrected = proof::eqA4_corrected(in, d.s, d.q), printed = proof::eqA4_printed(in, d.s, d.q);
    if (!below_within(eqA3, corrected) && corrected_failures++ == 0) {
      report("eqA4 corrected fails: eqA3 = " + num(eqA3) + " > " + num(corrected) + " at " + sample_text(d));
    }
    if (!below_within(eqA3, printed)) ++printed_violations;
    // The two forms differ by exactly -2 Et^T (P B + Pt B) d (to the rounding of the two sums,
    // whose size is |corrected| + |printed|).
    const double diff = -2.0 * (d.q.E_tilde.transpose() * (in.P * in.B + in.P_tilde * in.B)).dot(d.s.d);
    if (std::abs(corrected - printed - diff) >
        1e-12 * (std::abs(corrected) + std::abs(printed) + std::abs(diff) + 1.0)) {
      ++identity_failures;
    }
  }
  // The counterexample of req~eqA4~1: E = 0, Wt = Vt = 0, W = W0, V = V0, eps = 0, Etilde an
  // eigenvector of lambda_min(Qtilde) (Qtilde = I), d = -c B^T (P + Pt) Et with |d| = d_m.
  Drawn c = draw(in, 0);
  c.s.E.setZero();
  c.s.E_hat = -0.01 * Eigen::Vector2d(1.0, 1.0).normalized();  // Etilde = -E_hat
  c.s.estimate = c.s.ideal;
  c.s.initial = c.s.ideal;
  c.s.epsilon.setZero();
  const Eigen::VectorXd Et = c.s.E - c.s.E_hat;
  const Eigen::VectorXd dir = in.B.transpose() * (in.P + in.P_tilde) * Et;
  c.s.d = -in.d_m * dir / dir.norm();
  c.q = proof::evaluate_sample(in, c.s, 1.0);
  const double eqA3 = stability::lyapunov_derivative(dyn, in.adaptation, c.s).total;
  const double printed = proof::eqA4_printed(in, c.s, c.q), corrected = proof::eqA4_corrected(in, c.s, c.q);
  report("eqA4 random samples: corrected fails " + std::to_string(corrected_failures) + ", printed violated in " +
         std::to_string(printed_violations) + " of " + std::to_string(kSamples));
  report("eqA4 printed, constructed counterexample: " + sample_text(c) + ": eqA3 = " + num(eqA3) + " > printed rhs " +
         num(printed) + " (by " + num(eqA3 - printed) + "); corrected rhs " + num(corrected));
  CHECK(corrected_failures == 0);
  CHECK(identity_failures == 0);
  CHECK(below_within(eqA3, corrected));
  CHECK(eqA3 > printed + 1e-6 * (std::abs(eqA3) + std::abs(printed)));
}

// [proof->req~eqA5~1]
TEST_CASE("eqA5: tr(Wt^T (What - W0)) <= |Wt| |W - W0| - |Wt|^2 <= -|Wt|^2 / 2 + |W - W0|^2 / 2, tight cases included",
          "[proof][eqA5]") {
  int failures = 0;
  auto members = [](const Eigen::MatrixXd& Wt, const Eigen::MatrixXd& W_W0) {
    const Eigen::MatrixXd W_hat_minus_W0 = W_W0 - Wt;  // What - W0 = (W - W0) - Wt
    const double a = Wt.norm(), b = W_W0.norm();
    return Eigen::Vector3d((Wt.transpose() * W_hat_minus_W0).trace(), a * b - a * a, -0.5 * a * a + 0.5 * b * b);
  };
  for (int i = 0; i < kSamples; ++i) {
    const auto seed = kSeed + 31 * static_cast<std::uint64_t>(i);
    nn::SeededUniform u(seed);
    const Eigen::Index rows = 1 + static_cast<Eigen::Index>(u.next() * 24),
                       cols = 1 + static_cast<Eigen::Index>(u.next() * 10);
    Eigen::MatrixXd Wt = testing::random_matrix(rows, cols, seed + 1, std::pow(10.0, u.next(-2.0, 2.0)));
    Eigen::MatrixXd W_W0 = testing::random_matrix(rows, cols, seed + 2, std::pow(10.0, u.next(-2.0, 2.0)));
    const int kind = i % 4;  // 0: generic, 1: Wt = 0, 2: W = W0, 3: Wt parallel to W - W0
    if (kind == 1) Wt.setZero();
    if (kind == 2) W_W0.setZero();
    if (kind == 3) Wt = u.next(0.1, 3.0) * W_W0;
    const Eigen::Vector3d m = members(Wt, W_W0);
    bool ok = below_within(m(0), m(1)) && below_within(m(1), m(2));
    if (kind == 3) ok = ok && equal_within(m(0), m(1));  // Cauchy-Schwarz is tight
    if (kind == 1) ok = ok && m(0) == 0.0;
    if (!ok && failures++ == 0) report("eqA5 fails at sample " + std::to_string(i));
  }
  report("eqA5: " + std::to_string(kSamples) + " samples (a quarter each generic, Wt = 0, W = W0, Wt || W - W0), " +
         std::to_string(failures) + " failures");
  CHECK(failures == 0);
}

// [proof->req~eqA6~1]
// [proof->dsn~eqA4-disturbance-term~1]
// [proof->req~eq28~1]
TEST_CASE(
    "eqA6: the corrected bound follows from the corrected eqA4 on every sample, the printed eqA6 follows from "
    "the printed eqA4 but bounds Ldot only when ||Ptilde B|| <= ||PB||",
    "[proof][eqA6]") {
  const Instance in = proof::benchmark_instance();
  const stability::ErrorDynamics dyn = in.dynamics();
  int corrected_failures = 0, printed_step_failures = 0, printed_vs_Ldot = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const ScalarPoint x{d.q.e, d.q.e_tilde, d.q.z_w, d.q.z_v};
    const double A6c = proof::eqA6_corrected(d.q.k, x, d.q.W_W0_sq, d.q.V_V0_sq);
    const double A6p = proof::eqA6_printed(d.q.k, x, d.q.W_W0_sq, d.q.V_V0_sq);
    if (!below_within(proof::eqA4_corrected(in, d.s, d.q), A6c) && corrected_failures++ == 0) {
      report("eqA6 corrected fails at " + sample_text(d));
    }
    if (!below_within(proof::eqA4_printed(in, d.s, d.q), A6p)) ++printed_step_failures;
    if (!below_within(stability::lyapunov_derivative(dyn, in.adaptation, d.s).total, A6p)) ++printed_vs_Ldot;
  }
  report("eqA6 on the benchmark instance (||PB|| = " + num(proof::norm2(in.P * in.B)) +
         ", ||Ptilde B|| = " + num(proof::norm2(in.P_tilde * in.B)) + "): corrected fails " +
         std::to_string(corrected_failures) + ", printed step fails " + std::to_string(printed_step_failures) +
         ", printed eqA6 below Ldot in " + std::to_string(printed_vs_Ldot) + " of " + std::to_string(kSamples));
  CHECK(corrected_failures == 0);
  CHECK(printed_step_failures == 0);
  CHECK(printed_vs_Ldot == 0);  // ||Ptilde B|| < ||PB|| here: the printed disturbance bound is then valid

  // Qtilde = 100 I gives ||Ptilde B|| = 44 > ||PB|| = 4.47: with E = 0, Wt = Vt = 0, W = W0, V = V0,
  // eps = 0, Etilde along Pt B and d = -d_m sign(B^T Pt Et), the printed eqA6 is below Ldot.
  const Instance slow = proof::benchmark_instance(100.0, 0.5);
  Drawn c = draw(slow, 1);
  c.s.E.setZero();
  const Eigen::VectorXd PtB = slow.P_tilde * slow.B;
  c.s.E_hat = -1e-3 * PtB / PtB.norm();
  c.s.estimate = c.s.ideal;
  c.s.initial = c.s.ideal;
  c.s.epsilon.setZero();
  c.s.d = -slow.d_m * Eigen::VectorXd::Ones(1);
  c.q = proof::evaluate_sample(slow, c.s, 1.0);
  const double Ldot = stability::lyapunov_derivative(slow.dynamics(), slow.adaptation, c.s).total;
  const ScalarPoint x{c.q.e, c.q.e_tilde, c.q.z_w, c.q.z_v};
  const double A6p = proof::eqA6_printed(c.q.k, x, c.q.W_W0_sq, c.q.V_V0_sq);
  const double A6c = proof::eqA6_corrected(c.q.k, x, c.q.W_W0_sq, c.q.V_V0_sq);
  report("eqA6 printed, counterexample with Qtilde = 100 I (||Ptilde B|| = " + num(c.q.k.b_tilde) +
         " > ||PB|| = " + num(c.q.k.b) + "): " + sample_text(c) + ": Ldot = " + num(Ldot) + " > printed rhs " +
         num(A6p) + "; corrected rhs " + num(A6c));
  CHECK(Ldot > A6p);
  CHECK(below_within(Ldot, A6c));
}

namespace {

// The weighted alternative of dsn~eqA7-completion-of-squares~1: 2 e c <= gamma1 c e^2 + c / gamma1.
stability::CompletionOfSquares weighted_alternative(const stability::TheoremConstants& k) {
  stability::CompletionOfSquares c = stability::completion_of_squares(k, stability::CompletionVariant::repaired);
  const double lin = k.b * (1.0 + k.gamma2) + k.p_a * k.d_m;
  c.Lambda1_sq = k.lambda_min_Q - k.gamma1 * lin - 2.0 * k.p_a * k.k_em;
  c.Lambda2_sq = k.lambda_min_Q_tilde - 2.0 * k.p_a * (k.alpha1 + k.alpha2) - k.gamma1 * lin - 6.0 * k.p_a * k.k_em;
  c.c0 = 2.0 * k.alpha2 * k.p_a + 2.0 * (k.gamma2 * k.b + k.p_a * k.d_m) / k.gamma1 + k.K0;
  return c;
}

// The worst split of z between Wt and Vt (all of it in the block of the smaller kappa), with the
// target distances that give K0.
ScalarPoint worst_split(const stability::TheoremConstants& k, double e, double et, double z) {
  return k.kappa_w <= k.kappa_v ? ScalarPoint{e, et, z, 0.0} : ScalarPoint{e, et, 0.0, z};
}

// Does eqA7 (constants c) bound eqA6 (printed or corrected) everywhere on x >= 0? Exact maximum
// of the gap, confirmed by direct evaluation of both sides at the maximiser.
struct StepCheck {
  bool holds = true;
  proof::OrthantMax max;
  double lhs = 0.0, rhs = 0.0;  // eqA6 and eqA7 at the maximiser
};
StepCheck check_step(const stability::TheoremConstants& k, const stability::CompletionOfSquares& c, bool printed_eqA6) {
  StepCheck out;
  out.max = proof::max_over_orthant(proof::step_gap(proof::eqA6_quadratic(k, printed_eqA6), c));
  if (out.max.unbounded) {
    out.holds = false;
    return out;
  }
  const Eigen::Vector3d& x = out.max.argmax;
  const ScalarPoint p = worst_split(k, x(0), x(1), x(2));
  const double W_W0_sq = k.K0 / k.kappa_w;  // all of K0 in the W term
  out.lhs = printed_eqA6 ? proof::eqA6_printed(k, p, W_W0_sq, 0.0) : proof::eqA6_corrected(k, p, W_W0_sq, 0.0);
  out.rhs = c.bound(x(0), x(1), x(2));
  // Rounding scale: the magnitudes of eqA6's terms (and of eqA7's value).
  const double scale = proof::eqA6_magnitude(k, p, W_W0_sq, 0.0) + std::abs(out.rhs) + 1.0;
  out.holds = out.lhs <= out.rhs + 1e-10 * scale;
  return out;
}

}  // namespace

// [proof->req~eqA7~1]
// [proof->dsn~eqA7-completion-of-squares~1]
// [proof->req~eq46~1]
// [proof->req~eq45~1]
TEST_CASE("eqA7 on the benchmark samples: the repaired constants bound the corrected eqA6 at every sample",
          "[proof][eqA7]") {
  const Instance in = proof::benchmark_instance();
  int repaired_failures = 0, printed_violations = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const ScalarPoint x{d.q.e, d.q.e_tilde, d.q.z_w, d.q.z_v};
    const double A6c = proof::eqA6_corrected(d.q.k, x, d.q.W_W0_sq, d.q.V_V0_sq);
    const double A6p = proof::eqA6_printed(d.q.k, x, d.q.W_W0_sq, d.q.V_V0_sq);
    const double rep =
        stability::completion_of_squares(d.q.k, stability::CompletionVariant::repaired).bound(x.e, x.e_tilde, d.q.z);
    const double pri =
        stability::completion_of_squares(d.q.k, stability::CompletionVariant::printed).bound(x.e, x.e_tilde, d.q.z);
    if (!below_within(A6c, rep) && repaired_failures++ == 0) report("eqA7 repaired fails at " + sample_text(d));
    if (!below_within(A6p, pri)) ++printed_violations;
  }
  report("eqA7 on the benchmark samples: repaired fails " + std::to_string(repaired_failures) +
         ", printed below the printed eqA6 in " + std::to_string(printed_violations) + " of " +
         std::to_string(kSamples));
  CHECK(repaired_failures == 0);
}

// [proof->req~eqA7~1]
// [proof->dsn~eqA7-completion-of-squares~1]
// [proof->dsn~eq45-completion-of-squares~1]
// [proof->dsn~eqA1-proof-check-instance~1]
TEST_CASE(
    "eqA7, the scalar step exactly: over drawn constants the maximum of eqA6 - eqA7 on x >= 0 is <= 0 for the "
    "repaired and the weighted constants, the printed ones fail only with gamma1 < 1 or alpha2 > alpha1",
    "[proof][eqA7]") {
  constexpr int kDraws = 10000;
  int repaired_fail = 0, weighted_fail = 0, printed_fail = 0, printed_fail_valid_region = 0, printed_fail_gamma = 0,
      printed_fail_alpha = 0, printed_vs_true_fail = 0, printed_vs_true_fail_valid_region = 0, sampled = 0,
      sampled_printed_violations = 0, quadratic_mismatch = 0;
  std::optional<std::string> example_gamma, example_alpha, example_true;
  for (int i = 0; i < kDraws; ++i) {
    nn::SeededUniform u(kSeed + 104729 * static_cast<std::uint64_t>(i));
    const stability::TheoremConstants k = testing::draw_constants(u);
    const auto rep = stability::completion_of_squares(k, stability::CompletionVariant::repaired);
    const auto pri = stability::completion_of_squares(k, stability::CompletionVariant::printed);
    if (!check_step(k, rep, false).holds) {
      if (repaired_fail++ == 0) report("eqA7 repaired FAILS for " + proof::describe(k));
    }
    if (!check_step(k, weighted_alternative(k), false).holds) ++weighted_fail;
    const StepCheck p = check_step(k, pri, true);
    const bool valid_region = k.gamma1 >= 1.0 && k.alpha2 <= k.alpha1;
    if (!p.holds) {
      ++printed_fail;
      if (valid_region) ++printed_fail_valid_region;
      if (k.gamma1 < 1.0) ++printed_fail_gamma;
      if (k.alpha2 > k.alpha1) ++printed_fail_alpha;
      std::ostringstream o;
      o.precision(6);
      o << proof::describe(k) << "; at (e, et, z) = (" << p.max.argmax.transpose() << ") eqA6 = " << p.lhs
        << " > eqA7 = " << p.rhs;
      if (k.gamma1 < 1.0 && k.alpha2 <= k.alpha1 && !example_gamma) example_gamma = o.str();
      if (k.alpha2 > k.alpha1 && k.gamma1 >= 1.0 && !example_alpha) example_alpha = o.str();
    }
    // The printed eqA7 as a bound of the corrected eqA6 (the true Ldot bound).
    const StepCheck t = check_step(k, pri, false);
    const bool valid_true = valid_region && (k.b_tilde <= k.b || k.d_m == 0.0);
    if (!t.holds) {
      ++printed_vs_true_fail;
      if (valid_true) ++printed_vs_true_fail_valid_region;
      if (valid_region && !valid_true && !example_true) {
        std::ostringstream o;
        o.precision(6);
        o << proof::describe(k) << "; at (e, et, z) = (" << t.max.argmax.transpose() << ") corrected eqA6 = " << t.lhs
          << " > printed eqA7 = " << t.rhs;
        example_true = o.str();
      }
    }
    // The quadratic representation against the direct formulas at a random point, and a
    // sampled point for the fraction of violating samples.
    const auto log_uniform = [&u] { return std::pow(10.0, u.next(-3.0, 3.0)); };
    const double e = log_uniform(), et = log_uniform(), z = log_uniform();
    const ScalarPoint x = worst_split(k, e, et, z);
    const double direct = proof::eqA6_corrected(k, x, k.K0 / k.kappa_w, 0.0);
    const double as_quadratic = proof::eqA6_quadratic(k, false)(Eigen::Vector3d(e, et, z));
    if (std::abs(direct - as_quadratic) > 1e-13 * proof::eqA6_magnitude(k, x, k.K0 / k.kappa_w, 0.0)) {
      if (quadratic_mismatch++ == 0)
        report("eqA6 quadratic form mismatch: " + num(direct) + " vs " + num(as_quadratic));
    }
    const stability::QuadraticFormBound lib = stability::quadratic_form_bound(k);
    const proof::QuadraticInX mine = proof::eqA6_quadratic(k, false);
    if ((lib.H - mine.G).norm() > 1e-14 * mine.G.norm() || (lib.g - mine.a).norm() > 1e-14 * (mine.a.norm() + 1.0)) {
      ++quadratic_mismatch;
    }
    ++sampled;
    if (!below_within(proof::eqA6_printed(k, x, k.K0 / k.kappa_w, 0.0), pri.bound(e, et, z)))
      ++sampled_printed_violations;
  }
  report("eqA7 exact maximisation over " + std::to_string(kDraws) + " constant draws: repaired fails " +
         std::to_string(repaired_fail) + ", weighted alternative fails " + std::to_string(weighted_fail));
  report("eqA7 printed step (from the printed eqA6): fails for " + std::to_string(printed_fail) + " draws (" +
         std::to_string(printed_fail_gamma) + " with gamma1 < 1, " + std::to_string(printed_fail_alpha) +
         " with alpha2 > alpha1, " + std::to_string(printed_fail_valid_region) +
         " with gamma1 >= 1 and alpha2 <= alpha1)");
  report("eqA7 printed, counterexample with gamma1 < 1 (alpha2 <= alpha1): " + example_gamma.value_or("none found"));
  report("eqA7 printed, counterexample with alpha2 > alpha1 (gamma1 >= 1): " + example_alpha.value_or("none found"));
  report("eqA7 printed against the corrected eqA6: fails for " + std::to_string(printed_vs_true_fail) + " draws, " +
         std::to_string(printed_vs_true_fail_valid_region) +
         " of them with gamma1 >= 1, alpha2 <= alpha1 and (||Ptilde B|| <= ||PB|| or d_m = 0); e.g. " +
         example_true.value_or("none found"));
  report("eqA7 printed, one random point per draw: " + std::to_string(sampled_printed_violations) + " of " +
         std::to_string(sampled) + " violate");
  CHECK(repaired_fail == 0);
  CHECK(weighted_fail == 0);
  CHECK(quadratic_mismatch == 0);
  CHECK(printed_fail > 0);
  CHECK(printed_fail_valid_region == 0);
  CHECK(example_gamma.has_value());
  CHECK(example_alpha.has_value());
  CHECK(printed_vs_true_fail_valid_region == 0);
  CHECK(example_true.has_value());
}

// [proof->dsn~eqA7-frobenius-block-norm~1]
TEST_CASE(
    "dsn~eqA7-frobenius-block-norm: ||Ztilde||_F^2 = ||Wt||_F^2 + ||Vt||_F^2, the printed sum of norms holds only "
    "with a zero block, and with it the kappa step would fail",
    "[proof][eqA7]") {
  int identity_failures = 0, printed_holds_with_both = 0, printed_fails_with_zero = 0;
  std::optional<std::string> example;
  for (int i = 0; i < kSamples; ++i) {
    const auto seed = kSeed + 613 * static_cast<std::uint64_t>(i);
    nn::SeededUniform u(seed);
    const Eigen::Index n2 = 1 + static_cast<Eigen::Index>(u.next() * 10), n1 = static_cast<Eigen::Index>(u.next() * 24);
    const Eigen::Index n3 = 1 + static_cast<Eigen::Index>(u.next() * 3);
    Eigen::MatrixXd Wt = testing::random_matrix(n2 + 1, n3, seed + 1, std::pow(10.0, u.next(-2.0, 2.0)));
    Eigen::MatrixXd Vt = testing::random_matrix(n1 + 1, n2, seed + 2, std::pow(10.0, u.next(-2.0, 2.0)));
    const int kind = i % 3;  // 0: both blocks, 1: Wt = 0, 2: Vt = 0
    if (kind == 1) Wt.setZero();
    if (kind == 2) Vt.setZero();
    const double Z = nn::weight_error_block(Wt, Vt).norm();
    if (!equal_within(Z * Z, Wt.squaredNorm() + Vt.squaredNorm(), 1e-13) || !below_within(Z, Wt.norm() + Vt.norm()) ||
        !equal_within(Z, nn::weight_error_norm(Wt, Vt), 1e-14)) {
      ++identity_failures;
    }
    const bool printed = equal_within(Z, Wt.norm() + Vt.norm(), 1e-12);
    if (kind == 0 && printed) ++printed_holds_with_both;
    if (kind != 0 && !printed) ++printed_fails_with_zero;
    if (kind == 0 && !example) {
      // -kappa (|Wt| + |Vt|)^2 < -kappa |Wt|^2 - kappa |Vt|^2: the printed identity breaks the step.
      const double kappa = 0.1;
      const double truth = -kappa * (Wt.squaredNorm() + Vt.squaredNorm());
      const double with_sum = -kappa * std::pow(Wt.norm() + Vt.norm(), 2);
      example = "|Wt|_F = " + num(Wt.norm()) + ", |Vt|_F = " + num(Vt.norm()) + ": |Ztilde|_F = " + num(Z) +
                " != " + num(Wt.norm() + Vt.norm()) + "; -kappa_a z^2 with the printed z = " + num(with_sum) +
                " < -kappa_w |Wt|^2 - kappa_v |Vt|^2 = " + num(truth) + " (kappa = 0.1)";
    }
  }
  report("Frobenius block norm: identity failures " + std::to_string(identity_failures) +
         "; printed sum holds with both blocks non-zero in " + std::to_string(printed_holds_with_both) +
         " cases, fails with a zero block in " + std::to_string(printed_fails_with_zero) +
         "; counterexample: " + example.value_or("none"));
  CHECK(identity_failures == 0);
  CHECK(printed_holds_with_both == 0);
  CHECK(printed_fails_with_zero == 0);
}

// [proof->req~eqA8~1]
TEST_CASE("eqA8: just outside each set the eqA7 bound is negative, on the benchmark the sets do not exist",
          "[proof][eqA8]") {
  int failures = 0;
  for (int i = 0; i < kSamples; ++i) {
    nn::SeededUniform u(kSeed + 1009 * static_cast<std::uint64_t>(i));
    stability::CompletionOfSquares c;
    c.Lambda1_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.Lambda2_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.Lambda3_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.c0 = std::pow(10.0, u.next(-3.0, 3.0));
    const auto radii = stability::eqA8_radii(c);
    for (int s = 0; s < 3; ++s) {
      Eigen::Vector3d x;
      for (int j = 0; j < 3; ++j) x(j) = u.next(0.0, 2.0) * *radii[static_cast<std::size_t>(j)];
      x(s) = *radii[static_cast<std::size_t>(s)] * (1.0 + std::pow(10.0, u.next(-6.0, 0.0)));
      if (!(c.bound(x(0), x(1), x(2)) < 0.0)) ++failures;
    }
  }
  const Instance in = proof::benchmark_instance();
  stability::Theorem1Inputs t;
  stability::set_linear_design(t, in.model, in.gains, in.observer);
  stability::set_adaptation_gains(t, in.adaptation);
  t.Q = in.Q;
  t.Q_tilde = in.Q_tilde;
  t.alpha1 = std::sqrt(11.0);
  t.R = 1.0;
  const stability::Theorem1Report r = stability::theorem1(t);
  report("eqA8: " + std::to_string(3 * kSamples) + " points just outside a set, " + std::to_string(failures) +
         " with a non-negative bound; benchmark instance (all NN constants 0): S_E " +
         (r.repaired_radii[0] ? "exists" : "does not exist") + " (Lambda_1^2 = " + num(r.repaired.Lambda1_sq) + ")");
  CHECK(failures == 0);
  CHECK_FALSE(r.repaired_radii[0].has_value());
}

// [proof->req~eqA9~1]
// [proof->dsn~eqA9-ball-radius~1]
TEST_CASE(
    "eqA9: beyond lambda the eqA7 bound is negative, the ellipsoid lies in B_lambda, the corner of the eqA8 "
    "product up to sqrt(3) lambda outside it",
    "[proof][eqA9]") {
  int beyond_failures = 0, ellipsoid_failures = 0, corner_failures = 0;
  double worst_corner_ratio = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    nn::SeededUniform u(kSeed + 2003 * static_cast<std::uint64_t>(i));
    stability::CompletionOfSquares c;
    c.Lambda1_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.Lambda2_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.Lambda3_sq = std::pow(10.0, u.next(-3.0, 3.0));
    c.c0 = std::pow(10.0, u.next(-3.0, 3.0));
    // R large enough to leave assumption 5 out of the way; 1e150, not 1e300, so that alpha = R^2
    // stays finite (R = 1e300 overflowed, which the runner's FP traps caught: finding F5).
    const stability::UltimateBound ub = stability::completion_radius(c, stability::ClassKBounds{1.0, 1.0}, 1e150);
    const double lambda = *ub.lambda;
    Eigen::Vector3d x(u.next(), u.next(), u.next());
    x *= lambda * (1.0 + std::pow(10.0, u.next(-8.0, 0.0))) / x.norm();
    if (!(c.bound(x(0), x(1), x(2)) < 0.0)) ++beyond_failures;
    // A point on the ellipsoid Lambda_i^2 x_i^2 summing to c0.
    Eigen::Vector3d v(u.next(), u.next(), u.next());
    const double q = c.Lambda1_sq * v(0) * v(0) + c.Lambda2_sq * v(1) * v(1) + c.Lambda3_sq * v(2) * v(2);
    v *= std::sqrt(c.c0 / q);
    if (!below_within(v.norm(), lambda, 1e-13)) ++ellipsoid_failures;
    // The corner of S_E x S_Et x S_Z.
    const auto r = stability::eqA8_radii(c);
    const double corner = std::sqrt(*r[0] * *r[0] + *r[1] * *r[1] + *r[2] * *r[2]);
    worst_corner_ratio = std::max(worst_corner_ratio, corner / lambda);
    if (!(corner >= lambda * (1.0 - 1e-14) && corner <= std::sqrt(3.0) * lambda * (1.0 + 1e-14)) ||
        !(c.bound(*r[0], *r[1], *r[2]) < 0.0)) {
      ++corner_failures;
    }
  }
  report("eqA9 (constants with positive Lambda_i^2): beyond-lambda failures " + std::to_string(beyond_failures) +
         ", ellipsoid outside B_lambda " + std::to_string(ellipsoid_failures) + ", corner failures " +
         std::to_string(corner_failures) + "; largest corner distance / lambda " + num(worst_corner_ratio));
  CHECK(beyond_failures == 0);
  CHECK(ellipsoid_failures == 0);
  CHECK(corner_failures == 0);
  CHECK(worst_corner_ratio > 1.5);
}

// [proof->req~eqA9~1]
// [proof->dsn~eq45-completion-of-squares~1]
TEST_CASE(
    "eqA9 with lambda_H: on a first-order instance the exact Ldot (eqA3) is negative at every sample beyond "
    "lambda_H, on the benchmark instance lambda_H never exists",
    "[proof][eqA9]") {
  const Instance in = proof::first_order_instance();
  int beyond = 0, failures = 0, no_radius = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(in, static_cast<std::uint64_t>(i));
    const stability::QuadraticFormBound q = stability::quadratic_form_bound(d.q.k);
    // R = 1e150 so that alpha = R^2 stays finite (as in the eqA9 check above).
    const stability::UltimateBound ub = stability::quadratic_form_radius(q, stability::ClassKBounds{1.0, 1.0}, 1e150);
    if (!ub.lambda) {
      ++no_radius;
      continue;
    }
    const double norm = std::sqrt(d.q.e * d.q.e + d.q.e_tilde * d.q.e_tilde + d.q.z * d.q.z);
    if (norm <= *ub.lambda) continue;
    ++beyond;
    const double Ldot = stability::lyapunov_derivative(in.dynamics(), in.adaptation, d.s).total;
    const double bound = q.bound(d.q.e, d.q.e_tilde, d.q.z);
    if (!(Ldot < 0.0) || !below_within(Ldot, bound)) {
      if (failures++ == 0) report("eqA9 with lambda_H fails at " + sample_text(d));
    }
  }
  int benchmark_radii = 0;
  const Instance bench = proof::benchmark_instance();
  for (int i = 0; i < kSamples; ++i) {
    const Drawn d = draw(bench, static_cast<std::uint64_t>(i));
    if (stability::quadratic_form_bound(d.q.k).h > 0.0) ++benchmark_radii;
  }
  report("eqA9 with lambda_H, first-order instance: " + std::to_string(beyond) + " samples beyond lambda_H, " +
         std::to_string(failures) + " with Ldot >= 0 or above the bound; " + std::to_string(no_radius) +
         " samples without a radius; benchmark instance: lambda_min(H) > 0 in " + std::to_string(benchmark_radii) +
         " of " + std::to_string(kSamples) + " samples");
  CHECK(failures == 0);
  CHECK(beyond > kSamples / 10);
  CHECK(no_radius == 0);
  CHECK(benchmark_radii == 0);
}

namespace {

// The extreme of zeta^T M zeta on the sphere of radius s: the best of `n` random points, then
// power iterations (projected gradient steps of length 1 / lambda_max) from it, on M for the
// maximum and on c I - M for the minimum.
double sphere_extreme(const Eigen::MatrixXd& M, double s, bool maximise, int n, std::uint64_t seed,
                      double* best_random) {
  const double c = andi::linalg::symmetric_eigenvalues(M).maxCoeff();
  Eigen::VectorXd best;
  double best_value = maximise ? -1.0 : std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd v = testing::random_matrix(M.rows(), 1, seed + static_cast<std::uint64_t>(i));
    v *= s / v.norm();
    const double L = v.dot(M * v);
    if (maximise ? L > best_value : L < best_value) {
      best_value = L;
      best = v;
    }
  }
  *best_random = best_value;
  const Eigen::MatrixXd A = maximise ? M : Eigen::MatrixXd(c * Eigen::MatrixXd::Identity(M.rows(), M.cols()) - M);
  Eigen::VectorXd x = best;
  for (int k = 0; k < 20000; ++k) {
    Eigen::VectorXd next = A * x;
    next *= s / next.norm();
    if ((next - x).norm() <= 1e-14 * s) {
      x = next;
      break;
    }
    x = next;
  }
  return x.dot(M * x);
}

}  // namespace

// [proof->req~eqA10~1]
// [proof->req~eq40~1]
TEST_CASE(
    "eqA10, eq40: the maximum (minimum) of L on a sphere is lambda_max(M) (lambda_min(M)) times the squared "
    "radius, by random points and projected-gradient steps",
    "[proof][eqA10]") {
  const Instance in = proof::benchmark_instance();
  const stability::ClassKBounds chi = stability::class_k_bounds(in.weights());
  for (const double s : {1e-2, 1.0, 1e2}) {
    double random_max = 0.0, random_min = 0.0;
    const double beta_num = sphere_extreme(in.M, s, true, kSamples, kSeed, &random_max);
    const double alpha_num = sphere_extreme(in.M, s, false, kSamples, kSeed + 77, &random_min);
    report("eqA10 at radius " + num(s) + ": beta = " + num(chi.chi2(s)) + " (numerical " + num(beta_num) +
           ", best random " + num(random_max) + "); eq40: alpha = " + num(chi.chi1(s)) + " (numerical " +
           num(alpha_num) + ", best random " + num(random_min) + ")");
    CHECK(below_within(random_max, chi.chi2(s), 1e-12));
    CHECK(below_within(chi.chi1(s), random_min, 1e-12));
    CHECK(equal_within(beta_num, chi.chi2(s), 1e-10));
    CHECK(equal_within(alpha_num, chi.chi1(s), 1e-8));
  }
}

// [proof->req~eqA11~1]
// [proof->req~eq41~1]
TEST_CASE(
    "eqA11: when eq44 holds Omega_beta lies in Omega_alpha (sampled), when it fails a point of Omega_beta "
    "leaves B_R",
    "[proof][eqA11]") {
  const Instance in = proof::benchmark_instance();
  const stability::ClassKBounds chi = stability::class_k_bounds(in.weights());
  const andi::linalg::SymmetricEigen eig = andi::linalg::symmetric_eigen(in.M);
  int inclusion_failures = 0, equivalence_failures = 0;
  for (const double factor : {0.5, 0.999, 1.001, 3.0}) {
    const double lambda = 0.1, R = factor * chi.ultimate_bound(lambda);
    stability::CompletionOfSquares c;
    c.Lambda1_sq = c.Lambda2_sq = c.Lambda3_sq = 1.0;
    c.c0 = lambda * lambda;
    const stability::UltimateBound u = stability::completion_radius(c, chi, R);
    const double alpha = chi.chi1(R), beta = *u.beta;
    if (u.assumption5.holds() != (beta < alpha) || u.assumption5.holds() != (factor > 1.0)) ++equivalence_failures;
    if (u.assumption5.holds()) {
      for (int i = 0; i < kSamples; ++i) {
        Eigen::VectorXd v = testing::random_matrix(in.M.rows(), 1, kSeed + 5 * static_cast<std::uint64_t>(i));
        nn::SeededUniform w(kSeed + static_cast<std::uint64_t>(i));
        v *= std::sqrt(beta * w.next() / v.dot(in.M * v));  // a point of Omega_beta
        if (!stability::in_omega_alpha(v, in.M, R, alpha)) ++inclusion_failures;
      }
      // The extreme point of Omega_beta along the eigenvector of lambda_min(M).
      const Eigen::VectorXd far = std::sqrt(beta / chi.c1) * eig.vectors.col(0);
      if (!stability::in_omega_alpha(far, in.M, R, alpha * (1.0 + 1e-12))) ++inclusion_failures;
    } else {
      const Eigen::VectorXd far = std::sqrt(beta / chi.c1) * eig.vectors.col(0);
      report("eqA11 with R = " + num(factor) + " chi1^-1(chi2(lambda)): the point of Omega_beta at |zeta| = " +
             num(far.norm()) + " lies outside B_R (R = " + num(R) + ")");
      if (stability::in_ball(far, R)) ++inclusion_failures;
    }
  }
  report("eqA11: inclusion failures " + std::to_string(inclusion_failures) + ", eq44 <=> beta < alpha failures " +
         std::to_string(equivalence_failures));
  CHECK(inclusion_failures == 0);
  CHECK(equivalence_failures == 0);
}
