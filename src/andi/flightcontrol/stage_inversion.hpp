#pragma once
// The inversion of one control-affine stage (eq52) and its two uses at one frame: stage 1 for
// the commanded stability-axis accelerations u1 (eq50, eq67) and, with the three conventional
// effectors only, stage 2 for the effective control u_e (eq51, eq57). The eight-effector stage 2
// with allocation (eq66, eq68) is built on the same function.
#include <Eigen/Dense>

#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/onboard_model.hpp"

namespace andi::flightcontrol {

// Cb is singular or too badly conditioned to invert; the message names the item and the
// reciprocal condition number.
class SingularInversionError : public Error {
 public:
  using Error::Error;
};

// eq52: u = (C b)^-1 (nu - C a), solved by LU with partial pivoting. Throws
// SingularInversionError (naming `item`) when the LU's estimate of the reciprocal 1-norm
// condition number of Cb is below min_reciprocal_condition (or Cb is not finite).
Eigen::Vector3d invert_stage(const Eigen::Matrix3d& Cb, const Eigen::Vector3d& Ca, const Eigen::Vector3d& nu,
                             double min_reciprocal_condition, const char* item = "req~eq52~1");

// eq50 / eq67: u1 = G^-1 (nu - F), nu = [p_s_dot, alpha_ddot, beta_ddot] commanded (rad/s^2).
Eigen::Vector3d stage_one_controls(const InversionModel& model, const Eigen::Vector3d& nu,
                                   double min_reciprocal_condition);

// eq57: the 3x3 effectiveness of the conventional effectors (aileron, stabilator, rudder),
// columns of eq60's B.
Eigen::Matrix3d conventional_effectiveness(const EffectivenessMatrix& B);

// eq51 with eq57: u_e = [delta_ac, delta_ec, delta_rc] = B3^-1 (u1 - A), rad.
Eigen::Vector3d conventional_effective_control(const InversionModel& model, const Eigen::Vector3d& u1,
                                               double min_reciprocal_condition);

}  // namespace andi::flightcontrol
