#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "andi/sim/first_order_bounds.hpp"

using namespace andi;

// [utest->req~bounds-first-order~1]
// [itest->req~bounds-first-order~1]
// [utest->dsn~first-order-shl-case~1]
// [itest->dsn~direct-ultimate-bound~1]
TEST_CASE("first-order exact-SHL case: Theorem 1's quadratic-form bound exists, the direct bound lies inside it, "
          "and every seeded run from Omega_alpha stays inside both",
          "[sim][bounds][first-order]") {
  sim::FirstOrderBoundsOptions o;
  o.trajectories = 4;
  o.duration_s = 16.0;
  const sim::FirstOrderBounds b = sim::first_order_bounds(o);
  // For relative degree 1 the printed and the repaired readings cannot exist (dsn~eq46-lambda1-never-real~1).
  CHECK_FALSE(b.theorem.printed_bound.lambda.has_value());
  CHECK_FALSE(b.theorem.repaired_bound.lambda.has_value());
  REQUIRE(b.theorem.quadratic_bound.beta.has_value());
  REQUIRE(b.theorem.quadratic_bound.assumption5.holds());
  REQUIRE(b.direct.exists.holds());
  REQUIRE(b.theorem_blocks.has_value());
  REQUIRE(b.direct_blocks.has_value());
  // The direct bound bounds the same Lyapunov function without the Appendix's norm steps, so
  // its level c* cannot exceed beta = lambda_max(M) lambda_H^2 (the quadratic form bounds eqA3).
  CHECK(b.direct.c_star <= *b.theorem.quadratic_bound.beta * (1.0 + 1e-9));
  CHECK(b.direct.c_sampled <= b.direct.c_star);
  REQUIRE(b.runs.size() == 4);
  for (const sim::ContainmentRun& run : b.runs) {
    INFO("seed " << run.seed << ", y(0) = " << run.y0 << ", L(0) = " << run.L0 << ", sup L = " << run.sup_L
                 << ", entered at " << run.entered_s << " s, sup L after " << run.sup_L_after << ", c* = "
                 << b.direct.c_star << ", Ldot excess " << run.max_ldot_excess);
    CHECK(run.inside_omega_alpha);
    CHECK(run.contained);
    CHECK(run.failure.empty());
    CHECK(run.ldot_nonnegative_above == 0);
    CHECK(run.entered_s > 0.0);
    // The ultimate sups lie inside the direct bound's level set, block by block.
    CHECK(run.sup_E <= b.direct_blocks->E);
    CHECK(run.sup_E_tilde <= b.direct_blocks->E_tilde);
    CHECK(run.sup_Z_tilde <= b.direct_blocks->Z_tilde);
    CHECK(run.sup_zeta_late <= b.direct_blocks->zeta);
  }
}

// [utest->req~bounds-first-order~1]
TEST_CASE("first-order exact-SHL case: the report is deterministic and refuses bad options", "[sim][bounds][first-order]") {
  sim::FirstOrderBoundsOptions o;
  o.trajectories = 1;
  o.duration_s = 1.0;
  o.direct.rays = 100;
  const sim::BoundsReport a = sim::first_order_bounds_report(o), b = sim::first_order_bounds_report(o);
  CHECK(a.markdown == b.markdown);
  CHECK(a.json.dump() == b.json.dump());
  CHECK(a.json["case"].get<std::string>() == "first-order-exact-shl");
  o.step_s = 0.0;
  CHECK_THROWS_AS(sim::first_order_bounds(o), Error);
}

// [utest->dsn~thm1-gain-scan~1]
TEST_CASE("first-order gain scan: lambda_min(H) grows with kappa, and where Theorem 1 bounds zeta the direct bound "
          "exists and is not larger",
          "[sim][bounds][first-order]") {
  sim::FirstOrderBoundsOptions o;
  o.duration_s = 4.0;
  o.direct.rays = 200;
  const std::vector<sim::GainScanCell> cells = sim::first_order_gain_scan(o, {0.01, 1.0, 100.0}, {1.0});
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].lambda_min_H < cells[1].lambda_min_H);
  CHECK(cells[1].lambda_min_H < cells[2].lambda_min_H);
  CHECK_FALSE(cells[0].theorem_zeta.has_value());  // kappa = 0.01: H33 = kappa cannot dominate the coupling
  for (const sim::GainScanCell& c : cells) {
    INFO("kappa " << c.kappa);
    if (c.theorem_zeta) {
      REQUIRE(c.direct_zeta.has_value());
      CHECK(*c.direct_zeta <= *c.theorem_zeta * (1.0 + 1e-9));
    }
  }
  const std::string csv = sim::gain_scan_csv(cells);
  CHECK(csv.rfind("case,status,kappa,gamma,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);
}
