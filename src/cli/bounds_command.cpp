// `andi bounds [scenario]`: the Theorem 1 report (Markdown on the terminal, --out-json / --out-md files).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "andi/core/text_file.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/f15_bounds.hpp"
#include "andi/sim/first_order_bounds.hpp"
#include "cli/commands.hpp"
#include "cli/renamed_options.hpp"
#include "cli/validators.hpp"

namespace andi::cli {
namespace {

struct BoundsArgs {
  sim::BoundsOptions options;
  std::string json;
  std::string md;
  double R = 0.0;  // used when --radius is given
  sim::F15BoundsOptions f15;
  sim::FirstOrderBoundsOptions first_order;
  std::string scan_csv;
  std::vector<double> scan_kappa{0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0, 1000.0};
  std::vector<double> scan_gamma{0.1, 1.0, 10.0};
};

constexpr const char* kFirstOrderCase = "first-order-exact-shl";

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
  sim::FirstOrderBoundsOptions first_order = args.first_order;
  if (args.options.R) first_order.R = *args.options.R;
  if (!args.scan_csv.empty()) {
    if (args.options.scenario != kFirstOrderCase)
      throw Error("--scan-csv is for the scenario first-order-exact-shl only");
    const std::vector<sim::GainScanCell> cells =
        sim::first_order_gain_scan(first_order, args.scan_kappa, args.scan_gamma);
    const std::string md = "# Theorem 1 and the direct bound over kappa and gamma (`dsn~thm1-gain-scan~1`)\n" +
                           sim::gain_scan_markdown(cells);
    std::cout << md;
    write_text_file_atomically(args.scan_csv, sim::gain_scan_csv(cells));
    if (!args.md.empty()) write_text_file_atomically(args.md, md);
    return kExitOk;
  }
  const sim::BoundsReport r = c                                          ? sim::f15_bounds_report(f15)
                              : args.options.scenario == kFirstOrderCase ? sim::first_order_bounds_report(first_order)
                                                                         : sim::bounds_report(args.options);
  std::cout << r.markdown;
  if (!args.md.empty()) write_text_file_atomically(args.md, r.markdown);
  if (!args.json.empty()) write_text_file_atomically(args.json, r.json.dump(2) + "\n");
  return kExitOk;
}

}  // namespace

void add_bounds_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BoundsArgs>();
  CLI::App* sub = app.add_subcommand(
      "bounds",
      "Theorem 1 for a scenario with known ideal weights: every constant, condition and bound (printed,\n"
      "repaired, quadratic form), the worst cases over its sets by Ipopt beside their closed forms, and\n"
      "the error norms the simulation reaches; the design search; the checks of Assumptions 1-4, eq6, eq22.\n"
      "sim1, sim2: the F-15 channels, constants fitted to the run (dsn~bounds-f15-constants~1).\n"
      "first-order-exact-shl: a scenario where Theorem 1's bound exists, beside the direct numerical bound\n"
      "(dsn~direct-ultimate-bound~1) and seeded runs that must stay inside (req~bounds-first-order~1).");
  sub->add_option("scenario", args->options.scenario,
                  "Scenario (default wingrock-exact-shl; sim1, sim2 for the F-15; first-order-exact-shl)");
  sim::FirstOrderBoundsOptions& fo = args->first_order;
  sub->add_option("--kappa", fo.design.kappa, "first-order-exact-shl: kappa_v = kappa_w of eq13 (default 1)")
      ->check(finite_in(0.0, 1e6, true, "(0, 1e6]", "a positive sigma-modification gain"));
  sub->add_option("--gamma", fo.design.gamma, "first-order-exact-shl: Gamma_v = Gamma_w = gamma I of eq13 (default 1)")
      ->check(finite_in(0.0, 1e6, true, "(0, 1e6]", "a positive adaptation gain"));
  sub->add_option("--runs", fo.trajectories, "first-order-exact-shl: seeded closed-loop runs (default 6)")
      ->check(CLI::Range(0, 1000));
  sub->add_option("--rays", fo.direct.rays, "first-order-exact-shl: seeded rays of the direct bound (default 600)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--scan-csv", args->scan_csv,
                  "first-order-exact-shl: scan kappa x gamma (dsn~thm1-gain-scan~1), write the cells as CSV (the\n"
                  "layout of andi sweep run, so andi sweep plot draws them) and print the tables");
  sub->add_option("--scan-kappa", args->scan_kappa, "Scan: kappa values (default 0.01,0.1,0.3,1,3,10,100,1000)")
      ->delimiter(',')
      ->check(finite_in(0.0, 1e6, true, "(0, 1e6]", "a positive sigma-modification gain"));
  sub->add_option("--scan-gamma", args->scan_gamma, "Scan: gamma values (default 0.1,1,10)")
      ->delimiter(',')
      ->check(finite_in(0.0, 1e6, true, "(0, 1e6]", "a positive adaptation gain"));
  add_renamed_option(*sub, "--until-s", "--until", args->f15.until_s,
                     "F-15: last sample time (s) of the fit window (default: sim1 8 s, before its departure; sim2 all)",
                     [](CLI::Option* o) { o->check(kFiniteNumber); });
  sub->add_option(
         "--ipopt-starts", args->f15.ipopt_starts,
         "F-15: Ipopt starts for gamma1, alpha2 per channel (0: closed forms only, no design search; default 2)")
      ->check(CLI::Range(0, 100));
  const RenamedOption radius =
      add_renamed_option(*sub, "--radius", "--R", args->R,
                         "Radius R of eq39 in the units of the state's norm, at most 1e6 (default: from the domain D, "
                         "dsn~eq39-radius~1)",
                         [](CLI::Option* o) {
                           o->check(finite_in(0.0, kMaxRadius, true, "(0, 1e6]",
                                              "a radius > 0; R^2 lambda_max(M) of eq40 must stay far from overflow"));
                         });
  add_renamed_option(*sub, "--out-json", "--json", args->json, "Write the report as JSON to this file");
  add_renamed_option(*sub, "--out-md", "--md", args->md, "Write the report as Markdown to this file");
  sub->callback([args, radius, &exit_code] {
    if (radius.count() > 0) args->options.R = args->R;
    exit_code = run_bounds(*args);
  });
}

}  // namespace andi::cli
