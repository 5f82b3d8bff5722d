// `andi trim`: trims the F-15 truth and prints the trim point with units, the residuals and the
// short-period figures.
#include <iostream>
#include <memory>

#include "andi/aircraft/f15_trim.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"

namespace andi::cli {
namespace {

struct TrimArgs {
  bool no_rss = false;
  bool no_unsteady = false;
  double mach = 0.32;
  double altitude_m = 5000.0;
};

// [impl->req~cli-trim~1]
int run_trim(const TrimArgs& args) {
  using namespace aircraft::f15;
  PlantConfig config;
  if (args.no_rss) config.cg_mac_fraction = baseline_cg_mac_fraction;
  config.aero.unsteady_pitch = !args.no_unsteady;
  TrimCondition condition;
  condition.mach = args.mach;
  condition.geometric_altitude_m = args.altitude_m;
  const TrimPoint trim = trim_wings_level(config, condition);  // a TrimError reaches main: exit 2
  std::cout << format_trim_report(trim, linearised_short_period(trim));
  return kExitOk;
}

}  // namespace

void add_trim_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TrimArgs>();
  CLI::App* sub = app.add_subcommand(
      "trim",
      "Trim the simulated F-15 ACTIVE (the truth) in straight, wings-level flight and print alpha (deg),\n"
      "stabilator (deg), thrust (N), V (m/s), the residuals of the equations and the short period.\n"
      "Default: the paper's Mach 0.32 at 5000 m (geometric), RSS CG, unsteady pitch term on.\n"
      "A condition that cannot be trimmed is an error naming the residuals (exit 2).");
  sub->add_flag("--no-rss", args->no_rss, "CG at the data's reference, 25.65 % MAC, instead of the RSS CG");
  sub->add_flag("--no-unsteady", args->no_unsteady, "Remove the unsteady pitch term of eq47-eq48");
  sub->add_option("--mach", args->mach, "Mach number, at most 1 (default 0.32)")
      ->check(finite_in(0.0, kMaxTrimMach, true, "(0, 1]",
                        "the aerodynamic model has no Mach terms (one fit condition, Mach 0.6), nothing above Mach 1"));
  sub->add_option("--altitude-m", args->altitude_m, "Geometric altitude in m, 0 to 20000 (default 5000)")
      ->check(kFiniteNumber)
      ->check(CLI::Range(0.0, 20000.0));
  sub->callback([args, &exit_code] { exit_code = run_trim(*args); });
}

}  // namespace andi::cli
