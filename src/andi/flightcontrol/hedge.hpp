#pragma once
// Pseudocontrol hedging of Section V.C.5 as the controller flies it: the achieved pseudocontrol of
// the estimated effector positions and the hedge in eq70's first form (req~eq69~1, req~eq70~1,
// dsn~eq70-hedge-form~1), which F15Controller::step calls with the estimate of
// limited_actuator_estimate (dsn~fig7-hedge-timing~1). eq70's second form and a one-call frame of
// PCH are paper_form::hedge_from_allocation and paper_form::pseudocontrol_hedging_frame
// (paper_forms.hpp). The hedge is in rad/s^2, channel order (roll p_s_dot, pitch alpha_ddot, yaw
// beta_ddot); it enters the reference models through design::reference_model_step
// (dsn~eq23-hedge-input~1).
#include <Eigen/Dense>

#include "andi/core/error.hpp"
#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// A non-finite entry of an input (named, with its index and value).
class HedgeInputError : public Error {
 public:
  using Error::Error;
};

// eq70's bracket: nu_hat = F_hat + G_hat A_hat + G_hat B_hat u2_hat, the pseudocontrol the
// estimated effector positions deliver according to the onboard model.
Eigen::Vector3d achieved_pseudocontrol(const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                       const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                       const EffectorVector& u2_hat);

// eq69: nu_h = nu - nu_hat (with nu_hat from achieved_pseudocontrol, eq70's first form).
Eigen::Vector3d hedge_signal(const Eigen::Vector3d& nu, const Eigen::Vector3d& nu_hat);

}  // namespace andi::flightcontrol
