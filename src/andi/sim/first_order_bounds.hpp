#pragma once
// `andi bounds first-order-exact-shl` (req~bounds-first-order~1): a case on which Theorem 1's
// bound exists, set beside the direct numerical bound (dsn~direct-ultimate-bound~1) and beside
// seeded closed-loop runs that must stay inside both (the containment of Theorem 1's conclusion).
#include <cstdint>
#include <string>
#include <vector>

#include "andi/benchmark/first_order_shl.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/stability/direct_bound.hpp"
#include "andi/stability/theorem1.hpp"

namespace andi::sim {

struct FirstOrderBoundsOptions {
  benchmark::FirstOrderShlDesign design;
  double R = 2000.0;           // eq39's ball; D = {|y| <= R + command_max}
  double command_max = 100.0;  // |y_c| <= command_max, y_M(0) = 0, so |y_M| <= command_max
  double initial_max = 500.0;  // |y(0)| <= initial_max, Ehat(0) = 0, What(0) = W0, Vhat(0) = V0
  int trajectories = 6;        // seeded runs
  double duration_s = 20.0;
  double step_s = 1e-3;         // RK4 step
  double command_hold_s = 2.0;  // y_c: a new seeded level every command_hold_s
  std::uint64_t seed = 2008;
  stability::DirectBoundOptions direct;
};

// One seeded closed-loop run, measured against c* of the direct bound and beta of Theorem 1.
struct ContainmentRun {
  std::uint64_t seed = 0;
  double y0 = 0.0;
  double L0 = 0.0;
  double sup_L = 0.0;              // over the run
  double sup_zeta = 0.0;           // over the run
  double entered_s = -1.0;         // first time with L <= c* (-1: never)
  double sup_L_after = 0.0;        // after that time
  double max_ldot_excess = 0.0;    // max of (exact dL/dt - its direct upper bound), must be <= 0
  int ldot_nonnegative_above = 0;  // steps with L above the level and dL/dt >= 0: must be none
  // Over the last quarter of the run (the runs have settled there): the ultimate sups.
  double sup_E = 0.0, sup_E_tilde = 0.0, sup_Z_tilde = 0.0, sup_zeta_late = 0.0, sup_L_late = 0.0;
  double sup_E_second_half = 0.0;  // the tracking, whether or not a bound exists
  bool inside_omega_alpha = true;  // every step
  // No invariant of the bound violated: in Omega_alpha and B_R, L <= max(L0, c*), once in {L <= c*}
  // never out again, dL/dt below its bound. Entering is a separate fact (entered_s): the bound
  // promises it in finite time, which a finite run cannot refute.
  bool contained = false;
  std::string failure;  // the first invariant that does not hold ("" when contained)
};

struct FirstOrderBounds {
  benchmark::FirstOrderShlCase c;
  stability::Theorem1Inputs inputs;
  stability::Theorem1Report theorem;
  stability::DirectBoundResult direct;
  std::optional<stability::LevelSetBlockBounds> theorem_blocks;  // on Omega_beta (quadratic form)
  std::optional<stability::LevelSetBlockBounds> direct_blocks;   // on {L <= c*}
  std::vector<ContainmentRun> runs;
  double y_max = 0.0;  // D = {|y| <= y_max}
};

// The Theorem 1 inputs of the case with the closed-form constants (eps_m = 0, W* = ||W*||_F,
// V* = ||V*||_F, mu_max of D, d_m = 0) and the given R.
stability::Theorem1Inputs first_order_theorem_inputs(const benchmark::FirstOrderShlCase& c, double R, double y_max);

FirstOrderBounds first_order_bounds(const FirstOrderBoundsOptions& options);
BoundsReport first_order_bounds_report(const FirstOrderBoundsOptions& options);

// dsn~thm1-gain-scan~1: the case of `options` over a grid of kappa (kappa_v = kappa_w) and gamma
// (Gamma_v = Gamma_w = gamma I), one seeded run per cell: where each bound exists and what the
// tracking costs.
struct GainScanCell {
  double kappa = 0.0;
  double gamma = 0.0;
  double lambda_min_H = 0.0;           // the quadratic form's margin
  std::optional<double> theorem_zeta;  // limsup ||zeta|| of Theorem 1 (lambda_H, Assumption 5 holding)
  std::optional<double> direct_zeta;   // of the direct bound
  double sup_E_late = 0.0;             // simulated |E| over the second half of the run
  bool contained = false;
  bool entered = false;  // the run reached {L <= c*} before its end (finite time, not bounded by the theorem)
  std::string failure;
};
std::vector<GainScanCell> first_order_gain_scan(const FirstOrderBoundsOptions& options,
                                                const std::vector<double>& kappas, const std::vector<double>& gammas);
// The scan as CSV in the layout of `andi sweep run` (case, status, parameters, metrics, departed,
// error), so that `andi sweep plot` draws it; an absent bound is nan.
std::string gain_scan_csv(const std::vector<GainScanCell>& cells);
// A Markdown table per metric: rows kappa, columns gamma.
std::string gain_scan_markdown(const std::vector<GainScanCell>& cells);

}  // namespace andi::sim
