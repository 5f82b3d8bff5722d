#include "andi/design/linear_design.hpp"

#include "andi/design/discretization.hpp"

namespace andi::design {

LinearDesign linear_design(std::vector<ChannelModel> channels, const Eigen::MatrixXd& Q, double k_obs,
                           double frame_s) {
  ReferenceModel reference = reference_model(std::move(channels));
  MatchingGains gains = matching_gains(reference);
  ObserverDesign observer = observer_design(reference, k_obs);
  Eigen::MatrixXd P = reference_lyapunov_matrix(reference, Q);
  Eigen::MatrixXd B = integrator_chain(reference.r).B;
  LinearDesign d{std::move(reference), std::move(gains), std::move(observer), std::move(P), std::move(B), frame_s};
  require_forward_euler_stable(d.reference.A_M, frame_s, "reference model (req~eq23~1)");
  require_forward_euler_stable(d.observer.A_tilde, frame_s, "observer (req~eq34~1)");
  require_stable_observer_error(d.reference, d.observer, d.gains);
  return d;
}

}  // namespace andi::design
