#include "andi/trace/checker.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"

namespace andi::trace {
namespace {

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string type_and_name(const ItemId& id) { return id.type + "~" + id.name; }

}  // namespace

const std::vector<std::string>& scanned_dirs() {
  static const std::vector<std::string> dirs{"src", "tests", "proofs_checks", "golden"};
  return dirs;
}

// [impl->req~trace-checks~1]
// [impl->req~trace-index~1]
TraceReport check_traceability(SpecParse spec, TreeScan scan, const std::optional<ReferenceIndex>& index) {
  TraceReport report;
  report.defects = std::move(spec.defects);
  std::move(scan.found.defects.begin(), scan.found.defects.end(), std::back_inserter(report.defects));
  report.tag_count = scan.found.tags.size();
  report.files_scanned = scan.files_scanned;
  report.skipped_dirs = std::move(scan.skipped_dirs);

  // Items, first definition wins; a second one with the same type and name is a defect.
  std::map<std::string, std::size_t> by_name;  // "type~name" -> index in report.items
  for (auto& item : spec.items) {
    const auto key = type_and_name(item.id);
    if (const auto it = by_name.find(key); it != by_name.end()) {
      report.defects.push_back({DefectKind::duplicate_id, item.where,
                                "duplicate item ID '" + item.id.str() + "' (first defined at " +
                                    report.items[it->second].item.where.str() + ")"});
      continue;
    }
    by_name.emplace(key, report.items.size());
    report.items.push_back({std::move(item), {}, {}});
  }

  for (const auto& tag : scan.found.tags) {
    const auto it = by_name.find(type_and_name(tag.target));
    if (it == by_name.end()) {
      report.defects.push_back(
          {DefectKind::dangling_tag, tag.where,
           "tag '" + tag.coverage_type + "->" + tag.target.str() + "' points at no item in spec/"});
      continue;
    }
    ItemReport& target = report.items[it->second];
    if (target.item.id.revision != tag.target.revision) {
      report.defects.push_back({DefectKind::dangling_tag, tag.where,
                                "tag '" + tag.coverage_type + "->" + tag.target.str() + "' points at revision " +
                                    std::to_string(tag.target.revision) + ", but the item is '" + target.item.id.str() +
                                    "' (" + target.item.where.str() + ")"});
      continue;
    }
    const auto& needs = target.item.needs;
    if (std::find(needs.begin(), needs.end(), tag.coverage_type) == needs.end()) {
      report.defects.push_back({DefectKind::unwanted_coverage, tag.where,
                                "tag covers '" + target.item.id.str() + "' with '" + tag.coverage_type +
                                    "', but the item " +
                                    (needs.empty() ? std::string("needs no coverage") : "needs only " + join(needs)) +
                                    " (" + target.item.where.str() + ")"});
      continue;
    }
    target.coverage[tag.coverage_type].push_back(tag.where);
  }

  std::set<std::string> depended_on;
  for (auto& entry : report.items) {
    const SpecItem& item = entry.item;
    for (const auto& need : item.needs) {
      if (!entry.coverage.count(need)) entry.missing.push_back(need);
    }
    if (!item.draft && !entry.missing.empty()) {
      report.defects.push_back(
          {DefectKind::unmet_needs, item.where,
           "item '" + item.id.str() + "' is not draft but has no " + join(entry.missing) + " coverage"});
    }
    if (!item.has_needs_line && !item.has_rationale) {
      report.defects.push_back(
          {DefectKind::missing_rationale, item.where,
           "item '" + item.id.str() + "' has no Needs: line and no Rationale: saying why it needs no coverage"});
    }
    for (const auto& dep : item.depends) {
      const auto it = by_name.find(type_and_name(dep));
      if (it == by_name.end() || report.items[it->second].item.id.revision != dep.revision) {
        report.defects.push_back(
            {DefectKind::dangling_depends, item.where,
             "item '" + item.id.str() + "' depends on '" + dep.str() + "', which is no item in spec/"});
      } else if (dep != item.id) {
        depended_on.insert(dep.str());
      }
    }
  }
  for (const auto& entry : report.items) {
    if (entry.item.id.type == "dsn" && !depended_on.count(entry.item.id.str())) {
      report.defects.push_back(
          {DefectKind::orphan_design, entry.item.where,
           "design item '" + entry.item.id.str() + "' is named by no Depends: list (which item does it serve?)"});
    }
  }

  if (index) {
    for (const auto& id : index->ids) {
      const auto it = by_name.find("req~" + id);
      if (it == by_name.end()) {
        Defect missing{DefectKind::index_id_missing, SourceLocation{index->file, 0},
                       "index ID '" + id + "' has no spec item 'req~" + id + "~1'"};
        report.defects.push_back(std::move(missing));
      }
    }
  }

  std::stable_sort(report.defects.begin(), report.defects.end(), [](const Defect& a, const Defect& b) {
    return std::tie(a.where.file, a.where.line, a.kind) < std::tie(b.where.file, b.where.line, b.kind);
  });
  return report;
}

// [impl->req~trace-index~1]
TraceOptions default_trace_options(const std::filesystem::path& root) {
  TraceOptions options{root, std::nullopt};
  if (std::filesystem::exists(root / kDefaultIndexPath)) options.index = std::filesystem::path(kDefaultIndexPath);
  return options;
}

TraceReport trace_tree(const TraceOptions& options) {
  namespace fs = std::filesystem;
  const fs::path spec_dir = options.root / "spec";
  if (!fs::is_directory(spec_dir)) {
    throw Error("no spec/ folder in '" + options.root.string() + "': run from the repository top or pass --root");
  }
  std::optional<ReferenceIndex> index;
  if (options.index) {
    const fs::path path = options.index->is_absolute() ? *options.index : options.root / *options.index;
    index = ReferenceIndex{fs::relative(path, options.root).generic_string(), read_index_ids(read_text_file(path))};
    if (index->ids.empty()) throw Error("the index '" + path.string() + "' lists no IDs");
  }
  return check_traceability(parse_spec_tree(options.root, spec_dir), scan_tag_tree(options.root, scanned_dirs()),
                            index);
}

}  // namespace andi::trace
