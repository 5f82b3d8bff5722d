#include <catch2/catch.hpp>

#include <cmath>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/stability/assumptions.hpp"

using namespace andi;
using namespace andi::stability;

namespace {

// x = (x1, x2, x3): x1' = x2, x2' = x3 + (b0 + b1 x1) u, x3' = a x3 + x1 + u, output x1.
// Declared r = 2: chain (x1, x2), internal state x3 with d f_o / d phi = a; declared r = 3: chain
// (x1, x2, x3), which is wrong since the derivative of x2 depends on u.
class ChainPlant : public ndi::Plant {
 public:
  ChainPlant(double a, double b0, double b1, int declared_r) : a_(a), b0_(b0), b1_(b1), r_(declared_r) {}
  Eigen::Index state_size() const override { return 3; }
  Eigen::Index control_size() const override { return 1; }
  std::vector<int> relative_degree() const override { return {r_}; }
  Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    return Eigen::Vector3d(x(1), x(2) + (b0_ + b1_ * x(0)) * u(0), a_ * x(2) + x(0) + u(0));
  }
  Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const override { return x.head(r_); }
  Eigen::VectorXd highest_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    return derivative(x, u).segment(r_ - 1, 1);
  }
  Eigen::VectorXd internal_state(const Eigen::VectorXd& x) const override { return x.tail(3 - r_); }
  Eigen::VectorXd measurement(const Eigen::VectorXd& x) const override { return x.head(1); }

 private:
  double a_, b0_, b1_;
  int r_;
};

CheckDomain box(Eigen::Index n) {
  return {Eigen::VectorXd::Constant(n, -1.0), Eigen::VectorXd::Constant(n, 1.0), Eigen::VectorXd::Constant(1, -5.0),
          Eigen::VectorXd::Constant(1, 5.0), 200, 3};
}

const benchmark::DoubleIntegratorModel kModel;

// An onboard model with the effectiveness sign wrong: nu = -u.
class FlippedModel : public ndi::OnboardModel {
 public:
  Eigen::VectorXd pseudocontrol(const Eigen::VectorXd&, const Eigen::VectorXd& u) const override { return -u; }
  Eigen::VectorXd inverse(const Eigen::VectorXd&, const Eigen::VectorXd& nu) const override { return -nu; }
};

}  // namespace

// [utest->req~asm1~1]
// [utest->dsn~asm1-relative-degree-check~1]
TEST_CASE("Assumption 1: the wing rock and a chain plant with their true relative degree pass, a declared r one too "
          "high fails naming the derivative that depends on u",
          "[stability][assumptions]") {
  const AssumptionCheck wing = relative_degree_check(benchmark::WingRockPlant(benchmark::literature_wing_rock()), box(2));
  INFO(wing.verdict.detail);
  CHECK(wing.verdict.holds());
  CHECK(wing.points == 201);
  // J = 1 everywhere: sigma_min / sigma_max = 1.
  CHECK(wing.verdict.margin == Approx(1.0 - kStructuralZero).epsilon(1e-9));
  CHECK(relative_degree_check(ChainPlant(-1.0, 1.0, 0.0, 2), box(3)).verdict.holds());
  const AssumptionCheck wrong = relative_degree_check(ChainPlant(-1.0, 1.0, 0.0, 3), box(3));
  INFO(wrong.verdict.detail);
  CHECK(wrong.verdict.outcome == Outcome::fails);
  CHECK(wrong.verdict.detail.find("the derivative of y^(1) depends on u") != std::string::npos);
  CHECK(wrong.verdict.detail.find("r_1 = 3 is not the relative degree") != std::string::npos);
  // A decoupling matrix that vanishes (b0 = b1 = 0: u never reaches y'') fails the rank condition.
  CHECK(relative_degree_check(ChainPlant(-1.0, 0.0, 0.0, 2), box(3)).verdict.outcome == Outcome::fails);
}

// [utest->req~asm2~1]
// [utest->dsn~asm2-numerical-check~1]
// [utest->dsn~asm2-truncated-statement~1]
TEST_CASE("Assumption 2 (read as ISS, dsn~asm2-truncated-statement~1): vacuous for the wing rock, a Hurwitz internal "
          "dynamics passes with margin -a, an unstable one fails",
          "[stability][assumptions]") {
  const benchmark::WingRockPlant wing(benchmark::literature_wing_rock());
  const AssumptionCheck vacuous = internal_dynamics_check(wing, sample_domain(box(2), wing));
  CHECK(vacuous.verdict.holds());
  CHECK(vacuous.verdict.detail.find("vacuous") != std::string::npos);
  const ChainPlant stable(-0.7, 1.0, 0.0, 2), unstable(0.3, 1.0, 0.0, 2);
  const AssumptionCheck s = internal_dynamics_check(stable, sample_domain(box(3), stable));
  CHECK(s.verdict.holds());
  // d f_o / d phi = a exactly (a linear plant): central differences are exact to rounding.
  CHECK(s.verdict.margin == Approx(0.7).epsilon(1e-9));
  const AssumptionCheck u = internal_dynamics_check(unstable, sample_domain(box(3), unstable));
  CHECK(u.verdict.outcome == Outcome::fails);
  CHECK(u.verdict.margin == Approx(-0.3).epsilon(1e-9));
}

// [utest->req~asm3~1]
// [utest->req~asm4~1]
// [utest->req~eq6~1]
// [utest->dsn~eq6-mimo-sign-condition~1]
// [utest->dsn~asm3-check-domain~1]
TEST_CASE("Assumptions 3, 4 and eq6: the wing rock passes, a model with the effectiveness sign flipped fails eq6 naming the channel, an "
          "effectiveness that changes sign in the box fails Assumption 3",
          "[stability][assumptions]") {
  const EffectivenessChecks ok =
      effectiveness_checks(benchmark::WingRockPlant(benchmark::literature_wing_rock()), kModel, box(2));
  CHECK(ok.true_effectiveness.verdict.holds());
  CHECK(ok.model_effectiveness.verdict.holds());
  CHECK(ok.sign_condition.verdict.holds());
  CHECK(ok.sign_condition.verdict.margin == Approx(1.0).epsilon(1e-9));
  CHECK_FALSE(ok.mimo_flag);

  const EffectivenessChecks flipped =
      effectiveness_checks(benchmark::WingRockPlant(benchmark::literature_wing_rock()), FlippedModel(), box(2));
  CHECK(flipped.true_effectiveness.verdict.holds());   // J = 1
  CHECK(flipped.model_effectiveness.verdict.holds());  // Jhat = -1: nonzero, one sign
  CHECK(flipped.sign_condition.verdict.outcome == Outcome::fails);
  CHECK(flipped.sign_condition.verdict.margin == Approx(-1.0).epsilon(1e-9));
  CHECK(flipped.sign_condition.verdict.detail.find("(channel 1) at x = (") != std::string::npos);
  CHECK(flipped.mimo_flag);

  // J = x1 on |x1| <= 1.
  const EffectivenessChecks zero = effectiveness_checks(ChainPlant(-1.0, 0.0, 1.0, 2), kModel, box(3));
  CHECK(zero.true_effectiveness.verdict.outcome == Outcome::fails);
  CHECK(zero.true_effectiveness.verdict.detail.find("J_11 changes sign") != std::string::npos);
  CHECK(zero.sign_condition.verdict.outcome == Outcome::fails);

  // The sample: the centre first, then seeded points in the box, the same for the same seed.
  const benchmark::WingRockPlant wing(benchmark::literature_wing_rock());
  const auto a = sample_domain(box(2), wing), b = sample_domain(box(2), wing);
  REQUIRE(a.size() == 201);
  CHECK(a.front().first.norm() == 0.0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].first == b[k].first);
    CHECK(a[k].first.cwiseAbs().maxCoeff() <= 1.0);
    CHECK(std::abs(a[k].second(0)) <= 5.0);
  }
  CHECK_THROWS_AS(sample_domain(box(3), wing), StabilityInputError);
}

// [utest->req~eq22~1]
// [utest->dsn~eq22-disturbance-bound~1]
TEST_CASE("eq22: ||d|| <= d_m at every sample, a larger sample fails naming its time, d_m < 0 is refused",
          "[stability][assumptions]") {
  const std::vector<double> t{0.0, 0.01, 0.02};
  std::vector<Eigen::VectorXd> d(3, Eigen::VectorXd::Zero(2));
  CHECK(disturbance_bound_check(t, d, 0.0).holds());
  d[1] = Eigen::Vector2d(0.3, 0.4);
  const Verdict v = disturbance_bound_check(t, d, 0.4);
  CHECK(v.outcome == Outcome::fails);
  CHECK(v.margin == Approx(-0.1));
  CHECK(v.detail.find("at t = 0.01 s") != std::string::npos);
  CHECK(disturbance_bound_check(t, d, 0.5).holds());
  CHECK_THROWS_AS(disturbance_bound_check(t, d, -1.0), StabilityInputError);
  CHECK_THROWS_AS(disturbance_bound_check({0.0}, d, 1.0), StabilityInputError);
}
