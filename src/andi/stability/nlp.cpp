#include "andi/stability/nlp.hpp"
#include "andi/core/require.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace andi::stability {
namespace {

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

// The largest violation of a bound or constraint, relative to 1 + the size of the bound; infinite
// when x or g(x) has an entry that is not finite (std::max would drop a NaN, and its ordered
// comparison raises FE_INVALID, dsn~test-fp-traps~1).
double violation(const NlpProblem& p, const Eigen::VectorXd& x) {
  constexpr double none = std::numeric_limits<double>::infinity();
  const auto relative = [](double amount, double bound) { return amount / (1.0 + std::min(std::abs(bound), 1e18)); };
  if (!all_finite(x)) return none;
  double v = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    v = std::max({v, relative(p.x_lower(i) - x(i), p.x_lower(i)), relative(x(i) - p.x_upper(i), p.x_upper(i))});
  }
  if (p.g_lower.size() > 0) {
    const Eigen::VectorXd gx = p.g(x);
    if (!all_finite(gx)) return none;
    for (Eigen::Index j = 0; j < gx.size(); ++j) {
      v = std::max({v, relative(p.g_lower(j) - gx(j), p.g_lower(j)), relative(gx(j) - p.g_upper(j), p.g_upper(j))});
    }
  }
  return v;
}

// The TNLP adapter: dense Jacobian, no Hessian (limited-memory approximation). One object serves
// every start of a multi-start search (set_start), so Ipopt can re-solve it with the algorithm it
// built for the first start (ReOptimizeTNLP).
class DenseTnlp : public Ipopt::TNLP {
 public:
  explicit DenseTnlp(const NlpProblem& p) : p_(p) {}
  // The next solve starts at x; until Ipopt finalises a solution, the solution is the start.
  void set_start(const Eigen::VectorXd& x) {
    start_ = x;
    x_ = x;
  }
  const Eigen::VectorXd& solution() const { return x_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(p_.x_lower.size());
    m = static_cast<Ipopt::Index>(p_.g_lower.size());
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = p_.x_lower(i);
      xu[i] = p_.x_upper(i);
    }
    for (Ipopt::Index j = 0; j < m; ++j) {
      gl[j] = p_.g_lower(j);
      gu[j] = p_.g_upper(j);
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = start_(i);
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = p_.f(Eigen::Map<const Eigen::VectorXd>(x, n));
    return std::isfinite(f);
  }
  // A non-finite value is an evaluation error for Ipopt (it backs off, or reports
  // Invalid_Number_Detected at the start): Ipopt 3.11 does not check the derivatives itself, and a
  // NaN in the constraint Jacobian reached MUMPS, which corrupted the heap.
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd> out(g, n);
    out = p_.grad_f(Eigen::Map<const Eigen::VectorXd>(x, n));
    return all_finite(out);
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    if (m == 0) return true;
    Eigen::Map<Eigen::VectorXd> out(g, m);
    out = p_.g(Eigen::Map<const Eigen::VectorXd>(x, n));
    return all_finite(out);
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (m == 0) return true;
    if (values == nullptr) {
      for (Ipopt::Index j = 0; j < m; ++j) {
        for (Ipopt::Index i = 0; i < n; ++i) {
          rows[j * n + i] = j;
          cols[j * n + i] = i;
        }
      }
      return true;
    }
    const Eigen::MatrixXd J = p_.jac_g(Eigen::Map<const Eigen::VectorXd>(x, n));
    for (Ipopt::Index j = 0; j < m; ++j) {
      for (Ipopt::Index i = 0; i < n; ++i) values[j * n + i] = J(j, i);
    }
    return all_finite(J);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const NlpProblem& p_;
  Eigen::VectorXd start_;
  Eigen::VectorXd x_;
};

}  // namespace

// [impl->req~worst-case-nlp~1]
Eigen::VectorXd central_difference_gradient(const std::function<double(const Eigen::VectorXd&)>& f,
                                            const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd grad(x.size());
  Eigen::VectorXd probe = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double step = h * (1.0 + std::abs(x(i)));
    probe(i) = x(i) + step;
    const double up = f(probe);
    probe(i) = x(i) - step;
    const double down = f(probe);
    probe(i) = x(i);
    grad(i) = (up - down) / (2.0 * step);
  }
  return grad;
}

// [impl->req~worst-case-nlp~1]
Eigen::MatrixXd central_difference_jacobian(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& g,
                                            const Eigen::VectorXd& x, double h) {
  Eigen::MatrixXd J;
  Eigen::VectorXd probe = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double step = h * (1.0 + std::abs(x(i)));
    probe(i) = x(i) + step;
    const Eigen::VectorXd up = g(probe);
    probe(i) = x(i) - step;
    const Eigen::VectorXd down = g(probe);
    probe(i) = x(i);
    if (J.size() == 0) J.resize(up.size(), x.size());
    J.col(i) = (up - down) / (2.0 * step);
  }
  return J;
}

// [impl->req~worst-case-nlp~1]
// [impl->dsn~ipopt-reoptimize~1]
// [impl->dsn~ipopt-extended-aug-system~1]
// [impl->dsn~ipopt-mumps-workspace~1]
MultiStart minimize(const NlpProblem& problem, const std::vector<Eigen::VectorXd>& starts, const NlpOptions& options) {
  const Eigen::Index n = problem.x_lower.size();
  if (problem.x_upper.size() != n || problem.g_upper.size() != problem.g_lower.size() || !problem.f ||
      !problem.grad_f || (problem.g_lower.size() > 0 && (!problem.g || !problem.jac_g)) || starts.empty()) {
    throw NlpError("worst-case problem (req~worst-case-nlp~1): sizes or functions of the problem do not fit");
  }
  // Ipopt's obj_scaling_factor may be any number: a negative one maximises, zero leaves no objective.
  if (!std::isgreater(problem.objective_scale, 0.0) || !std::isfinite(problem.objective_scale)) {
    throw NlpError("worst-case problem (req~worst-case-nlp~1): objective_scale must be positive and finite");
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  // Ipopt refuses a value out of an option's range with a note on stdout and keeps its default: the
  // run would use limits the caller did not ask for.
  const auto refused = [](const char* name) {
    return NlpError(std::string("worst-case problem (req~worst-case-nlp~1): Ipopt refused the option ") + name);
  };
  const auto set_number = [&](const char* name, double value) {
    if (!app->Options()->SetNumericValue(name, value)) throw refused(name);
  };
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  // dsn~ipopt-extended-aug-system~1: the quasi-Newton update inside the linear system, one MUMPS
  // solve per step instead of one per stored update pair.
  app->Options()->SetStringValue("limited_memory_aug_solver", "extended");
  app->Options()->SetStringValue("linear_solver", "mumps");
  // dsn~ipopt-mumps-workspace~1: by default MUMPS's own workspace margin (20 % over its estimate)
  // in place of Ipopt's 1000 %; a factorisation that needs more is repeated with more.
  if (!app->Options()->SetIntegerValue("mumps_mem_percent", options.mumps_workspace_percent)) {
    throw refused("mumps_mem_percent");
  }
  set_number("tol", options.tolerance);
  if (!app->Options()->SetIntegerValue("max_iter", options.max_iterations)) throw refused("max_iter");
  set_number("constr_viol_tol", options.feasibility_tolerance);
  set_number("obj_scaling_factor", problem.objective_scale);
  // Ipopt's criteria on the unscaled problem (dual_inf_tol 1, compl_inf_tol 1e-4 and their acceptable
  // levels 1e10 and 1e-2, its defaults) are in the objective's units: divided by objective_scale they
  // mean for a scaled problem what they mean for one of order one (1 leaves Ipopt's defaults).
  const double unscaled = 1.0 / problem.objective_scale;
  set_number("dual_inf_tol", 1.0 * unscaled);
  set_number("compl_inf_tol", 1e-4 * unscaled);
  set_number("acceptable_dual_inf_tol", 1e10 * unscaled);
  set_number("acceptable_compl_inf_tol", 1e-2 * unscaled);
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw NlpError("worst-case problem (req~worst-case-nlp~1): Ipopt could not be initialised");
  }
  for (const auto& start : starts) {
    if (start.size() != n) throw NlpError("worst-case problem (req~worst-case-nlp~1): a start has the wrong size");
  }
  MultiStart out;
  Ipopt::SmartPtr<DenseTnlp> tnlp = new DenseTnlp(problem);
  const Ipopt::SmartPtr<Ipopt::TNLP> as_tnlp(GetRawPtr(tnlp));
  for (const auto& start : starts) {
    tnlp->set_start(start);
    // Every start after the first re-solves the same problem with the algorithm objects of the
    // first solve: Ipopt initialises their state again, but skips building them and MUMPS's set-up
    // and clean-up, which dominated the time of these small problems (dsn~ipopt-reoptimize~1).
    const Ipopt::ApplicationReturnStatus status =
        out.runs.empty() ? app->OptimizeTNLP(as_tnlp) : app->ReOptimizeTNLP(as_tnlp);
    NlpRun run;
    run.x = tnlp->solution();
    run.f = problem.f(run.x);
    run.status = static_cast<int>(status);
    run.status_name = status_name(status);
    run.max_violation = violation(problem, run.x);
    run.converged = (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
                    run.max_violation <= options.feasibility_tolerance;
    out.runs.push_back(run);
  }
  const auto better = [](const NlpRun& a, const NlpRun& b) {
    if (a.converged != b.converged) return a.converged;
    return std::isless(a.f, b.f);  // a NaN f (a failed run) is never the better one, and raises nothing
  };
  out.best = *std::min_element(out.runs.begin(), out.runs.end(), better);
  out.converged =
      static_cast<int>(std::count_if(out.runs.begin(), out.runs.end(), [](const NlpRun& r) { return r.converged; }));
  return out;
}

}  // namespace andi::stability
