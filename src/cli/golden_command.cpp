// `andi golden check [scenario]` and `andi golden bless <scenario>`: golden-trajectory regression.
// golden/<case>.approved.csv is the approved log of the scenario <case>, golden/<case>.json its
// metadata (what produced it and the tolerances per column). Only `bless` rewrites them. What the
// commands do with the files is oracle/golden.hpp's; this file parses the options and prints.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "andi/core/error.hpp"
#include "andi/oracle/golden.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/golden_check.hpp"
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

namespace fs = std::filesystem;

struct GoldenArgs {
  std::string name;  // empty: every scenario that has a golden file
  std::string dir = "golden";
  int log_every_frames = 0;    // bless: 0 keeps the metadata's (1 for a new file)
  double check_until_s = 0.0;  // bless: 0 keeps the metadata's (none for a new file)
};

// What bless derives from the scenario for the metadata of its golden file.
oracle::GoldenRunFacts run_facts(const sim::Scenario& s, const sim::ScenarioOptions& options) {
  const sim::ScenarioSteps o = sim::scenario_steps(options);
  return {.case_name = s.name,
          .description = s.description,
          .generated_by = std::string("andi ") + ANDI_VERSION,
          .frame_s = o.frame_s,
          .plant_substeps = o.plant_substeps,
          .duration_s = o.duration_s,
          .seed = o.seed,
          .log_every_frames = o.log_every_frames,
          .configuration = sim::run_configuration(options),
          .spec = s.spec};
}

std::vector<const sim::Scenario*> selected(const GoldenArgs& args, bool need_file) {
  std::vector<const sim::Scenario*> out;
  if (!args.name.empty()) {
    out.push_back(&sim::scenario(args.name));
    return out;
  }
  for (const auto& s : sim::scenarios()) {
    if (!need_file || fs::exists(oracle::golden_case_paths(args.dir, s.name).approved)) out.push_back(&s);
  }
  return out;
}

// [impl->req~golden-files~1]
int check(const GoldenArgs& args) {
  const auto cases = selected(args, true);
  if (cases.empty()) throw Error("no golden files in '" + args.dir + "'");
  int outside = 0;
  for (const sim::Scenario* s : cases) {
    const sim::GoldenCheck g = sim::check_golden_case(*s, args.dir);
    std::cout << g.report();
    const oracle::GoldenCasePaths paths = oracle::golden_case_paths(args.dir, s->name);
    if (oracle::settle_received_log(paths, g.comparison.within(), g.received_csv)) {
      std::cout << "  received log written to " << paths.received.string() << "\n";
      ++outside;
    }
  }
  std::cout << "golden: " << cases.size() - static_cast<std::size_t>(outside) << " passed, " << outside << " failed\n";
  return outside == 0 ? kExitOk : kExitFindings;
}

// [impl->req~golden-files~1]
int bless(const GoldenArgs& args) {
  if (args.name.empty()) throw Error("golden bless needs a scenario name (one file at a time, on purpose)");
  const sim::Scenario& s = sim::scenario(args.name);
  const oracle::GoldenCasePaths paths = oracle::golden_case_paths(args.dir, s.name);
  const nlohmann::json old =
      fs::exists(paths.metadata) ? sim::read_golden_metadata(paths.metadata) : nlohmann::json::object();
  const nlohmann::json approval = oracle::golden_approval(old, {args.log_every_frames, args.check_until_s});
  sim::ScenarioOptions options = s.options;
  sim::set_log_every_frames(options, approval.value("log_every_frames", 1));
  oracle::require_check_until_within_run(approval, s.name, sim::scenario_steps(options).duration_s);
  const std::string log = sim::run_scenario(options).log.to_csv();
  const nlohmann::json m = oracle::golden_metadata(run_facts(s, options), approval);
  // What changed: the trajectory against the old file, over the whole run, within its tubes, and
  // every metadata entry that is new or differs.
  if (const auto c = oracle::compare_with_approved(paths, log, m)) {
    std::cout << "what changed:\n" << oracle::format_comparison(*c, paths.approved.string(), "new run");
  } else {
    std::cout << "new golden case " << s.name << "\n";
  }
  std::cout << oracle::golden_metadata_changes(old, m);
  oracle::write_golden_case(paths, log, m);
  std::cout << "blessed " << paths.approved.string() << " (" << log.size() << " bytes) and " << paths.metadata.string()
            << "\n";
  return kExitOk;
}

}  // namespace

void add_golden_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GoldenArgs>();
  CLI::App* golden =
      app.add_subcommand("golden", "Golden-trajectory regression: check runs against golden/, or bless one.");
  golden->require_subcommand(1);
  CLI::App* check_cmd = golden->add_subcommand(
      "check",
      "Run each scenario that has a golden file (or the named one) and compare its log with the approved\n"
      "one, column by column within the file's tolerances; exit 1 if any is outside (a .received.csv is\n"
      "written beside it).");
  check_cmd->add_option("scenario", args->name, "Scenario (default: every one that has a golden file)");
  check_cmd->add_option("--golden-dir", args->dir, "Folder of the golden files (default: golden)");
  check_cmd->callback([args, &exit_code] { exit_code = check(*args); });
  CLI::App* bless_cmd = golden->add_subcommand(
      "bless",
      "Rewrite one golden file from a new run, printing what changed: the only way to change one. It keeps\n"
      "the metadata's tolerances, log interval, check_until_s and notes (what the case shows).");
  bless_cmd->add_option("scenario", args->name, "Scenario")->required();
  bless_cmd->add_option("--golden-dir", args->dir, "Folder of the golden files (default: golden)");
  bless_cmd
      ->add_option("--log-every", args->log_every_frames,
                   "Log every N-th frame (F-15; default: the metadata's, 1 for a new file)")
      ->check(CLI::Range(1, 1000));
  add_renamed_option(*bless_cmd, "--check-until-s", "--check-until", args->check_until_s,
                     "Check the scenario only up to this time in s (default: the metadata's, the whole run for a new "
                     "file)",
                     [](CLI::Option* o) { o->check(kPositiveNumber); });
  bless_cmd->callback([args, &exit_code] { exit_code = bless(*args); });
}

}  // namespace andi::cli
