#pragma once
// The inversion of one control-affine stage (eq52), and the 3x3 effectiveness of the three
// conventional effectors (eq57). The paper's step-by-step uses of it, stage 1 for the commanded
// stability-axis accelerations u1 (eq50, eq67) and stage 2 with the conventional effectors only
// (eq51, eq57), are paper_form::stage_one_controls and paper_form::conventional_effective_control
// (paper_forms.hpp); the controller flies eq68 (effective_control.hpp), both stages in one solve
// with all eight effectors.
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

// eq57: the 3x3 effectiveness of the conventional effectors (aileron, stabilator, rudder),
// columns of eq60's B.
Eigen::Matrix3d conventional_effectiveness(const EffectivenessMatrix& B);

}  // namespace andi::flightcontrol
