// Calls the installed library: the Lyapunov equation A^T P + P A = -Q (eq14) for
// A = diag(-1, -2), Q = I, whose solution by hand is P = diag(1/2, 1/4) (2 a_i p_i = -1).
#include <cmath>
#include <cstdio>

#include "andi/linalg/lyapunov.hpp"

int main() {
  const Eigen::Matrix2d A = Eigen::Vector2d(-1.0, -2.0).asDiagonal();
  const Eigen::MatrixXd P = andi::linalg::solve_lyapunov_positive_definite(A, Eigen::Matrix2d::Identity());
  const Eigen::Matrix2d expected = Eigen::Vector2d(0.5, 0.25).asDiagonal();
  const double error = (P - expected).cwiseAbs().maxCoeff();
  std::printf("P = [%.17g %.17g; %.17g %.17g], max error %.3g\n", P(0, 0), P(0, 1), P(1, 0), P(1, 1), error);
  return error <= 1e-15 ? 0 : 1;
}
