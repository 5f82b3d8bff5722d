#pragma once
// The rigid-body equations of motion over a flat, non-rotating Earth (req~rigid-body-6dof~1):
// NED position, body-axis velocity, the attitude as a unit quaternion (no singularity at any
// attitude), body-axis rates; and the frame conversions between body, NED, stability axes and
// the air angles (dsn~rigid-body-frames~1, dsn~inertia-ixz-sign~1). SI units, angles in rad.
#include <Eigen/Dense>

#include "andi/aircraft/f15_geometry.hpp"
#include "andi/core/error.hpp"

namespace andi::aircraft {

// A non-physical inertia or a non-finite rigid-body state (named, with its value).
class RigidBodyError : public Error {
 public:
  using Error::Error;
};

// The attitude quaternion [w, x, y, z] rotating body-axis vectors into NED: v_ned = R(q) v_body.
using Quaternion = Eigen::Vector4d;

// R(q) of the normalised q (q must be non-zero).
Eigen::Matrix3d body_to_ned(const Quaternion& q);

// Euler angles, the 3-2-1 sequence (yaw psi, pitch theta, roll phi), rad.
struct EulerAngles {
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  double psi_rad = 0.0;
};
Quaternion quaternion_from_euler(const EulerAngles& e);
// theta in [-pi/2, pi/2]; at theta = +-pi/2 phi and psi are not separable (the quaternion is).
EulerAngles euler_from_quaternion(const Quaternion& q);

// q_dot = (1/2) q (x) [0, omega] for body rates omega (rad/s).
Quaternion quaternion_rate(const Quaternion& q, const Eigen::Vector3d& omega_body);

// True airspeed, angle of attack and sideslip of a body-axis air-relative velocity:
// V = |v|, alpha = atan2(w, u), beta = asin(v / V); u = V cos a cos b, v = V sin b, w = V sin a cos b.
struct AirAngles {
  double airspeed_m_s = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
};
AirAngles air_angles(const Eigen::Vector3d& velocity_body);
Eigen::Vector3d body_velocity(const AirAngles& air);

// dsn~eq50-stability-axes~1: p_s = p cos a + r sin a, r_s = r cos a - p sin a (q_s = q), and back.
struct StabilityAxisRates {
  double p_s_rad_s = 0.0;
  double r_s_rad_s = 0.0;
};
StabilityAxisRates stability_axis_rates(double p_rad_s, double r_rad_s, double alpha_rad);
Eigen::Vector2d body_roll_yaw_rates(const StabilityAxisRates& s, double alpha_rad);  // [p, r]

// Mass and inertia about body axes through the CG in the form of the equations:
// J = [[Ixx, 0, -Jxz], [0, Iyy, 0], [-Jxz, 0, Izz]] with Jxz = integral of x z dm.
struct RigidBodyInertia {
  double mass_kg = 0.0;
  double ixx_kg_m2 = 0.0;
  double iyy_kg_m2 = 0.0;
  double izz_kg_m2 = 0.0;
  double jxz_kg_m2 = 0.0;
};
// dsn~inertia-ixz-sign~1: the printed ixz is the inertia tensor's entry, so Jxz = -ixz.
RigidBodyInertia rigid_body_inertia(const f15::MassProperties& m);
Eigen::Matrix3d inertia_tensor(const RigidBodyInertia& i);

struct RigidBodyState {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();     // north, east, down
  Eigen::Vector3d velocity_body_m_s = Eigen::Vector3d::Zero();  // u, v, w (no wind: air-relative)
  Quaternion attitude{1.0, 0.0, 0.0, 0.0};
  Eigen::Vector3d rates_body_rad_s = Eigen::Vector3d::Zero();  // p, q, r
};

struct RigidBodyDerivative {
  Eigen::Vector3d position_ned_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_body_m_s2 = Eigen::Vector3d::Zero();
  Quaternion attitude_per_s = Quaternion::Zero();
  Eigen::Vector3d rates_body_rad_s2 = Eigen::Vector3d::Zero();
};

// Flat Earth, gravity g down along NED z:
//   p_ned' = R v,  v' = F/m + R^T [0, 0, g] - omega x v,  q' = q (x) [0, omega] / 2,
//   omega' = J^-1 (M - omega x J omega),
// with F, M the external force and moment about the CG (body axes, gravity excluded).
RigidBodyDerivative rigid_body_derivative(const RigidBodyState& x, const Eigen::Vector3d& force_body_N,
                                          const Eigen::Vector3d& moment_body_Nm, const RigidBodyInertia& inertia,
                                          double gravity_m_s2);

// Invariants for tests: the angular momentum in NED, R J omega (N m s), and the rotational
// kinetic energy omega^T J omega / 2 (J).
Eigen::Vector3d angular_momentum_ned(const RigidBodyState& x, const RigidBodyInertia& inertia);
double rotational_kinetic_energy(const RigidBodyState& x, const RigidBodyInertia& inertia);

}  // namespace andi::aircraft
