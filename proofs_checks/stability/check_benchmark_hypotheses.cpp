// The hypotheses of Theorem 1 that concern the benchmark plants and its domain, checked on the
// plants and along the exact-SHL run: Assumptions 1-4 and eq6 on a dense seeded sample of
// D x D_u (dsn~asm3-check-domain~1); R of eq39 from D (every point of B_R maps into D); gamma1,
// gamma2 of eq16 and alpha2 of eq18 from Ipopt over D and the ball of the run's weight errors,
// against eq16 and eq18 at every frame of the run; and eq22 along the run.
#include <catch2/catch.hpp>

#include "stability/proof_output.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/scenarios.hpp"
#include "andi/stability/assumptions.hpp"
#include "andi/stability/worst_case.hpp"
#include "support/random.hpp"

using namespace andi;
using proofs::num;
using proofs::report;

namespace {

// The exact-SHL run's frames, kept whole.
struct RecordedRun {
  std::vector<sim::WingRockFrame> frames;
  std::optional<design::LinearDesign> design;
  std::optional<nn::AdaptiveElement> adaptive;
  std::optional<nn::ShlWeights> ideal;
  std::optional<sim::WingRockRun> run;
};
RecordedRun record_exact_shl_run() {
  RecordedRun r;
  sim::WingRockRunOptions o = sim::wing_rock_options(sim::scenario("wingrock-exact-shl"));
  o.on_frame = [&r](const sim::WingRockFrame& f) {
    if (!r.design) {
      r.design = *f.design;
      r.adaptive = *f.adaptive;
      r.ideal = *f.ideal;
    }
    r.frames.push_back(f);
    r.frames.back().ideal = nullptr;  // the pointers do not outlive the run
    r.frames.back().design = nullptr;
    r.frames.back().adaptive = nullptr;
  };
  r.run.emplace(sim::run_wing_rock(o));
  return r;
}

const RecordedRun& exact_shl_run() {
  static const RecordedRun r = record_exact_shl_run();
  return r;
}

}  // namespace

// [proof->req~asm1~1]
// [proof->dsn~asm1-relative-degree-check~1]
// [proof->req~asm2~1]
// [proof->dsn~asm2-numerical-check~1]
// [proof->req~asm3~1]
// [proof->dsn~asm3-check-domain~1]
// [proof->req~asm4~1]
// [proof->req~eq6~1]
// [proof->dsn~eq6-mimo-sign-condition~1]
TEST_CASE("Assumptions 1-4 and eq6 hold on both benchmark plants over 10^4 seeded points of D x |u| <= 20 rad/s^2",
          "[proof][assumptions]") {
  const RecordedRun& r = exact_shl_run();
  const stability::InputBox D = sim::benchmark_domain();
  const benchmark::WingRockPlant exact(benchmark::ShlUncertainty{
      nn::ShlNetwork{r.adaptive->activation_potentials, *r.ideal}, D.input_scale(0), D.input_scale(1)});
  const benchmark::WingRockPlant polynomial(benchmark::literature_wing_rock());
  const benchmark::DoubleIntegratorModel model;
  const stability::CheckDomain domain{
      D.lower, D.upper, Eigen::VectorXd::Constant(1, -20.0), Eigen::VectorXd::Constant(1, 20.0), 10000, 20080601};
  for (const auto* plant : {&exact, &polynomial}) {
    const stability::AssumptionCheck asm1 = stability::relative_degree_check(*plant, domain);
    const stability::AssumptionCheck asm2 =
        stability::internal_dynamics_check(*plant, stability::sample_domain(domain, *plant));
    const stability::EffectivenessChecks e = stability::effectiveness_checks(*plant, model, domain);
    for (const auto* c : {&asm1, &asm2, &e.true_effectiveness, &e.model_effectiveness, &e.sign_condition}) {
      report(c->item + " on " + std::to_string(c->points) + " points: " + stability::outcome_name(c->verdict.outcome) +
             ", " + c->verdict.detail);
      CHECK(c->verdict.holds());
    }
    CHECK_FALSE(e.mimo_flag);
  }
}

// [proof->req~eq39~1]
// [proof->dsn~eq39-radius~1]
TEST_CASE(
    "eq39 on the benchmark design: 10^4 points of B_R map into D for every corner of the run's reference "
    "box, and the level set that defines R touches the edge of D",
    "[proof][eq39]") {
  const RecordedRun& r = exact_shl_run();
  const stability::InputBox D = sim::benchmark_domain();
  const Eigen::MatrixXd M = stability::theorem1(sim::benchmark_theorem_inputs(*r.design, *r.adaptive, *r.ideal)).M;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const auto& f : r.frames) {
    lo = lo.cwiseMin(f.E + f.x);
    hi = hi.cwiseMax(f.E + f.x);
  }
  const stability::DomainRadius radius = stability::radius_from_domain(M, D, lo, hi, {.starts = 4, .seed = 5});
  report("R = " + num(radius.R) + " (closed form " + num(radius.R_closed_form) + "), level c = " + num(radius.level) +
         ", reference box phi " + num(lo(0)) + " .. " + num(hi(0)) + ", p " + num(lo(1)) + " .. " + num(hi(1)));
  REQUIRE(radius.exists);
  CHECK(radius.R == Approx(radius.R_closed_form).epsilon(1e-6));
  nn::SeededUniform draw(7);
  int outside = 0;
  for (std::uint64_t k = 0; k < 10000; ++k) {
    const Eigen::VectorXd zeta = radius.R * std::pow(draw.next(), 1.0 / static_cast<double>(M.rows())) *
                                 testing::random_matrix(M.rows(), 1, 1000 + k).normalized();
    for (const double a : {lo(0), hi(0)}) {
      for (const double b : {lo(1), hi(1)}) {
        const Eigen::Vector2d ybar = Eigen::Vector2d(a, b) - zeta.head(2);
        if ((ybar.array() < D.lower.array() - 1e-12).any() || (ybar.array() > D.upper.array() + 1e-12).any()) ++outside;
      }
    }
  }
  CHECK(outside == 0);
  const Eigen::Index k = radius.limiting_axis;
  const Eigen::VectorXd direction = M.inverse().col(k);
  const Eigen::VectorXd extreme = direction * std::sqrt(radius.level / direction(k));
  CHECK(extreme(k) == Approx(radius.room(k)).epsilon(1e-6));
}

// [proof->dsn~eq45-worst-case-constants~1]
// [proof->req~eq22~1]
TEST_CASE(
    "gamma1, gamma2 (eq16) and alpha2 (eq18) by Ipopt over D and the ball of the run's weight errors bound "
    "the run at every frame, and eq22 holds along the run with d_m = 0",
    "[proof][eq16][eq18][eq22]") {
  const RecordedRun& r = exact_shl_run();
  const stability::InputBox D = sim::benchmark_domain();
  const Eigen::VectorXd& a = r.adaptive->activation_potentials;
  double rho = 0.0;
  for (const auto& f : r.frames) {
    REQUIRE((f.x.array() >= D.lower.array()).all());  // the run stays in D, so the constants apply
    REQUIRE((f.x.array() <= D.upper.array()).all());
    rho = std::max(rho, nn::weight_error_norm(r.ideal->W - f.weights.W, r.ideal->V - f.weights.V));
  }
  const stability::ResidualWorstCase w =
      stability::residual_worst_case(a, *r.ideal, D, 0.0, rho, {.samples = 400, .starts = 6, .seed = 7});
  report("over ||Ztilde||_F <= " + num(rho) + ": gamma1 = " + num(w.gamma1) + " (" + w.gamma_search.best.status_name +
         ", sampled " + num(w.gamma1_sampled) + "), gamma2 = " + num(w.gamma2) + ", alpha2 = " + num(w.alpha2) + " (" +
         w.alpha_search.best.status_name + ", sampled " + num(w.alpha2_sampled) + "), W*_eq18 = " + num(w.W_star_eq18) +
         " against ||W||_F = " + num(w.W_norm));
  int eq16_fail = 0, eq18_fail = 0;
  double worst16 = 0.0, worst18 = 0.0;
  for (const auto& f : r.frames) {
    const nn::BoundSides s16 =
        nn::residual_bound(a, *r.ideal, f.weights, f.mu, Eigen::VectorXd::Zero(1), {w.gamma1, w.gamma2});
    const nn::BoundSides s18 =
        nn::approximation_bound(a, *r.ideal, f.weights, f.mu, Eigen::VectorXd::Zero(1), {w.alpha1, w.alpha2, w.alpha2});
    worst16 = std::max(worst16, s16.lhs / s16.rhs);
    worst18 = std::max(worst18, s18.lhs / s18.rhs);
    if (!s16.holds()) ++eq16_fail;
    if (!s18.holds()) ++eq18_fail;
  }
  report("eq16 at " + std::to_string(r.frames.size()) + " frames: largest lhs / rhs " + num(worst16) +
         "; eq18: " + num(worst18));
  CHECK(eq16_fail == 0);
  CHECK(eq18_fail == 0);

  const sim::DisturbanceSamples d = sim::logged_disturbance(r.run->log);
  const stability::Verdict eq22 = stability::disturbance_bound_check(d.t, d.d, 0.0);
  report("eq22: " + eq22.detail);
  CHECK(eq22.holds());
}
