#pragma once
// The two sides of each step of the Appendix (spec/a-proof.md), written out as the spec items
// state them, printed and corrected, independently of src/andi/stability/ (which provides eqA3,
// the eqA7 constants and the radii that these checks test). Shared by the sample-based checks
// and the benchmark-trajectory checks of this folder.
#include <cstdint>
#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "andi/design/control_law.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/stability/theorem1.hpp"

namespace andi::proof {

// The seed the sampled checks derive their cases from (RapidCheck's too: ANDI_RC_PARAMS).
inline constexpr std::uint64_t kSeed = 20080601;

// dsn~eqA1-proof-check-instance~1: a design and network sizes with P, Ptilde and M.
struct Instance {
  design::ReferenceModel model;
  design::MatchingGains gains;
  design::ObserverDesign observer;
  Eigen::MatrixXd Q, Q_tilde, P, P_tilde, B;
  nn::AdaptationGains adaptation;
  Eigen::Index n1 = 0, n2 = 0;
  double d_m = 0.0;
  double norm_K_e = 0.0;
  Eigen::MatrixXd M;

  stability::ErrorDynamics dynamics() const { return {model.A_M, observer.A_tilde, B, gains.K_e, P, P_tilde}; }
  stability::LyapunovWeights weights() const {
    return stability::lyapunov_weights(P, P_tilde, adaptation.Gamma_w, adaptation.Gamma_v);
  }
};

inline Instance make_instance(design::ReferenceModel model, const Eigen::MatrixXd& Q, double k_obs,
                              const Eigen::MatrixXd& Q_tilde, Eigen::Index n1, Eigen::Index n2, double gamma,
                              double kappa, double d_m) {
  design::MatchingGains gains = design::matching_gains(model);
  design::ObserverDesign observer = design::observer_design(model, k_obs);
  Instance in{std::move(model),
              std::move(gains),
              std::move(observer),
              Q,
              Q_tilde,
              {},
              {},
              {},
              nn::AdaptationGains::scalar(n1, n2, gamma, gamma, kappa, kappa),
              n1,
              n2,
              d_m,
              0.0,
              {}};
  in.P = design::reference_lyapunov_matrix(in.model, Q);
  in.P_tilde = design::observer_lyapunov_matrix(in.model, in.observer, Q_tilde);
  in.B = design::integrator_chain(in.model.r).B;
  in.norm_K_e = linalg::spectral_norm(in.gains.K_e);
  in.M = stability::quadratic_form_matrix(in.weights(), in.B.cols(), n2);
  return in;
}

// The benchmark design of dsn~wing-rock-scenario~1 as dsn~eqA1-proof-check-instance~1 takes it:
// omega_n = 2, zeta = 1, Q of eq74 (diag(32, 8)), k_obs = 40, Qtilde = q_tilde I, n1 = 2, n2 = 10,
// Gamma = 5 I, kappa = 0.1, and a disturbance bound d_m.
inline Instance benchmark_instance(double q_tilde = 1.0, double d_m = 0.5) {
  return make_instance(design::reference_model({design::ChannelModel::second_order(2.0, 1.0)}),
                       design::second_order_lyapunov_weight(2.0, 1.0), 40.0, q_tilde * Eigen::MatrixXd::Identity(2, 2),
                       2, 10, 5.0, 0.1, d_m);
}

// A first-order channel (r = 1, like the F-15 roll channel) on which the quadratic-form radius
// lambda_H exists: A_M = -1, Q = 0.02 (P = 0.01), k_obs = 10 (Ptilde = 0.05 with Qtilde = 1),
// n1 = 1, n2 = 4, Gamma = 1, kappa = 1, d_m = 0.1.
inline Instance first_order_instance() {
  return make_instance(design::reference_model({design::ChannelModel::first_order(1.0)}),
                       Eigen::MatrixXd::Constant(1, 1, 0.02), 10.0, Eigen::MatrixXd::Identity(1, 1), 1, 4, 1.0, 1.0,
                       0.1);
}

// Spectral norm.
inline double norm2(const Eigen::MatrixXd& A) { return A.cols() == 1 ? A.norm() : linalg::spectral_norm(A); }

// dsn~eqA1-proof-check-instance~1's pass criteria.
inline bool equal_within(double lhs, double rhs, double rel = 1e-10) {
  return std::abs(lhs - rhs) <= rel * (std::abs(lhs) + std::abs(rhs) + 1.0);
}
inline bool below_within(double lhs, double rhs, double rel = 1e-10) {
  return lhs <= rhs + rel * (std::abs(lhs) + std::abs(rhs) + 1.0);
}

// What one sample gives: the norms, the NN error terms, and the constants that bound the sample
// (alpha1 = sqrt(n2+1), alpha2 = max(0, ||Delta - nu_ad|| - alpha1 z), gamma1 as given,
// gamma2 = max(0, ||eps - w|| - gamma1 z), k_em = ||K_e||).
struct SampleQuantities {
  double e = 0.0, e_tilde = 0.0, z = 0.0, z_w = 0.0, z_v = 0.0;
  Eigen::VectorXd E_tilde;
  Eigen::VectorXd y_l;           // linear part of eq15
  Eigen::VectorXd w;             // eq15's residual
  Eigen::VectorXd approx_error;  // Delta - nu_ad = exact + eps
  double W_W0_sq = 0.0, V_V0_sq = 0.0;
  stability::TheoremConstants k;
};

inline SampleQuantities evaluate_sample(const Instance& in, const stability::ClosedLoopSample& s, double gamma1) {
  SampleQuantities q;
  const nn::TaylorExpansion t = nn::taylor_expansion(s.activation_potentials, s.ideal, s.estimate, s.mu);
  q.E_tilde = s.E - s.E_hat;
  q.e = s.E.norm();
  q.e_tilde = q.E_tilde.norm();
  q.z_w = (s.ideal.W - s.estimate.W).norm();
  q.z_v = (s.ideal.V - s.estimate.V).norm();
  q.z = nn::weight_error_norm(s.ideal.W - s.estimate.W, s.ideal.V - s.estimate.V);
  q.y_l = t.linear;
  q.w = t.residual_w;
  q.approx_error = t.exact + s.epsilon;
  q.W_W0_sq = (s.ideal.W - s.initial.W).squaredNorm();
  q.V_V0_sq = (s.ideal.V - s.initial.V).squaredNorm();
  stability::TheoremConstants& k = q.k;
  k.b = norm2(in.P * in.B);
  k.b_tilde = norm2(in.P_tilde * in.B);
  k.p_a = std::max(k.b, k.b_tilde);
  k.k_em = in.norm_K_e;
  k.kappa_v = in.adaptation.kappa_v;
  k.kappa_w = in.adaptation.kappa_w;
  k.kappa_a = std::min(k.kappa_v, k.kappa_w);
  k.lambda_min_Q = linalg::symmetric_eigenvalues(in.Q).minCoeff();
  k.lambda_min_Q_tilde = linalg::symmetric_eigenvalues(in.Q_tilde).minCoeff();
  k.alpha1 = std::sqrt(static_cast<double>(in.n2 + 1));
  k.alpha2 = std::max(0.0, q.approx_error.norm() - k.alpha1 * q.z);
  k.gamma1 = gamma1;
  k.gamma2 = std::max(0.0, (s.epsilon - q.w).norm() - gamma1 * q.z);
  k.d_m = in.d_m;
  k.K0 = k.kappa_w * q.W_W0_sq + k.kappa_v * q.V_V0_sq;
  return q;
}

// The sigma-modification and eigenvalue part shared by the eqA4 forms.
inline double eqA4_common(const Instance& in, const stability::ClosedLoopSample& s, const SampleQuantities& q) {
  const Eigen::MatrixXd PB = in.P * in.B, PtB = in.P_tilde * in.B;
  const Eigen::RowVectorXd row = s.E.transpose() * PB + q.E_tilde.transpose() * PtB;
  const stability::TheoremConstants& k = q.k;
  return -k.lambda_min_Q * q.e * q.e - k.lambda_min_Q_tilde * q.e_tilde * q.e_tilde -
         2.0 * (q.E_tilde.transpose() * (PB + PtB)).dot(q.approx_error) + 2.0 * row.dot(in.gains.K_e * q.E_tilde) -
         k.kappa_w * q.z_w * q.z_w + k.kappa_w * q.W_W0_sq - k.kappa_v * q.z_v * q.z_v + k.kappa_v * q.V_V0_sq;
}

// req~eqA4~1, corrected: ... + 2 (Et - E)^T P B (eps - w) - 2 (E^T P B + Et^T Pt B) d + ...
inline double eqA4_corrected(const Instance& in, const stability::ClosedLoopSample& s, const SampleQuantities& q) {
  const Eigen::MatrixXd PB = in.P * in.B, PtB = in.P_tilde * in.B;
  const Eigen::RowVectorXd row = s.E.transpose() * PB + q.E_tilde.transpose() * PtB;
  return eqA4_common(in, s, q) + 2.0 * ((q.E_tilde - s.E).transpose() * PB).dot(s.epsilon - q.w) - 2.0 * row.dot(s.d);
}

// req~eqA4~1 as printed: ... + 2 (Et - E)^T P B (eps - w + d) + ...
inline double eqA4_printed(const Instance& in, const stability::ClosedLoopSample& s, const SampleQuantities& q) {
  const Eigen::MatrixXd PB = in.P * in.B;
  return eqA4_common(in, s, q) + 2.0 * ((q.E_tilde - s.E).transpose() * PB).dot(s.epsilon - q.w + s.d);
}

// The scalar arguments of eqA6: e, et, ||Wt||_F, ||Vt||_F and the two target distances squared.
struct ScalarPoint {
  double e = 0.0, e_tilde = 0.0, z_w = 0.0, z_v = 0.0;
  double z() const { return std::sqrt(z_w * z_w + z_v * z_v); }
};

// req~eqA6~1, corrected: the disturbance with (b e + bt et) d_m.
inline double eqA6_corrected(const stability::TheoremConstants& k, const ScalarPoint& x, double W_W0_sq,
                             double V_V0_sq) {
  const double e = x.e, et = x.e_tilde, z = x.z();
  return -k.lambda_min_Q * e * e - k.lambda_min_Q_tilde * et * et +
         2.0 * et * (k.b + k.b_tilde) * (k.alpha1 * z + k.alpha2) + 2.0 * (et + e) * k.b * (k.gamma1 * z + k.gamma2) +
         2.0 * (k.b * e + k.b_tilde * et) * k.d_m + 2.0 * k.k_em * (k.b * e + k.b_tilde * et) * et -
         k.kappa_w * x.z_w * x.z_w + k.kappa_w * W_W0_sq - k.kappa_v * x.z_v * x.z_v + k.kappa_v * V_V0_sq;
}

// req~eqA6~1 as printed: 2 (et + e) ||PB|| (gamma1 z + gamma2 + d_m).
inline double eqA6_printed(const stability::TheoremConstants& k, const ScalarPoint& x, double W_W0_sq, double V_V0_sq) {
  const double e = x.e, et = x.e_tilde, z = x.z();
  return -k.lambda_min_Q * e * e - k.lambda_min_Q_tilde * et * et +
         2.0 * et * (k.b + k.b_tilde) * (k.alpha1 * z + k.alpha2) +
         2.0 * (et + e) * k.b * (k.gamma1 * z + k.gamma2 + k.d_m) + 2.0 * k.k_em * (k.b * e + k.b_tilde * et) * et -
         k.kappa_w * x.z_w * x.z_w + k.kappa_w * W_W0_sq - k.kappa_v * x.z_v * x.z_v + k.kappa_v * V_V0_sq;
}

// The sum of the magnitudes of eqA6's terms: the scale of its rounding error.
inline double eqA6_magnitude(const stability::TheoremConstants& k, const ScalarPoint& x, double W_W0_sq,
                             double V_V0_sq) {
  const double e = x.e, et = x.e_tilde, z = x.z();
  return k.lambda_min_Q * e * e + k.lambda_min_Q_tilde * et * et +
         2.0 * et * (k.b + k.b_tilde) * (k.alpha1 * z + k.alpha2) +
         2.0 * (et + e) * k.b * (k.gamma1 * z + k.gamma2 + k.d_m) + 2.0 * (k.b * e + k.b_tilde * et) * k.d_m +
         2.0 * k.k_em * (k.b * e + k.b_tilde * et) * et + k.kappa_w * (x.z_w * x.z_w + W_W0_sq) +
         k.kappa_v * (x.z_v * x.z_v + V_V0_sq);
}

// eqA6 with the worst split of z^2 between Wt and Vt (-kappa_a z^2) as -x^T H x + g^T x + K0,
// x = (e, et, z): the H of dsn~eq45-completion-of-squares~1, written out again here.
struct QuadraticInX {
  Eigen::Matrix3d G;  // f(x) = -x^T G x + a^T x + k
  Eigen::Vector3d a;
  double k = 0.0;
  double operator()(const Eigen::Vector3d& x) const { return -x.dot(G * x) + a.dot(x) + k; }
};
inline QuadraticInX eqA6_quadratic(const stability::TheoremConstants& k, bool printed) {
  QuadraticInX f;
  const double c12 = k.k_em * k.b, c13 = k.gamma1 * k.b, c23 = (k.b + k.b_tilde) * k.alpha1 + k.gamma1 * k.b;
  f.G << k.lambda_min_Q, -c12, -c13, -c12, k.lambda_min_Q_tilde - 2.0 * k.k_em * k.b_tilde, -c23, -c13, -c23, k.kappa_a;
  const double dist_e = 2.0 * k.b * k.d_m, dist_et = printed ? 2.0 * k.b * k.d_m : 2.0 * k.b_tilde * k.d_m;
  f.a << 2.0 * k.b * k.gamma2 + dist_e, 2.0 * (k.b + k.b_tilde) * k.alpha2 + 2.0 * k.b * k.gamma2 + dist_et, 0.0;
  f.k = k.K0;
  return f;
}

// eqA6 - eqA7 for eqA7's constants.
inline QuadraticInX step_gap(const QuadraticInX& eqA6, const stability::CompletionOfSquares& c) {
  QuadraticInX d = eqA6;
  d.G(0, 0) -= c.Lambda1_sq;
  d.G(1, 1) -= c.Lambda2_sq;
  d.G(2, 2) -= c.Lambda3_sq;
  d.k -= c.c0;
  return d;
}

// The maximum of f(x) = -x^T G x + a^T x + k over x >= 0 in closed form. G here is a Z-matrix
// (off-diagonal entries <= 0): if lambda_min(G) < 0 its eigenvector can be taken >= 0
// (Perron-Frobenius on c I - G) and f is unbounded above along it; otherwise f is concave and
// its maximum is the best stationary point of a face {x_i = 0, i not in S} with x_S >= 0.
struct OrthantMax {
  bool unbounded = false;
  double value = 0.0;
  Eigen::Vector3d argmax = Eigen::Vector3d::Zero();
};
inline OrthantMax max_over_orthant(const QuadraticInX& f) {
  OrthantMax out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(f.G);
  if (eig.eigenvalues()(0) < 0.0) {
    out.unbounded = true;
    out.value = std::numeric_limits<double>::infinity();
    out.argmax = eig.eigenvectors().col(0).cwiseAbs();
    return out;
  }
  out.value = f.k;
  for (int mask = 1; mask < 8; ++mask) {
    int idx[3], n = 0;
    for (int i = 0; i < 3; ++i) {
      if (mask & (1 << i)) idx[n++] = i;
    }
    Eigen::MatrixXd Gs(n, n);
    Eigen::VectorXd as(n);
    for (int i = 0; i < n; ++i) {
      as(i) = f.a(idx[i]);
      for (int j = 0; j < n; ++j) Gs(i, j) = f.G(idx[i], idx[j]);
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(Gs);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) continue;
    const Eigen::VectorXd xs = ldlt.solve(0.5 * as);
    if ((xs.array() < 0.0).any() || !xs.allFinite()) continue;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) x(idx[i]) = xs(i);
    const double v = f(x);
    if (v > out.value) {
      out.value = v;
      out.argmax = x;
    }
  }
  return out;
}

inline std::string describe(const stability::TheoremConstants& k) {
  std::ostringstream o;
  o.precision(6);
  o << "b = " << k.b << ", b_tilde = " << k.b_tilde << ", k_em = " << k.k_em << ", kappa_a = " << k.kappa_a
    << ", lambda_min(Q) = " << k.lambda_min_Q << ", lambda_min(Qtilde) = " << k.lambda_min_Q_tilde
    << ", alpha1 = " << k.alpha1 << ", alpha2 = " << k.alpha2 << ", gamma1 = " << k.gamma1 << ", gamma2 = " << k.gamma2
    << ", d_m = " << k.d_m << ", K0 = " << k.K0;
  return o.str();
}

}  // namespace andi::proof
