#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "andi/core/error.hpp"
#include "andi/sim/scenarios.hpp"

using namespace andi;

// [utest->req~sim-setup~1]
TEST_CASE("scenarios: unique names, each with the golden items of its kind", "[sim][scenarios][golden]") {
  std::set<std::string> names;
  for (const auto& s : sim::scenarios()) {
    INFO(s.name);
    CHECK(names.insert(s.name).second);
    CHECK(std::count(s.spec.begin(), s.spec.end(), "req~golden-files~1") == 1);
    const bool f15 = std::holds_alternative<sim::F15RunOptions>(s.options);
    CHECK(std::count(s.spec.begin(), s.spec.end(), f15 ? "req~sim-setup~1" : "dsn~wing-rock-scenario~1") == 1);
  }
  // The RSS pair that differs in the CG alone.
  const auto& rss = std::get<sim::F15RunOptions>(sim::scenario("sim1-no-adaptation").options);
  const auto& no_rss = std::get<sim::F15RunOptions>(sim::scenario("sim1-no-adaptation-no-rss").options);
  CHECK((rss.rss && !no_rss.rss && !rss.adaptation && !no_rss.adaptation && rss.tvc && no_rss.tvc));
}

// [utest->dsn~golden-log-decimation~1]
TEST_CASE("scenarios: the log interval applies to the F-15 cases, the duration to every case", "[sim][scenarios][golden]") {
  sim::ScenarioOptions f15 = sim::scenario("sim1").options;
  sim::set_log_every_frames(f15, 5);
  sim::set_duration(f15, 9.0);
  CHECK(sim::scenario_steps(f15).log_every_frames == 5);
  CHECK(sim::scenario_steps(f15).duration_s == 9.0);
  CHECK_THROWS_WITH(sim::set_log_every_frames(f15, 0), Catch::Contains("must be at least 1"));
  CHECK_THROWS_WITH(sim::set_duration(f15, -1.0), Catch::Contains("must be a finite number > 0"));

  sim::ScenarioOptions wing_rock = sim::scenario("wingrock").options;
  sim::set_log_every_frames(wing_rock, 1);
  CHECK_THROWS_WITH(sim::set_log_every_frames(wing_rock, 5), Catch::Contains("F-15 scenarios only"));
  sim::set_duration(wing_rock, 2.0);
  CHECK(sim::scenario_steps(wing_rock).duration_s == 2.0);
}

// [utest->req~sim-setup~1]
TEST_CASE("scenarios: the trim case holds the trim point", "[sim][scenarios][golden]") {
  sim::ScenarioOptions o = sim::scenario("trim").options;
  sim::set_duration(o, 1.0);
  const sim::ScenarioRun run = sim::run_scenario(o);
  const std::size_t alpha_c = run.log.column("alpha_c_deg"), alpha = run.log.column("alpha_deg");
  CHECK(run.log.at(0, alpha) == Approx(11.5).margin(0.01));  // dsn~plant-mass~1's trim alpha
  for (std::size_t r = 0; r < run.log.rows(); ++r) CHECK(run.log.at(r, alpha_c) == Approx(run.log.at(0, alpha)).epsilon(1e-12));
}
