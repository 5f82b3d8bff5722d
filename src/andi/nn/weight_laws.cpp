#include "andi/nn/weight_laws.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "andi/linalg/spectra.hpp"
#include "andi/core/require.hpp"

namespace andi::nn {
namespace {

bool symmetric_positive_definite(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols() || !all_finite(M)) return false;
  if ((M - M.transpose()).norm() > 10.0 * std::numeric_limits<double>::epsilon() * M.norm()) return false;
  return linalg::cholesky_succeeds(M);
}

// -Gamma M into `out` for a square gain Gamma (eq13's sign, exact). Table 1's gains are diagonal
// (gamma I), so the product is a row scaling there: the same numbers as the dense product, whose
// other terms are exact zeros, at a tenth of its cost for the (n1+1) x (n1+1) Gamma_v.
void minus_gain_times(const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& M, Eigen::MatrixXd& out) {
  // Are the off-diagonal entries all exactly zero? In column-major storage they are n - 1 runs of
  // n entries, each run between two diagonal entries. An entry is +0 or -0 exactly when its bits
  // without the sign bit are zero: one OR over the runs, integer work with no chain of rounded
  // additions (a NaN or any other value leaves bits set, and the dense product follows).
  const Eigen::Index n = Gamma.rows();
  std::uint64_t magnitude_bits = 0;
  for (Eigen::Index run = 0; run + 1 < n; ++run) {
    const double* entry = Gamma.data() + 1 + run * (n + 1);
    for (Eigen::Index i = 0; i < n; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, entry + i, sizeof bits);
      magnitude_bits |= bits << 1;
    }
  }
  if (magnitude_bits != 0) {
    out.noalias() = -(Gamma * M);
    return;
  }
  out.noalias() = -(Gamma.diagonal().asDiagonal() * M);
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

Eigen::RowVectorXd training_signal(const Eigen::VectorXd& E_hat, const Eigen::MatrixXd& P, const Eigen::MatrixXd& B) {
  TrainingSignal out;
  training_signal_into(E_hat, P, B, out);
  return out.r;
}

// [impl->dsn~eq13-observer-error~1]
// [impl->dsn~eq13-lyapunov-matrix~1]
// [impl->dsn~frame-no-heap~1]
void training_signal_into(const Eigen::VectorXd& E_hat, const Eigen::MatrixXd& P, const Eigen::MatrixXd& B,
                          TrainingSignal& out) {
  if (P.rows() != E_hat.size() || P.cols() != E_hat.size() || B.rows() != E_hat.size()) {
    throw NetworkInputError("training signal (req~eq13~1): Ehat has " + std::to_string(E_hat.size()) +
                            " entries, P is " + std::to_string(P.rows()) + "x" + std::to_string(P.cols()) + ", B has " +
                            std::to_string(B.rows()) + " rows");
  }
  out.E_hat_P.noalias() = E_hat.transpose() * P;
  out.r.noalias() = out.E_hat_P * B;
}

WeightRates weight_rates(const Eigen::VectorXd& mu, const NetworkEvaluation& at, const Eigen::RowVectorXd& r,
                         const ShlWeights& current, const ShlWeights& initial, const AdaptationGains& gains) {
  WeightLawWorkspace workspace;
  WeightRates rates;
  weight_rates_into(mu, at, r, current, initial, gains, workspace, rates);
  return rates;
}

// [impl->req~eq13~1]
// [impl->dsn~frame-no-heap~1]
void weight_rates_into(const Eigen::VectorXd& mu, const NetworkEvaluation& at, const Eigen::RowVectorXd& r,
                       const ShlWeights& current, const ShlWeights& initial, const AdaptationGains& gains,
                       WeightLawWorkspace& ws, WeightRates& rates) {
  if (r.size() != current.W.cols() || mu.size() != current.V.rows() || initial.V.rows() != current.V.rows() ||
      initial.V.cols() != current.V.cols() || initial.W.rows() != current.W.rows() ||
      initial.W.cols() != current.W.cols() || gains.Gamma_v.rows() != current.V.rows() ||
      gains.Gamma_w.rows() != current.W.rows()) {
    throw NetworkInputError("weight law (req~eq13~1): sizes of mu, r, weights, initial guesses and gains disagree");
  }
  const Eigen::MatrixXd& sigma_prime = at.hidden.sigma_prime;
  // mu r W^T sigma': (n1+1)x1 * 1xn3 * n3x(n2+1) * (n2+1)xn2, the row r W^T sigma' first
  ws.r_W.noalias() = r * current.W.transpose();
  ws.r_W_sigma_prime.noalias() = ws.r_W * sigma_prime;
  ws.V_bracket.noalias() = mu * ws.r_W_sigma_prime;
  ws.V_bracket += gains.kappa_v * (current.V - initial.V);
  // (sigma - sigma' V^T mu) r: (n2+1)x1 * 1xn3
  ws.sigma_term.noalias() = at.hidden.sigma_bar - sigma_prime * at.hidden.z;
  ws.W_bracket.noalias() = ws.sigma_term * r;
  ws.W_bracket += gains.kappa_w * (current.W - initial.W);
  minus_gain_times(gains.Gamma_v, ws.V_bracket, rates.V_dot);
  minus_gain_times(gains.Gamma_w, ws.W_bracket, rates.W_dot);
}

ShlWeights euler_step(const ShlWeights& current, const WeightRates& rates, double T) {
  ShlWeights next = current;
  euler_step_in_place(next, rates, T);
  return next;
}

// [impl->dsn~eq13-discrete-update~1]
void euler_step_in_place(ShlWeights& weights, const WeightRates& rates, double T) {
  if (!std::isgreater(T, 0.0) || !std::isfinite(T)) {
    throw NetworkInputError("weight update (dsn~eq13-discrete-update~1): step T = " + std::to_string(T) +
                            " s must be positive");
  }
  if (rates.V_dot.rows() != weights.V.rows() || rates.V_dot.cols() != weights.V.cols() ||
      rates.W_dot.rows() != weights.W.rows() || rates.W_dot.cols() != weights.W.cols()) {
    throw NetworkInputError("weight update (dsn~eq13-discrete-update~1): the rates' sizes differ from the weights'");
  }
  weights.V += T * rates.V_dot;
  weights.W += T * rates.W_dot;
}

}  // namespace andi::nn
