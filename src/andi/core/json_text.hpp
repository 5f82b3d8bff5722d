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
// A key given twice in one object is refused too, naming the key and the object's JSON pointer.
nlohmann::json parse_json(const std::string& text, const std::string& context);

// parse_json, reading also the tokens NaN, Infinity and -Infinity (not JSON, but what Python's
// json.dump writes for non-finite floats) outside strings as the doubles they name: for the
// results of another implementation, where a non-finite output is that vector's failure, not
// the file's (dsn~json-non-finite-results~1).
nlohmann::json parse_json_allowing_non_finite(const std::string& text, const std::string& context);

}  // namespace andi
