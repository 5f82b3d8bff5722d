#include "andi/design/reference_model.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "andi/linalg/lyapunov.hpp"
#include "andi/core/require.hpp"

namespace andi::design {
namespace {

// eq25: A_Mi = companion matrix (ones on the superdiagonal, last row -a_i1 .. -a_ir_i).
Eigen::MatrixXd companion_block(const ChannelModel& c) {
  const Eigen::Index n = c.order();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j + 1 < n; ++j) A(j, j + 1) = 1.0;
  A.row(n - 1) = -c.a.transpose();
  return A;
}

std::string format_coefficients(const Eigen::VectorXd& a) {
  std::ostringstream out;
  out.precision(6);
  out << "(";
  for (Eigen::Index j = 0; j < a.size(); ++j) out << (j ? ", " : "") << a(j);
  out << ")";
  return out.str();
}

}  // namespace

// eq25 from a time constant: a_1 = 1/tau.
// [impl->dsn~eq25-companion-coefficients~1]
ChannelModel ChannelModel::first_order(double tau) {
  if (!std::isgreater(tau, 0.0) || !std::isfinite(tau)) {
    std::ostringstream msg;
    msg << "reference model (dsn~eq25-companion-coefficients~1): time constant tau = " << tau
        << " s must be positive and finite";
    throw DesignError(msg.str());
  }
  return {Eigen::VectorXd::Constant(1, 1.0 / tau)};
}

// eq25 from (omega_n, zeta): a_1 = omega_n^2, a_2 = 2 zeta omega_n (eq73's K_P, K_D).
// [impl->dsn~eq25-companion-coefficients~1]
// [impl->req~eq73~1]
ChannelModel ChannelModel::second_order(double omega_n, double zeta) {
  if (!std::isgreater(omega_n, 0.0) || !std::isfinite(omega_n) || !std::isfinite(zeta)) {
    std::ostringstream msg;
    msg << "reference model (dsn~eq25-companion-coefficients~1): omega_n = " << omega_n << " rad/s and zeta = " << zeta
        << " must be finite with omega_n > 0";
    throw DesignError(msg.str());
  }
  return {Eigen::Vector2d(omega_n * omega_n, 2.0 * zeta * omega_n)};
}

// eq24, eq25: A_M = blockdiag(A_Mi), B_M = blockdiag(B_Mi), B_Mi = a_i1 e_{r_i}; A_M Hurwitz
// (eq23), checked channel by channel from the eigenvalues of A_Mi.
// [impl->req~eq24~1]
// [impl->req~eq25~1]
// [impl->dsn~eq24-dimensions~1]
// [impl->dsn~eq25-companion-coefficients~1]
ReferenceModel reference_model(std::vector<ChannelModel> channels) {
  std::vector<Eigen::Index> orders;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelModel& c = channels[i];
    if (c.order() < 1 || !all_finite(c.a)) {
      throw DesignError("reference model (req~eq25~1): channel " + std::to_string(i + 1) + " has coefficients " +
                        format_coefficients(c.a) + "; at least one, all finite, are required");
    }
    orders.push_back(c.order());
  }
  if (channels.empty()) throw DimensionError("reference model (req~eq24~1): no channel given");
  RelativeDegree r(std::move(orders));
  const Eigen::Index n = r.total(), m = r.channels();
  Eigen::MatrixXd A_M = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd B_M = Eigen::MatrixXd::Zero(n, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const ChannelModel& c = channels[static_cast<std::size_t>(i)];
    const Eigen::MatrixXd block = companion_block(c);
    std::vector<std::complex<double>> offending;
    for (const auto& pole : linalg::eigenvalues(block)) {
      if (!std::isless(pole.real(), 0.0)) offending.push_back(pole);
    }
    if (!offending.empty()) {
      std::ostringstream msg;
      msg << "reference model (req~eq23~1): channel " << i + 1 << " of " << m << " (r = " << c.order()
          << ", a = " << format_coefficients(c.a) << ") is not Hurwitz: poles with non-negative real part:";
      for (const auto& pole : offending) msg << " " << linalg::format_complex(pole);
      throw NotHurwitzDesignError(msg.str(), i, std::move(offending));
    }
    A_M.block(r.offset(i), r.offset(i), c.order(), c.order()) = block;
    B_M(r.last(i), i) = c.a(0);
  }
  return {std::move(r), std::move(channels), std::move(A_M), std::move(B_M)};
}

// The poles of channel i of eq25 (eigenvalues of the block A_Mi).
std::vector<std::complex<double>> channel_poles(const ReferenceModel& model, Eigen::Index i) {
  const Eigen::Index o = model.r.offset(i), n = model.r.order(i);
  return linalg::eigenvalues(model.A_M.block(o, o, n, n));
}

// eq23 as printed.
// [impl->req~eq23~1]
Eigen::VectorXd reference_model_derivative(const ReferenceModel& model, const Eigen::VectorXd& y_M,
                                           const Eigen::VectorXd& y_c) {
  require_size(y_M, model.r.total(), "reference model (req~eq23~1)", "y_M");
  require_size(y_c, model.r.channels(), "reference model (req~eq23~1)", "y_c");
  Eigen::VectorXd y_M_dot = model.A_M * y_M;
  y_M_dot.noalias() += model.B_M * y_c;
  return y_M_dot;
}

// eq23 with the hedge of Fig. 7b: A_M y_M + B_M y_c - B nu_h, nu_h entering the highest
// derivative of each channel.
// [impl->req~eq23~1]
// [impl->dsn~eq23-hedge-input~1]
// [impl->req~ref-models~1]
Eigen::VectorXd reference_model_derivative(const ReferenceModel& model, const Eigen::VectorXd& y_M,
                                           const Eigen::VectorXd& y_c, const Eigen::VectorXd& nu_h) {
  require_size(nu_h, model.r.channels(), "hedged reference model (dsn~eq23-hedge-input~1)", "nu_h");
  Eigen::VectorXd y_M_dot = reference_model_derivative(model, y_M, y_c);
  for (Eigen::Index i = 0; i < model.r.channels(); ++i) y_M_dot(model.r.last(i)) -= nu_h(i);
  return y_M_dot;
}

// One frame of eq23 by forward Euler.
// [impl->dsn~sim-setup-controller-discretization~1]
// [impl->req~ref-models~1]
Eigen::VectorXd reference_model_step(const ReferenceModel& model, const Eigen::VectorXd& y_M,
                                     const Eigen::VectorXd& y_c, const Eigen::VectorXd& nu_h, double T) {
  require_step(T, "reference model step (dsn~sim-setup-controller-discretization~1)");
  return y_M + T * reference_model_derivative(model, y_M, y_c, nu_h);
}

// dsn~eq33-innovation~1's initial state: y_M(0) = (y0_i, 0, ..., 0) per channel.
// [impl->dsn~eq33-innovation~1]
Eigen::VectorXd initial_reference_state(const RelativeDegree& r, const Eigen::VectorXd& y0) {
  require_size(y0, r.channels(), "initial reference state (dsn~eq33-innovation~1)", "y0");
  Eigen::VectorXd y_M = Eigen::VectorXd::Zero(r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) y_M(r.offset(i)) = y0(i);
  return y_M;
}

}  // namespace andi::design
