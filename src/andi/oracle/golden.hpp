#pragma once
// The golden files (req~golden-files~1): a log golden/<case>.approved.csv has its case's metadata
// golden/<case>.json beside it, whose "tolerances" entry is what the case's comparisons apply.
// What a comparison with one applies, and what `andi golden check` and `andi golden bless` do
// with the files; flying the scenario is sim/golden_check.hpp's and the CLI's.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "andi/oracle/trajectory_compare.hpp"

namespace andi::oracle {

// The tolerances of a comparison with `ref_path`, and a sentence naming where they came from.
struct AppliedTolerances {
  Tolerances tolerances;
  std::string applied;
  bool golden = false;  // the golden case's own
};

// The tolerances `andi compare` and andi.compare apply when none are given (req~cli-compare~1):
// for a golden file golden/<case>.approved.csv its case's own from golden/<case>.json; for any
// other file none, an exact comparison. Throws andi::Error naming the metadata file when it is
// there but has no usable "tolerances" entry.
AppliedTolerances default_compare_tolerances(const std::string& ref_path);

// The files of the golden case `case_name` in `dir`.
struct GoldenCasePaths {
  std::filesystem::path approved;  // <dir>/<case>.approved.csv
  std::filesystem::path metadata;  // <dir>/<case>.json
  std::filesystem::path received;  // <dir>/<case>.received.csv, the failed check's new log (git-ignored)
};
GoldenCasePaths golden_case_paths(const std::filesystem::path& dir, const std::string& case_name);

// The entries of a golden file's metadata that a person decides and bless keeps: the tubes, the
// log interval, the time up to which the case is checked and why, and what the case shows.
const std::vector<std::string>& golden_approval_keys();

// The tolerances of a new golden file (dsn~golden-tolerances~1): atol 1e-12, rtol 1e-7 for every
// column, as golden/<case>.json's "tolerances" entry.
nlohmann::json default_golden_tolerances();

// What `andi golden bless` sets anew in the approval entries; 0 keeps the old metadata's.
struct GoldenApprovalChanges {
  int log_every_frames = 0;    // frames per logged row
  double check_until_s = 0.0;  // s
};

// The approval entries of a blessing: golden_approval_keys() of the old metadata (an empty object
// for a new file), default_golden_tolerances() when it has none, then `changes`.
nlohmann::json golden_approval(const nlohmann::json& old_metadata, const GoldenApprovalChanges& changes);

// Throws andi::Error naming the case when the approval's check_until_s lies after the run's end
// `duration_s` (s): the check would then cover the whole run and its reason would not hold.
void require_check_until_within_run(const nlohmann::json& approval, const std::string& case_name, double duration_s);

// What bless derives from the scenario for its metadata.
struct GoldenRunFacts {
  std::string case_name;
  std::string description;
  std::string generated_by;  // "andi <version>"
  double frame_s = 0.0;
  int plant_substeps = 0;
  double duration_s = 0.0;
  std::uint64_t seed = 0;
  int log_every_frames = 1;
  nlohmann::json configuration;   // sim::run_configuration of the run
  std::vector<std::string> spec;  // the spec items the scenario's golden run checks
};

// The metadata of a golden file: the run's facts; the command that writes the same log; the spec
// items it checks, with dsn~golden-log-decimation~1 when it logs every N-th frame and
// dsn~golden-check-until~1 when the approval checks it only up to a time; their itest tags as one
// line ("trace"); then the approval entries.
nlohmann::json golden_metadata(const GoldenRunFacts& run, const nlohmann::json& approval);

// One line per metadata entry that is new or differs, "  metadata KEY: OLD -> NEW" or
// "  metadata KEY: new, VALUE" (none for a new file, whose old metadata is empty).
std::string golden_metadata_changes(const nlohmann::json& old_metadata, const nlohmann::json& metadata);

// After a check: writes `received_csv` to paths.received when the case is outside its tubes
// (`within` false), and removes a received log left by an earlier failure when it is within.
// Returns whether it wrote the file.
bool settle_received_log(const GoldenCasePaths& paths, bool within, const std::string& received_csv);

// What changed with a blessing: the new log against the approved one, over the whole run, within
// the new metadata's tolerances; nullopt when the case has no approved log yet.
std::optional<Comparison> compare_with_approved(const GoldenCasePaths& paths, const std::string& new_log_csv,
                                                const nlohmann::json& metadata);

// The approved log and its metadata (indented 2, newline-terminated) as one set: both
// temporaries, then both renames (req~core-atomic-write~1).
void write_golden_case(const GoldenCasePaths& paths, const std::string& log_csv, const nlohmann::json& metadata);

}  // namespace andi::oracle
