// Trajectory-based checks of the Appendix and of Theorem 1's conclusion.
//
// (1) The exact-SHL wing-rock benchmark (src/andi/sim/wing_rock_run.hpp) at a fine frame,
// through its on_frame hook: the finite-difference dL/dt of eq38 along the run against eqA2 and
// eqA3 evaluated from the frame's signals, with the tolerance that the discretization implies;
// eqA4-eqA7 at every frame with the closed-form constants of eq16 and eq18; and what Theorem 1
// says about this design (nothing: no radius exists, dsn~eq45-completion-of-squares~1).
//
// (2) A first-order channel in continuous time, on which every hypothesis of Theorem 1 holds
// with certified constants: the trajectory starts in Omega_alpha outside Omega_beta, enters
// Omega_beta and stays in it, and Ldot < 0 beyond lambda_H.
#include <catch2/catch.hpp>

#include "stability/proof_output.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>
#include <vector>

#include "andi/benchmark/first_order_shl.hpp"
#include "andi/core/integrators.hpp"
#include "andi/design/control_law.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/sim/first_order_bounds.hpp"
#include "andi/sim/wing_rock_run.hpp"
#include "andi/stability/theorem1.hpp"
#include "stability/appendix_steps.hpp"
#include "support/numeric.hpp"
#include "support/random.hpp"

using namespace andi;
using andi::testing::kEps;
using proof::below_within;

namespace {

using proofs::num;
using proofs::report;

// The run's signals, copied out of the hook.
struct Frame {
  double t = 0.0;
  Eigen::VectorXd x, E, E_hat, mu, nu_ad, Delta, u;
  nn::ShlWeights weights;
};
struct BenchmarkRun {
  std::vector<Frame> frames;
  std::optional<design::LinearDesign> design;
  std::optional<nn::AdaptiveElement> adaptive;
  nn::ShlWeights ideal;
  double frame_s = 0.0;
};

BenchmarkRun fly_benchmark(double frame_s, double duration_s) {
  BenchmarkRun run;
  run.frame_s = frame_s;
  sim::WingRockRunOptions options;
  options.uncertainty = sim::WingRockUncertainty::exact_shl;
  options.duration_s = duration_s;
  options.frame_s = frame_s;
  options.plant_substeps = 1;  // RK4 at the frame length: its O(T^5) error is far below the O(T^2) checked
  options.on_frame = [&run](const sim::WingRockFrame& f) {
    if (!run.design) {
      run.design = *f.design;
      run.adaptive = *f.adaptive;
      run.ideal = *f.ideal;
    }
    run.frames.push_back({f.t, f.x, f.E, f.E_hat, f.mu, f.nu_ad, f.Delta, f.u, f.weights});
  };
  sim::run_wing_rock(options);
  return run;
}

// The benchmark's NN input scaling (dsn~wing-rock-scenario~1): mu = (1, phi / 0.5, p / 1).
constexpr double kPhiScale = 0.5, kPScale = 1.0;

// The closed loop at a logged frame as eqA3 takes it: the residual Delta - nu_ad at the ideal
// weights, and d = 0.
stability::ClosedLoopSample closed_loop_sample_at(const BenchmarkRun& run, const Frame& f) {
  const nn::NetworkEvaluation at_ideal = nn::evaluate(run.adaptive->activation_potentials, run.ideal, f.mu);
  return {f.E,
          f.E_hat,
          f.mu,
          f.Delta - at_ideal.nu_ad,
          Eigen::VectorXd::Zero(1),
          run.adaptive->activation_potentials,
          run.ideal,
          f.weights,
          run.adaptive->initial};
}

// x_ddot of the plant phi_dot = p, p_dot = u + Delta(phi, p) at x with the control u held.
Eigen::Vector2d plant_acceleration(const BenchmarkRun& run, const Eigen::VectorXd& x, double u) {
  const Eigen::Vector3d mu(1.0, x(0) / kPhiScale, x(1) / kPScale);
  const nn::NetworkEvaluation at = nn::evaluate(run.adaptive->activation_potentials, run.ideal, mu);
  const Eigen::RowVectorXd grad_mu = run.ideal.W.transpose() * at.hidden.sigma_prime * run.ideal.V.transpose();
  const double p_dot = u + at.nu_ad(0);
  return {p_dot, grad_mu(1) / kPhiScale * x(1) + grad_mu(2) / kPScale * p_dot};
}

// Per-frame quantities of the dL/dt comparison.
struct DerivativeComparison {
  double max_gap = 0.0;  // max |dL/dt (finite difference) - eqA3|
  double max_gap_over_tol = 0.0;
  double max_abs_Ldot = 0.0;
  double max_A2_A3 = 0.0;  // max |eqA2 - eqA3| / (|eqA2| + |eqA3| + 1)
  double max_rho_E_over_bound = 0.0;
  double max_rho_rest = 0.0;  // observer-state and weight blocks: Euler steps, zero to rounding
  double max_xddot_change = 0.0;
  int failures = 0;
};

DerivativeComparison compare_derivatives(const BenchmarkRun& run, const proof::Instance& in) {
  DerivativeComparison out;
  const double T = run.frame_s;
  const Eigen::MatrixXd& M = in.M;
  const double c2 = andi::linalg::symmetric_eigenvalues(M).maxCoeff();
  const stability::LyapunovWeights w = in.weights();
  auto zeta_of = [&run](const Frame& f) {
    return stability::compound_error_vector(stability::compound_error(f.E, f.E_hat, run.ideal, f.weights));
  };
  for (std::size_t k = 0; k + 1 < run.frames.size(); ++k) {
    const Frame& f = run.frames[k];
    const Frame& g = run.frames[k + 1];
    const Eigen::VectorXd zeta = zeta_of(f), zeta_next = zeta_of(g);
    const double L = zeta.dot(M * zeta), L_next = zeta_next.dot(M * zeta_next);
    // The vector field of eq31, eq35, eq13 (with Ehat) at frame k.
    const nn::NetworkEvaluation at_hat = nn::evaluate(run.adaptive->activation_potentials, f.weights, f.mu);
    const design::MatchedTerms terms{f.Delta, f.nu_ad, Eigen::VectorXd::Zero(1), f.E - f.E_hat};
    const Eigen::VectorXd E_dot = design::tracking_error_derivative(in.model, in.gains, f.E, terms);
    const Eigen::VectorXd Et_dot = design::observer_error_derivative(in.model, in.observer, in.gains, terms);
    const nn::WeightRates rates = nn::weight_rates(f.mu, at_hat, nn::training_signal(f.E_hat, in.P, in.B), f.weights,
                                                   run.adaptive->initial, run.adaptive->gains);
    const Eigen::VectorXd zeta_dot = stability::compound_error_vector({E_dot, Et_dot, -rates.W_dot, -rates.V_dot});
    const Eigen::MatrixXd Wt = run.ideal.W - f.weights.W, Vt = run.ideal.V - f.weights.V;
    const double eqA2 = 2.0 * f.E.dot(in.P * E_dot) + 2.0 * terms.E_tilde.dot(in.P_tilde * Et_dot) -
                        2.0 * (Wt.transpose() * w.Gamma_w_inv * rates.W_dot).trace() -
                        2.0 * (Vt.transpose() * w.Gamma_v_inv * rates.V_dot).trace();
    const stability::ClosedLoopSample s = closed_loop_sample_at(run, f);
    const double eqA3 = stability::lyapunov_derivative(in.dynamics(), run.adaptive->gains, s).total;
    out.max_A2_A3 = std::max(out.max_A2_A3, std::abs(eqA2 - eqA3) / (std::abs(eqA2) + std::abs(eqA3) + 1.0));
    out.max_abs_Ldot = std::max(out.max_abs_Ldot, std::abs(eqA3));

    // The step of zeta against T times the field: rho is the plant's departure from an Euler
    // step in the E and Etilde blocks (Taylor: |rho| <= T^2 / 2 sup |x_ddot| over the frame)
    // and zero to rounding elsewhere (the controller states advance by forward Euler).
    const Eigen::VectorXd rho = (zeta_next - zeta) - T * zeta_dot;
    const Eigen::Vector2d a0 = plant_acceleration(run, f.x, f.u(0)), a1 = plant_acceleration(run, g.x, f.u(0));
    out.max_xddot_change = std::max(out.max_xddot_change, (a1 - a0).norm() / std::max(a0.norm(), a1.norm()));
    const double a_bound = 1.5 * std::max(a0.norm(), a1.norm());  // sup over the frame: see the report
    const double rho_E_bound = 0.5 * T * T * a_bound;
    const double round = 64.0 * kEps * (zeta.cwiseAbs().maxCoeff() + zeta_next.cwiseAbs().maxCoeff() + 1.0);
    out.max_rho_E_over_bound = std::max(out.max_rho_E_over_bound, (rho.head(2).norm() - round) / rho_E_bound);
    out.max_rho_rest = std::max(out.max_rho_rest, (rho.segment(2, 2) - rho.head(2)).cwiseAbs().maxCoeff());
    out.max_rho_rest = std::max(out.max_rho_rest, rho.tail(rho.size() - 4).cwiseAbs().maxCoeff());

    // (L_{k+1} - L_k) / T = 2 zeta^T M zeta_dot + 2 zeta^T M rho / T + dzeta^T M dzeta / T: the
    // tolerance bounds the last two terms with |rho| <= T^2 a / 2 and |dzeta| <= T |zeta_dot| + |rho|,
    // plus the rounding of L.
    const double dq = (L_next - L) / T;
    const double step = T * zeta_dot.norm() + rho_E_bound * std::sqrt(2.0);
    const double tol = 2.0 * (M * zeta).norm() * rho_E_bound * std::sqrt(2.0) / T + c2 * step * step / T +
                       16.0 * kEps * c2 * (zeta.squaredNorm() + zeta_next.squaredNorm()) / T;
    const double gap = std::abs(dq - eqA3);
    out.max_gap = std::max(out.max_gap, gap);
    out.max_gap_over_tol = std::max(out.max_gap_over_tol, gap / tol);
    if (gap > tol || std::abs(dq - eqA2) > tol) ++out.failures;
  }
  return out;
}

// The closed-form constants of eq16 and eq18 for the run (dsn~eq16-gamma-constants~1,
// dsn~eq18-bound-derivation~1): eps_m = 0 (exact SHL), W* = ||W||_F, V* = ||V||_F, mu_max the
// largest ||mu|| of the run.
struct RunConstants {
  double alpha1 = 0.0, alpha2 = 0.0, gamma1 = 0.0, gamma2 = 0.0, mu_max = 0.0;
};
RunConstants run_constants(const BenchmarkRun& run) {
  RunConstants c;
  for (const Frame& f : run.frames) c.mu_max = std::max(c.mu_max, f.mu.norm());
  const double W_star = run.ideal.W.norm(), V_star = run.ideal.V.norm();
  const Eigen::Index n2 = run.ideal.V.cols();
  const nn::ApproximationBoundConstants a = nn::approximation_bound_constants(n2, W_star, 0.0);
  const nn::ResidualBoundConstants g =
      nn::residual_bound_constants({run.adaptive->activation_potentials.maxCoeff(), c.mu_max, V_star, W_star, 0.0, n2});
  c.alpha1 = a.alpha1;
  c.alpha2 = a.alpha2;
  c.gamma1 = g.gamma1;
  c.gamma2 = g.gamma2;
  return c;
}

}  // namespace

// [proof->req~eqA2~1]
// [proof->req~eqA3~1]
// [proof->req~eq38~1]
// [proof->req~eq35~1]
// [proof->dsn~thm1-numerical-check~1]
// [itest->dsn~thm1-numerical-check~1]
TEST_CASE(
    "benchmark trajectory: the finite-difference dL/dt of eq38 along the exact-SHL run matches eqA2 and eqA3 "
    "within the discretization tolerance, converging at first order in the frame",
    "[proof][eqA2][trajectory]") {
  const proof::Instance in = proof::benchmark_instance(1.0, 0.0);
  const BenchmarkRun fine = fly_benchmark(1e-3, 12.0);
  const BenchmarkRun finer = fly_benchmark(5e-4, 12.0);
  // The instance is the run's design (P of eq32, observer of eq33, B).
  REQUIRE((fine.design->P - in.P).norm() <= 1e-14 * in.P.norm());
  REQUIRE((fine.design->observer.F - in.observer.F).norm() == 0.0);
  for (const Frame& f : {fine.frames.front(), fine.frames[fine.frames.size() / 2]}) {
    REQUIRE((f.mu - Eigen::Vector3d(1.0, f.x(0) / kPhiScale, f.x(1) / kPScale)).norm() <= 4 * kEps * f.mu.norm());
  }
  const DerivativeComparison a = compare_derivatives(fine, in);
  const DerivativeComparison b = compare_derivatives(finer, in);
  for (const auto& [name, c, run] : {std::tuple{"1 ms", &a, &fine}, std::tuple{"0.5 ms", &b, &finer}}) {
    report(std::string("benchmark dL/dt, frame ") + name + " (" + std::to_string(run->frames.size()) +
           " frames): max |finite difference - eqA3| = " + num(c->max_gap) + " (max |Ldot| = " + num(c->max_abs_Ldot) +
           "), at most " + num(c->max_gap_over_tol) + " of the discretization tolerance; eqA2 vs eqA3 relative gap " +
           num(c->max_A2_A3) + "; plant step off Euler at most " + num(c->max_rho_E_over_bound) +
           " of T^2/2 sup|x_ddot| (x_ddot changes by at most " + num(100.0 * c->max_xddot_change) +
           " % across a frame, the bound uses 1.5 times the larger end); controller blocks off Euler by " +
           num(c->max_rho_rest) + "; failures " + std::to_string(c->failures));
    CHECK(c->failures == 0);
    CHECK(c->max_A2_A3 <= 1e-10);
    CHECK(c->max_rho_E_over_bound <= 1.0);
    CHECK(c->max_rho_rest <= 1e-12);
    CHECK(c->max_xddot_change < 0.1);
  }
  const double order = std::log2(a.max_gap / b.max_gap);
  report("benchmark dL/dt: halving the frame divides the worst gap by " + num(a.max_gap / b.max_gap) +
         " (observed order " + num(order) + ")");
  CHECK(order > 0.8);
  CHECK(order < 1.2);
}

// [proof->req~eqA4~1]
// [proof->req~eqA5~1]
// [proof->req~eqA6~1]
// [proof->req~eqA7~1]
// [proof->dsn~eqA7-completion-of-squares~1]
// [proof->dsn~eq45-completion-of-squares~1]
// [proof->req~thm1~1]
// [itest->req~thm1~1]
// [proof->dsn~thm1-numerical-check~1]
// [itest->dsn~thm1-numerical-check~1]
TEST_CASE(
    "benchmark trajectory: eqA4-eqA7 and the quadratic-form bound hold at every frame with the constants of "
    "eq16 and eq18, Theorem 1 gives no bound for this design",
    "[proof][eqA7][trajectory]") {
  const proof::Instance in = proof::benchmark_instance(1.0, 0.0);
  const BenchmarkRun run = fly_benchmark(1e-3, 40.0);
  const RunConstants k = run_constants(run);
  int eq16_fail = 0, eq18_fail = 0, chain_fail = 0, printed_fail = 0, quadratic_fail = 0, negative_bound = 0,
      increasing = 0;
  double max_L = 0.0, L_end = 0.0;
  for (const Frame& f : run.frames) {
    const stability::ClosedLoopSample s = closed_loop_sample_at(run, f);
    proof::SampleQuantities q = proof::evaluate_sample(in, s, k.gamma1);
    // The theorem's constants, not the sample's: check eq16 and eq18 with them first.
    if (!below_within(q.approx_error.norm(), k.alpha1 * q.z + k.alpha2, 1e-12)) ++eq18_fail;
    if (!below_within((s.epsilon - q.w).norm(), k.gamma1 * q.z + k.gamma2, 1e-12)) ++eq16_fail;
    q.k.alpha2 = k.alpha2;
    q.k.gamma2 = k.gamma2;
    const double Ldot = stability::lyapunov_derivative(in.dynamics(), run.adaptive->gains, s).total;
    const proof::ScalarPoint x{q.e, q.e_tilde, q.z_w, q.z_v};
    const double A4 = proof::eqA4_corrected(in, s, q), A4p = proof::eqA4_printed(in, s, q);
    const double A6 = proof::eqA6_corrected(q.k, x, q.W_W0_sq, q.V_V0_sq),
                 A6p = proof::eqA6_printed(q.k, x, q.W_W0_sq, q.V_V0_sq);
    const double A7 =
        stability::completion_of_squares(q.k, stability::CompletionVariant::repaired).bound(q.e, q.e_tilde, q.z);
    const double A7p =
        stability::completion_of_squares(q.k, stability::CompletionVariant::printed).bound(q.e, q.e_tilde, q.z);
    const double QF = stability::quadratic_form_bound(q.k).bound(q.e, q.e_tilde, q.z);
    if (!(below_within(Ldot, A4) && below_within(A4, A6) && below_within(A6, A7))) ++chain_fail;
    if (!(below_within(Ldot, A4p) && below_within(A4p, A6p) && below_within(A6p, A7p))) ++printed_fail;
    if (!below_within(Ldot, QF)) ++quadratic_fail;
    // Clearly negative, beyond the rounding of its terms (at t = 0, E = Ehat = 0 and What = W0 make
    // the bound -kappa z^2 + K0 = 0 and Ldot = 0 exactly).
    if (QF < -1e-10 * (q.k.K0 + 1.0)) {
      ++negative_bound;
      if (!(Ldot < 0.0)) ++quadratic_fail;
    }
    if (Ldot > 0.0) ++increasing;
    const Eigen::VectorXd zeta =
        stability::compound_error_vector(stability::compound_error(f.E, f.E_hat, run.ideal, f.weights));
    L_end = zeta.dot(in.M * zeta);
    max_L = std::max(max_L, L_end);
  }
  // What Theorem 1 says about this design, with these constants.
  stability::Theorem1Inputs t;
  stability::set_linear_design(t, in.model, in.gains, in.observer);
  stability::set_adaptation_gains(t, run.adaptive->gains);
  t.Q = in.Q;
  t.Q_tilde = in.Q_tilde;
  t.alpha1 = k.alpha1;
  t.alpha2 = k.alpha2;
  t.gamma1 = k.gamma1;
  t.gamma2 = k.gamma2;
  t.W_minus_W0_norm = (run.ideal.W - run.adaptive->initial.W).norm();
  t.V_minus_V0_norm = (run.ideal.V - run.adaptive->initial.V).norm();
  t.R = 10.0;
  const stability::Theorem1Report r = stability::theorem1(t);
  report("benchmark trajectory, " + std::to_string(run.frames.size()) +
         " frames of 1 ms: constants alpha1 = " + num(k.alpha1) + ", alpha2 = " + num(k.alpha2) +
         ", gamma1 = " + num(k.gamma1) + ", gamma2 = " + num(k.gamma2) + " (mu_max = " + num(k.mu_max) +
         "); eq16 fails " + std::to_string(eq16_fail) + ", eq18 fails " + std::to_string(eq18_fail) +
         "; Ldot <= eqA4 <= eqA6 <= eqA7 (corrected) fails " + std::to_string(chain_fail) + ", printed chain fails " +
         std::to_string(printed_fail) + "; quadratic-form bound fails " + std::to_string(quadratic_fail) +
         " (negative at " + std::to_string(negative_bound) + " frames, Ldot < 0 there); L increases at " +
         std::to_string(increasing) + " frames; max L = " + num(max_L) + ", final L = " + num(L_end));
  report("benchmark trajectory: Theorem 1 gives no bound for this design, hypotheses not met: " +
         r.repaired_bound.assumption5.detail + "; " + r.quadratic_bound.assumption5.detail +
         "; so Omega_beta and the ultimate bound do not exist and only the steps above are tested here");
  CHECK(eq16_fail == 0);
  CHECK(eq18_fail == 0);
  CHECK(chain_fail == 0);
  CHECK(printed_fail == 0);
  CHECK(quadratic_fail == 0);
  CHECK_FALSE(r.repaired_bound.lambda.has_value());
  CHECK_FALSE(r.quadratic_bound.lambda.has_value());
}

namespace {

// The first-order loop of dsn~first-order-shl-case~1 (src/andi/benchmark/first_order_shl.hpp), whose
// design is the proof checks' first-order instance: plant y_dot = u + Delta(y),
// Delta = W*^T sigmabar(V*^T mu) with mu = (1, y / y_s) (an exact network, eps = 0), y_c = 0,
// all in continuous time (RK4 on the whole state: no frame, no hold).
struct FirstOrderLoop {
  proof::Instance in = proof::first_order_instance();
  benchmark::FirstOrderShlCase c = benchmark::first_order_shl_case();
  const Eigen::VectorXd& potentials = c.potentials;
  const nn::ShlWeights& ideal = c.ideal;
  const nn::ShlWeights& initial = c.initial;
  Eigen::Index nw = 5, nv = 8;

  Eigen::VectorXd derivative(const Eigen::VectorXd& s) const {
    return benchmark::first_order_shl_derivative(c, s, 0.0);
  }
  stability::ClosedLoopSample sample(const Eigen::VectorXd& s) const {
    const Eigen::VectorXd E = design::tracking_error(s.segment(1, 1), s.segment(0, 1));
    return {E,
            s.segment(2, 1),
            benchmark::first_order_shl_mu(c, s(0)),
            Eigen::VectorXd::Zero(1),
            Eigen::VectorXd::Zero(1),
            potentials,
            ideal,
            benchmark::first_order_shl_estimate(c, s),
            initial};
  }
};

}  // namespace

// [proof->req~thm1~1]
// [itest->req~thm1~1]
// [proof->req~eqA9~1]
// [proof->req~eqA10~1]
// [proof->req~eqA11~1]
// [proof->req~eq41~1]
// [proof->req~asm5~1]
// [proof->dsn~asm5-numerical-check~1]
// [proof->req~eq40~1]
// [proof->req~eq39~1]
TEST_CASE(
    "first-order closed loop where every hypothesis holds: from Omega_alpha outside Omega_beta the trajectory "
    "enters Omega_beta and stays, stays in B_R, and Ldot < 0 beyond lambda_H",
    "[proof][thm1][trajectory]") {
  const FirstOrderLoop loop;
  const proof::Instance& in = loop.in;
  const double R = 2000.0;
  // Certified constants: eq18 with eps_m = 0, eq16 (dsn~eq16-gamma-constants~1) over
  // D = {|y| <= R} (y_M = 0 here, so |y| = |E| <= |zeta| on B_R), ||mu|| <= sqrt(1 + (R / y_s)^2).
  // The same closed-form constants as andi bounds first-order-exact-shl (y_max = R here).
  const stability::Theorem1Inputs t = sim::first_order_theorem_inputs(loop.c, R, R);
  const stability::Theorem1Report r = stability::theorem1(t);
  std::cout << stability::format_report(r);
  REQUIRE(r.quadratic_bound.lambda.has_value());
  REQUIRE(r.quadratic_bound.assumption5.holds());
  const double lambda_H = *r.quadratic_bound.lambda, beta = *r.quadratic_bound.beta, alpha = r.alpha;

  // zeta(0): y(0) = 400 (E(0) = -400, Ehat(0) = 0), What(0) = W0, Vhat(0) = V0.
  Eigen::VectorXd s = Eigen::VectorXd::Zero(3 + loop.nw + loop.nv);
  s(0) = 400.0;
  s.segment(3, loop.nw) = loop.initial.W.reshaped();
  s.segment(3 + loop.nw, loop.nv) = loop.initial.V.reshaped();
  auto zeta_of = [&loop](const Eigen::VectorXd& st) {
    const stability::ClosedLoopSample c = loop.sample(st);
    return stability::compound_error_vector(stability::compound_error(c.E, c.E_hat, c.ideal, c.estimate));
  };
  const Eigen::VectorXd zeta0 = zeta_of(s);
  const double L0 = stability::lyapunov_function(zeta0, in.M);
  REQUIRE(stability::in_omega_alpha(zeta0, in.M, R, alpha));
  REQUIRE(L0 > beta);

  const double h = 1e-3, duration = 40.0;
  double max_L = L0, max_norm = zeta0.norm(), entered = -1.0, max_L_after = 0.0, max_y = 0.0;
  int ldot_failures = 0, beyond = 0, outside_alpha = 0;
  for (int k = 1; k <= static_cast<int>(duration / h); ++k) {
    s = rk4_step([&loop](const Eigen::VectorXd& x) { return loop.derivative(x); }, s, h);
    const Eigen::VectorXd zeta = zeta_of(s);
    const double L = stability::lyapunov_function(zeta, in.M), n = zeta.norm();
    max_L = std::max(max_L, L);
    max_norm = std::max(max_norm, n);
    max_y = std::max(max_y, std::abs(s(0)));
    if (!stability::in_omega_alpha(zeta, in.M, R, alpha)) ++outside_alpha;
    if (entered < 0.0 && stability::in_level_set(zeta, in.M, beta)) entered = k * h;
    if (entered >= 0.0) max_L_after = std::max(max_L_after, L);
    // eqA3 against the quadratic-form bound, and its sign beyond lambda_H.
    const stability::ClosedLoopSample c = loop.sample(s);
    const double Ldot = stability::lyapunov_derivative(in.dynamics(), in.adaptation, c).total;
    const stability::CompoundError ce = stability::compound_error(c.E, c.E_hat, c.ideal, c.estimate);
    const double bound =
        r.quadratic.bound(ce.E.norm(), ce.E_tilde.norm(), nn::weight_error_norm(ce.W_tilde, ce.V_tilde));
    if (!below_within(Ldot, bound)) ++ldot_failures;
    if (n > lambda_H) {
      ++beyond;
      if (!(Ldot < 0.0)) ++ldot_failures;
    }
  }
  const double final_norm = zeta_of(s).norm();
  report("first-order loop: lambda_H = " + num(lambda_H) + ", beta = " + num(beta) + ", alpha = " + num(alpha) +
         ", ultimate bound " + num(*r.quadratic_bound.ultimate_bound) + " < R = " + num(R) + "; L(0) = " + num(L0) +
         " (|zeta(0)| = " + num(zeta0.norm()) + "); entered Omega_beta at t = " + num(entered) +
         " s, max L afterwards " + num(max_L_after) + "; max L = " + num(max_L) + ", max |zeta| = " + num(max_norm) +
         ", max |y| = " + num(max_y) + ", final |zeta| = " + num(final_norm) + "; " + std::to_string(beyond) +
         " steps beyond lambda_H, Ldot failures " + std::to_string(ldot_failures) + ", steps outside Omega_alpha " +
         std::to_string(outside_alpha));
  CHECK(outside_alpha == 0);
  CHECK(max_L <= L0 * (1.0 + 1e-9));
  CHECK(entered > 0.0);
  CHECK(max_L_after <= beta * (1.0 + 1e-9));
  CHECK(max_y <= R);
  CHECK(final_norm <= *r.quadratic_bound.ultimate_bound);
  CHECK(beyond > 0);
  CHECK(ldot_failures == 0);
}
