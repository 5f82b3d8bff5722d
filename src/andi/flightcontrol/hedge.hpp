#pragma once
// Pseudocontrol hedging of Section V.C.5: the achieved pseudocontrol of the estimated effector
// positions and the hedge (req~eq69~1, req~eq70~1, dsn~eq70-hedge-form~1), and one frame of PCH
// with the switch of sim-setup and the timing of dsn~fig7-hedge-timing~1. The hedge is in
// rad/s^2, channel order (roll p_s_dot, pitch alpha_ddot, yaw beta_ddot); it enters the
// reference models through design::reference_model_step (dsn~eq23-hedge-input~1).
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

// sim-setup: "PCH is used only when adaptation is employed".
enum class Hedging { off, on };

// eq70's bracket: nu_hat = F_hat + G_hat A_hat + G_hat B_hat u2_hat, the pseudocontrol the
// estimated effector positions deliver according to the onboard model.
Eigen::Vector3d achieved_pseudocontrol(const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                       const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                       const EffectorVector& u2_hat);

// eq69: nu_h = nu - nu_hat (with nu_hat from achieved_pseudocontrol, eq70's first form).
Eigen::Vector3d hedge_signal(const Eigen::Vector3d& nu, const Eigen::Vector3d& nu_hat);

// eq70's second form (dsn~eq70-hedge-form~1): nu_h = G_hat B_hat (T_a u_e - u2_hat), with the
// G_hat, B_hat, T_a that produced u_e by eq68 in the same frame; exactly zero when
// u2_hat = T_a u_e.
Eigen::Vector3d hedge_from_allocation(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                      const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                      const EffectorVector& u2_hat);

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
HedgeFrame pseudocontrol_hedging_frame(Hedging hedging, const EffectorVector& u2_hat_previous,
                                       const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                       const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                       double frame_period_s, const EstimatorModel& estimator = {});

}  // namespace andi::flightcontrol
