#include "andi/sim/csv_log.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace andi::sim {
namespace {

std::string non_finite_message(const std::string& signal, const std::string& time_column, double t_s, double value) {
  std::ostringstream os;
  os.precision(17);
  os << "non-finite signal '" << signal << "' at " << time_column << " = " << t_s << ": " << value
     << "; the run stops here (req~robust-nonfinite-signal~1)";
  return os.str();
}

}  // namespace

NonFiniteSignalError::NonFiniteSignalError(std::string signal_name, const std::string& time_column, double time_s,
                                           double signal_value)
    : Error(non_finite_message(signal_name, time_column, time_s, signal_value)),
      signal(std::move(signal_name)),
      t_s(time_s),
      value(signal_value) {}

CsvLog::CsvLog(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw Error("run log: no columns");
}

// [impl->req~robust-nonfinite-signal~1]
void CsvLog::add_row(std::span<const double> values) {
  check_row(values);
  data_.insert(data_.end(), values.begin(), values.end());
}

void CsvLog::check_row(std::span<const double> values) const {
  if (values.size() != columns_.size()) {
    throw Error("run log: a row of " + std::to_string(values.size()) + " values for " +
                std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw NonFiniteSignalError(columns_[i], columns_[0], values[0], values[i]);
    }
  }
}

std::size_t CsvLog::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return i;
  }
  throw Error("run log: no column '" + name + "'");
}

// [impl->req~robust-determinism~1]
std::string CsvLog::to_csv() const {
  std::string out;
  // At most 24 characters a number ("-1.2345678901234567e-308") and one separator.
  out.reserve(64 * columns_.size() + 25 * data_.size());
  for (std::size_t i = 0; i < columns_.size(); ++i) out += (i ? "," : "") + columns_[i];
  out += "\n";
  char buffer[32];
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (c) out += ',';
      // Shortest round-trip form is not guaranteed to be 17 digits; logs and golden files carry 17
      // significant digits (docs/conventions.md), which std::to_chars gives in scientific-general form.
      const auto result = std::to_chars(buffer, buffer + sizeof(buffer), at(r, c), std::chars_format::general, 17);
      out.append(buffer, result.ptr);
    }
    out += "\n";
  }
  return out;
}

}  // namespace andi::sim
