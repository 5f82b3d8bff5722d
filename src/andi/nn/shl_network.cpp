#include "andi/nn/shl_network.hpp"
#include "andi/core/require.hpp"

#include <cmath>
#include <string>

namespace andi::nn {

// [impl->req~eq12~1]
double sigmoid(double a, double z) {
  const double x = a * z;
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

// [impl->req~eq12~1]
double sigmoid_slope(double a, double z) {
  const double s = sigmoid(a, z);
  return a * s * (1.0 - s);
}

HiddenLayer hidden_layer(const Eigen::VectorXd& activation_potentials, const Eigen::VectorXd& z) {
  HiddenLayer layer{z, {}, {}};
  fill_hidden_layer(activation_potentials, layer);
  return layer;
}

// [impl->req~eq11~1]
// [impl->dsn~eq11-bias-unit~1]
// [impl->dsn~eq13-jacobian-shape~1]
void fill_hidden_layer(const Eigen::VectorXd& activation_potentials, HiddenLayer& layer) {
  const Eigen::Index n2 = activation_potentials.size();
  if (layer.z.size() != n2) {
    throw NetworkInputError("hidden layer (req~eq11~1): z has " + std::to_string(layer.z.size()) +
                            " entries, the layer " + std::to_string(n2) + " neurons");
  }
  layer.sigma_bar.resize(n2 + 1);
  layer.sigma_prime.setZero(n2 + 1, n2);
  layer.sigma_bar(0) = 1.0;  // the bias unit: a constant, zero derivative
  for (Eigen::Index j = 0; j < n2; ++j) {
    const double a = activation_potentials(j);
    const double s = sigmoid(a, layer.z(j));
    layer.sigma_bar(j + 1) = s;
    layer.sigma_prime(j + 1, j) = a * s * (1.0 - s);
  }
}

NetworkEvaluation evaluate(const Eigen::VectorXd& activation_potentials, const ShlWeights& weights,
                           const Eigen::VectorXd& mu) {
  NetworkEvaluation out;
  evaluate_into(activation_potentials, weights, mu, out);
  return out;
}

// [impl->req~eq10~1]
// [impl->dsn~frame-no-heap~1]
void evaluate_into(const Eigen::VectorXd& activation_potentials, const ShlWeights& weights, const Eigen::VectorXd& mu,
                   NetworkEvaluation& out) {
  if (mu.size() != weights.V.rows()) {
    throw NetworkInputError("NN output (req~eq10~1): mu has " + std::to_string(mu.size()) + " entries, V has " +
                            std::to_string(weights.V.rows()) + " rows (n1 + 1)");
  }
  if (weights.W.rows() != weights.V.cols() + 1) {
    throw NetworkInputError("NN output (req~eq10~1): W has " + std::to_string(weights.W.rows()) +
                            " rows, expected n2 + 1 = " + std::to_string(weights.V.cols() + 1));
  }
  out.hidden.z.noalias() = weights.V.transpose() * mu;
  fill_hidden_layer(activation_potentials, out.hidden);
  out.nu_ad.noalias() = weights.W.transpose() * out.hidden.sigma_bar;
}

NetworkEvaluation evaluate(const ShlNetwork& network, const Eigen::VectorXd& mu) {
  return evaluate(network.activation_potentials, network.weights, mu);
}

void validate(const ShlNetwork& network) {
  const auto& a = network.activation_potentials;
  if (a.size() != network.weights.V.cols()) {
    throw NetworkInputError("SHL network (req~eq12~1): " + std::to_string(a.size()) + " activation potentials for " +
                            std::to_string(network.weights.V.cols()) + " hidden neurons");
  }
  if (network.weights.V.cols() == 0 || network.weights.V.rows() < 1 || network.weights.W.cols() == 0) {
    throw NetworkInputError("SHL network (req~eq10~1): n2 and n3 must be at least 1 and V must have a bias row");
  }
  if (network.weights.W.rows() != network.weights.V.cols() + 1) {
    throw NetworkInputError("SHL network (req~eq10~1): W has " + std::to_string(network.weights.W.rows()) +
                            " rows, expected n2 + 1 = " + std::to_string(network.weights.V.cols() + 1));
  }
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    if (!(std::isfinite(a(j)) && a(j) > 0.0)) {
      throw NetworkInputError("SHL network (req~eq12~1): activation potential a_" + std::to_string(j + 1) + " = " +
                              std::to_string(a(j)) + " is not a positive finite number");
    }
  }
  if (!all_finite(network.weights.V) || !all_finite(network.weights.W)) {
    throw NetworkInputError("SHL network (req~eq10~1): a weight is not finite");
  }
}

double SeededUniform::next() {
  // SplitMix64 (Steele, Lea, Flood 2014).
  std::uint64_t x = (state_ += 0x9E3779B97F4A7C15ull);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

Eigen::MatrixXd SeededUniform::matrix(Eigen::Index rows, Eigen::Index cols, double lo, double hi) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = next(lo, hi);
  }
  return M;
}

// [impl->req~act-potentials~1]
// [impl->dsn~act-potentials-draw~1]
Eigen::VectorXd draw_activation_potentials(Eigen::Index n2, std::uint64_t seed, double lo, double hi) {
  if (n2 < 1 || !std::isgreater(lo, 0.0) || !std::isgreaterequal(hi, lo)) {
    throw NetworkInputError("activation potentials (req~act-potentials~1): need n2 >= 1 and 0 < lo <= hi, got n2 = " +
                            std::to_string(n2) + ", [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  SeededUniform draw(seed);
  Eigen::VectorXd a(n2);
  for (Eigen::Index j = 0; j < n2; ++j) a(j) = draw.next(lo, hi);
  return a;
}

// [impl->dsn~eq13-initial-weights~1]
ShlWeights initial_weights(Eigen::Index n1, Eigen::Index n2, Eigen::Index n3, std::uint64_t seed, double v_scale) {
  if (n1 < 0 || n2 < 1 || n3 < 1 || !std::isgreaterequal(v_scale, 0.0) || !std::isfinite(v_scale)) {
    throw NetworkInputError(
        "initial weights (dsn~eq13-initial-weights~1): need n1 >= 0, n2 >= 1, n3 >= 1 and a finite "
        "v_scale >= 0");
  }
  ShlWeights w{Eigen::MatrixXd::Zero(n1 + 1, n2), Eigen::MatrixXd::Zero(n2 + 1, n3)};
  if (v_scale > 0.0) w.V = SeededUniform(seed).matrix(n1 + 1, n2, -v_scale, v_scale);
  return w;
}

}  // namespace andi::nn
