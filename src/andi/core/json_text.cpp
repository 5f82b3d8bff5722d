#include "andi/core/json_text.hpp"

#include <algorithm>
#include <cfenv>
#include <limits>
#include <set>
#include <string_view>
#include <vector>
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

[[noreturn]] void fail(const std::string& text, const std::string& context, std::size_t byte,
                       const std::string& reason) {
  const auto [line, column] = line_and_column(text, byte);
  throw JsonFormatError(context + ": malformed JSON at line " + std::to_string(line) + ", column " +
                        std::to_string(column) + ": " + reason);
}

// Python's json.dump writes the non-finite floats as the bare tokens NaN, Infinity and -Infinity,
// which are not JSON. Outside strings each becomes a marker string (a NUL character no writer of
// numbers puts in a string, then the token), parsed, and turned back into the double; `markers`
// keeps where each stood, so that an error in the rewritten text is reported at its place in
// the original.
struct Marker {
  std::size_t rewritten_begin, rewritten_end, original_begin, original_end;
};

struct NonFinite {
  const char* token;
  const char* marker;  // the JSON text of the marker string
  double value;
};

const NonFinite kNonFinite[] = {{"-Infinity", "\"\\u0000-Infinity\"", -std::numeric_limits<double>::infinity()},
                                {"Infinity", "\"\\u0000Infinity\"", std::numeric_limits<double>::infinity()},
                                {"NaN", "\"\\u0000NaN\"", std::numeric_limits<double>::quiet_NaN()}};

std::string rewrite_non_finite(const std::string& text, std::vector<Marker>& markers) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    bool replaced = false;
    for (const auto& nf : kNonFinite) {
      const std::string_view token(nf.token);
      if (text.compare(i, token.size(), token) != 0) continue;
      const std::size_t begin = out.size();
      out += nf.marker;
      markers.push_back({begin, out.size(), i, i + token.size()});
      i += token.size() - 1;
      replaced = true;
      break;
    }
    if (!replaced) out += c;
  }
  return out;
}

std::size_t original_offset(const std::vector<Marker>& markers, std::size_t rewritten) {
  std::ptrdiff_t shift = 0;
  for (const auto& m : markers) {
    if (rewritten < m.rewritten_begin) break;
    if (rewritten < m.rewritten_end) return m.original_begin;
    shift += static_cast<std::ptrdiff_t>(m.original_end - m.original_begin) -
             static_cast<std::ptrdiff_t>(m.rewritten_end - m.rewritten_begin);
  }
  return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(rewritten) + shift);
}

void restore_non_finite(nlohmann::json& v) {
  if (v.is_structured()) {
    for (auto& e : v) restore_non_finite(e);
  } else if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (s.empty() || s.front() != '\0') return;
    for (const auto& nf : kNonFinite) {
      if (s.compare(1, std::string::npos, nf.token) == 0) {
        v = nf.value;
        return;
      }
    }
  }
}

// JSON leaves a repeated key to the reader, and nlohmann keeps the last: a file that says two
// things of one field is refused instead, naming the key and the object's place (a JSON pointer;
// the parser's callback has no byte position).
class DuplicateKeys {
 public:
  explicit DuplicateKeys(const std::string& context) : context_(context) {}
  bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start: frames_.push_back({true, {}, {}, 0}); break;
      case Event::array_start: frames_.push_back({false, {}, {}, 0}); break;
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        element_done();
        break;
      case Event::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) {
          throw JsonFormatError(context_ + ": duplicate key '" + f.key + "' in the object at " +
                                pointer(frames_.size() - 1));
        }
        break;
      }
      case Event::value: element_done(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  void element_done() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  // The JSON pointer of the value frames_[depth] is (the root for 0).
  std::string pointer(std::size_t depth) const {
    std::string p;
    for (std::size_t k = 0; k < depth; ++k) {
      p += '/';
      p += frames_[k].object ? frames_[k].key : std::to_string(frames_[k].index);
    }
    return p.empty() ? "/ (the top level)" : p;
  }
  const std::string& context_;
  std::vector<Frame> frames_;
};

// Parses `parsed` (the original `text`, or its rewriting); an error is reported at its place in
// `text`.
nlohmann::json parse_mapped(const std::string& text, const std::string& parsed, const std::vector<Marker>& markers,
                            const std::string& context) {
  const FpExceptionsHeld held;
  try {
    return nlohmann::json::parse(parsed, DuplicateKeys(context));
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based position of the character the parser stopped at.
    fail(text, context, original_offset(markers, e.byte == 0 ? 0 : e.byte - 1), reason_of(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // A number beyond the range of a double (out_of_range 406, "number overflow parsing
    // '1e400'"): parse again through SAX for where it stands.
    ErrorPosition where;
    nlohmann::json::sax_parse(parsed, &where);
    fail(text, context, original_offset(markers, where.token_start), reason_of(e.what()) + " (not a finite double)");
  }
}

}  // namespace

// [impl->dsn~json-errors-name-the-place~1]
nlohmann::json parse_json(const std::string& text, const std::string& context) {
  return parse_mapped(text, text, {}, context);
}

// [impl->dsn~json-non-finite-results~1]
nlohmann::json parse_json_allowing_non_finite(const std::string& text, const std::string& context) {
  std::vector<Marker> markers;
  const std::string rewritten = rewrite_non_finite(text, markers);
  nlohmann::json value = parse_mapped(text, rewritten, markers, context);
  if (!markers.empty()) restore_non_finite(value);
  return value;
}

}  // namespace andi
