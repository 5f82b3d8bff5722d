#include <catch2/catch.hpp>

#include <string>

#include "andi/core/json_text.hpp"

using Catch::Contains;

namespace {
std::string error_of(const std::string& text) {
  try {
    andi::parse_json(text, "t.json");
  } catch (const andi::JsonFormatError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("parse_json: a syntax error names the file, the line and the column", "[core][json][robustness]") {
  CHECK(error_of("{\n  \"a\": 1,\n  \"b\": ,\n}").rfind("t.json: malformed JSON at line 3, column 8: ", 0) == 0);
  CHECK_THAT(error_of("{\"a\": 1"), Contains("t.json: malformed JSON at line 1, column 8"));
  CHECK_THAT(error_of(""), Contains("t.json: malformed JSON at line 1, column 1"));
  // Only the reason of nlohmann's message is kept, not its own prefix.
  CHECK_THAT(error_of("{\"a\": nan}"), !Contains("json.exception") && !Contains("parse error at"));
  CHECK(andi::parse_json(R"({"a": [1, 2.5]})", "t.json")["a"][1].get<double>() == 2.5);
}

// Finding F2: a number past a double's range escaped as nlohmann's out_of_range without the file.
// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("parse_json: a number past a double's range is a JsonFormatError at the number's place",
          "[core][json][robustness]") {
  CHECK_THROWS_AS(andi::parse_json(R"({"atol": 1e400})", "t.json"), andi::JsonFormatError);
  CHECK_THROWS_AS(andi::parse_json(R"({"atol": 1e400})", "t.json"), andi::Error);
  CHECK(error_of(R"({"atol": 1e400})") ==
        "t.json: malformed JSON at line 1, column 10: number overflow parsing '1e400' (not a finite double)");
  CHECK_THAT(error_of("{\n  \"x\": [1,\n    -2e999]}"), Contains("at line 3, column 5: number overflow parsing '-2e999'"));
  // The largest finite double and the subnormals are numbers, not errors.
  CHECK(andi::parse_json("[1.7976931348623157e308, 4.9e-324]", "t.json")[0].get<double>() == 1.7976931348623157e308);
}
