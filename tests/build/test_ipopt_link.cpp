// The build's Ipopt wiring: Debian's Ipopt 3.11.9 headers live in coin/ and need the
// pkg-config flag -DHAVE_CSTDDEF; this test compiles against them, links, and solves a
// problem with a known answer, so a broken dependency fails here rather than in the
// stability analysis. min (x - 2)^2 subject to x >= 3 has the solution x = 3.
#include <catch2/catch.hpp>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>

namespace {

class ShiftedSquare : public Ipopt::TNLP {
 public:
  double solution = 0.0;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 1;
    m = 0;
    nnz_jac = 0;
    nnz_h = 1;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index, Ipopt::Number*,
                       Ipopt::Number*) override {
    x_l[0] = 3.0;
    x_u[0] = 1e19;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    x[0] = 10.0;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = (x[0] - 2.0) * (x[0] - 2.0);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    g[0] = 2.0 * (x[0] - 2.0);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override { return true; }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index*, Ipopt::Index*,
                  Ipopt::Number*) override {
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = 0;
      cols[0] = 0;
    } else {
      values[0] = 2.0 * obj_factor;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution = x[0];
  }
};

}  // namespace

TEST_CASE("Ipopt from Debian's package compiles, links and solves a bound-constrained problem", "[build][ipopt]") {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-10);
  REQUIRE(app->Initialize("") == Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<ShiftedSquare> problem = new ShiftedSquare();
  const auto status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(problem)));
  REQUIRE(status == Ipopt::Solve_Succeeded);
  // Interior-point: the bound is approached to within the barrier tolerance.
  CHECK(std::abs(problem->solution - 3.0) < 1e-7);
}
