#pragma once
// Trajectory comparison for golden files and for checking another implementation's log
// against ours, in two stages (req~trajectory-compare~1, docs/conventions.md): first the grid
// and the columns, then per column |x - ref| <= atol + rtol * range(ref). The report names the
// worst column, the time and the size of its worst excursion.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/oracle/frame_stages.hpp"

namespace andi::oracle {

// A CSV file that cannot be used: malformed, non-numeric or non-finite cells, ragged rows
// (the message names the file, line and column).
class CsvFormatError : public Error {
 public:
  using Error::Error;
};

// A table that cannot be compared: one without data rows (dsn~cli-log-needs-rows~1). The message
// names the table's source.
class EmptyTableError : public Error {
 public:
  using Error::Error;
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> data;  // data[column][row]
  std::string source;                     // where it came from (a file name), for messages
  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  std::optional<std::size_t> column(const std::string& name) const;
};

// Parses CSV text: a header of column names, then rows of numbers. `source` names the text in
// errors.
Table parse_csv(const std::string& text, const std::string& source);

struct Tolerance {
  double atol = 0.0;
  double rtol = 0.0;
};

struct Tolerances {
  Tolerance fallback;  // for columns not listed
  std::map<std::string, Tolerance> columns;
  Tolerance of(const std::string& column) const;
};

// {"default": {"atol": a, "rtol": r}, "columns": {"name": {"atol": .., "rtol": ..}}}; throws
// andi::Error naming the problem.
Tolerances parse_tolerances(const std::string& json_text, const std::string& source);

// Another tool's column names mapped onto ours (req~compare-column-map~1): a JSON object
// {"their name": "our name", ...}.
using ColumnMap = std::map<std::string, std::string>;
ColumnMap parse_column_map(const std::string& json_text, const std::string& source);
// Renames the columns of `table` by the map. Throws Error naming the map when a mapped name is
// not in the table or a rename would make two columns of the same name.
void rename_columns(Table& table, const ColumnMap& map, const std::string& source);

struct ColumnResult {
  std::string column;
  double worst_excess = 0.0;  // max |x - ref| / (atol + rtol range), 0 for identical columns
  double worst_error = 0.0;   // |x - ref| there
  double time = 0.0;          // the first column's value there
  bool within = true;
  FrameStage stage = FrameStage::unassigned;  // from the name (dsn~compare-stage-table~1)
  std::optional<double> first_outside_time;   // the first time the column leaves its tolerance
};

struct Comparison {
  bool grid_ok = true;                // stage 1: same columns, same rows, same first column
  std::vector<std::string> problems;  // stage-1 findings, one sentence each
  std::vector<ColumnResult> columns;  // stage 2, in the reference's column order
  bool within() const;
  const ColumnResult* worst() const;  // the column with the largest excess (nullptr if none)
  // req~compare-stages~1: the outside column that leaves its tolerance first; at the same time,
  // the one earliest in the frame's data flow (nullptr when every column is within).
  const ColumnResult* first_departure() const;
};

// Compares `other` with `ref` (the first column is the time or index grid). Throws
// EmptyTableError naming the source when either table has no data rows.
Comparison compare(const Table& ref, const Table& other, const Tolerances& tolerances);

// A human-readable report of a comparison: the columns grouped by stage in the order of the
// frame's data flow, the worst column and the first stage that departs.
std::string format_comparison(const Comparison& c, const std::string& ref_name, const std::string& other_name);

}  // namespace andi::oracle
