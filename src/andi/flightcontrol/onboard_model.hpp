#pragma once
// The F-15 controller's onboard model (Section V.C.1-V.C.2): the stage-1 dynamics of
// alpha, beta and p_s (eq54, eq56) and the stage-2 dynamics of the stability-axis rates over
// the eight effectors (eq55, eq57-eq60), on the baseline aerodynamics of the public model,
// the mass properties, CG and engine geometry, and the measurements only (the wall of docs/architecture.md:
// no unsteady term, no damping modification, no plant state). The six simplifying
// assumptions of inv-asm are switches: all on is the controller's model (F-hat, G-hat, A-hat,
// B-hat of eq68), all off is the full-scale model of eq54/eq55.
#include <Eigen/Dense>

#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/f15_propulsion.hpp"
#include "andi/aircraft/f15_weight_and_balance.hpp"
#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/measurements.hpp"

namespace andi::flightcontrol {

// A non-finite effector position or rate, or an unusable configuration (named, with its value).
class OnboardModelError : public Error {
 public:
  using Error::Error;
};

// inv-asm, as read by dsn~inv-asm-reading~1. true = the assumption is applied.
struct InversionAssumptions {
  bool small_sideslip = true;           // 1) sin b = 0, cos b = 1 in the force terms of alpha_dot, beta_dot
  bool zero_ixz = true;                 // 2) I_xz = 0
  bool no_thrust_vector_forces = true;  // 3) nozzle deflections do not move the force in alpha_dot, beta_dot
  bool no_surface_forces = true;        // 4) no surface-deflection, Y(alpha), X(beta), rate-dependent force terms
  bool constant_airspeed = true;        // 5) V_dot = 0 (and qbar_dot = 0)
  bool no_cross_effectiveness = true;   // 6) N_da = L_dr = 0, eq60's zero pattern, no L_r r_s, N_p p_s
  static InversionAssumptions none() { return {false, false, false, false, false, false}; }
};

// What the controller knows of the aircraft: the truth's mass, inertia, CG (RSS is a known
// design feature, dsn~eq47-rss~1), engine geometry and constant thrust, and gravity; the
// simulation copies them from the truth's configuration (aircraft::f15::onboard_config_for,
// dsn~truth-controller-inputs~1).
struct OnboardModelConfig {
  aircraft::f15::MassProperties mass_properties = aircraft::f15::plant_mass_properties;
  double cg_mac_fraction = aircraft::f15::rss_cg_mac_fraction;
  aircraft::f15::EngineGeometry engines;
  double thrust_N = 0.0;  // total of both engines (the trim thrust, sim-setup)
  double gravity_m_s2 = aircraft::f15::standard_gravity_m_s2;
  InversionAssumptions assumptions;
};

// eq49: the joint stage state [x1; x2] = [alpha, alpha_dot, beta, beta_dot, phi, theta, V; p_s, q, r_s].
inline constexpr int stage_one_state_size = 7;
inline constexpr int joint_stage_state_size = 10;
using JointStageState = Eigen::Matrix<double, joint_stage_state_size, 1>;
JointStageState joint_stage_state(const Measurements& m, const StageStates& s);
// y1 = C1 [x1; x2] = [p_s, alpha_dot, beta_dot] (dsn~eq49-stage1-output~1), y2 = C2 x2 = x2.
Eigen::Matrix<double, 3, joint_stage_state_size> stage_one_output_selection();
Eigen::Matrix3d stage_two_output_selection();

// eq54: x1_dot = f1 + g1 u1, u1 = [p_s_dot, q_dot, r_s_dot] (eq50), rows in x1's order.
struct StageOneDynamics {
  Eigen::Matrix<double, stage_one_state_size, 1> f = Eigen::Matrix<double, stage_one_state_size, 1>::Zero();
  Eigen::Matrix<double, stage_one_state_size, 3> g = Eigen::Matrix<double, stage_one_state_size, 3>::Zero();
};

// eq58-eq60: x2_dot = A + B u2, linearised about the estimated positions (dsn~eq57-control-affine~1).
struct StageTwoModel {
  Eigen::Vector3d A = Eigen::Vector3d::Zero();          // rad/s^2
  EffectivenessMatrix B = EffectivenessMatrix::Zero();  // rad/s^2 per rad
};

// eq68's onboard quantities: y1_dot = F + G u1 (eq56, eq67), x2_dot = A + B u2 (eq58).
struct InversionModel {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  Eigen::Vector3d A = Eigen::Vector3d::Zero();
  EffectivenessMatrix B = EffectivenessMatrix::Zero();
};

// Everything the onboard model computes at one frame.
struct OnboardEvaluation {
  StageStates states;
  StageOneDynamics stage_one;
  StageTwoModel stage_two;
  InversionModel inversion;
  // The terms that assumption 6 removes from A (rad/s^2): L_r r_s and N_p p_s of dsn~inv-asm-reading~1.
  double cross_damping_roll_rad_s2 = 0.0;
  double cross_damping_yaw_rad_s2 = 0.0;
};

// The onboard model at the measured state, linearised about the estimated effector positions of
// the previous frame; the estimated effector rates enter only where assumptions 3 or 4 are off
// (the chain rule through surface and nozzle forces).
OnboardEvaluation evaluate_onboard_model(const OnboardModelConfig& config, const Measurements& m,
                                         const EffectorVector& positions, const EffectorVector& rates);
InversionModel inversion_model(const OnboardModelConfig& config, const Measurements& m, const EffectorVector& positions,
                               const EffectorVector& rates);

// The onboard loads at a measured state and effector positions, body axes: aerodynamic
// (aero_loads of the baseline model, moments about the CG) plus thrust (thrust_loads).
struct OnboardLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};
OnboardLoads onboard_loads(const OnboardModelConfig& config, const Measurements& m, const EffectorVector& positions);

// The onboard stability-axis angular accelerations [p_s_dot, q_dot, r_s_dot] at the positions,
// nonlinear in them (Euler's equations with the config's I_xz unless assumption 2, rotated by
// dsn~eq50-stability-axes~1 with the measured alpha_dot); what A + B u2 approximates.
Eigen::Vector3d onboard_stability_accelerations(const OnboardModelConfig& config, const Measurements& m,
                                                const EffectorVector& positions);

}  // namespace andi::flightcontrol
