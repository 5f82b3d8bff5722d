#pragma once
// The NN approximation error of Section III for given ideal weights (V, W) and estimates
// (Vhat, What): its Taylor form with residual w (eq15), the weight-error norm (eq17) and the
// two bounds the proof uses (eq16, eq18), each side evaluated separately so that a check can
// compare them.
#include <Eigen/Dense>

#include "andi/nn/shl_network.hpp"

namespace andi::nn {

// eq15 at one input mu (epsilon, the ideal network's own error, is not part of it):
//   exact      = W^T sigmabar(V^T mu) - What^T sigmabar(Vhat^T mu)
//   linear     = Wtilde^T (sigmahat - sigmahat' Vhat^T mu) + What^T sigmahat' Vtilde^T mu
//   residual_w = -Wtilde^T sigmahat' V^T mu - W^T [sigmabar(V^T mu) - sigmahat - sigmahat' Vtilde^T mu]
// so that exact = linear - residual_w (dsn~eq15-residual-definition~1).
struct TaylorExpansion {
  Eigen::VectorXd exact;
  Eigen::VectorXd linear;
  Eigen::VectorXd residual_w;
};
TaylorExpansion taylor_expansion(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                                 const ShlWeights& estimate, const Eigen::VectorXd& mu);

// Exact first derivatives of eq15's terms with respect to the input mu and the weight errors
// Wtilde = W - What, Vtilde = V - Vhat, the ideal weights (W, V) held fixed: for a weight vector g
// (n3 entries), the gradients of g^T exact and of g^T residual_w (reverse mode: one pass gives
// the whole gradient of a scalar built from them, e.g. ||w||^2 with g = 2 w). By the chain rule
// through eq10-eq12 with zhat = Vhat^T mu, z = V^T mu and, per hidden neuron j (c = W g, e = Wtilde g,
// chat = What g, rows j of the non-bias units):
//   exact:      d/dWtilde = sigmahat g^T,  d/dzhat_j = -chat_j sigma'(zhat_j),  d/dz_j = c_j sigma'(z_j);
//   residual_w: d/dWtilde = -(sigmahat' z) g^T,
//               d/dzhat_j = sigma''(zhat_j) (c_j (z_j - zhat_j) - e_j z_j)  (the first-order terms
//               cancel: w is the Taylor remainder), d/dz_j = chat_j sigma'(zhat_j) - c_j sigma'(z_j);
// then d/dVtilde = -mu (d/dzhat)^T and d/dmu = V d/dz + Vhat d/dzhat.
struct TaylorGradient {
  Eigen::VectorXd mu;       // n1+1 entries (the bias entry included; mu_0 = 1 is no variable)
  Eigen::MatrixXd W_tilde;  // (n2+1) x n3
  Eigen::MatrixXd V_tilde;  // (n1+1) x n2
};
TaylorGradient exact_gradient(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                              const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& g);
TaylorGradient residual_gradient(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                                 const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& g);

// eq17: Ztilde = blockdiag(Wtilde, Vtilde), (n2+1 + n1+1) x (n3 + n2), and its Frobenius norm
// sqrt(||Wtilde||_F^2 + ||Vtilde||_F^2) computed without forming it.
Eigen::MatrixXd weight_error_block(const Eigen::MatrixXd& W_tilde, const Eigen::MatrixXd& V_tilde);
double weight_error_norm(const Eigen::MatrixXd& W_tilde, const Eigen::MatrixXd& V_tilde);

// The constants of eq16 (dsn~eq16-gamma-constants~1) from bounds on the ideal weights
// (||V||_F <= V*, ||W||_F <= W*), the inputs (||mu|| <= mu_max, bias included), the largest
// activation potential and the ideal network's error (||epsilon|| <= eps_m).
struct ResidualBoundInputs {
  double a_max = 0.0;
  double mu_max = 0.0;
  double V_star = 0.0;
  double W_star = 0.0;
  double eps_m = 0.0;
  Eigen::Index n2 = 0;
};
struct ResidualBoundConstants {
  double gamma1 = 0.0;  // gamma1 = a_max/4 * mu_max * sqrt(V*^2 + W*^2)
  double gamma2 = 0.0;  // gamma2 = eps_m + sqrt(n2) W*
};
ResidualBoundConstants residual_bound_constants(const ResidualBoundInputs& in);

// eq18's constants: alpha1 = sqrt(n2+1), alpha2 = 2 sqrt(n2+1) W* + eps_m, and the tighter
// alpha2' = sqrt(n2) W* + eps_m reported beside them (dsn~eq18-bound-derivation~1).
struct ApproximationBoundConstants {
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double alpha2_tight = 0.0;
};
ApproximationBoundConstants approximation_bound_constants(Eigen::Index n2, double W_star, double eps_m);

// Both sides of an inequality "lhs <= rhs".
struct BoundSides {
  double lhs = 0.0;
  double rhs = 0.0;
  bool holds() const { return lhs <= rhs; }
};

// eq16 at one input: lhs = ||epsilon - w||, rhs = gamma1 ||Ztilde||_F + gamma2.
BoundSides residual_bound(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                          const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& epsilon,
                          const ResidualBoundConstants& constants);

// eq18 at one input: lhs = ||W^T sigmabar(V^T mu) - What^T sigmabar(Vhat^T mu) + epsilon||,
// rhs = alpha1 ||Ztilde||_F + alpha2.
BoundSides approximation_bound(const Eigen::VectorXd& activation_potentials, const ShlWeights& ideal,
                               const ShlWeights& estimate, const Eigen::VectorXd& mu, const Eigen::VectorXd& epsilon,
                               const ApproximationBoundConstants& constants);

}  // namespace andi::nn
