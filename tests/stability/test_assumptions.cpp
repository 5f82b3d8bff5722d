#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <utility>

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
  return {Eigen::VectorXd::Constant(n, -1.0),
          Eigen::VectorXd::Constant(n, 1.0),
          Eigen::VectorXd::Constant(1, -5.0),
          Eigen::VectorXd::Constant(1, 5.0),
          200,
          3};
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
TEST_CASE(
    "Assumption 1: the wing rock and a chain plant with their true relative degree pass, a declared r one too "
    "high fails naming the derivative that depends on u",
    "[stability][assumptions]") {
  const AssumptionCheck wing =
      relative_degree_check(benchmark::WingRockPlant(benchmark::literature_wing_rock()), box(2));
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
TEST_CASE(
    "Assumption 2 (read as ISS, dsn~asm2-truncated-statement~1): vacuous for the wing rock, a Hurwitz internal "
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
TEST_CASE(
    "Assumptions 3, 4 and eq6: the wing rock passes, a model with the effectiveness sign flipped fails eq6 naming the channel, an "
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

namespace {

// ChainPlant with r = 2 whose declared structure is wrong in one place: `scaled_chain` makes the
// second chain entry 2 x2 (not the derivative x2 of the first), `aliased_internal` makes the
// internal state x1 (already in the chain, so (xi, phi) do not determine x).
class AsmMisdeclaredPlant : public ChainPlant {
 public:
  AsmMisdeclaredPlant(bool scaled_chain, bool aliased_internal)
      : ChainPlant(-1.0, 1.0, 0.0, 2), scaled_chain_(scaled_chain), aliased_internal_(aliased_internal) {}
  Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const override {
    return Eigen::Vector2d(x(0), scaled_chain_ ? 2.0 * x(1) : x(1));
  }
  Eigen::VectorXd internal_state(const Eigen::VectorXd& x) const override {
    return x.segment(aliased_internal_ ? 0 : 2, 1);
  }

 private:
  bool scaled_chain_, aliased_internal_;
};

// Two integrators y_i' = u_i (r = (1, 1), J = I).
class AsmTwoIntegratorPlant : public ndi::Plant {
 public:
  Eigen::Index state_size() const override { return 2; }
  Eigen::Index control_size() const override { return 2; }
  std::vector<int> relative_degree() const override { return {1, 1}; }
  Eigen::VectorXd derivative(const Eigen::VectorXd&, const Eigen::VectorXd& u) const override { return u; }
  Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const override { return x; }
  Eigen::VectorXd highest_derivative(const Eigen::VectorXd&, const Eigen::VectorXd& u) const override { return u; }
  Eigen::VectorXd internal_state(const Eigen::VectorXd&) const override { return Eigen::VectorXd(0); }
  Eigen::VectorXd measurement(const Eigen::VectorXd& x) const override { return x; }
};

// A model whose Jhat = [[2, 2], [0.5, 0.5]]: both diagonal entries nonzero and of one sign, but singular.
class AsmSingularModel : public ndi::OnboardModel {
 public:
  Eigen::VectorXd pseudocontrol(const Eigen::VectorXd&, const Eigen::VectorXd& u) const override {
    return Eigen::Vector2d(2.0 * (u(0) + u(1)), 0.5 * (u(0) + u(1)));
  }
  Eigen::VectorXd inverse(const Eigen::VectorXd&, const Eigen::VectorXd& nu) const override {
    return Eigen::Vector2d(0.5 * nu(0), 0.0);
  }
};

CheckDomain asm_two_box() {
  return {Eigen::Vector2d(-1.0, -1.0),
          Eigen::Vector2d(1.0, 1.0),
          Eigen::Vector2d(-2.0, -2.0),
          Eigen::Vector2d(2.0, 2.0),
          20,
          4};
}

}  // namespace

// [utest->dsn~asm3-check-domain~1]
TEST_CASE(
    "check domain: a box of the wrong size, with a NaN bound (under the FP traps), inverted, or a negative "
    "sample count is refused naming the sizes, zero samples leave the centre alone",
    "[stability][assumptions]") {
  const ChainPlant plant(-1.0, 1.0, 0.0, 2);
  const std::string sizes = "the box must have 3 states and 1 controls with lower <= upper";
  const auto refuse = [&plant, &sizes](const CheckDomain& d) {
    CHECK_THROWS_AS(sample_domain(d, plant), StabilityInputError);
    CHECK_THROWS_WITH(sample_domain(d, plant), Catch::Contains(sizes));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CheckDomain d = box(3);
  d.x_upper = Eigen::VectorXd::Ones(2);
  refuse(d);
  d = box(3);
  d.u_lower = Eigen::VectorXd::Zero(2);
  refuse(d);
  d = box(3);
  d.u_upper = Eigen::VectorXd::Zero(0);
  refuse(d);
  d = box(3);
  d.samples = -1;
  refuse(d);
  // NaN bounds with the traps on: hasNaN() is quiet and comes before the ordered comparisons.
  for (const auto& [bound, i] :
       {std::pair{&CheckDomain::x_lower, Eigen::Index{1}}, std::pair{&CheckDomain::x_upper, Eigen::Index{2}},
        std::pair{&CheckDomain::u_lower, Eigen::Index{0}}, std::pair{&CheckDomain::u_upper, Eigen::Index{0}}}) {
    d = box(3);
    (d.*bound)(i) = nan;
    refuse(d);
  }
  d = box(3);
  d.x_lower(0) = 2.0;  // above x_upper(0) = 1
  refuse(d);
  d = box(3);
  d.u_upper(0) = -6.0;  // below u_lower(0) = -5
  refuse(d);
  d = box(3);
  d.samples = 0;
  const auto centre = sample_domain(d, plant);
  REQUIRE(centre.size() == 1);
  CHECK(centre[0].first == Eigen::Vector3d::Zero());
  CHECK(centre[0].second == Eigen::VectorXd::Zero(1));
}

// [utest->dsn~asm1-relative-degree-check~1]
TEST_CASE("Assumption 1: a chain entry that is not the derivative of the one before fails, naming the relative gap",
          "[stability][assumptions]") {
  const AssumptionCheck c = relative_degree_check(AsmMisdeclaredPlant(true, false), box(3));
  INFO(c.verdict.detail);
  CHECK(c.verdict.outcome == Outcome::fails);
  CHECK(c.verdict.margin < -kStructuralZero);
  CHECK_THAT(c.verdict.detail, Catch::Contains("channel 1: the derivative of y^(0) is not the next chain entry "
                                               "(relative gap ") &&
                                   Catch::Contains("r_1 = 2 is not the relative degree"));
}

// [utest->dsn~asm2-numerical-check~1]
TEST_CASE("Assumption 2: no points, or a chain and internal state that do not determine x, are refused",
          "[stability][assumptions]") {
  const ChainPlant plant(-0.7, 1.0, 0.0, 2);
  CHECK_THROWS_AS(internal_dynamics_check(plant, {}), StabilityInputError);
  CHECK_THROWS_WITH(internal_dynamics_check(plant, {}), Catch::Contains("no points given"));
  const AsmMisdeclaredPlant aliased(false, true);
  const auto pts = sample_domain(box(3), aliased);
  CHECK_THROWS_AS(internal_dynamics_check(aliased, pts), StabilityInputError);
  CHECK_THROWS_WITH(internal_dynamics_check(aliased, pts),
                    Catch::Contains("(xi, phi) do not determine x at x = (0 0 0), u = (0)"));
}

// [utest->req~asm3~1]
// [utest->req~asm4~1]
// [utest->req~eq6~1]
TEST_CASE(
    "Assumptions 3, 4 and eq6: an effectiveness that is zero throughout fails as numerically zero, a "
    "singular Jhat with nonzero diagonal fails Assumption 4, the weakest of two channels is named",
    "[stability][assumptions]") {
  // b0 = b1 = 0: J = 0 everywhere, no sign change.
  const EffectivenessChecks zero = effectiveness_checks(ChainPlant(-1.0, 0.0, 0.0, 2), kModel, box(3));
  CHECK(zero.true_effectiveness.verdict.outcome == Outcome::fails);
  CHECK(zero.true_effectiveness.verdict.margin == 0.0);
  CHECK_THAT(zero.true_effectiveness.verdict.detail, Catch::StartsWith("J_11 is numerically zero (0) at x = ("));

  const EffectivenessChecks singular = effectiveness_checks(AsmTwoIntegratorPlant(), AsmSingularModel(), asm_two_box());
  CHECK(singular.true_effectiveness.verdict.holds());
  CHECK_THAT(singular.true_effectiveness.verdict.detail,
             Catch::Contains("min |J_11| = 1") && Catch::Contains("; min |J_22| = 1"));
  CHECK(singular.model_effectiveness.verdict.outcome == Outcome::fails);
  // -sigma_min / sigma_max: zero or a rounding-sized negative number (the two columns of Jhat
  // are equal up to the rounding of their central differences).
  CHECK(singular.model_effectiveness.verdict.margin <= 0.0);
  CHECK(singular.model_effectiveness.verdict.margin > -kStructuralZero);
  CHECK_THAT(singular.model_effectiveness.verdict.detail,
             Catch::StartsWith("Jhat is singular (sigma_min / sigma_max = "));
  // No MIMO diagnostic where Jhat is singular: nothing flagged.
  CHECK_FALSE(singular.mimo_flag);
  // Jhat_22 J_22 = 0.5 < Jhat_11 J_11 = 2: channel 2 is the weakest.
  CHECK(singular.sign_condition.verdict.holds());
  CHECK(singular.sign_condition.verdict.margin == Approx(0.5).epsilon(1e-9));
  CHECK_THAT(singular.sign_condition.verdict.detail, Catch::Contains("(channel 2)"));
}

// [utest->dsn~eq22-disturbance-bound~1]
TEST_CASE("eq22: a NaN or infinite d_m and an empty record are refused with d_m named", "[stability][assumptions]") {
  const std::vector<double> t{0.0};
  const std::vector<Eigen::VectorXd> d(1, Eigen::VectorXd::Zero(2));
  // With the traps on: the check uses std::isgreaterequal and std::isfinite.
  CHECK_THROWS_AS(disturbance_bound_check(t, d, std::numeric_limits<double>::quiet_NaN()), StabilityInputError);
  CHECK_THROWS_WITH(disturbance_bound_check(t, d, std::numeric_limits<double>::infinity()),
                    Catch::Contains("d_m = inf must be finite and >= 0"));
  CHECK_THROWS_WITH(disturbance_bound_check({}, {}, 1.0),
                    Catch::Contains("d_m = 1 must be finite and >= 0, with one time per disturbance sample"));
}
