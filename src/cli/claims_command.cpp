// `andi claims`: flies the F-15 runs and measures every claim of Section VI.B on them
// (dsn~sim-claims-table~1); prints the markdown table, or JSON, or checks / rewrites the table
// block of a README.
#include <iostream>
#include <memory>
#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/sim/claims.hpp"
#include "andi/sim/parameters.hpp"
#include "cli/commands.hpp"

namespace andi::cli {
namespace {

struct ClaimsArgs {
  bool json = false;
  std::string check;
  std::string update;
};

// [impl->req~sim-claims~1]
// [impl->dsn~sim-claims-table~1]
int run_claims(const ClaimsArgs& args) {
  // Read the file first, so a missing one is refused before a minute of flying.
  const std::string target = !args.check.empty() ? args.check : args.update;
  const std::string text = target.empty() ? std::string() : read_text_file(target);
  if (!target.empty()) sim::claims_block(text);  // throws when the markers are missing
  // Both configurations of dsn~f15-calibration-protocol~1: the first choices, then the calibrated defaults.
  const sim::ClaimLogs first_runs = sim::fly_claim_runs(
      [](const std::string& label) { std::cerr << "andi claims: flying " << label << " (first choices)\n"; },
      [](sim::F15RunOptions& o) { sim::apply_named_configuration(o, "first-choices"); });
  const sim::ClaimLogs runs =
      sim::fly_claim_runs([](const std::string& label) { std::cerr << "andi claims: flying " << label << "\n"; });
  const std::vector<sim::ClaimResult> first = sim::evaluate_claims(first_runs), claims = sim::evaluate_claims(runs);
  if (args.json) {
    std::cout
        << nlohmann::json{{"first-choices", sim::claims_json(first)}, {"calibrated", sim::claims_json(claims)}}.dump(2)
        << "\n";
    return kExitOk;
  }
  const std::string table = sim::claims_comparison_markdown(first, claims);
  if (!args.check.empty()) {
    if (sim::claims_block(text) == table) {
      std::cout << "claims: the table in " << args.check << " is current\n";
      return kExitOk;
    }
    std::cout << "claims: the table in " << args.check << " differs from `andi claims`; regenerate it with\n"
              << "  build/release/andi claims --update " << args.check << "\n--- andi claims:\n"
              << table;
    return kExitFindings;
  }
  if (!args.update.empty()) {
    write_text_file_atomically(args.update, sim::replace_claims_block(text, table));
    std::cout << "claims: table written to " << args.update << "\n";
    return kExitOk;
  }
  std::cout << table;
  return kExitOk;
}

}  // namespace

void add_claims_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ClaimsArgs>();
  CLI::App* sub = app.add_subcommand(
      "claims",
      "Fly sim1, sim1-no-adaptation, sim1-no-rss, sim1-no-tvc, sim2, sim2-no-adaptation and measure each claim of\n"
      "Section VI.B on them: a markdown table of the paper's words and figure, our measurement (deg, deg/s,\n"
      "s, rad/s^2), and a verdict by a criterion fixed in advance, for the first choices and the calibrated\n"
      "defaults side by side (dsn~f15-calibration-protocol~1). Example: andi claims --update README.md");
  auto* json = sub->add_flag("--json", args->json, "Print the claims as JSON (every measured value by name)");
  auto* check = sub->add_option("--check", args->check,
                                "Exit 1 when the table between the claims markers of this file differs from ours");
  sub->add_option("--update", args->update, "Rewrite the table between the claims markers of this file")
      ->excludes(check)
      ->excludes(json);
  check->excludes(json);
  sub->callback([args, &exit_code] { exit_code = run_claims(*args); });
}

}  // namespace andi::cli
