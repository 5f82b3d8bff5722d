#pragma once
// The output-feedback adaptive NDI controller of Section IV as one discrete frame
// (dsn~fig1-frame-order~1): reference model (eq23, with the hedge input of Fig. 7b), observer
// (eq33), NN (eq10) with its weight laws (eq13), pseudocontrol (eq27) and the approximate
// inverse (eq4). It sees measurements and commands only; the plant is the caller's.
#include <Eigen/Dense>

#include "andi/design/linear_design.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/nn/weight_laws.hpp"

namespace andi::controller {

// The controller's own state between frames.
struct ControllerState {
  Eigen::VectorXd y_M;    // reference-model state, r_t entries
  Eigen::VectorXd E_hat;  // observer state, r_t entries
  nn::ShlWeights weights;
};

// The controller at rest at a measured output y0: y_M = (y0, 0, ..), E_hat = 0, weights at the
// initial guesses (dsn~eq33-innovation~1, dsn~eq13-initial-weights~1).
ControllerState initial_controller_state(const design::LinearDesign& design, const nn::AdaptiveElement& adaptive,
                                         const Eigen::VectorXd& y0);

struct FrameInput {
  Eigen::VectorXd meas;  // what the onboard model needs (dsn~eq4-inverse-arguments~1)
  Eigen::VectorXd y;     // measured regulated outputs, m entries
  Eigen::VectorXd y_c;   // commands, m entries
  Eigen::VectorXd mu;    // the NN input of this frame (nn-inputs), n1 + 1 entries
  Eigen::VectorXd nu_h;  // the hedge of this frame (zero when nothing limits)
};

struct FrameOutput {
  design::Pseudocontrol pseudocontrol;  // nu_dc, nu_rm, nu_ad, nu of eq27
  Eigen::VectorXd z;                    // innovation C y_M - y
  Eigen::VectorXd u;                    // commanded control, hhat^-1(meas, nu) (eq4)
  Eigen::RowVectorXd training_signal;   // Ehat^T P B
  ControllerState next;                 // the state at the next frame
};

// One frame, in the order of dsn~fig1-frame-order~1.
FrameOutput controller_frame(const design::LinearDesign& design, const nn::AdaptiveElement& adaptive,
                             const ndi::OnboardModel& model, const ControllerState& state, const FrameInput& in);

}  // namespace andi::controller
