#pragma once
// The adaptive element of the F-15 controller: one SHL network per channel (p_s, alpha, beta)
// with the parameters of Table 1 (req~tab1~1, dsn~eq10-one-network-per-channel~1), all fed the
// same input vector of n1 = 23 measured and control signals (dsn~f15-nn-inputs~1).
#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "andi/nn/input_history.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::flightcontrol {

// One row of Table 1.
struct ChannelAdaptationParameters {
  double gamma_v = 0.0;  // Gamma_v (Gamma_v I in eq13)
  double gamma_w = 0.0;  // Gamma_w
  double kappa = 0.0;    // kappa_v = kappa_w of the sigma-modification
};

// Table 1: rows p_s, alpha, beta; n1 = 23 inputs, n2 = 10 hidden neurons, delay d = 0.01 s.
struct Table1 {
  std::array<ChannelAdaptationParameters, 3> channels{{{3.0, 3.0, 0.5}, {5.0, 4.0, 0.1}, {3.0, 3.0, 0.1}}};
  Eigen::Index n1 = 23;
  Eigen::Index n2 = 10;
  double delay_s = 0.01;
};

// The 23 NN inputs of dsn~f15-nn-inputs~1: alpha, beta, p_s, q, r_s, phi, theta (value and first
// backward difference quotient each) and the effective controls delta_ac, delta_ec, delta_rc of
// the three previous frames (value, first and second difference quotients). The two factors
// multiply the scales (every scale; the control taps' difference-quotient scales), for the
// diagnosis of dsn~f15-adaptation-diagnosis~1; 1 is the design.
nn::InputLayout f15_input_layout(double delay_s, double scale_factor = 1.0, double control_quotient_factor = 1.0);

// The order of the measured entries of the layout above.
struct NnMeasurements {
  double alpha_rad = 0.0, beta_rad = 0.0, p_s_rad_s = 0.0, q_rad_s = 0.0, r_s_rad_s = 0.0;
  double phi_rad = 0.0, theta_rad = 0.0;
  Eigen::Matrix<double, 7, 1> vector() const;
};

// One channel's adaptive element: activation potentials drawn from potentials_seed
// (act-potentials), initial guesses W0 = 0, V0 uniform in [-v0_scale, v0_scale] from
// weights_seed (dsn~eq13-initial-weights~1), and Table 1's gains times gamma_scale.
nn::AdaptiveElement channel_network(const Table1& table, int channel, std::uint64_t potentials_seed,
                                    std::uint64_t weights_seed, double v0_scale, double gamma_scale = 1.0);

}  // namespace andi::flightcontrol
