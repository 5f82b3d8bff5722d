// Conformance vectors and their check (req~conformance-vectors~1, req~conform~1,
// dsn~conform-tolerance~1): generation, seeded defects, the tolerance against rounding.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"

#ifndef ANDI_GOLDEN_VECTORS
#error "ANDI_GOLDEN_VECTORS must name golden/vectors"
#endif

namespace {

using andi::oracle::conform_vector_file;
using andi::oracle::find_item;
using andi::oracle::make_vector_file;
using Catch::Matchers::Contains;

nlohmann::json vectors_of(const std::string& item) { return make_vector_file(find_item(item), "test"); }

// The entry of largest magnitude of a (nested) numeric JSON value, as a pointer into it.
nlohmann::json* largest_entry(nlohmann::json& v) {
  if (v.is_number()) return &v;
  if (!v.is_array()) return nullptr;  // booleans and null
  nlohmann::json* best = nullptr;
  for (auto& e : v) {
    nlohmann::json* candidate = largest_entry(e);
    if (candidate && (!best || std::abs(candidate->get<double>()) > std::abs(best->get<double>()))) best = candidate;
  }
  return best;
}

// Every number of a JSON value times (1 + k eps) with k = +-4 chosen by a mantissa bit of the
// number itself (equal numbers, such as the two halves of a symmetric matrix, move alike).
void nudge(nlohmann::json& v) {
  if (v.is_array() || v.is_object()) {
    for (auto& e : v) nudge(e);
  } else if (v.is_number()) {
    const double x = v.get<double>();
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    const double k = (bits >> 7) & 1u ? 4.0 : -4.0;
    v = x * (1.0 + k * std::numeric_limits<double>::epsilon());
  }
}

}  // namespace

// [utest->req~conformance-vectors~1]
TEST_CASE("conformance vectors: every item has at least 20 named vectors, reproducibly", "[oracle][conform]") {
  for (const auto& item : andi::oracle::eval_items()) {
    INFO(item.id);
    const nlohmann::json file = make_vector_file(item, "test");
    CHECK(file["vectors"].size() >= andi::oracle::kMinimumVectors);
    std::set<std::string> names;
    for (const auto& v : file["vectors"]) names.insert(v["name"].get<std::string>());
    CHECK(names.size() == file["vectors"].size());
    CHECK(file == make_vector_file(item, "test"));  // the same seed, the same file
    CHECK(conform_vector_file(file, item.id).ok());
  }
}

// [utest->req~conformance-vectors~1]
TEST_CASE("conformance vectors: every registry item ships a file in golden/vectors", "[oracle][conform]") {
  for (const auto& item : andi::oracle::eval_items()) {
    INFO(item.id);
    const auto path = std::filesystem::path(ANDI_GOLDEN_VECTORS) / (item.id + ".json");
    REQUIRE(std::filesystem::exists(path));
    const auto file = nlohmann::json::parse(andi::read_text_file(path));
    CHECK(file["item"] == item.id);
    CHECK(file["seed"] == andi::oracle::kVectorSeed);
  }
}

// [utest->req~conform~1]
TEST_CASE("conform: a sign flipped in a vector's output or input is caught and named", "[oracle][conform]") {
  nlohmann::json file = vectors_of("fig3");
  REQUIRE(file["vectors"][1]["name"] == "inside the disc: unchanged");
  file["vectors"][1]["output"]["yaw_rad"] = -file["vectors"][1]["output"]["yaw_rad"].get<double>();
  auto result = conform_vector_file(file, "fig3.json");
  CHECK_FALSE(result.ok());
  REQUIRE(result.worst() != nullptr);
  CHECK(result.worst()->vector == "inside the disc: unchanged");
  CHECK(result.worst()->worst_field == "yaw_rad");
  CHECK(result.worst()->worst_ratio > 1e6);
  CHECK_THAT(andi::oracle::format_conformance({result}),
             Contains("FAIL fig3") && Contains("vector 'inside the disc: unchanged': field 'yaw_rad'"));

  nlohmann::json input_flipped = vectors_of("eq14");
  auto& A = input_flipped["vectors"][5]["input"]["A"][0][0];
  A = -A.get<double>();
  // Either the flipped matrix is refused (not Hurwitz) or its P differs: the vector fails.
  CHECK_FALSE(conform_vector_file(input_flipped, "eq14.json").ok());
}

// [utest->req~conform~1]
// [utest->dsn~conform-tolerance~1]
TEST_CASE("conform: a field perturbed by 1e-6 of its size is caught in every item", "[oracle][conform]") {
  // A change of 1e-6 |x| exceeds the allowance 1e-15 + 1e-9 |x| once |x| > 1e-9; fields whose
  // largest entry is below 1e-6 (saturated slopes) are skipped, keeping three decades of margin.
  std::size_t perturbed = 0;
  for (const auto& item : andi::oracle::eval_items()) {
    nlohmann::json file = make_vector_file(item, "test");
    for (std::size_t k = 0; k < file["vectors"].size(); ++k) {
      auto& output = file["vectors"][k]["output"];
      for (auto& [name, value] : output.items()) {
        nlohmann::json* entry = largest_entry(value);
        if (!entry || std::abs(entry->get<double>()) < 1e-6) continue;
        ++perturbed;
        const double original = entry->get<double>();
        *entry = original * (1.0 + 1e-6);
        const auto result = conform_vector_file(file, item.id);
        INFO(item.id << " vector " << k << " field " << name);
        CHECK_FALSE(result.ok());
        CHECK(result.vectors[k].worst_field == name);
        *entry = original;
      }
    }
  }
  CHECK(perturbed > 1000);
}

// [utest->req~conform~1]
TEST_CASE("conform: a missing, an unexpected or a reshaped field fails the vector", "[oracle][conform]") {
  nlohmann::json file = vectors_of("eq13");
  file["vectors"][2]["output"].erase("W_dot");
  auto result = conform_vector_file(file, "eq13.json");
  CHECK_FALSE(result.ok());
  CHECK_THAT(result.vectors[2].problems.at(0), Contains("unexpected field 'W_dot'"));

  // Another implementation's results without the field.
  const nlohmann::json expected = vectors_of("eq13");
  nlohmann::json results = expected;
  results["vectors"][3]["output"].erase("V_next");
  result = conform_vector_file(expected, "eq13.json", &results);
  CHECK_FALSE(result.ok());
  CHECK_THAT(result.vectors[3].problems.at(0), Contains("field 'V_next' is missing"));

  results = expected;
  results["vectors"][4]["output"]["r"] = 1.0;
  result = conform_vector_file(expected, "eq13.json", &results);
  CHECK_THAT(result.vectors[4].problems.at(0), Contains("field 'r' has no array"));

  nlohmann::json aero = vectors_of("aero-buildup");
  aero["vectors"][3]["output"]["alpha_clamped"] = false;
  result = conform_vector_file(aero, "aero-buildup.json");
  CHECK_THAT(result.vectors[3].problems.at(0), Contains("field 'alpha_clamped' is true, expected false"));
}

// [utest->req~conform~1]
TEST_CASE("conform: another implementation's results, matched by name; a missing vector fails", "[oracle][conform]") {
  const nlohmann::json expected = vectors_of("eq74");
  nlohmann::json results{{"item", "eq74"}, {"vectors", nlohmann::json::array()}};
  // Their order need not be ours, and their numbers may differ by rounding.
  for (auto it = expected["vectors"].rbegin(); it != expected["vectors"].rend(); ++it) {
    nlohmann::json output = (*it)["output"];
    auto& q = output["Q"][0][0];
    q = q.get<double>() * (1.0 + 1e-14);
    results["vectors"].push_back({{"name", (*it)["name"]}, {"output", output}});
  }
  CHECK(conform_vector_file(expected, "eq74.json", &results).ok());
  results["vectors"].erase(results["vectors"].begin());
  const auto result = conform_vector_file(expected, "eq74.json", &results);
  CHECK_FALSE(result.ok());
  CHECK_THAT(result.vectors.back().problems.at(0), Contains("no output for this vector in the results"));
}

// [utest->req~conform~1]
TEST_CASE("conform: a stale tolerance and an unusable file are reported", "[oracle][conform]") {
  nlohmann::json file = vectors_of("eq73");
  file["tolerance"]["rtol"] = 1e-3;
  const auto result = conform_vector_file(file, "eq73.json");
  CHECK_FALSE(result.ok());
  CHECK_THAT(result.problems.at(0), Contains("tolerance is not the registry's"));
  CHECK_THROWS_AS(conform_vector_file(nlohmann::json::array(), "x.json"), andi::oracle::EvalInputError);
  CHECK_THROWS_WITH(conform_vector_file({{"item", "eq99"}, {"vectors", {1}}}, "x.json"), Contains("unknown item 'eq99'"));
}

// [utest->dsn~conform-tolerance~1]
TEST_CASE("conform: the tolerance is far above rounding", "[oracle][conform]") {
  // Every input of every vector moved by 4 ulps: a proxy for another implementation's rounding
  // (a backward-stable evaluation is the exact one at inputs that close). No field may move by
  // more than 1e-2 of its tolerance.
  double worst = 0.0;
  std::string where;
  for (const auto& item : andi::oracle::eval_items()) {
    const nlohmann::json file = make_vector_file(item, "test");
    for (const auto& v : file["vectors"]) {
      nlohmann::json input = v["input"];
      nudge(input);
      const auto r = andi::oracle::compare_outputs(v["name"], v["output"], andi::oracle::evaluate(item, input), item.tolerance);
      if (r.worst_ratio > worst) {
        worst = r.worst_ratio;
        where = item.id + " '" + v["name"].get<std::string>() + "' " + r.worst_field;
      }
    }
  }
  INFO("largest change over tolerance: " << worst << " at " << where);
  CHECK(worst < 1e-2);
}

// A vector file another tool wrote may hold anything where a vector should be: an entry that is
// not an object, or a name that is not a string, fails that vector instead of escaping as
// nlohmann's type_error (found while checking the JSON readers for finding F2).
// [utest->dsn~json-errors-name-the-place~1]
TEST_CASE("conform: a vector or a result that is not an object fails its vector, nothing escapes",
          "[oracle][conform][robustness]") {
  nlohmann::json file = vectors_of("eq74");
  file["vectors"].push_back(5);
  file["vectors"].push_back({{"name", 7}, {"input", {}}, {"output", {}}});
  const auto own = conform_vector_file(file, "eq74.json");
  CHECK_FALSE(own.ok());
  CHECK_THAT(own.vectors.at(own.vectors.size() - 2).problems.at(0), Contains("no input or no output"));
  CHECK(own.vectors.back().vector == "(unnamed)");
  nlohmann::json results{{"vectors", {5, {{"name", 3}}, "x"}}};
  const auto theirs = conform_vector_file(vectors_of("eq74"), "eq74.json", &results);
  CHECK_FALSE(theirs.ok());
  CHECK_THAT(theirs.vectors.front().problems.at(0), Contains("no output for this vector in the results"));
}
