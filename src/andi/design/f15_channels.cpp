#include "andi/design/f15_channels.hpp"

#include <cmath>
#include <sstream>

namespace andi::design {

// ref-models and dsn~eq71-roll-channel~1: roll a_11 = 1/tau (A_Mp = -1/tau, B_Mp = 1/tau),
// pitch and directional (a_i1, a_i2) = (omega_n^2, 2 zeta omega_n).
// [impl->req~ref-models~1]
// [impl->dsn~eq71-roll-channel~1]
ReferenceModel f15_reference_model(const F15ReferenceParameters& p) {
  return reference_model({ChannelModel::first_order(p.roll_time_constant),
                          ChannelModel::second_order(p.omega_n, p.zeta),
                          ChannelModel::second_order(p.omega_n, p.zeta)});
}

// eq73 (K_P = omega_n^2, K_D = 2 zeta omega_n) read off the K_e of eq30 (eq71: K_e = [K_P K_D]).
// [impl->req~eq73~1]
// [impl->req~eq71~1]
PdGains pd_gains(double omega_n, double zeta) {
  const MatchingGains g = matching_gains(reference_model({ChannelModel::second_order(omega_n, zeta)}));
  return {g.K_e(0, 0), g.K_e(0, 1)};
}

// eq74: Q = diag(zeta omega_n^5, zeta omega_n^3).
// [impl->req~eq74~1]
Eigen::MatrixXd second_order_lyapunov_weight(double omega_n, double zeta) {
  if (!std::isgreater(omega_n, 0.0) || !std::isgreater(zeta, 0.0) || !std::isfinite(omega_n) || !std::isfinite(zeta)) {
    std::ostringstream msg;
    msg << "Lyapunov weight (req~eq74~1): omega_n = " << omega_n << " rad/s and zeta = " << zeta
        << " must be positive and finite (Q > 0)";
    throw DesignError(msg.str());
  }
  const double w3 = omega_n * omega_n * omega_n;
  return Eigen::Vector2d(zeta * w3 * omega_n * omega_n, zeta * w3).asDiagonal();
}

// eq32's Q for the F-15: blockdiag(Q_roll, eq74, eq74), the roll weight a required argument
// (dsn~eq74-roll-channel-q~1: the paper gives none).
// [impl->req~eq74~1]
// [impl->dsn~eq74-roll-channel-q~1]
Eigen::MatrixXd f15_lyapunov_weight(double Q_roll, const F15ReferenceParameters& p) {
  if (!std::isgreater(Q_roll, 0.0) || !std::isfinite(Q_roll)) {
    std::ostringstream msg;
    msg << "Lyapunov weight (dsn~eq74-roll-channel-q~1): the roll weight Q_roll = " << Q_roll
        << " must be positive and finite; the paper gives no value";
    throw DesignError(msg.str());
  }
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(5, 5);
  Q(0, 0) = Q_roll;
  Q.block(1, 1, 2, 2) = second_order_lyapunov_weight(p.omega_n, p.zeta);
  Q.block(3, 3, 2, 2) = second_order_lyapunov_weight(p.omega_n, p.zeta);
  return Q;
}

}  // namespace andi::design
