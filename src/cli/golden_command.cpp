// `andi golden check [case]` and `andi golden bless <case>`: golden-trajectory regression.
// golden/<case>.approved.csv is the approved log of the scenario <case>, golden/<case>.json its
// metadata (what produced it and the tolerances per column). Only `bless` rewrites them.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "andi/core/error.hpp"
#include "andi/core/json_text.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/scenarios.hpp"
#include "cli/commands.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct GoldenArgs {
  std::string name;  // empty: every case that has a golden file
  std::string dir = "golden";
};

// The default tolerances of a new golden file: the runs are deterministic, so the same build
// reproduces them bit for bit; the allowance covers a different compiler or libm (a few ulps per
// operation, grown by the closed loop): 1e-7 of each column's range plus 1e-12.
// [impl->dsn~golden-tolerances~1]
nlohmann::json default_tolerances() {
  return {{"comment", "|x - ref| <= atol + rtol * range(ref) per column"},
          {"default", {{"atol", 1e-12}, {"rtol", 1e-7}}}};
}

nlohmann::json metadata(const sim::Scenario& s, const nlohmann::json& tolerances) {
  const sim::ScenarioSteps o = sim::scenario_steps(s.options);
  // The coverage tags of the golden run, one per spec item it checks end to end.
  std::string trace;
  const std::string open = std::string("[") + "itest->";  // split so the checker does not read it as a tag
  for (const auto& id : o.spec) trace += (trace.empty() ? "" : " ") + open + id + "]";
  return {{"case", s.name},
          {"description", s.description},
          {"command", "andi run " + s.name + " --out " + s.name + ".approved.csv"},
          {"generated_by", std::string("andi ") + ANDI_VERSION},
          {"frame_s", o.frame_s},
          {"plant_substeps", o.plant_substeps},
          {"duration_s", o.duration_s},
          {"seed", o.seed},
          {"spec", o.spec},
          {"trace", trace},
          {"tolerances", tolerances}};
}

// A golden case's metadata; malformed JSON or a missing "tolerances" entry is an andi::Error
// naming the file (req~robust-bad-input~1).
// [impl->req~robust-bad-input~1]
nlohmann::json read_metadata(const fs::path& meta) {
  const nlohmann::json m = parse_json(read_text_file(meta), "golden metadata '" + meta.string() + "'");
  if (!m.is_object() || !m.contains("tolerances")) {
    throw Error("golden metadata '" + meta.string() + "': no \"tolerances\" entry");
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
    const fs::path approved = fs::path(args.dir) / (s->name + ".approved.csv");
    const fs::path meta = fs::path(args.dir) / (s->name + ".json");
    const nlohmann::json m = read_metadata(meta);
    const oracle::Tolerances tol = oracle::parse_tolerances(m.at("tolerances").dump(), meta.string());
    const std::string received = sim::run_scenario(s->options).log.to_csv();
    const oracle::Comparison c = oracle::compare(read_csv_log(approved.string()),
                                                 oracle::parse_csv(received, "run " + s->name), tol);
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
  nlohmann::json tolerances = default_tolerances();
  if (fs::exists(meta)) tolerances = read_metadata(meta).at("tolerances");
  const std::string log = sim::run_scenario(s.options).log.to_csv();
  if (fs::exists(approved)) {
    const oracle::Comparison c =
        oracle::compare(read_csv_log(approved.string()), oracle::parse_csv(log, "new run"),
                        oracle::parse_tolerances(tolerances.dump(), meta.string()));
    std::cout << "what changed:\n" << oracle::format_comparison(c, approved.string(), "new run");
  }
  // The log and its metadata as one set: both temporaries, then both renames (req~core-atomic-write~1).
  const std::string meta_text = metadata(s, tolerances).dump(2) + "\n";
  write_text_files_atomically({{approved, log}, {meta, meta_text}});
  std::cout << "blessed " << approved.string() << " and " << meta.string() << "\n";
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
      "bless", "Rewrite one golden file from a new run, printing what changed: the only way to change one.");
  bless_cmd->add_option("case", args->name, "Scenario")->required();
  bless_cmd->add_option("--golden-dir", args->dir, "Folder of the golden files (default: golden)");
  bless_cmd->callback([args, &exit_code] { exit_code = bless(*args); });
}

}  // namespace andi::cli
