#pragma once
// A run log's schema: each column declared once, with its name (unit in the name) and the
// expression that gives its value from one frame's record, so that the header and the row come
// from the same entry and no column can shift against its name. The F-15 log
// (f15_log_schema.cpp) and the wing-rock log (wing_rock_run.cpp) are declared with it.
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "andi/core/error.hpp"

namespace andi::sim {

template <class Record>
class LogSchema {
 public:
  using Value = std::function<double(const Record&)>;

  // Appends a column; throws andi::Error for a name already in the schema (a log looked up by
  // name would silently read the first of the two).
  void add(std::string name, Value value) {
    for (const std::string& n : names_) {
      if (n == name) throw Error("run log schema: the column '" + name + "' is declared twice");
    }
    names_.push_back(std::move(name));
    values_.push_back(std::move(value));
  }

  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }

  // The row of a record, written into `row` (size() entries, reused from frame to frame: no
  // allocation); throws andi::Error for a row of another length.
  void fill(const Record& record, std::span<double> row) const {
    if (row.size() != values_.size()) {
      throw Error("run log schema: a row of " + std::to_string(row.size()) + " values for " +
                  std::to_string(values_.size()) + " columns");
    }
    for (std::size_t i = 0; i < values_.size(); ++i) row[i] = values_[i](record);
  }

 private:
  std::vector<std::string> names_;
  std::vector<Value> values_;
};

}  // namespace andi::sim
