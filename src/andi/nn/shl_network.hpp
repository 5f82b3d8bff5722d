#pragma once
// The single-hidden-layer network of Section III: output (eq10), hidden layer with bias unit
// (eq11) and sigmoids with a potential per neuron (eq12), and the seeded initialisation
// (act-potentials, eq13's initial guesses). Sizes are chosen at run time.
#include <Eigen/Dense>
#include <cstdint>

#include "andi/core/error.hpp"

namespace andi::nn {

// Sizes or values that do not fit the network (named by item and value).
class NetworkInputError : public Error {
 public:
  using Error::Error;
};

// The estimates (or ideal values) of both weight layers:
// V is (n1+1) x n2 (the first row multiplies the bias input mu_0 = 1), W is (n2+1) x n3
// (the first row multiplies the bias unit of eq11).
struct ShlWeights {
  Eigen::MatrixXd V;
  Eigen::MatrixXd W;
};

// A network: activation potentials a_j > 0 of the n2 hidden neurons, and its weights.
struct ShlNetwork {
  Eigen::VectorXd activation_potentials;
  ShlWeights weights;

  Eigen::Index n1() const { return weights.V.rows() - 1; }
  Eigen::Index n2() const { return weights.V.cols(); }
  Eigen::Index n3() const { return weights.W.cols(); }
};

// eq12: sigma_j(z) = 1 / (1 + exp(-a_j z)), in a form that cannot overflow.
double sigmoid(double a, double z);
// d sigma_j / dz = a_j sigma_j (1 - sigma_j).
double sigmoid_slope(double a, double z);

// The hidden layer at z = V^T mu: sigmabar (eq11, n2+1 entries, first the bias unit 1) and its
// Jacobian with respect to z, (n2+1) x n2 with a zero first row (dsn~eq13-jacobian-shape~1).
struct HiddenLayer {
  Eigen::VectorXd z;
  Eigen::VectorXd sigma_bar;
  Eigen::MatrixXd sigma_prime;
};
HiddenLayer hidden_layer(const Eigen::VectorXd& activation_potentials, const Eigen::VectorXd& z);
// The same into `layer`, whose z already holds V^T mu; no heap once layer has the network's sizes
// (dsn~frame-no-heap~1).
void fill_hidden_layer(const Eigen::VectorXd& activation_potentials, HiddenLayer& layer);

// eq10 evaluated at mu (n1+1 entries, mu_0 the bias input): the output and the hidden layer
// the weight laws need.
struct NetworkEvaluation {
  HiddenLayer hidden;
  Eigen::VectorXd nu_ad;
};
NetworkEvaluation evaluate(const Eigen::VectorXd& activation_potentials, const ShlWeights& weights,
                           const Eigen::VectorXd& mu);
NetworkEvaluation evaluate(const ShlNetwork& network, const Eigen::VectorXd& mu);
// The same into `out`, reused from frame to frame: no heap once out has the network's sizes
// (dsn~frame-no-heap~1).
void evaluate_into(const Eigen::VectorXd& activation_potentials, const ShlWeights& weights, const Eigen::VectorXd& mu,
                   NetworkEvaluation& out);

// Checks the sizes and values of a network (positive finite potentials, matching layers)
// and throws NetworkInputError naming what does not fit.
void validate(const ShlNetwork& network);

// Deterministic uniform draws in [0, 1): SplitMix64 (a fixed, published algorithm, so the same
// seed gives the same numbers on every platform and compiler) and its 53 high bits.
class SeededUniform {
 public:
  explicit SeededUniform(std::uint64_t seed) : state_(seed) {}
  double next();  // in [0, 1)
  double next(double lo, double hi) { return lo + (hi - lo) * next(); }
  // A rows x cols matrix of draws uniform in [lo, hi], filled column by column.
  Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols, double lo, double hi);

 private:
  std::uint64_t state_;
};

// act-potentials: n2 potentials drawn uniformly in [lo, hi] (default the paper's [0.1, 0.5])
// from an explicit seed (dsn~act-potentials-draw~1).
Eigen::VectorXd draw_activation_potentials(Eigen::Index n2, std::uint64_t seed, double lo = 0.1, double hi = 0.5);

// The initial guesses of eq13 (dsn~eq13-initial-weights~1): W0 = 0 and V0 drawn uniformly in
// [-v_scale, v_scale] from an explicit seed (v_scale = 0 gives V0 = 0).
ShlWeights initial_weights(Eigen::Index n1, Eigen::Index n2, Eigen::Index n3, std::uint64_t seed, double v_scale);

}  // namespace andi::nn
