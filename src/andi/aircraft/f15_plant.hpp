#pragma once
// The simulated F-15 ACTIVE, the truth (req~rigid-body-6dof~1, req~truth-loads~1): the
// rigid-body equations with the public aerodynamics at the chosen CG, the unsteady pitch term,
// the high-alpha damping modification, two constant-thrust engines with vectoring nozzles and
// the actuators, as one state vector integrated by RK4; and the derived signals the controller
// needs (alpha_dot, beta_dot, Mach, dynamic pressure, stability-axis rates, Euler angles).
#include <Eigen/Dense>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/f15_effectors.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/f15_propulsion.hpp"
#include "andi/aircraft/f15_truth_aero.hpp"
#include "andi/aircraft/f15_weight_and_balance.hpp"
#include "andi/aircraft/rigid_body.hpp"
#include "andi/aircraft/truth_side.hpp"
#include "andi/core/error.hpp"

namespace andi::aircraft::f15 {

// A non-finite state entry, a state of the wrong size or an unusable configuration (named,
// with its value).
class PlantStateError : public Error {
 public:
  using Error::Error;
};

struct PlantConfig {
  MassProperties mass_properties = plant_mass_properties;
  double cg_mac_fraction = rss_cg_mac_fraction;  // baseline_cg_mac_fraction: no RSS
  TruthAeroOptions aero;
  bool aerodynamics = true;  // false removes every aerodynamic load (tests)
  double thrust_N = 0.0;     // total of both engines, held constant (set by the trim)
  EngineGeometry engines;
  ActuatorBandwidths actuators;
  double gravity_m_s2 = standard_gravity_m_s2;
};

// The order of the state vector. Position NED (m), body velocity (m/s), attitude quaternion
// [w, x, y, z], body rates (rad/s), the lag state x_alpha (rad s), the 8 actuator positions
// (rad) in the order of ActuatorPositions.
namespace plant_index {
inline constexpr int north = 0, east = 1, down = 2;
inline constexpr int u = 3, v = 4, w = 5;
inline constexpr int qw = 6, qx = 7, qy = 8, qz = 9;
inline constexpr int p = 10, q = 11, r = 12;
inline constexpr int x_alpha = 13;
inline constexpr int aileron = 14, stabilator_left = 15, stabilator_right = 16, rudder = 17;
inline constexpr int nozzle_pitch_left = 18, nozzle_yaw_left = 19, nozzle_pitch_right = 20, nozzle_yaw_right = 21;
inline constexpr int size = 22;
}  // namespace plant_index

// The state, or its derivative, in plant_index order: fixed-size, so that the RK4 stages and the
// right-hand side need no heap (dsn~frame-no-heap~1). The functions below read any vector of
// doubles (Eigen::Ref, no copy) and check its size.
using PlantStateVector = Eigen::Matrix<double, plant_index::size, 1>;

struct PlantState {
  RigidBodyState body;
  double x_alpha_rad_s = 0.0;
  ActuatorPositions actuators;
};
Eigen::VectorXd plant_state_vector(const PlantState& s);
PlantState plant_state_from_vector(const Eigen::Ref<const Eigen::VectorXd>& x);

// The signals derived from the state and its derivative.
struct PlantOutputs {
  double airspeed_m_s = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double airspeed_dot_m_s2 = 0.0;
  double alpha_dot_rad_s = 0.0;
  double beta_dot_rad_s = 0.0;
  double p_rad_s = 0.0, q_rad_s = 0.0, r_rad_s = 0.0;
  double p_s_rad_s = 0.0, r_s_rad_s = 0.0;  // stability axes (dsn~eq50-stability-axes~1)
  EulerAngles euler;
  double altitude_m = 0.0;  // geometric, -down
  double mach = 0.0;        // 0 with the aerodynamics removed
  double dynamic_pressure_Pa = 0.0;
  Effectors effectors;  // the achieved positions
};

struct PlantEvaluation {
  PlantStateVector derivative = PlantStateVector::Zero();
  PlantOutputs outputs;
  TruthAeroLoads aero;  // zero with the aerodynamics removed
  PropulsionLoads thrust;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // total external force without gravity, body axes
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // total moment about the CG, body axes
};

// The plant's right-hand side for a held effector command (zero-order hold over a step).
PlantEvaluation evaluate_plant(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                               const Effectors& command);
PlantStateVector plant_derivative(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                                  const Effectors& command);

// One RK4 step of length h (andi::rk4_step), then the attitude quaternion renormalised
// (dsn~rigid-body-frames~1). Requires h times the largest actuator bandwidth <= 1
// (dsn~actuator-rate-limit-form~1).
PlantStateVector plant_step(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Effectors& command, double h);

// The CG station and the moment-reference offset of a configuration.
double cg_station_m(const PlantConfig& config);
MomentReferenceOffset cg_offset(const PlantConfig& config);

}  // namespace andi::aircraft::f15
