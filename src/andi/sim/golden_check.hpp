#pragma once
// The check of one golden case (req~golden-files~1): the scenario flown again and its log compared
// with golden/<case>.approved.csv within the tolerances of golden/<case>.json. Used by
// `andi golden check` and `andi report`; only `andi golden bless` rewrites a golden file.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/scenarios.hpp"

namespace andi::sim {

// A golden case's metadata; malformed JSON, a missing "tolerances" entry or an unusable
// log_every_frames / check_until_s is an andi::Error naming the file (req~robust-bad-input~1).
nlohmann::json read_golden_metadata(const std::filesystem::path& meta);

struct GoldenCheck {
  std::string case_name;
  std::filesystem::path approved;       // <dir>/<case>.approved.csv
  std::optional<double> check_until_s;  // set when the case is checked only up to this time (s)
  std::string check_until_reason;       // the metadata's reason for it
  double approved_end_s = 0.0;          // the last time (s) of the approved log
  oracle::Comparison comparison;
  std::string received_csv;  // the new run's log, as `andi run` writes it
  // What `andi golden check` prints for the case: the check_until line, then the comparison.
  std::string report() const;
};

// Flies `s` as its golden metadata in `dir` says (log interval, check_until_s) and compares its
// log with the approved one. Throws andi::Error (IoError, CsvFormatError) naming the file when a
// golden file is missing or unusable.
GoldenCheck check_golden_case(const Scenario& s, const std::filesystem::path& dir);

}  // namespace andi::sim
