#pragma once
// The paper's forms that the flight path does not call. Sections V.B-V.C print some equations
// twice or step by step (eq50 and eq51 with the three conventional effectors, eq66 and eq67 as
// two solves, fig5 as one chain, eq70's second form); F15Controller::step flies one form of
// each, and the others live here, tested and traced, so that a reader of the flight path is not
// misled into them. Each function names, in one line, what flies instead. The oracle and the
// tests use them as second routes to the same numbers (docs/architecture.md, "What flies").
#include <Eigen/Dense>

#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/onboard_model.hpp"

namespace andi::flightcontrol::paper_form {

// ---- Two-stage inversion, step by step (stage_inversion.hpp's invert_stage underneath) ----

// eq50 / eq67: u1 = G^-1 (nu - F), nu = [p_s_dot, alpha_ddot, beta_ddot] commanded (rad/s^2).
// Flies instead: effective_control_holding_unusable_axes (eq68, both stages in one solve).
Eigen::Vector3d stage_one_controls(const InversionModel& model, const Eigen::Vector3d& nu,
                                   double min_reciprocal_condition);

// eq51 with eq57: u_e = [delta_ac, delta_ec, delta_rc] = B3^-1 (u1 - A), rad, with the three
// conventional effectors only (conventional_effectiveness).
// Flies instead: effective_control_holding_unusable_axes (eq68 with T_a, all eight effectors).
Eigen::Vector3d conventional_effective_control(const InversionModel& model, const Eigen::Vector3d& u1,
                                               double min_reciprocal_condition);

// eq67: u1 = G_hat^-1 (nu - F_hat), the stability-axis acceleration commands [rad/s^2]; G_hat
// must pass the reciprocal-condition check.
// Flies instead: effective_control_holding_unusable_axes (u1 is logged as A_hat + B_hat T_a u_e).
Eigen::Vector3d stage1_acceleration_commands(const Eigen::Vector3d& pseudocontrol, const Eigen::Vector3d& F_hat,
                                             const Eigen::Matrix3d& G_hat);

// eq66: u_e = (B_hat T_a)^-1 (u1 - A_hat), rad; B_hat T_a must pass dsn~eq68-invertibility~1.
// Flies instead: effective_control_holding_unusable_axes (eq68, one solve).
Eigen::Vector3d stage2_effective_control(const Eigen::Vector3d& acceleration_commands, const Eigen::Vector3d& A_hat,
                                         const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a);

// ---- fig5 as one chain ----

// fig5's signals of one frame.
struct InvertedAndAllocated {
  Eigen::Vector3d acceleration_commands;  // u1 = A_hat + B_hat T_a u_e (eq66), rad/s^2
  Eigen::Vector3d effective_control;      // u_e (eq68), rad
  EffectorVector allocated;               // T_a u_e (eq63), rad: what the hedge compares with
  EffectorVector commands;                // the allocated commands after the nozzle limit (fig3)
};

// fig5: eq68 (effective_control, which throws where an axis is unusable), then eq63, then the
// nozzle priority of fig3; u1 is reported as eq66 gives it for the returned u_e.
// Flies instead: F15Controller::step stage (5): effective_control_holding_unusable_axes, then
// allocated_effector_commands and nozzle_limited_commands.
InvertedAndAllocated invert_and_allocate(const Eigen::Vector3d& pseudocontrol, const Eigen::Vector3d& F_hat,
                                         const Eigen::Matrix3d& G_hat, const Eigen::Vector3d& A_hat,
                                         const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a);

// ---- eq70's second form ----

// eq70's second form (dsn~eq70-hedge-form~1): nu_h = G_hat B_hat (T_a u_e - u2_hat), with the
// G_hat, B_hat, T_a that produced u_e by eq68 in the same frame; exactly zero when
// u2_hat = T_a u_e.
// Flies instead: hedge_signal(nu, achieved_pseudocontrol(...)), eq69 with eq70's first form.
Eigen::Vector3d hedge_from_allocation(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                      const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                      const EffectorVector& u2_hat);

// sim-setup: "PCH is used only when adaptation is employed".
enum class Hedging { off, on };

// What one frame of PCH produces.
struct HedgeFrame {
  EffectorVector u2_command;  // T_a u_e (eq63), before the nozzle priority: what the estimator is driven with
                              // (the actuators receive it after nozzle_limited_commands, fig3)
  EffectorVector u2_hat;      // the actuator estimate of this frame (Fig. 7a)
  Eigen::Vector3d nu_h;       // the hedge of this frame; zero with Hedging::off
};

// Frame k after the inversion and allocation (dsn~fig7-hedge-timing~1): the estimator moves from
// u2_hat,k-1 toward T_a u_e,k, then nu_h,k = G_hat B_hat (T_a u_e,k - u2_hat,k). The caller
// propagates the reference models from t_k to t_k+1 with this nu_h,k held. The estimator runs
// with Hedging::off too (its estimate is the onboard model's linearization point); only the
// hedge is then zero.
// Flies instead: F15Controller::step stage (6): limited_actuator_estimate, then hedge_signal with
// achieved_pseudocontrol (eq70's first form, exact when an axis is held).
HedgeFrame pseudocontrol_hedging_frame(Hedging hedging, const EffectorVector& u2_hat_previous,
                                       const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                       const AllocationMatrix& T_a, const Eigen::Vector3d& u_e, double frame_period_s,
                                       const EstimatorModel& estimator = {});

}  // namespace andi::flightcontrol::paper_form
