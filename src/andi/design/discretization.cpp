#include "andi/design/discretization.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "andi/linalg/lyapunov.hpp"
#include "andi/core/require.hpp"

namespace andi::design {

void require_step(double T, const char* what) {
  if (!std::isgreater(T, 0.0) || !std::isfinite(T)) {
    std::ostringstream msg;
    msg << what << ": step T = " << T << " s must be positive and finite";
    throw DesignError(msg.str());
  }
}

// Spectral radius of the Euler step matrix I + T A: max |1 + T lambda_i(A)|.
// [impl->dsn~sim-setup-controller-discretization~1]
double forward_euler_spectral_radius(const Eigen::MatrixXd& A, double T) {
  require_step(T, "forward Euler (dsn~sim-setup-controller-discretization~1)");
  if (A.rows() != A.cols() || A.rows() == 0 || !all_finite(A)) {
    throw DimensionError(
        "forward Euler (dsn~sim-setup-controller-discretization~1): the matrix must be square, "
        "non-empty and finite");
  }
  double radius = 0.0;
  for (const auto& lambda : linalg::eigenvalues(A)) radius = std::max(radius, std::abs(1.0 + T * lambda));
  return radius;
}

// The design-time check that forward Euler at the controller rate is a contraction.
// [impl->dsn~sim-setup-controller-discretization~1]
double require_forward_euler_stable(const Eigen::MatrixXd& A, double T, const std::string& what) {
  const double radius = forward_euler_spectral_radius(A, T);
  if (radius >= 1.0) {
    std::ostringstream msg;
    msg.precision(6);
    msg << what << " (dsn~sim-setup-controller-discretization~1): forward Euler with T = " << T
        << " s is not a contraction, spectral radius of I + T A = " << radius << "; eigenvalues of A:";
    for (const auto& lambda : linalg::eigenvalues(A)) {
      if (std::abs(1.0 + T * lambda) >= 1.0) msg << " " << linalg::format_complex(lambda);
    }
    throw DiscretizationError(msg.str(), radius);
  }
  return radius;
}

}  // namespace andi::design
