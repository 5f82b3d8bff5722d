// `andi compare REF.csv OTHER.csv [--tolerances FILE] [--map FILE]`: the golden comparison for
// any two logs, OTHER's column names optionally mapped onto ours; the report reads in the order
// of a control frame and names the first stage that departs.
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/oracle/golden.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "cli/commands.hpp"

namespace andi::cli {

oracle::Table read_csv_log(const std::string& path) { return oracle::parse_csv(read_text_file(path), path); }

namespace {

struct CompareArgs {
  std::string ref;
  std::string other;
  std::string tolerances;
  std::string map;
};

// [impl->req~cli-compare~1]
// [impl->req~compare-column-map~1]
int run_compare(const CompareArgs& args) {
  const oracle::Table ref = read_csv_log(args.ref);
  oracle::Table other = read_csv_log(args.other);
  if (!args.map.empty())
    oracle::rename_columns(other, oracle::parse_column_map(read_text_file(args.map), args.map), args.map);
  oracle::Tolerances tol;
  std::string applied;
  if (!args.tolerances.empty()) {
    tol = oracle::parse_tolerances(read_text_file(args.tolerances), args.tolerances);
    applied = "from " + args.tolerances + " (--tolerances)";
  } else {
    oracle::AppliedTolerances d = oracle::default_compare_tolerances(args.ref);
    tol = std::move(d.tolerances);
    applied = d.applied + (d.golden ? " (--tolerances FILE to use others)" : "");
  }
  const oracle::Comparison c = oracle::compare(ref, other, tol);
  std::cout << "tolerances: " << applied << "\n";
  std::cout << oracle::format_comparison(c, args.ref, args.other);
  return c.within() ? kExitOk : kExitFindings;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub =
      app.add_subcommand("compare",
                         "Compare a log with a reference: same columns and grid, then per column |x - ref| <= atol +\n"
                         "rtol * range(ref). Exit 0 within tolerance, 1 outside, 2 unusable input.");
  sub->add_option("ref", args->ref, "Reference CSV")->required();
  sub->add_option("other", args->other, "CSV to check")->required();
  sub->add_option("--tolerances", args->tolerances,
                  "JSON {\"default\": {\"atol\": a, \"rtol\": r}, \"columns\": {name: {...}}} (default: for a golden\n"
                  "file golden/<case>.approved.csv the case's own from golden/<case>.json, else exact); the\n"
                  "report's first line says which were applied");
  sub->add_option("--map", args->map, "JSON {\"their column\": \"our column\", ...}: renames OTHER's columns first");
  sub->callback([args, &exit_code] { exit_code = run_compare(*args); });
}

}  // namespace andi::cli
