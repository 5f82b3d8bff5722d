#pragma once
// The objects of a traceability check: spec items, coverage tags found in the tree, and the
// defects the checker reports. Syntax follows OpenFastTrace (see spec/tooling.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace andi::trace {

// An item ID `type~name~revision`, e.g. type "req", name "eq13", revision 1.
struct ItemId {
  std::string type;
  std::string name;
  int revision = 0;

  std::string str() const;  // "req~eq13~1"
  friend bool operator==(const ItemId&, const ItemId&) = default;
  friend auto operator<=>(const ItemId&, const ItemId&) = default;
};

// Parses "type~name~revision": type of lower-case letters, name of letters, digits, '_',
// '.', '-' starting with a letter or digit, revision a positive decimal number. Whitespace is
// not allowed anywhere. Returns nothing when the text is not exactly such an ID.
std::optional<ItemId> parse_item_id(std::string_view text);

// The artifact types that may be spec items here, and the coverage types a tag may carry.
bool is_spec_item_type(std::string_view type);  // req, dsn
bool is_coverage_type(std::string_view type);   // impl, utest, itest, proof
const std::vector<std::string>& coverage_types();

// A place in the tree; `file` is relative to the checked root, with '/' separators.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string str() const;  // "src/a.cpp:12"
};

struct SpecItem {
  ItemId id;
  std::string title;               // the heading above the ID line
  std::vector<std::string> needs;  // coverage types required, in the order written
  std::vector<ItemId> depends;     // items this one relies on
  bool draft = false;              // `Status: draft`
  bool has_needs_line = false;
  bool has_rationale = false;  // a `Rationale:` paragraph (required without Needs)
  SourceLocation where;
};

// A coverage tag in code or tests: `coverage_type` covers `target`.
struct CoverageTag {
  std::string coverage_type;
  ItemId target;
  SourceLocation where;
};

enum class DefectKind {
  malformed_item,     // an item line, Needs or Status line that does not parse
  duplicate_id,       // two items with the same type and name
  malformed_tag,      // a coverage tag that does not parse
  dangling_tag,       // a tag whose target is no item (or another revision of one)
  unwanted_coverage,  // a tag whose coverage type the target does not need
  unmet_needs,        // an approved item lacking a needed coverage
  missing_rationale,  // an item with neither Needs nor Rationale
  dangling_depends,   // a Depends entry naming no item
  orphan_design,      // a dsn item that no Depends list names
  index_id_missing,   // an ID of the reference index with no req item
};

std::string_view defect_kind_name(DefectKind kind);

struct Defect {
  DefectKind kind;
  SourceLocation where;
  std::string message;
};

}  // namespace andi::trace
