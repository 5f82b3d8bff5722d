// The registry's JSON entry point and its input validation (req~eval-registry~1,
// req~eval-input-validation~1).
#include <catch2/catch.hpp>

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "support/fp_traps.hpp"
#include "andi/oracle/eval_registry.hpp"

namespace {

using andi::oracle::EvalInputError;
using andi::oracle::evaluate_json;
using Catch::Matchers::Contains;

const char* const kNozzle = R"({"pitch_rad": 0.1, "yaw_rad": 0.2, "radius_rad": 0.3})";

// A valid eq10 input: n1 = 2, n2 = 2, n3 = 1.
nlohmann::json network_input() {
  return nlohmann::json::parse(R"({"V": [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]], "W": [[1.0], [2.0], [3.0]],
                                   "a": [0.2, 0.3], "mu": [1.0, 0.5, -0.5]})");
}

std::string eval_error(const std::string& item, const std::string& text) {
  try {
    evaluate_json(item, text);
  } catch (const EvalInputError& e) {
    return e.what();
  }
  FAIL("no EvalInputError for " << item << " at " << text);
  return {};
}

}  // namespace

// [utest->req~eval-registry~1]
TEST_CASE("eval: the JSON entry point evaluates an item and returns its outputs", "[oracle][eval]") {
  const auto out = nlohmann::json::parse(evaluate_json("fig3", kNozzle));
  // Inside the disc (0.1^2 + 0.2^2 < 0.3^2): unchanged.
  CHECK(out["pitch_rad"].get<double>() == 0.1);
  CHECK(out["yaw_rad"].get<double>() == 0.2);
  CHECK(out.size() == 2);
}

// [utest->req~eval-registry~1]
TEST_CASE("eval: the list holds every computing item of the library, each with a schema with units", "[oracle][eval]") {
  const auto& items = andi::oracle::eval_items();
  std::vector<std::string> ids;
  for (const auto& item : items) ids.push_back(item.id);
  for (const char* id : {"eq10", "eq13", "eq14", "eq23", "eq30", "eq32", "eq33", "eq36", "eq73", "eq74", "thm1",
                         "atmosphere", "aero-buildup", "fig3", "eq64", "eq65", "eq68", "eq70"}) {
    CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
  }
  for (const auto& item : items) {
    INFO(item.id);
    const nlohmann::json schema = andi::oracle::item_schema(item);
    CHECK(schema["item"] == item.id);
    REQUIRE(!schema["inputs"].empty());
    REQUIRE(!schema["outputs"].empty());
    for (const auto& f : schema["inputs"]) CHECK(!f["unit"].get<std::string>().empty());
    for (const auto& f : schema["outputs"]) CHECK(!f["unit"].get<std::string>().empty());
    CHECK(!item.spec_items.empty());
    CHECK(!item.tolerance.reason.empty());
  }
  CHECK_THROWS_WITH(andi::oracle::find_item("eq99"), Contains("unknown item 'eq99'") && Contains("eq13"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: malformed JSON is refused with its line and column", "[oracle][eval]") {
  CHECK_THAT(eval_error("fig3", "{\n  \"pitch_rad\": 0.1,\n  \"yaw_rad\": ,\n}"),
             Contains("eval fig3: malformed JSON at line 3, column 14"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": 0.1)"), Contains("malformed JSON at line 1, column 18"));
  // NaN and Infinity are not JSON: a syntax error where they stand.
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": NaN, "yaw_rad": 0, "radius_rad": 1})"),
             Contains("malformed JSON at line 1, column 15"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": Infinity, "yaw_rad": 0, "radius_rad": 1})"),
             Contains("malformed JSON at line 1, column 15"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: missing, unknown and mistyped fields are named", "[oracle][eval]") {
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": 0.1, "yaw_rad": 0.2})"),
             Contains("eval fig3: input 'radius_rad' is missing (number, scalar, rad)"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": 0.1, "yaw_rad": 0.2, "radius_rad": 0.3, "roll": 1})"),
             Contains("eval fig3: unknown input 'roll' (the inputs are pitch_rad, yaw_rad, radius_rad)"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": "0.1", "yaw_rad": 0.2, "radius_rad": 0.3})"),
             Contains("input 'pitch_rad' must be a number, got \"0.1\""));
  CHECK_THAT(eval_error("fig3", "[1, 2]"), Contains("eval fig3: the input must be a JSON object"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: a size that does not fit is named with the field that bound it", "[oracle][eval]") {
  nlohmann::json in = network_input();
  in["mu"] = {1.0, 0.5, -0.5, 2.0};
  CHECK_THAT(eval_error("eq10", in.dump()),
             Contains("eval eq10: input 'mu' has 4 entries, expected n1+1 = 3 (n1 = 2 from 'V')"));
  in = network_input();
  in["W"] = {{1.0}, {2.0}};
  CHECK_THAT(eval_error("eq10", in.dump()), Contains("input 'W' has 2 rows, expected n2+1 = 3 (n2 = 2 from 'V')"));
  in = network_input();
  in["V"][1] = {0.3};
  CHECK_THAT(eval_error("eq10", in.dump()), Contains("input 'V' row 1 has 1 entries, row 0 has 2"));
  CHECK_THAT(eval_error("eq74", R"({"omega_n": [3.0], "zeta": 1.5})"), Contains("input 'omega_n' must be a number"));
  CHECK_THAT(eval_error("eq14", R"({"A": [[-1.0, 0.0], [0.0, -1.0]], "Q": [[1.0]]})"),
             Contains("input 'Q' has 1 rows, expected n = 2 (n = 2 from 'A')"));
  CHECK_THAT(eval_error("eq32", R"({"channels": [[1.0], []], "Q": [[1.0]]})"), Contains("input 'channels' [1] is empty"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: a number too large for a double and a value out of range are refused", "[oracle][eval]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": 1e400, "yaw_rad": 0.2, "radius_rad": 0.3})"),
             Contains("eval fig3: malformed JSON at line 1, column 15: number overflow parsing '1e400' (not a finite double)"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": -1e999, "yaw_rad": 0.2, "radius_rad": 0.3})"),
             Contains("number overflow parsing '-1e999'"));
  // A JSON value built in code can hold an infinity or a NaN: refused by the field check.
  nlohmann::json built{{"pitch_rad", std::numeric_limits<double>::infinity()}, {"yaw_rad", 0.2}, {"radius_rad", 0.3}};
  CHECK_THROWS_WITH(andi::oracle::evaluate(andi::oracle::find_item("fig3"), built),
                    Contains("eval fig3: input 'pitch_rad' = ") && Contains("is not a finite double"));
  built["pitch_rad"] = 0.1;
  built["yaw_rad"] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(andi::oracle::evaluate(andi::oracle::find_item("fig3"), built),
                    Contains("input 'yaw_rad' = ") && Contains("is not a finite double"));
  CHECK_THAT(eval_error("fig3", R"({"pitch_rad": 0.1, "yaw_rad": 0.2, "radius_rad": -0.3})"),
             Contains("eval fig3: input 'radius_rad' = -0.3 is out of range (must be >= 0)"));
  CHECK_THAT(eval_error("atmosphere", R"({"geometric_altitude_m": 20001})"),
             Contains("input 'geometric_altitude_m' = 20001 is out of range (must be in [0, 20000])"));
  CHECK_THAT(eval_error("eq36", R"({"channels": [[2.0]], "k_obs": 1.0, "Q_tilde": [[1.0]]})"),
             Contains("input 'k_obs' = 1.0 is out of range (must be > 1)"));
  nlohmann::json in = network_input();
  in["a"] = {0.2, 0.0};
  CHECK_THAT(eval_error("eq10", in.dump()), Contains("input 'a' [1] = 0.0 is out of range (must be > 0)"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: a value the library refuses is reported under the item's name", "[oracle][eval]") {
  CHECK_THAT(eval_error("eq14", R"({"A": [[1.0, 0.0], [0.0, -1.0]], "Q": [[1.0, 0.0], [0.0, 1.0]]})"),
             Contains("eval eq14: ") && Contains("Hurwitz"));
  CHECK_THAT(eval_error("eq14", R"({"A": [[-1.0, 0.0], [0.0, -1.0]], "Q": [[1.0, 0.0], [0.0, -1.0]]})"),
             Contains("eval eq14: ") && Contains("positive definite"));
  CHECK_THAT(eval_error("eq32", R"({"channels": [[-1.0]], "Q": [[1.0]]})"), Contains("eval eq32: "));
}
