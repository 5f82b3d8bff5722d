#include "andi/flightcontrol/measurements.hpp"

#include <cmath>
#include <sstream>

#include "andi/aircraft/rigid_body.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol {

// [impl->dsn~eq53-rate-feedback~1]
void require_usable(const Measurements& m) {
  constexpr const char* context = "F-15 controller measurements (dsn~eq53-rate-feedback~1)";
  require_finite<MeasurementError>(m.alpha_rad, context, "alpha [rad]");
  require_finite<MeasurementError>(m.beta_rad, context, "beta [rad]");
  require_finite<MeasurementError>(m.airspeed_m_s, context, "airspeed [m/s]");
  require_finite<MeasurementError>(m.p_rad_s, context, "p [rad/s]");
  require_finite<MeasurementError>(m.q_rad_s, context, "q [rad/s]");
  require_finite<MeasurementError>(m.r_rad_s, context, "r [rad/s]");
  require_finite<MeasurementError>(m.phi_rad, context, "phi [rad]");
  require_finite<MeasurementError>(m.theta_rad, context, "theta [rad]");
  require_finite<MeasurementError>(m.altitude_m, context, "altitude [m]");
  for (int i = 0; i < 3; ++i) {
    require_finite<MeasurementError>(m.specific_force_m_s2(i), context, "specific force [m/s^2] component");
  }
  if (!std::isgreater(m.airspeed_m_s, 0.0)) {
    std::ostringstream os;
    os.precision(17);
    os << context << ": airspeed = " << m.airspeed_m_s << " m/s must be positive";
    throw MeasurementError(os.str());
  }
}

// [impl->dsn~eq53-rate-feedback~1]
Eigen::Vector3d gravity_body_m_s2(double phi_rad, double theta_rad, double gravity_m_s2) {
  const double ct = std::cos(theta_rad);
  return gravity_m_s2 * Eigen::Vector3d(-std::sin(theta_rad), std::sin(phi_rad) * ct, std::cos(phi_rad) * ct);
}

// [impl->req~eq53~1]
// [impl->req~eq61~1]
// [impl->dsn~eq53-rate-feedback~1]
// [impl->dsn~eq50-stability-axes~1]
StageStates stage_states(const Measurements& m, double gravity_m_s2) {
  require_usable(m);
  const double sa = std::sin(m.alpha_rad), ca = std::cos(m.alpha_rad);
  const double sb = std::sin(m.beta_rad), cb = std::cos(m.beta_rad);
  const double V = m.airspeed_m_s;
  // Total external acceleration (force over mass, gravity included), body axes.
  const Eigen::Vector3d a = m.specific_force_m_s2 + gravity_body_m_s2(m.phi_rad, m.theta_rad, gravity_m_s2);

  StageStates s;
  const aircraft::StabilityAxisRates sr = aircraft::stability_axis_rates(m.p_rad_s, m.r_rad_s, m.alpha_rad);
  s.p_s_rad_s = sr.p_s_rad_s;
  s.q_rad_s = m.q_rad_s;
  s.r_s_rad_s = sr.r_s_rad_s;
  // dsn~eq54-stage1-derivation~1's exact relations.
  s.alpha_dot_rad_s = m.q_rad_s - s.p_s_rad_s * std::tan(m.beta_rad) + (-a(0) * sa + a(2) * ca) / (V * cb);
  s.beta_dot_rad_s = -s.r_s_rad_s + (-a(0) * ca * sb + a(1) * cb - a(2) * sa * sb) / V;
  s.airspeed_dot_m_s2 = a(0) * ca * cb + a(1) * sb + a(2) * sa * cb;
  const double sf = std::sin(m.phi_rad), cf = std::cos(m.phi_rad);
  const double st = std::sin(m.theta_rad), ct = std::cos(m.theta_rad);
  s.phi_dot_rad_s = m.p_rad_s + std::tan(m.theta_rad) * (m.q_rad_s * sf + m.r_rad_s * cf);
  s.theta_dot_rad_s = m.q_rad_s * cf - m.r_rad_s * sf;
  // h_dot = -(R v)_down = u sin theta - v sin phi cos theta - w cos phi cos theta.
  s.altitude_dot_m_s = V * (ca * cb * st - sb * sf * ct - sa * cb * cf * ct);
  return s;
}

}  // namespace andi::flightcontrol
