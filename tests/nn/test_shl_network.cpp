#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "andi/nn/shl_network.hpp"
#include "support/fp_traps.hpp"
#include "support/random.hpp"

using namespace andi::nn;

// [utest->req~eq12~1]
TEST_CASE("eq12: the sigmoid is symmetric, 1/2 at zero, saturates without NaN", "[nn][sigmoid]") {
  for (const double a : {0.1, 0.3, 0.5, 2.0}) {
    CHECK(sigmoid(a, 0.0) == 0.5);
    CHECK(sigmoid_slope(a, 0.0) == Approx(a / 4.0).epsilon(1e-15));
    for (const double z : {-7.0, -1.0, 0.3, 4.0}) {
      // 1 - sigma(z) is exact to one rounding of a number near 1: an absolute eps.
      CHECK(sigmoid(a, -z) == Approx(1.0 - sigmoid(a, z)).epsilon(0.0).margin(2.3e-16));
      CHECK(sigmoid_slope(a, z) <= a / 4.0);
    }
  }
  for (const double z : {1e3, -1e3, 1e6, -1e6}) {
    const double s = sigmoid(1.0, z);
    CHECK(std::isfinite(s));
    CHECK(std::isfinite(sigmoid_slope(1.0, z)));
    CHECK(s == (z > 0 ? 1.0 : 0.0));
  }
}

// [utest->req~eq12~1]
TEST_CASE("eq12: the slope agrees with central finite differences", "[nn][sigmoid][property]") {
  rc::prop("d sigma/dz", [] {
    const double a = 0.1 + 0.4 * *rc::gen::inRange(0, 1001) / 1000.0;
    const double z = *rc::gen::inRange(-20000, 20001) / 1000.0;
    // Step h = 1e-4: truncation h^2 |sigma'''| / 6 <= h^2 a^3 / 6 (|sigma'''| <= a^3 / 8 < a^3),
    // rounding 2 eps / h; both below 1e-9.
    const double h = 1e-4;
    const double fd = (sigmoid(a, z + h) - sigmoid(a, z - h)) / (2 * h);
    RC_ASSERT(std::abs(fd - sigmoid_slope(a, z)) <= 1e-9);
  });
}

// [utest->req~eq11~1]
// [utest->dsn~eq11-bias-unit~1]
// [utest->dsn~eq13-jacobian-shape~1]
TEST_CASE("eq11: sigmabar has the bias unit 1 first, its Jacobian has a zero first row and matches finite differences",
          "[nn][hidden][property]") {
  rc::prop("hidden layer", [] {
    const auto n2 = *rc::gen::inRange<Eigen::Index>(1, 16);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const Eigen::VectorXd a = draw_activation_potentials(n2, seed);
    const Eigen::VectorXd z = andi::testing::random_matrix(n2, 1, seed + 1, 20.0);
    const HiddenLayer layer = hidden_layer(a, z);
    RC_ASSERT(layer.sigma_bar.size() == n2 + 1);
    RC_ASSERT(layer.sigma_bar(0) == 1.0);
    RC_ASSERT((layer.sigma_bar.tail(n2).array() > 0.0).all());
    RC_ASSERT((layer.sigma_bar.tail(n2).array() < 1.0).all());
    RC_ASSERT(layer.sigma_prime.rows() == n2 + 1);
    RC_ASSERT(layer.sigma_prime.cols() == n2);
    RC_ASSERT(layer.sigma_prime.row(0).isZero(0.0));
    const double h = 1e-4;
    for (Eigen::Index j = 0; j < n2; ++j) {
      const Eigen::VectorXd dz = Eigen::VectorXd::Unit(n2, j) * h;
      const Eigen::VectorXd fd = (hidden_layer(a, z + dz).sigma_bar - hidden_layer(a, z - dz).sigma_bar) / (2 * h);
      RC_ASSERT((fd - layer.sigma_prime.col(j)).cwiseAbs().maxCoeff() <= 1e-9);
    }
  });
}

// [utest->req~eq10~1]
TEST_CASE("eq10: a hand-computed network", "[nn][output]") {
  // n1 = 1, n2 = 2, n3 = 1; mu = [bias 1, x = 2].
  ShlWeights w;
  w.V.resize(2, 2);
  w.V << 0.0, 1.0,  // bias row
      1.0, -1.0;    // x row
  w.W.resize(3, 1);
  w.W << 0.5, 1.0, -2.0;
  const Eigen::Vector2d a(1.0, 2.0);
  const Eigen::Vector2d mu(1.0, 2.0);
  // z = V^T mu = (2, -1); sigma_1 = 1/(1+e^-2), sigma_2 = 1/(1+e^2) (a_2 z_2 = -2).
  const double s1 = 1.0 / (1.0 + std::exp(-2.0));
  const double s2 = 1.0 / (1.0 + std::exp(2.0));
  const NetworkEvaluation e = evaluate(a, w, mu);
  CHECK(e.hidden.z(0) == 2.0);
  CHECK(e.hidden.z(1) == -1.0);
  REQUIRE(e.nu_ad.size() == 1);
  CHECK(e.nu_ad(0) == Approx(0.5 + s1 - 2.0 * s2).epsilon(1e-15));
  CHECK(e.nu_ad(0) == Approx(1.1423912339336472).epsilon(1e-15));

  // Only the bias row of W non-zero: nu_ad is that row, whatever mu.
  ShlWeights bias_only{w.V, Eigen::MatrixXd::Zero(3, 2)};
  bias_only.W.row(0) << 0.25, -4.0;
  CHECK(evaluate(a, bias_only, Eigen::Vector2d(1.0, -30.0)).nu_ad.isApprox(Eigen::Vector2d(0.25, -4.0)));
}

// [utest->req~eq10~1]
TEST_CASE("eq10: sizes that do not fit are refused with the item named", "[nn][output]") {
  ShlNetwork net{Eigen::Vector2d(0.2, 0.3), {Eigen::MatrixXd::Zero(4, 2), Eigen::MatrixXd::Zero(3, 1)}};
  CHECK_NOTHROW(validate(net));
  CHECK_THROWS_WITH(evaluate(net, Eigen::VectorXd::Zero(3)),
                    Catch::Contains("req~eq10~1") && Catch::Contains("mu has 3"));
  ShlNetwork bad_w = net;
  bad_w.weights.W = Eigen::MatrixXd::Zero(2, 1);
  CHECK_THROWS_AS(validate(bad_w), NetworkInputError);
  ShlNetwork bad_a = net;
  bad_a.activation_potentials(1) = -0.1;
  CHECK_THROWS_WITH(validate(bad_a), Catch::Contains("a_2 = -0.1"));
}

// [utest->req~act-potentials~1]
// [utest->dsn~act-potentials-draw~1]
TEST_CASE("act-potentials: seeded uniform draws in [0.1, 0.5], reproducible on every platform", "[nn][init]") {
  // SplitMix64's published first output for seed 0 is 0xE220A8397B1DCDAF; our draw is its top
  // 53 bits scaled to [0, 1).
  SeededUniform u(0);
  CHECK(u.next() == static_cast<double>(0xE220A8397B1DCDAFull >> 11) * 0x1.0p-53);

  const Eigen::VectorXd a = draw_activation_potentials(10, 42);
  REQUIRE(a.size() == 10);
  CHECK((a.array() >= 0.1).all());
  CHECK((a.array() <= 0.5).all());
  CHECK(a == draw_activation_potentials(10, 42));
  CHECK(a != draw_activation_potentials(10, 43));
  CHECK(a.maxCoeff() - a.minCoeff() > 0.1);  // spread over the interval, not one value
  CHECK_THROWS_AS(draw_activation_potentials(0, 1), NetworkInputError);
}

TEST_CASE("seeded uniform matrix: the draws of one stream, column by column, in [lo, hi]", "[nn][init]") {
  SeededUniform stream(11);
  const Eigen::MatrixXd M = SeededUniform(11).matrix(3, 2, -2.0, 0.5);
  REQUIRE(M.rows() == 3);
  REQUIRE(M.cols() == 2);
  for (Eigen::Index j = 0; j < 2; ++j) {
    for (Eigen::Index i = 0; i < 3; ++i) CHECK(M(i, j) == stream.next(-2.0, 0.5));
  }
  CHECK((M.array() >= -2.0).all());
  CHECK((M.array() <= 0.5).all());
}

// [utest->dsn~eq13-initial-weights~1]
TEST_CASE("initial guesses: W0 = 0 and V0 seeded in [-s, s]", "[nn][init]") {
  const ShlWeights w = initial_weights(23, 10, 1, 7, 0.1);
  CHECK(w.V.rows() == 24);
  CHECK(w.V.cols() == 10);
  CHECK(w.W.rows() == 11);
  CHECK(w.W.cols() == 1);
  CHECK(w.W.isZero(0.0));
  CHECK(w.V.cwiseAbs().maxCoeff() <= 0.1);
  CHECK(w.V.cwiseAbs().maxCoeff() > 0.0);
  CHECK(w.V == initial_weights(23, 10, 1, 7, 0.1).V);
  CHECK(initial_weights(23, 10, 1, 7, 0.0).V.isZero(0.0));
  CHECK_THROWS_AS(initial_weights(23, 0, 1, 7, 0.1), NetworkInputError);
}

// [utest->req~eq11~1]
// [utest->req~eq10~1]
TEST_CASE("eq10, eq11: a z or a W whose size does not fit the hidden layer is refused with both sizes named",
          "[nn][output]") {
  CHECK_THROWS_AS(hidden_layer(Eigen::Vector2d(0.2, 0.3), Eigen::Vector3d::Zero()), NetworkInputError);
  CHECK_THROWS_WITH(hidden_layer(Eigen::Vector2d(0.2, 0.3), Eigen::Vector3d::Zero()),
                    Catch::Contains("hidden layer (req~eq11~1): z has 3 entries, the layer 2 neurons"));
  const ShlWeights short_w{Eigen::MatrixXd::Zero(4, 2), Eigen::MatrixXd::Zero(2, 1)};
  CHECK_THROWS_AS(evaluate(Eigen::Vector2d(0.2, 0.3), short_w, Eigen::VectorXd::Zero(4)), NetworkInputError);
  CHECK_THROWS_WITH(evaluate(Eigen::Vector2d(0.2, 0.3), short_w, Eigen::VectorXd::Zero(4)),
                    Catch::Contains("NN output (req~eq10~1): W has 2 rows, expected n2 + 1 = 3"));
}

// [utest->req~eq10~1]
// [utest->req~eq12~1]
TEST_CASE(
    "SHL network validation: a count of potentials, an empty layer or output, a missing bias row, a W of the "
    "wrong height, a NaN potential or a non-finite weight is refused with the item named",
    "[nn][output]") {
  const ShlNetwork net{Eigen::Vector2d(0.2, 0.3), {Eigen::MatrixXd::Zero(4, 2), Eigen::MatrixXd::Zero(3, 1)}};
  ShlNetwork count = net;
  count.activation_potentials = Eigen::Vector3d(0.2, 0.3, 0.4);
  CHECK_THROWS_AS(validate(count), NetworkInputError);
  CHECK_THROWS_WITH(validate(count), Catch::Contains("3 activation potentials for 2 hidden neurons"));
  const char* const empty_message = "n2 and n3 must be at least 1 and V must have a bias row";
  const ShlNetwork no_hidden{Eigen::VectorXd(0), {Eigen::MatrixXd::Zero(4, 0), Eigen::MatrixXd::Zero(1, 1)}};
  CHECK_THROWS_WITH(validate(no_hidden), Catch::Contains(empty_message));
  const ShlNetwork no_bias{Eigen::Vector2d(0.2, 0.3), {Eigen::MatrixXd::Zero(0, 2), Eigen::MatrixXd::Zero(3, 1)}};
  CHECK_THROWS_WITH(validate(no_bias), Catch::Contains(empty_message));
  const ShlNetwork no_output{Eigen::Vector2d(0.2, 0.3), {Eigen::MatrixXd::Zero(4, 2), Eigen::MatrixXd::Zero(3, 0)}};
  CHECK_THROWS_AS(validate(no_output), NetworkInputError);
  CHECK_THROWS_WITH(validate(no_output), Catch::Contains(empty_message));
  ShlNetwork tall_w = net;
  tall_w.weights.W = Eigen::MatrixXd::Zero(4, 1);
  CHECK_THROWS_WITH(validate(tall_w), Catch::Contains("W has 4 rows, expected n2 + 1 = 3"));
  ShlNetwork zero_a = net;
  zero_a.activation_potentials(0) = 0.0;
  CHECK_THROWS_WITH(validate(zero_a), Catch::Contains("a_1 = 0.000000 is not a positive finite number"));
  {
    // A NaN potential and an infinite weight on purpose: the checks use std::isfinite first, so
    // nothing is computed with them.
    const andi::testing::FpTrapsOff non_finite_input;
    ShlNetwork nan_a = net;
    nan_a.activation_potentials(1) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(validate(nan_a), NetworkInputError);
    CHECK_THROWS_WITH(validate(nan_a), Catch::Contains("a_2 = nan"));
    ShlNetwork inf_v = net;
    inf_v.weights.V(3, 1) = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(validate(inf_v), Catch::Contains("SHL network (req~eq10~1): a weight is not finite"));
    ShlNetwork nan_w = net;
    nan_w.weights.W(2, 0) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(validate(nan_w), NetworkInputError);
    CHECK_THROWS_WITH(validate(nan_w), Catch::Contains("a weight is not finite"));
  }
}

// [utest->req~act-potentials~1]
TEST_CASE("act-potentials: lo <= 0, hi < lo or a NaN bound is refused with the interval named", "[nn][init]") {
  CHECK_THROWS_WITH(draw_activation_potentials(0, 1), Catch::Contains("got n2 = 0"));
  CHECK_THROWS_AS(draw_activation_potentials(3, 1, 0.0, 0.5), NetworkInputError);
  CHECK_THROWS_WITH(draw_activation_potentials(3, 1, 0.0, 0.5), Catch::Contains("[0.000000, 0.500000]"));
  CHECK_THROWS_WITH(draw_activation_potentials(3, 1, 0.4, 0.3), Catch::Contains("[0.400000, 0.300000]"));
  {
    // A NaN bound on purpose: the check compares with std::isgreater, which raises nothing.
    const andi::testing::FpTrapsOff nan_bound;
    CHECK_THROWS_AS(draw_activation_potentials(3, 1, 0.1, std::numeric_limits<double>::quiet_NaN()), NetworkInputError);
  }
  // lo = hi is allowed: every potential is that value.
  CHECK(draw_activation_potentials(3, 1, 0.25, 0.25) == Eigen::Vector3d::Constant(0.25));
}

// [utest->dsn~eq13-initial-weights~1]
TEST_CASE("initial guesses: n1 < 0, n3 < 1, a negative or an infinite v_scale is refused", "[nn][init]") {
  const char* const message = "need n1 >= 0, n2 >= 1, n3 >= 1 and a finite v_scale >= 0";
  CHECK_THROWS_AS(initial_weights(-1, 10, 1, 7, 0.1), NetworkInputError);
  CHECK_THROWS_WITH(initial_weights(-1, 10, 1, 7, 0.1), Catch::Contains(message));
  CHECK_THROWS_WITH(initial_weights(23, 10, 0, 7, 0.1), Catch::Contains(message));
  CHECK_THROWS_AS(initial_weights(23, 10, 1, 7, -0.1), NetworkInputError);
  CHECK_THROWS_AS(initial_weights(23, 10, 1, 7, std::numeric_limits<double>::infinity()), NetworkInputError);
  // n1 = 0: V is the bias row alone.
  CHECK(initial_weights(0, 2, 1, 7, 0.1).V.rows() == 1);
}
