#include "andi/aircraft/rigid_body.hpp"
#include "andi/core/require.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace andi::aircraft {
namespace {

void require_positive_property(double value, const char* name) {
  require_positive<RigidBodyError>(value, "rigid body (req~rigid-body-6dof~1)", name);
}

double quaternion_norm(const Quaternion& q) {
  const double n = q.norm();
  if (!std::isgreater(n, 0.0) || !std::isfinite(n)) {
    std::ostringstream os;
    os.precision(17);
    os << "rigid body (dsn~rigid-body-frames~1): attitude quaternion norm " << n << " is not positive and finite";
    throw RigidBodyError(os.str());
  }
  return n;
}

}  // namespace

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
Eigen::Matrix3d body_to_ned(const Quaternion& q_in) {
  const Quaternion q = q_in / quaternion_norm(q_in);
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  Eigen::Matrix3d R;
  R << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),   //
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
  return R;
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
Quaternion quaternion_from_euler(const EulerAngles& e) {
  const double cf = std::cos(0.5 * e.phi_rad), sf = std::sin(0.5 * e.phi_rad);
  const double ct = std::cos(0.5 * e.theta_rad), st = std::sin(0.5 * e.theta_rad);
  const double cp = std::cos(0.5 * e.psi_rad), sp = std::sin(0.5 * e.psi_rad);
  return {cf * ct * cp + sf * st * sp, sf * ct * cp - cf * st * sp, cf * st * cp + sf * ct * sp,
          cf * ct * sp - sf * st * cp};
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
EulerAngles euler_from_quaternion(const Quaternion& q_in) {
  const Quaternion q = q_in / quaternion_norm(q_in);
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  EulerAngles e;
  e.phi_rad = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  e.theta_rad = std::asin(std::clamp(2.0 * (w * y - x * z), -1.0, 1.0));
  e.psi_rad = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return e;
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
Quaternion quaternion_rate(const Quaternion& q, const Eigen::Vector3d& omega) {
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  const double p = omega(0), qr = omega(1), r = omega(2);
  return 0.5 *
         Quaternion(-x * p - y * qr - z * r, w * p + y * r - z * qr, w * qr + z * p - x * r, w * r + x * qr - y * p);
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
AirAngles air_angles(const Eigen::Vector3d& v) {
  AirAngles a;
  a.airspeed_m_s = v.norm();
  a.alpha_rad = std::atan2(v(2), v(0));
  a.beta_rad = a.airspeed_m_s > 0.0 ? std::asin(std::clamp(v(1) / a.airspeed_m_s, -1.0, 1.0)) : 0.0;
  return a;
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
Eigen::Vector3d body_velocity(const AirAngles& a) {
  const double cb = std::cos(a.beta_rad);
  return {a.airspeed_m_s * std::cos(a.alpha_rad) * cb, a.airspeed_m_s * std::sin(a.beta_rad),
          a.airspeed_m_s * std::sin(a.alpha_rad) * cb};
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~eq50-stability-axes~1]
StabilityAxisRates stability_axis_rates(double p, double r, double alpha) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  return {p * ca + r * sa, r * ca - p * sa};
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~eq50-stability-axes~1]
Eigen::Vector2d body_roll_yaw_rates(const StabilityAxisRates& s, double alpha) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  return {s.p_s_rad_s * ca - s.r_s_rad_s * sa, s.p_s_rad_s * sa + s.r_s_rad_s * ca};
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~inertia-ixz-sign~1]
RigidBodyInertia rigid_body_inertia(const f15::MassProperties& m) {
  return {m.mass_kg, m.ixx_kg_m2, m.iyy_kg_m2, m.izz_kg_m2, -m.ixz_kg_m2};
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~inertia-ixz-sign~1]
Eigen::Matrix3d inertia_tensor(const RigidBodyInertia& i) {
  Eigen::Matrix3d J;
  J << i.ixx_kg_m2, 0.0, -i.jxz_kg_m2,  //
      0.0, i.iyy_kg_m2, 0.0,            //
      -i.jxz_kg_m2, 0.0, i.izz_kg_m2;
  return J;
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
// [impl->dsn~inertia-ixz-sign~1]
RigidBodyDerivative rigid_body_derivative(const RigidBodyState& x, const Eigen::Vector3d& force,
                                          const Eigen::Vector3d& moment, const RigidBodyInertia& in,
                                          double gravity_m_s2) {
  require_positive_property(in.mass_kg, "mass [kg]");
  require_positive_property(in.ixx_kg_m2, "Ixx [kg m^2]");
  require_positive_property(in.iyy_kg_m2, "Iyy [kg m^2]");
  require_positive_property(in.izz_kg_m2, "Izz [kg m^2]");
  const double gamma = in.ixx_kg_m2 * in.izz_kg_m2 - in.jxz_kg_m2 * in.jxz_kg_m2;
  require_positive_property(gamma, "Ixx Izz - Jxz^2 [kg^2 m^4]");

  const Eigen::Matrix3d R = body_to_ned(x.attitude);
  const Eigen::Vector3d& v = x.velocity_body_m_s;
  const Eigen::Vector3d& w = x.rates_body_rad_s;
  RigidBodyDerivative d;
  d.position_ned_m_s = R * v;
  // R^T [0, 0, g] is g times the last row of R.
  const Eigen::Vector3d gravity_body = gravity_m_s2 * R.row(2).transpose();
  d.velocity_body_m_s2 = force / in.mass_kg + gravity_body - w.cross(v);
  d.attitude_per_s = quaternion_rate(x.attitude, w);
  // omega' = J^-1 (M - omega x J omega), J^-1 written out so that its zero pattern is exact.
  const double p = w(0), q = w(1), r = w(2);
  const Eigen::Vector3d Jw(in.ixx_kg_m2 * p - in.jxz_kg_m2 * r, in.iyy_kg_m2 * q, in.izz_kg_m2 * r - in.jxz_kg_m2 * p);
  const Eigen::Vector3d rhs = moment - w.cross(Jw);
  d.rates_body_rad_s2 = Eigen::Vector3d((in.izz_kg_m2 * rhs(0) + in.jxz_kg_m2 * rhs(2)) / gamma, rhs(1) / in.iyy_kg_m2,
                                        (in.jxz_kg_m2 * rhs(0) + in.ixx_kg_m2 * rhs(2)) / gamma);
  return d;
}

// [impl->req~rigid-body-6dof~1]
Eigen::Vector3d angular_momentum_ned(const RigidBodyState& x, const RigidBodyInertia& inertia) {
  return body_to_ned(x.attitude) * (inertia_tensor(inertia) * x.rates_body_rad_s);
}

// [impl->req~rigid-body-6dof~1]
double rotational_kinetic_energy(const RigidBodyState& x, const RigidBodyInertia& inertia) {
  return 0.5 * x.rates_body_rad_s.dot(inertia_tensor(inertia) * x.rates_body_rad_s);
}

}  // namespace andi::aircraft
