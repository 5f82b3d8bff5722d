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
  return {parse_tolerances(m["tolerances"].dump(), where),
          "the golden case's own, from " + meta->string(), true};
}

}  // namespace andi::oracle
