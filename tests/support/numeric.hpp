#pragma once
// Numerical yardsticks shared by the tests: the unit roundoff, the rightmost eigenvalue, the
// backward-error ratio of a Lyapunov solution, and a central-difference check of a gradient.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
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

// Central differences of f at x with the steps h_i = h (1 + |x_i|) and 2 h_i, and the bound on
// |exact gradient_i - D_i(h)| they imply when one evaluation of f is correct to within `rounding`
// (absolute). With D(h) = g + c h^2 + d h^4 + r(h), |r(h)| <= rounding / h_i:
//   g - D(h) = -(D(2h) - D(h)) / 3 + (r(2h) - r(h)) / 3 - r(h) + 4 d h^4,
// so |g - D(h)| <= |D(2h) - D(h)| / 3 + (4/3 + 1/6) rounding / h_i: the O(h^2) truncation
// estimated from the two steps (Richardson) plus the quotients' rounding. The 4 d h^4 term is
// (1 + |x_i|)^4 h^4 |f^(5)| / 30, about 1e-20 |f^(5)| at h = 1e-5, and left out.
struct GradientCheck {
  Eigen::VectorXd difference;  // D(h)
  Eigen::VectorXd tolerance;   // the bound above, per entry
};
inline GradientCheck central_difference_check(const std::function<double(const Eigen::VectorXd&)>& f,
                                              const Eigen::VectorXd& x, double h, double rounding) {
  GradientCheck out{Eigen::VectorXd(x.size()), Eigen::VectorXd(x.size())};
  Eigen::VectorXd probe = x;
  const auto quotient = [&](Eigen::Index i, double step) {
    probe(i) = x(i) + step;
    const double up = f(probe);
    probe(i) = x(i) - step;
    const double down = f(probe);
    probe(i) = x(i);
    return (up - down) / (2.0 * step);
  };
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double step = h * (1.0 + std::abs(x(i)));
    out.difference(i) = quotient(i, step);
    out.tolerance(i) = std::abs(quotient(i, 2.0 * step) - out.difference(i)) / 3.0 + 1.5 * rounding / step;
  }
  return out;
}

}  // namespace andi::testing
