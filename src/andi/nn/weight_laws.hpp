#pragma once
// The weight adaptation laws of eq13 with sigma-modification, and their discrete step at the
// controller rate (dsn~eq13-discrete-update~1).
#include <Eigen/Dense>

#include "andi/nn/shl_network.hpp"

namespace andi::nn {

// Gamma_v ((n1+1) square), Gamma_w ((n2+1) square), symmetric positive definite, multiplying
// from the left; kappa_v, kappa_w > 0 (dsn~eq13-adaptation-gain-shape~1).
struct AdaptationGains {
  Eigen::MatrixXd Gamma_v;
  Eigen::MatrixXd Gamma_w;
  double kappa_v = 0.0;
  double kappa_w = 0.0;

  // Table 1's form: scalar gains times the identity.
  static AdaptationGains scalar(Eigen::Index n1, Eigen::Index n2, double gamma_v, double gamma_w, double kappa_v,
                                double kappa_w);
};

// The adaptive element of a controller: the network (activation potentials and the initial
// guesses V0, W0 of eq13) and its gains; `enabled = false` gives nu_ad = 0 and frozen weights
// (the non-adaptive runs).
struct AdaptiveElement {
  Eigen::VectorXd activation_potentials;
  ShlWeights initial;
  AdaptationGains gains;
  bool enabled = true;
};

// Throws NetworkInputError when the gains do not fit the network or are not SPD / positive.
void validate(const AdaptationGains& gains, const ShlWeights& weights);

// The training signal of eq13 in output feedback: r = Ehat^T P B, a 1 x n3 row, with Ehat the
// observer state (eq33), P the solution of eq32 and B the input matrix of eq20/eq31
// (dsn~eq13-observer-error~1, dsn~eq13-lyapunov-matrix~1).
Eigen::RowVectorXd training_signal(const Eigen::VectorXd& E_hat, const Eigen::MatrixXd& P, const Eigen::MatrixXd& B);
// The same into `out`, with its intermediate row Ehat^T P: no heap once both have their sizes
// (dsn~frame-no-heap~1).
struct TrainingSignal {
  Eigen::RowVectorXd E_hat_P;  // Ehat^T P
  Eigen::RowVectorXd r;        // Ehat^T P B
};
void training_signal_into(const Eigen::VectorXd& E_hat, const Eigen::MatrixXd& P, const Eigen::MatrixXd& B,
                          TrainingSignal& out);

struct WeightRates {
  Eigen::MatrixXd V_dot;
  Eigen::MatrixXd W_dot;
};

// eq13:
//   V_dot = -Gamma_v [ mu r W^T sigma' + kappa_v (V - V0) ]
//   W_dot = -Gamma_w [ (sigma - sigma' V^T mu) r + kappa_w (W - W0) ]
// evaluated at the current estimates, with `at` the network evaluated there at mu.
WeightRates weight_rates(const Eigen::VectorXd& mu, const NetworkEvaluation& at, const Eigen::RowVectorXd& r,
                         const ShlWeights& current, const ShlWeights& initial, const AdaptationGains& gains);

// The intermediate terms of eq13, kept from frame to frame by the caller of weight_rates_into.
struct WeightLawWorkspace {
  Eigen::RowVectorXd r_W, r_W_sigma_prime;  // r W^T, r W^T sigma'
  Eigen::VectorXd sigma_term;               // sigma - sigma' V^T mu
  Eigen::MatrixXd V_bracket, W_bracket;     // the brackets of eq13
};
// weight_rates into `rates`, the same numbers bit for bit; no heap once the workspace and the
// rates have the network's sizes (dsn~frame-no-heap~1).
void weight_rates_into(const Eigen::VectorXd& mu, const NetworkEvaluation& at, const Eigen::RowVectorXd& r,
                       const ShlWeights& current, const ShlWeights& initial, const AdaptationGains& gains,
                       WeightLawWorkspace& workspace, WeightRates& rates);

// One controller frame of length T seconds: forward Euler from the old weights,
// V_{k+1} = V_k + T V_dot_k and W_{k+1} = W_k + T W_dot_k.
ShlWeights euler_step(const ShlWeights& current, const WeightRates& rates, double T);
// The same step on `weights` in place (no heap).
void euler_step_in_place(ShlWeights& weights, const WeightRates& rates, double T);

}  // namespace andi::nn
