#include "andi/controller/output_feedback_controller.hpp"

namespace andi::controller {

ControllerState initial_controller_state(const design::LinearDesign& design, const nn::AdaptiveElement& adaptive,
                                         const Eigen::VectorXd& y0) {
  return {design::initial_reference_state(design.reference.r, y0), Eigen::VectorXd::Zero(design.reference.r.total()),
          adaptive.initial};
}

// [impl->dsn~fig1-frame-order~1]
// [impl->req~fig1~1]
FrameOutput controller_frame(const design::LinearDesign& design, const nn::AdaptiveElement& adaptive,
                             const ndi::OnboardModel& model, const ControllerState& state, const FrameInput& in) {
  const double T = design.frame_s;
  FrameOutput out;
  // (2) the innovation from the reference state at t_k and the measured outputs.
  out.z = design::measured_error(design.reference.r, state.y_M, in.y);
  // (3) the NN output at mu_k (zero without adaptation).
  const Eigen::Index m = design.reference.r.channels();
  nn::NetworkEvaluation nn_at;
  Eigen::VectorXd nu_ad = Eigen::VectorXd::Zero(m);
  if (adaptive.enabled) {
    nn_at = nn::evaluate(adaptive.activation_potentials, state.weights, in.mu);
    nu_ad = nn_at.nu_ad;
  }
  // (4) eq27 and (5) the inverse of eq4.
  out.pseudocontrol = design::pseudocontrol(design.gains, state.E_hat, state.y_M, in.y_c, nu_ad);
  out.u = model.inverse(in.meas, out.pseudocontrol.nu);
  // (7) the controller states advance with the frame-k values.
  out.training_signal = nn::training_signal(state.E_hat, design.P, design.B);
  // The raw command drives the hedged reference model directly: it is the command filter of
  // Fig. 1. [impl->dsn~fig1-command-filter~1]
  out.next.y_M = design::reference_model_step(design.reference, state.y_M, in.y_c, in.nu_h, T);
  out.next.E_hat = design::observer_step(design.reference, design.observer, state.E_hat, out.z, T);
  out.next.weights =
      adaptive.enabled
          ? nn::euler_step(
                state.weights,
                nn::weight_rates(in.mu, nn_at, out.training_signal, state.weights, adaptive.initial, adaptive.gains), T)
          : state.weights;
  return out;
}

}  // namespace andi::controller
