#pragma once
// The fixed linear part of an adaptive NDI design (Section IV): reference model (eq23-eq25),
// matching gains (eq30), observer (eq33-eq34), the P of eq32 and the B of eq20 used by the
// training signal, and the frame length; built and checked in one call.
#include <vector>

#include <Eigen/Dense>

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/design/reference_model.hpp"

namespace andi::design {

// How the controller steps the observer (dsn~sim-setup-controller-discretization~1,
// dsn~f15-observer-discretization~1).
enum class ObserverStepping { forward_euler, zero_order_hold };

struct LinearDesign {
  ReferenceModel reference;
  MatchingGains gains;
  ObserverDesign observer;
  Eigen::MatrixXd P;
  Eigen::MatrixXd B;
  double frame_s = 0.01;
  ObserverStepping stepping = ObserverStepping::forward_euler;
  DiscreteObserver discrete_observer;  // Phi, Gamma of the chosen stepping
};

// Builds the linear design from per-channel reference models, the Q of eq32 and the observer
// speed factor k_obs (dsn~eq33-observer-gain~1), and refuses one whose reference model is not
// stable under forward Euler at frame_s, whose observer is not (with forward-Euler stepping), or
// whose observer error matrix A - F C is not Hurwitz (dsn~eq35-observer-error-matrix~1).
LinearDesign linear_design(std::vector<ChannelModel> channels, const Eigen::MatrixXd& Q, double k_obs, double frame_s,
                           ObserverStepping stepping = ObserverStepping::forward_euler);

// One frame of the observer with the design's stepping: Ehat_{k+1} = Phi Ehat_k + Gamma z_k.
Eigen::VectorXd observer_frame(const LinearDesign& design, const Eigen::VectorXd& E_hat, const Eigen::VectorXd& z);

}  // namespace andi::design
