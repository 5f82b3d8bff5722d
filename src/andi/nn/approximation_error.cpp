#include "andi/nn/approximation_error.hpp"

#include <cmath>
#include <string>

namespace andi::nn {
namespace {

void require_same_shape(const ShlWeights& ideal, const ShlWeights& estimate, const Eigen::VectorXd& mu) {
  if (ideal.V.rows() != estimate.V.rows() || ideal.V.cols() != estimate.V.cols() ||
      ideal.W.rows() != estimate.W.rows() || ideal.W.cols() != estimate.W.cols() || mu.size() != ideal.V.rows()) {
    throw NetworkInputError("approximation error (req~eq15~1): ideal weights, estimates and mu have different sizes");
  }
}

}  // namespace

// [impl->req~eq15~1]
// [impl->dsn~eq15-residual-definition~1]
TaylorExpansion taylor_expansion(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                                 const ShlWeights& estimate, const Eigen::VectorXd& mu) {
  require_same_shape(ideal, estimate, mu);
  const NetworkEvaluation at_ideal = evaluate(activation_potentials, ideal, mu);
  const NetworkEvaluation at_estimate = evaluate(activation_potentials, estimate, mu);
  const Eigen::MatrixXd W_tilde = ideal.W - estimate.W;
  const Eigen::MatrixXd V_tilde = ideal.V - estimate.V;
  const Eigen::VectorXd& sigma_hat = at_estimate.hidden.sigma_bar;
  const Eigen::MatrixXd& sigma_prime_hat = at_estimate.hidden.sigma_prime;
  const Eigen::VectorXd Vt_mu = V_tilde.transpose() * mu;

  TaylorExpansion out;
  out.exact = at_ideal.nu_ad - at_estimate.nu_ad;
  out.linear = W_tilde.transpose() * (sigma_hat - sigma_prime_hat * at_estimate.hidden.z) +
               estimate.W.transpose() * (sigma_prime_hat * Vt_mu);
  const Eigen::VectorXd taylor_remainder = at_ideal.hidden.sigma_bar - sigma_hat - sigma_prime_hat * Vt_mu;
  out.residual_w = -W_tilde.transpose() * (sigma_prime_hat * at_ideal.hidden.z) - ideal.W.transpose() * taylor_remainder;
  return out;
}

// [impl->req~eq17~1]
Eigen::MatrixXd weight_error_block(const Eigen::MatrixXd& W_tilde, const Eigen::MatrixXd& V_tilde) {
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(W_tilde.rows() + V_tilde.rows(), W_tilde.cols() + V_tilde.cols());
  Z.topLeftCorner(W_tilde.rows(), W_tilde.cols()) = W_tilde;
  Z.bottomRightCorner(V_tilde.rows(), V_tilde.cols()) = V_tilde;
  return Z;
}

// [impl->req~eq17~1]
double weight_error_norm(const Eigen::MatrixXd& W_tilde, const Eigen::MatrixXd& V_tilde) {
  return std::sqrt(W_tilde.squaredNorm() + V_tilde.squaredNorm());
}

// [impl->req~eq16~1]
// [impl->dsn~eq16-gamma-constants~1]
ResidualBoundConstants residual_bound_constants(const ResidualBoundInputs& in) {
  for (const double v : {in.a_max, in.mu_max, in.V_star, in.W_star, in.eps_m}) {
    if (!std::isgreaterequal(v, 0.0) || !std::isfinite(v)) {
      throw NetworkInputError("eq16 constants (dsn~eq16-gamma-constants~1): bounds must be finite and non-negative");
    }
  }
  return {in.a_max / 4.0 * in.mu_max * std::hypot(in.V_star, in.W_star),
          in.eps_m + std::sqrt(static_cast<double>(in.n2)) * in.W_star};
}

// [impl->req~eq18~1]
// [impl->dsn~eq18-bound-derivation~1]
ApproximationBoundConstants approximation_bound_constants(Eigen::Index n2, double W_star, double eps_m) {
  if (n2 < 1 || !std::isgreaterequal(W_star, 0.0) || !std::isgreaterequal(eps_m, 0.0)) {
    throw NetworkInputError("eq18 constants (req~eq18~1): need n2 >= 1, W* >= 0, eps_m >= 0");
  }
  const double root = std::sqrt(static_cast<double>(n2) + 1.0);
  return {root, 2.0 * root * W_star + eps_m, std::sqrt(static_cast<double>(n2)) * W_star + eps_m};
}

// [impl->req~eq16~1]
BoundSides residual_bound(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                          const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& epsilon,
                          const ResidualBoundConstants& constants) {
  const TaylorExpansion t = taylor_expansion(activation_potentials, ideal, estimate, mu);
  const double z = weight_error_norm(ideal.W - estimate.W, ideal.V - estimate.V);
  return {(epsilon - t.residual_w).norm(), constants.gamma1 * z + constants.gamma2};
}

// [impl->req~eq18~1]
BoundSides approximation_bound(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                               const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& epsilon,
                               const ApproximationBoundConstants& constants) {
  const TaylorExpansion t = taylor_expansion(activation_potentials, ideal, estimate, mu);
  const double z = weight_error_norm(ideal.W - estimate.W, ideal.V - estimate.V);
  return {(t.exact + epsilon).norm(), constants.alpha1 * z + constants.alpha2};
}

}  // namespace andi::nn
