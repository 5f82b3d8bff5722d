#pragma once
// The traceability check: spec items against the coverage tags of the tree.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "andi/trace/model.hpp"
#include "andi/trace/spec_parser.hpp"
#include "andi/trace/tag_scanner.hpp"

namespace andi::trace {

struct ItemReport {
  SpecItem item;
  std::map<std::string, std::vector<SourceLocation>> coverage;  // coverage type -> tags
  std::vector<std::string> missing;                             // needed, not covered
};

struct TraceReport {
  std::vector<ItemReport> items;  // in spec order
  std::size_t tag_count = 0;
  std::size_t files_scanned = 0;
  std::vector<std::string> skipped_dirs;
  std::vector<Defect> defects;  // sorted by file, line, kind
  bool ok() const { return defects.empty(); }
};

// The index to compare with: the IDs it lists and the file they came from.
struct ReferenceIndex {
  std::string file;
  std::vector<std::string> ids;
};

// Checks parsed items against found tags: duplicate IDs, tags pointing at no item or at an
// item that does not need their coverage type, unmet Needs of approved items, items with
// neither Needs nor Rationale, Depends entries naming no item, dsn items nothing depends on,
// and (given an index) index IDs without a req item. Parse defects are passed through.
TraceReport check_traceability(SpecParse spec, TreeScan scan, const std::optional<ReferenceIndex>& index);

// The folders below the root that are scanned for tags.
const std::vector<std::string>& scanned_dirs();

struct TraceOptions {
  std::filesystem::path root;                  // holds spec/ and the scanned folders
  std::optional<std::filesystem::path> index;  // reference index, relative to root or absolute
};

// The reference index used when none is named (req~trace-index~1), relative to the root.
inline constexpr const char* kDefaultIndexPath = "spec/index/equation-index.md";
// The options of `andi trace` on `root` by default: the reference index kDefaultIndexPath when the
// tree has it, otherwise none.
TraceOptions default_trace_options(const std::filesystem::path& root);

// Parses root/spec, scans the tree and checks. Throws andi::Error when root/spec is missing
// or a file cannot be read.
TraceReport trace_tree(const TraceOptions& options);

}  // namespace andi::trace
