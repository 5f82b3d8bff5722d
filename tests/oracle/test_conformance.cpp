// Conformance vectors and their check (req~conformance-vectors~1, req~conform~1,
// dsn~conform-tolerance~1): generation, seeded defects, the tolerance against rounding.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "andi/core/text_file.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/oracle/conformance.hpp"
#include "support/fp_traps.hpp"

namespace linalg = andi::linalg;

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
TEST_CASE("conform: another implementation's results, matched by name, a missing vector fails", "[oracle][conform]") {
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
  CHECK_THROWS_WITH(conform_vector_file({{"item", "eq99"}, {"vectors", {1}}}, "x.json"),
                    Contains("unknown item 'eq99'"));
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
      if (input.contains("mu")) input["mu"][0] = 1.0;  // the bias input is 1 by definition (eq10)
      const auto r =
          andi::oracle::compare_outputs(v["name"], v["output"], andi::oracle::evaluate(item, input), item.tolerance);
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

namespace {

// Another implementation's results: the library's outputs of `item`'s vectors, each passed
// through `change`.
template <typename Change>
nlohmann::json results_of(const nlohmann::json& file, Change change) {
  nlohmann::json results{{"item", file["item"]}, {"vectors", nlohmann::json::array()}};
  for (const auto& v : file["vectors"]) {
    nlohmann::json output = v["output"];
    change(output);
    results["vectors"].push_back({{"name", v["name"]}, {"output", output}});
  }
  return results;
}

}  // namespace

// Issue 20, finding 6: a NaN that another implementation wrote (Python's json.dump) compared
// as an error of 0, so the vector passed.
// [utest->req~conform~1]
TEST_CASE("conform: a NaN or an infinity in the results fails that vector, naming it", "[oracle][conform]") {
  const nlohmann::json file = vectors_of("fig3");
  nlohmann::json results = results_of(file, [](nlohmann::json&) {});
  REQUIRE(conform_vector_file(file, "fig3.json", &results).ok());
  results["vectors"][3]["output"]["yaw_rad"] = std::numeric_limits<double>::quiet_NaN();
  results["vectors"][5]["output"]["pitch_rad"] = -std::numeric_limits<double>::infinity();
  const auto result = conform_vector_file(file, "fig3.json", &results);
  CHECK_FALSE(result.ok());
  CHECK_FALSE(result.vectors[3].ok());
  CHECK_FALSE(result.vectors[5].ok());
  std::size_t failed = 0;
  for (const auto& v : result.vectors) failed += v.ok() ? 0 : 1;
  CHECK(failed == 2);
  const std::string report = andi::oracle::format_conformance({result});
  CHECK_THAT(report,
             Contains("vector '" + file["vectors"][3]["name"].get<std::string>() + "': field 'yaw_rad' is NaN"));
  CHECK_THAT(report, Contains("vector '" + file["vectors"][5]["name"].get<std::string>() +
                              "': field 'pitch_rad' is -Infinity"));
}

// Issue 20, finding 4: a name given twice used its first copy, a name not in the vector file and
// a results file of another item went unnoticed.
// [utest->req~conform~1]
TEST_CASE("conform: a duplicate name, an unknown name or another item in the results are findings",
          "[oracle][conform]") {
  const nlohmann::json file = vectors_of("fig3");
  const nlohmann::json clean = results_of(file, [](nlohmann::json&) {});
  REQUIRE(conform_vector_file(file, "fig3.json", &clean).ok());

  nlohmann::json twice = clean;
  nlohmann::json second = twice["vectors"][2];
  second["output"]["yaw_rad"] = 0.125;
  twice["vectors"].push_back(second);
  auto result = conform_vector_file(file, "fig3.json", &twice);
  CHECK_FALSE(result.ok());
  const std::string name2 = file["vectors"][2]["name"].get<std::string>();
  CHECK_THAT(andi::oracle::format_conformance({result}),
             Contains("vector '" + name2 + "' is given 2 times in the results"));

  nlohmann::json unknown = clean;
  unknown["vectors"].push_back({{"name", "no such vector"}, {"output", file["vectors"][0]["output"]}});
  result = conform_vector_file(file, "fig3.json", &unknown);
  CHECK_FALSE(result.ok());
  CHECK_THAT(andi::oracle::format_conformance({result}),
             Contains("the results hold vector 'no such vector', which is not in the vector file"));

  nlohmann::json other = clean;
  other["item"] = "eq10";
  result = conform_vector_file(file, "fig3.json", &other);
  CHECK_FALSE(result.ok());
  CHECK_THAT(andi::oracle::format_conformance({result}), Contains("the results file is for item 'eq10', not 'fig3'"));
}

// Issue 20, finding 7: a transposed T_a gave "22 failed; every number identical".
// [utest->req~conform~1]
TEST_CASE("conform: the summary names a transposed, sign-flipped or scaled field", "[oracle][conform]") {
  const nlohmann::json eq64 = vectors_of("eq64");
  const nlohmann::json transposed = results_of(eq64, [](nlohmann::json& output) {
    const nlohmann::json T = output["T_a"];
    nlohmann::json Tt = nlohmann::json::array();
    for (std::size_t j = 0; j < T[0].size(); ++j) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t i = 0; i < T.size(); ++i) row.push_back(T[i][j]);
      Tt.push_back(row);
    }
    output["T_a"] = Tt;
  });
  const auto t = conform_vector_file(eq64, "eq64.json", &transposed);
  const std::string n = std::to_string(eq64["vectors"].size());
  const std::string report = andi::oracle::format_conformance({t});
  CHECK_THAT(report, Contains("FAIL eq64: " + n + " vectors, " + n + " failed; field 'T_a' transposed in " + n +
                              " of " + n + " failed vectors"));
  CHECK_THAT(report, !Contains("every number identical"));

  const nlohmann::json eq74 = vectors_of("eq74");
  const nlohmann::json flipped = results_of(eq74, [](nlohmann::json& output) {
    for (auto& row : output["Q"]) {
      for (auto& x : row) x = -x.get<double>();
    }
  });
  CHECK_THAT(andi::oracle::format_conformance({conform_vector_file(eq74, "eq74.json", &flipped)}),
             Contains("field 'Q' sign flipped in"));
  const nlohmann::json doubled = results_of(eq74, [](nlohmann::json& output) {
    for (auto& row : output["Q"]) {
      for (auto& x : row) x = 2.0 * x.get<double>();
    }
  });
  CHECK_THAT(andi::oracle::format_conformance({conform_vector_file(eq74, "eq74.json", &doubled)}),
             Contains("field 'Q' scaled by 2 in"));
}

namespace {

// The 2-norm condition number of the Lyapunov operator P -> A^T P + P A, as the Kronecker
// matrix I (x) A^T + A^T (x) I (computed here, independently of the library).
double lyapunov_operator_condition(const nlohmann::json& A_json) {
  const auto n = static_cast<Eigen::Index>(A_json.size());
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j)
      A(i, j) = A_json[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += I(i, j) * A.transpose();
      K.block(i * n, j * n, n, n) += A(j, i) * I;
    }
  }
  const Eigen::VectorXd s = linalg::singular_values(K);
  return s(0) / s(s.size() - 1);
}

// The number after `phrase` in `text` ("... condition at most 1e7 ..." -> 1e7), or nullopt.
std::optional<double> number_after(const std::string& text, const std::string& phrase) {
  const auto at = text.find(phrase);
  if (at == std::string::npos) return std::nullopt;
  return std::stod(text.substr(at + phrase.size()));
}

}  // namespace

// Issue 20, finding 2: the class said "entries O(1..100), Lyapunov operator condition below
// 1e4", yet eq36 'random 14, k_obs 3.0' has a condition of 1.0e5 and thm1 'random 14' 2.7e6.
// [utest->dsn~conform-tolerance~1]
TEST_CASE("conform: a tolerance's stated Lyapunov condition holds for every vector of its items", "[oracle][conform]") {
  // The matrices whose Lyapunov equation each item solves (inputs or outputs).
  const std::map<std::string, std::vector<std::string>> lyapunov{
      {"eq14", {"A"}}, {"eq32", {"A_M"}}, {"eq36", {"A_tilde"}}, {"thm1", {"A_M", "A_tilde"}}};
  for (const auto& item : andi::oracle::eval_items()) {
    INFO(item.id << ": " << item.tolerance.reason);
    const auto it = lyapunov.find(item.id);
    const std::string& reason = item.tolerance.reason;
    const bool claims = reason.find("Lyapunov operator condition") != std::string::npos;
    CHECK(claims == (it != lyapunov.end()));  // the claim is made of the Lyapunov items, and only of them
    if (it == lyapunov.end()) continue;
    std::optional<double> bound = number_after(reason, "Lyapunov operator condition below ");
    if (!bound) bound = number_after(reason, "Lyapunov operator condition at most ");
    REQUIRE(bound);
    const nlohmann::json file = make_vector_file(item, "test");
    for (const auto& v : file["vectors"]) {
      double condition = 0.0;
      for (const auto& name : it->second) {
        const nlohmann::json& A = v["input"].contains(name) ? v["input"][name] : v["output"][name];
        condition = std::max(condition, lyapunov_operator_condition(A));
      }
      INFO("vector '" << v["name"].get<std::string>() << "': condition " << condition);
      CHECK(condition <= *bound);
      if (const auto entries = number_after(reason, "entries up to ")) {
        nlohmann::json output = v["output"];
        // The entries of the solves' matrices and vectors; scalars derived from them (thm1's
        // alpha = lambda_min(M) R^2, the radii) are not entries (alpha reaches 2.6e5 in clang's
        // thm1 vectors, which differ from GCC's: see golden/README.md).
        for (auto& [name, value] : output.items()) {
          if (!value.is_array()) continue;
          const nlohmann::json* largest = largest_entry(value);
          if (largest) CHECK(std::abs(largest->get<double>()) <= *entries);
        }
      }
      if (v.contains("lyapunov_condition")) {  // the file records it, to two digits
        CHECK(v["lyapunov_condition"].get<double>() == Approx(condition).epsilon(0.06));
      }
    }
  }
}

// Issue 20, finding 1: a peer computing the chord as sqrt(R^2 - p^2) gave yaw 0 at R = 1e155 and
// 1e-163 and passed; the extreme-radius vectors and fig3's tolerance now catch it.
// [utest->req~conform~1]
TEST_CASE("conform: fig3's extreme radii catch a chord computed from squares", "[oracle][conform]") {
  const nlohmann::json file = vectors_of("fig3");
  std::size_t extremes = 0;
  for (const auto& v : file["vectors"]) {
    if (v["name"].get<std::string>().rfind("extreme radius ", 0) != 0) continue;
    ++extremes;
    const double R = v["input"]["radius_rad"].get<double>();
    CHECK(std::abs(v["output"]["yaw_rad"].get<double>() - 0.8 * R) <= 8.0 * std::numeric_limits<double>::epsilon() * R);
  }
  CHECK(extremes >= 5);
  nlohmann::json results = results_of(file, [](nlohmann::json&) {});
  for (std::size_t k = 0; k < file["vectors"].size(); ++k) {
    const auto& in = file["vectors"][k]["input"];
    const double R = in["radius_rad"].get<double>();
    const double pitch = std::clamp(in["pitch_rad"].get<double>(), -R, R);
    double chord = 0.0;
    {
      const andi::testing::FpTrapsOff off;  // R^2 overflows at 1e155: the defect under test
      chord = std::sqrt(std::max(0.0, R * R - pitch * pitch));
    }
    results["vectors"][k]["output"] = {{"pitch_rad", pitch},
                                       {"yaw_rad", std::clamp(in["yaw_rad"].get<double>(), -chord, chord)}};
  }
  const auto result = conform_vector_file(file, "fig3.json", &results);
  std::size_t failed = 0;
  for (const auto& v : result.vectors) {
    if (v.ok()) continue;
    ++failed;
    CHECK(v.vector.rfind("extreme radius ", 0) == 0);
  }
  CHECK(failed >= 4);  // 1e155, 1e-160, 1e-163, 1e300, 1e-300 (1e-160 off by 1.4e-4 of itself)
}

// Issue 20, findings 5 and 8: a results file that cannot be used is its item's finding, every
// vector unchecked; some fields only.
// [utest->req~conform~1]
TEST_CASE("conform: an unusable results file and a comparison of some fields", "[oracle][conform]") {
  const nlohmann::json file = vectors_of("fig3");
  const auto missing = andi::oracle::conform_without_results(file, "fig3.json", "no results file 'r/fig3.json'");
  CHECK_FALSE(missing.ok());
  const std::string n = std::to_string(file["vectors"].size());
  CHECK_THAT(andi::oracle::format_conformance({missing}),
             Contains("FAIL fig3: " + n + " vectors, none checked") &&
                 Contains("fig3: no results file 'r/fig3.json'") &&
                 Contains("conform: 1 items, " + n + " vectors, 1 items failed"));
  const nlohmann::json not_results = nlohmann::json::array();
  CHECK_THAT(andi::oracle::format_conformance({conform_vector_file(file, "fig3.json", &not_results)}),
             Contains("none checked") && Contains("the results are not a results file"));

  nlohmann::json flipped = results_of(file, [](nlohmann::json& output) { output["yaw_rad"] = 1.0; });
  CHECK_FALSE(conform_vector_file(file, "fig3.json", &flipped).ok());
  const auto pitch_only = conform_vector_file(file, "fig3.json", &flipped, {"pitch_rad"});
  CHECK(pitch_only.ok());
  CHECK_THAT(andi::oracle::format_conformance({pitch_only}), Contains("0 failed (fields pitch_rad only)"));
  flipped["vectors"][0]["output"].erase("yaw_rad");  // a field not compared may be absent
  CHECK(conform_vector_file(file, "fig3.json", &flipped, {"pitch_rad"}).ok());
  CHECK_THROWS_WITH(conform_vector_file(file, "fig3.json", &flipped, {"roll_rad"}),
                    Contains("'roll_rad' is not an output of fig3 (the outputs are pitch_rad, yaw_rad)"));
}

// Issue 20, finding 2: each Lyapunov vector records its condition.
// [utest->dsn~conform-tolerance~1]
TEST_CASE("conform: every vector of a Lyapunov item records its condition, no other does", "[oracle][conform]") {
  for (const auto& item : andi::oracle::eval_items()) {
    INFO(item.id);
    const nlohmann::json file = make_vector_file(item, "test");
    const bool lyapunov = item.tolerance.reason.find("Lyapunov operator condition") != std::string::npos;
    for (const auto& v : file["vectors"]) CHECK(v.contains("lyapunov_condition") == lyapunov);
  }
}

// Issue 20, finding 3: every printed_* and repaired_* radius and margin of thm1 was null in all 22
// vectors, so a peer that answered null everywhere passed.
// [utest->req~conformance-vectors~1]
TEST_CASE("conformance vectors: every nullable output is a number in some vector, so null everywhere fails",
          "[oracle][conform]") {
  for (const auto& item : andi::oracle::eval_items()) {
    const nlohmann::json file = vectors_of(item.id);
    std::vector<std::string> nullable;
    for (const auto& field : item.outputs) {
      if (!field.nullable) continue;
      nullable.push_back(field.name);
      std::size_t numbers = 0;
      for (const auto& v : file["vectors"]) numbers += v["output"][field.name].is_number() ? 1 : 0;
      INFO(item.id << " output '" << field.name << "'");
      CHECK(numbers >= 1);
    }
    if (nullable.empty()) continue;
    const nlohmann::json all_null = results_of(file, [&](nlohmann::json& output) {
      for (const auto& name : nullable) output[name] = nullptr;
    });
    INFO(item.id << ": a peer answering null for every nullable output");
    CHECK_FALSE(conform_vector_file(file, item.id + ".json", &all_null).ok());
  }
}

// [utest->req~conformance-vectors~1]
TEST_CASE(
    "conformance vectors: thm1's Assumption 5 and beta < alpha margins hold in some vector and fail in another, "
    "in every reading",
    "[oracle][conform]") {
  const nlohmann::json file = vectors_of("thm1");
  for (const char* reading : {"printed", "repaired", "quadratic"}) {
    for (const char* margin : {"_assumption5_margin", "_beta_below_alpha_margin"}) {
      const std::string field = std::string(reading) + margin;
      std::size_t holds = 0;
      std::size_t fails = 0;
      for (const auto& v : file["vectors"]) {
        if (!v["output"][field].is_number()) continue;
        (v["output"][field].get<double>() > 0.0 ? holds : fails) += 1;
      }
      INFO(field << ": holds in " << holds << ", fails in " << fails);
      CHECK(holds >= 1);
      CHECK(fails >= 1);
    }
  }
}
