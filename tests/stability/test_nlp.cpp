#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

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

// The message of the NlpError minimize throws, or "" when it throws none (any other exception
// escapes and fails the test).
std::string nlp_refusal(const NlpProblem& p, const std::vector<Eigen::VectorXd>& starts, const NlpOptions& o = {}) {
  try {
    minimize(p, starts, o);
  } catch (const NlpError& e) {
    return e.what();
  }
  return "";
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
TEST_CASE("Ipopt: an infeasible problem is reported with its status, not as converged",
          "[stability][nlp][robustness]") {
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

// [utest->req~worst-case-nlp~1]
TEST_CASE("Ipopt: a problem whose sizes or functions do not fit, or no start, is refused before Ipopt runs",
          "[stability][nlp]") {
  const auto refused = [](const NlpProblem& p, const std::vector<Eigen::VectorXd>& starts) {
    CHECK_THAT(nlp_refusal(p, starts), Catch::Matchers::Contains("sizes or functions of the problem do not fit"));
  };
  const std::vector<Eigen::VectorXd> one{Eigen::VectorXd::Constant(1, 0.0)};
  NlpProblem p = shifted_square(-10.0, 10.0);
  p.x_upper = Eigen::VectorXd::Constant(2, 10.0);
  refused(p, one);
  p = shifted_square(-10.0, 10.0);
  p.g_upper = Eigen::VectorXd::Constant(1, 1.0);  // one upper constraint bound, no lower one
  refused(p, one);
  p = shifted_square(-10.0, 10.0);
  p.f = nullptr;
  refused(p, one);
  p = shifted_square(-10.0, 10.0);
  p.grad_f = nullptr;
  refused(p, one);
  p = shifted_square(-10.0, 10.0);  // a constraint without its function, then without its Jacobian
  p.g_lower = p.g_upper = Eigen::VectorXd::Constant(1, 0.0);
  refused(p, one);
  p.g = [](const Eigen::VectorXd& x) { return x; };
  refused(p, one);
  refused(shifted_square(-10.0, 10.0), {});
  CHECK_THAT(nlp_refusal(shifted_square(-10.0, 10.0), {Eigen::VectorXd::Constant(2, 0.0)}),
             Catch::Matchers::Contains("a start has the wrong size"));
}

// [utest->req~worst-case-nlp~1]
// [utest->dsn~ipopt-reoptimize~1]
TEST_CASE(
    "Ipopt: each run of a multi-start search is bit for bit the run of its start alone, a failed run before it "
    "included",
    "[stability][nlp]") {
  // Rosenbrock's valley inside the disc x0^2 + x1^2 <= 2, on the box [-2, 2]^2; the objective is
  // not a number beyond x0 = 1.95 (outside the disc), so the start there fails at once.
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(2, -2.0);
  p.x_upper = Eigen::VectorXd::Constant(2, 2.0);
  p.g_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  p.g_upper = Eigen::VectorXd::Constant(1, 2.0);
  p.f = [](const Eigen::VectorXd& x) {
    if (x(0) > 1.95) return std::numeric_limits<double>::quiet_NaN();
    return (x(0) - 1.0) * (x(0) - 1.0) + 10.0 * (x(1) - x(0) * x(0)) * (x(1) - x(0) * x(0));
  };
  p.grad_f = [](const Eigen::VectorXd& x) {
    return Eigen::Vector2d(2.0 * (x(0) - 1.0) - 40.0 * x(0) * (x(1) - x(0) * x(0)), 20.0 * (x(1) - x(0) * x(0))).eval();
  };
  p.g = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, x.squaredNorm()); };
  p.jac_g = [](const Eigen::VectorXd& x) { return Eigen::MatrixXd(2.0 * x.transpose()); };
  const std::vector<Eigen::VectorXd> starts{Eigen::Vector2d(-1.5, 1.0), Eigen::Vector2d(1.99, 0.0),
                                            Eigen::Vector2d(0.5, -1.2), Eigen::Vector2d(-0.3, -0.3)};
  const MultiStart together = minimize(p, starts);
  REQUIRE(together.runs.size() == starts.size());
  CHECK(together.runs[1].status_name == "Invalid_Number_Detected");
  CHECK(together.converged == 3);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const NlpRun alone = minimize(p, {starts[i]}).runs.at(0);
    INFO("start " << i << ": " << together.runs[i].status_name << " against " << alone.status_name);
    CHECK(together.runs[i].status_name == alone.status_name);
    CHECK(together.runs[i].converged == alone.converged);
    CHECK(together.runs[i].x == alone.x);
    CHECK((std::isnan(alone.f) ? std::isnan(together.runs[i].f) : together.runs[i].f == alone.f));
    CHECK((std::isinf(alone.max_violation) ? std::isinf(together.runs[i].max_violation)
                                           : together.runs[i].max_violation == alone.max_violation));
  }
}

// [utest->dsn~ipopt-mumps-workspace~1]
TEST_CASE(
    "Ipopt: MUMPS's workspace margin changes no number: 5, 20 and 1000 percent give the same runs bit for bit on a "
    "dense 60-variable problem",
    "[stability][nlp]") {
  // A coupled quartic valley in 60 variables inside a ball, its constraint Jacobian a dense row:
  // with the limited-memory Hessian the augmented system has dense rows and columns, so the
  // factorisation's workspace is what the margin scales.
  constexpr Eigen::Index n = 60;
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(n, -3.0);
  p.x_upper = Eigen::VectorXd::Constant(n, 3.0);
  p.g_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  p.g_upper = Eigen::VectorXd::Constant(1, 20.0);
  const auto target = [](Eigen::Index i) { return std::sin(0.7 * static_cast<double>(i)); };
  p.f = [&](const Eigen::VectorXd& x) {
    double f = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d = x(i) - target(i);
      f += d * d * d * d + d * d;
      if (i + 1 < n) f += 0.5 * (x(i + 1) - x(i)) * (x(i + 1) - x(i));
    }
    return f;
  };
  p.grad_f = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double d = x(i) - target(i);
      g(i) += 4.0 * d * d * d + 2.0 * d;
      if (i + 1 < n) {
        g(i) -= x(i + 1) - x(i);
        g(i + 1) += x(i + 1) - x(i);
      }
    }
    return g;
  };
  p.g = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, x.squaredNorm()); };
  p.jac_g = [](const Eigen::VectorXd& x) { return Eigen::MatrixXd(2.0 * x.transpose()); };
  const std::vector<Eigen::VectorXd> starts{Eigen::VectorXd::Constant(n, 1.5), Eigen::VectorXd::Constant(n, -0.5)};
  NlpOptions options;
  options.mumps_workspace_percent = 1000;  // Ipopt's default
  const MultiStart reference = minimize(p, starts, options);
  REQUIRE(reference.converged == 2);
  for (const int percent : {5, 20}) {
    options.mumps_workspace_percent = percent;
    const MultiStart m = minimize(p, starts, options);
    INFO(percent << " %");
    REQUIRE(m.runs.size() == reference.runs.size());
    for (std::size_t i = 0; i < m.runs.size(); ++i) {
      CHECK(m.runs[i].status_name == reference.runs[i].status_name);
      CHECK(m.runs[i].x == reference.runs[i].x);
      CHECK(m.runs[i].f == reference.runs[i].f);
    }
  }
}

// [utest->req~worst-case-nlp~1]
TEST_CASE("Ipopt: options it would ignore (a tolerance or iteration limit out of its range) are refused",
          "[stability][nlp]") {
  // Ipopt rejects such a value, prints a note and keeps its default (tol 1e-8, max_iter 3000): the
  // run would use limits the caller did not ask for.
  NlpOptions bad_tolerance;
  bad_tolerance.tolerance = -1.0;
  NlpOptions bad_iterations;
  bad_iterations.max_iterations = -1;
  NlpOptions bad_feasibility;
  bad_feasibility.feasibility_tolerance = 0.0;
  NlpOptions bad_workspace;
  bad_workspace.mumps_workspace_percent = -1;
  for (const NlpOptions& o : {bad_tolerance, bad_iterations, bad_feasibility, bad_workspace}) {
    CHECK_THAT(nlp_refusal(shifted_square(-10.0, 10.0), {Eigen::VectorXd::Constant(1, 0.0)}, o),
               Catch::Matchers::Contains("Ipopt refused the option"));
  }
}

// [utest->req~worst-case-nlp~1]
TEST_CASE("Ipopt: an objective scale that is not positive and finite is refused (a negative one maximises)",
          "[stability][nlp]") {
  for (const double scale :
       {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    NlpProblem p = shifted_square(-10.0, 10.0);
    p.objective_scale = scale;
    INFO("objective_scale " << scale);
    CHECK_THAT(nlp_refusal(p, {Eigen::VectorXd::Constant(1, 0.0)}), Catch::Matchers::Contains("objective_scale"));
  }
}

// [utest->req~robust-ipopt-status~1]
TEST_CASE("Ipopt: a non-finite gradient, constraint or Jacobian at the start is reported as Invalid_Number_Detected",
          "[stability][nlp][robustness]") {
  // The constraint Jacobian's NaN used to reach MUMPS, which corrupted the heap (glibc abort).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  NlpProblem with_constraint = shifted_square(-10.0, 10.0);
  with_constraint.g_lower = Eigen::VectorXd::Constant(1, -5.0);
  with_constraint.g_upper = Eigen::VectorXd::Constant(1, 5.0);
  with_constraint.g = [](const Eigen::VectorXd& x) { return x; };
  with_constraint.jac_g = [](const Eigen::VectorXd&) { return Eigen::MatrixXd::Identity(1, 1); };
  std::vector<NlpProblem> cases(4, with_constraint);
  cases[0].f = [nan](const Eigen::VectorXd&) { return nan; };
  cases[1].grad_f = [nan](const Eigen::VectorXd&) { return Eigen::VectorXd::Constant(1, nan); };
  cases[2].g = [nan](const Eigen::VectorXd&) { return Eigen::VectorXd::Constant(1, nan); };
  cases[3].jac_g = [nan](const Eigen::VectorXd&) { return Eigen::MatrixXd::Constant(1, 1, nan); };
  // Two starts: the runs are compared (a NaN f must not raise FE_INVALID there), and a NaN
  // constraint counts as an infinite violation, not as none.
  for (std::size_t k = 0; k < cases.size(); ++k) {
    INFO("case " << k);
    const MultiStart r = minimize(cases[k], {Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 1.0)});
    REQUIRE(r.runs.size() == 2);
    CHECK(r.converged == 0);
    for (const NlpRun& run : r.runs) {
      CHECK_FALSE(run.converged);
      CHECK(run.status_name == "Invalid_Number_Detected");
    }
    if (k == 2) CHECK(r.runs[0].max_violation == std::numeric_limits<double>::infinity());
  }
}

// [utest->req~robust-ipopt-status~1]
// [utest->dsn~ipopt-reoptimize~1]
TEST_CASE(
    "Ipopt: diverging iterates, too few degrees of freedom, inconsistent bounds and a throwing gradient are "
    "reported with their status, not as converged",
    "[stability][nlp][robustness]") {
  // Two starts: the second is re-solved with the algorithm of the first (dsn~ipopt-reoptimize~1),
  // which must fail the same way however the first ended.
  const auto only_run = [](const NlpProblem& p, double start) {
    const MultiStart r = minimize(p, {Eigen::VectorXd::Constant(1, start), Eigen::VectorXd::Constant(1, start + 0.25)});
    REQUIRE(r.runs.size() == 2);
    CHECK(r.converged == 0);
    CHECK_FALSE(r.runs[0].converged);
    CHECK(r.runs[1].status_name == r.runs[0].status_name);
    return r.runs[0];
  };
  // -x^3 on the whole line: no minimum, the iterates grow past Ipopt's 1e20.
  NlpProblem cubic = shifted_square(-kIpoptUnbounded, kIpoptUnbounded);
  cubic.f = [](const Eigen::VectorXd& x) { return -x(0) * x(0) * x(0); };
  cubic.grad_f = [](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, -3.0 * x(0) * x(0)); };
  CHECK(only_run(cubic, 1.0).status_name == "Diverging_Iterates");
  // Two equality constraints on one variable.
  NlpProblem over = shifted_square(-10.0, 10.0);
  over.g_lower = over.g_upper = Eigen::Vector2d(1.0, 2.0);
  over.g = [](const Eigen::VectorXd& x) { return Eigen::Vector2d(x(0), 2.0 * x(0)); };
  over.jac_g = [](const Eigen::VectorXd&) { return Eigen::MatrixXd(Eigen::Vector2d(1.0, 2.0)); };
  CHECK(only_run(over, 0.0).status_name == "Not_Enough_Degrees_Of_Freedom");
  // A lower bound above the upper one: Ipopt's exception, caught by Ipopt.
  CHECK(only_run(shifted_square(2.0, 1.0), 1.5).status_name == "Unrecoverable_Exception");
  // Exceptions thrown by the caller's gradient inside Ipopt become statuses.
  NlpProblem throws_error = shifted_square(-10.0, 10.0);
  throws_error.grad_f = [](const Eigen::VectorXd&) -> Eigen::VectorXd { throw std::runtime_error("gradient"); };
  CHECK(only_run(throws_error, 0.0).status_name == "NonIpopt_Exception_Thrown");
  NlpProblem throws_bad_alloc = shifted_square(-10.0, 10.0);
  throws_bad_alloc.grad_f = [](const Eigen::VectorXd&) -> Eigen::VectorXd { throw std::bad_alloc(); };
  CHECK(only_run(throws_bad_alloc, 0.0).status_name == "Insufficient_Memory");
}
