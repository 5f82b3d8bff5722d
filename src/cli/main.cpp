// andi: the command line of the reference implementation. One subcommand per file.
#include <CLI/CLI.hpp>
#include <iostream>

#include "andi/core/error.hpp"
#include "andi/sim/scenarios.hpp"
#include "cli/commands.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "andi: reference implementation of Shin, Calise and Johnson, \"Adaptive Control of Advanced\n"
      "Fighter Aircraft in Nonlinear Flight Regimes\" (AIAA JGCD, 2008).\n"
      "Exit codes: 0 success, 1 findings (trace defects, trajectories outside tolerance), 2 bad usage or\nunusable input.",
      "andi"};
  app.set_version_flag("--version", std::string("andi ") + ANDI_VERSION);
  app.require_subcommand(1);

  int exit_code = andi::cli::kExitOk;
  andi::cli::add_trace_command(app, exit_code);
  andi::cli::add_list_command(app, exit_code);
  andi::cli::add_run_command(app, exit_code);
  andi::cli::add_golden_command(app, exit_code);
  andi::cli::add_compare_command(app, exit_code);
  andi::cli::add_bounds_command(app, exit_code);
  andi::cli::add_trim_command(app, exit_code);
  andi::cli::add_eval_command(app, exit_code);
  andi::cli::add_conform_command(app, exit_code);
  andi::cli::add_claims_command(app, exit_code);
  andi::cli::add_sweep_command(app, exit_code);
  andi::cli::add_report_command(app, exit_code);
  // andi plot flies the runs it needs unless --from names a folder of logs.
  andi::cli::add_plot_command(app, exit_code, [](const std::string& label) {
    return andi::sim::run_scenario(andi::sim::scenario(label).options).log.to_csv();
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? andi::cli::kExitOk : andi::cli::kExitUsage;
  } catch (const andi::Error& e) {
    std::cerr << "andi: error: " << e.what() << "\n";
    return andi::cli::kExitUsage;
  } catch (const std::exception& e) {  // filesystem and JSON errors of the input
    std::cerr << "andi: error: " << e.what() << "\n";
    return andi::cli::kExitUsage;
  }
  return exit_code;
}
