#include "andi/design/adaptive_loop.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "andi/design/design_error.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/spectra.hpp"

namespace andi::design {

// [impl->dsn~adaptive-loop-gain-limit~1]
Eigen::MatrixXd adaptive_loop_matrix(const LinearDesign& design, Eigen::Index channel, double c) {
  const RelativeDegree& r = design.reference.r;
  if (channel < 0 || channel >= r.channels()) {
    throw DesignError("adaptive loop (dsn~adaptive-loop-gain-limit~1): channel " + std::to_string(channel) +
                      " is not one of the " + std::to_string(r.channels()) + " channels");
  }
  const Eigen::Index o = r.offset(channel), n = r.order(channel);
  const IntegratorChain chain = integrator_chain(RelativeDegree({n}));
  const Eigen::MatrixXd A_M = design.reference.A_M.block(o, o, n, n);
  const Eigen::VectorXd F = design.observer.F.block(o, channel, n, 1);
  const Eigen::RowVectorXd PB = (design.P * design.B).block(o, channel, n, 1).transpose();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1);
  M.block(0, 0, n, n) = A_M;
  M.block(0, n, n, n) = F * chain.C;
  M.block(n, n, n, n) = chain.A - F * chain.C;
  M.block(n, 2 * n, n, 1) = chain.B;
  M.block(2 * n, 0, 1, n) = -c * PB;
  return M;
}

// [impl->dsn~adaptive-loop-gain-limit~1]
double adaptive_loop_gain_limit(const LinearDesign& design, Eigen::Index channel) {
  const auto stable = [&](double c) {
    return linalg::spectral_abscissa(adaptive_loop_matrix(design, channel, c)) < 0.0;
  };
  double lo = 0.0, hi = 1.0;
  while (stable(hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e9) return std::numeric_limits<double>::infinity();
  }
  while (hi - lo > 1e-6 * hi) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

double network_loop_gain_at_rest(double gamma_w, Eigen::Index n2) {
  return gamma_w * (1.0 + static_cast<double>(n2) / 4.0);
}

}  // namespace andi::design
