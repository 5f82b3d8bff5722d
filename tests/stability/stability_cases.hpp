#pragma once
// Generated inputs for the Theorem 1 tests (tests/stability/) and the proof checks
// (proofs_checks/stability/): designs of the eq25/eq30 form with an observer and a network, the
// theorem's scalar constants, and closed-loop samples (signals and weights at one instant).
#include <rapidcheck.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <utility>

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/stability/theorem1.hpp"
#include "design/design_cases.hpp"
#include "support/random.hpp"

namespace andi::testing {

// A design with its observer, gains and network sizes, and the Theorem 1 inputs built on it.
struct StabilityCase {
  explicit StabilityCase(GeneratedDesign design) : g(std::move(design)) {}
  GeneratedDesign g;
  design::MatchingGains gains;
  design::ObserverDesign observer;
  Eigen::MatrixXd Q;
  Eigen::MatrixXd Q_tilde;
  nn::AdaptationGains adaptation;
  Eigen::Index n1 = 0;
  Eigen::Index n2 = 0;
  stability::Theorem1Inputs in;
};

// Block-diagonal (per channel) random SPD matrix with eigenvalues in scale * [1, 1 + spread].
inline Eigen::MatrixXd channel_spd(const design::RelativeDegree& r, std::uint64_t seed, double scale, double spread) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(r.total(), r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    Q.block(r.offset(i), r.offset(i), r.order(i), r.order(i)) =
        scale * random_spd(r.order(i), seed + static_cast<std::uint64_t>(i), spread);
  }
  return Q;
}

// A random symmetric positive definite adaptation gain gamma (I + small SPD perturbation), or
// the scalar form of Table 1.
inline Eigen::MatrixXd gain_matrix(Eigen::Index n, std::uint64_t seed, double gamma, bool scalar) {
  if (scalar) return gamma * Eigen::MatrixXd::Identity(n, n);
  return gamma * random_spd(n, seed, 1.0);
}

// RapidCheck: a design (m = 1..4 channels, r_i = 1..4), k_obs, Q and Qtilde, a network with
// n1 = 0..4, n2 = 1..5, n3 = m, gains and constants.
inline StabilityCase generate_stability_case() {
  StabilityCase c(generate_design());
  const std::uint64_t seed = c.g.seed;
  c.gains = design::matching_gains(c.g.model);
  c.observer = design::observer_design(c.g.model, *rc::gen::element(1.5, 2.0, 5.0, 10.0));
  c.Q = channel_spd(c.g.model.r, seed + 11, *rc::gen::element(0.1, 1.0, 10.0), 5.0);
  c.Q_tilde = channel_spd(c.g.model.r, seed + 12, *rc::gen::element(0.1, 1.0, 10.0), 5.0);
  c.n1 = *rc::gen::inRange<Eigen::Index>(0, 5);
  c.n2 = *rc::gen::inRange<Eigen::Index>(1, 6);
  const bool scalar = *rc::gen::arbitrary<bool>();
  c.adaptation.Gamma_v = gain_matrix(c.n1 + 1, seed + 13, *rc::gen::element(0.5, 5.0), scalar);
  c.adaptation.Gamma_w = gain_matrix(c.n2 + 1, seed + 14, *rc::gen::element(0.5, 4.0), scalar);
  c.adaptation.kappa_v = *rc::gen::element(0.01, 0.1, 1.0, 10.0);
  c.adaptation.kappa_w = *rc::gen::element(0.01, 0.1, 1.0, 10.0);

  stability::Theorem1Inputs& in = c.in;
  stability::set_linear_design(in, c.g.model, c.gains, c.observer);
  stability::set_adaptation_gains(in, c.adaptation);
  in.Q = c.Q;
  in.Q_tilde = c.Q_tilde;
  nn::SeededUniform draw(seed + 15);
  in.alpha1 = std::sqrt(static_cast<double>(c.n2 + 1));
  in.alpha2 = draw.next(0.0, 5.0);
  in.gamma1 = draw.next(1e-3, 3.0);  // eq16: a positive constant
  in.gamma2 = draw.next(0.0, 2.0);
  in.d_m = draw.next(0.0, 1.0);
  in.W_minus_W0_norm = draw.next(0.0, 3.0);
  in.V_minus_V0_norm = draw.next(0.0, 3.0);
  in.R = draw.next(0.1, 100.0);
  return c;
}

// Positive theorem constants drawn over several decades (for the scalar steps).
inline stability::TheoremConstants draw_constants(nn::SeededUniform& draw) {
  auto log_uniform = [&draw](double lo, double hi) { return lo * std::pow(hi / lo, draw.next()); };
  stability::TheoremConstants k;
  k.b = log_uniform(1e-2, 1e2);
  k.b_tilde = log_uniform(1e-2, 1e2);
  k.p_a = std::max(k.b, k.b_tilde);
  k.k_em = log_uniform(1e-2, 1e2);
  k.kappa_v = log_uniform(1e-2, 1e3);
  k.kappa_w = log_uniform(1e-2, 1e3);
  k.kappa_a = std::min(k.kappa_v, k.kappa_w);
  k.lambda_min_Q = log_uniform(1e-2, 1e3);
  k.lambda_min_Q_tilde = log_uniform(1e-2, 1e3);
  k.alpha1 = std::sqrt(1.0 + std::floor(draw.next(1.0, 24.0)));
  k.alpha2 = log_uniform(1e-3, 1e2);
  k.gamma1 = log_uniform(1e-3, 1e2);
  k.gamma2 = log_uniform(1e-3, 1e2);
  k.d_m = draw.next() < 0.3 ? 0.0 : log_uniform(1e-3, 1e1);
  k.K0 = log_uniform(1e-3, 1e3);
  return k;
}

// A closed-loop sample at one instant (dsn~eqA1-proof-check-instance~1): E, Etilde with
// log-uniform scales over 1e-3..1e3, weights, targets and ideal weights of order `weight_scale`,
// mu with mu_0 = 1, epsilon and d with ||d|| <= d_m.
inline stability::ClosedLoopSample draw_sample(Eigen::Index r_t, Eigen::Index m, Eigen::Index n1, Eigen::Index n2,
                                               std::uint64_t seed, double weight_scale, double eps_scale, double d_m) {
  nn::SeededUniform draw(seed);
  auto log_scale = [&draw] { return std::pow(10.0, draw.next(-3.0, 3.0)); };
  stability::ClosedLoopSample s;
  s.E = random_matrix(r_t, 1, seed + 1, log_scale());
  const Eigen::VectorXd E_tilde = random_matrix(r_t, 1, seed + 2, log_scale());
  s.E_hat = s.E - E_tilde;
  s.mu = random_matrix(n1 + 1, 1, seed + 3, 2.0);
  s.mu(0) = 1.0;
  s.epsilon = random_matrix(m, 1, seed + 4, eps_scale);
  s.d = random_matrix(m, 1, seed + 5, 1.0);
  const double dn = s.d.norm();
  s.d *= dn > 0.0 ? draw.next() * d_m / dn : 0.0;
  s.activation_potentials = nn::draw_activation_potentials(n2, seed + 6);
  s.ideal = {random_matrix(n1 + 1, n2, seed + 7, weight_scale), random_matrix(n2 + 1, m, seed + 8, weight_scale)};
  const double spread = std::pow(10.0, draw.next(-2.0, 1.0));
  s.estimate = {s.ideal.V + random_matrix(n1 + 1, n2, seed + 9, spread * weight_scale),
                s.ideal.W + random_matrix(n2 + 1, m, seed + 10, spread * weight_scale)};
  s.initial = {random_matrix(n1 + 1, n2, seed + 11, weight_scale), random_matrix(n2 + 1, m, seed + 12, weight_scale)};
  return s;
}

}  // namespace andi::testing
