#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/core/error.hpp"
#include "andi/core/require.hpp"
#include "andi/design/design_error.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/nn/shl_network.hpp"

// These tests run under the test runner's FP traps, on purpose without testing::FpTrapsOff: the
// checks must throw their typed error for NaN and infinite input, not die with SIGFPE (finding
// F4: checks written `!(x > 0)` raise FE_INVALID for a NaN x, Eigen's allFinite() for an
// infinity; they now use std::isgreater and its kin and andi::all_finite, which raise nothing).
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// [utest->dsn~test-fp-traps~1]
TEST_CASE("all_finite: true only when every entry is finite, without raising under the FP traps",
          "[core][robustness]") {
  Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  CHECK(andi::all_finite(m));
  m(1, 0) = kInf;
  CHECK_FALSE(andi::all_finite(m));
  m(1, 0) = -kInf;
  CHECK_FALSE(andi::all_finite(m));
  m(1, 0) = kNaN;
  CHECK_FALSE(andi::all_finite(m));
  CHECK(andi::all_finite(Eigen::VectorXd(0)));
  CHECK(andi::all_finite(Eigen::Vector3d(std::numeric_limits<double>::max(), -1.0, 4.9e-324)));
}

// [utest->dsn~test-fp-traps~1]
TEST_CASE("checks of NaN and infinite input throw their typed error under the FP traps (F4)", "[core][robustness]") {
  // An ordered comparison with NaN (a positive time constant, k_obs > 1).
  CHECK_THROWS_AS(andi::design::ChannelModel::first_order(kNaN), andi::design::DesignError);
  const andi::design::ReferenceModel model =
      andi::design::reference_model({andi::design::ChannelModel::first_order(0.3)});
  CHECK_THROWS_WITH(andi::design::observer_gain(model, kNaN), Catch::Contains("must be finite and > 1"));
  // allFinite() on an infinity (inf - inf): a Lyapunov equation, a plant state, NN weights.
  Eigen::Matrix2d A = -Eigen::Matrix2d::Identity();
  A(0, 1) = kInf;
  CHECK_THROWS_AS(andi::linalg::solve_lyapunov(A, Eigen::Matrix2d::Identity()), andi::linalg::InvalidLyapunovInput);
  const andi::benchmark::WingRockPlant plant(andi::benchmark::literature_wing_rock());
  CHECK_THROWS_WITH(andi::ndi::regulated_output(plant, Eigen::Vector2d(kInf, 0.0)), Catch::Contains("non-finite"));
  andi::nn::ShlNetwork network{Eigen::VectorXd::Constant(2, 0.3),
                               {Eigen::MatrixXd::Zero(3, 2), Eigen::MatrixXd::Zero(3, 1)}};
  network.weights.W(1, 0) = kInf;
  CHECK_THROWS_WITH(andi::nn::validate(network), Catch::Contains("a weight is not finite"));
}
