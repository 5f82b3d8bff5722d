#include <catch2/catch.hpp>

#include <vector>

#include "andi/benchmark/first_order_shl.hpp"
#include "andi/core/error.hpp"

using namespace andi::benchmark;

// [utest->dsn~first-order-shl-case~1]
TEST_CASE("first-order exact-SHL case: a network whose sizes do not fit n1 = 1, n3 = 1 and n2 is refused, naming n2",
          "[benchmark][first-order]") {
  const FirstOrderShlCase good = first_order_shl_case();
  const Eigen::Index n2 = good.choices.n2;
  // Each of the eight sizes wrong in turn (potentials, then V*, W*, V0, W0 by rows and columns).
  std::vector<FirstOrderShlCase> bad(9, good);
  bad[0].potentials = Eigen::VectorXd::Zero(n2 + 1);
  bad[1].ideal.V = Eigen::MatrixXd::Zero(3, n2);
  bad[2].ideal.V = Eigen::MatrixXd::Zero(2, n2 + 1);
  bad[3].ideal.W = Eigen::MatrixXd::Zero(n2, 1);
  bad[4].ideal.W = Eigen::MatrixXd::Zero(n2 + 1, 2);
  bad[5].initial.V = Eigen::MatrixXd::Zero(1, n2);
  bad[6].initial.V = Eigen::MatrixXd::Zero(2, n2 - 1);
  bad[7].initial.W = Eigen::MatrixXd::Zero(n2 + 2, 1);
  bad[8].initial.W = Eigen::MatrixXd::Zero(n2 + 1, 0);
  for (std::size_t k = 0; k < bad.size(); ++k) {
    INFO("case " << k);
    CHECK_THROWS_AS(first_order_shl_case(good.choices, bad[k].potentials, bad[k].ideal, bad[k].initial), andi::Error);
    CHECK_THROWS_WITH(
        first_order_shl_case(good.choices, bad[k].potentials, bad[k].ideal, bad[k].initial),
        Catch::Contains("dsn~first-order-shl-case~1") && Catch::Contains("do not fit n1 = 1, n2 = 4, n3 = 1"));
  }
  // The sizes that fit give the same case as the default one.
  const FirstOrderShlCase again = first_order_shl_case(good.choices, good.potentials, good.ideal, good.initial);
  CHECK(again.P == good.P);
  CHECK(again.ideal.W == good.ideal.W);
}

// [utest->dsn~first-order-shl-case~1]
TEST_CASE(
    "first-order exact-SHL state: (y, y_M, Ehat, vec What, vec Vhat) round-trips, an estimate of other sizes is "
    "refused",
    "[benchmark][first-order]") {
  const FirstOrderShlCase c = first_order_shl_case();
  const Eigen::VectorXd s = first_order_shl_state(c, 0.5, 0.25, -0.125, c.ideal);
  REQUIRE(s.size() == 3 + c.ideal.W.size() + c.ideal.V.size());
  CHECK(s.head<3>() == Eigen::Vector3d(0.5, 0.25, -0.125));
  const andi::nn::ShlWeights back = first_order_shl_estimate(c, s);
  CHECK(back.W == c.ideal.W);
  CHECK(back.V == c.ideal.V);
  andi::nn::ShlWeights wrong = c.ideal;
  wrong.W = Eigen::MatrixXd::Zero(c.ideal.W.rows() + 1, 1);
  CHECK_THROWS_WITH(first_order_shl_state(c, 0.0, 0.0, 0.0, wrong),
                    Catch::Contains("the estimate's sizes differ from the network's"));
  wrong = c.ideal;
  wrong.V = Eigen::MatrixXd::Zero(2, c.ideal.V.cols() + 1);
  CHECK_THROWS_AS(first_order_shl_state(c, 0.0, 0.0, 0.0, wrong), andi::Error);
}
