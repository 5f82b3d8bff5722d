#include <catch2/catch.hpp>

#include <limits>

#include "andi/nn/input_history.hpp"

using namespace andi::nn;

namespace {

InputLayout two_signal_layout(bool quotients) {
  InputLayout layout;
  layout.measurements = {{"phi", 3, {1.0, 1.0, 1.0}}};
  layout.controls = {{"u", 2, {1.0, 1.0}}};
  layout.delay_s = 0.01;
  layout.difference_quotients = quotients;
  return layout;
}

}  // namespace

// [utest->req~nn-inputs~1]
// [utest->dsn~nn-inputs-delay-buffer~1]
// [utest->dsn~nn-inputs-no-algebraic-loop~1]
TEST_CASE("NN inputs: bias first, measurements now and one and two frames back, controls from earlier frames only",
          "[nn][inputs]") {
  InputHistory history(two_signal_layout(false), Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 7.0));
  // At rest: the buffers hold the first samples.
  Eigen::VectorXd mu = history.assemble(Eigen::VectorXd::Constant(1, 5.0));
  REQUIRE(mu.size() == 6);
  CHECK(mu == (Eigen::VectorXd(6) << 1, 5, 5, 5, 7, 7).finished());
  history.push(Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 8.0));
  history.push(Eigen::VectorXd::Constant(1, 6.0), Eigen::VectorXd::Constant(1, 9.0));
  mu = history.assemble(Eigen::VectorXd::Constant(1, 6.5));
  // phi now 6.5, one frame back 6, two back 5; u one frame back 9, two back 8.
  CHECK(mu == (Eigen::VectorXd(6) << 1, 6.5, 6, 5, 9, 8).finished());
  // The current frame's control never enters: assemble() takes no control argument.
}

// [utest->dsn~nn-inputs-composition~1]
TEST_CASE("NN inputs: difference quotients recombine the same samples, scaled per entry", "[nn][inputs]") {
  InputLayout layout = two_signal_layout(true);
  layout.measurements[0].scales = {2.0, 10.0, 100.0};
  InputHistory history(layout, Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.0));
  // phi samples 0.00, 0.01, 0.03 (newest last): value 0.03, first quotient (0.03 - 0.01)/0.01 = 2,
  // second quotient (0.03 - 2 * 0.01 + 0) / 0.01^2 = 100.
  history.push(Eigen::VectorXd::Constant(1, 0.01), Eigen::VectorXd::Constant(1, 1.0));
  const Eigen::VectorXd mu = history.assemble(Eigen::VectorXd::Constant(1, 0.03));
  CHECK(mu(0) == 1.0);
  CHECK(mu(1) == Approx(0.03 / 2.0).epsilon(1e-14));
  CHECK(mu(2) == Approx(2.0 / 10.0).epsilon(1e-12));
  CHECK(mu(3) == Approx(100.0 / 100.0).epsilon(1e-10));
  // Controls: u(k-1) = 1, first quotient (1 - 0)/0.01 = 100.
  CHECK(mu(4) == 1.0);
  CHECK(mu(5) == Approx(100.0).epsilon(1e-12));
}

// [utest->req~nn-inputs~1]
TEST_CASE("NN inputs: layouts that do not fit are refused naming the signal", "[nn][inputs]") {
  InputLayout layout = two_signal_layout(false);
  CHECK(layout.input_count() == 5);
  CHECK_NOTHROW(validate(layout, 5));
  CHECK_THROWS_WITH(validate(layout, 23), Catch::Contains("5 inputs, the network n1 = 23"));
  layout.controls[0].scales = {1.0};
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("signal 'u' has 2 taps and 1 scales"));
  layout = two_signal_layout(false);
  layout.measurements[0].scales[1] = 0.0;
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("'phi' has a scale 0"));
}

// [utest->dsn~nn-inputs-delay-buffer~1]
TEST_CASE("NN inputs: the delay must be the controller frame", "[nn][inputs]") {
  const InputLayout layout = two_signal_layout(false);  // d = 0.01 s
  CHECK_NOTHROW(require_frame_delay(layout, 0.01));
  CHECK_THROWS_WITH(require_frame_delay(layout, 0.005), Catch::Contains("is not the controller frame"));
}

// [utest->req~nn-inputs~1]
TEST_CASE(
    "NN inputs: a delay that is not positive and finite, a signal without taps or with a NaN scale are "
    "refused naming the value or the signal",
    "[nn][inputs]") {
  InputLayout layout = two_signal_layout(false);
  layout.delay_s = 0.0;
  CHECK_THROWS_AS(validate(layout), NetworkInputError);
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("the delay d = 0.000000 s must be positive"));
  layout.delay_s = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("the delay d = inf s must be positive"));
  layout = two_signal_layout(false);
  layout.measurements[0].taps = 0;
  layout.measurements[0].scales = {};
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("signal 'phi' has 0 taps and 0 scales"));
  layout = two_signal_layout(false);
  // A NaN scale with the traps on: the check uses std::isgreater and std::isfinite.
  layout.controls[0].scales[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(validate(layout), NetworkInputError);
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("signal 'u' has a scale nan"));
  layout = two_signal_layout(false);
  layout.measurements[0].scales[2] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validate(layout), Catch::Contains("'phi' has a scale inf"));
}

// [utest->dsn~nn-inputs-delay-buffer~1]
// [utest->req~nn-inputs~1]
TEST_CASE(
    "NN inputs: first, current and pushed samples that do not match the layout's signal count are refused, "
    "a one-tap measurement keeps no past",
    "[nn][inputs]") {
  const Eigen::VectorXd one = Eigen::VectorXd::Constant(1, 1.0), two = Eigen::VectorXd::Zero(2);
  CHECK_THROWS_AS(InputHistory(two_signal_layout(false), two, one), NetworkInputError);
  CHECK_THROWS_WITH(InputHistory(two_signal_layout(false), two, one),
                    Catch::Contains("first samples do not match the layout's signal count"));
  CHECK_THROWS_WITH(InputHistory(two_signal_layout(false), one, two),
                    Catch::Contains("first samples do not match the layout's signal count"));
  InputHistory history(two_signal_layout(false), one, one);
  CHECK_THROWS_AS(history.assemble(two), NetworkInputError);
  CHECK_THROWS_WITH(history.assemble(two), Catch::Contains("2 measurements for a layout of 1"));
  CHECK_THROWS_WITH(history.push(two, one), Catch::Contains("pushed samples do not match the layout's signal count"));
  CHECK_THROWS_WITH(history.push(one, two), Catch::Contains("pushed samples do not match the layout's signal count"));

  // One tap: the current measurement only; the push leaves nothing behind for it.
  InputLayout now_only = two_signal_layout(false);
  now_only.measurements[0].taps = 1;
  now_only.measurements[0].scales = {2.0};
  InputHistory h(now_only, one, one);
  h.push(Eigen::VectorXd::Constant(1, 3.0), Eigen::VectorXd::Constant(1, 4.0));
  // mu = (1, phi now / 2, u one frame back, u two frames back).
  CHECK(h.assemble(Eigen::VectorXd::Constant(1, 5.0)) == Eigen::Vector4d(1.0, 2.5, 4.0, 1.0));
}
