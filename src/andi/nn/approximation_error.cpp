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
  out.residual_w =
      -W_tilde.transpose() * (sigma_prime_hat * at_ideal.hidden.z) - ideal.W.transpose() * taylor_remainder;
  return out;
}

namespace {

// The network at both weights and the back-propagation's common ends (approximation_error.hpp).
struct TaylorPoint {
  NetworkEvaluation at_ideal, at_estimate;
};
TaylorPoint taylor_point(const Eigen::VectorXd& a, const ShlWeights& ideal, const ShlWeights& estimate,
                         const Eigen::VectorXd& mu, const Eigen::VectorXd& g) {
  require_same_shape(ideal, estimate, mu);
  if (g.size() != ideal.W.cols()) {
    throw NetworkInputError("eq15 gradient (req~eq15~1): the weight vector g has " + std::to_string(g.size()) +
                            " entries, the network " + std::to_string(ideal.W.cols()) + " outputs");
  }
  return {evaluate(a, ideal, mu), evaluate(a, estimate, mu)};
}

// d/dVtilde and d/dmu from the gradients with respect to zhat = Vhat^T mu and z = V^T mu.
void through_potentials(const ShlWeights& ideal, const ShlWeights& estimate, const Eigen::VectorXd& mu,
                        const Eigen::VectorXd& d_zhat, const Eigen::VectorXd& d_z, TaylorGradient& out) {
  out.V_tilde = -mu * d_zhat.transpose();  // zhat = (V - Vtilde)^T mu
  out.mu = ideal.V * d_z + estimate.V * d_zhat;
}

}  // namespace

// [impl->req~eq15~1]
TaylorGradient exact_gradient(const Eigen::VectorXd& a, const ShlWeights& ideal, const ShlWeights& estimate,
                              const Eigen::VectorXd& mu, const Eigen::VectorXd& g) {
  const TaylorPoint p = taylor_point(a, ideal, estimate, mu, g);
  const Eigen::Index n2 = a.size();
  // exact = W^T sigmabar(z) - (W - Wtilde)^T sigmabar(zhat).
  const Eigen::VectorXd c = (ideal.W * g).tail(n2), c_hat = (estimate.W * g).tail(n2);
  const Eigen::VectorXd slope = p.at_ideal.hidden.sigma_prime.bottomRows(n2).diagonal();
  const Eigen::VectorXd slope_hat = p.at_estimate.hidden.sigma_prime.bottomRows(n2).diagonal();
  TaylorGradient out;
  out.W_tilde = p.at_estimate.hidden.sigma_bar * g.transpose();
  through_potentials(ideal, estimate, mu, -c_hat.cwiseProduct(slope_hat), c.cwiseProduct(slope), out);
  return out;
}

// [impl->req~eq15~1]
TaylorGradient residual_gradient(const Eigen::VectorXd& a, const ShlWeights& ideal, const ShlWeights& estimate,
                                 const Eigen::VectorXd& mu, const Eigen::VectorXd& g) {
  const TaylorPoint p = taylor_point(a, ideal, estimate, mu, g);
  const Eigen::Index n2 = a.size();
  // Per neuron j (the bias unit's terms cancel): w_j = -Wtilde_j sigma'(zhat_j) z_j
  //   - W_j [sigma(z_j) - sigma(zhat_j) - sigma'(zhat_j) (z_j - zhat_j)], with Vtilde^T mu = z - zhat.
  const Eigen::VectorXd& z = p.at_ideal.hidden.z;
  const Eigen::VectorXd& z_hat = p.at_estimate.hidden.z;
  const Eigen::VectorXd c = (ideal.W * g).tail(n2), c_hat = (estimate.W * g).tail(n2), e = c - c_hat;
  const Eigen::VectorXd slope = p.at_ideal.hidden.sigma_prime.bottomRows(n2).diagonal();
  const Eigen::VectorXd slope_hat = p.at_estimate.hidden.sigma_prime.bottomRows(n2).diagonal();
  // eq12's second derivative, d sigma'/dz = a sigma' (1 - 2 sigma), at zhat.
  const Eigen::VectorXd curvature_hat =
      a.cwiseProduct(slope_hat).cwiseProduct((1.0 - 2.0 * p.at_estimate.hidden.sigma_bar.tail(n2).array()).matrix());
  TaylorGradient out;
  out.W_tilde = -(p.at_estimate.hidden.sigma_prime * z) * g.transpose();
  const Eigen::VectorXd d_zhat = curvature_hat.cwiseProduct(c.cwiseProduct(z - z_hat) - e.cwiseProduct(z));
  const Eigen::VectorXd d_z = c_hat.cwiseProduct(slope_hat) - c.cwiseProduct(slope);
  through_potentials(ideal, estimate, mu, d_zhat, d_z, out);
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
  if (n2 < 1 || !std::isgreaterequal(W_star, 0.0) || !std::isgreaterequal(eps_m, 0.0) || !std::isfinite(W_star) ||
      !std::isfinite(eps_m)) {
    throw NetworkInputError("eq18 constants (req~eq18~1): need n2 >= 1, finite W* >= 0, finite eps_m >= 0");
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
