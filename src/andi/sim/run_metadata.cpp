#include "andi/sim/run_metadata.hpp"

#include "andi/aircraft/f15_truth_aero.hpp"
#include "andi/core/error.hpp"
#include "andi/sim/parameters.hpp"

namespace andi::sim {
namespace {

// A named value of a run, read from its options.
struct StepValue {
  const char* name;
  const char* unit;
  double value;
};

// The values every scenario has that f15_run_parameters() does not name, and for the wing rock
// the three it would.
std::vector<StepValue> step_values(const ScenarioOptions& options) {
  const ScenarioSteps steps = scenario_steps(options);
  std::vector<StepValue> v{{"duration_s", "s", steps.duration_s},
                           {"log_every_frames", "1", static_cast<double>(steps.log_every_frames)}};
  if (const auto* w = std::get_if<WingRockRunOptions>(&options)) {
    v.push_back({"adaptation", "0/1", w->adaptation ? 1.0 : 0.0});
    v.push_back({"plant_substeps", "1", static_cast<double>(steps.plant_substeps)});
    v.push_back({"seed", "1", static_cast<double>(steps.seed)});
  }
  return v;
}

}  // namespace

// [impl->dsn~run-log-metadata~1]
std::vector<ChangedValue> changed_from_scenario(const Scenario& s, const ScenarioOptions& options) {
  if (options.index() != s.options.index()) {
    throw Error("the options are not of scenario '" + s.name + "' (wing rock and F-15 differ)");
  }
  std::vector<ChangedValue> out;
  const std::vector<StepValue> now = step_values(options), before = step_values(s.options);
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (now[i].value != before[i].value) out.push_back({now[i].name, now[i].unit, now[i].value, before[i].value});
  }
  if (const auto* f = std::get_if<F15RunOptions>(&options)) {
    const auto& reference = std::get<F15RunOptions>(s.options);
    for (const auto& [name, value] : changed_run_parameters(*f, reference)) {
      const RunParameter& p = f15_run_parameter(name);
      out.push_back({name, p.unit, value, p.get(reference)});
    }
  }
  return out;
}

nlohmann::json run_configuration(const ScenarioOptions& options) {
  if (const auto* w = std::get_if<WingRockRunOptions>(&options)) return {{"adaptation", w->adaptation}};
  const auto& f = std::get<F15RunOptions>(options);
  return {{"commands", f.scenario == F15Case::sim1 ? "sim1" : "sim2"},
          {"adaptation", f.adaptation},
          {"rss", f.rss},
          {"cg_mac_fraction", f.rss ? aircraft::f15::rss_cg_mac_fraction : aircraft::f15::baseline_cg_mac_fraction},
          {"tvc", f.tvc}};
}

// [impl->dsn~run-log-metadata~1]
nlohmann::json run_metadata(const Scenario& s, const ScenarioOptions& options, const CsvLog& log,
                            const std::string& generated_by) {
  const ScenarioSteps steps = scenario_steps(options);
  nlohmann::json changed = nlohmann::json::array();
  for (const ChangedValue& c : changed_from_scenario(s, options)) {
    changed.push_back(
        {{"name", c.name}, {"unit", c.unit}, {"value", c.value}, {"scenario_default", c.scenario_default}});
  }
  nlohmann::json m{{"scenario", s.name},
                   {"description", s.description},
                   {"generated_by", generated_by},
                   {"log", {{"rows", log.rows()}, {"columns", log.columns().size()}}},
                   {"frame_s", steps.frame_s},
                   {"plant_substeps", steps.plant_substeps},
                   {"duration_s", steps.duration_s},
                   {"seed", steps.seed},
                   {"log_every_frames", steps.log_every_frames},
                   {"configuration", run_configuration(options)},
                   {"changed_from_scenario", changed}};
  if (const auto* f = std::get_if<F15RunOptions>(&options)) {
    nlohmann::json parameters = nlohmann::json::object();
    for (const RunParameter& p : f15_run_parameters()) parameters[p.name] = {{"value", p.get(*f)}, {"unit", p.unit}};
    m["parameters"] = parameters;
  }
  return m;
}

}  // namespace andi::sim
