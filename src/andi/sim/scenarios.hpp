#pragma once
// The named scenarios of `andi run` and of the golden files: each name fixes every option of
// a run, so that a name is a complete, reproducible description. Two kinds: the wing-rock
// benchmark (Section IV) and the F-15 cases of Section VI.
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "andi/sim/csv_log.hpp"
#include "andi/sim/f15_run.hpp"
#include "andi/sim/wing_rock_run.hpp"

namespace andi::sim {

using ScenarioOptions = std::variant<WingRockRunOptions, F15RunOptions>;

struct Scenario {
  std::string name;
  std::string description;
  ScenarioOptions options;
  // The spec items the scenario's golden run exercises end to end (its itest tags).
  std::vector<std::string> spec;
};

// wingrock, wingrock-no-adaptation, wingrock-exact-shl, wingrock-exact-shl-no-adaptation,
// trim, sim1, sim1-no-adaptation, sim1-no-rss, sim1-no-adaptation-no-rss, sim1-no-tvc, sim2,
// sim2-no-adaptation.
const std::vector<Scenario>& scenarios();

// Throws andi::Error naming the known scenarios when `name` is not one of them.
const Scenario& scenario(const std::string& name);

// The wing-rock options of a scenario; throws andi::Error naming the scenario when it is an
// F-15 case (for the tools that exist for the benchmark only).
const WingRockRunOptions& wing_rock_options(const Scenario& s);

// A run as a caller asks for it (dsn~run-request~1): a scenario by name and what changes in it.
// `andi run` and the Python module's andi.run both fly scenario_options(request).
// The shortest run is one frame. The longest, in s: the log keeps one row per 10 ms frame in
// memory until it is written, so 1000 s is 100,000 rows; at the F-15's 74 columns that is 60 MB
// of doubles (up to twice that while the vector grows) and about 150 MB of CSV text (17
// significant digits), some 250 MB at the peak, 25 times the paper's longest run (40 s).
inline constexpr double kMinRunDurationS = 0.01;
inline constexpr double kMaxRunDurationS = 1000.0;
struct RunRequest {
  std::string scenario;
  std::optional<double> duration_s;  // s, in [kMinRunDurationS, kMaxRunDurationS]; unset: the scenario's
  int log_every_frames = 1;          // above 1 for the F-15 scenarios only
  std::string config;                // F-15: a named configuration, applied before `parameters`
  // By the names of f15_run_parameters(), applied in order; a wing-rock scenario takes three of
  // them: adaptation, seed and plant_substeps.
  std::vector<std::pair<std::string, double>> parameters;
};
// The scenario's options with the request's changes; throws andi::Error naming the scenario and
// the option for an unknown scenario or parameter, a value out of its range, or an option the
// scenario's kind does not take.
ScenarioOptions scenario_options(const RunRequest& request);

// What a run gives: its log and the summary the terminal shows.
struct ScenarioRun {
  CsvLog log;
  std::string summary;
};
ScenarioRun run_scenario(const ScenarioOptions& options);

// Logs every n-th frame (dsn~golden-log-decimation~1); throws andi::Error for n < 1 and for
// n > 1 on a wing-rock scenario, whose runner logs every frame.
void set_log_every_frames(ScenarioOptions& options, int n);
// Sets the simulated time (s, > 0).
void set_duration(ScenarioOptions& options, double duration_s);

// The numbers a golden file's metadata records for a scenario.
struct ScenarioSteps {
  double frame_s = 0.0;
  int plant_substeps = 0;
  double duration_s = 0.0;
  std::uint64_t seed = 0;
  int log_every_frames = 1;
};
ScenarioSteps scenario_steps(const ScenarioOptions& options);

}  // namespace andi::sim
