#include "andi/nn/weight_laws.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "andi/linalg/spectra.hpp"

namespace andi::nn {
namespace {

bool symmetric_positive_definite(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols() || !all_finite(M)) return false;
  if ((M - M.transpose()).norm() > 10.0 * std::numeric_limits<double>::epsilon() * M.norm()) return false;
  return linalg::cholesky_succeeds(M);
}

// Gamma M for a square gain Gamma. Table 1's gains are diagonal (gamma I), so the product is a
// row scaling there: the same numbers as the dense product, whose other terms are exact zeros,
// at a tenth of its cost for the (n1+1) x (n1+1) Gamma_v.
Eigen::MatrixXd gain_times(const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& M) {
  const Eigen::Index n = Gamma.rows();
  for (Eigen::Index j = 0; j < n; ++j) {  // off-diagonal entries all exactly zero? (vectorised sums)
    if (Gamma.col(j).head(j).cwiseAbs().sum() != 0.0 || Gamma.col(j).tail(n - 1 - j).cwiseAbs().sum() != 0.0) {
      return Gamma * M;
    }
  }
  return Gamma.diagonal().asDiagonal() * M;
}

}  // namespace

AdaptationGains AdaptationGains::scalar(Eigen::Index n1, Eigen::Index n2, double gamma_v, double gamma_w,
                                        double kappa_v, double kappa_w) {
  return {gamma_v * Eigen::MatrixXd::Identity(n1 + 1, n1 + 1), gamma_w * Eigen::MatrixXd::Identity(n2 + 1, n2 + 1),
          kappa_v, kappa_w};
}

// [impl->dsn~eq13-adaptation-gain-shape~1]
void validate(const AdaptationGains& gains, const ShlWeights& weights) {
  if (gains.Gamma_v.rows() != weights.V.rows() || !symmetric_positive_definite(gains.Gamma_v)) {
    throw NetworkInputError("weight law (req~eq13~1): Gamma_v must be symmetric positive definite of size n1 + 1 = " +
                            std::to_string(weights.V.rows()));
  }
  if (gains.Gamma_w.rows() != weights.W.rows() || !symmetric_positive_definite(gains.Gamma_w)) {
    throw NetworkInputError("weight law (req~eq13~1): Gamma_w must be symmetric positive definite of size n2 + 1 = " +
                            std::to_string(weights.W.rows()));
  }
  if (!(std::isgreater(gains.kappa_v, 0.0) && std::isfinite(gains.kappa_v)) ||
      !(std::isgreater(gains.kappa_w, 0.0) && std::isfinite(gains.kappa_w))) {
    throw NetworkInputError("weight law (req~eq13~1): kappa_v = " + std::to_string(gains.kappa_v) +
                            " and kappa_w = " + std::to_string(gains.kappa_w) + " must be positive");
  }
}

// [impl->dsn~eq13-observer-error~1]
// [impl->dsn~eq13-lyapunov-matrix~1]
Eigen::RowVectorXd training_signal(const Eigen::VectorXd& E_hat, const Eigen::MatrixXd& P, const Eigen::MatrixXd& B) {
  if (P.rows() != E_hat.size() || P.cols() != E_hat.size() || B.rows() != E_hat.size()) {
    throw NetworkInputError("training signal (req~eq13~1): Ehat has " + std::to_string(E_hat.size()) +
                            " entries, P is " + std::to_string(P.rows()) + "x" + std::to_string(P.cols()) +
                            ", B has " + std::to_string(B.rows()) + " rows");
  }
  return E_hat.transpose() * P * B;
}

// [impl->req~eq13~1]
WeightRates weight_rates(const Eigen::VectorXd& mu, const NetworkEvaluation& at, const Eigen::RowVectorXd& r,
                         const ShlWeights& current, const ShlWeights& initial, const AdaptationGains& gains) {
  if (r.size() != current.W.cols() || mu.size() != current.V.rows() || initial.V.rows() != current.V.rows() ||
      initial.V.cols() != current.V.cols() || initial.W.rows() != current.W.rows() ||
      initial.W.cols() != current.W.cols() || gains.Gamma_v.rows() != current.V.rows() ||
      gains.Gamma_w.rows() != current.W.rows()) {
    throw NetworkInputError("weight law (req~eq13~1): sizes of mu, r, weights, initial guesses and gains disagree");
  }
  const Eigen::MatrixXd& sigma_prime = at.hidden.sigma_prime;
  // mu r W^T sigma': (n1+1)x1 * 1xn3 * n3x(n2+1) * (n2+1)xn2
  const Eigen::RowVectorXd r_W_sigma_prime = r * current.W.transpose() * sigma_prime;
  const Eigen::MatrixXd V_bracket = mu * r_W_sigma_prime + gains.kappa_v * (current.V - initial.V);
  // (sigma - sigma' V^T mu) r: (n2+1)x1 * 1xn3
  const Eigen::VectorXd sigma_term = at.hidden.sigma_bar - sigma_prime * at.hidden.z;
  const Eigen::MatrixXd W_bracket = sigma_term * r + gains.kappa_w * (current.W - initial.W);
  return {-gain_times(gains.Gamma_v, V_bracket), -gain_times(gains.Gamma_w, W_bracket)};
}

// [impl->dsn~eq13-discrete-update~1]
ShlWeights euler_step(const ShlWeights& current, const WeightRates& rates, double T) {
  if (!std::isgreater(T, 0.0) || !std::isfinite(T)) {
    throw NetworkInputError("weight update (dsn~eq13-discrete-update~1): step T = " + std::to_string(T) +
                            " s must be positive");
  }
  return {current.V + T * rates.V_dot, current.W + T * rates.W_dot};
}

}  // namespace andi::nn
