// `andi bounds <case>`: the Theorem 1 report (Markdown on the terminal, --json / --md files).
#include <iostream>
#include <memory>
#include <optional>

#include "andi/core/text_file.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/f15_bounds.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"

namespace andi::cli {
namespace {

struct BoundsArgs {
  sim::BoundsOptions options;
  std::string json;
  std::string md;
  double R = 0.0;  // used when --R is given
  sim::F15BoundsOptions f15;
};

// The F-15 cases (dsn~bounds-f15-constants~1) by name; the others are benchmark cases.
std::optional<sim::F15Case> f15_case(const std::string& name) {
  if (name == "sim1") return sim::F15Case::sim1;
  if (name == "sim2") return sim::F15Case::sim2;
  return std::nullopt;
}

// [impl->req~bounds-report~1]
int run_bounds(const BoundsArgs& args) {
  sim::F15BoundsOptions f15 = args.f15;
  const std::optional<sim::F15Case> c = f15_case(args.options.scenario);
  if (c) f15.scenario = *c;
  const sim::BoundsReport r = c ? sim::f15_bounds_report(f15) : sim::bounds_report(args.options);
  std::cout << r.markdown;
  if (!args.md.empty()) write_text_file_atomically(args.md, r.markdown);
  if (!args.json.empty()) write_text_file_atomically(args.json, r.json.dump(2) + "\n");
  return kExitOk;
}

}  // namespace

void add_bounds_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BoundsArgs>();
  CLI::App* sub = app.add_subcommand(
      "bounds", "Theorem 1 for a case with known ideal weights: every constant, condition and bound (printed,\n"
                "repaired, quadratic form), the worst cases over its sets by Ipopt beside their closed forms, and\n"
                "the error norms the simulation reaches; the design search; the checks of Assumptions 1-4, eq6, eq22.\n"
                "sim1, sim2: the F-15 channels, constants fitted to the run (dsn~bounds-f15-constants~1).");
  sub->add_option("case", args->options.scenario, "Case (default wingrock-exact-shl; sim1, sim2 for the F-15)");
  sub->add_option("--until", args->f15.until_s,
                  "F-15: last sample time (s) of the fit window (default: sim1 8 s, before its departure; sim2 all)")
      ->check(kFiniteNumber);
  sub->add_option("--ipopt-starts", args->f15.ipopt_starts,
                  "F-15: Ipopt starts for gamma1, alpha2 per channel (0: closed forms only; default 2)")
      ->check(CLI::Range(0, 100));
  CLI::Option* radius =
      sub->add_option("--R", args->R, "Radius R of eq39, at most 1e6 (default: from the domain D, dsn~eq39-radius~1)")
          ->check(finite_in(0.0, kMaxRadius, true, "(0, 1e6]",
                            "a radius > 0; R^2 lambda_max(M) of eq40 must stay far from overflow"));
  sub->add_option("--json", args->json, "Write the report as JSON");
  sub->add_option("--md", args->md, "Write the report as Markdown");
  sub->callback([args, radius, &exit_code] {
    if (radius->count() > 0) args->options.R = args->R;
    exit_code = run_bounds(*args);
  });
}

}  // namespace andi::cli
