#pragma once
// The subcommands of `andi`, one file each. Each registers itself on the app and stores its
// result in `exit_code` when it runs.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "andi/oracle/trajectory_compare.hpp"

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
// The CSV log of a run by its scenario label (sim1, sim1-no-adaptation, ...); empty when the
// runs cannot be flown in this build, and `andi plot` then needs --from.
using RunLogSource = std::function<std::string(const std::string& label)>;
void add_plot_command(CLI::App& app, int& exit_code, RunLogSource run_log_csv = {});

// CLI11's Range and PositiveNumber let "nan" through (every comparison with NaN is false), and
// PositiveNumber's message prints DBL_MAX in full, so options that take a real number use these
// (dsn~cli-finite-options~1): finite, and for kPositiveNumber also > 0.
// [impl->dsn~cli-finite-options~1]
inline const CLI::Validator kFiniteNumber(
    [](std::string& input) {
      double value = 0.0;
      if (CLI::detail::lexical_cast(input, value) && std::isfinite(value)) return std::string();
      return "Value " + input + " is not a finite number";
    },
    "FINITE", "FINITE");
inline const CLI::Validator kPositiveNumber(
    [](std::string& input) {
      double value = 0.0;
      if (CLI::detail::lexical_cast(input, value) && std::isfinite(value) && value > 0.0) return std::string();
      return "Value " + input + " is not a finite number > 0";
    },
    "POSITIVE", "POSITIVE");

// A run log read for a comparison: parse_csv of the file (oracle::compare then refuses one without
// data rows, dsn~cli-log-needs-rows~1). Throws IoError or oracle::CsvFormatError naming the file.
oracle::Table read_csv_log(const std::string& path);

}  // namespace andi::cli
