#include "andi/design/linear_design.hpp"

#include "andi/design/discretization.hpp"

namespace andi::design {

LinearDesign linear_design(std::vector<ChannelModel> channels, const Eigen::MatrixXd& Q, double k_obs, double frame_s,
                           ObserverStepping stepping) {
  ReferenceModel reference = reference_model(std::move(channels));
  MatchingGains gains = matching_gains(reference);
  ObserverDesign observer = observer_design(reference, k_obs);
  Eigen::MatrixXd P = reference_lyapunov_matrix(reference, Q);
  Eigen::MatrixXd B = integrator_chain(reference.r).B;
  LinearDesign d{
      std::move(reference), std::move(gains), std::move(observer), std::move(P), std::move(B), frame_s, stepping, {}};
  require_forward_euler_stable(d.reference.A_M, frame_s, "reference model (req~eq23~1)");
  if (stepping == ObserverStepping::forward_euler) {
    require_forward_euler_stable(d.observer.A_tilde, frame_s, "observer (req~eq34~1)");
    const Eigen::Index n = d.observer.A_tilde.rows();
    d.discrete_observer = {Eigen::MatrixXd::Identity(n, n) + frame_s * d.observer.A_tilde, frame_s * d.observer.F};
  } else {
    d.discrete_observer = zero_order_hold_observer(d.observer, frame_s);
  }
  require_stable_observer_error(d.reference, d.observer, d.gains);
  return d;
}

Eigen::VectorXd observer_frame(const LinearDesign& design, const Eigen::VectorXd& E_hat, const Eigen::VectorXd& z) {
  return observer_step(design.discrete_observer, E_hat, z);
}

}  // namespace andi::design
