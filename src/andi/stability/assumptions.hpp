#pragma once
// Numerical checks of the hypotheses of Theorem 1 that concern the plant and the onboard model
// (Section II): Assumption 1 (vector relative degree), 2 (internal dynamics, its local part),
// 3 (true control effectiveness nonzero), 4 (model effectiveness nonzero) with the sign
// condition eq6, and the disturbance bound eq22, each with a verdict and the point where its
// margin is smallest. On a seeded sample of a box of states and controls
// (dsn~asm3-check-domain~1): a sample can find violations and report margins, not prove "for
// every". Derivatives by central differences (nlp.hpp's step).
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "andi/ndi/plant.hpp"
#include "andi/stability/theorem1.hpp"

namespace andi::stability {

// The box D_x x D_u and its sample.
struct CheckDomain {
  Eigen::VectorXd x_lower, x_upper;
  Eigen::VectorXd u_lower, u_upper;
  int samples = 1000;
  std::uint64_t seed = 1;
};
// The box's centre, then `samples` points uniform in the box; throws StabilityInputError for
// boxes that do not fit the plant or are empty.
std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> sample_domain(const CheckDomain& domain,
                                                                       const ndi::Plant& plant);

// One check: the item, its verdict, and where the margin is smallest.
struct AssumptionCheck {
  std::string item;
  Verdict verdict;
  Eigen::VectorXd worst_x;
  Eigen::VectorXd worst_u;
  int points = 0;
};

// Relative to the sizes of the Jacobians involved: an output derivative below order r_i whose
// dependence on u is at most this is zero, and J of full rank needs sigma_min(J) / sigma_max(J)
// above it (dsn~asm1-relative-degree-check~1).
constexpr double kStructuralZero = 1e-7;

// Assumption 1: for k < r_i the derivative of the chain entry y_i^(k-1) along f is the next chain
// entry and does not depend on u (its u-Jacobian, Dchain df/du, below kStructuralZero), and
// J = dh/du has full rank; the margin is the smallest sigma_min(J) / sigma_max(J).
AssumptionCheck relative_degree_check(const ndi::Plant& plant, const CheckDomain& domain);

// Assumption 2, part (a) of dsn~asm2-numerical-check~1: at the given (x, u) points, the Jacobian of
// the internal dynamics in phi (with xi and u held), A_phi = Dphi df/dx T_phi where T_phi are the
// last n - r_t columns of [Dxi; Dphi]^-1, has all eigenvalues in the open left half-plane; the
// margin is -max Re. Vacuous (holds, margin +inf) for a plant with n = r_t.
AssumptionCheck internal_dynamics_check(const ndi::Plant& plant,
                                        const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& points);

// Assumptions 3 and 4 and eq6 over the sample, with the MIMO diagnostic of
// dsn~eq6-mimo-sign-condition~1 (eigenvalues of J Jhat^-1, reported, not a failure).
struct EffectivenessChecks {
  AssumptionCheck true_effectiveness;   // asm3: every J_ii keeps one sign, |J_ii| > 0
  AssumptionCheck model_effectiveness;  // asm4: every Jhat_ii keeps one sign, |Jhat_ii| > 0, Jhat invertible
  AssumptionCheck sign_condition;       // eq6: Jhat_ii J_ii > 0; margin the smallest product
  double min_mimo_real_part = 0.0;      // smallest Re eig(J Jhat^-1) over the sample
  bool mimo_flag = false;               // some eigenvalue with Re <= 0
};
EffectivenessChecks effectiveness_checks(const ndi::Plant& plant, const ndi::OnboardModel& model,
                                         const CheckDomain& domain);

// eq22 along a run: ||d(t_k)|| <= d_m at every sample; margin d_m - max ||d||, the detail names
// the time of the largest norm. Throws StabilityInputError for d_m < 0 or sizes that differ.
Verdict disturbance_bound_check(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& d, double d_m);

}  // namespace andi::stability
