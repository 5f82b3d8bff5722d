#include "andi/benchmark/first_order_shl.hpp"

#include <string>
#include <utility>

#include "andi/core/error.hpp"

namespace andi::benchmark {
namespace {

Eigen::MatrixXd seeded_uniform_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  return nn::SeededUniform(seed).matrix(rows, cols, -1.0, 1.0);
}

}  // namespace

// [impl->dsn~first-order-shl-case~1]
FirstOrderShlCase first_order_shl_case(const FirstOrderShlDesign& choices, Eigen::VectorXd potentials,
                                       nn::ShlWeights ideal, nn::ShlWeights initial) {
  const Eigen::Index n2 = choices.n2;
  if (potentials.size() != n2 || ideal.V.rows() != 2 || ideal.V.cols() != n2 || ideal.W.rows() != n2 + 1 ||
      ideal.W.cols() != 1 || initial.V.rows() != 2 || initial.V.cols() != n2 || initial.W.rows() != n2 + 1 ||
      initial.W.cols() != 1) {
    throw Error(
        "first-order exact-SHL case (dsn~first-order-shl-case~1): the network's sizes do not fit n1 = 1, n2 = " +
        std::to_string(n2) + ", n3 = 1");
  }
  design::ReferenceModel model = design::reference_model({design::ChannelModel::first_order(choices.pole_1_s)});
  design::MatchingGains gains = design::matching_gains(model);
  design::ObserverDesign observer = design::observer_design(model, choices.k_obs);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, choices.q);
  const Eigen::MatrixXd Q_tilde = Eigen::MatrixXd::Constant(1, 1, choices.q_tilde);
  Eigen::MatrixXd P = design::reference_lyapunov_matrix(model, Q);
  Eigen::MatrixXd P_tilde = design::observer_lyapunov_matrix(model, observer, Q_tilde);
  Eigen::MatrixXd B = design::integrator_chain(model.r).B;
  FirstOrderShlCase c{choices,
                      std::move(model),
                      std::move(gains),
                      std::move(observer),
                      Q,
                      Q_tilde,
                      std::move(P),
                      std::move(P_tilde),
                      std::move(B),
                      nn::AdaptationGains::scalar(1, n2, choices.gamma, choices.gamma, choices.kappa, choices.kappa),
                      std::move(potentials),
                      std::move(ideal),
                      std::move(initial)};
  return c;
}

FirstOrderShlCase first_order_shl_case(const FirstOrderShlDesign& choices) {
  const Eigen::Index n2 = choices.n2;
  return first_order_shl_case(choices, nn::draw_activation_potentials(n2, 41),
                              {seeded_uniform_matrix(2, n2, 42), seeded_uniform_matrix(n2 + 1, 1, 43)},
                              nn::initial_weights(1, n2, 1, 44, 1.0));
}

Eigen::VectorXd first_order_shl_state(const FirstOrderShlCase& c, double y, double y_M, double E_hat,
                                      const nn::ShlWeights& estimate) {
  const Eigen::Index nw = estimate.W.size(), nv = estimate.V.size();
  Eigen::VectorXd s(3 + nw + nv);
  s << y, y_M, E_hat, estimate.W.reshaped(), estimate.V.reshaped();
  if (nw != c.ideal.W.size() || nv != c.ideal.V.size()) {
    throw Error(
        "first-order exact-SHL case (dsn~first-order-shl-case~1): the estimate's sizes differ from the network's");
  }
  return s;
}

nn::ShlWeights first_order_shl_estimate(const FirstOrderShlCase& c, const Eigen::VectorXd& state) {
  const Eigen::Index nw = c.ideal.W.size(), nv = c.ideal.V.size();
  return {state.segment(3 + nw, nv).reshaped(c.ideal.V.rows(), c.ideal.V.cols()),
          state.segment(3, nw).reshaped(c.ideal.W.rows(), c.ideal.W.cols())};
}

Eigen::VectorXd first_order_shl_mu(const FirstOrderShlCase& c, double y) {
  return Eigen::Vector2d(1.0, y / c.choices.y_scale);
}

// [impl->dsn~first-order-shl-case~1]
Eigen::VectorXd first_order_shl_derivative(const FirstOrderShlCase& c, const Eigen::VectorXd& state, double y_c) {
  const Eigen::VectorXd y = state.segment(0, 1), y_M = state.segment(1, 1), E_hat = state.segment(2, 1);
  const Eigen::VectorXd command = Eigen::VectorXd::Constant(1, y_c);
  const nn::ShlWeights w = first_order_shl_estimate(c, state);
  const Eigen::VectorXd mu = first_order_shl_mu(c, y(0));
  const nn::NetworkEvaluation at = nn::evaluate(c.potentials, w, mu);
  const Eigen::VectorXd nu = design::pseudocontrol(c.gains, E_hat, y_M, command, at.nu_ad).nu;
  const double Delta = nn::evaluate(c.potentials, c.ideal, mu).nu_ad(0);
  const nn::WeightRates r = nn::weight_rates(mu, at, nn::training_signal(E_hat, c.P, c.B), w, c.initial, c.adaptation);
  const Eigen::Index nw = w.W.size(), nv = w.V.size();
  Eigen::VectorXd d(state.size());
  d(0) = nu(0) + Delta;
  d.segment(1, 1) = design::reference_model_derivative(c.model, y_M, command);
  d.segment(2, 1) = design::observer_derivative(c.model, c.observer, E_hat, design::measured_error(c.model.r, y_M, y));
  d.segment(3, nw) = r.W_dot.reshaped();
  d.segment(3 + nw, nv) = r.V_dot.reshaped();
  return d;
}

}  // namespace andi::benchmark
