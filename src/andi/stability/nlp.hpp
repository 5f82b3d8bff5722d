#pragma once
// Small dense nonlinear programs solved with Ipopt (3.11, Debian's coinor-libipopt): exact first
// derivatives supplied by the caller, a limited-memory Hessian, MUMPS, no output, and a
// multi-start whose every run is reported with Ipopt's status. Used by the worst-case problems
// of the stability analysis (worst_case.hpp).
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "andi/core/error.hpp"

namespace andi::stability {

// An Ipopt run that could not be set up (a failed Initialize, sizes that do not fit).
class NlpError : public Error {
 public:
  using Error::Error;
};

// A bound of this magnitude or more is no bound (Ipopt's default nlp_lower_bound_inf and
// nlp_upper_bound_inf are -1e19 and 1e19).
inline constexpr double kIpoptUnbounded = 1e19;

// minimize f(x) subject to x_lower <= x <= x_upper and g_lower <= g(x) <= g_upper.
struct NlpProblem {
  Eigen::VectorXd x_lower, x_upper;  // n entries each; +-1e19 means unbounded
  Eigen::VectorXd g_lower, g_upper;  // m entries each (m = 0: no constraints)
  std::function<double(const Eigen::VectorXd&)> f;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> grad_f;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> g;      // empty when m = 0
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> jac_g;  // m x n, dense
  // Ipopt's obj_scaling_factor: Ipopt minimises objective_scale * f, so its tolerance on the
  // dual infeasibility applies to objective_scale * grad f. A problem whose objective is of size
  // F >> 1 sets 1 / F to make the tolerance relative to F (residual_worst_case).
  double objective_scale = 1.0;
};

struct NlpRun {
  Eigen::VectorXd x;
  double f = 0.0;
  int status = 0;              // Ipopt's ApplicationReturnStatus
  std::string status_name;     // e.g. "Solve_Succeeded"
  bool converged = false;      // Solve_Succeeded or Solved_To_Acceptable_Level
  double max_violation = 0.0;  // of the bounds and constraints at x, relative to 1 + |bound|
};

struct MultiStart {
  NlpRun best;               // the lowest f among the converged runs (or among all if none)
  std::vector<NlpRun> runs;  // one per start, in order
  int converged = 0;
};

// The seeded multi-start of a search (worst_case.hpp, design_search.hpp): `starts` Ipopt runs,
// their start points drawn by nn::SeededUniform from `seed`. No defaults: each caller states its
// own, e.g. radius_from_domain(M, D, lower, upper, {.starts = 4, .seed = 5}).
struct SeededStarts {
  int starts;
  std::uint64_t seed;
};

struct NlpOptions {
  double tolerance = 1e-10;
  int max_iterations = 500;
  double feasibility_tolerance = 1e-8;  // Ipopt's constr_viol_tol, and the violation a run may keep
  // Ipopt's mumps_mem_percent: MUMPS's workspace over its own estimate, in percent
  // (dsn~ipopt-mumps-workspace~1). It sets memory only, not the numbers.
  int mumps_workspace_percent = 20;
};

// Central differences, for the problems whose exact first derivatives would need derivatives of
// Lyapunov solutions and eigenvalues (the design search): the step is h (1 + |x_i|) per entry, so the
// truncation error is O(h^2) relative and the rounding error O(eps / h); h = 6e-6 (about
// eps^(1/3)) balances the two at about 4e-11 relative to the function's size.
constexpr double kCentralDifferenceStep = 6e-6;
Eigen::VectorXd central_difference_gradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                            const Eigen::VectorXd& x, double h = kCentralDifferenceStep);
Eigen::MatrixXd central_difference_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& g,
                                            const Eigen::VectorXd& x, double h = kCentralDifferenceStep);

// Runs Ipopt from each start and keeps every result. Throws NlpError when Ipopt cannot be
// initialised, the problem's sizes disagree, objective_scale is not positive and finite, or Ipopt
// refuses an option's value (it would keep its default). A gradient, constraint value or
// Jacobian with a non-finite entry is an evaluation error for Ipopt, like a non-finite f.
MultiStart minimize(const NlpProblem& problem, const std::vector<Eigen::VectorXd>& starts,
                    const NlpOptions& options = {});

}  // namespace andi::stability
