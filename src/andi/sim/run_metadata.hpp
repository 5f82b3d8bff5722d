#pragma once
// What a run flew, as the record written beside its log (dsn~run-log-metadata~1): the scenario,
// the steps, the configuration, every F-15 parameter by name, and every value that differs from
// the scenario's default. `andi run --out` writes it; the golden files' metadata uses its
// configuration.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "andi/sim/csv_log.hpp"
#include "andi/sim/scenarios.hpp"

namespace andi::sim {

// One value of a run that differs from its scenario's default.
struct ChangedValue {
  std::string name;  // a parameter of dsn~sweep-parameters~1, or duration_s, plant_substeps, seed,
                     // log_every_frames, adaptation
  std::string unit;
  double value = 0.0;
  double scenario_default = 0.0;
};

// Every value of `options` that differs from `s`'s options, in a fixed order: the steps
// (duration_s, log_every_frames), then for the wing rock adaptation, plant_substeps and seed, for
// the F-15 every entry of f15_run_parameters() (which holds those three).
std::vector<ChangedValue> changed_from_scenario(const Scenario& s, const ScenarioOptions& options);

// What a case flies: the wing rock's adaptation; the F-15's commands, adaptation, RSS CG, TVC.
nlohmann::json run_configuration(const ScenarioOptions& options);

// The record of one run of scenario `s` with `options` and its log `log`; `generated_by` names the
// program and its version. No time stamp, host or file name: the same run gives the same bytes.
nlohmann::json run_metadata(const Scenario& s, const ScenarioOptions& options, const CsvLog& log,
                            const std::string& generated_by);

}  // namespace andi::sim
