#pragma once
// The first-order exact-SHL benchmark (dsn~first-order-shl-case~1): the smallest closed loop of
// Section IV on which Theorem 1's hypotheses can all hold, so that its ultimate bound exists and
// a simulation can be set beside it.
//   plant        y_dot = u + Delta(y),  Delta = W*^T sigmabar(V*^T mu),  mu = (1, y / y_scale)
//   reference    y_M_dot = -a y_M + a y_c                                 (r = 1, eq23)
//   observer     eq33 with the observer poles at k_obs times the reference pole
//   control      nu = eq27 with nu_ad of a network with the same potentials, fed the same mu,
//                so eps = 0 and the ideal weights of eq15 are W*, V*
//   weight laws  eq13 with Ehat
// all in continuous time: one RK4 step of length h advances the whole state (no frame, no hold),
// with y_c held over the step.
#include <Eigen/Dense>

#include <cstdint>

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::benchmark {

// The open choices of the case; the defaults are the first-order instance of the proof checks.
struct FirstOrderShlDesign {
  double pole_1_s = 1.0;  // a: A_M = -a
  double q = 0.02;        // Q of eq32 (1 x 1)
  double k_obs = 10.0;    // observer speed (dsn~eq33-observer-gain~1)
  double q_tilde = 1.0;   // Qtilde of eq36
  Eigen::Index n2 = 4;    // hidden neurons
  double gamma = 1.0;     // Gamma_v = Gamma_w = gamma I (eq13)
  double kappa = 1.0;     // kappa_v = kappa_w (eq13)
  double y_scale = 1e4;   // mu = (1, y / y_scale)
};

struct FirstOrderShlCase {
  FirstOrderShlDesign choices;
  design::ReferenceModel model;
  design::MatchingGains gains;
  design::ObserverDesign observer;
  Eigen::MatrixXd Q, Q_tilde, P, P_tilde, B;
  nn::AdaptationGains adaptation;
  Eigen::VectorXd potentials;
  nn::ShlWeights ideal;    // W*, V*: Delta exactly
  nn::ShlWeights initial;  // W0, V0 of eq13
  Eigen::Index n1() const { return 1; }
};

// The case for the given network (potentials n2, ideal V* 2 x n2 and W* (n2+1) x 1, targets of
// the same sizes); throws andi::Error when the sizes do not fit.
FirstOrderShlCase first_order_shl_case(const FirstOrderShlDesign& choices, Eigen::VectorXd potentials,
                                       nn::ShlWeights ideal, nn::ShlWeights initial);
// The case of `andi bounds first-order-exact-shl`: potentials in [0.1, 0.5] (seed 41), V* and W*
// uniform in [-1, 1] (seeds 42, 43), W0 = 0 and V0 uniform in [-1, 1] (seed 44).
FirstOrderShlCase first_order_shl_case(const FirstOrderShlDesign& choices = {});

// The state (y, y_M, Ehat, vec What, vec Vhat), vec stacking columns.
Eigen::VectorXd first_order_shl_state(const FirstOrderShlCase& c, double y, double y_M, double E_hat,
                                      const nn::ShlWeights& estimate);
nn::ShlWeights first_order_shl_estimate(const FirstOrderShlCase& c, const Eigen::VectorXd& state);
Eigen::VectorXd first_order_shl_mu(const FirstOrderShlCase& c, double y);
// d/dt of the state for the command y_c.
Eigen::VectorXd first_order_shl_derivative(const FirstOrderShlCase& c, const Eigen::VectorXd& state, double y_c);

}  // namespace andi::benchmark
