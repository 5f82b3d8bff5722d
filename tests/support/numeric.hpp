#pragma once
// Numerical yardsticks shared by the tests: the unit roundoff, the rightmost eigenvalue, and the
// backward-error ratio of a Lyapunov solution.
#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <limits>
#include <vector>

#include "andi/linalg/lyapunov.hpp"

namespace andi::testing {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

// The largest real part of the given eigenvalues (-1e300 for none).
inline double max_real_part(const std::vector<std::complex<double>>& values) {
  double rightmost = -1e300;
  for (const auto& v : values) rightmost = std::max(rightmost, v.real());
  return rightmost;
}

// The largest real part of A's eigenvalues.
inline double max_real_part(const Eigen::MatrixXd& A) { return max_real_part(linalg::eigenvalues(A)); }

// Bartels-Stewart is backward stable in the sense ||A^T P + P A + Q|| <= c_n u ||A|| ||P||
// with c_n a modest multiple of n (Golub & Van Loan, Matrix Computations, sec. 7.6.3); the tests
// allow c_n = 10 n. This is ||A^T P + P A + Q|| / (u ||A|| ||P||).
inline double lyapunov_residual_ratio(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P) {
  return (A.transpose() * P + P * A + Q).norm() / (kEps * A.norm() * P.norm());
}

}  // namespace andi::testing
