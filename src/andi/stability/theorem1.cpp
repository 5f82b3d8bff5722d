#include "andi/stability/theorem1.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "andi/core/number_text.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/core/require.hpp"

namespace andi::stability {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The contexts of the shape checks (require_shape, core/require.hpp).
constexpr std::string_view kTheorem1Inputs = "Theorem 1 (req~thm1~1)";
constexpr std::string_view kLyapunovWeightsInputs = "the weights of eq38 (req~eq38~1)";

// Induced 2-norm (largest singular value); 0 for an empty matrix.
double induced_norm(const Eigen::MatrixXd& A) {
  if (A.size() == 0) return 0.0;
  if (A.cols() == 1 || A.rows() == 1) return A.norm();
  return linalg::spectral_norm(A);
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  return linalg::symmetric_eigenvalues(S);
}

void require_finite_at_least(double v, double lo, bool strict, const char* name, const char* item) {
  const bool ok = std::isfinite(v) && (strict ? v > lo : v >= lo);
  if (!ok) {
    throw StabilityInputError(std::string(name) + " (" + item + ") = " + six_digits(v) + " must be finite and " +
                              (strict ? "> " : ">= ") + six_digits(lo));
  }
}

// Inverse of a symmetric positive definite gain; StabilityInputError otherwise.
Eigen::MatrixXd spd_inverse(const Eigen::MatrixXd& G, const char* name) {
  if (G.rows() != G.cols() || G.rows() == 0 || !all_finite(G)) {
    throw StabilityInputError(std::string(name) +
                              " (dsn~eq38-quadratic-form~1) must be a finite non-empty square matrix");
  }
  const double asym = (G - G.transpose()).norm();
  if (asym > 1e-12 * std::max(1.0, G.norm())) {
    throw StabilityInputError(std::string(name) +
                              " (dsn~eq38-quadratic-form~1) is not symmetric: ||G - G^T||_F = " + six_digits(asym));
  }
  const Eigen::MatrixXd S = 0.5 * (G + G.transpose());
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  const double lmin = symmetric_eigenvalues(S).minCoeff();
  if (llt.info() != Eigen::Success || !std::isgreater(lmin, 0.0)) {
    throw StabilityInputError(
        std::string(name) + " (dsn~eq38-quadratic-form~1) is not positive definite: lambda_min = " + six_digits(lmin));
  }
  Eigen::MatrixXd inv = llt.solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()));
  return 0.5 * (inv + inv.transpose());
}

Verdict not_evaluable(const std::string& why) { return {Outcome::not_evaluable, kNaN, why}; }

// The rest of an UltimateBound once lambda exists.
void complete_bound(UltimateBound& u, double lambda, const ClassKBounds& chi, double R) {
  u.lambda = lambda;
  u.beta = chi.chi2(lambda);
  u.ultimate_bound = chi.ultimate_bound(lambda);
  u.assumption5 = assumption5(u.lambda, chi, R, "");
  const double alpha = chi.chi1(R);
  u.beta_below_alpha =
      verdict_from_margin(alpha - *u.beta, "alpha = lambda_min(M) R^2 = " + six_digits(alpha) +
                                               ", beta = lambda_max(M) lambda^2 = " + six_digits(*u.beta));
}

}  // namespace

// ---- eq37, eq38, eqA1 ---------------------------------------------------------------------------

// [impl->req~eq37~1]
CompoundError compound_error(const Eigen::VectorXd& E, const Eigen::VectorXd& E_hat, const nn::ShlWeights& ideal,
                             const nn::ShlWeights& estimate) {
  if (E.size() != E_hat.size() || ideal.W.rows() != estimate.W.rows() || ideal.W.cols() != estimate.W.cols() ||
      ideal.V.rows() != estimate.V.rows() || ideal.V.cols() != estimate.V.cols()) {
    throw StabilityInputError(
        "compound error (req~eq37~1): E and Ehat, or ideal weights and estimates, differ in size");
  }
  return {E, E - E_hat, ideal.W - estimate.W, ideal.V - estimate.V};
}

// [impl->req~eq37~1]
// [impl->dsn~eq37-vec-and-norm~1]
Eigen::VectorXd compound_error_vector(const CompoundError& c) {
  const Eigen::Index r = c.E.size();
  if (c.E_tilde.size() != r) {
    throw StabilityInputError("compound error (req~eq37~1): E and Etilde differ in size");
  }
  Eigen::VectorXd zeta(2 * r + c.W_tilde.size() + c.V_tilde.size());
  zeta << c.E, c.E_tilde, c.W_tilde.reshaped(), c.V_tilde.reshaped();  // column-major vec
  return zeta;
}

// [impl->dsn~eq37-vec-and-norm~1]
CompoundError split_compound_error(const Eigen::VectorXd& zeta, Eigen::Index r_t, Eigen::Index n1, Eigen::Index n2,
                                   Eigen::Index n3) {
  const Eigen::Index nw = (n2 + 1) * n3, nv = (n1 + 1) * n2;
  if (r_t < 1 || n1 < 0 || n2 < 1 || n3 < 1 || zeta.size() != 2 * r_t + nw + nv) {
    throw StabilityInputError(
        "compound error (req~eq37~1): zeta has " + std::to_string(zeta.size()) +
        " entries, expected 2 r_t + (n2+1) n3 + (n1+1) n2 = " + std::to_string(2 * r_t + nw + nv));
  }
  CompoundError c;
  c.E = zeta.segment(0, r_t);
  c.E_tilde = zeta.segment(r_t, r_t);
  c.W_tilde = zeta.segment(2 * r_t, nw).reshaped(n2 + 1, n3);
  c.V_tilde = zeta.segment(2 * r_t + nw, nv).reshaped(n1 + 1, n2);
  return c;
}

LyapunovWeights lyapunov_weights(const Eigen::MatrixXd& P, const Eigen::MatrixXd& P_tilde,
                                 const Eigen::MatrixXd& Gamma_w, const Eigen::MatrixXd& Gamma_v) {
  require_shape<StabilityInputError>(P_tilde, P.rows(), P.rows(), kLyapunovWeightsInputs, "Ptilde", "req~eq36~1");
  require_shape<StabilityInputError>(P, P.rows(), P.rows(), kLyapunovWeightsInputs, "P", "req~eq32~1");
  return {P, P_tilde, spd_inverse(Gamma_w, "Gamma_w"), spd_inverse(Gamma_v, "Gamma_v")};
}

// [impl->req~eq38~1]
// [impl->req~eqA1~1]
double lyapunov_function(const CompoundError& c, const LyapunovWeights& w) {
  if (c.E.size() != w.P.rows() || c.E_tilde.size() != w.P_tilde.rows() || c.W_tilde.rows() != w.Gamma_w_inv.rows() ||
      c.V_tilde.rows() != w.Gamma_v_inv.rows()) {
    throw StabilityInputError(
        "Lyapunov function (req~eq38~1): the compound error does not fit P, Ptilde, Gamma_w, Gamma_v");
  }
  return c.E.dot(w.P * c.E) + c.E_tilde.dot(w.P_tilde * c.E_tilde) +
         (c.W_tilde.transpose() * w.Gamma_w_inv * c.W_tilde).trace() +
         (c.V_tilde.transpose() * w.Gamma_v_inv * c.V_tilde).trace();
}

// [impl->dsn~eq38-quadratic-form~1]
// [impl->req~eqA1~1]
Eigen::MatrixXd quadratic_form_matrix(const LyapunovWeights& w, Eigen::Index n3, Eigen::Index n2) {
  if (w.Gamma_w_inv.rows() != n2 + 1 || n3 < 1) {
    throw StabilityInputError("quadratic form (dsn~eq38-quadratic-form~1): Gamma_w is " +
                              std::to_string(w.Gamma_w_inv.rows()) +
                              " square, expected n2 + 1 = " + std::to_string(n2 + 1) + ", n3 = " + std::to_string(n3));
  }
  const Eigen::Index r = w.P.rows(), gw = w.Gamma_w_inv.rows(), gv = w.Gamma_v_inv.rows();
  const Eigen::Index n = 2 * r + gw * n3 + gv * n2;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M.block(0, 0, r, r) = w.P;
  M.block(r, r, r, r) = w.P_tilde;
  Eigen::Index o = 2 * r;
  for (Eigen::Index j = 0; j < n3; ++j, o += gw) M.block(o, o, gw, gw) = w.Gamma_w_inv;
  for (Eigen::Index j = 0; j < n2; ++j, o += gv) M.block(o, o, gv, gv) = w.Gamma_v_inv;
  return M;
}

// [impl->dsn~eq38-quadratic-form~1]
double lyapunov_function(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M) {
  if (M.rows() != zeta.size() || M.cols() != zeta.size()) {
    throw StabilityInputError("Lyapunov function (dsn~eq38-quadratic-form~1): zeta has " + std::to_string(zeta.size()) +
                              " entries, M is " + std::to_string(M.rows()) + " square");
  }
  return zeta.dot(M * zeta);
}

// ---- eq42, eq43 ---------------------------------------------------------------------------------

// [impl->dsn~eq42-argument-swap~1]
double ClassKBounds::chi1_inverse(double v) const { return std::sqrt(std::max(0.0, v) / c1); }

// [impl->req~eq44~1]
double ClassKBounds::ultimate_bound(double s) const { return chi1_inverse(chi2(s)); }

// [impl->req~eq42~1]
// [impl->req~eq43~1]
// [impl->dsn~eq43-class-k-functions~1]
// [impl->dsn~eq40-zeta-and-closed-form~1]
ClassKBounds class_k_bounds(const LyapunovWeights& w) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::MatrixXd* G : {&w.P, &w.P_tilde, &w.Gamma_w_inv, &w.Gamma_v_inv}) {
    const Eigen::VectorXd ev = symmetric_eigenvalues(*G);
    lo = std::min(lo, ev.minCoeff());
    hi = std::max(hi, ev.maxCoeff());
  }
  if (!std::isgreater(lo, 0.0)) {
    throw StabilityInputError("class-K bounds (req~eq43~1): lambda_min(M) = " + six_digits(lo) + " is not positive");
  }
  return {lo, hi};
}

// [impl->req~eq43~1]
ComponentBounds component_bounds(const CompoundError& c, const LyapunovWeights& w) {
  const Eigen::VectorXd p = symmetric_eigenvalues(w.P), pt = symmetric_eigenvalues(w.P_tilde),
                        gw = symmetric_eigenvalues(w.Gamma_w_inv), gv = symmetric_eigenvalues(w.Gamma_v_inv);
  const double e2 = c.E.squaredNorm(), et2 = c.E_tilde.squaredNorm(), w2 = c.W_tilde.squaredNorm(),
               v2 = c.V_tilde.squaredNorm();
  return {p.minCoeff() * e2 + pt.minCoeff() * et2 + gw.minCoeff() * w2 + gv.minCoeff() * v2,
          p.maxCoeff() * e2 + pt.maxCoeff() * et2 + gw.maxCoeff() * w2 + gv.maxCoeff() * v2};
}

// ---- eqA3 ---------------------------------------------------------------------------------------

// [impl->req~eqA3~1]
LyapunovDerivative lyapunov_derivative(const ErrorDynamics& dyn, const nn::AdaptationGains& gains,
                                       const ClosedLoopSample& s) {
  const Eigen::Index r = dyn.A_M.rows(), m = dyn.B.cols();
  if (s.E.size() != r || s.E_hat.size() != r || dyn.P.rows() != r || dyn.P_tilde.rows() != r ||
      dyn.A_tilde.rows() != r || dyn.B.rows() != r || dyn.K_e.rows() != m || dyn.K_e.cols() != r ||
      s.epsilon.size() != m || s.d.size() != m || s.ideal.W.cols() != m || s.initial.W.rows() != s.ideal.W.rows() ||
      s.initial.W.cols() != s.ideal.W.cols() || s.initial.V.rows() != s.ideal.V.rows() ||
      s.initial.V.cols() != s.ideal.V.cols()) {
    throw StabilityInputError("Lyapunov derivative (req~eqA3~1): signals, weights and matrices do not fit together");
  }
  const nn::TaylorExpansion t = nn::taylor_expansion(s.activation_potentials, s.ideal, s.estimate, s.mu);
  const Eigen::VectorXd E_tilde = s.E - s.E_hat;
  const Eigen::MatrixXd PB = dyn.P * dyn.B, PtB = dyn.P_tilde * dyn.B;
  const Eigen::RowVectorXd row = s.E.transpose() * PB + E_tilde.transpose() * PtB;  // E^T P B + Et^T Pt B
  const Eigen::MatrixXd W_tilde = s.ideal.W - s.estimate.W, V_tilde = s.ideal.V - s.estimate.V;

  LyapunovDerivative out;
  out.reference = 2.0 * s.E.dot(dyn.P * (dyn.A_M * s.E));
  out.observer = 2.0 * E_tilde.dot(dyn.P_tilde * (dyn.A_tilde * E_tilde));
  out.weight_cross = -2.0 * (E_tilde.transpose() * (PB + PtB)).dot(t.linear);
  out.residual = -2.0 * row.dot(s.epsilon - t.residual_w + s.d);
  out.feedback = 2.0 * row.dot(dyn.K_e * E_tilde);
  out.sigma_mod_w = 2.0 * gains.kappa_w * (W_tilde.transpose() * (s.estimate.W - s.initial.W)).trace();
  out.sigma_mod_v = 2.0 * gains.kappa_v * (V_tilde.transpose() * (s.estimate.V - s.initial.V)).trace();
  out.total =
      out.reference + out.observer + out.weight_cross + out.residual + out.feedback + out.sigma_mod_w + out.sigma_mod_v;
  return out;
}

// ---- Theorem 1 ----------------------------------------------------------------------------------

void set_linear_design(Theorem1Inputs& in, const design::ReferenceModel& reference, const design::MatchingGains& gains,
                       const design::ObserverDesign& observer) {
  in.A_M = reference.A_M;
  in.B = design::integrator_chain(reference.r).B;
  in.K_e = gains.K_e;
  in.A_tilde = observer.A_tilde;
}

void set_adaptation_gains(Theorem1Inputs& in, const nn::AdaptationGains& gains) {
  in.Gamma_v = gains.Gamma_v;
  in.Gamma_w = gains.Gamma_w;
  in.kappa_v = gains.kappa_v;
  in.kappa_w = gains.kappa_w;
}

Verdict verdict_from_margin(double margin, const std::string& detail) {
  return {margin > 0.0 ? Outcome::holds : Outcome::fails, margin, detail};
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::holds: return "holds";
    case Outcome::fails: return "fails";
    case Outcome::not_evaluable: return "cannot be evaluated";
  }
  return "?";
}

const char* variant_name(CompletionVariant v) { return v == CompletionVariant::printed ? "printed" : "repaired"; }

// [impl->req~eqA7~1]
double CompletionOfSquares::bound(double e, double e_tilde, double z) const {
  return -Lambda1_sq * e * e - Lambda2_sq * e_tilde * e_tilde - Lambda3_sq * z * z + c0;
}

// [impl->req~eq46~1]
// [impl->req~eqA7~1]
// [impl->dsn~eqA7-completion-of-squares~1]
// [impl->dsn~eq45-completion-of-squares~1]
CompletionOfSquares completion_of_squares(const TheoremConstants& k, CompletionVariant variant) {
  CompletionOfSquares c;
  c.variant = variant;
  c.Lambda3_sq = k.kappa_a - 2.0 * k.alpha1 * k.p_a - 2.0 * k.gamma1 * k.b;
  if (variant == CompletionVariant::printed) {
    // eq46 and eq45's numerator as printed.
    const double gamma_term = k.gamma1 * k.b * (1.0 + k.gamma2 + k.d_m);
    c.Lambda1_sq = k.lambda_min_Q - gamma_term - 2.0 * k.p_a * k.k_em;
    c.Lambda2_sq = k.lambda_min_Q_tilde - 2.0 * k.p_a * (k.alpha1 + k.alpha2) - gamma_term - 6.0 * k.p_a * k.k_em;
    c.c0 = 2.0 * k.alpha1 * k.p_a + 2.0 * k.gamma1 * (k.gamma2 + k.d_m) * k.b + k.K0;
  } else {
    // dsn~eqA7-completion-of-squares~1: gamma1 b (the gamma1 z cross terms) plus
    // c = gamma2 b + p_a d_m with weight 1 (constant 2 c), p_a d_m for the disturbance
    // (dsn~eqA4-disturbance-term~1), the constant 2 alpha2 p_a.
    const double c_lin = k.gamma2 * k.b + k.p_a * k.d_m;
    c.Lambda1_sq = k.lambda_min_Q - k.gamma1 * k.b - c_lin - 2.0 * k.p_a * k.k_em;
    c.Lambda2_sq =
        k.lambda_min_Q_tilde - 2.0 * k.p_a * (k.alpha1 + k.alpha2) - k.gamma1 * k.b - c_lin - 6.0 * k.p_a * k.k_em;
    c.c0 = 2.0 * k.alpha2 * k.p_a + 2.0 * c_lin + k.K0;
  }
  return c;
}

// [impl->req~eqA8~1]
std::array<std::optional<double>, 3> eqA8_radii(const CompletionOfSquares& c) {
  std::array<std::optional<double>, 3> out;
  const std::array<double, 3> L{c.Lambda1_sq, c.Lambda2_sq, c.Lambda3_sq};
  for (std::size_t i = 0; i < 3; ++i) {
    if (L[i] > 0.0) out[i] = std::sqrt(c.c0 / L[i]);
  }
  return out;
}

// [impl->dsn~eq45-completion-of-squares~1]
double QuadraticFormBound::bound(double e, double e_tilde, double z) const {
  const Eigen::Vector3d x(e, e_tilde, z);
  return -x.dot(H * x) + g.dot(x) + K0;
}

// [impl->dsn~eq45-completion-of-squares~1]
QuadraticFormBound quadratic_form_bound(const TheoremConstants& k) {
  QuadraticFormBound q;
  const double h12 = -k.k_em * k.b, h13 = -k.gamma1 * k.b, h23 = -(k.b + k.b_tilde) * k.alpha1 - k.gamma1 * k.b;
  q.H << k.lambda_min_Q, h12, h13,                                //
      h12, k.lambda_min_Q_tilde - 2.0 * k.k_em * k.b_tilde, h23,  //
      h13, h23, k.kappa_a;
  q.g << 2.0 * k.b * (k.gamma2 + k.d_m),
      2.0 * (k.b + k.b_tilde) * k.alpha2 + 2.0 * k.b * k.gamma2 + 2.0 * k.b_tilde * k.d_m, 0.0;
  q.K0 = k.K0;
  q.h = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(q.H, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  return q;
}

// [impl->req~eq44~1]
// [impl->req~asm5~1]
// [impl->dsn~asm5-numerical-check~1]
Verdict assumption5(const std::optional<double>& lambda, const ClassKBounds& chi, double R,
                    const std::string& why_not) {
  if (!lambda) return not_evaluable(why_not.empty() ? "lambda does not exist" : why_not);
  const double needed = chi.ultimate_bound(*lambda);
  return verdict_from_margin(R - needed, "R = " + six_digits(R) + " against chi1^-1(chi2(lambda)) = sqrt(" +
                                             six_digits(chi.c2) + " / " + six_digits(chi.c1) + ") * " +
                                             six_digits(*lambda) + " = " + six_digits(needed));
}

// [impl->req~eq45~1]
// [impl->req~eqA9~1]
// [impl->req~eqA10~1]
// [impl->req~eqA11~1]
// [impl->dsn~eq46-positivity~1]
UltimateBound completion_radius(const CompletionOfSquares& c, const ClassKBounds& chi, double R) {
  UltimateBound u;
  u.name = variant_name(c.variant);
  const std::array<double, 3> L{c.Lambda1_sq, c.Lambda2_sq, c.Lambda3_sq};
  std::string failing;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isgreater(L[i], 0.0)) {
      if (!failing.empty()) failing += ", ";
      failing += "Lambda_" + std::to_string(i + 1) + "^2 = " + six_digits(L[i]) + " <= 0";
    }
  }
  const double min_sq = std::min({L[0], L[1], L[2]});
  if (!failing.empty()) {
    const std::string why = failing + ": the " + u.name + " theorem gives no bound";
    u.bound_exists = {Outcome::fails, min_sq, why};
    u.assumption5 = not_evaluable(why);
    u.beta_below_alpha = not_evaluable(why);
    return u;
  }
  u.bound_exists = {Outcome::holds, min_sq, "min Lambda_i^2 = " + six_digits(min_sq) + " > 0"};
  complete_bound(u, std::sqrt(c.c0 / min_sq), chi, R);
  return u;
}

// [impl->dsn~eq45-completion-of-squares~1]
// [impl->dsn~eq46-positivity~1]
UltimateBound quadratic_form_radius(const QuadraticFormBound& q, const ClassKBounds& chi, double R) {
  UltimateBound u;
  u.name = "quadratic form";
  if (!std::isgreater(q.h, 0.0)) {
    const std::string why = "lambda_min(H) = " + six_digits(q.h) + " <= 0: the quadratic-form bound gives no radius";
    u.bound_exists = {Outcome::fails, q.h, why};
    u.assumption5 = not_evaluable(why);
    u.beta_below_alpha = not_evaluable(why);
    return u;
  }
  u.bound_exists = {Outcome::holds, q.h, "lambda_min(H) = " + six_digits(q.h) + " > 0"};
  const double gn = q.g.norm();
  complete_bound(u, (gn + std::sqrt(gn * gn + 4.0 * q.h * q.K0)) / (2.0 * q.h), chi, R);
  return u;
}

// [impl->req~thm1~1]
TheoremScalars theorem_constants(const Theorem1Inputs& in) {
  const Eigen::Index r = in.A_M.rows(), m = in.B.cols();
  if (r < 1) throw StabilityInputError("Theorem 1 (req~thm1~1): A_M is empty");
  require_shape<StabilityInputError>(in.A_M, r, r, kTheorem1Inputs, "A_M", "req~eq23~1");
  require_shape<StabilityInputError>(in.A_tilde, r, r, kTheorem1Inputs, "Atilde", "req~eq34~1");
  require_shape<StabilityInputError>(in.Q, r, r, kTheorem1Inputs, "Q", "req~eq32~1");
  require_shape<StabilityInputError>(in.Q_tilde, r, r, kTheorem1Inputs, "Qtilde", "req~eq36~1");
  if (in.B.rows() != r || m < 1 || in.K_e.rows() != m || in.K_e.cols() != r) {
    throw StabilityInputError("Theorem 1 (req~thm1~1): B is " + std::to_string(in.B.rows()) + " x " +
                              std::to_string(m) + " and K_e " + std::to_string(in.K_e.rows()) + " x " +
                              std::to_string(in.K_e.cols()) + " for r_t = " + std::to_string(r));
  }
  require_finite_at_least(in.kappa_v, 0.0, true, "kappa_v", "req~eq13~1");
  require_finite_at_least(in.kappa_w, 0.0, true, "kappa_w", "req~eq13~1");
  require_finite_at_least(in.gamma1, 0.0, false, "gamma1", "req~eq16~1");
  require_finite_at_least(in.gamma2, 0.0, false, "gamma2", "req~eq16~1");
  require_finite_at_least(in.alpha1, 0.0, false, "alpha1", "req~eq18~1");
  require_finite_at_least(in.alpha2, 0.0, false, "alpha2", "req~eq18~1");
  require_finite_at_least(in.d_m, 0.0, false, "d_m", "req~eq22~1");
  require_finite_at_least(in.W_minus_W0_norm, 0.0, false, "||W - W0||_F", "req~eq45~1");
  require_finite_at_least(in.V_minus_V0_norm, 0.0, false, "||V - V0||_F", "req~eq45~1");
  require_finite_at_least(in.R, 0.0, true, "R", "dsn~eq39-radius~1");

  TheoremScalars out;
  out.P = linalg::solve_lyapunov_positive_definite(in.A_M, in.Q);
  out.P_tilde = linalg::solve_lyapunov_positive_definite(in.A_tilde, in.Q_tilde);
  out.norm_K_e = induced_norm(in.K_e);
  const double k_em = in.k_em.value_or(out.norm_K_e);
  if (!std::isfinite(k_em)) {
    throw StabilityInputError("k_em (dsn~eq28-gain-norm-bounds~1) = " + six_digits(k_em) + " is not a finite number");
  }
  if (!std::isgreaterequal(k_em, out.norm_K_e)) {
    throw StabilityInputError("k_em (dsn~eq28-gain-norm-bounds~1) = " + six_digits(k_em) +
                              " is below ||K_e|| = " + six_digits(out.norm_K_e));
  }
  TheoremConstants& k = out.constants;
  k.b = induced_norm(out.P * in.B);
  k.b_tilde = induced_norm(out.P_tilde * in.B);
  k.p_a = std::max(k.b, k.b_tilde);
  k.k_em = k_em;
  k.kappa_v = in.kappa_v;
  k.kappa_w = in.kappa_w;
  k.kappa_a = std::min(in.kappa_v, in.kappa_w);
  k.lambda_min_Q = symmetric_eigenvalues(in.Q).minCoeff();
  k.lambda_min_Q_tilde = symmetric_eigenvalues(in.Q_tilde).minCoeff();
  k.alpha1 = in.alpha1;
  k.alpha2 = in.alpha2;
  k.gamma1 = in.gamma1;
  k.gamma2 = in.gamma2;
  k.d_m = in.d_m;
  k.K0 = in.kappa_w * in.W_minus_W0_norm * in.W_minus_W0_norm + in.kappa_v * in.V_minus_V0_norm * in.V_minus_V0_norm;
  return out;
}

// [impl->req~thm1~1]
// [impl->dsn~eq37-per-channel~1]
// [impl->req~eq40~1]
// [impl->req~eq45~1]
// [impl->req~eq46~1]
// [impl->req~eq39~1]
Theorem1Report theorem1(const Theorem1Inputs& in) {
  TheoremScalars scalars = theorem_constants(in);
  Theorem1Report rep;
  rep.P = std::move(scalars.P);
  rep.P_tilde = std::move(scalars.P_tilde);
  rep.norm_K_e = scalars.norm_K_e;
  rep.constants = scalars.constants;
  const LyapunovWeights w = lyapunov_weights(rep.P, rep.P_tilde, in.Gamma_w, in.Gamma_v);
  // One network with n3 = m outputs (dsn~eq37-per-channel~1).
  const Eigen::Index m = in.B.cols(), n2 = in.Gamma_w.rows() - 1;
  if (n2 < 1) throw StabilityInputError("Theorem 1 (req~eq38~1): Gamma_w must be (n2+1) square with n2 >= 1");
  rep.M = quadratic_form_matrix(w, m, n2);
  rep.chi = class_k_bounds(w);
  const TheoremConstants& k = rep.constants;

  rep.R = in.R;
  rep.alpha = rep.chi.chi1(in.R);
  rep.printed = completion_of_squares(k, CompletionVariant::printed);
  rep.repaired = completion_of_squares(k, CompletionVariant::repaired);
  rep.printed_radii = eqA8_radii(rep.printed);
  rep.repaired_radii = eqA8_radii(rep.repaired);
  rep.quadratic = quadratic_form_bound(k);
  rep.printed_bound = completion_radius(rep.printed, rep.chi, in.R);
  rep.repaired_bound = completion_radius(rep.repaired, rep.chi, in.R);
  rep.quadratic_bound = quadratic_form_radius(rep.quadratic, rep.chi, in.R);

  double rightmost = -std::numeric_limits<double>::infinity();
  for (const auto& v : linalg::eigenvalues(in.A_tilde + in.B * in.K_e)) rightmost = std::max(rightmost, v.real());
  rep.observer_error_stable = verdict_from_margin(
      -rightmost, "max Re eig(A - F C) = " + six_digits(rightmost) + " (dsn~eq35-observer-error-matrix~1)");
  return rep;
}

namespace {

std::string opt(const std::optional<double>& v) { return v ? six_digits(*v) : std::string("-"); }

std::string verdict_line(const Verdict& v) {
  std::string s = outcome_name(v.outcome);
  if (v.outcome != Outcome::not_evaluable) s += " (margin " + six_digits(v.margin) + ")";
  return s + ": " + v.detail;
}

void write_completion(std::ostringstream& out, const CompletionOfSquares& c,
                      const std::array<std::optional<double>, 3>& radii) {
  out << "  eqA7/eq46 " << variant_name(c.variant) << ": Lambda_1^2 = " << six_digits(c.Lambda1_sq)
      << ", Lambda_2^2 = " << six_digits(c.Lambda2_sq) << ", Lambda_3^2 = " << six_digits(c.Lambda3_sq)
      << ", c0 = " << six_digits(c.c0) << "; eqA8 radii " << opt(radii[0]) << ", " << opt(radii[1]) << ", "
      << opt(radii[2]) << "\n";
}

void write_bound(std::ostringstream& out, const UltimateBound& u) {
  out << "  radius " << u.name << ": lambda = " << opt(u.lambda) << ", beta = " << opt(u.beta)
      << ", ultimate bound = " << opt(u.ultimate_bound) << "\n"
      << "    bound exists: " << verdict_line(u.bound_exists) << "\n"
      << "    Assumption 5: " << verdict_line(u.assumption5) << "\n"
      << "    beta < alpha: " << verdict_line(u.beta_below_alpha) << "\n";
}

}  // namespace

std::string format_report(const Theorem1Report& r) {
  std::ostringstream out;
  const TheoremConstants& k = r.constants;
  out << "Theorem 1 (one network)\n"
      << "  ||PB|| = " << six_digits(k.b) << ", ||Ptilde B|| = " << six_digits(k.b_tilde)
      << ", p_a = " << six_digits(k.p_a) << ", ||K_e|| = " << six_digits(r.norm_K_e)
      << ", k_em = " << six_digits(k.k_em) << ", kappa_a = " << six_digits(k.kappa_a) << "\n"
      << "  lambda_min(Q) = " << six_digits(k.lambda_min_Q)
      << ", lambda_min(Qtilde) = " << six_digits(k.lambda_min_Q_tilde) << ", alpha1 = " << six_digits(k.alpha1)
      << ", alpha2 = " << six_digits(k.alpha2) << ", gamma1 = " << six_digits(k.gamma1)
      << ", gamma2 = " << six_digits(k.gamma2) << ", d_m = " << six_digits(k.d_m) << ", K0 = " << six_digits(k.K0)
      << "\n"
      << "  chi1(s) = " << six_digits(r.chi.c1) << " s^2, chi2(s) = " << six_digits(r.chi.c2)
      << " s^2; R = " << six_digits(r.R) << ", alpha = " << six_digits(r.alpha) << "\n";
  write_completion(out, r.printed, r.printed_radii);
  write_completion(out, r.repaired, r.repaired_radii);
  out << "  quadratic form: lambda_min(H) = " << six_digits(r.quadratic.h)
      << ", |g| = " << six_digits(r.quadratic.g.norm()) << ", K0 = " << six_digits(r.quadratic.K0) << "\n";
  write_bound(out, r.printed_bound);
  write_bound(out, r.repaired_bound);
  write_bound(out, r.quadratic_bound);
  out << "  observer error A - F C: " << verdict_line(r.observer_error_stable) << "\n";
  return out.str();
}

// ---- membership ---------------------------------------------------------------------------------

// [impl->req~eq39~1]
// [impl->req~eqA9~1]
bool in_ball(const Eigen::VectorXd& zeta, double radius) { return zeta.norm() <= radius; }

// [impl->req~eqA11~1]
bool in_level_set(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M, double level) {
  return lyapunov_function(zeta, M) <= level;
}

// [impl->req~eq41~1]
bool in_omega_alpha(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M, double R, double alpha) {
  return in_ball(zeta, R) && in_level_set(zeta, M, alpha);
}

}  // namespace andi::stability
