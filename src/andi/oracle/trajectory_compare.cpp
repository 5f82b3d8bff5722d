#include "andi/oracle/trajectory_compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "andi/core/json_text.hpp"

namespace andi::oracle {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Tolerance read_tolerance(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object())
    throw Error("tolerances " + where + ": expected an object {\"atol\": a, \"rtol\": r}, got " + j.dump());
  Tolerance t;
  for (const auto& [key, value] : j.items()) {
    if (!value.is_number() || !(value.get<double>() >= 0.0)) {
      throw Error("tolerances " + where + ": '" + key + "' must be a number >= 0");
    }
    if (key == "atol") {
      t.atol = value.get<double>();
    } else if (key == "rtol") {
      t.rtol = value.get<double>();
    } else {
      throw Error("tolerances " + where + ": unknown key '" + key + "' (atol, rtol)");
    }
  }
  return t;
}

}  // namespace

std::optional<std::size_t> Table::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

// [impl->req~trajectory-compare~1]
Table parse_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw CsvFormatError(source + ": no header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  // Checked after the CR is stripped (finding F6: a header of only CR LF gave a table without columns).
  if (line.empty()) {
    throw CsvFormatError(source + ":1: column 1: the header line is empty (no column names)");
  }
  Table t;
  t.source = source;
  t.columns = split(line);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (t.columns[c].empty()) throw CsvFormatError(source + ":1: column " + std::to_string(c + 1) + " has no name");
    if (std::count(t.columns.begin(), t.columns.end(), t.columns[c]) > 1) {
      throw CsvFormatError(source + ":1: column name '" + t.columns[c] + "' appears twice");
    }
  }
  t.data.assign(t.columns.size(), {});
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != t.columns.size()) {
      throw CsvFormatError(source + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                           " values for " + std::to_string(t.columns.size()) + " columns");
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const char* begin = cells[c].data();
      const char* end = begin + cells[c].size();
      const auto [ptr, ec] = std::from_chars(begin, end, v);
      if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
        throw CsvFormatError(source + ":" + std::to_string(number) + ": column '" + t.columns[c] + "': '" + cells[c] +
                             "' is not a finite number");
      }
      t.data[c].push_back(v);
    }
  }
  return t;
}

Tolerance Tolerances::of(const std::string& column) const {
  const auto it = columns.find(column);
  return it == columns.end() ? fallback : it->second;
}

// [impl->req~trajectory-compare~1]
Tolerances parse_tolerances(const std::string& json_text, const std::string& source) {
  const nlohmann::json j = parse_json(json_text, "tolerances " + source);
  if (!j.is_object()) throw Error("tolerances " + source + ": expected a JSON object");
  Tolerances t;
  for (const auto& [key, value] : j.items()) {
    if (key == "default") {
      t.fallback = read_tolerance(value, source + " default");
    } else if (key == "columns") {
      if (!value.is_object())
        throw Error("tolerances " + source + ": 'columns' must be an object {name: {...}}, got " + value.dump());
      for (const auto& [name, tol] : value.items()) t.columns[name] = read_tolerance(tol, source + " column " + name);
    } else if (key != "comment") {
      throw Error("tolerances " + source + ": unknown key '" + key + "' (default, columns, comment)");
    }
  }
  return t;
}

// [impl->req~compare-column-map~1]
ColumnMap parse_column_map(const std::string& json_text, const std::string& source) {
  const nlohmann::json j = parse_json(json_text, "column map " + source);
  if (!j.is_object()) throw Error("column map " + source + ": expected a JSON object {\"their name\": \"our name\"}");
  ColumnMap map;
  for (const auto& [theirs, ours] : j.items()) {
    if (!ours.is_string() || ours.get<std::string>().empty()) {
      throw Error("column map " + source + ": '" + theirs + "' must map to a column name, got " + ours.dump());
    }
    map[theirs] = ours.get<std::string>();
  }
  return map;
}

// [impl->req~compare-column-map~1]
void rename_columns(Table& table, const ColumnMap& map, const std::string& source) {
  for (const auto& [theirs, ours] : map) {
    if (!table.column(theirs)) throw Error("column map " + source + ": column '" + theirs + "' is not in the log");
  }
  for (auto& name : table.columns) {
    if (const auto it = map.find(name); it != map.end()) name = it->second;
  }
  for (const auto& name : table.columns) {
    if (std::count(table.columns.begin(), table.columns.end(), name) > 1) {
      throw Error("column map " + source + ": two columns are named '" + name + "' after mapping");
    }
  }
}

// [impl->req~compare-stages~1]
const ColumnResult* Comparison::first_departure() const {
  const ColumnResult* first = nullptr;
  for (const auto& c : columns) {
    if (!c.first_outside_time) continue;
    if (!first || *c.first_outside_time < *first->first_outside_time ||
        (*c.first_outside_time == *first->first_outside_time && c.stage < first->stage)) {
      first = &c;
    }
  }
  return first;
}

bool Comparison::within() const {
  return grid_ok && std::all_of(columns.begin(), columns.end(), [](const ColumnResult& c) { return c.within; });
}

const ColumnResult* Comparison::worst() const {
  const ColumnResult* w = nullptr;
  for (const auto& c : columns) {
    if (!w || c.worst_excess > w->worst_excess) w = &c;
  }
  return w;
}

// [impl->req~trajectory-compare~1]
// [impl->dsn~cli-log-needs-rows~1]
Comparison compare(const Table& ref, const Table& other, const Tolerances& tolerances) {
  for (const Table* t : {&ref, &other}) {
    if (t->rows() == 0)
      throw EmptyTableError((t->source.empty() ? "a table" : t->source) + ": no data rows after the header");
  }
  Comparison out;
  for (const auto& name : ref.columns) {
    if (!other.column(name)) out.problems.push_back("column '" + name + "' is missing");
  }
  for (const auto& name : other.columns) {
    if (!ref.column(name)) out.problems.push_back("column '" + name + "' is not in the reference");
  }
  if (ref.rows() != other.rows()) {
    out.problems.push_back(std::to_string(other.rows()) + " rows against the reference's " +
                           std::to_string(ref.rows()));
  }
  if (ref.columns.empty() || other.columns.empty() || ref.columns.front() != other.columns.front()) {
    out.problems.push_back("the first (grid) column differs");
  }
  if (!out.problems.empty()) {
    out.grid_ok = false;
    return out;
  }
  const auto& t_ref = ref.data.front();
  const auto& t_other = other.data.front();
  for (std::size_t r = 0; r < t_ref.size(); ++r) {
    if (std::abs(t_ref[r] - t_other[r]) > 1e-9 * (1.0 + std::abs(t_ref[r]))) {
      out.problems.push_back("the grid departs at row " + std::to_string(r + 1) + ": " + std::to_string(t_other[r]) +
                             " against " + std::to_string(t_ref[r]));
      out.grid_ok = false;
      return out;
    }
  }
  for (std::size_t c = 1; c < ref.columns.size(); ++c) {
    const auto& x_ref = ref.data[c];
    const auto& x = other.data[*other.column(ref.columns[c])];
    const auto [lo, hi] = std::minmax_element(x_ref.begin(), x_ref.end());
    const Tolerance tol = tolerances.of(ref.columns[c]);
    const double allowed = tol.atol + tol.rtol * (*hi - *lo);
    ColumnResult result{ref.columns[c], 0.0, 0.0, t_ref.front(), true, stage_of_column(ref.columns[c]), std::nullopt};
    for (std::size_t r = 0; r < x_ref.size(); ++r) {
      const double error = std::abs(x[r] - x_ref[r]);
      const double excess = error == 0.0 ? 0.0 : (allowed > 0.0 ? error / allowed : INFINITY);
      if (excess > 1.0 && !result.first_outside_time) result.first_outside_time = t_ref[r];
      if (excess > result.worst_excess) {
        result.worst_excess = excess;
        result.worst_error = error;
        result.time = t_ref[r];
      }
    }
    result.within = result.worst_excess <= 1.0;
    out.columns.push_back(result);
  }
  return out;
}

// [impl->req~compare-stages~1]
std::string format_comparison(const Comparison& c, const std::string& ref_name, const std::string& other_name) {
  std::ostringstream out;
  out.precision(6);
  out << "compare " << other_name << " against " << ref_name << ": "
      << (c.within() ? "within tolerance" : "OUTSIDE tolerance") << "\n";
  for (const auto& p : c.problems) out << "  grid/columns: " << p << "\n";
  if (!c.grid_ok) return out.str();
  std::size_t outside = 0;
  for (const auto& col : c.columns) outside += col.within ? 0 : 1;
  out << "  " << c.columns.size() << " columns compared, " << outside << " outside\n";
  if (const ColumnResult* w = c.worst(); w && w->worst_excess > 0.0) {
    out << "  worst: " << w->column << ", |error| " << w->worst_error << " at t = " << w->time << " ("
        << w->worst_excess << " x its tolerance)\n";
  }
  if (const ColumnResult* f = c.first_departure()) {
    out << "  first departure: stage " << stage_name(f->stage) << ", column " << f->column
        << " at t = " << *f->first_outside_time << "\n";
  }
  // The columns in the order of the frame's data flow (stable within a stage).
  std::vector<const ColumnResult*> ordered;
  for (const auto& col : c.columns) ordered.push_back(&col);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const ColumnResult* a, const ColumnResult* b) { return a->stage < b->stage; });
  std::optional<FrameStage> stage;
  for (const ColumnResult* col : ordered) {
    if (stage != col->stage) {
      stage = col->stage;
      out << "  [" << stage_name(col->stage) << "]\n";
    }
    out << "    " << (col->within ? "ok      " : "outside ") << col->column;
    if (col->worst_excess > 0.0) {
      out << ": |error| " << col->worst_error << " at t = " << col->time << " (" << col->worst_excess << " x)";
    }
    if (col->first_outside_time) out << ", leaves its tolerance at t = " << *col->first_outside_time;
    out << "\n";
  }
  return out.str();
}

}  // namespace andi::oracle
