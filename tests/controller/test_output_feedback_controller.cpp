#include <catch2/catch.hpp>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/controller/output_feedback_controller.hpp"

using namespace andi;

// [utest->dsn~fig1-command-filter~1]
TEST_CASE("fig1: the raw command drives the hedged reference model directly, with no filter between",
          "[controller][fig1]") {
  const Eigen::MatrixXd Q = design::second_order_lyapunov_weight(2.0, 1.0);
  const design::LinearDesign lin = design::linear_design({design::ChannelModel::second_order(2.0, 1.0)}, Q, 10.0, 0.01);
  nn::AdaptiveElement adaptive;
  adaptive.enabled = false;
  adaptive.initial = {Eigen::MatrixXd::Zero(3, 2), Eigen::MatrixXd::Zero(3, 1)};
  controller::ControllerState state{Eigen::Vector2d(0.1, -0.3), Eigen::Vector2d(0.01, 0.02), adaptive.initial};
  controller::FrameInput in;
  in.meas = Eigen::VectorXd::Zero(2);
  in.y = Eigen::VectorXd::Constant(1, 0.05);
  in.y_c = Eigen::VectorXd::Constant(1, 0.7);
  in.mu = Eigen::VectorXd::Zero(3);
  for (const double hedge : {0.0, 0.4}) {
    in.nu_h = Eigen::VectorXd::Constant(1, hedge);
    const controller::FrameOutput out =
        controller::controller_frame(lin, adaptive, benchmark::DoubleIntegratorModel{}, state, in);
    // Bitwise: the frame must call the same step on the same values.
    CHECK(out.next.y_M == design::reference_model_step(lin.reference, state.y_M, in.y_c, in.nu_h, lin.frame_s));
  }
}
