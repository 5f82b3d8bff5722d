// `andi golden check [case]` and `andi golden bless <case>`: golden-trajectory regression.
// golden/<case>.approved.csv is the approved log of the scenario <case>, golden/<case>.json its
// metadata (what produced it and the tolerances per column). Only `bless` rewrites them.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/golden_check.hpp"
#include "andi/sim/run_metadata.hpp"
#include "andi/sim/scenarios.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct GoldenArgs {
  std::string name;  // empty: every case that has a golden file
  std::string dir = "golden";
  int log_every_frames = 0;  // bless: 0 keeps the metadata's (1 for a new file)
  double check_until_s = 0.0;  // bless: 0 keeps the metadata's (none for a new file)
};

// The entries of a golden file's metadata that a person decides and bless keeps: the tubes, the
// log interval, the time up to which the case is checked and why, and what the case shows.
const std::vector<std::string>& approval_keys() {
  static const std::vector<std::string> keys{"tolerances", "log_every_frames", "check_until_s", "check_until_reason",
                                             "shows"};
  return keys;
}

// The default tolerances of a new golden file: the runs are deterministic, so the same build
// reproduces them bit for bit; the allowance covers a different compiler or libm (a few ulps per
// operation, grown by the closed loop): 1e-7 of each column's range plus 1e-12.
// [impl->dsn~golden-tolerances~1]
nlohmann::json default_tolerances() {
  return {{"comment", "|x - ref| <= atol + rtol * range(ref) per column"},
          {"default", {{"atol", 1e-12}, {"rtol", 1e-7}}}};
}

// The metadata of a golden file: what bless derives from the scenario, then the approval entries.
nlohmann::json metadata(const sim::Scenario& s, const sim::ScenarioOptions& options, const nlohmann::json& approval) {
  const sim::ScenarioSteps o = sim::scenario_steps(options);
  // The coverage tags of the golden run, one per spec item it checks end to end: the scenario's,
  // and the golden file's own choices when it makes them.
  std::vector<std::string> spec = s.spec;
  if (o.log_every_frames > 1) spec.push_back("dsn~golden-log-decimation~1");
  if (approval.contains("check_until_s")) spec.push_back("dsn~golden-check-until~1");
  std::string trace;
  const std::string open = std::string("[") + "itest->";  // split so the checker does not read it as a tag
  for (const auto& id : spec) trace += (trace.empty() ? "" : " ") + open + id + "]";
  const std::string log_every = o.log_every_frames > 1 ? " --log-every " + std::to_string(o.log_every_frames) : "";
  nlohmann::json m{{"case", s.name},
                   {"description", s.description},
                   {"command", "andi run " + s.name + log_every + " --out " + s.name + ".approved.csv"},
                   {"generated_by", std::string("andi ") + ANDI_VERSION},
                   {"frame_s", o.frame_s},
                   {"plant_substeps", o.plant_substeps},
                   {"duration_s", o.duration_s},
                   {"seed", o.seed},
                   {"configuration", sim::run_configuration(options)},
                   {"spec", spec},
                   {"trace", trace}};
  for (const auto& key : approval_keys()) {
    if (approval.contains(key)) m[key] = approval.at(key);
  }
  return m;
}

std::vector<const sim::Scenario*> selected(const GoldenArgs& args, bool need_file) {
  std::vector<const sim::Scenario*> out;
  if (!args.name.empty()) {
    out.push_back(&sim::scenario(args.name));
    return out;
  }
  for (const auto& s : sim::scenarios()) {
    if (!need_file || fs::exists(fs::path(args.dir) / (s.name + ".approved.csv"))) out.push_back(&s);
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
    const fs::path received_path = fs::path(args.dir) / (s->name + ".received.csv");
    if (!g.comparison.within()) {
      write_text_file_atomically(received_path, g.received_csv);
      std::cout << "  received log written to " << received_path.string() << "\n";
      ++outside;
    } else if (fs::exists(received_path)) {
      fs::remove(received_path);
    }
  }
  std::cout << "golden: " << cases.size() - static_cast<std::size_t>(outside) << " passed, " << outside << " failed\n";
  return outside == 0 ? kExitOk : kExitFindings;
}

// [impl->req~golden-files~1]
int bless(const GoldenArgs& args) {
  if (args.name.empty()) throw Error("golden bless needs a case name (one file at a time, on purpose)");
  const sim::Scenario& s = sim::scenario(args.name);
  const fs::path approved = fs::path(args.dir) / (s.name + ".approved.csv");
  const fs::path meta = fs::path(args.dir) / (s.name + ".json");
  const nlohmann::json old = fs::exists(meta) ? sim::read_golden_metadata(meta) : nlohmann::json::object();
  nlohmann::json approval = nlohmann::json::object();
  for (const auto& key : approval_keys()) {
    if (old.contains(key)) approval[key] = old.at(key);
  }
  if (!approval.contains("tolerances")) approval["tolerances"] = default_tolerances();
  if (args.log_every_frames > 0) approval["log_every_frames"] = args.log_every_frames;
  if (args.check_until_s > 0.0) approval["check_until_s"] = args.check_until_s;
  sim::ScenarioOptions options = s.options;
  sim::set_log_every_frames(options, approval.value("log_every_frames", 1));
  if (approval.contains("check_until_s") && approval["check_until_s"] > sim::scenario_steps(options).duration_s) {
    throw Error("golden bless " + s.name + ": check_until_s " + approval["check_until_s"].dump() +
                " s is after the end of the run");
  }
  const std::string log = sim::run_scenario(options).log.to_csv();
  const nlohmann::json m = metadata(s, options, approval);
  // What changed: the trajectory against the old file, over the whole run, within its tubes...
  if (fs::exists(approved)) {
    const oracle::Comparison c =
        oracle::compare(read_csv_log(approved.string()), oracle::parse_csv(log, "new run"),
                        oracle::parse_tolerances(m.at("tolerances").dump(), meta.string()));
    std::cout << "what changed:\n" << oracle::format_comparison(c, approved.string(), "new run");
  } else {
    std::cout << "new golden case " << s.name << "\n";
  }
  // ... and every metadata entry that is new or differs.
  for (const auto& [key, value] : m.items()) {
    if (!old.contains(key)) {
      if (!old.empty()) std::cout << "  metadata " << key << ": new, " << value.dump() << "\n";
    } else if (old.at(key) != value) {
      std::cout << "  metadata " << key << ": " << old.at(key).dump() << " -> " << value.dump() << "\n";
    }
  }
  // The log and its metadata as one set: both temporaries, then both renames (req~core-atomic-write~1).
  write_text_files_atomically({{approved, log}, {meta, m.dump(2) + "\n"}});
  std::cout << "blessed " << approved.string() << " (" << log.size() << " bytes) and " << meta.string() << "\n";
  return kExitOk;
}

}  // namespace

void add_golden_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GoldenArgs>();
  CLI::App* golden = app.add_subcommand("golden", "Golden-trajectory regression: check runs against golden/, or bless one.");
  golden->require_subcommand(1);
  CLI::App* check_cmd = golden->add_subcommand(
      "check", "Run each scenario that has a golden file (or the named one) and compare its log with the approved\n"
               "one, column by column within the file's tolerances; exit 1 if any is outside (a .received.csv is\n"
               "written beside it).");
  check_cmd->add_option("case", args->name, "Scenario (default: every golden file)");
  check_cmd->add_option("--golden-dir", args->dir, "Folder of the golden files (default: golden)");
  check_cmd->callback([args, &exit_code] { exit_code = check(*args); });
  CLI::App* bless_cmd = golden->add_subcommand(
      "bless", "Rewrite one golden file from a new run, printing what changed: the only way to change one. It keeps\n"
               "the metadata's tolerances, log interval, check_until_s and notes (what the case shows).");
  bless_cmd->add_option("case", args->name, "Scenario")->required();
  bless_cmd->add_option("--golden-dir", args->dir, "Folder of the golden files (default: golden)");
  bless_cmd->add_option("--log-every", args->log_every_frames,
                        "Log every N-th frame (F-15; default: the metadata's, 1 for a new file)")
      ->check(CLI::Range(1, 1000));
  bless_cmd->add_option("--check-until", args->check_until_s,
                        "Check the case only up to this time in s (default: the metadata's, the whole run for a new file)")
      ->check(kPositiveNumber);
  bless_cmd->callback([args, &exit_code] { exit_code = bless(*args); });
}

}  // namespace andi::cli
