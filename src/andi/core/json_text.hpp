#pragma once
// Parsing JSON text with errors that name the source, the line and the column. nlohmann's
// parser throws two kinds of exception for bad text: parse_error (a syntax error) and
// out_of_range (a number beyond a double's range, 1e400); both become one andi::Error here, so
// that no reader of untrusted JSON lets a library exception through.
#include <nlohmann/json.hpp>
#include <string>

#include "andi/core/error.hpp"

namespace andi {

// JSON text that cannot be parsed: "<context>: malformed JSON at line L, column C: <reason>".
class JsonFormatError : public Error {
 public:
  using Error::Error;
};

// The JSON value of `text`. Throws JsonFormatError naming `context` (the file), the line and
// column (1-based) of the offending character or number, and the reason.
nlohmann::json parse_json(const std::string& text, const std::string& context);

}  // namespace andi
