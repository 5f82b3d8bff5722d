#pragma once
// The subcommands of `andi`, one file each. Each registers itself on the app and stores its
// result in `exit_code` when it runs. CLI11 is only declared here: the files that configure an
// app include <CLI/CLI.hpp>, and the validators of real-number options are in cli/validators.hpp.
#include <functional>
#include <string>

#include "andi/oracle/trajectory_compare.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace andi::cli {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFindings = 1;  // the command ran and found defects or differences
inline constexpr int kExitUsage = 2;     // bad arguments, unreadable or unusable input

void add_trace_command(CLI::App& app, int& exit_code);
void add_list_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_golden_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_bounds_command(CLI::App& app, int& exit_code);
void add_trim_command(CLI::App& app, int& exit_code);
void add_eval_command(CLI::App& app, int& exit_code);
void add_conform_command(CLI::App& app, int& exit_code);
void add_claims_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
// The CSV log of a run by its scenario label (sim1, sim1-no-adaptation, ...); empty when the
// runs cannot be flown in this build, and `andi plot` then needs --from.
using RunLogSource = std::function<std::string(const std::string& label)>;
void add_plot_command(CLI::App& app, int& exit_code, RunLogSource run_log_csv = {});

// The largest radius `andi bounds --radius` takes: R enters as R^2 lambda_max(M) (eq40); 1e6 keeps that
// far from a double's overflow for any M with lambda_max below 1e290, and a ball of radius 1e6 in
// rad and rad/s is far beyond any flight state (R = 1e300 gave alpha = inf).
inline constexpr double kMaxRadius = 1e6;
// The largest Mach number of `andi trim`: the aerodynamic model has no Mach terms (one fit
// condition, Mach 0.6; dsn~aero-scope~1), so above Mach 1, where every
// coefficient changes with the shocks, it describes nothing.
inline constexpr double kMaxTrimMach = 1.0;

// A run log read for a comparison: parse_csv of the file (oracle::compare then refuses one without
// data rows, dsn~cli-log-needs-rows~1). Throws IoError or oracle::CsvFormatError naming the file.
oracle::Table read_csv_log(const std::string& path);

}  // namespace andi::cli
