#pragma once
// Section IV.D and the Appendix: every quantity of Theorem 1 for one network (the benchmark's
// m = 1 case and each F-15 channel, dsn~eq37-per-channel~1), in closed form, with a verdict for
// every condition the theorem needs. The compound error zeta (eq37), the Lyapunov function
// (eq38, eqA1) in its trace form and as the quadratic form zeta^T M zeta, its exact derivative
// (eqA3), the class-K bounds (eq42, eq43), the constants of the completion of squares (eqA7,
// eq46) as printed and as repaired, the quadratic-form radius lambda_H
// (dsn~eq45-completion-of-squares~1), the eqA8 radii, alpha (eq40), beta (eqA10), the ultimate
// bound chi1^-1(chi2(lambda)) and Assumption 5 (eq44). No optimization here: the worst-case
// constants (gamma1, gamma2, alpha2, R) are inputs.
#include <Eigen/Dense>

#include <array>
#include <optional>
#include <string>

#include "andi/core/error.hpp"
#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::stability {

// Inputs that do not fit (sizes, a non-SPD Gamma or Q, a negative constant, R <= 0, a k_em
// below ||K_e||), named by item and value.
class StabilityInputError : public Error {
 public:
  using Error::Error;
};

// ---- eq37, eq38, eqA1: the compound error and the Lyapunov function --------------------------

// The four blocks of zeta (eq37): E and Etilde (r_t entries each), Wtilde = W - What
// ((n2+1) x n3) and Vtilde = V - Vhat ((n1+1) x n2).
struct CompoundError {
  Eigen::VectorXd E;
  Eigen::VectorXd E_tilde;
  Eigen::MatrixXd W_tilde;
  Eigen::MatrixXd V_tilde;
};

// From the signals: Etilde = E - Ehat, Wtilde = ideal.W - estimate.W, Vtilde = ideal.V - estimate.V.
CompoundError compound_error(const Eigen::VectorXd& E, const Eigen::VectorXd& E_hat, const nn::ShlWeights& ideal,
                             const nn::ShlWeights& estimate);

// eq37 with dsn~eq37-vec-and-norm~1: zeta = (E, Etilde, vec Wtilde, vec Vtilde), vec stacking
// columns; ||zeta||^2 = ||E||^2 + ||Etilde||^2 + ||Wtilde||_F^2 + ||Vtilde||_F^2.
Eigen::VectorXd compound_error_vector(const CompoundError& c);
// The inverse of compound_error_vector for the given sizes (throws StabilityInputError when
// zeta has the wrong length).
CompoundError split_compound_error(const Eigen::VectorXd& zeta, Eigen::Index r_t, Eigen::Index n1, Eigen::Index n2,
                                   Eigen::Index n3);

// The weights of eq38: P (eq32), Ptilde (eq36) and the inverse adaptation gains. Built by
// lyapunov_weights(), which checks that Gamma_v, Gamma_w are symmetric positive definite.
struct LyapunovWeights {
  Eigen::MatrixXd P;            // r_t x r_t
  Eigen::MatrixXd P_tilde;      // r_t x r_t
  Eigen::MatrixXd Gamma_w_inv;  // (n2+1) square
  Eigen::MatrixXd Gamma_v_inv;  // (n1+1) square
};
LyapunovWeights lyapunov_weights(const Eigen::MatrixXd& P, const Eigen::MatrixXd& P_tilde,
                                 const Eigen::MatrixXd& Gamma_w, const Eigen::MatrixXd& Gamma_v);

// eq38 / eqA1 in the trace form: E^T P E + Etilde^T Ptilde Etilde + tr(Wt^T Gw^-1 Wt) + tr(Vt^T Gv^-1 Vt).
double lyapunov_function(const CompoundError& c, const LyapunovWeights& w);

// dsn~eq38-quadratic-form~1: M = blockdiag(P, Ptilde, I_n3 (x) Gamma_w^-1, I_n2 (x) Gamma_v^-1),
// so that L(zeta) = zeta^T M zeta for the zeta of compound_error_vector.
Eigen::MatrixXd quadratic_form_matrix(const LyapunovWeights& w, Eigen::Index n3, Eigen::Index n2);
// zeta^T M zeta.
double lyapunov_function(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M);

// ---- eq42, eq43: class-K bounds ---------------------------------------------------------------

// dsn~eq43-class-k-functions~1: chi1(s) = c1 s^2, chi2(s) = c2 s^2 with c1 = lambda_min(M),
// c2 = lambda_max(M) (the extreme eigenvalues over P, Ptilde, Gamma_w^-1, Gamma_v^-1).
struct ClassKBounds {
  double c1 = 0.0;
  double c2 = 0.0;
  double chi1(double s) const { return c1 * s * s; }
  double chi2(double s) const { return c2 * s * s; }
  double chi1_inverse(double v) const;  // sqrt(v / c1), v >= 0
  // chi1^-1(chi2(s)) = sqrt(c2 / c1) s: the ultimate bound on ||zeta|| for the radius s.
  double ultimate_bound(double s) const;
};
// From the four blocks (the eigenvalues of I (x) G are those of G).
ClassKBounds class_k_bounds(const LyapunovWeights& w);

// The printed eq43, kept as component bounds of L (dsn~eq43-class-k-functions~1):
// lower = lambda_min(P) ||E||^2 + lambda_min(Ptilde) ||Et||^2 + lambda_min(Gw^-1) ||Wt||_F^2 + lambda_min(Gv^-1) ||Vt||_F^2,
// upper alike with lambda_max.
struct ComponentBounds {
  double lower = 0.0;
  double upper = 0.0;
};
ComponentBounds component_bounds(const CompoundError& c, const LyapunovWeights& w);

// ---- eqA3: the exact derivative of L along the closed loop ------------------------------------

// The fixed matrices of eq31, eq35 and eqA3.
struct ErrorDynamics {
  Eigen::MatrixXd A_M;      // eq23
  Eigen::MatrixXd A_tilde;  // eq34
  Eigen::MatrixXd B;        // eq20
  Eigen::MatrixXd K_e;      // eq30
  Eigen::MatrixXd P;        // eq32
  Eigen::MatrixXd P_tilde;  // eq36
};

// The signals at one instant: the tracking error E, the observer state Ehat, the NN input mu,
// the ideal network's own error epsilon (Delta = W^T sigmabar(V^T mu) + epsilon) and the
// disturbance d; the network's potentials, ideal weights, estimates and the targets W0, V0.
struct ClosedLoopSample {
  Eigen::VectorXd E;
  Eigen::VectorXd E_hat;
  Eigen::VectorXd mu;
  Eigen::VectorXd epsilon;
  Eigen::VectorXd d;
  Eigen::VectorXd activation_potentials;
  nn::ShlWeights ideal;
  nn::ShlWeights estimate;
  nn::ShlWeights initial;
};

// eqA3 (transposes restored, laws of eq13 with Ehat, dsn~eqA3-transposes-and-estimate~1), term
// by term; total is their sum.
struct LyapunovDerivative {
  double reference = 0.0;     // 2 E^T P A_M E = -E^T Q E
  double observer = 0.0;      // 2 Et^T Pt Atilde Et = -Et^T Qt Et
  double weight_cross = 0.0;  // -2 Et^T (P B + Pt B) y_l
  double residual = 0.0;      // -2 (E^T P B + Et^T Pt B)(eps - w + d)
  double feedback = 0.0;      // +2 (E^T P B + Et^T Pt B) K_e Et
  double sigma_mod_w = 0.0;   // +2 kappa_w tr(Wt^T (What - W0))
  double sigma_mod_v = 0.0;   // +2 kappa_v tr(Vt^T (Vhat - V0))
  double total = 0.0;
};
LyapunovDerivative lyapunov_derivative(const ErrorDynamics& dyn, const nn::AdaptationGains& gains,
                                       const ClosedLoopSample& s);

// ---- Theorem 1: inputs, constants, radii, verdicts --------------------------------------------

// One network's design and the theorem's constants. A_M, B, K_e, A_tilde from the linear design
// (set_linear_design), Q (eq32), Q_tilde (eq36); the adaptation gains (eq13); the bounds of eq16
// (gamma1, gamma2), eq18 (alpha1, alpha2), eq22 (d_m), eq28 (k_em, default ||K_e||); the
// distances of the ideal weights from the targets, ||W - W0||_F and ||V - V0||_F; the radius R
// of eq39.
struct Theorem1Inputs {
  Eigen::MatrixXd A_M;
  Eigen::MatrixXd B;
  Eigen::MatrixXd K_e;
  Eigen::MatrixXd A_tilde;
  Eigen::MatrixXd Q;
  Eigen::MatrixXd Q_tilde;
  Eigen::MatrixXd Gamma_v;
  Eigen::MatrixXd Gamma_w;
  double kappa_v = 0.0;
  double kappa_w = 0.0;
  double gamma1 = 0.0;
  double gamma2 = 0.0;
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double d_m = 0.0;
  std::optional<double> k_em;
  double W_minus_W0_norm = 0.0;
  double V_minus_V0_norm = 0.0;
  double R = 0.0;
};

// Fills A_M, B (the integrator chain's, eq20), K_e and A_tilde from a linear design.
void set_linear_design(Theorem1Inputs& in, const design::ReferenceModel& reference, const design::MatchingGains& gains,
                       const design::ObserverDesign& observer);
// Fills Gamma_v, Gamma_w, kappa_v, kappa_w from eq13's gains.
void set_adaptation_gains(Theorem1Inputs& in, const nn::AdaptationGains& gains);

// The scalars the Appendix works with (notation of spec/a-proof.md).
struct TheoremConstants {
  double b = 0.0;        // ||P B||
  double b_tilde = 0.0;  // ||Ptilde B||
  double p_a = 0.0;      // max(b, b_tilde)
  double k_em = 0.0;     // eq28
  double kappa_v = 0.0;
  double kappa_w = 0.0;
  double kappa_a = 0.0;  // min(kappa_v, kappa_w)
  double lambda_min_Q = 0.0;
  double lambda_min_Q_tilde = 0.0;
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double gamma1 = 0.0;
  double gamma2 = 0.0;
  double d_m = 0.0;
  double K0 = 0.0;  // kappa_w ||W - W0||_F^2 + kappa_v ||V - V0||_F^2
};

// A condition of the theorem: it holds (margin > 0), fails (margin <= 0: by how much), or
// cannot be evaluated (margin NaN; detail says why).
enum class Outcome { holds, fails, not_evaluable };
struct Verdict {
  Outcome outcome = Outcome::not_evaluable;
  double margin = 0.0;
  std::string detail;
  bool holds() const { return outcome == Outcome::holds; }
};
const char* outcome_name(Outcome o);
// holds when margin > 0, fails otherwise.
Verdict verdict_from_margin(double margin, const std::string& detail);

// The two readings of eqA7 / eq46 / the numerator of eq45.
enum class CompletionVariant {
  printed,   // the paper's coefficients
  repaired,  // dsn~eqA7-completion-of-squares~1: the coefficients that follow from the corrected eqA6
};
const char* variant_name(CompletionVariant v);

// eqA7: Ldot <= -Lambda1^2 e^2 - Lambda2^2 et^2 - Lambda3^2 z^2 + c0 (radicands as values, so a
// negative one is reported, not a NaN).
struct CompletionOfSquares {
  CompletionVariant variant = CompletionVariant::repaired;
  double Lambda1_sq = 0.0;
  double Lambda2_sq = 0.0;
  double Lambda3_sq = 0.0;
  double c0 = 0.0;
  // The right-hand side of eqA7 at (e, et, z) = (||E||, ||Etilde||, ||Ztilde||_F).
  double bound(double e, double e_tilde, double z) const;
};
CompletionOfSquares completion_of_squares(const TheoremConstants& k, CompletionVariant variant);

// eqA8: sqrt(c0) / Lambda_i for each i with Lambda_i^2 > 0 (nullopt otherwise), in the order
// S_E, S_Etilde, S_Ztilde.
std::array<std::optional<double>, 3> eqA8_radii(const CompletionOfSquares& c);

// dsn~eq45-completion-of-squares~1: Ldot <= -x^T H x + g^T x + K0 with x = (e, et, z).
struct QuadraticFormBound {
  Eigen::Matrix3d H;
  Eigen::Vector3d g;
  double K0 = 0.0;
  double h = 0.0;  // lambda_min(H)
  double bound(double e, double e_tilde, double z) const;
};
QuadraticFormBound quadratic_form_bound(const TheoremConstants& k);

// A radius outside which the bound on Ldot is negative, with what follows from it.
struct UltimateBound {
  std::string name;                      // "printed", "repaired", "quadratic form"
  Verdict bound_exists;                  // the radicands (or lambda_min(H)) positive
  std::optional<double> lambda;          // eq45 (or lambda_H)
  std::optional<double> beta;            // eqA10: lambda_max(M) lambda^2
  std::optional<double> ultimate_bound;  // chi1^-1(chi2(lambda)), also the smallest admissible R
  Verdict assumption5;                   // eq44: R > chi1^-1(chi2(lambda)), margin R - bound
  Verdict beta_below_alpha;              // eqA11: beta < alpha, margin alpha - beta
};

// eq45 / eq46 from eqA7's constants: lambda = sqrt(c0) / min(Lambda_i) when all Lambda_i^2 > 0.
UltimateBound completion_radius(const CompletionOfSquares& c, const ClassKBounds& chi, double R);
// lambda_H = (|g| + sqrt(|g|^2 + 4 h K0)) / (2 h) when h > 0.
UltimateBound quadratic_form_radius(const QuadraticFormBound& q, const ClassKBounds& chi, double R);
// eq44 on its own: the verdict of R > chi1^-1(chi2(lambda)) for a radius that may not exist
// (`why_not` is the reason then).
Verdict assumption5(const std::optional<double>& lambda, const ClassKBounds& chi, double R, const std::string& why_not);

// Everything of Theorem 1 for one design.
struct Theorem1Report {
  Eigen::MatrixXd P;
  Eigen::MatrixXd P_tilde;
  Eigen::MatrixXd M;      // dsn~eq38-quadratic-form~1
  double norm_K_e = 0.0;  // ||K_e||, with k_em in `constants`
  TheoremConstants constants;
  ClassKBounds chi;    // eq43
  double R = 0.0;      // eq39
  double alpha = 0.0;  // eq40: lambda_min(M) R^2
  CompletionOfSquares printed;
  CompletionOfSquares repaired;
  std::array<std::optional<double>, 3> printed_radii;   // eqA8
  std::array<std::optional<double>, 3> repaired_radii;  // eqA8
  QuadraticFormBound quadratic;
  UltimateBound printed_bound;
  UltimateBound repaired_bound;   // the verdict of record
  UltimateBound quadratic_bound;  // lambda_H
  // Reported beside the theorem: A - F C = Atilde + B K_e Hurwitz (dsn~eq35-observer-error-matrix~1),
  // margin = -max Re(eig).
  Verdict observer_error_stable;
};

// Computes every quantity. Throws StabilityInputError for inputs that do not fit, and the
// Lyapunov solver's NotHurwitzError when A_M or A_tilde is not Hurwitz (no P then).
Theorem1Report theorem1(const Theorem1Inputs& in);

// theorem1's first step on its own: the inputs checked as theorem1 checks them, P and Ptilde
// (eq32, eq36), ||K_e|| and the Appendix's scalars, without M, the class-K bounds, the radii and
// the verdicts. theorem1 takes its constants from here, so both give the same numbers; the design
// search, which needs only the constants at each trial design, calls this alone.
struct TheoremScalars {
  Eigen::MatrixXd P;
  Eigen::MatrixXd P_tilde;
  double norm_K_e = 0.0;
  TheoremConstants constants;
};
TheoremScalars theorem_constants(const Theorem1Inputs& in);

// Multi-line human-readable report with every number and verdict.
std::string format_report(const Theorem1Report& r);

// ---- eq39, eq41, eqA9, eqA11: membership ------------------------------------------------------

// eq39 / eqA9: ||zeta|| <= radius.
bool in_ball(const Eigen::VectorXd& zeta, double radius);
// eqA11: L(zeta) = zeta^T M zeta <= level (Omega_beta with level = beta).
bool in_level_set(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M, double level);
// eq41: Omega_alpha = { zeta in B_R | L(zeta) <= alpha }.
bool in_omega_alpha(const Eigen::VectorXd& zeta, const Eigen::MatrixXd& M, double R, double alpha);

}  // namespace andi::stability
