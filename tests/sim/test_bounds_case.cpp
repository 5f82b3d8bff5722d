#include <catch2/catch.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/csv_log.hpp"

using namespace andi;

// [utest->req~bounds-report~1]
// [utest->dsn~bounds-case-constants~1]
TEST_CASE(
    "andi bounds: R from D by default, the Ipopt constants below the closed forms, the design search and the "
    "assumption checks in the report, --R overrides R",
    "[sim][bounds]") {
  const sim::BoundsReport r = sim::bounds_report({});
  const nlohmann::json& j = r.json;
  INFO(r.markdown);
  CHECK_FALSE(j["R_given"].get<bool>());
  REQUIRE(j["radius"]["exists"].get<bool>());
  CHECK(j["R"].get<double>() == j["radius"]["R"].get<double>());
  CHECK(j["radius"]["R"].get<double>() == Approx(j["radius"]["R_closed_form"].get<double>()).epsilon(1e-6));
  // The Ipopt worst cases are estimates of suprema the closed forms bound.
  const nlohmann::json& w = j["worst_case_constants"];
  CHECK(w["rho"].get<double>() == j["R"].get<double>());
  CHECK(w["gamma1"].get<double>() >= w["gamma1_sampled"].get<double>());
  CHECK(w["alpha2"].get<double>() <= j["constants"]["alpha2"].get<double>());
  CHECK(w["W_star_eq18"].get<double>() <= j["constants"]["W_star"].get<double>());
  // The benchmark's channel has relative degree 2: no design of the box meets either reading's conditions.
  REQUIRE(j["design_search"].size() == 2);
  for (const auto& s : j["design_search"]) {
    CHECK_FALSE(s["feasible"].get<bool>());
    CHECK(s["best"]["margin"].get<double>() < 0.0);
    CHECK(s["best"]["margin"].get<double>() >= s["paper"]["margin"].get<double>() - 1e-9);
  }
  for (const auto& plant : j["assumptions"]) {
    for (const char* item : {"asm1", "asm2", "asm3", "asm4", "eq6"}) {
      INFO(plant["plant"] << " " << item);
      CHECK(plant[item]["verdict"]["outcome"].get<std::string>() ==
            "holds");  // get: GCC 12 -Warray-bounds false positive on json == const char*
    }
  }
  CHECK(j["eq22"]["outcome"].get<std::string>() == "holds");
  CHECK(r.markdown.find("## Design search") != std::string::npos);
  CHECK(r.markdown.find("F-15 cases: `andi bounds sim1`") != std::string::npos);

  sim::BoundsOptions given;
  given.R = 3.0;
  const sim::BoundsReport g = sim::bounds_report(given);
  CHECK(g.json["R"].get<double>() == 3.0);
  CHECK(g.json["R_given"].get<bool>());
  CHECK(g.json["worst_case_constants"]["rho"].get<double>() == 3.0);
}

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

// [utest->req~bounds-report~1]
TEST_CASE(
    "andi bounds: a case without known ideal weights, without adaptation, of the F-15 or unknown is refused "
    "with its name before anything flies",
    "[sim][bounds]") {
  for (const char* name : {"wingrock", "wingrock-no-adaptation", "wingrock-exact-shl-no-adaptation"}) {
    INFO(name);
    sim::BoundsOptions o;
    o.scenario = name;
    CHECK_THROWS_AS(sim::bounds_report(o), Error);
    CHECK_THROWS_WITH(sim::bounds_report(o),
                      Catch::Contains(std::string("case '") + name + "' has no known ideal weights") &&
                          Catch::Contains("(wingrock-exact-shl)"));
  }
  sim::BoundsOptions f15;
  f15.scenario = "sim2";
  CHECK_THROWS_AS(sim::bounds_report(f15), Error);
  CHECK_THROWS_WITH(sim::bounds_report(f15), Catch::Contains("scenario 'sim2' is an F-15 case"));
  sim::BoundsOptions unknown;
  unknown.scenario = "wingrock-exact";
  CHECK_THROWS_WITH(sim::bounds_report(unknown), Catch::Contains("unknown scenario 'wingrock-exact'"));
}

// [utest->dsn~bounds-case-constants~1]
// [utest->dsn~eq22-disturbance-bound~1]
TEST_CASE(
    "bounds report helpers: D of the benchmark, the logged disturbance Delta_seen - Delta per row, and the "
    "report's numbers, vectors and verdicts with absent values",
    "[sim][bounds]") {
  const stability::InputBox D = sim::benchmark_domain();
  CHECK(D.lower == Eigen::Vector2d(-1.0, -2.0));
  CHECK(D.upper == Eigen::Vector2d(1.0, 2.0));
  CHECK(D.input_scale == Eigen::Vector2d(0.5, 1.0));

  sim::CsvLog log({"t_s", "Delta_rad_s2", "Delta_seen_rad_s2"});
  log.add_row({0.0, 1.0, 1.5});
  log.add_row({0.01, -2.0, -2.25});
  const sim::DisturbanceSamples d = sim::logged_disturbance(log);
  REQUIRE(d.t.size() == 2);
  REQUIRE(d.d.size() == 2);
  CHECK(d.t[1] == 0.01);
  CHECK(d.d[0].size() == 1);
  CHECK(d.d[0](0) == 0.5);
  CHECK(d.d[1](0) == -0.25);
  CHECK_THROWS_WITH(sim::logged_disturbance(sim::CsvLog({"t_s", "Delta_rad_s2"})),
                    Catch::Contains("Delta_seen_rad_s2"));

  CHECK(sim::report_number(std::optional<double>()) == "none");
  CHECK(sim::report_number(std::optional<double>(2.5)) == sim::report_number(2.5));
  CHECK(sim::report_number(Eigen::VectorXd(0)) == "()");
  CHECK(sim::report_number(Eigen::Vector3d(1.0, -2.5, 0.125)) ==
        "(" + sim::report_number(1.0) + ", " + sim::report_number(-2.5) + ", " + sim::report_number(0.125) + ")");
  CHECK(sim::optional_json(std::nullopt).is_null());
  CHECK(sim::optional_json(3.0).get<double>() == 3.0);
  CHECK(sim::to_vector(Eigen::Vector2d(4.0, 5.0)) == std::vector<double>{4.0, 5.0});

  stability::Verdict open{stability::Outcome::not_evaluable, std::numeric_limits<double>::quiet_NaN(), "no data"};
  const nlohmann::json j = sim::verdict_json(open);
  CHECK(j["margin"].is_null());
  CHECK(j["outcome"].get<std::string>() == "cannot be evaluated");
  CHECK(j["detail"].get<std::string>() == "no data");
  const stability::Verdict held{stability::Outcome::holds, 0.25, "ok"};
  CHECK(sim::verdict_json(held)["margin"].get<double>() == 0.25);
  CHECK(sim::verdict_json(held)["outcome"].get<std::string>() == "holds");
}
