#include <catch2/catch.hpp>

#include "andi/stability/nlp.hpp"

using namespace andi::stability;

namespace {

// minimize (x - 3)^2 over x in [lower, upper], optionally with the constraint g_lo <= x <= g_hi.
NlpProblem shifted_square(double lower, double upper) {
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(1, lower);
  p.x_upper = Eigen::VectorXd::Constant(1, upper);
  p.g_lower = Eigen::VectorXd(0);
  p.g_upper = Eigen::VectorXd(0);
  p.f = [](const Eigen::VectorXd& x) { return (x(0) - 3.0) * (x(0) - 3.0); };
  p.grad_f = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, 2.0 * (x(0) - 3.0)); };
  return p;
}

}  // namespace

// [utest->req~robust-ipopt-status~1]
TEST_CASE("Ipopt: a converged run says so, with its status", "[stability][nlp][robustness]") {
  const MultiStart r = minimize(shifted_square(-10.0, 10.0), {Eigen::VectorXd::Constant(1, -9.0)});
  REQUIRE(r.runs.size() == 1);
  CHECK(r.converged == 1);
  CHECK(r.runs[0].converged);
  CHECK(r.runs[0].status_name == "Solve_Succeeded");
  CHECK(r.best.x(0) == Approx(3.0).margin(1e-6));
}

// [utest->req~robust-ipopt-status~1]
TEST_CASE("Ipopt: a run stopped by the iteration limit is reported with its status, not as converged",
          "[stability][nlp][robustness]") {
  NlpOptions options;
  options.max_iterations = 1;  // (x - 3)^2 from x = -9 needs several interior-point iterations
  const MultiStart r = minimize(shifted_square(-10.0, 10.0), {Eigen::VectorXd::Constant(1, -9.0)}, options);
  REQUIRE(r.runs.size() == 1);
  CHECK(r.converged == 0);
  CHECK_FALSE(r.runs[0].converged);
  CHECK_FALSE(r.best.converged);
  CHECK(r.runs[0].status_name == "Maximum_Iterations_Exceeded");
}

// [utest->req~robust-ipopt-status~1]
TEST_CASE("Ipopt: an infeasible problem is reported with its status, not as converged", "[stability][nlp][robustness]") {
  // x in [-1, 1] and 5 <= x <= 6: no feasible point.
  NlpProblem p = shifted_square(-1.0, 1.0);
  p.g_lower = Eigen::VectorXd::Constant(1, 5.0);
  p.g_upper = Eigen::VectorXd::Constant(1, 6.0);
  p.g = [](const Eigen::VectorXd& x) { return x; };
  p.jac_g = [](const Eigen::VectorXd&) { return Eigen::MatrixXd::Identity(1, 1); };
  const MultiStart r = minimize(p, {Eigen::VectorXd::Constant(1, 0.0)});
  REQUIRE(r.runs.size() == 1);
  CHECK(r.converged == 0);
  CHECK_FALSE(r.runs[0].converged);
  INFO("status " << r.runs[0].status_name);
  CHECK(r.runs[0].status_name != "Solve_Succeeded");
  CHECK(r.runs[0].status_name != "Solved_To_Acceptable_Level");
}

// [utest->req~worst-case-nlp~1]
TEST_CASE("Ipopt: objective_scale changes the units Ipopt works in, not the minimiser or the reported value",
          "[stability][nlp]") {
  // 1e12 (x - 3)^2 + 1e12: the size of the F-15's worst-case objectives, scaled back to order one.
  NlpProblem p = shifted_square(-10.0, 10.0);
  p.f = [](const Eigen::VectorXd& x) { return 1e12 * ((x(0) - 3.0) * (x(0) - 3.0) + 1.0); };
  p.grad_f = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, 2e12 * (x(0) - 3.0)); };
  p.objective_scale = 1e-12;
  const MultiStart r = minimize(p, {Eigen::VectorXd::Constant(1, -9.0)});
  REQUIRE(r.runs.size() == 1);
  CHECK(r.converged == 1);
  CHECK(r.best.x(0) == Approx(3.0).margin(1e-6));
  CHECK(r.best.f == p.f(r.best.x));  // the problem's own value, not Ipopt's scaled one
}
