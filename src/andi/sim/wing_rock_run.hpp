#pragma once
// The benchmark closed loop: the wing-rock plant (src/andi/benchmark/) under the
// output-feedback adaptive controller of Section IV, plant integrated by fixed-step RK4 between
// 100 Hz controller frames (zero-order hold), every signal logged. The scenario's numbers are
// dsn~wing-rock-scenario~1.
#include <cstdint>
#include <functional>
#include <string>

#include "andi/sim/csv_log.hpp"
#include "andi/controller/output_feedback_controller.hpp"

namespace andi::sim {

// The plant's uncertainty: the polynomial of dsn~wing-rock-coefficients~1, an exact SHL network
// (dsn~wing-rock-exact-shl~1), or none (Delta = 0, for checks of the linear design).
enum class WingRockUncertainty { polynomial, exact_shl, none };

// Everything of one frame, for checks that need more than the log (proofs_checks/): the
// signals at t_k before the controller states advance. `ideal` is set in the exact-SHL variant.
struct WingRockFrame {
  double t = 0.0;
  Eigen::VectorXd x;       // plant state (phi, p)
  Eigen::VectorXd E;       // true tracking error y_M - ybar
  Eigen::VectorXd E_hat;   // observer state
  Eigen::VectorXd mu;      // NN input
  Eigen::VectorXd nu_ad;   // NN output
  Eigen::VectorXd Delta;   // modeling error at the applied control
  Eigen::VectorXd u;       // applied control
  nn::ShlWeights weights;  // estimates What, Vhat
  const nn::ShlWeights* ideal = nullptr;
  const design::LinearDesign* design = nullptr;
  const nn::AdaptiveElement* adaptive = nullptr;
};

struct WingRockRunOptions {
  bool adaptation = true;  // false: nu_ad = 0, weights frozen
  WingRockUncertainty uncertainty = WingRockUncertainty::polynomial;
  double duration_s = 40.0;
  double frame_s = 0.01;         // controller period T (the paper's 100 Hz)
  double initial_phi_rad = 0.0;  // plant roll angle at t = 0 (the controller starts at phi = 0)
  int plant_substeps = 10;       // RK4 steps per 10 ms frame
  std::uint64_t seed = 1;        // activation potentials (and the ideal weights of the exact variant)
  // Adaptation gains of eq13 (Gamma = gamma I) and the sigma-modification kappa.
  double gamma_v = 5.0;
  double gamma_w = 5.0;
  double kappa = 0.1;
  double observer_speed = 40.0;  // k_obs of dsn~eq33-observer-gain~1
  // The NN sees the scaled state (1, phi/phi_s, p/p_s) instead of the delayed measurements
  // and controls; always so in the exact-SHL variant (dsn~wing-rock-exact-shl~1).
  bool state_nn_inputs = false;
  // V0 (and Vhat(0)) uniform in [-v0_scale, v0_scale] (dsn~eq13-initial-weights~1).
  double v0_scale = 2.0;
  // Called once per frame (optional).
  std::function<void(const WingRockFrame&)> on_frame;
};

struct WingRockSummary {
  double rms_tracking_error_rad = 0.0;       // y_M - phi over the run
  double rms_tracking_error_late_rad = 0.0;  // over the second half
  double max_tracking_error_rad = 0.0;
  double rms_command_error_late_rad = 0.0;   // phi_c - phi over the second half
  double rms_delta_late = 0.0;               // RMS of Delta over the second half, rad/s^2
  double nrms_delta_minus_nu_ad_late = 0.0;  // RMS(Delta - nu_ad) / RMS(Delta), second half
  double max_observer_error = 0.0;           // max ||E - Ehat||
  double final_lyapunov = -1.0;              // exact variant only (else -1)
  double max_lyapunov_late = -1.0;
  std::size_t frames = 0;
};

struct WingRockRun {
  CsvLog log;
  WingRockSummary summary;
};

WingRockRun run_wing_rock(const WingRockRunOptions& options);

// Human-readable summary lines with units.
std::string format_summary(const WingRockRunOptions& options, const WingRockSummary& summary);

}  // namespace andi::sim
