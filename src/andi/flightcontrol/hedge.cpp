#include "andi/flightcontrol/hedge.hpp"

#include <cmath>
#include <sstream>

namespace andi::flightcontrol {
namespace {

// G_hat B_hat (u2_command - u2_hat): the pseudocontrol the limited part of the command does not
// deliver; exactly zero when the estimate equals the command.
Eigen::Vector3d undelivered_pseudocontrol(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                          const EffectorVector& u2_command, const EffectorVector& u2_hat) {
  const EffectorVector limited_amount = u2_command - u2_hat;
  return G_hat * (B_hat * limited_amount);
}

constexpr const char* kEq70 = "hedge (req~eq70~1)";

}  // namespace

// eq70, the bracket: F_hat + G_hat A_hat + G_hat B_hat u2_hat.
// [impl->req~eq70~1]
Eigen::Vector3d achieved_pseudocontrol(const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                       const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                       const EffectorVector& u2_hat) {
  require_finite_entries<HedgeInputError>(F_hat, kEq70, "F_hat");
  require_finite_entries<HedgeInputError>(G_hat, kEq70, "G_hat");
  require_finite_entries<HedgeInputError>(A_hat, kEq70, "A_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70, "B_hat");
  require_finite_entries<HedgeInputError>(u2_hat, kEq70, "u2_hat");
  return F_hat + G_hat * A_hat + G_hat * (B_hat * u2_hat);
}

// eq69: nu_h = nu - nu_hat.
// [impl->req~eq69~1]
Eigen::Vector3d hedge_signal(const Eigen::Vector3d& nu, const Eigen::Vector3d& nu_hat) {
  require_finite_entries<HedgeInputError>(nu, "hedge (req~eq69~1)", "nu");
  require_finite_entries<HedgeInputError>(nu_hat, "hedge (req~eq69~1)", "nu_hat");
  return nu - nu_hat;
}

// eq70, second form: G_hat B_hat (T_a u_e - u2_hat).
// [impl->req~eq70~1]
// [impl->dsn~eq70-hedge-form~1]
Eigen::Vector3d hedge_from_allocation(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                      const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                      const EffectorVector& u2_hat) {
  require_finite_entries<HedgeInputError>(G_hat, kEq70, "G_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70, "B_hat");
  require_finite_entries<HedgeInputError>(T_a, kEq70, "T_a");
  require_finite_entries<HedgeInputError>(u_e, kEq70, "u_e");
  require_finite_entries<HedgeInputError>(u2_hat, kEq70, "u2_hat");
  return undelivered_pseudocontrol(G_hat, B_hat, T_a * u_e, u2_hat);
}

// Estimator update, then the hedge of the same frame; zero hedge when PCH is off (sim-setup).
// [impl->req~eq69~1]
// [impl->req~eq70~1]
// [impl->dsn~eq70-hedge-form~1]
// [impl->dsn~fig7-hedge-timing~1]
HedgeFrame pseudocontrol_hedging_frame(Hedging hedging, const EffectorVector& u2_hat_previous,
                                       const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                       const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                       double frame_period_s, const EstimatorModel& estimator) {
  require_finite_entries<HedgeInputError>(G_hat, kEq70, "G_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70, "B_hat");
  require_finite_entries<HedgeInputError>(T_a, kEq70, "T_a");
  require_finite_entries<HedgeInputError>(u_e, kEq70, "u_e");
  HedgeFrame frame;
  frame.u2_command = T_a * u_e;
  frame.u2_hat = actuator_estimate(u2_hat_previous, frame.u2_command, frame_period_s, estimator);
  frame.nu_h = hedging == Hedging::on ? undelivered_pseudocontrol(G_hat, B_hat, frame.u2_command, frame.u2_hat)
                                      : Eigen::Vector3d::Zero();
  return frame;
}

}  // namespace andi::flightcontrol
