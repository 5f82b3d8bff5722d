#pragma once
// The diagnosis of the F-15 adaptive element (dsn~f15-adaptation-diagnosis~1): how much of the
// true inversion error Delta each channel's network leaves uncancelled over a window of a run,
// what the static equilibrium of eq13's sigma-modification predicts for it, the sizes of eq13's
// terms, and how much of nu_ad is a frame-rate oscillation.
#include <array>
#include <string>

#include <Eigen/Dense>

#include "andi/design/linear_design.hpp"
#include "andi/sim/f15_run.hpp"

namespace andi::sim {

// c_i = -B_i^T P_i A_Mi^-1 B_i of each channel: in a steady state of E_dot = A_M E + B (nu_ad -
// Delta), the training signal of channel i is r_i = -c_i (Delta_i - nu_ad_i). Units: s (p_s), s^2
// times P's (alpha, beta).
Eigen::VectorXd steady_error_gains(const design::LinearDesign& design);

// The share of a constant Delta that the W law of eq13 leaves uncancelled at its equilibrium
// with a frozen basis: setting W_dot = 0 gives nu_ad = -(s / kappa) r with the basis gain
// s = sigma^T (sigma - sigma' V^T mu); with r = -c (Delta - nu_ad) this is
// (Delta - nu_ad) / Delta = 1 / (1 + s c / kappa).
double sigma_modification_share(double basis_gain, double error_gain, double kappa);

// The part of a series that a three-frame mean removes, RMS(x_k - (x_k-1 + x_k + x_k+1)/3) /
// RMS(x_k) over the inner frames: 0 for a series linear over every three frames, 1 for a period-3
// cycle about zero, and (x - mean)/x in RMS for a period-3 cycle about a mean; 0 for fewer than
// three samples or an all-zero series.
double frame_oscillation_index(const std::vector<double>& x);

struct ChannelDiagnosis {
  double mean_Delta = 0.0, mean_nu_ad = 0.0;  // over the window, rad/s^2
  double measured_share = 0.0;                // mean(Delta - nu_ad) / mean(Delta)
  double rms_ratio = 0.0;                     // RMS(Delta - nu_ad) / RMS(Delta) over the window
  double basis_gain = 0.0;                    // mean s over the window
  double error_gain = 0.0;                    // c of steady_error_gains, times the training scale
  double kappa = 0.0;
  double predicted_share = 0.0;  // sigma_modification_share(mean s, c, kappa); NaN with e-modification
  double W_training = 0.0, W_leakage = 0.0, V_training = 0.0, V_leakage = 0.0;  // means over the window
  double W_change_end = 0.0, V_change_end = 0.0;  // ||W - W0||, ||V - V0|| at the window's end
  double frame_oscillation = 0.0;                 // frame_oscillation_index of nu_ad over the window
};

struct AdaptationDiagnosis {
  std::string label;
  double window_start_s = 0.0, window_end_s = 0.0;
  std::array<ChannelDiagnosis, 3> channels;  // p_s, alpha, beta
};

// Flies the run and measures every quantity above over [window_start_s, window_end_s].
AdaptationDiagnosis diagnose_adaptation(F15RunOptions options, double window_start_s, double window_end_s);

// A Markdown table with units.
std::string format_adaptation_diagnosis(const AdaptationDiagnosis& diagnosis);

}  // namespace andi::sim
