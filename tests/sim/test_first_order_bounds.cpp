#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "andi/sim/first_order_bounds.hpp"

using namespace andi;

// [utest->req~bounds-first-order~1]
// [itest->req~bounds-first-order~1]
// [utest->dsn~first-order-shl-case~1]
// [itest->dsn~direct-ultimate-bound~1]
TEST_CASE(
    "first-order exact-SHL case: Theorem 1's quadratic-form bound exists, the direct bound lies inside it, "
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
                 << ", entered at " << run.entered_s << " s, sup L after " << run.sup_L_after
                 << ", c* = " << b.direct.c_star << ", Ldot excess " << run.max_ldot_excess);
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
TEST_CASE("first-order exact-SHL case: the report is deterministic and refuses bad options",
          "[sim][bounds][first-order]") {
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
TEST_CASE(
    "first-order gain scan: lambda_min(H) grows with kappa, and where Theorem 1 bounds zeta the direct bound "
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

// [utest->req~bounds-first-order~1]
TEST_CASE(
    "first-order exact-SHL case: each option out of its range, NaN included, is refused as an Error naming the "
    "ranges",
    "[sim][bounds][first-order]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(sim::FirstOrderBoundsOptions&)>>> bad{
      {"R = 0", [](sim::FirstOrderBoundsOptions& o) { o.R = 0.0; }},
      {"R = NaN", [=](sim::FirstOrderBoundsOptions& o) { o.R = nan; }},
      {"command_max < 0", [](sim::FirstOrderBoundsOptions& o) { o.command_max = -1.0; }},
      {"command_max = NaN", [=](sim::FirstOrderBoundsOptions& o) { o.command_max = nan; }},
      {"initial_max < 0", [](sim::FirstOrderBoundsOptions& o) { o.initial_max = -0.5; }},
      {"trajectories < 0", [](sim::FirstOrderBoundsOptions& o) { o.trajectories = -1; }},
      {"duration_s = 0", [](sim::FirstOrderBoundsOptions& o) { o.duration_s = 0.0; }},
      {"step_s < 0", [](sim::FirstOrderBoundsOptions& o) { o.step_s = -1e-3; }},
      {"command_hold_s = 0", [](sim::FirstOrderBoundsOptions& o) { o.command_hold_s = 0.0; }},
      {"command_hold_s = NaN", [=](sim::FirstOrderBoundsOptions& o) { o.command_hold_s = nan; }},
  };
  for (const auto& [what, set] : bad) {
    INFO(what);
    sim::FirstOrderBoundsOptions o;
    set(o);
    CHECK_THROWS_AS(sim::first_order_bounds(o), Error);
    CHECK_THROWS_WITH(sim::first_order_bounds(o),
                      Catch::Contains("first-order bounds (req~bounds-first-order~1): R, the step and the durations "
                                      "must be positive, the amplitudes and the number of runs non-negative"));
    CHECK_THROWS_AS(sim::first_order_bounds_report(o), Error);
  }
}

// [utest->dsn~thm1-gain-scan~1]
TEST_CASE(
    "first-order gain scan tables: one row per kappa and one column per gamma, absent bounds as none, and each "
    "run's containment with its failure",
    "[sim][bounds][first-order]") {
  std::vector<sim::GainScanCell> cells;
  cells.push_back({0.5, 1.0, -0.25, std::nullopt, std::nullopt, 0.125, false, false, "left Omega_alpha"});
  cells.push_back({0.5, 2.0, 0.5, 3.0, 1.5, 0.25, true, false, ""});
  cells.push_back({4.0, 1.0, 1.0, 2.0, std::nullopt, 0.0625, true, true, ""});
  cells.push_back({4.0, 2.0, 2.0, std::nullopt, 1.0, 0.03125, true, true, ""});
  const std::string md = sim::gain_scan_markdown(cells);
  INFO(md);
  CHECK_THAT(md, Catch::Contains("| kappa \\ gamma | 1 | 2 |\n|---|---|---|\n"));
  CHECK_THAT(md, Catch::Contains("| 0.5 | -0.25 | 0.5 |\n| 4 | 1 | 2 |\n"));
  CHECK_THAT(md, Catch::Contains("| 0.5 | none / none | 3 / 1.5 |\n| 4 | 2 / none | none / 1 |\n"));
  CHECK_THAT(md, Catch::Contains("| 0.5 | 0.125 NO: left Omega_alpha | 0.25 yes, not yet in {L <= c*} at the end |\n"
                                 "| 4 | 0.0625 yes | 0.03125 yes |\n"));
  CHECK(std::count(md.begin(), md.end(), '\n') ==
        3 * 7);  // three tables: a blank, the title, a blank, header, rule, 2 rows
  const std::string csv = sim::gain_scan_csv(cells);
  CHECK_THAT(csv, Catch::Contains("\n0,ok,0.5,1,-0.25,nan,nan,0.125,0,0,\n1,ok,0.5,2,0.5,3,1.5,0.25,1,0,\n"
                                  "2,ok,4,1,1,2,nan,0.0625,1,0,\n3,ok,4,2,2,nan,1,0.03125,1,0,\n"));
  CHECK(sim::gain_scan_markdown({}).find("| kappa \\ gamma |\n|---|\n\n") != std::string::npos);
}
