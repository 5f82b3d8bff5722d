#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include "andi/design/output_structure.hpp"
#include "design/design_cases.hpp"

using namespace andi::design;
using andi::testing::random_vector;

namespace {

RelativeDegree generate_relative_degree() {
  const auto m = *rc::gen::inRange<std::size_t>(1, 5);
  return RelativeDegree(*rc::gen::container<std::vector<Eigen::Index>>(m, rc::gen::inRange<Eigen::Index>(1, 5)));
}

Eigen::MatrixXd power(const Eigen::MatrixXd& A, Eigen::Index k) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  for (Eigen::Index i = 0; i < k; ++i) P = P * A;
  return P;
}

}  // namespace

// [utest->req~eq20~1]
TEST_CASE("eq20: channel-major index map, stacking and unstacking", "[design][structure]") {
  const RelativeDegree r({1, 2, 2});  // the F-15: p_s, alpha, beta
  CHECK(r.channels() == 3);
  CHECK(r.total() == 5);
  CHECK(r.offset(0) == 0);
  CHECK(r.offset(1) == 1);
  CHECK(r.offset(2) == 3);
  CHECK(r.index(1, 1) == 2);  // alpha_dot
  CHECK(r.last(2) == 4);      // beta_dot
  const Eigen::VectorXd ybar =
      stack_channels(r, {Eigen::VectorXd::Constant(1, 0.1), Eigen::Vector2d(0.2, 0.3), Eigen::Vector2d(0.4, 0.5)});
  CHECK(ybar == (Eigen::VectorXd(5) << 0.1, 0.2, 0.3, 0.4, 0.5).finished());
  CHECK(channel_block(r, ybar, 1) == Eigen::Vector2d(0.2, 0.3));

  CHECK_THROWS_AS(RelativeDegree({}), DimensionError);
  CHECK_THROWS_WITH(RelativeDegree({2, 0}), Catch::Contains("r_2 = 0") && Catch::Contains("req~eq20~1"));
  CHECK_THROWS_AS(r.index(0, 1), DimensionError);
  CHECK_THROWS_AS(r.order(3), DimensionError);
  CHECK_THROWS_WITH(stack_channels(r, {Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)}),
                    Catch::Contains("3 entries, expected 2"));
  CHECK_THROWS_AS(channel_block(r, Eigen::VectorXd::Zero(4), 0), DimensionError);
}

// [utest->req~eq20~1]
TEST_CASE("eq20: stacking round-trips and places y_i^(j) at offset(i) + j", "[design][structure][property]") {
  rc::prop("generated relative degrees", [] {
    const RelativeDegree r = generate_relative_degree();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    std::vector<Eigen::VectorXd> blocks;
    for (Eigen::Index i = 0; i < r.channels(); ++i)
      blocks.push_back(random_vector(r.order(i), seed + static_cast<std::uint64_t>(i)));
    const Eigen::VectorXd stacked = stack_channels(r, blocks);
    RC_ASSERT(stacked.size() == r.total());
    Eigen::Index expected_index = 0;
    for (Eigen::Index i = 0; i < r.channels(); ++i) {
      RC_ASSERT(channel_block(r, stacked, i) == blocks[static_cast<std::size_t>(i)]);
      for (Eigen::Index j = 0; j < r.order(i); ++j) {
        RC_ASSERT(r.index(i, j) == expected_index++);
        RC_ASSERT(stacked(r.index(i, j)) == blocks[static_cast<std::size_t>(i)](j));
      }
    }
  });
}

// [utest->req~eq21~1]
// [utest->req~eq20~1]
// [utest->req~eq31~1]
TEST_CASE(
    "eq21: A_i nilpotent of index r_i, B_i the last unit vector, (A_i, B_i) controllable, C picks the "
    "first entries",
    "[design][structure][property]") {
  rc::prop("generated relative degrees", [] {
    const RelativeDegree r = generate_relative_degree();
    const IntegratorChain chain = integrator_chain(r);
    RC_ASSERT(chain.A.rows() == r.total());
    RC_ASSERT(chain.B.rows() == r.total());
    RC_ASSERT(chain.B.cols() == r.channels());
    RC_ASSERT(chain.C.rows() == r.channels());
    RC_ASSERT(chain.C.cols() == r.total());
    for (Eigen::Index i = 0; i < r.channels(); ++i) {
      const Eigen::Index o = r.offset(i), n = r.order(i);
      const Eigen::MatrixXd A_i = chain.A.block(o, o, n, n);
      const Eigen::VectorXd B_i = chain.B.block(o, i, n, 1);
      // All entries are 0 or 1, so the powers are exact.
      RC_ASSERT(power(A_i, n).isZero(0.0));
      if (n > 1) RC_ASSERT(!power(A_i, n - 1).isZero(0.0));
      RC_ASSERT(B_i == Eigen::VectorXd::Unit(n, n - 1));
      // Controllability matrix [B_i, A_i B_i, ..., A_i^(r-1) B_i] is the exchange matrix.
      Eigen::MatrixXd controllability(n, n);
      for (Eigen::Index k = 0; k < n; ++k) controllability.col(k) = power(A_i, k) * B_i;
      RC_ASSERT(controllability == Eigen::MatrixXd::Identity(n, n).rowwise().reverse());
      RC_ASSERT(chain.C.row(i) == Eigen::RowVectorXd::Unit(r.total(), o));
    }
    // Nothing couples the channels.
    Eigen::MatrixXd blocks = Eigen::MatrixXd::Zero(r.total(), r.total());
    for (Eigen::Index i = 0; i < r.channels(); ++i) {
      blocks.block(r.offset(i), r.offset(i), r.order(i), r.order(i)) =
          chain.A.block(r.offset(i), r.offset(i), r.order(i), r.order(i));
    }
    RC_ASSERT(blocks == chain.A);
  });
}

// [utest->req~eq19~1]
TEST_CASE("eq19: each derivative is the next state, the highest one is nu + Delta + d",
          "[design][structure][property]") {
  rc::prop("generated relative degrees and signals", [] {
    const RelativeDegree r = generate_relative_degree();
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const IntegratorChain chain = integrator_chain(r);
    const Eigen::VectorXd ybar = random_vector(r.total(), seed, 3.0);
    const Eigen::VectorXd nu = random_vector(r.channels(), seed + 1, 3.0);
    const Eigen::VectorXd Delta = random_vector(r.channels(), seed + 2);
    const Eigen::VectorXd d = random_vector(r.channels(), seed + 3);
    const Eigen::VectorXd ybar_dot = output_dynamics(chain, ybar, nu, Delta, d);
    for (Eigen::Index i = 0; i < r.channels(); ++i) {
      for (Eigen::Index j = 0; j + 1 < r.order(i); ++j) RC_ASSERT(ybar_dot(r.index(i, j)) == ybar(r.index(i, j + 1)));
      // nu + Delta + d summed in the same order: the same two roundings.
      RC_ASSERT(ybar_dot(r.last(i)) == (nu(i) + Delta(i)) + d(i));
    }
    RC_ASSERT(apply_B(r, nu) == chain.B * nu);
    RC_ASSERT(apply_C(r, ybar) == chain.C * ybar);
  });
  const IntegratorChain chain = integrator_chain(RelativeDegree({1, 2}));
  CHECK_THROWS_WITH(output_dynamics(chain, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2),
                                    Eigen::VectorXd::Zero(2)),
                    Catch::Contains("req~eq19~1") && Catch::Contains("nu has 3 entries, expected 2"));
}

// [utest->req~eq20~1]
TEST_CASE(
    "eq20: a negative channel index, a derivative outside 0..r_i - 1 and a wrong number of channel vectors "
    "are refused with the range named",
    "[design][structure]") {
  const RelativeDegree r({1, 2, 2});
  CHECK_THROWS_AS(r.order(-1), DimensionError);
  CHECK_THROWS_WITH(r.order(-1), Catch::Contains("channel index -1 outside 0..2"));
  CHECK_THROWS_WITH(r.offset(3), Catch::Contains("channel index 3 outside 0..2"));
  CHECK_THROWS_AS(r.index(1, -1), DimensionError);
  CHECK_THROWS_WITH(r.index(1, -1), Catch::Contains("derivative -1 of channel 2 outside 0..1"));
  CHECK_THROWS_WITH(r.index(2, 2), Catch::Contains("derivative 2 of channel 3 outside 0..1"));
  CHECK(r.index(2, 1) == 4);
  CHECK_THROWS_AS(stack_channels(r, {Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(2)}), DimensionError);
  CHECK_THROWS_WITH(stack_channels(r, {Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(2)}),
                    Catch::Contains("stacking (req~eq20~1): 2 channel vectors for m = 3 channels"));
}
