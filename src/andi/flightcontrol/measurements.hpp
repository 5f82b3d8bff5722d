#pragma once
// What the F-15 controller reads each frame, and the stage quantities of the two-stage
// inversion derived from it (req~eq53~1, req~eq61~1, dsn~eq50-stability-axes~1,
// dsn~eq53-rate-feedback~1). SI: angles in rad, rates in rad/s, m, m/s, m/s^2.
#include <Eigen/Dense>

#include "andi/core/error.hpp"

namespace andi::flightcontrol {

// A non-finite measurement or a non-positive airspeed (named, with its value).
class MeasurementError : public Error {
 public:
  using Error::Error;
};

// One frame of measurements. An ideal sensor set (Section VI simulates no sensor dynamics or
// errors) gives the truth's air data (true airspeed, alpha = atan2(w, u), beta = asin(v/V)),
// body rates, the 3-2-1 Euler angles phi and theta, the geometric altitude, and the body-axis
// specific force of an accelerometer at the CG: the total external force without gravity
// (aerodynamic plus thrust) divided by the mass.
struct Measurements {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double airspeed_m_s = 0.0;
  double p_rad_s = 0.0;
  double q_rad_s = 0.0;
  double r_rad_s = 0.0;
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  double altitude_m = 0.0;
  Eigen::Vector3d specific_force_m_s2 = Eigen::Vector3d::Zero();
};

// Throws MeasurementError unless every entry is finite and the airspeed is positive.
void require_usable(const Measurements& m);

// The gravitational acceleration in body axes, g [-sin theta, sin phi cos theta, cos phi cos theta].
Eigen::Vector3d gravity_body_m_s2(double phi_rad, double theta_rad, double gravity_m_s2);

// The rates the stages need, from one frame of measurements.
struct StageStates {
  double p_s_rad_s = 0.0;  // stability-axis roll rate
  double q_rad_s = 0.0;
  double r_s_rad_s = 0.0;  // stability-axis yaw rate
  double alpha_dot_rad_s = 0.0;
  double beta_dot_rad_s = 0.0;
  double airspeed_dot_m_s2 = 0.0;
  double phi_dot_rad_s = 0.0;
  double theta_dot_rad_s = 0.0;
  double altitude_dot_m_s = 0.0;

  Eigen::Vector3d x2() const { return {p_s_rad_s, q_rad_s, r_s_rad_s}; }               // eq61
  Eigen::Vector3d y1() const { return {p_s_rad_s, alpha_dot_rad_s, beta_dot_rad_s}; }  // eq53
  Eigen::Vector3d y2() const { return x2(); }                                          // eq53
};

// p_s, r_s by dsn~eq50-stability-axes~1; alpha_dot, beta_dot, V_dot from the kinematic
// relations with the measured specific force plus gravity (dsn~eq53-rate-feedback~1);
// phi_dot, theta_dot, h_dot from the Euler-angle and flat-earth kinematics.
StageStates stage_states(const Measurements& m, double gravity_m_s2);

}  // namespace andi::flightcontrol
