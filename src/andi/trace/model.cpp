#include "andi/trace/model.hpp"

#include <algorithm>
#include <charconv>

namespace andi::trace {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
}

bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

}  // namespace

std::string ItemId::str() const { return type + "~" + name + "~" + std::to_string(revision); }

std::string SourceLocation::str() const { return file + ":" + std::to_string(line); }

// [impl->req~trace-spec-syntax~1]
std::optional<ItemId> parse_item_id(std::string_view text) {
  const auto first = text.find('~');
  if (first == std::string_view::npos) return std::nullopt;
  const auto second = text.find('~', first + 1);
  if (second == std::string_view::npos) return std::nullopt;
  const std::string_view type = text.substr(0, first);
  const std::string_view name = text.substr(first + 1, second - first - 1);
  const std::string_view revision = text.substr(second + 1);

  if (type.empty() || !std::all_of(type.begin(), type.end(), [](char c) { return c >= 'a' && c <= 'z'; })) {
    return std::nullopt;
  }
  if (name.empty() || !is_alnum(name.front()) || !std::all_of(name.begin(), name.end(), is_name_char)) {
    return std::nullopt;
  }
  if (revision.empty() || revision.size() > 6 || revision.front() == '0' ||
      !std::all_of(revision.begin(), revision.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  int rev = 0;
  std::from_chars(revision.data(), revision.data() + revision.size(), rev);
  return ItemId{std::string(type), std::string(name), rev};
}

bool is_spec_item_type(std::string_view type) { return type == "req" || type == "dsn"; }

const std::vector<std::string>& coverage_types() {
  static const std::vector<std::string> types{"impl", "utest", "proof", "itest"};
  return types;
}

bool is_coverage_type(std::string_view type) {
  const auto& types = coverage_types();
  return std::find(types.begin(), types.end(), type) != types.end();
}

std::string_view defect_kind_name(DefectKind kind) {
  switch (kind) {
    case DefectKind::malformed_item: return "malformed-item";
    case DefectKind::duplicate_id: return "duplicate-id";
    case DefectKind::malformed_tag: return "malformed-tag";
    case DefectKind::dangling_tag: return "dangling-tag";
    case DefectKind::unwanted_coverage: return "unwanted-coverage";
    case DefectKind::unmet_needs: return "unmet-needs";
    case DefectKind::missing_rationale: return "missing-rationale";
    case DefectKind::dangling_depends: return "dangling-depends";
    case DefectKind::orphan_design: return "orphan-design";
    case DefectKind::index_id_missing: return "index-id-missing";
  }
  return "unknown";
}

}  // namespace andi::trace
