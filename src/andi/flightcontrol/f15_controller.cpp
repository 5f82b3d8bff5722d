#include "andi/flightcontrol/f15_controller.hpp"

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::flightcontrol {
namespace {

design::LinearDesign f15_linear_design(const F15ControllerConfig& c) {
  const auto& p = c.reference;
  return design::linear_design(
      {design::ChannelModel::first_order(p.roll_time_constant), design::ChannelModel::second_order(p.omega_n, p.zeta),
       design::ChannelModel::second_order(p.omega_n, p.zeta)},
      design::f15_lyapunov_weight(c.roll_lyapunov_weight, p), c.observer_speed, c.frame_s,
      design::ObserverStepping::zero_order_hold);
}

// The effective control that reproduces the trim deflections (nozzles centred at trim): the
// aileron, stabilator and rudder themselves.
Eigen::Vector3d trim_effective_control(const EffectorVector& trim) {
  return {trim[effector::aileron], trim[effector::stabilator], trim[effector::rudder]};
}

Eigen::Vector3d regulated_outputs(const Measurements& m, const StageStates& s) {
  return {s.p_s_rad_s, m.alpha_rad, m.beta_rad};
}

// One channel's eq13 terms at mu for the diagnosis (rank-one products: the Frobenius norm of
// a b^T is |a| |b|).
AdaptationTerms adaptation_terms(const Eigen::VectorXd& mu, const nn::NetworkEvaluation& at, double r,
                                 const nn::ShlWeights& w, const nn::AdaptiveElement& n, double kappa_factor) {
  const Eigen::VectorXd sigma_term = at.hidden.sigma_bar - at.hidden.sigma_prime * at.hidden.z;
  AdaptationTerms t;
  t.basis_gain = at.hidden.sigma_bar.dot(sigma_term);
  t.training_signal = r;
  t.W_training = sigma_term.norm() * std::abs(r);
  t.W_change = (w.W - n.initial.W).norm();
  t.V_change = (w.V - n.initial.V).norm();
  t.W_leakage = kappa_factor * n.gains.kappa_w * t.W_change;
  t.V_training = mu.norm() * std::abs(r) * (w.W.transpose() * at.hidden.sigma_prime).norm();
  t.V_leakage = kappa_factor * n.gains.kappa_v * t.V_change;
  return t;
}

}  // namespace

bool AdaptationDiagnostics::is_design() const {
  const AdaptationDiagnostics d;
  return network_on == d.network_on && hedge == d.hedge && e_modification == d.e_modification &&
         true_error == d.true_error && gamma_scale == d.gamma_scale && training_scale == d.training_scale &&
         nn_input_scale == d.nn_input_scale && nn_control_quotient_scale == d.nn_control_quotient_scale;
}

NnMeasurements nn_measurements(const Measurements& m, const StageStates& s) {
  return {m.alpha_rad, m.beta_rad, s.p_s_rad_s, s.q_rad_s, s.r_s_rad_s, m.phi_rad, m.theta_rad};
}

// [impl->dsn~sim-setup-initial-state~1]
// [impl->dsn~eq10-one-network-per-channel~1]
// [impl->dsn~f15-controller-parameters~1]
// [impl->dsn~sim-setup-nonadaptive~1]
F15Controller::F15Controller(const F15ControllerConfig& config, const Measurements& trim,
                             const EffectorVector& trim_effectors)
    : config_(config),
      design_(f15_linear_design(config)),
      networks_{channel_network(config.table1, 0, config.seed, config.seed + 1000, config.v0_scale,
                                config.diagnostics.gamma_scale),
                channel_network(config.table1, 1, config.seed + 1, config.seed + 1001, config.v0_scale,
                                config.diagnostics.gamma_scale),
                channel_network(config.table1, 2, config.seed + 2, config.seed + 1002, config.v0_scale,
                                config.diagnostics.gamma_scale)},
      weights_{networks_[0].initial, networks_[1].initial, networks_[2].initial},
      history_(f15_input_layout(config.table1.delay_s, config.diagnostics.nn_input_scale,
                                config.diagnostics.nn_control_quotient_scale),
               nn_measurements(trim, stage_states(trim, config.onboard.gravity_m_s2)).vector(),
               trim_effective_control(trim_effectors)),
      y_M_(design::initial_reference_state(design_.reference.r,
                                           regulated_outputs(trim, stage_states(trim, config.onboard.gravity_m_s2)))),
      E_hat_(Eigen::VectorXd::Zero(design_.reference.r.total())),
      u2_hat_(initial_actuator_estimate(trim_effectors, config.estimator)),
      u2_hat_rate_(EffectorVector::Zero()),
      u_e_previous_(trim_effective_control(trim_effectors)) {
  nn::validate(history_.layout(), config.table1.n1);
  nn::require_frame_delay(history_.layout(), config.frame_s);
  for (std::size_t i = 0; i < 3; ++i) networks_[i].enabled = config.adaptation && config.diagnostics.network_on[i];
  if (config.diagnostics.true_error && !config.adaptation) {
    throw Error("F-15 controller (dsn~f15-adaptation-diagnosis~1): training on the true error needs adaptation on");
  }
}

// [impl->dsn~f15-frame-order~1]
// [impl->req~fig5~1]
// [impl->req~fig1~1]
// [impl->req~fig8~1]
// [impl->dsn~ref-models-command-filter~1]
// [impl->dsn~sim-setup-nonadaptive~1]
// [impl->dsn~f15-adaptation-diagnosis~1]
// [impl->dsn~frame-no-heap~1]
F15Frame F15Controller::step(const Measurements& m, const F15Commands& commands, const Eigen::VectorXd* true_error) {
  const double T = config_.frame_s;
  const AdaptationDiagnostics& diag = config_.diagnostics;
  require_usable(m);
  if (diag.true_error && (true_error == nullptr || true_error->size() != y_M_.size())) {
    throw Error("F-15 controller (dsn~f15-adaptation-diagnosis~1): the true-error switch needs the true E (" +
                std::to_string(y_M_.size()) + " entries) at every frame");
  }
  F15Frame f;
  f.y_M = y_M_;
  f.E_hat = E_hat_;
  // (1) the stage rates and the regulated outputs from the measurements (eq50, eq53, eq61).
  const StageStates s = stage_states(m, config_.onboard.gravity_m_s2);
  const Eigen::Vector3d y = regulated_outputs(m, s);
  f.z = design::measured_error(design_.reference.r, y_M_, y);
  // (2) the NN outputs at mu_k, one scalar network per channel (dsn~eq10-one-network-per-channel~1).
  const Eigen::Matrix<double, 7, 1> nn_now = nn_measurements(m, s).vector();
  history_.assemble_into(nn_now, mu_);
  const Eigen::VectorXd& mu = mu_;
  std::array<nn::NetworkEvaluation, 3>& at = evaluations_;
  f.nu_ad.setZero();
  if (config_.adaptation) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (!networks_[i].enabled) continue;
      nn::evaluate_into(networks_[i].activation_potentials, weights_[i], mu, at[i]);
      f.nu_ad(static_cast<Eigen::Index>(i)) = at[i].nu_ad(0);
    }
  }
  // (3) the pseudocontrol of eq27 on the observer state (dsn~eq71-observer-estimate~1).
  const Eigen::Vector3d y_c = commands.vector();
  const design::Pseudocontrol pc = design::pseudocontrol(design_.gains, E_hat_, y_M_, y_c, f.nu_ad);
  f.nu_dc = pc.nu_dc;
  f.nu_rm = pc.nu_rm;
  f.nu = pc.nu;
  // (4) the onboard model about the previous frame's estimated positions (dsn~eq57-control-affine~1).
  f.model = inversion_model(config_.onboard, m, u2_hat_, u2_hat_rate_);
  // (5) scheduling from the margins at centred effectors (eq65, dsn~eq65-moment-margins~1), T_a
  // (eq64), eq68 with unusable axes held (dsn~eq68-unusable-axis~1), eq63, fig3.
  if (config_.thrust_vectoring)
    f.schedules = thrust_vector_schedules(moment_margins(f.model.B, EffectorVector::Zero()));
  const AllocationMatrix T_a = allocation_matrix(f.schedules);
  const HeldAxisControl solved =
      effective_control_holding_unusable_axes(f.nu, f.model.F, f.model.G, f.model.A, f.model.B, T_a, u_e_previous_);
  f.u_e = solved.u_e;
  f.held = solved.held;
  f.u1 = f.model.A + f.model.B * (T_a * f.u_e);
  f.allocated = allocated_effector_commands(T_a, f.u_e);
  f.commands = nozzle_limited_commands(f.allocated);
  // (6) the estimator and the hedge of this frame (fig7, eq69-eq70, dsn~fig7-hedge-timing~1), in
  // eq69's first form, which stays exact when an axis is held (dsn~eq70-hedge-form~1).
  const LimitedEstimate estimate = limited_actuator_estimate(u2_hat_, f.allocated, T, config_.estimator);
  f.u2_hat = estimate.u2;
  f.limited = estimate.limited;
  f.nu_h = config_.adaptation && diag.hedge
               ? hedge_signal(f.nu, achieved_pseudocontrol(f.model.F, f.model.G, f.model.A, f.model.B, f.u2_hat))
               : Eigen::Vector3d::Zero();
  // (7) every state to t_k+1 with the frame-k values: weights (eq13, per channel), reference
  // models with the hedge held (Fig. 7b), observer (eq33), NN history, estimator.
  for (std::size_t i = 0; i < 3; ++i) {
    f.W_norm[i] = weights_[i].W.norm();
    f.V_norm[i] = weights_[i].V.norm();
  }
  if (config_.adaptation) {
    const Eigen::VectorXd& E_train = diag.true_error ? *true_error : E_hat_;
    nn::training_signal_into(E_train, design_.P, design_.B, training_signal_);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!networks_[i].enabled) continue;
      Eigen::RowVectorXd& r_i = channel_training_signal_;
      r_i = diag.training_scale[i] * training_signal_.r.segment(static_cast<Eigen::Index>(i), 1);
      // e-modification: the leakage scaled by the channel's error norm (dsn~f15-adaptation-diagnosis~1),
      // on a copy of the gains (the design's frame uses them as they are).
      const nn::AdaptationGains* gains = &networks_[i].gains;
      nn::AdaptationGains e_modified;
      double kappa_factor = 1.0;
      if (diag.e_modification) {
        const auto channel = static_cast<Eigen::Index>(i);
        kappa_factor = E_train.segment(design_.reference.r.offset(channel), design_.reference.r.order(channel)).norm();
        e_modified = networks_[i].gains;
        e_modified.kappa_v *= kappa_factor;
        e_modified.kappa_w *= kappa_factor;
        gains = &e_modified;
      }
      f.terms[i] = adaptation_terms(mu, at[i], r_i(0), weights_[i], networks_[i], kappa_factor);
      nn::weight_rates_into(mu, at[i], r_i, weights_[i], networks_[i].initial, *gains, weight_law_workspaces_[i],
                            weight_rates_[i]);
      nn::euler_step_in_place(weights_[i], weight_rates_[i], T);
    }
  }
  y_M_ = design::reference_model_step(design_.reference, y_M_, y_c, f.nu_h, T);
  E_hat_ = design::observer_frame(design_, E_hat_, f.z);
  history_.push(nn_now, f.u_e);
  u2_hat_rate_ = (f.u2_hat - u2_hat_) / T;
  u2_hat_ = f.u2_hat;
  u_e_previous_ = f.u_e;
  return f;
}

}  // namespace andi::flightcontrol
