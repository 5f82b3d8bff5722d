#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <limits>
#include <unsupported/Eigen/KroneckerProduct>

#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/spectra.hpp"
#include "support/numeric.hpp"
#include "support/random.hpp"

using namespace andi::linalg;
using andi::testing::kEps;
using andi::testing::lyapunov_residual_ratio;
using andi::testing::random_hurwitz;
using andi::testing::random_spd;

namespace {

// The independent oracle: (I (x) A^T + A^T (x) I) vec(P) = -vec(Q), a dense n^2 solve.
Eigen::MatrixXd kronecker_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd K =
      Eigen::kroneckerProduct(I, A.transpose()).eval() + Eigen::kroneckerProduct(A.transpose(), I).eval();
  const Eigen::VectorXd p = K.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n));
  return Eigen::Map<const Eigen::MatrixXd>(p.data(), n, n);
}

void check_solution(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P) {
  const auto n = static_cast<double>(A.rows());
  RC_ASSERT(lyapunov_residual_ratio(A, Q, P) <= 10.0 * n);
  RC_ASSERT((P - P.transpose()).norm() == 0.0);
  RC_ASSERT(cholesky_succeeds(P));
}

}  // namespace

// [utest->req~eq14~1]
TEST_CASE("Lyapunov: residual, symmetry and positive definiteness over generated Hurwitz matrices",
          "[linalg][lyapunov][property]") {
  rc::prop("sizes 1..12", [] {
    const auto n = *rc::gen::inRange<Eigen::Index>(1, 13);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const double margin = *rc::gen::element(0.01, 0.1, 1.0, 5.0);
    const Eigen::MatrixXd A = random_hurwitz(n, seed, margin);
    const Eigen::MatrixXd Q = random_spd(n, seed + 1);
    check_solution(A, Q, solve_lyapunov_positive_definite(A, Q));
  });
}

// [utest->req~eq14~1]
TEST_CASE("Lyapunov: agreement with a Kronecker-product solve on small sizes", "[linalg][lyapunov][property]") {
  rc::prop("sizes 1..7", [] {
    const auto n = *rc::gen::inRange<Eigen::Index>(1, 8);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const Eigen::MatrixXd A = random_hurwitz(n, seed, *rc::gen::element(0.1, 1.0));
    const Eigen::MatrixXd Q = random_spd(n, seed + 1);
    const Eigen::MatrixXd P = solve_lyapunov_positive_definite(A, Q);
    const Eigen::MatrixXd P_kron = kronecker_solve(A, Q);
    // Both solves are backward stable; their difference is bounded by the conditioning of
    // the Kronecker operator, ||K^-1|| ||K|| u ||P||. Estimate ||K^-1|| from P_kron itself.
    const Eigen::Index m = n * n;
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd K =
        Eigen::kroneckerProduct(I, A.transpose()).eval() + Eigen::kroneckerProduct(A.transpose(), I).eval();
    const Eigen::VectorXd s = singular_values(K);
    const double condition = s(0) / s(m - 1);
    RC_ASSERT((P - P_kron).norm() <= 10.0 * static_cast<double>(m) * condition * kEps * P_kron.norm());
  });
}

// [utest->req~eq14~1]
TEST_CASE("Lyapunov: larger sizes up to 60", "[linalg][lyapunov]") {
  for (const Eigen::Index n : {20, 40, 60}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Eigen::MatrixXd A = random_hurwitz(n, seed * 7919 + static_cast<std::uint64_t>(n), 0.5);
      const Eigen::MatrixXd Q = random_spd(n, seed);
      const Eigen::MatrixXd P = solve_lyapunov_positive_definite(A, Q);
      INFO("n = " << n << ", seed = " << seed);
      CHECK(lyapunov_residual_ratio(A, Q, P) <= 10.0 * static_cast<double>(n));
      CHECK(cholesky_succeeds(P));
    }
  }
}

// [utest->req~eq14~1]
TEST_CASE("Lyapunov: closed forms of a scalar and of the paper's pitch channel (eq32, eq74)", "[linalg][lyapunov]") {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(1, 1, -3.0);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Constant(1, 1, 6.0);
  CHECK(solve_lyapunov_positive_definite(a, q)(0, 0) == Approx(1.0).epsilon(1e-15));  // q / (2 |a|)

  // A_M with K_P = 9, K_D = 9 and Q = diag(zeta wn^5, zeta wn^3) = diag(364.5, 40.5): solving
  // the three scalar equations by hand gives p12 = 364.5/18, p22 = (2 p12 + 40.5)/18,
  // p11 = 9 (p12 + p22).
  Eigen::MatrixXd A_M(2, 2);
  A_M << 0.0, 1.0, -9.0, -9.0;
  const Eigen::MatrixXd Q = Eigen::Vector2d(364.5, 40.5).asDiagonal();
  const Eigen::MatrixXd P = solve_lyapunov_positive_definite(A_M, Q);
  CHECK(P(0, 1) == Approx(20.25).epsilon(1e-14));
  CHECK(P(1, 1) == Approx(4.5).epsilon(1e-14));
  CHECK(P(0, 0) == Approx(222.75).epsilon(1e-14));
}

// [utest->req~eq14~1]
TEST_CASE("Lyapunov: refusals name the offending eigenvalues", "[linalg][lyapunov]") {
  // eq20's integrator chain: every eigenvalue is 0, so lambda_i + lambda_j = 0.
  Eigen::MatrixXd chain(2, 2);
  chain << 0.0, 1.0, 0.0, 0.0;
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  CHECK_THROWS_AS(solve_lyapunov(chain, I2), LyapunovSingularError);
  CHECK_THROWS_WITH(solve_lyapunov(chain, I2), Catch::Contains("eigenvalues 0 and 0 of A sum to zero"));

  // A pair +-2 (a saddle): no unique solution either.
  const Eigen::MatrixXd saddle = Eigen::Vector2d(2.0, -2.0).asDiagonal();
  try {
    solve_lyapunov(saddle, I2);
    FAIL("no exception");
  } catch (const LyapunovSingularError& e) {
    CHECK(std::abs(e.lambda_i + e.lambda_j) < 1e-12);
  }

  // Unique but not Hurwitz: solvable, yet no positive definite P; the error names 1.
  const Eigen::MatrixXd unstable = Eigen::Vector2d(1.0, -2.0).asDiagonal();
  const Eigen::MatrixXd P = solve_lyapunov(unstable, I2);
  CHECK(P(0, 0) == Approx(-0.5));
  try {
    solve_lyapunov_positive_definite(unstable, I2);
    FAIL("no exception");
  } catch (const NotHurwitzError& e) {
    REQUIRE(e.offending.size() == 1);
    CHECK(e.offending[0].real() == 1.0);
    CHECK_THAT(std::string(e.what()), Catch::Contains("non-negative real part: 1"));
  }

  // A complex pair on the imaginary axis: +-i, named with its imaginary part.
  Eigen::MatrixXd rotation(2, 2);
  rotation << 0.0, 1.0, -1.0, 0.0;
  CHECK_THROWS_WITH(solve_lyapunov_positive_definite(rotation, I2), Catch::Contains("0 + 1i"));

  // Bad Q and bad sizes.
  const Eigen::MatrixXd stable = Eigen::Vector2d(-1.0, -2.0).asDiagonal();
  Eigen::MatrixXd skew = I2;
  skew(0, 1) = 0.5;
  CHECK_THROWS_AS(solve_lyapunov_positive_definite(stable, skew), InvalidLyapunovInput);
  CHECK_THROWS_WITH(solve_lyapunov_positive_definite(stable, -I2), Catch::Contains("not positive definite"));
  CHECK_THROWS_AS(solve_lyapunov(stable, Eigen::MatrixXd::Identity(3, 3)), InvalidLyapunovInput);
  Eigen::MatrixXd nan = stable;
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(solve_lyapunov(nan, I2), Catch::Contains("non-finite"));
}
