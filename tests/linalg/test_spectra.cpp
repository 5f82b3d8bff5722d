#include <catch2/catch.hpp>

#include <cmath>

#include "andi/linalg/spectra.hpp"
#include "support/numeric.hpp"

using andi::testing::kEps;
namespace linalg = andi::linalg;

// Matrices whose spectra are known in closed form; the tolerances are a few rounding errors of
// the matrix's norm (backward-stable decompositions), 16 eps ||M||.

TEST_CASE("spectral norm and singular values: closed forms for a diagonal, a rank-one and a 2x2 matrix") {
  CHECK(linalg::spectral_norm(Eigen::Vector3d(3.0, -5.0, 2.0).asDiagonal().toDenseMatrix()) ==
        Approx(5.0).epsilon(16 * kEps));
  const Eigen::Vector3d u(1.0, 2.0, 2.0);
  const Eigen::Vector2d v(3.0, 4.0);
  const Eigen::MatrixXd rank_one = u * v.transpose();  // ||u v^T||_2 = ||u|| ||v|| = 3 * 5
  CHECK(linalg::spectral_norm(rank_one) == Approx(15.0).epsilon(16 * kEps));
  CHECK(std::abs(linalg::singular_values(rank_one)(1)) <= 16 * kEps * 15.0);
  Eigen::MatrixXd A(2, 2);
  A << 3.0, 0.0, 4.0, 5.0;  // A^T A = [25 20; 20 25]: eigenvalues 45 and 5
  const Eigen::VectorXd s = linalg::singular_values(A);
  CHECK(s(0) == Approx(std::sqrt(45.0)).epsilon(16 * kEps));
  CHECK(s(1) == Approx(std::sqrt(5.0)).epsilon(16 * kEps));
  CHECK(linalg::spectral_norm(Eigen::MatrixXd(0, 0)) == 0.0);
}

TEST_CASE("symmetric eigenvalues: increasing, with orthonormal eigenvectors, and Cholesky decides definiteness") {
  Eigen::MatrixXd S(3, 3);
  S << 2.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, -1.0;  // eigenvalues -1, 1, 3
  const Eigen::VectorXd values = linalg::symmetric_eigenvalues(S);
  REQUIRE(values.size() == 3);
  CHECK(values(0) == Approx(-1.0).epsilon(16 * kEps));
  CHECK(values(1) == Approx(1.0).epsilon(16 * kEps));
  CHECK(values(2) == Approx(3.0).epsilon(16 * kEps));
  const linalg::SymmetricEigen eig = linalg::symmetric_eigen(S);
  CHECK((eig.values - values).norm() <= 16 * kEps * S.norm());
  CHECK((S * eig.vectors - eig.vectors * eig.values.asDiagonal()).norm() <= 16 * kEps * S.norm());
  CHECK((eig.vectors.transpose() * eig.vectors - Eigen::MatrixXd::Identity(3, 3)).norm() <= 16 * kEps);
  CHECK_FALSE(linalg::cholesky_succeeds(S));
  CHECK(linalg::cholesky_succeeds(S.topLeftCorner(2, 2)));
}

TEST_CASE("spectral abscissa and radius: a companion matrix with known roots and a scaled rotation") {
  // (s + 1)(s + 2)(s^2 + 2 s + 5) = s^4 + 5 s^3 + 13 s^2 + 19 s + 10: roots -1, -2, -1 +- 2i.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(4, 4);
  C.topRightCorner(3, 3).setIdentity();
  C.row(3) << -10.0, -19.0, -13.0, -5.0;
  CHECK(linalg::spectral_abscissa(C) == Approx(-1.0).epsilon(64 * kEps * C.norm()));
  CHECK(linalg::spectral_radius(C) == Approx(std::sqrt(5.0)).epsilon(64 * kEps * C.norm()));
  const double angle = 0.7;
  Eigen::MatrixXd R(2, 2);
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  R *= 0.5;  // eigenvalues 0.5 e^(+-i angle)
  CHECK(linalg::spectral_radius(R) == Approx(0.5).epsilon(16 * kEps));
  CHECK(linalg::spectral_abscissa(R) == Approx(0.5 * std::cos(angle)).epsilon(16 * kEps));
}
