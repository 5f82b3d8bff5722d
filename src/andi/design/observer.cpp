#include "andi/design/observer.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/matrix_exponential.hpp"
#include "andi/core/require.hpp"

namespace andi::design {
namespace {

// True when the r_t x r_t matrix M has no entry outside the diagonal channel blocks.
bool block_diagonal(const RelativeDegree& r, const Eigen::MatrixXd& M) {
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    for (Eigen::Index j = 0; j < r.channels(); ++j) {
      if (i == j) continue;
      if (!(M.block(r.offset(i), r.offset(j), r.order(i), r.order(j)).array() == 0.0).all()) return false;
    }
  }
  return true;
}

// True when the r_t x m gain F has, in the rows of channel i, entries in column i only.
bool block_diagonal_gain(const RelativeDegree& r, const Eigen::MatrixXd& F) {
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    for (Eigen::Index j = 0; j < r.channels(); ++j) {
      if (i != j && !(F.block(r.offset(i), j, r.order(i), 1).array() == 0.0).all()) return false;
    }
  }
  return true;
}

void throw_not_hurwitz(const Eigen::MatrixXd& A, std::optional<Eigen::Index> channel, Eigen::Index m) {
  std::vector<std::complex<double>> offending;
  for (const auto& pole : linalg::eigenvalues(A)) {
    if (!std::isless(pole.real(), 0.0)) offending.push_back(pole);
  }
  if (offending.empty()) return;
  std::ostringstream msg;
  msg << "observer (req~eq34~1): ";
  if (channel) {
    msg << "channel " << *channel + 1 << " of " << m << ": A_Mi - F_i c_i";
  } else {
    msg << "Atilde = A_M - F C (F couples the channels)";
  }
  msg << " is not Hurwitz: poles with non-negative real part:";
  for (const auto& pole : offending) msg << " " << linalg::format_complex(pole);
  throw NotHurwitzDesignError(msg.str(), channel, std::move(offending));
}

// Solves A^T X + X A = -Q per channel block when A and Q are block-diagonal, as a whole
// otherwise.
Eigen::MatrixXd lyapunov_by_channel(const RelativeDegree& r, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  if (!block_diagonal(r, A) || !block_diagonal(r, Q)) return linalg::solve_lyapunov_positive_definite(A, Q);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(r.total(), r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    const Eigen::Index o = r.offset(i), n = r.order(i);
    X.block(o, o, n, n) = linalg::solve_lyapunov_positive_definite(A.block(o, o, n, n), Q.block(o, o, n, n));
  }
  return X;
}

}  // namespace

// dsn~eq33-observer-gain~1 for any r_i: since c_i = e_1^T and A_Mi is a companion matrix,
// c_i A_Mi^j = e_(j+1)^T, so the observability matrix is the identity and Ackermann's formula
// gives F_i = phi_i(A_Mi) e_(r_i), phi_i the target polynomial with coefficients
// d_j = k^(r-j+1) a_ij (poles scaled by k). Evaluated by Horner on the vector e_(r_i). For
// r_i = 1 this is (k - 1) a_i1, for r_i = 2 the closed form of the dsn item.
// [impl->dsn~eq33-observer-gain~1]
Eigen::MatrixXd observer_gain(const ReferenceModel& model, double k_obs) {
  if (!std::isgreater(k_obs, 1.0) || !std::isfinite(k_obs)) {
    std::ostringstream msg;
    msg << "observer gain (dsn~eq33-observer-gain~1): k_obs = " << k_obs << " must be finite and > 1";
    throw DesignError(msg.str());
  }
  const RelativeDegree& r = model.r;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(r.total(), r.channels());
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    const Eigen::Index o = r.offset(i), n = r.order(i);
    const Eigen::MatrixXd A_Mi = model.A_M.block(o, o, n, n);
    const Eigen::VectorXd a = -A_Mi.row(n - 1).transpose();  // (a_i1 .. a_ir_i), eq25
    Eigen::VectorXd w = Eigen::VectorXd::Unit(n, n - 1);
    for (Eigen::Index j = n - 1; j >= 0; --j) {
      const double d_j = std::pow(k_obs, static_cast<double>(n - j)) * a(j);
      w = A_Mi * w;
      w(n - 1) += d_j;
    }
    F.block(o, i, n, 1) = w;
  }
  return F;
}

// eq34: Atilde = A_M - F C, Hurwitz (eq33).
// [impl->req~eq34~1]
// [impl->req~eq33~1]
ObserverDesign observer_design(const ReferenceModel& model, const Eigen::MatrixXd& F) {
  const RelativeDegree& r = model.r;
  if (F.rows() != r.total() || F.cols() != r.channels()) {
    throw DimensionError("observer (req~eq33~1): F is " + std::to_string(F.rows()) + "x" + std::to_string(F.cols()) +
                         ", expected r_t x m = " + std::to_string(r.total()) + "x" + std::to_string(r.channels()) +
                         " (dsn~eq24-dimensions~1)");
  }
  if (!all_finite(F)) throw DesignError("observer (req~eq33~1): F has a non-finite entry");
  const Eigen::MatrixXd A_tilde = model.A_M - F * integrator_chain(r).C;
  if (block_diagonal_gain(r, F)) {
    for (Eigen::Index i = 0; i < r.channels(); ++i) {
      const Eigen::Index o = r.offset(i), n = r.order(i);
      throw_not_hurwitz(A_tilde.block(o, o, n, n), i, r.channels());
    }
  } else {
    throw_not_hurwitz(A_tilde, std::nullopt, r.channels());
  }
  return {F, A_tilde};
}

// eq33, eq34 with the pole-placement gain of dsn~eq33-observer-gain~1.
// [impl->dsn~eq33-observer-gain~1]
ObserverDesign observer_design(const ReferenceModel& model, double k_obs) {
  return observer_design(model, observer_gain(model, k_obs));
}

// [impl->dsn~eq35-observer-error-matrix~1]
Eigen::MatrixXd observer_error_matrix(const ReferenceModel& model, const ObserverDesign& observer,
                                      const MatchingGains& gains) {
  return observer.A_tilde + integrator_chain(model.r).B * gains.K_e;
}

// [impl->dsn~eq35-observer-error-matrix~1]
void require_stable_observer_error(const ReferenceModel& model, const ObserverDesign& observer,
                                   const MatchingGains& gains) {
  std::vector<std::complex<double>> offending;
  for (const auto& pole : linalg::eigenvalues(observer_error_matrix(model, observer, gains))) {
    if (!std::isless(pole.real(), 0.0)) offending.push_back(pole);
  }
  if (offending.empty()) return;
  std::ostringstream msg;
  msg << "observer error (dsn~eq35-observer-error-matrix~1): Atilde + B K_e = A - F C is not Hurwitz although "
         "Atilde is; poles with non-negative real part:";
  for (const auto& pole : offending) msg << " " << linalg::format_complex(pole);
  throw NotHurwitzDesignError(msg.str(), std::nullopt, std::move(offending));
}

// dsn~eq33-innovation~1: z = C y_M - y, i.e. z_i = y_Mi - y_i.
// [impl->dsn~eq33-innovation~1]
Eigen::VectorXd measured_error(const RelativeDegree& r, const Eigen::VectorXd& y_M, const Eigen::VectorXd& y) {
  require_size(y, r.channels(), "measured error (dsn~eq33-innovation~1)", "y");
  return apply_C(r, y_M) - y;
}

// eq33: A_M Ehat + F (z - C Ehat).
// [impl->req~eq33~1]
Eigen::VectorXd observer_derivative(const ReferenceModel& model, const ObserverDesign& observer,
                                    const Eigen::VectorXd& E_hat, const Eigen::VectorXd& z) {
  const char* what = "observer (req~eq33~1)";
  require_size(E_hat, model.r.total(), what, "Ehat");
  require_size(z, model.r.channels(), what, "z");
  return model.A_M * E_hat + observer.F * (z - apply_C(model.r, E_hat));
}

// One frame of eq33 by forward Euler.
// [impl->dsn~sim-setup-controller-discretization~1]
// [impl->req~eq33~1]
Eigen::VectorXd observer_step(const ReferenceModel& model, const ObserverDesign& observer, const Eigen::VectorXd& E_hat,
                              const Eigen::VectorXd& z, double T) {
  require_step(T, "observer step (dsn~sim-setup-controller-discretization~1)");
  return E_hat + T * observer_derivative(model, observer, E_hat, z);
}

// [impl->dsn~f15-observer-discretization~1]
DiscreteObserver zero_order_hold_observer(const ObserverDesign& observer, double T) {
  require_step(T, "observer discretization (dsn~f15-observer-discretization~1)");
  const Eigen::MatrixXd Phi = linalg::matrix_exponential(observer.A_tilde * T);
  const Eigen::Index n = observer.A_tilde.rows();
  // Atilde is Hurwitz (observer_design checked it), hence invertible.
  const Eigen::MatrixXd Gamma =
      observer.A_tilde.partialPivLu().solve((Phi - Eigen::MatrixXd::Identity(n, n)) * observer.F);
  return {Phi, Gamma};
}

// [impl->dsn~f15-observer-discretization~1]
Eigen::VectorXd observer_step(const DiscreteObserver& observer, const Eigen::VectorXd& E_hat,
                              const Eigen::VectorXd& z) {
  require_size(E_hat, observer.Phi.rows(), "observer step (dsn~f15-observer-discretization~1)", "Ehat");
  require_size(z, observer.Gamma.cols(), "observer step (dsn~f15-observer-discretization~1)", "z");
  return observer.Phi * E_hat + observer.Gamma * z;
}

// eq35: Atilde Etilde - B (Delta - nu_ad + d - K_e Etilde).
// [impl->req~eq35~1]
Eigen::VectorXd observer_error_derivative(const ReferenceModel& model, const ObserverDesign& observer,
                                          const MatchingGains& gains, const MatchedTerms& terms) {
  require_size(terms.E_tilde, model.r.total(), "observer-error dynamics (req~eq35~1)", "Etilde");
  return observer.A_tilde * terms.E_tilde - apply_B(model.r, matched_term(gains, terms));
}

// eq32 with A_M (dsn~eq32-lyapunov-matrix~1).
// [impl->req~eq32~1]
// [impl->dsn~eq32-lyapunov-matrix~1]
Eigen::MatrixXd reference_lyapunov_matrix(const ReferenceModel& model, const Eigen::MatrixXd& Q) {
  require_matrix(Q, model.r.total(), model.r.total(), "Lyapunov matrix P (req~eq32~1)", "Q");
  return lyapunov_by_channel(model.r, model.A_M, Q);
}

// eq36 with Atilde.
// [impl->req~eq36~1]
Eigen::MatrixXd observer_lyapunov_matrix(const ReferenceModel& model, const ObserverDesign& observer,
                                         const Eigen::MatrixXd& Q_tilde) {
  require_matrix(Q_tilde, model.r.total(), model.r.total(), "Lyapunov matrix Ptilde (req~eq36~1)", "Qtilde");
  require_matrix(observer.A_tilde, model.r.total(), model.r.total(), "Lyapunov matrix Ptilde (req~eq36~1)", "Atilde");
  return lyapunov_by_channel(model.r, observer.A_tilde, Q_tilde);
}

}  // namespace andi::design
