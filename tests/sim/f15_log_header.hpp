#pragma once
// The F-15 run log's header (the logger's columns, units in the names), kept once in
// tests/sim/f15_log_header.csv for the tests and the CLI test of `andi plot` that writes
// synthetic logs with it. ANDI_F15_LOG_HEADER is its path (tests/sim/CMakeLists.txt).
#include <sstream>
#include <string>
#include <vector>

#include "andi/core/text_file.hpp"

namespace andi::testing {

inline std::vector<std::string> f15_log_header() {
  std::string text = andi::read_text_file(ANDI_F15_LOG_HEADER);
  text.erase(text.find_last_not_of("\r\n") + 1);
  std::vector<std::string> columns;
  std::stringstream in(text);
  for (std::string column; std::getline(in, column, ',');) columns.push_back(column);
  return columns;
}

}  // namespace andi::testing
