#include "andi/flightcontrol/paper_forms.hpp"

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/flightcontrol/stage_inversion.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol::paper_form {
namespace {

// G_hat B_hat (u2_command - u2_hat): the pseudocontrol the limited part of the command does not
// deliver; exactly zero when the estimate equals the command.
Eigen::Vector3d undelivered_pseudocontrol(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                          const EffectorVector& u2_command, const EffectorVector& u2_hat) {
  const EffectorVector limited_amount = u2_command - u2_hat;
  return G_hat * (B_hat * limited_amount);
}

constexpr const char* kEq70SecondForm = "hedge (req~eq70~1)";

}  // namespace

// [impl->req~eq50~1]
Eigen::Vector3d stage_one_controls(const InversionModel& model, const Eigen::Vector3d& nu,
                                   double min_reciprocal_condition) {
  return invert_stage(model.G, model.F, nu, min_reciprocal_condition, "req~eq50~1");
}

// [impl->req~eq51~1]
// [impl->req~eq57~1]
// [impl->dsn~eq51-u2-two-meanings~1]
Eigen::Vector3d conventional_effective_control(const InversionModel& model, const Eigen::Vector3d& u1,
                                               double min_reciprocal_condition) {
  return invert_stage(conventional_effectiveness(model.B), model.A, u1, min_reciprocal_condition, "req~eq57~1");
}

// [impl->req~eq67~1]
Eigen::Vector3d stage1_acceleration_commands(const Eigen::Vector3d& nu, const Eigen::Vector3d& F_hat,
                                             const Eigen::Matrix3d& G_hat) {
  const char* context = "stage-1 inversion (req~eq67~1)";
  require_finite_entries<InversionInputError>(nu, context, "nu");
  require_finite_entries<InversionInputError>(F_hat, context, "F_hat");
  require_finite_entries<InversionInputError>(G_hat, context, "G_hat");
  return detail::checked_factorization(G_hat, context, "G_hat").solve(nu - F_hat);
}

// [impl->req~eq66~1]
// [impl->dsn~eq68-invertibility~1]
Eigen::Vector3d stage2_effective_control(const Eigen::Vector3d& u1, const Eigen::Vector3d& A_hat,
                                         const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a) {
  const char* context = "stage-2 inversion with allocation (req~eq66~1)";
  require_finite_entries<InversionInputError>(u1, context, "u1");
  require_finite_entries<InversionInputError>(A_hat, context, "A_hat");
  require_finite_entries<InversionInputError>(B_hat, context, "B_hat");
  require_finite_entries<InversionInputError>(T_a, context, "T_a");
  const Eigen::Matrix3d BT_a = B_hat * T_a;
  detail::require_effectiveness_signs(BT_a, context);
  return detail::checked_factorization(BT_a, context, "B_hat T_a").solve(u1 - A_hat);
}

// [impl->req~fig5~1]
InvertedAndAllocated invert_and_allocate(const Eigen::Vector3d& nu, const Eigen::Vector3d& F_hat,
                                         const Eigen::Matrix3d& G_hat, const Eigen::Vector3d& A_hat,
                                         const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a) {
  InvertedAndAllocated out;
  out.effective_control = effective_control(nu, F_hat, G_hat, A_hat, B_hat, T_a);
  out.acceleration_commands = A_hat + B_hat * (T_a * out.effective_control);
  out.allocated = allocated_effector_commands(T_a, out.effective_control);
  out.commands = nozzle_limited_commands(out.allocated);
  return out;
}

// eq70, second form: G_hat B_hat (T_a u_e - u2_hat).
// [impl->req~eq70~1]
// [impl->dsn~eq70-hedge-form~1]
Eigen::Vector3d hedge_from_allocation(const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                      const AllocationMatrix& T_a, const Eigen::Vector3d& u_e,
                                      const EffectorVector& u2_hat) {
  require_finite_entries<HedgeInputError>(G_hat, kEq70SecondForm, "G_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70SecondForm, "B_hat");
  require_finite_entries<HedgeInputError>(T_a, kEq70SecondForm, "T_a");
  require_finite_entries<HedgeInputError>(u_e, kEq70SecondForm, "u_e");
  require_finite_entries<HedgeInputError>(u2_hat, kEq70SecondForm, "u2_hat");
  return undelivered_pseudocontrol(G_hat, B_hat, T_a * u_e, u2_hat);
}

// Estimator update, then the hedge of the same frame; zero hedge when PCH is off (sim-setup).
// [impl->req~eq69~1]
// [impl->req~eq70~1]
// [impl->dsn~eq70-hedge-form~1]
// [impl->dsn~fig7-hedge-timing~1]
HedgeFrame pseudocontrol_hedging_frame(Hedging hedging, const EffectorVector& u2_hat_previous,
                                       const Eigen::Matrix3d& G_hat, const EffectivenessMatrix& B_hat,
                                       const AllocationMatrix& T_a, const Eigen::Vector3d& u_e, double frame_period_s,
                                       const EstimatorModel& estimator) {
  require_finite_entries<HedgeInputError>(G_hat, kEq70SecondForm, "G_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70SecondForm, "B_hat");
  require_finite_entries<HedgeInputError>(T_a, kEq70SecondForm, "T_a");
  require_finite_entries<HedgeInputError>(u_e, kEq70SecondForm, "u_e");
  HedgeFrame frame;
  frame.u2_command = T_a * u_e;
  frame.u2_hat = actuator_estimate(u2_hat_previous, frame.u2_command, frame_period_s, estimator);
  frame.nu_h = hedging == Hedging::on ? undelivered_pseudocontrol(G_hat, B_hat, frame.u2_command, frame.u2_hat)
                                      : Eigen::Vector3d::Zero();
  return frame;
}

}  // namespace andi::flightcontrol::paper_form
