#include "andi/flightcontrol/f15_adaptation.hpp"

#include <cmath>
#include <string>

#include "andi/core/error.hpp"

namespace andi::flightcontrol {

// [impl->dsn~f15-nn-inputs~1]
// [impl->req~nn-inputs~1]
nn::InputLayout f15_input_layout(double delay_s, double scale_factor, double control_quotient_factor) {
  if (!(std::isgreater(scale_factor, 0.0) && std::isfinite(scale_factor)) ||
      !(std::isgreater(control_quotient_factor, 0.0) && std::isfinite(control_quotient_factor))) {
    throw Error("F-15 NN inputs (dsn~f15-adaptation-diagnosis~1): the scale factors " + std::to_string(scale_factor) +
                " and " + std::to_string(control_quotient_factor) + " must be finite and > 0");
  }
  nn::InputLayout layout;
  // Scales: the size of each signal, and of its rate, in the manoeuvres of sim1/sim2
  // (dsn~f15-nn-inputs~1), so that every entry is of order one.
  layout.measurements = {{"alpha", 2, {0.5, 1.0}}, {"beta", 2, {0.1, 0.5}}, {"p_s", 2, {0.5, 2.0}},
                         {"q", 2, {0.5, 2.0}},     {"r_s", 2, {0.5, 2.0}},  {"phi", 2, {1.0, 1.0}},
                         {"theta", 2, {1.0, 1.0}}};
  const double k = control_quotient_factor;
  layout.controls = {{"delta_ac", 3, {0.3, 3.0 * k, 30.0 * k}},
                     {"delta_ec", 3, {0.3, 3.0 * k, 30.0 * k}},
                     {"delta_rc", 3, {0.3, 3.0 * k, 30.0 * k}}};
  for (auto* signals : {&layout.measurements, &layout.controls}) {
    for (auto& signal : *signals) {
      for (double& scale : signal.scales) scale *= scale_factor;
    }
  }
  layout.delay_s = delay_s;
  layout.difference_quotients = true;
  return layout;
}

Eigen::Matrix<double, 7, 1> NnMeasurements::vector() const {
  Eigen::Matrix<double, 7, 1> v;
  v << alpha_rad, beta_rad, p_s_rad_s, q_rad_s, r_s_rad_s, phi_rad, theta_rad;
  return v;
}

// [impl->req~tab1~1]
// [impl->dsn~eq10-one-network-per-channel~1]
nn::AdaptiveElement channel_network(const Table1& table, int channel, std::uint64_t potentials_seed,
                                    std::uint64_t weights_seed, double v0_scale, double gamma_scale) {
  if (channel < 0 || channel >= static_cast<int>(table.channels.size())) {
    throw Error("F-15 network (req~tab1~1): channel " + std::to_string(channel) +
                " is not 0 (p_s), 1 (alpha) or 2 (beta)");
  }
  const ChannelAdaptationParameters& p = table.channels[static_cast<std::size_t>(channel)];
  return {nn::draw_activation_potentials(table.n2, potentials_seed),
          nn::initial_weights(table.n1, table.n2, 1, weights_seed, v0_scale),
          nn::AdaptationGains::scalar(table.n1, table.n2, gamma_scale * p.gamma_v, gamma_scale * p.gamma_w, p.kappa,
                                      p.kappa),
          true};
}

}  // namespace andi::flightcontrol
