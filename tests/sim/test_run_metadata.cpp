#include <catch2/catch.hpp>

#include <string>

#include "andi/core/error.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/run_metadata.hpp"

namespace sim = andi::sim;

namespace {

// A log of the right shape for the record (its numbers are not read).
sim::CsvLog two_row_log() {
  sim::CsvLog log({"t_s", "x"});
  log.add_row({0.0, 1.0});
  log.add_row({0.01, 2.0});
  return log;
}

}  // namespace

// [utest->dsn~run-log-metadata~1]
TEST_CASE(
    "run metadata: a scenario flown as named changes nothing, and its record has the steps, configuration and every parameter") {
  for (const sim::Scenario& s : sim::scenarios()) {
    INFO(s.name);
    CHECK(sim::changed_from_scenario(s, s.options).empty());
    const nlohmann::json m = sim::run_metadata(s, s.options, two_row_log(), "andi test");
    CHECK(m.at("scenario") == s.name);
    CHECK(m.at("generated_by") == "andi test");
    CHECK(m.at("log").at("rows") == 2);
    CHECK(m.at("log").at("columns") == 2);
    CHECK(m.at("duration_s") == sim::scenario_steps(s.options).duration_s);
    CHECK(m.at("changed_from_scenario").empty());
    CHECK(m.at("configuration") == sim::run_configuration(s.options));
    const bool f15 = std::holds_alternative<sim::F15RunOptions>(s.options);
    CHECK(m.contains("parameters") == f15);
    if (f15) {
      const auto& f = std::get<sim::F15RunOptions>(s.options);
      CHECK(m.at("parameters").size() == sim::f15_run_parameters().size());
      for (const sim::RunParameter& p : sim::f15_run_parameters()) {
        CHECK(m.at("parameters").at(p.name).at("value") == p.get(f));
        CHECK(m.at("parameters").at(p.name).at("unit") == p.unit);
      }
    }
    // The same run gives the same bytes.
    CHECK(m.dump(2) == sim::run_metadata(s, s.options, two_row_log(), "andi test").dump(2));
  }
}

// [utest->dsn~run-log-metadata~1]
TEST_CASE(
    "run metadata: every changed value is named with its unit, value and the scenario's default, steps first, F-15 parameters in the table's order") {
  const sim::Scenario& sim2 = sim::scenario("sim2");
  sim::ScenarioOptions options = sim2.options;
  sim::set_duration(options, 0.5);
  sim::set_log_every_frames(options, 5);
  auto& f = std::get<sim::F15RunOptions>(options);
  sim::set_run_parameter(f, "controller.hedge", 0.0);    // later in the table ...
  sim::set_run_parameter(f, "controller.roll_q", 10.0);  // ... than this one
  const std::vector<sim::ChangedValue> changed = sim::changed_from_scenario(sim2, options);
  REQUIRE(changed.size() == 4);
  CHECK(changed[0].name == "duration_s");
  CHECK(changed[0].unit == "s");
  CHECK(changed[0].value == 0.5);
  CHECK(changed[0].scenario_default == 20.0);
  CHECK(changed[1].name == "log_every_frames");
  CHECK(changed[1].value == 5.0);
  CHECK(changed[1].scenario_default == 1.0);
  CHECK(changed[2].name == "controller.roll_q");
  CHECK(changed[2].unit == "1/s");
  CHECK(changed[2].value == 10.0);
  CHECK(changed[2].scenario_default == std::get<sim::F15RunOptions>(sim2.options).controller.roll_lyapunov_weight);
  CHECK(changed[3].name == "controller.hedge");
  CHECK(changed[3].unit == "0/1");
  CHECK(changed[3].scenario_default == 1.0);
  const nlohmann::json m = sim::run_metadata(sim2, options, two_row_log(), "andi test");
  REQUIRE(m.at("changed_from_scenario").size() == 4);
  CHECK(m.at("changed_from_scenario")[2] == nlohmann::json{{"name", "controller.roll_q"},
                                                           {"unit", "1/s"},
                                                           {"value", 10.0},
                                                           {"scenario_default", changed[2].scenario_default}});
  CHECK(m.at("duration_s") == 0.5);
  CHECK(m.at("log_every_frames") == 5);
  CHECK(m.at("parameters").at("controller.hedge").at("value") == 0.0);
  CHECK(m.at("configuration").at("commands") == "sim2");
}

// [utest->dsn~run-log-metadata~1]
TEST_CASE(
    "run metadata: the wing rock's adaptation, substeps and seed are named when they change, and options of the other kind are refused") {
  const sim::Scenario& wingrock = sim::scenario("wingrock");
  sim::ScenarioOptions options = wingrock.options;
  auto& w = std::get<sim::WingRockRunOptions>(options);
  w.adaptation = false;
  w.plant_substeps = 3;
  w.seed = 7;
  const std::vector<sim::ChangedValue> changed = sim::changed_from_scenario(wingrock, options);
  REQUIRE(changed.size() == 3);
  CHECK(changed[0].name == "adaptation");
  CHECK(changed[0].value == 0.0);
  CHECK(changed[0].scenario_default == 1.0);
  CHECK(changed[1].name == "plant_substeps");
  CHECK(changed[1].value == 3.0);
  CHECK(changed[1].scenario_default == 10.0);
  CHECK(changed[2].name == "seed");
  CHECK(changed[2].value == 7.0);
  CHECK(sim::run_configuration(options) == nlohmann::json{{"adaptation", false}});
  CHECK_THROWS_AS(sim::changed_from_scenario(wingrock, sim::scenario("sim1").options), andi::Error);
  CHECK_THROWS_WITH(sim::changed_from_scenario(wingrock, sim::scenario("sim1").options),
                    Catch::Contains("not of scenario 'wingrock'"));
}
