#include <catch2/catch.hpp>

#include "andi/sim/bounds_case.hpp"

using namespace andi;

// [utest->req~robust-ipopt-status~1]
TEST_CASE("bounds report: an Ipopt search without a converged start gives no value", "[sim][bounds][robustness]") {
  stability::NlpProblem p;  // minimize x^2 on [-1, 2]
  p.x_lower = Eigen::VectorXd::Constant(1, -1.0);
  p.x_upper = Eigen::VectorXd::Constant(1, 2.0);
  p.g_lower = p.g_upper = Eigen::VectorXd(0);
  p.f = [](const Eigen::VectorXd& x) { return x(0) * x(0); };
  p.grad_f = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, 2.0 * x(0)); };
  const std::vector<Eigen::VectorXd> starts{Eigen::VectorXd::Constant(1, 1.5)};

  stability::NlpOptions stopped;
  stopped.max_iterations = 1;
  const stability::MultiStart failed = stability::minimize(p, starts, stopped);
  REQUIRE(failed.converged == 0);
  CHECK_FALSE(sim::converged_value(failed, failed.best.f).has_value());

  const stability::MultiStart solved = stability::minimize(p, starts);
  REQUIRE(solved.converged == 1);
  REQUIRE(sim::converged_value(solved, solved.best.f).has_value());
  CHECK(*sim::converged_value(solved, solved.best.f) == solved.best.f);
}
