#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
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
  CHECK_THAT(error_of("{\n  \"x\": [1,\n    -2e999]}"),
             Contains("at line 3, column 5: number overflow parsing '-2e999'"));
  // The largest finite double and the subnormals are numbers, not errors.
  CHECK(andi::parse_json("[1.7976931348623157e308, 4.9e-324]", "t.json")[0].get<double>() == 1.7976931348623157e308);
}

// Issue 20, finding 8: a key given twice was accepted, the last one winning.
// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("parse_json: a key given twice in one object is refused, naming it and the object",
          "[core][json][robustness]") {
  CHECK(error_of(R"({"a": 1, "a": 2})") == "t.json: duplicate key 'a' in the object at / (the top level)");
  CHECK(error_of(R"({"vectors": [{"name": "x"}, {"input": {"P": 1, "Q": 2, "P": 3}}]})") ==
        "t.json: duplicate key 'P' in the object at /vectors/1/input");
  // The same key in two objects, and in an object and its parent, is not a repetition.
  CHECK(andi::parse_json(R"({"a": {"a": 1}, "b": [{"a": 2}, {"a": 3}]})", "t.json")["b"][1]["a"] == 3);
}

// Issue 20, finding 6: Python's json.dump writes NaN, Infinity and -Infinity; the results reader
// takes them (outside strings only) and keeps the place of an error in the original text.
// [utest->dsn~json-non-finite-results~1]
TEST_CASE("parse_json_allowing_non_finite: NaN and Infinity as Python writes them", "[core][json][robustness]") {
  const nlohmann::json j =
      andi::parse_json_allowing_non_finite(R"({"a": [NaN, Infinity, -Infinity, 1.5], "s": "NaN", "NaN": 2})", "r.json");
  CHECK(std::isnan(j["a"][0].get<double>()));
  CHECK(j["a"][1].get<double>() == std::numeric_limits<double>::infinity());
  CHECK(j["a"][2].get<double>() == -std::numeric_limits<double>::infinity());
  CHECK(j["a"][3].get<double>() == 1.5);
  CHECK(j["s"] == "NaN");  // a string stays a string, a key a key
  CHECK(j["NaN"] == 2);
  // An error after a token is reported at its column in the original text.
  try {
    andi::parse_json_allowing_non_finite("{\"a\": [NaN, Infinity,, 1]}", "r.json");
    FAIL("no error");
  } catch (const andi::JsonFormatError& e) {
    CHECK_THAT(std::string(e.what()), Contains("r.json: malformed JSON at line 1, column 22"));
  }
  // The strict reader still refuses them.
  CHECK_THAT(error_of("[NaN]"), Contains("t.json: malformed JSON at line 1, column 2"));
}

// The position of an overflow comes from a second, event-based parse that passes every value
// before the number: nulls, booleans, signed and unsigned integers, floats, strings and closed
// arrays and objects must not move it.
// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("parse_json: an overflow after values of every kind is still placed at the number",
          "[core][json][robustness]") {
  CHECK(error_of(R"({"n": null, "t": true, "i": -1, "u": 7, "f": 0.5, "s": "x", "e": [], "o": {}, "big": 1e400})") ==
        "t.json: malformed JSON at line 1, column 86: number overflow parsing '1e400' (not a finite double)");
}
