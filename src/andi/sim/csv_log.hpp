#pragma once
// A run log: named columns (units in the names, e.g. "phi_rad"), one row per logged instant,
// written as CSV with 17 significant digits so that a value read back is the value written,
// and byte-identical for the same run.
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "andi/core/error.hpp"

namespace andi::sim {

// A signal of a run that became NaN or infinite (req~robust-nonfinite-signal~1): the run
// stops there; the message and the members name the signal and the time.
class NonFiniteSignalError : public Error {
 public:
  // `time_column` names the time in the message (the log's first column, e.g. t_s).
  NonFiniteSignalError(std::string signal, const std::string& time_column, double t_s, double value);
  std::string signal;
  double t_s;
  double value;
};

class CsvLog {
 public:
  explicit CsvLog(std::vector<std::string> columns);

  // Appends a row; throws andi::Error when the row has the wrong length, NonFiniteSignalError
  // for a non-finite value (naming the first such column and the row's time, its first entry).
  // The row may be a buffer the caller reuses from row to row.
  void add_row(std::span<const double> values);
  void add_row(std::initializer_list<double> values) {
    add_row(std::span<const double>(values.begin(), values.size()));
  }
  // The checks of add_row without storing the row (for a frame a decimated log skips).
  void check_row(std::span<const double> values) const;
  void check_row(std::initializer_list<double> values) const {
    check_row(std::span<const double>(values.begin(), values.size()));
  }
  // Room for `rows` rows, so that a run of known length appends without moving what it logged.
  void reserve_rows(std::size_t rows) { data_.reserve(rows * columns_.size()); }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return data_.size() / columns_.size(); }
  double at(std::size_t row, std::size_t column) const { return data_[row * columns_.size() + column]; }
  // The index of a column; throws andi::Error for an unknown name.
  std::size_t column(const std::string& name) const;

  std::string to_csv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace andi::sim
