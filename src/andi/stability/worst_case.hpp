#pragma once
// The worst-case problems of the stability analysis, solved with Ipopt (nlp.hpp), each with
// a multi-start and its KKT status reported:
//  - the ideal weights of eq15 for a known Delta over a compact domain D (least squares) and
//    the reconstruction-error bound eps_m = max over D of |Delta - W*^T sigmabar(V*^T mu)|;
//  - the largest ||E||, ||Etilde|| and ||Ztilde||_F over Omega_beta = {zeta : zeta^T M zeta <= beta}
//    (eqA11, M of eq38), and alpha, beta of eq40 and eqA10 (min and max of L on a sphere),
//    beside their closed forms.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <vector>

#include "andi/nn/shl_network.hpp"
#include "andi/stability/nlp.hpp"

namespace andi::stability {

// The approximation domain D as a box of plant states x, with the NN input map
// mu(x) = (1, x ./ input_scale) (the scales of the inputs).
struct InputBox {
  Eigen::VectorXd lower, upper;
  Eigen::VectorXd input_scale;
  Eigen::VectorXd mu(const Eigen::VectorXd& x) const;
  // d mu / d x: the diagonal 1 / input_scale below a zero bias row.
  Eigen::MatrixXd mu_jacobian() const;
};

// A scalar function on D with its gradient.
struct ScalarOnBox {
  InputBox box;
  std::function<double(const Eigen::VectorXd&)> value;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> gradient;
};

struct IdealWeightFit {
  nn::ShlWeights weights;     // W*, V*: the fit's converged minimum, or its lowest-loss iterate
  double rms_residual = 0.0;  // over the fit samples
  MultiStart fit;             // the least-squares runs, each with Ipopt's status
  // Whether a start of the fit converged. When none did, `weights` is the lowest-loss iterate,
  // not a minimiser: eps_m is still the bound of these weights, but they are not the fit's W*.
  bool fit_converged() const { return fit.converged > 0; }
  double eps_m = 0.0;       // max over D of |Delta - net| (Ipopt, multi-start from the worst samples)
  double eps_m_grid = 0.0;  // the same maximum over the fit samples (a lower bound)
  MultiStart eps_search;
};

// Ipopt's settings for the two searches of fit_ideal_weights.
struct IdealWeightOptions {
  NlpOptions fit{1e-10, 400, 1e-8};  // the least-squares fit
  NlpOptions eps_search{};           // the maximum of the residual over D
};

// The fit's grid and multi-start: `per_axis` points per axis of D, `starts` initial V drawn by
// nn::SeededUniform from `seed`. No defaults: each caller states its own.
struct IdealWeightSampling {
  int per_axis;
  int starts;
  std::uint64_t seed;
};

// Fits W*, V* of a network with the given activation potentials to f on a grid of
// `sampling.per_axis` points per axis of D, from `sampling.starts` seeded initial V (W from
// linear least squares at each start), then maximises the residual over D. The fit's statuses
// are reported (fit_converged()); throws NlpError with Ipopt's status when no start of the eps_m
// search converged (req~robust-ipopt-status~1): an unconverged maximum is not a bound.
IdealWeightFit fit_ideal_weights(const ScalarOnBox& f, const Eigen::VectorXd& activation_potentials,
                                 const IdealWeightSampling& sampling, const IdealWeightOptions& options = {});

// Worst cases over Omega_beta: maximise ||zeta_b||^2 over the block b = (start, size) of zeta
// subject to zeta^T M zeta <= beta, from `search.starts` seeded points inside. Closed form: beta lambda_max((M^-1)_bb), which is
// beta / lambda_min(M_bb) when M is block diagonal, as eq38's M is.
struct LevelSetExtreme {
  double ipopt = 0.0;        // the maximum of ||block|| found
  double closed_form = 0.0;  // sqrt(beta lambda_max((M^-1)_bb))
  MultiStart search;
};
LevelSetExtreme max_norm_on_level_set(const Eigen::MatrixXd& M, double beta, Eigen::Index block_start,
                                      Eigen::Index block_size, const SeededStarts& search);

// alpha = min over ||zeta|| = R of zeta^T M zeta (eq40) and beta = max over ||zeta|| = lambda
// (eqA10), by Ipopt with the equality constraint from `search.starts` seeded points on the sphere,
// beside lambda_min(M) R^2 and lambda_max(M) lambda^2.
struct SphereExtreme {
  double ipopt = 0.0;
  double closed_form = 0.0;
  MultiStart search;
};
SphereExtreme quadratic_form_on_sphere(const Eigen::MatrixXd& M, double radius, bool maximise,
                                       const SeededStarts& search);

// eq39 with dsn~eq39-radius~1: the largest level c of L (zeta^T M zeta <= c) whose projection on
// the plant states lies in D for every reference state in the box [y_M_lower, y_M_upper], where
// the plant state is ybar = y_M - E and E is the first r_t entries of zeta (eq20, eq31); then
// R = sqrt(c / lambda_max(M)), the largest ball inside that level set. The largest E_k over the
// unit level set comes from Ipopt (a linear objective on the ellipsoid, a convex problem; for
// state k, `search.starts` points seeded from `search.seed` + k) beside its closed form
// sqrt((M^-1)_kk); NlpError when no run converges for some k. No radius (R = 0,
// `exists` false) when some reference bound already touches the edge of D.
struct DomainRadius {
  bool exists = false;
  double level = 0.0;              // c, from Ipopt's extremes
  double R = 0.0;                  // sqrt(c / lambda_max(M))
  double level_closed_form = 0.0;  // c from the closed-form extremes
  double R_closed_form = 0.0;
  Eigen::Index limiting_axis = -1;        // the state whose room in D sets c
  Eigen::VectorXd room;                   // per state: distance of the reference box from the edge of D
  std::vector<LevelSetExtreme> extremes;  // per state: max |E_k| on the unit level set
  int converged = 0;                      // runs converged over all the extremes
  int runs = 0;
};
DomainRadius radius_from_domain(const Eigen::MatrixXd& M, const InputBox& D, const Eigen::VectorXd& y_M_lower,
                                const Eigen::VectorXd& y_M_upper, const SeededStarts& search);

// eq16 and eq18 over D and the ball ||Ztilde||_F <= rho of weight errors, for known ideal
// weights (W, V) and a bound eps_m on the ideal network's error (dsn~eq45-worst-case-constants~1):
//  - gamma2 = eps_m and gamma1 = max ||w|| / ||Ztilde||_F over D and rho_min <= ||Ztilde||_F <= rho
//    (w of eq15 vanishes at Ztilde = 0, so this split gives the smallest gamma2 and, with it,
//    the smallest gamma1; rho_min = 1e-3 rho keeps the ratio defined);
//  - alpha2 = eps_m + max (||W^T sigmabar(V^T mu) - What^T sigmabar(Vhat^T mu)|| - alpha1 ||Ztilde||_F)
//    with the paper's alpha1 = sqrt(n2+1), and the W* that eq18's alpha2 = 2 sqrt(n2+1) W* + eps_m
//    then needs, W*_eq18 = (alpha2 - eps_m) / (2 sqrt(n2+1)), beside ||W||_F.
// Each maximum by Ipopt (exact gradients, residual_ratio and approximation_excess below),
// multi-started from the best `starts` of `samples` points of D x ball drawn from `seed` (that
// sampled maximum is a lower bound, reported beside; WorstCaseSearch below).
struct ResidualWorstCase {
  double rho = 0.0;
  double gamma1 = 0.0;
  double gamma2 = 0.0;
  double gamma1_sampled = 0.0;
  double alpha1 = 0.0;
  double alpha2 = 0.0;
  double alpha2_sampled = 0.0;
  double W_star_eq18 = 0.0;
  double W_norm = 0.0;               // ||W||_F of the ideal weights
  Eigen::VectorXd gamma1_state;      // where gamma1 is attained (x in D) ...
  double gamma1_weight_error = 0.0;  // ... and at which ||Ztilde||_F
  MultiStart gamma_search;
  MultiStart alpha_search;
};
// The two objectives of residual_worst_case at a decision vector v = (x, vec Wtilde, vec Vtilde)
// (column-major; the estimate is ideal - Ztilde, the input D.mu(x)): eq16's ratio
// ||w||^2 / ||Ztilde||_F^2 and eq18's excess ||exact|| - alpha1 ||Ztilde||_F, with eq15's w and exact
// (nn::taylor_expansion). With `gradient`, also the exact gradient with respect to v, by the chain
// rule through nn::residual_gradient / nn::exact_gradient and InputBox::mu_jacobian (where
// ||exact|| = 0 the excess has no gradient and its norm's part is taken as 0, a subgradient).
double residual_ratio(const Eigen::VectorXd& activation_potentials, const nn::ShlWeights& ideal, const InputBox& D,
                      const Eigen::VectorXd& v, Eigen::VectorXd* gradient = nullptr);
double approximation_excess(const Eigen::VectorXd& activation_potentials, const nn::ShlWeights& ideal,
                            const InputBox& D, double alpha1, const Eigen::VectorXd& v,
                            Eigen::VectorXd* gradient = nullptr);

// The sampling of residual_worst_case: `samples` points of D x ball drawn by nn::SeededUniform
// from `seed`, the best `starts` of them (per objective) start Ipopt; samples >= starts >= 1.
// No defaults: each caller states its own, e.g. {.samples = 400, .starts = 6, .seed = 7}.
struct WorstCaseSearch {
  int samples;
  int starts;
  std::uint64_t seed;
};
ResidualWorstCase residual_worst_case(const Eigen::VectorXd& activation_potentials, const nn::ShlWeights& ideal,
                                      const InputBox& D, double eps_m, double rho, const WorstCaseSearch& sampling);

}  // namespace andi::stability
