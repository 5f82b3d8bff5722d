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
  CHECK_THAT(eval_error("eq32", R"({"channels": [[1.0], []], "Q": [[1.0]]})"),
             Contains("input 'channels' [1] is empty"));
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval: a number too large for a double and a value out of range are refused", "[oracle][eval]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  CHECK_THAT(
      eval_error("fig3", R"({"pitch_rad": 1e400, "yaw_rad": 0.2, "radius_rad": 0.3})"),
      Contains(
          "eval fig3: malformed JSON at line 1, column 15: number overflow parsing '1e400' (not a finite double)"));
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

namespace {

namespace oracle = andi::oracle;

// A synthetic item over every field kind: a flag, a fixed-size vector, a matrix whose size
// symbols the vector list does not share, a list of vectors; its evaluation is the given lambda.
oracle::EvalItem registry_probe_item(std::function<void(const oracle::Inputs&, oracle::Outputs&)> evaluate) {
  oracle::EvalItem item;
  item.id = "probe";
  item.title = "probe item";
  item.spec_items = {"req~eval-registry~1"};
  item.inputs = {oracle::number("x", "m", "a number in [-1, 1]", oracle::Range::closed(-1.0, 1.0)),
                 oracle::vector("v", "2", "1", "two entries"), oracle::matrix("M", "n", "n+1", "1", "n x (n+1)"),
                 oracle::vector_list("L", "m", "r", "1", "m vectors, r entries")};
  item.outputs = {oracle::number("y", "m", "x doubled"), oracle::nullable(oracle::number("z", "m", "maybe x"))};
  item.evaluate = std::move(evaluate);
  return item;
}

nlohmann::json registry_probe_input() {
  return nlohmann::json::parse(R"({"x": 0.5, "v": [1.0, 2.0], "M": [[1.0, 2.0]], "L": [[1.0], [2.0, 3.0]]})");
}

// The message of the EvalInputError that evaluate() throws for `input`.
std::string registry_probe_error(const oracle::EvalItem& item, const nlohmann::json& input) {
  try {
    oracle::evaluate(item, input);
  } catch (const EvalInputError& e) {
    return e.what();
  }
  FAIL("no EvalInputError for " << input.dump());
  return {};
}

void registry_probe_set_y(const oracle::Inputs& in, oracle::Outputs& out) {
  out.set("y", 2.0 * in.number("x"));
  out.set("z", std::optional<double>());
}

}  // namespace

// [utest->req~eval-input-validation~1]
TEST_CASE("eval registry: the inputs of every field kind are read back as declared, with their size symbols bound",
          "[oracle][eval]") {
  const oracle::EvalItem item = registry_probe_item([](const oracle::Inputs& in, oracle::Outputs& out) {
    CHECK(in.number("x") == 0.5);
    CHECK(in.vector("v") == Eigen::Vector2d(1.0, 2.0));
    CHECK(in.matrix("M") == Eigen::RowVector2d(1.0, 2.0));
    const std::vector<Eigen::VectorXd> list = in.vector_list("L");
    REQUIRE(list.size() == 2);
    CHECK(list[1] == Eigen::Vector2d(2.0, 3.0));
    CHECK(in.size("n") == 1);
    CHECK(in.size("m") == 2);
    CHECK(in.size("r") == 3);
    CHECK_THROWS_AS(in.size("k"), std::logic_error);
    CHECK_THROWS_WITH(in.size("k"), Contains("eval probe: size symbol 'k' is not bound"));
    CHECK_THROWS_WITH(in.number("w"), Contains("eval probe: no input field 'w' declared"));
    CHECK_THROWS_AS(in.refuse("x", "is too round"), EvalInputError);
    CHECK_THROWS_WITH(in.refuse("x", "is too round"), Contains("eval probe: input 'x' = 0.5 is too round"));
    registry_probe_set_y(in, out);
  });
  const nlohmann::json out = oracle::evaluate(item, registry_probe_input());
  CHECK(out.at("y").get<double>() == 1.0);
  CHECK(out.at("z").is_null());
}

// [utest->req~eval-input-validation~1]
TEST_CASE("eval registry: a field of the wrong kind, shape or size is refused naming the field and the place",
          "[oracle][eval]") {
  oracle::EvalItem item = registry_probe_item(registry_probe_set_y);
  item.inputs.push_back(oracle::boolean("flag", "a flag"));
  nlohmann::json in = registry_probe_input();
  in["flag"] = true;
  CHECK(oracle::evaluate(item, in).at("y").get<double>() == 1.0);
  in["flag"] = 1;
  CHECK(registry_probe_error(item, in) == "eval probe: input 'flag' must be true or false, got 1");
  in["flag"] = false;
  in["v"] = 3.0;
  CHECK(registry_probe_error(item, in) == "eval probe: input 'v' must be an array, got 3.0");
  in["v"] = {1.0, 2.0, 3.0};
  CHECK(registry_probe_error(item, in) == "eval probe: input 'v' has 3 entries, expected 2");
  in["v"] = {1.0, 2.0};
  in["M"] = nlohmann::json::parse("[1.0]");
  CHECK(registry_probe_error(item, in) == "eval probe: input 'M' [0] must be an array, got 1.0");
  in["M"] = nlohmann::json::parse(R"([[1.0, "a"]])");
  CHECK(registry_probe_error(item, in) == "eval probe: input 'M' [0][1] must be a number, got \"a\"");
  // n + 1 columns for n = 1 row: three columns do not fit.
  in["M"] = nlohmann::json::parse(R"([[1.0, 2.0, 3.0]])");
  CHECK(registry_probe_error(item, in) == "eval probe: input 'M' has 3 columns, expected n+1 = 2 (n = 1 from 'M')");
  in["M"] = nlohmann::json::array();
  CHECK(registry_probe_error(item, in) == "eval probe: input 'M' has 0 rows, expected n with n >= 1");
  in["M"] = nlohmann::json::parse("[[1.0, 2.0]]");
  in["L"] = nlohmann::json::parse(R"([[1.0], []])");
  CHECK(registry_probe_error(item, in) == "eval probe: input 'L' [1] is empty");
  in["L"] = nlohmann::json::parse(R"([[1.0], 2.0])");
  CHECK(registry_probe_error(item, in) == "eval probe: input 'L' [1] must be an array, got 2.0");
  in["L"] = nlohmann::json::array();
  CHECK(registry_probe_error(item, in) == "eval probe: input 'L' has 0 vectors, expected m with m >= 1");
  in["L"] = nlohmann::json::parse("[[1.0]]");
  in["x"] = 1.5;
  CHECK(registry_probe_error(item, in) == "eval probe: input 'x' = 1.5 is out of range (must be in [-1, 1])");
}

// [utest->req~eval-registry~1]
TEST_CASE(
    "eval registry: an output that is unset, undeclared or not finite, and a library error, are reported "
    "under the item's name",
    "[oracle][eval]") {
  const nlohmann::json in = registry_probe_input();
  const oracle::EvalItem unset = registry_probe_item([](const oracle::Inputs&, oracle::Outputs&) {});
  CHECK_THROWS_AS(oracle::evaluate(unset, in), std::logic_error);
  CHECK_THROWS_WITH(oracle::evaluate(unset, in), Contains("eval probe: output 'y' was not set"));
  const oracle::EvalItem undeclared = registry_probe_item([](const oracle::Inputs& i, oracle::Outputs& out) {
    registry_probe_set_y(i, out);
    out.set("extra", true);
  });
  CHECK_THROWS_WITH(oracle::evaluate(undeclared, in), Contains("eval probe: output 'extra' is not declared"));
  // y is not nullable: null is not a value.
  const oracle::EvalItem null_y = registry_probe_item([](const oracle::Inputs&, oracle::Outputs& out) {
    out.set("y", std::optional<double>());
    out.set("z", std::optional<double>(1.0));
  });
  CHECK(registry_probe_error(null_y, in) == "eval probe: output 'y' is not finite for this input");
  // A NaN inside a vector output; no arithmetic on it (the constant only), so the traps stay on.
  oracle::EvalItem nan_vector = registry_probe_item([](const oracle::Inputs& i, oracle::Outputs& out) {
    registry_probe_set_y(i, out);
    out.set_matrix("w", Eigen::Matrix2d::Identity());
    out.set_vector("u", Eigen::Vector2d(1.0, std::numeric_limits<double>::quiet_NaN()));
  });
  nan_vector.outputs.push_back(oracle::matrix("w", "2", "2", "1", "identity"));
  nan_vector.outputs.push_back(oracle::vector("u", "2", "1", "with a NaN"));
  CHECK(registry_probe_error(nan_vector, in) == "eval probe: output 'u' is not finite for this input");
  const oracle::EvalItem refused =
      registry_probe_item([](const oracle::Inputs&, oracle::Outputs&) { throw andi::Error("not Hurwitz: pole at 1"); });
  CHECK(registry_probe_error(refused, in) == "eval probe: not Hurwitz: pole at 1");
  const oracle::EvalItem own =
      registry_probe_item([](const oracle::Inputs& i, oracle::Outputs&) { i.refuse("x", "is refused by the item"); });
  CHECK(registry_probe_error(own, in) == "eval probe: input 'x' = 0.5 is refused by the item");
}

// [utest->req~eval-registry~1]
TEST_CASE("eval registry: ranges, sizes and shapes print as the schema states them", "[oracle][eval]") {
  using oracle::Range;
  CHECK(Range::any().text().empty());
  CHECK(Range::any().contains(-1e300));
  CHECK(Range::closed(0.0, 20000.0).text() == "in [0, 20000]");
  const Range open{0.0, 1.0, true, true};
  CHECK(open.text() == "in (0, 1)");
  CHECK_FALSE(open.contains(0.0));
  CHECK(open.contains(0.5));
  CHECK_FALSE(open.contains(1.0));
  CHECK(Range::above(2.0).text() == "> 2");
  CHECK(Range::non_negative().text() == ">= 0");
  const Range below{std::nullopt, 3.0, false, true}, at_most{std::nullopt, 3.0, false, false};
  CHECK(below.text() == "< 3");
  CHECK_FALSE(below.contains(3.0));
  CHECK(at_most.text() == "<= 3");
  CHECK(at_most.contains(3.0));
  CHECK_FALSE(at_most.contains(3.5));

  CHECK(oracle::Dim::parse("n1+1").symbol == "n1");
  CHECK(oracle::Dim::parse("n1+1").value == 1);
  CHECK(oracle::Dim::parse("n1+1").text() == "n1+1");
  CHECK(oracle::Dim::parse("3").symbol.empty());
  CHECK(oracle::Dim::parse("3").text() == "3");
  CHECK(oracle::Dim::parse("n").text() == "n");

  const oracle::EvalItem item = registry_probe_item(registry_probe_set_y);
  CHECK(item.inputs[0].shape_text() == "scalar");
  CHECK(item.inputs[1].shape_text() == "2");
  CHECK(item.inputs[2].shape_text() == "n x n+1");
  CHECK(item.inputs[3].shape_text() == "m vectors, r entries in all");
  CHECK(oracle::boolean("b", "a flag").shape_text() == "scalar");
  oracle::FieldSpec unknown = item.inputs[0];
  unknown.kind = static_cast<oracle::FieldKind>(9);
  CHECK(unknown.shape_text() == "?");

  const nlohmann::json schema = oracle::item_schema(item);
  CHECK(schema.at("inputs")[0].at("range").get<std::string>() == "in [-1, 1]");
  CHECK_FALSE(schema.at("inputs")[1].contains("range"));
  CHECK(schema.at("inputs")[3].at("kind").get<std::string>() == "vector list");
  CHECK(schema.at("outputs")[1].at("nullable").get<bool>());
  CHECK_FALSE(schema.at("outputs")[0].contains("nullable"));
  oracle::EvalItem odd = item;
  odd.inputs[0].kind = static_cast<oracle::FieldKind>(9);
  CHECK(oracle::item_schema(odd).at("inputs")[0].at("kind").get<std::string>() == "?");
}
