// `andi run <scenario>`: flies a closed-loop scenario, prints a summary, writes the CSV log.
#include <iostream>
#include <memory>

#include "andi/core/text_file.hpp"
#include "andi/sim/scenarios.hpp"
#include "cli/commands.hpp"

namespace andi::cli {
namespace {

struct RunArgs {
  std::string scenario;
  bool no_adaptation = false;
  double duration_s = 0.0;
  int substeps = 0;
  std::uint64_t seed = 0;
  std::string out;
};

// [impl->req~cli-run~1]
int run_scenario(const RunArgs& args) {
  sim::WingRockRunOptions options = sim::scenario(args.scenario).options;
  if (args.no_adaptation) options.adaptation = false;
  if (args.duration_s > 0.0) options.duration_s = args.duration_s;
  if (args.substeps > 0) options.plant_substeps = args.substeps;
  if (args.seed > 0) options.seed = args.seed;
  const sim::WingRockRun run = sim::run_wing_rock(options);
  std::cout << sim::format_summary(options, run.summary);
  if (!args.out.empty()) {
    write_text_file_atomically(args.out, run.log.to_csv());
    std::cout << "log: " << args.out << " (" << run.log.rows() << " rows, " << run.log.columns().size()
              << " columns)\n";
  }
  return kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  std::string names;
  std::vector<std::string> choices;
  for (const auto& s : sim::scenarios()) {
    names += "\n  " + s.name + ": " + s.description;
    choices.push_back(s.name);
  }
  CLI::App* sub = app.add_subcommand(
      "run", "Fly a closed-loop scenario and print its summary; --out writes every signal as CSV (units in the\n"
             "column names). Scenarios:" + names);
  sub->add_option("scenario", args->scenario, "Scenario name")->required()->check(CLI::IsMember(choices));
  sub->add_flag("--no-adaptation", args->no_adaptation, "Turn the NN off (nu_ad = 0, weights frozen)");
  sub->add_option("--duration", args->duration_s, "Simulated time in s (default: the scenario's, 40)")
      ->check(kPositiveNumber);
  sub->add_option("--substeps", args->substeps, "RK4 plant steps per 10 ms controller frame (default 10)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--seed", args->seed, "Seed of the activation potentials and ideal weights (default 1)")
      ->check(kPositiveNumber);
  sub->add_option("--out", args->out, "Write the run log to this CSV file");
  sub->callback([args, &exit_code] { exit_code = run_scenario(*args); });
}

}  // namespace andi::cli
