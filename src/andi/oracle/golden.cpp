#include "andi/oracle/golden.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "andi/core/error.hpp"
#include "andi/core/json_text.hpp"
#include "andi/core/text_file.hpp"

namespace andi::oracle {
namespace {

// golden/<case>.approved.csv -> golden/<case>.json, when that file exists.
std::optional<std::filesystem::path> golden_metadata_beside(const std::string& ref_path) {
  const std::string suffix = ".approved.csv";
  const std::filesystem::path path(ref_path);
  const std::string name = path.filename().string();
  if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  const std::filesystem::path meta = path.parent_path() / (name.substr(0, name.size() - suffix.size()) + ".json");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(meta, ec)) return std::nullopt;
  return meta;
}

}  // namespace

// [impl->req~cli-compare~1]
AppliedTolerances default_compare_tolerances(const std::string& ref_path) {
  const auto meta = golden_metadata_beside(ref_path);
  // Against a golden file, its case's own tolerances (issue 20: an exact comparison reported every
  // difference as "inf x its tolerance").
  if (!meta) return {Tolerances{}, "none given: exact comparison", false};
  const std::string where = "golden metadata '" + meta->string() + "'";
  const nlohmann::json m = parse_json(read_text_file(*meta), where);
  if (!m.is_object() || !m.contains("tolerances")) throw Error(where + ": no \"tolerances\" entry");
  return {parse_tolerances(m["tolerances"].dump(), where), "the golden case's own, from " + meta->string(), true};
}

GoldenCasePaths golden_case_paths(const std::filesystem::path& dir, const std::string& case_name) {
  return {dir / (case_name + ".approved.csv"), dir / (case_name + ".json"), dir / (case_name + ".received.csv")};
}

const std::vector<std::string>& golden_approval_keys() {
  static const std::vector<std::string> keys{"tolerances", "log_every_frames", "check_until_s", "check_until_reason",
                                             "shows"};
  return keys;
}

// The runs are deterministic, so the same build reproduces them bit for bit; the allowance covers
// a different compiler or libm (a few ulps per operation, grown by the closed loop): 1e-7 of each
// column's range plus 1e-12.
// [impl->dsn~golden-tolerances~1]
nlohmann::json default_golden_tolerances() {
  return {{"comment", "|x - ref| <= atol + rtol * range(ref) per column"},
          {"default", {{"atol", 1e-12}, {"rtol", 1e-7}}}};
}

// [impl->req~golden-files~1]
nlohmann::json golden_approval(const nlohmann::json& old_metadata, const GoldenApprovalChanges& changes) {
  nlohmann::json approval = nlohmann::json::object();
  for (const auto& key : golden_approval_keys()) {
    if (old_metadata.contains(key)) approval[key] = old_metadata.at(key);
  }
  if (!approval.contains("tolerances")) approval["tolerances"] = default_golden_tolerances();
  if (changes.log_every_frames > 0) approval["log_every_frames"] = changes.log_every_frames;
  if (changes.check_until_s > 0.0) approval["check_until_s"] = changes.check_until_s;
  return approval;
}

// [impl->dsn~golden-check-until~1]
void require_check_until_within_run(const nlohmann::json& approval, const std::string& case_name, double duration_s) {
  if (approval.contains("check_until_s") && approval["check_until_s"] > duration_s) {
    throw Error("golden bless " + case_name + ": check_until_s " + approval["check_until_s"].dump() +
                " s is after the end of the run");
  }
}

// [impl->req~golden-files~1]
nlohmann::json golden_metadata(const GoldenRunFacts& run, const nlohmann::json& approval) {
  // The coverage tags of the golden run, one per spec item it checks end to end: the scenario's,
  // and the golden file's own choices when it makes them.
  std::vector<std::string> spec = run.spec;
  if (run.log_every_frames > 1) spec.push_back("dsn~golden-log-decimation~1");
  if (approval.contains("check_until_s")) spec.push_back("dsn~golden-check-until~1");
  std::string trace;
  const std::string open = std::string("[") + "itest->";  // split so the checker does not read it as a tag
  for (const auto& id : spec) trace += (trace.empty() ? "" : " ") + open + id + "]";
  const std::string log_every = run.log_every_frames > 1 ? " --log-every " + std::to_string(run.log_every_frames) : "";
  nlohmann::json m{{"case", run.case_name},
                   {"description", run.description},
                   {"command", "andi run " + run.case_name + log_every + " --out " + run.case_name + ".approved.csv"},
                   {"generated_by", run.generated_by},
                   {"frame_s", run.frame_s},
                   {"plant_substeps", run.plant_substeps},
                   {"duration_s", run.duration_s},
                   {"seed", run.seed},
                   {"configuration", run.configuration},
                   {"spec", spec},
                   {"trace", trace}};
  for (const auto& key : golden_approval_keys()) {
    if (approval.contains(key)) m[key] = approval.at(key);
  }
  return m;
}

std::string golden_metadata_changes(const nlohmann::json& old_metadata, const nlohmann::json& metadata) {
  std::string lines;
  for (const auto& [key, value] : metadata.items()) {
    if (!old_metadata.contains(key)) {
      if (!old_metadata.empty()) lines += "  metadata " + key + ": new, " + value.dump() + "\n";
    } else if (old_metadata.at(key) != value) {
      lines += "  metadata " + key + ": " + old_metadata.at(key).dump() + " -> " + value.dump() + "\n";
    }
  }
  return lines;
}

// [impl->req~golden-files~1]
bool settle_received_log(const GoldenCasePaths& paths, bool within, const std::string& received_csv) {
  if (!within) {
    write_text_file_atomically(paths.received, received_csv);
    return true;
  }
  if (std::filesystem::exists(paths.received)) std::filesystem::remove(paths.received);
  return false;
}

std::optional<Comparison> compare_with_approved(const GoldenCasePaths& paths, const std::string& new_log_csv,
                                                const nlohmann::json& metadata) {
  if (!std::filesystem::exists(paths.approved)) return std::nullopt;
  const std::string approved = paths.approved.string();
  return compare(parse_csv(read_text_file(approved), approved), parse_csv(new_log_csv, "new run"),
                 parse_tolerances(metadata.at("tolerances").dump(), paths.metadata.string()));
}

// [impl->req~golden-files~1]
void write_golden_case(const GoldenCasePaths& paths, const std::string& log_csv, const nlohmann::json& metadata) {
  write_text_files_atomically({{paths.approved, log_csv}, {paths.metadata, metadata.dump(2) + "\n"}});
}

}  // namespace andi::oracle
