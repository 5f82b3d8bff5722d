#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/sim/parameters.hpp"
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
TEST_CASE("scenarios: the log interval applies to the F-15 cases, the duration to every case",
          "[sim][scenarios][golden]") {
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
  for (std::size_t r = 0; r < run.log.rows(); ++r)
    CHECK(run.log.at(r, alpha_c) == Approx(run.log.at(0, alpha)).epsilon(1e-12));
}

// [utest->req~sim-setup~1]
TEST_CASE("scenarios: an unknown name is refused with the known names, and an F-15 case is not a wing-rock case",
          "[sim][scenarios]") {
  CHECK_THROWS_AS(sim::scenario("sim3"), Error);
  CHECK_THROWS_WITH(sim::scenario("sim3"), Catch::Contains("unknown scenario 'sim3'") &&
                                               Catch::Contains("(known: wingrock, wingrock-no-adaptation, ") &&
                                               Catch::Contains(", sim2-no-adaptation)"));
  CHECK_THROWS_AS(sim::wing_rock_options(sim::scenario("sim1")), Error);
  CHECK_THROWS_WITH(sim::wing_rock_options(sim::scenario("sim1")),
                    Catch::Contains("scenario 'sim1' is an F-15 case") && Catch::Contains("wing-rock benchmark only"));
  const sim::WingRockRunOptions& w = sim::wing_rock_options(sim::scenario("wingrock-exact-shl-no-adaptation"));
  CHECK(w.uncertainty == sim::WingRockUncertainty::exact_shl);
  CHECK_FALSE(w.adaptation);
}

// [utest->req~sim-setup~1]
TEST_CASE("scenarios: each F-15 case lists the items of its command set, its adaptation and its thrust vectoring",
          "[sim][scenarios]") {
  auto has = [](const std::string& name, const std::string& item) {
    const auto& spec = sim::scenario(name).spec;
    return std::count(spec.begin(), spec.end(), item) == 1;
  };
  CHECK(has("sim1", "req~sim1~1"));
  CHECK(has("sim1", "dsn~sim1-command-timing~1"));
  CHECK(has("sim1", "req~fig7~1"));
  CHECK(has("sim1", "dsn~eq65-moment-margins~1"));
  CHECK_FALSE(has("sim1", "req~sim2~1"));
  CHECK(has("sim2", "req~sim2~1"));
  CHECK(has("sim2", "dsn~sim2-command-timing~1"));
  CHECK_FALSE(has("sim2", "dsn~fig9-run-configurations~1"));
  CHECK_FALSE(has("sim1-no-adaptation", "req~fig7~1"));
  CHECK(has("sim1-no-adaptation", "dsn~eq65-moment-margins~1"));
  CHECK_FALSE(has("sim1-no-tvc", "dsn~eq65-moment-margins~1"));
  CHECK_FALSE(has("sim1-no-adaptation-no-rss", "dsn~fig9-run-configurations~1"));
  // The trim case does not manoeuvre: no command items, no damping moments.
  CHECK_FALSE(has("trim", "req~sim2~1"));
  CHECK_FALSE(has("trim", "req~fig4~1"));
  CHECK(sim::scenario("trim").spec.size() == 2);
}

// [utest->dsn~golden-log-decimation~1]
TEST_CASE(
    "scenarios: a duration that is not a finite positive number and a log interval below 1 are refused with "
    "the value, and an F-15 case without a duration has its command set's",
    "[sim][scenarios]") {
  sim::ScenarioOptions f15 = sim::scenario("sim2").options;
  for (const double bad : {0.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    INFO(bad);
    CHECK_THROWS_AS(sim::set_duration(f15, bad), Error);
    CHECK_THROWS_WITH(sim::set_duration(f15, bad),
                      Catch::StartsWith("duration ") && Catch::Contains(" s: must be a finite number > 0"));
  }
  CHECK_THROWS_AS(sim::set_log_every_frames(f15, -3), Error);
  CHECK_THROWS_WITH(sim::set_log_every_frames(f15, -3), Catch::Contains("log interval -3 frames"));
  sim::ScenarioOptions wing_rock = sim::scenario("wingrock").options;
  CHECK_THROWS_AS(sim::set_log_every_frames(wing_rock, 2), Error);
  CHECK_THROWS_WITH(sim::set_log_every_frames(wing_rock, 2), Catch::Contains("a log interval of 2 frames"));
  // The refused values left the options as they were.
  CHECK(sim::scenario_steps(f15).duration_s == 20.0);  // sim2's 20 s (dsn~sim2-command-timing~1)
  CHECK(sim::scenario_steps(f15).log_every_frames == 1);
  CHECK(sim::scenario_steps(sim::scenario("sim1").options).duration_s == 30.0);
  CHECK(sim::scenario_steps(sim::scenario("trim").options).duration_s == 10.0);
  const sim::ScenarioSteps w = sim::scenario_steps(wing_rock);
  CHECK(w.frame_s == 0.01);
  CHECK(w.plant_substeps == 10);
  CHECK(w.duration_s == 40.0);
  CHECK(w.log_every_frames == 1);
}

// [utest->req~closed-loop-runner~1]
TEST_CASE("scenarios: a wing-rock run logs every frame of its duration and summarises it", "[sim][scenarios]") {
  sim::ScenarioOptions o = sim::scenario("wingrock").options;
  sim::set_duration(o, 0.2);
  const sim::ScenarioRun run = sim::run_scenario(o);
  REQUIRE(run.log.rows() > 0);
  CHECK(run.log.rows() == 21);  // t = 0, 0.01, ..., 0.2 s
  CHECK(run.log.at(run.log.rows() - 1, run.log.column("t_s")) == Approx(0.2).margin(1e-12));
  CHECK_THAT(run.summary, Catch::StartsWith("wing rock, with adaptation, 0.2 s, 21 frames of 10 ms"));
}

// [utest->dsn~run-request~1]
TEST_CASE(
    "run request: the duration, the log interval, the configuration and the parameters in order, each checked "
    "against its range and the scenario's kind",
    "[sim][scenarios]") {
  sim::RunRequest f15;
  f15.scenario = "sim1";
  f15.duration_s = 2.5;
  f15.log_every_frames = 5;
  f15.config = "first-choices";
  f15.parameters = {{"adaptation", 0.0}, {"controller.roll_q", 10.0}, {"seed", 7.0}, {"controller.roll_q", 12.0}};
  const sim::F15RunOptions f = std::get<sim::F15RunOptions>(sim::scenario_options(f15));
  CHECK(f.duration_s == 2.5);
  CHECK(f.log_every_frames == 5);
  CHECK_FALSE(f.adaptation);
  CHECK(f.seed == 7);
  CHECK(sim::f15_run_parameter("controller.roll_q").get(f) == 12.0);  // the last setting wins
  // The configuration came first: its other values stay (Q_p was its third, overridden above).
  CHECK(sim::f15_run_parameter("controller.observer_speed").get(f) == 40.0);
  CHECK(sim::f15_run_parameter("controller.v0_scale").get(f) == 0.5);
  // An empty request is the scenario itself.
  sim::RunRequest plain;
  plain.scenario = "sim1";
  const sim::F15RunOptions d = std::get<sim::F15RunOptions>(sim::scenario_options(plain));
  const auto& s1 = std::get<sim::F15RunOptions>(sim::scenario("sim1").options);
  CHECK(sim::changed_run_parameters(d, s1).empty());
  CHECK(d.duration_s == s1.duration_s);

  sim::RunRequest wing_rock;
  wing_rock.scenario = "wingrock";
  wing_rock.parameters = {{"adaptation", 0.0}, {"seed", 3.0}, {"plant_substeps", 20.0}};
  const sim::WingRockRunOptions w = std::get<sim::WingRockRunOptions>(sim::scenario_options(wing_rock));
  CHECK_FALSE(w.adaptation);
  CHECK(w.seed == 3);
  CHECK(w.plant_substeps == 20);

  // Each request with the message it is refused with.
  const auto with = [](sim::RunRequest r, const auto& change) {
    change(r);
    return r;
  };
  using R = sim::RunRequest;
  std::vector<std::pair<sim::RunRequest, std::string>> refused{
      {with(wing_rock,
            [](R& r) {
              r.parameters = {{"rss", 0.0}};
            }),
       "parameter rss applies to the F-15 scenarios; 'wingrock' takes adaptation, seed and plant_substeps"},
      {with(wing_rock,
            [](R& r) {
              r.parameters = {{"plant_substeps", 0.0}};
            }),
       "parameter plant_substeps = 0 (1) is not a whole number in [1, 1000]"},
      {with(wing_rock,
            [](R& r) {
              r.parameters = {{"seed", 1.5}};
            }),
       "parameter seed = 1.5 (1) is not a whole number in [1, 9007199254740992]"},
      {with(wing_rock, [](R& r) { r.config = "calibrated"; }),
       "the configuration 'calibrated' applies to the F-15 scenarios, not to 'wingrock'"},
      {with(wing_rock, [](R& r) { r.log_every_frames = 2; }),
       "a log interval of 2 frames applies to the F-15 scenarios only"},
      {with(f15,
            [](R& r) {
              r.parameters = {{"controller.roll_q", 0.0}};
            }),
       "parameter controller.roll_q = 0 (1/s) is not in (0, 1000]"},
      {with(f15,
            [](R& r) {
              r.parameters = {{"no.such", 1.0}};
            }),
       "no.such"},
      {with(f15, [](R& r) { r.config = "tuned"; }), "unknown configuration 'tuned' (known: calibrated, first-choices)"},
      {with(f15, [](R& r) { r.scenario = "sim3"; }), "unknown scenario 'sim3'"},
  };
  for (const double duration : {0.001, 1000.5, std::nan(""), -1.0}) {
    refused.emplace_back(with(f15, [&](R& r) { r.duration_s = duration; }), "s of 'sim1' is not in [0.01, 1000] s");
  }
  for (const auto& [request, message] : refused) {
    INFO(request.scenario << ": " << message);
    CHECK_THROWS_AS(sim::scenario_options(request), Error);
    CHECK_THROWS_WITH(sim::scenario_options(request), Catch::Contains(message));
  }
  // The limits themselves are runs.
  sim::RunRequest edge = plain;
  edge.duration_s = sim::kMinRunDurationS;
  CHECK(sim::scenario_steps(sim::scenario_options(edge)).duration_s == 0.01);
  edge.duration_s = sim::kMaxRunDurationS;
  CHECK(sim::scenario_steps(sim::scenario_options(edge)).duration_s == 1000.0);
}
