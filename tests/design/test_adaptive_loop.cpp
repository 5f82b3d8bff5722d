#include <catch2/catch.hpp>

#include <vector>

#include "andi/design/adaptive_loop.hpp"
#include "andi/design/f15_channels.hpp"

using namespace andi::design;

namespace {

// An independent oracle: the Routh-Hurwitz test of the loop's characteristic polynomial for a
// second-order channel, s chi_M(s) chi_o(s) + c N(s), with chi_M = s^2 + a2 s + a1 (A_M),
// chi_o = s^2 + F1 s + F2 (A - F C) and N(s) = (p2 F1 + p3 F2) s + (p2 (a2 F1 + F2) - p3 a1 F1),
// PB = (p2, p3) (derived by hand from the loop matrix's transfer function).
bool routh_stable(const std::vector<double>& p) {
  const std::size_t n = p.size();
  std::vector<std::vector<double>> rows{{}, {}};
  for (std::size_t i = 0; i < n; ++i) rows[i % 2].push_back(p[i]);
  rows[1].resize(rows[0].size(), 0.0);
  for (std::size_t k = 2; k < n; ++k) {
    const auto& a = rows[k - 2];
    const auto& b = rows[k - 1];
    if (b[0] <= 0.0) return false;
    std::vector<double> next(a.size(), 0.0);
    for (std::size_t i = 0; i + 1 < a.size(); ++i)
      next[i] = (b[0] * a[i + 1] - a[0] * (i + 1 < b.size() ? b[i + 1] : 0.0)) / b[0];
    rows.push_back(next);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (rows[k][0] <= 0.0) return false;
  }
  return true;
}

double routh_limit(double a1, double a2, double p2, double p3, double F1, double F2) {
  const std::vector<double> chi{1.0, a2 + F1, a1 + a2 * F1 + F2, a1 * F1 + a2 * F2, a1 * F2};  // chi_M chi_o
  const double n1 = p2 * F1 + p3 * F2, n0 = p2 * (a2 * F1 + F2) - p3 * a1 * F1;
  double lo = 0.0, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (lo + hi);
    std::vector<double> p{1.0, chi[1], chi[2], chi[3], chi[4] + c * n1, c * n0};
    (routh_stable(p) ? lo : hi) = c;
  }
  return lo;
}

}  // namespace

// [utest->dsn~adaptive-loop-gain-limit~1]
TEST_CASE(
    "dsn~adaptive-loop-gain-limit: the gain limit of the linearised output-feedback loop equals the "
    "Routh-Hurwitz limit and grows with the observer speed",
    "[design][adaptive-loop]") {
  const double omega_n = 3.0, zeta = 1.5;
  double previous = 0.0;
  for (const double k : {15.0, 25.0, 40.0, 60.0}) {
    const LinearDesign d =
        linear_design({ChannelModel::second_order(omega_n, zeta)}, second_order_lyapunov_weight(omega_n, zeta), k, 0.01,
                      ObserverStepping::zero_order_hold);
    const double c_star = adaptive_loop_gain_limit(d, 0);
    const Eigen::MatrixXd PB = d.P * d.B;
    const double oracle =
        routh_limit(omega_n * omega_n, 2 * zeta * omega_n, PB(0, 0), PB(1, 0), d.observer.F(0, 0), d.observer.F(1, 0));
    INFO("k_obs " << k << ": c* " << c_star << ", Routh " << oracle);
    // Both are bisections to a relative 1e-6 of the same boundary.
    CHECK(c_star == Approx(oracle).epsilon(1e-5));
    CHECK(c_star > previous);
    previous = c_star;
  }
  CHECK(network_loop_gain_at_rest(4.0, 10) == 14.0);
}

// [utest->dsn~adaptive-loop-gain-limit~1]
TEST_CASE("dsn~adaptive-loop-gain-limit: a channel index outside the design is refused naming it",
          "[design][adaptive-loop]") {
  const LinearDesign d = linear_design({ChannelModel::second_order(3.0, 1.5)}, second_order_lyapunov_weight(3.0, 1.5),
                                       15.0, 0.01, ObserverStepping::zero_order_hold);
  CHECK(adaptive_loop_matrix(d, 0, 1.0).rows() == 5);
  CHECK_THROWS_AS(adaptive_loop_matrix(d, 1, 1.0), DesignError);
  CHECK_THROWS_WITH(adaptive_loop_matrix(d, 1, 1.0), Catch::Contains("channel 1 is not one of the 1 channels"));
  CHECK_THROWS_WITH(adaptive_loop_gain_limit(d, -1), Catch::Contains("channel -1 is not one of the 1 channels"));
}
