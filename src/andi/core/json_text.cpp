#include "andi/core/json_text.hpp"

#include <algorithm>
#include <cfenv>
#include <utility>

namespace andi {
namespace {

// nlohmann's lexer reads a number with strtod, which raises FE_OVERFLOW for 1e400 before the
// parser refuses the result; in a host that traps floating-point exceptions (the test runner,
// dsn~test-fp-traps~1) that would kill the process instead of giving the error. The parse runs
// with the exceptions held (no trap, flags cleared) and the caller's environment restored after.
class FpExceptionsHeld {
 public:
  FpExceptionsHeld() { std::feholdexcept(&saved_); }
  ~FpExceptionsHeld() { std::fesetenv(&saved_); }
  FpExceptionsHeld(const FpExceptionsHeld&) = delete;
  FpExceptionsHeld& operator=(const FpExceptionsHeld&) = delete;

 private:
  std::fenv_t saved_;
};

// Line and column (1-based) of a byte offset into text.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// A SAX handler that accepts every event and keeps where the parser stopped: nlohmann's DOM
// parser throws out_of_range for a number overflow without its position, the SAX interface
// passes the position (bytes read, the token included) and the token.
struct ErrorPosition : nlohmann::json::json_sax_t {
  std::size_t token_start = 0;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception&) override {
    token_start = position >= last_token.size() ? position - last_token.size() : 0;
    return false;
  }
};

// nlohmann's message without its "[json.exception.<kind>.<id>] " prefix and, for a parse error,
// without its own "parse error at line L, column C: " (the line is given by ours).
std::string reason_of(const std::string& what) {
  std::string reason = what;
  if (const auto bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
  if (reason.rfind("parse error", 0) == 0) {
    if (const auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
  }
  return reason;
}

[[noreturn]] void fail(const std::string& text, const std::string& context, std::size_t byte, const std::string& reason) {
  const auto [line, column] = line_and_column(text, byte);
  throw JsonFormatError(context + ": malformed JSON at line " + std::to_string(line) + ", column " +
                        std::to_string(column) + ": " + reason);
}

}  // namespace

// [impl->dsn~json-errors-name-the-place~1]
nlohmann::json parse_json(const std::string& text, const std::string& context) {
  const FpExceptionsHeld held;
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based position of the character the parser stopped at.
    fail(text, context, e.byte == 0 ? 0 : e.byte - 1, reason_of(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // A number beyond the range of a double (out_of_range 406, "number overflow parsing
    // '1e400'"): parse again through SAX for where it stands.
    ErrorPosition where;
    nlohmann::json::sax_parse(text, &where);
    fail(text, context, where.token_start, reason_of(e.what()) + " (not a finite double)");
  }
}

}  // namespace andi
