// `andi golden check [case]` and `andi golden bless <case>`: golden-trajectory regression.
// golden/<case>.approved.csv is the approved log of the scenario <case>, golden/<case>.json its
// metadata (what produced it and the tolerances per column). Only `bless` rewrites them.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "andi/core/error.hpp"
#include "andi/core/json_text.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/trajectory_compare.hpp"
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

// A golden case's metadata; malformed JSON, a missing "tolerances" entry or an unusable
// log_every_frames / check_until_s is an andi::Error naming the file (req~robust-bad-input~1).
// [impl->req~robust-bad-input~1]
nlohmann::json read_metadata(const fs::path& meta) {
  const nlohmann::json m = parse_json(read_text_file(meta), "golden metadata '" + meta.string() + "'");
  if (!m.is_object() || !m.contains("tolerances")) {
    throw Error("golden metadata '" + meta.string() + "': no \"tolerances\" entry");
  }
  if (m.contains("log_every_frames") && !(m["log_every_frames"].is_number_integer() && m["log_every_frames"] >= 1)) {
    throw Error("golden metadata '" + meta.string() + "': \"log_every_frames\" must be an integer >= 1, not " +
                m["log_every_frames"].dump());
  }
  if (m.contains("check_until_s") && !(m["check_until_s"].is_number() && m["check_until_s"] > 0)) {
    throw Error("golden metadata '" + meta.string() + "': \"check_until_s\" must be a number > 0, not " +
                m["check_until_s"].dump());
  }
  return m;
}

// The rows of `table` up to time t_max (its first column), to the grid's comparison allowance.
oracle::Table rows_until(oracle::Table table, double t_max) {
  const auto& t = table.data.front();
  std::size_t n = 0;
  while (n < t.size() && t[n] <= t_max + 1e-9 * (1.0 + std::abs(t_max))) ++n;
  for (auto& column : table.data) column.resize(n);
  return table;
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
// [impl->dsn~golden-check-until~1]
int check(const GoldenArgs& args) {
  const auto cases = selected(args, true);
  if (cases.empty()) throw Error("no golden files in '" + args.dir + "'");
  int outside = 0;
  for (const sim::Scenario* s : cases) {
    const fs::path approved = fs::path(args.dir) / (s->name + ".approved.csv");
    const fs::path meta = fs::path(args.dir) / (s->name + ".json");
    const nlohmann::json m = read_metadata(meta);
    const oracle::Tolerances tol = oracle::parse_tolerances(m.at("tolerances").dump(), meta.string());
    sim::ScenarioOptions options = s->options;
    sim::set_log_every_frames(options, m.value("log_every_frames", 1));
    oracle::Table reference = read_csv_log(approved.string());
    // A case checked only up to check_until_s is flown only that far (the run is causal: its rows
    // up to there are those of the full run).
    if (m.contains("check_until_s")) {
      const double until = m["check_until_s"].get<double>();
      sim::set_duration(options, until);
      std::cout << s->name << ": checked up to t = " << until << " s of " << reference.data.front().back()
                << " s (check_until_s: " << m.value("check_until_reason", std::string("no reason given")) << ")\n";
      reference = rows_until(std::move(reference), until);
    }
    const std::string received = sim::run_scenario(options).log.to_csv();
    const oracle::Comparison c = oracle::compare(reference, oracle::parse_csv(received, "run " + s->name), tol);
    std::cout << oracle::format_comparison(c, approved.string(), "run " + s->name);
    const fs::path received_path = fs::path(args.dir) / (s->name + ".received.csv");
    if (!c.within()) {
      write_text_file_atomically(received_path, received);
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
  const nlohmann::json old = fs::exists(meta) ? read_metadata(meta) : nlohmann::json::object();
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
