#pragma once
// Section IV.C and the Lyapunov matrices: the observer gain F (dsn~eq33-observer-gain~1), the
// observer matrix Atilde (eq34), the measured error z (dsn~eq33-innovation~1), the observer
// derivative (eq33) and its Euler step, the observer-error right-hand side (eq35), and P
// (eq32) and Ptilde (eq36) from the Lyapunov solver of src/andi/linalg/.
#include <Eigen/Dense>

#include "andi/design/control_law.hpp"
#include "andi/design/reference_model.hpp"

namespace andi::design {

// dsn~eq33-observer-gain~1: F = blockdiag(F_i), F_i in R^{r_i}, placing the poles of
// A_Mi - F_i c_i at k_obs times the poles of A_Mi, i.e. the characteristic polynomial
// s^r + k a_ir s^(r-1) + k^2 a_i(r-1) s^(r-2) + ... + k^r a_i1. Throws DesignError unless
// k_obs > 1 and finite, NotHurwitzDesignError (by observer_design) if the result is not Hurwitz.
Eigen::MatrixXd observer_gain(const ReferenceModel& model, double k_obs);

// eq33 and eq34 for a gain F (r_t x m, from observer_gain or given explicitly):
// Atilde = A_M - F C, checked Hurwitz (per channel when F is block-diagonal, naming the
// channel; as a whole otherwise).
struct ObserverDesign {
  Eigen::MatrixXd F;        // r_t x m
  Eigen::MatrixXd A_tilde;  // r_t x r_t
};
ObserverDesign observer_design(const ReferenceModel& model, const Eigen::MatrixXd& F);
// observer_design(model, observer_gain(model, k_obs)).
ObserverDesign observer_design(const ReferenceModel& model, double k_obs);

// dsn~eq33-innovation~1: z = C y_M - y, the first entry of each (hedged) reference block minus
// the measured output (z = C E, eq31).
Eigen::VectorXd measured_error(const RelativeDegree& r, const Eigen::VectorXd& y_M, const Eigen::VectorXd& y);

// eq33: Ehat_dot = A_M Ehat + F (z - C Ehat).
Eigen::VectorXd observer_derivative(const ReferenceModel& model, const ObserverDesign& observer,
                                    const Eigen::VectorXd& E_hat, const Eigen::VectorXd& z);

// One controller frame of eq33 by forward Euler with z of frame k held
// (dsn~sim-setup-controller-discretization~1): Ehat_{k+1} = Ehat_k + T Ehat_dot_k.
Eigen::VectorXd observer_step(const ReferenceModel& model, const ObserverDesign& observer, const Eigen::VectorXd& E_hat,
                              const Eigen::VectorXd& z, double T);

// dsn~f15-observer-discretization~1: eq33 discretized exactly for z held over a frame of T s
// (zero-order hold): Ehat_{k+1} = Phi Ehat_k + Gamma z_k, Phi = e^{Atilde T},
// Gamma = Atilde^-1 (Phi - I) F. Stable for every Hurwitz Atilde, whatever T.
struct DiscreteObserver {
  Eigen::MatrixXd Phi;    // r_t x r_t
  Eigen::MatrixXd Gamma;  // r_t x m
};
DiscreteObserver zero_order_hold_observer(const ObserverDesign& observer, double T);
Eigen::VectorXd observer_step(const DiscreteObserver& observer, const Eigen::VectorXd& E_hat, const Eigen::VectorXd& z);

// eq35: Etilde_dot = Atilde Etilde - B (Delta - nu_ad + d - K_e Etilde), Etilde = terms.E_tilde.
Eigen::VectorXd observer_error_derivative(const ReferenceModel& model, const ObserverDesign& observer,
                                          const MatchingGains& gains, const MatchedTerms& terms);

// dsn~eq35-observer-error-matrix~1: with Delta = nu_ad and d = 0, eq35 is
// Etilde_dot = (Atilde + B K_e) Etilde = (A - F C) Etilde: the observer error decays with the
// poles of A - F C (the integrator chain's, eq20), not with those of Atilde. Atilde Hurwitz
// (eq34) does not imply A - F C Hurwitz.
Eigen::MatrixXd observer_error_matrix(const ReferenceModel& model, const ObserverDesign& observer,
                                      const MatchingGains& gains);
// Throws NotHurwitzDesignError naming the poles when A - F C is not Hurwitz.
void require_stable_observer_error(const ReferenceModel& model, const ObserverDesign& observer,
                                   const MatchingGains& gains);

// eq32: A_M^T P + P A_M = -Q, Q = Q^T > 0 (dsn~eq32-lyapunov-matrix~1). When Q is
// block-diagonal by channel, P is solved channel by channel and is exactly block-diagonal.
Eigen::MatrixXd reference_lyapunov_matrix(const ReferenceModel& model, const Eigen::MatrixXd& Q);

// eq36: Atilde^T Ptilde + Ptilde Atilde = -Qtilde, Qtilde = Qtilde^T > 0; per channel when
// Atilde and Qtilde are both block-diagonal.
Eigen::MatrixXd observer_lyapunov_matrix(const ReferenceModel& model, const ObserverDesign& observer,
                                         const Eigen::MatrixXd& Q_tilde);

}  // namespace andi::design
