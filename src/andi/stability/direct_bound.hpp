#pragma once
// A direct numerical ultimate bound of the Lyapunov function of eq38 (dsn~direct-ultimate-bound~1),
// beyond the paper: instead of the Appendix's chain of norm inequalities (eqA4-eqA8), keep the
// exact derivative of eqA3 with only the unknown terms (eps, d) at their worst cases, and compute
//   c* = max L(zeta)  subject to  Ldot_upper(zeta, s) >= 0,  ||zeta|| <= R,  s in D,
// where s are the signals the derivative depends on besides zeta (the NN input mu). Where c* is
// below alpha = lambda_min(M) R^2 (eq40), Omega_alpha is positively invariant and every
// trajectory from it enters {L <= c*} and stays: an ultimate bound of the same Lyapunov function.
// c* is an estimate (the best of seeded rays refined by Ipopt: both are lower bounds of the true
// maximum), not a certificate; the report says so.
#include <Eigen/Dense>

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/stability/nlp.hpp"
#include "andi/stability/theorem1.hpp"

namespace andi::stability {

// An upper bound of dL/dt at the compound error zeta for the signals s (every term the state
// does not fix replaced by its worst case).
using LdotUpperBound = std::function<double(const Eigen::VectorXd& zeta, const Eigen::VectorXd& s)>;

struct DirectBoundProblem {
  Eigen::MatrixXd M;                 // L(zeta) = zeta^T M zeta, symmetric positive definite
  double R = 0.0;                    // the ball B_R of eq39 on which the worst cases hold
  Eigen::VectorXd s_lower, s_upper;  // the box D of the signals (both empty when there are none)
  LdotUpperBound ldot_upper;
  // Further Ipopt starts (zeta, s) besides the best rays, e.g. where the structure of the loop
  // puts the largest L (each pulled into the set along its ray first).
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> starts;
};

struct DirectBoundOptions {
  int rays = 600;      // seeded rays from the origin, each scanned from R inwards
  int ray_steps = 48;  // radii per ray, geometric from R down to R * min_radius_ratio
  double min_radius_ratio = 1e-8;
  int ipopt_starts = 8;  // Ipopt runs, from the best rays' crossings
  std::uint64_t seed = 1;
  NlpOptions nlp{1e-10, 150, 1e-9};
};

// A point of the set where the bound of dL/dt is non-negative.
struct DirectBoundPoint {
  Eigen::VectorXd zeta;
  Eigen::VectorXd s;
  double L = 0.0;
  double ldot_upper = 0.0;
};

struct DirectBoundResult {
  double alpha = 0.0;             // lambda_min(M) R^2 (eq40)
  double c_sampled = 0.0;         // the largest L on the rays where the bound is >= 0
  std::optional<double> c_ipopt;  // the largest L of a solved Ipopt run, its point pulled into the set
  int ipopt_solved = 0;           // runs that Ipopt solved and that were pulled into the set
  double c_star = 0.0;            // the larger of the two
  DirectBoundPoint argmax;        // where c_star is attained
  int rays_reaching_R = 0;        // rays with the bound >= 0 on the sphere ||zeta|| = R
  Verdict exists;                 // c_star < alpha, margin alpha - c_star
  MultiStart ipopt;               // every run, with Ipopt's status (none when a ray reaches the sphere)
  double lambda_min_M = 0.0;
  // limsup ||zeta|| <= sqrt(c* / lambda_min(M)) when the bound exists.
  std::optional<double> zeta_bound() const;
};

// Throws StabilityInputError for a non-positive-definite M, R <= 0, an inverted box or no
// derivative bound; NlpError when Ipopt cannot be set up.
DirectBoundResult direct_ultimate_bound(const DirectBoundProblem& problem, const DirectBoundOptions& options = {});

// The largest ||E||, ||Etilde||, ||Ztilde||_F and ||zeta|| on {L <= c} for the block-diagonal M of
// dsn~eq38-quadratic-form~1: sqrt(c / lambda_min) of the block (attained on its eigenvector).
struct LevelSetBlockBounds {
  double E = 0.0;
  double E_tilde = 0.0;
  double Z_tilde = 0.0;
  double zeta = 0.0;
};
LevelSetBlockBounds level_set_block_bounds(const LyapunovWeights& w, double c);

// One network's closed loop (eqA3): the fixed matrices, the gains of eq13, the network's
// potentials, ideal weights and targets, and the worst cases of the terms the state does not fix.
// The NN input is mu = (1, s).
struct ShlLdotModel {
  ErrorDynamics dynamics;
  nn::AdaptationGains gains;
  Eigen::VectorXd potentials;
  nn::ShlWeights ideal;
  nn::ShlWeights initial;
  double eps_m = 0.0;  // ||eps|| <= eps_m (eq15)
  double d_m = 0.0;    // ||d|| <= d_m (eq22)
};

// The closed-loop sample of zeta (split as compound_error_vector stacks it) and mu = (1, s),
// with eps = d = 0.
ClosedLoopSample shl_sample_at(const ShlLdotModel& m, const Eigen::VectorXd& zeta, const Eigen::VectorXd& s);
// eqA3's terms at (zeta, s) with the residual term at its worst case:
// -2 (E^T P B + Et^T Pt B)(eps - w + d) <= 2 (E^T P B + Et^T Pt B) w + 2 ||B^T (P E + Pt Et)|| (eps_m + d_m).
LyapunovDerivative shl_ldot_worst_case(const ShlLdotModel& m, const Eigen::VectorXd& zeta, const Eigen::VectorXd& s);
// The same total as an LdotUpperBound (the model copied in).
LdotUpperBound shl_ldot_upper_bound(const ShlLdotModel& m);
// Starts where the sigma-modification equilibrium puts the largest L: E = Etilde = 0 and
// (Wtilde, Vtilde) = t (W - W0, V - V0) for t in {0.5, 1} (the weights near their targets), at
// the corners and the centre of the box of s.
std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> shl_structural_starts(const ShlLdotModel& m,
                                                                               const Eigen::VectorXd& s_lower,
                                                                               const Eigen::VectorXd& s_upper);

}  // namespace andi::stability
