#pragma once
// The assembled F-15 ACTIVE controller of Sections V-VI as one discrete 100 Hz frame
// (req~fig5~1, dsn~f15-frame-order~1): three channels y = (p_s, alpha, beta) with r = (1, 2, 2),
// hedged reference models (ref-models, Fig. 7b), observer (eq33), one SHL network per channel
// (Table 1), pseudocontrol (eq27, eq71), the two-stage inversion on the onboard model (eq56-eq60,
// eq68), allocation with thrust-vector scheduling and nozzle priority (eq63-eq65, fig3), the
// actuator estimator and the hedge (fig7, eq70). It reads measurements and commands only; its
// outputs are the eight effector commands and every internal signal for the logs.
#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "andi/design/f15_channels.hpp"
#include "andi/design/linear_design.hpp"
#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/f15_adaptation.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/flightcontrol/measurements.hpp"
#include "andi/flightcontrol/onboard_model.hpp"
#include "andi/nn/input_history.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::flightcontrol {

// Diagnostic switches of the adaptive element (dsn~f15-adaptation-diagnosis~1). The defaults are
// the design; each switch changes one thing, for the ablations of that item, and none is a
// calibrated choice.
// [impl->dsn~f15-adaptation-diagnosis~1]
struct AdaptationDiagnostics {
  std::array<bool, 3> network_on{true, true,
                                 true};  // per channel (p_s, alpha, beta): false gives nu_ad = 0, weights frozen
  bool hedge = true;                     // false: no PCH (nu_h = 0) while the networks adapt
  bool e_modification = false;           // leakage kappa ||E_hat_i|| (W - W0), (V - V0) in place of sigma-modification
  bool true_error = false;               // train on the true E (given to step()) in place of E_hat
  double gamma_scale = 1.0;              // multiplies Gamma_v and Gamma_w of every channel
  std::array<double, 3> training_scale{1.0, 1.0, 1.0};  // multiplies the training signal E^T P B per channel: a P scale
  double nn_input_scale = 1.0;             // multiplies every scale of the NN input layout (> 1: smaller inputs)
  double nn_control_quotient_scale = 1.0;  // multiplies the scales of the control taps' difference quotients
  bool is_design() const;
};

// The design choices of one F-15 controller (defaults: dsn~f15-controller-parameters~1).
// [impl->dsn~f15-controller-parameters~1]
struct F15ControllerConfig {
  design::F15ReferenceParameters reference;  // ref-models
  // The three open choices below are the calibrated ones of dsn~f15-calibration-protocol~1; the
  // first choices (1/tau, 40, 0.5) are the named configuration "first-choices" (sim/parameters.hpp).
  double roll_lyapunov_weight = 37.03703703703704;  // Q_p of dsn~eq74-roll-channel-q~1: 1/tau^3, as in the sweep file
  double observer_speed = 60.0;                     // k_obs of dsn~eq33-observer-gain~1, observer stepped exactly
                                                    // (dsn~f15-observer-discretization~1)
  double frame_s = 0.01;                            // 100 Hz (sim-setup)
  bool adaptation = true;                           // NN and PCH together (dsn~sim-setup-nonadaptive~1)
  Table1 table1;
  std::uint64_t seed = 1;  // activation potentials and V0 (act-potentials)
  double v0_scale = 0.0;   // V0 uniform in [-v0_scale, v0_scale] (dsn~eq13-initial-weights~1): V0 = 0
  OnboardModelConfig onboard;
  bool thrust_vectoring = true;  // false: S_p = S_alpha = S_beta = 0, nozzles held centred (--no-tvc)
  // The actuator estimator (fig7a): Table 2's limits and the actuators' nominal first-order lag
  // (dsn~fig7-actuator-estimator~1, the bandwidths of dsn~actuator-bandwidths~1).
  EstimatorModel estimator{.lag = aircraft::f15::ActuatorBandwidths{}};
  AdaptationDiagnostics diagnostics;
};

// The sizes of the terms of eq13 in one channel at one frame, for dsn~f15-adaptation-diagnosis~1:
// the basis gain s = sigma^T (sigma - sigma' V^T mu) that multiplies the training signal in
// nu_ad's rate, the training signal r, and the Frobenius norms of the training and leakage terms of
// both laws (before Gamma).
struct AdaptationTerms {
  double basis_gain = 0.0;
  double training_signal = 0.0;
  double W_training = 0.0, W_leakage = 0.0;
  double V_training = 0.0, V_leakage = 0.0;
  double W_change = 0.0, V_change = 0.0;  // ||W - W0||, ||V - V0||
};

// The commands of the three channels.
struct F15Commands {
  double p_s_rad_s = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  Eigen::Vector3d vector() const { return {p_s_rad_s, alpha_rad, beta_rad}; }
};

// Every signal of one frame, for the logs and the tests.
struct F15Frame {
  Eigen::VectorXd y_M;                      // hedged reference state at t_k: p_M, alpha_M, alpha_M', beta_M, beta_M'
  Eigen::VectorXd E_hat;                    // observer state at t_k
  Eigen::Vector3d z;                        // innovation C y_M - y
  Eigen::Vector3d nu_dc, nu_rm, nu_ad, nu;  // eq27, rad/s^2
  InversionModel model;                     // F_hat, G_hat, A_hat, B_hat at this frame
  ThrustVectorSchedules schedules;          // S_p, S_alpha, S_beta
  Eigen::Vector3d u1;                       // stage-1 controls (eq50), rad/s^2
  Eigen::Vector3d u_e;                      // effective control (eq51, eq68), rad
  std::array<bool, 3> held{};               // axes held at the previous u_e (dsn~eq68-unusable-axis~1)
  EffectorVector allocated;                 // T_a u_e (eq63)
  EffectorVector commands;                  // after the nozzle priority (fig3): what the actuators receive
  EffectorVector u2_hat;                    // actuator estimate of this frame (fig7a)
  std::array<bool, effector::count> limited{};  // effectors on which a position or rate limit acted
  Eigen::Vector3d nu_h;                         // hedge (eq70), zero without adaptation
  std::array<double, 3> W_norm{}, V_norm{};     // Frobenius norms of each channel's weights
  std::array<AdaptationTerms, 3> terms{};       // eq13's terms per channel (zero without adaptation)
};

class F15Controller {
 public:
  // At rest at the trim (dsn~sim-setup-initial-state~1): reference models at the measured
  // outputs with zero derivatives, E_hat = 0, weights at their initial guesses, the NN input
  // history at the trim measurements and zero effective control, the estimator at the trim
  // effector positions.
  F15Controller(const F15ControllerConfig& config, const Measurements& trim, const EffectorVector& trim_effectors);

  // One frame at t_k: measurements and commands in, the frame's signals out; the controller's
  // states advance to t_k+1. `true_error` (y_M - ybar at t_k, five entries) is read only with the
  // diagnostic switch true_error.
  F15Frame step(const Measurements& m, const F15Commands& commands, const Eigen::VectorXd* true_error = nullptr);

  // The reference models' state y_M at the next frame's t_k.
  const Eigen::VectorXd& reference_state() const { return y_M_; }

  const design::LinearDesign& design() const { return design_; }
  const F15ControllerConfig& config() const { return config_; }

 private:
  F15ControllerConfig config_;
  design::LinearDesign design_;
  std::array<nn::AdaptiveElement, 3> networks_;
  std::array<nn::ShlWeights, 3> weights_;
  Eigen::VectorXd mu_;  // the NN input of the frame (eq10), kept for its storage
  // Per channel, kept from frame to frame so that eq10 and eq13 reuse their storage
  // (dsn~frame-no-heap~1): the network at mu_k, eq13's intermediate terms and its rates.
  std::array<nn::NetworkEvaluation, 3> evaluations_;
  std::array<nn::WeightLawWorkspace, 3> weight_law_workspaces_;
  std::array<nn::WeightRates, 3> weight_rates_;
  nn::TrainingSignal training_signal_;
  Eigen::RowVectorXd channel_training_signal_;
  nn::InputHistory history_;
  Eigen::VectorXd y_M_, E_hat_;
  EffectorVector u2_hat_, u2_hat_rate_;
  Eigen::Vector3d u_e_previous_;
};

// The measured NN signals of dsn~f15-nn-inputs~1 from one frame of measurements.
NnMeasurements nn_measurements(const Measurements& m, const StageStates& s);

}  // namespace andi::flightcontrol
