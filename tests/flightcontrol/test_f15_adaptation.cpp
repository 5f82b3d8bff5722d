#include <catch2/catch.hpp>

#include "andi/flightcontrol/f15_adaptation.hpp"

using namespace andi;
using namespace andi::flightcontrol;

// [utest->req~tab1~1]
// [utest->dsn~eq10-one-network-per-channel~1]
TEST_CASE(
    "tab1: Table 1's gains per channel, and one scalar-output network of 23 + 1 inputs and 10 + 1 "
    "hidden units per channel",
    "[flightcontrol][tab1]") {
  const Table1 table;
  CHECK(table.channels[0].gamma_v == 3.0);
  CHECK(table.channels[0].gamma_w == 3.0);
  CHECK(table.channels[0].kappa == 0.5);
  CHECK(table.channels[1].gamma_v == 5.0);
  CHECK(table.channels[1].gamma_w == 4.0);
  CHECK(table.channels[1].kappa == 0.1);
  CHECK(table.channels[2].gamma_v == 3.0);
  CHECK(table.channels[2].gamma_w == 3.0);
  CHECK(table.channels[2].kappa == 0.1);
  CHECK(table.delay_s == 0.01);
  for (int channel = 0; channel < 3; ++channel) {
    const nn::AdaptiveElement net = channel_network(table, channel, 100 + channel, 200 + channel, 0.1);
    CHECK(net.initial.V.rows() == 24);
    CHECK(net.initial.V.cols() == 10);
    CHECK(net.initial.W.rows() == 11);
    CHECK(net.initial.W.cols() == 1);
    CHECK(net.activation_potentials.size() == 10);
    CHECK(net.activation_potentials.minCoeff() >= 0.1);
    CHECK(net.activation_potentials.maxCoeff() <= 0.5);
    const auto& p = table.channels[static_cast<std::size_t>(channel)];
    CHECK(net.gains.Gamma_v.isApprox(p.gamma_v * Eigen::MatrixXd::Identity(24, 24)));
    CHECK(net.gains.Gamma_w.isApprox(p.gamma_w * Eigen::MatrixXd::Identity(11, 11)));
    CHECK(net.gains.kappa_v == p.kappa);
    CHECK(net.gains.kappa_w == p.kappa);
  }
  CHECK_THROWS_WITH(channel_network(table, 3, 1, 2, 0.1), Catch::Contains("req~tab1~1"));
}

// [utest->dsn~f15-nn-inputs~1]
TEST_CASE(
    "dsn~f15-nn-inputs: 7 measurements of 2 taps and 3 effective controls of 3 taps make the 23 inputs, "
    "order one at the sizes of the manoeuvres",
    "[flightcontrol][nn-inputs]") {
  const nn::InputLayout layout = f15_input_layout(0.01);
  nn::validate(layout, 23);
  NnMeasurements m;
  m.alpha_rad = 0.7;   // 40 deg
  m.p_s_rad_s = 0.44;  // 25 deg/s
  m.theta_rad = 0.5;
  const Eigen::VectorXd first = m.vector();
  REQUIRE(first.size() == 7);
  nn::InputHistory history(layout, first, Eigen::Vector3d(0.1, -0.2, 0.05));
  const Eigen::VectorXd mu = history.assemble(first);
  REQUIRE(mu.size() == 24);
  CHECK(mu(0) == 1.0);
  CHECK(mu(1) == Approx(0.7 / 0.5));   // alpha value
  CHECK(mu(2) == 0.0);                 // its quotient, history at rest
  CHECK(mu(5) == Approx(0.44 / 0.5));  // p_s
  CHECK(mu(15) == Approx(0.1 / 0.3));  // delta_ac one frame back
  CHECK(mu.cwiseAbs().maxCoeff() <= 2.0);
}
