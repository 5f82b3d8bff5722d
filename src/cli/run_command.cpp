// `andi run <scenario>`: flies a closed-loop scenario, prints a summary, writes the CSV log.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "andi/core/text_file.hpp"
#include "andi/sim/adaptation_diagnosis.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/run_metadata.hpp"
#include "andi/sim/scenarios.hpp"
#include "cli/commands.hpp"
#include "cli/renamed_options.hpp"
#include "cli/validators.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

namespace andi::cli {
namespace {

struct RunArgs {
  std::string scenario;
  bool no_adaptation = false;
  bool no_rss = false;
  bool no_tvc = false;
  double duration_s = 0.0;
  int substeps = 0;
  std::uint64_t seed = 0;
  int log_every_frames = 1;
  std::string out;
  // Sensitivity options of dsn~sim1-lateral-margin~1; unset unless given.
  std::optional<double> damping_scale;
  std::optional<double> doublet_start_s;
  std::optional<double> doublet_deg_s;
  // Parameters by name (dsn~sweep-parameters~1) and the adaptation report (dsn~f15-adaptation-diagnosis~1).
  std::vector<std::string> set;
  std::string config;
  bool adaptation_report = false;
  std::optional<std::vector<double>> report_window;
};

bool f15_only_options_given(const RunArgs& a) {
  return a.no_rss || a.no_tvc || a.damping_scale || a.doublet_start_s || a.doublet_deg_s || !a.set.empty() ||
         !a.config.empty() || a.adaptation_report || a.report_window;
}

// The scenario's options with the command line's changes: the flags as the parameters of the
// run request (dsn~run-request~1) they stand for, then --set in order.
sim::ScenarioOptions options_of(const RunArgs& args) {
  const sim::Scenario& s = sim::scenario(args.scenario);
  const auto* f15 = std::get_if<sim::F15RunOptions>(&s.options);
  if (!f15 && f15_only_options_given(args)) {
    throw Error(
        "--no-rss, --no-tvc, --damping-scale, the doublet options, --set and the adaptation "
        "report apply to the F-15 scenarios, not to '" +
        args.scenario + "'");
  }
  if (f15 && (args.doublet_start_s || args.doublet_deg_s) && f15->scenario != sim::F15Case::sim1) {
    throw Error("--doublet-start-s and --doublet-rate-deg-s apply to sim1 and its variants, not to '" + args.scenario +
                "'");
  }
  sim::RunRequest request;
  request.scenario = args.scenario;
  if (args.duration_s > 0.0) request.duration_s = args.duration_s;
  request.log_every_frames = args.log_every_frames;
  request.config = args.config;
  auto& p = request.parameters;
  if (args.no_adaptation) p.emplace_back("adaptation", 0.0);
  if (args.no_rss) p.emplace_back("rss", 0.0);
  if (args.no_tvc) p.emplace_back("tvc", 0.0);
  if (args.substeps > 0) p.emplace_back("plant_substeps", args.substeps);
  if (args.seed > 0) p.emplace_back("seed", static_cast<double>(args.seed));
  if (args.damping_scale) p.emplace_back("truth.damping_scale", *args.damping_scale);
  if (args.doublet_start_s) p.emplace_back("sim1.doublet_start_s", *args.doublet_start_s);
  if (args.doublet_deg_s) p.emplace_back("sim1.doublet_rate_deg_s", *args.doublet_deg_s);
  for (const std::string& assignment : args.set) p.push_back(sim::parse_parameter_assignment(assignment));
  sim::ScenarioOptions options = sim::scenario_options(request);
  auto* f = std::get_if<sim::F15RunOptions>(&options);
  if (!f) return options;
  // A progress line on stderr, only once a run has taken more than a second of wall time.
  const auto start = std::chrono::steady_clock::now();
  f->on_progress = [start, shown = std::make_shared<bool>(false)](double t, double duration) {
    if (!*shown && std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
    *shown = true;
    std::cerr << "\r  " << static_cast<int>(t) << " / " << static_cast<int>(duration) << " s simulated" << std::flush;
    if (t >= duration) std::cerr << "\n";
  };
  return options;
}

// The run's record beside its log (dsn~run-log-metadata~1): sim1.csv -> sim1.json, any other
// name -> name.json.
std::string metadata_path(const std::string& out) {
  std::filesystem::path p(out);
  if (p.extension() == ".csv") return p.replace_extension(".json").string();
  return out + ".json";
}

// [impl->req~cli-run~1]
int run_scenario(const RunArgs& args) {
  if (args.adaptation_report) {
    const sim::ScenarioOptions options = options_of(args);
    const auto& f = std::get<sim::F15RunOptions>(options);
    // Default windows: sim2 after its transients, under the held command; sim1 the doublet's first half.
    std::vector<double> w =
        f.scenario == sim::F15Case::sim2 ? std::vector<double>{10.0, 20.0} : std::vector<double>{6.0, 8.0};
    if (args.report_window) w = *args.report_window;
    std::cout << sim::format_adaptation_diagnosis(sim::diagnose_adaptation(f, w[0], w[1]));
    return kExitOk;
  }
  const sim::ScenarioOptions options = options_of(args);
  const sim::ScenarioRun run = sim::run_scenario(options);
  std::cout << run.summary;
  const sim::Scenario& s = sim::scenario(args.scenario);
  const std::vector<sim::ChangedValue> changed = sim::changed_from_scenario(s, options);
  if (!changed.empty()) {
    std::cout << "  changed from the scenario's defaults (dsn~run-log-metadata~1):";
    for (const sim::ChangedValue& c : changed) {
      std::cout << " " << c.name << "=" << sim::shortest_number(c.value)
                << (c.unit == "1" || c.unit == "0/1" ? "" : " " + c.unit);
    }
    std::cout << "\n";
  }
  if (!args.out.empty()) {
    const std::string meta = metadata_path(args.out);
    write_text_files_atomically(
        {{args.out, run.log.to_csv()},
         {meta, sim::run_metadata(s, options, run.log, std::string("andi ") + ANDI_VERSION).dump(2) + "\n"}});
    std::cout << "log: " << args.out << " (" << run.log.rows() << " rows, " << run.log.columns().size()
              << " columns); what the run flew: " << meta << "\n";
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
      "run",
      "Fly a closed-loop scenario and print its summary; --out writes every signal as CSV (units in the\n"
      "column names). Example: andi run sim1 --out sim1.csv. Scenarios:" +
          names);
  sub->add_option("scenario", args->scenario, "Scenario name")->required()->check(CLI::IsMember(choices));
  sub->add_flag("--no-adaptation", args->no_adaptation,
                "Turn the NN off (nu_ad = 0, weights frozen; F-15: PCH off too)");
  sub->add_flag("--no-rss", args->no_rss, "F-15: fly the baseline (statically stable) centre of gravity, trimmed anew");
  sub->add_flag("--no-tvc", args->no_tvc, "F-15: no thrust vectoring (nozzles centred, S_p = S_alpha = S_beta = 0)");
  add_renamed_option(*sub, "--duration-s", "--duration", args->duration_s,
                     "Simulated time in s, 0.01 to 1000 (default: the scenario's: wing rock 40, sim1 30, sim2 20)",
                     [](CLI::Option* o) {
                       o->check(finite_in(sim::kMinRunDurationS, sim::kMaxRunDurationS, false, "[0.01, 1000] s",
                                          "at least one 10 ms frame; at most 1000 s, since the log keeps every "
                                          "frame's row in memory (100,000 rows, some 250 MB for the F-15)"));
                     });
  sub->add_option("--substeps", args->substeps,
                  "RK4 plant steps per 10 ms controller frame (default: wing rock 10, F-15 4)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--seed", args->seed, "Seed of the activation potentials and initial/ideal weights (default 1)")
      ->check(kPositiveNumber);
  sub->add_option("--damping-scale", args->damping_scale,
                  "F-15: scale of the truth's high-alpha roll and yaw damping increments (default 1; 0: the public "
                  "model's damping)")
      ->check(CLI::Range(0.0, 10.0));
  add_renamed_option(*sub, "--doublet-start-s", "--doublet-start", args->doublet_start_s,
                     "sim1: start of the p_s doublet in s (default 6)",
                     [](CLI::Option* o) { o->check(CLI::Range(0.0, 1000.0)); });
  add_renamed_option(*sub, "--doublet-rate-deg-s", "--doublet-rate", args->doublet_deg_s,
                     "sim1: amplitude of the p_s doublet in deg/s (default 5)",
                     [](CLI::Option* o) { o->check(CLI::Range(-90.0, 90.0)); });
  sub->add_option("--log-every", args->log_every_frames,
                  "F-15: log every N-th 10 ms frame (default 1); the controller and the plant still run every frame")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--set", args->set,
                  "F-15: set a parameter by name, NAME=VALUE, repeatable (andi sweep --list-parameters lists them "
                  "with units, defaults and ranges). Example: --set controller.roll_q=10")
      ->type_size(1)
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--config", args->config,
                  "F-15: a named configuration applied before --set: calibrated (the default) or first-choices "
                  "(the open choices before dsn~f15-calibration-protocol~1)");
  sub->add_flag(
      "--adaptation-report", args->adaptation_report,
      "F-15: print the adaptation diagnosis (shares of Delta, eq13's equilibrium and terms) instead of the summary");
  add_renamed_option(*sub, "--report-window-s", "--report-window", args->report_window,
                     "F-15: window of the adaptation report, START,END in s (default sim2 10,20; sim1 6,8)",
                     [](CLI::Option* o) {
                       o->delimiter(',')->expected(2)->check(
                           finite_in(0.0, sim::kMaxRunDurationS, false, "[0, 1000] s", "inside the run"));
                     });
  sub->add_option("--out", args->out,
                  "Write the run log to this CSV file, and beside it what the run flew (scenario, steps, every "
                  "parameter, the values changed from the scenario's defaults) as JSON: FILE.csv -> FILE.json, "
                  "another name -> NAME.json");
  sub->callback([args, &exit_code] { exit_code = run_scenario(*args); });
}

}  // namespace andi::cli
