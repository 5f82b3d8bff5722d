// Fuzz target of the CSV reader of `andi compare` and `andi golden` (dsn~fuzz-targets~1):
// any bytes either parse into a well-formed table or raise CsvFormatError; nothing else (no
// other exception, no crash, no sanitizer finding). A parsed table compared with itself is
// within tolerance, or refused as EmptyTableError when it has no rows.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "andi/oracle/trajectory_compare.hpp"

namespace {

// What parse_csv promises about a table it returns (req~trajectory-compare~1).
bool well_formed(const andi::oracle::Table& t) {
  if (t.columns.empty() || t.data.size() != t.columns.size()) return false;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (t.columns[c].empty() || t.column(t.columns[c]) != c) return false;  // named, and the name unique
    if (t.data[c].size() != t.rows()) return false;
    for (const double v : t.data[c]) {
      if (!std::isfinite(v)) return false;
    }
  }
  return true;
}

}  // namespace

// [impl->dsn~fuzz-targets~1]
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  andi::oracle::Table table;
  try {
    table = andi::oracle::parse_csv(text, "fuzz input");
  } catch (const andi::oracle::CsvFormatError&) {
    return 0;  // the documented rejection
  }
  if (!well_formed(table)) std::abort();
  // A table without rows has no grid: compare() refuses it (finding F1, fixed;
  // regressions/csv/header-only-f1.csv).
  if (table.rows() == 0) {
    try {
      andi::oracle::compare(table, table, andi::oracle::Tolerances{});
    } catch (const andi::oracle::EmptyTableError&) {
      return 0;
    }
    std::abort();
  }
  if (!andi::oracle::compare(table, table, andi::oracle::Tolerances{}).within()) std::abort();
  return 0;
}
