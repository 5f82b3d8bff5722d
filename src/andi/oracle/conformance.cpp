#include "andi/oracle/conformance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace andi::oracle {
namespace {

std::string format_number(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

nlohmann::json tolerance_json(const VectorTolerance& t) {
  return {{"rtol", t.rtol},
          {"atol", t.atol},
          {"rule", "per output field: max |x - ref| <= atol + rtol * max |ref|"},
          {"reason", t.reason}};
}

// Pairs of numbers of two JSON values of the same shape; a shape, boolean or null difference is
// a problem sentence.
struct Flattened {
  std::vector<double> expected;
  std::vector<double> actual;
  std::optional<std::string> problem;
};

void flatten(const nlohmann::json& e, const nlohmann::json& a, const std::string& where, Flattened& out) {
  if (out.problem) return;
  if (e.is_array()) {
    if (!a.is_array() || a.size() != e.size()) {
      out.problem = where + " has " + (a.is_array() ? std::to_string(a.size()) + " entries" : "no array") +
                    ", expected " + std::to_string(e.size()) + " entries";
      return;
    }
    for (std::size_t i = 0; i < e.size(); ++i) {
      std::string entry = where;
      entry += '[';
      entry += std::to_string(i);
      entry += ']';
      flatten(e[i], a[i], entry, out);
    }
  } else if (e.is_number()) {
    if (!a.is_number()) {
      out.problem = where + " is " + a.dump() + ", expected a number";
      return;
    }
    out.expected.push_back(e.get<double>());
    out.actual.push_back(a.get<double>());
  } else if (e != a) {  // booleans and null compare exactly
    out.problem = where + " is " + a.dump() + ", expected " + e.dump();
  }
}

// The "name" of a vector entry; empty when the entry is not an object with a string "name" (a
// file another tool wrote may hold anything there, dsn~json-errors-name-the-place~1).
std::string name_of(const nlohmann::json& v) {
  if (!v.is_object() || !v.contains("name") || !v["name"].is_string()) return {};
  return v["name"].get<std::string>();
}

}  // namespace

// [impl->req~conformance-vectors~1]
// [impl->dsn~conformance-vector-generation~1]
nlohmann::json make_vector_file(const EvalItem& item, const std::string& generated_by) {
  nn::SeededUniform draw(kVectorSeed);
  nlohmann::json vectors = nlohmann::json::array();
  for (const VectorCase& c : item.vectors(draw)) {
    vectors.push_back({{"name", c.name}, {"input", c.input}, {"output", evaluate(item, c.input)}});
  }
  if (vectors.size() < kMinimumVectors) {
    throw std::logic_error("eval " + item.id + ": the generator gives " + std::to_string(vectors.size()) +
                           " vectors, fewer than " + std::to_string(kMinimumVectors));
  }
  return {{"item", item.id},
          {"title", item.title},
          {"spec", item.spec_items},
          {"generated_by", generated_by},
          {"seed", kVectorSeed},
          {"tolerance", tolerance_json(item.tolerance)},
          {"vectors", vectors}};
}

// [impl->req~conform~1]
// [impl->dsn~conform-tolerance~1]
VectorResult compare_outputs(const std::string& vector, const nlohmann::json& expected, const nlohmann::json& actual,
                             const VectorTolerance& tolerance) {
  VectorResult r{vector, "", 0.0, 0.0, {}};
  if (!expected.is_object() || !actual.is_object()) {
    r.problems.push_back("the output is not a JSON object");
    return r;
  }
  for (const auto& [name, value] : expected.items()) {
    if (!actual.contains(name)) {
      r.problems.push_back("field '" + name + "' is missing");
      continue;
    }
    Flattened f;
    flatten(value, actual.at(name), "field '" + name + "'", f);
    if (f.problem) {
      r.problems.push_back(*f.problem);
      continue;
    }
    double scale = 0.0, error = 0.0;
    for (std::size_t i = 0; i < f.expected.size(); ++i) {
      scale = std::max(scale, std::abs(f.expected[i]));
      error = std::max(error, std::abs(f.actual[i] - f.expected[i]));
    }
    const double allowed = tolerance.atol + tolerance.rtol * scale;
    const double ratio = error == 0.0 ? 0.0 : error / allowed;
    if (r.worst_field.empty() || ratio > r.worst_ratio) {
      r.worst_field = name;
      r.worst_ratio = ratio;
      r.worst_error = error;
    }
  }
  for (const auto& [name, value] : actual.items()) {
    if (!expected.contains(name)) r.problems.push_back("unexpected field '" + name + "'");
  }
  return r;
}

bool ItemConformance::ok() const {
  return problems.empty() && std::all_of(vectors.begin(), vectors.end(), [](const VectorResult& v) { return v.ok(); });
}

const VectorResult* ItemConformance::worst() const {
  const VectorResult* w = nullptr;
  for (const auto& v : vectors) {
    if (!w || v.worst_ratio > w->worst_ratio) w = &v;
  }
  return w;
}

// [impl->req~conform~1]
// [impl->dsn~json-errors-name-the-place~1]
ItemConformance conform_vector_file(const nlohmann::json& file, const std::string& source, const nlohmann::json* results) {
  if (!file.is_object() || !file.contains("item") || !file["item"].is_string() || !file.contains("vectors") ||
      !file["vectors"].is_array()) {
    throw EvalInputError(source + ": not a vector file (an object with \"item\" and \"vectors\")");
  }
  const EvalItem& item = find_item(file["item"].get<std::string>());
  ItemConformance out{source, item.id, {}, {}};
  if (file["vectors"].empty()) throw EvalInputError(source + ": no vectors");
  if (!file.contains("tolerance") || file["tolerance"] != tolerance_json(item.tolerance)) {
    out.problems.push_back("the file's tolerance is not the registry's: regenerate it with andi eval " + item.id +
                           " --make-vectors");
  }
  if (results && (!results->is_object() || !results->contains("vectors") || !(*results)["vectors"].is_array())) {
    throw EvalInputError(source + ": the results are not a vector file (an object with \"vectors\")");
  }
  for (const auto& v : file["vectors"]) {
    const std::string named = name_of(v);
    const std::string name = named.empty() ? "(unnamed)" : named;
    if (!v.is_object() || !v.contains("input") || !v.contains("output")) {
      out.vectors.push_back({name, "", 0.0, 0.0, {"the vector has no input or no output"}});
      continue;
    }
    nlohmann::json actual;
    if (results) {
      const auto& candidates = (*results)["vectors"];
      const auto it = std::find_if(candidates.begin(), candidates.end(),
                                   [&](const nlohmann::json& c) { return name_of(c) == name; });
      if (it == candidates.end() || !it->contains("output")) {
        out.vectors.push_back({name, "", 0.0, 0.0, {"no output for this vector in the results"}});
        continue;
      }
      actual = (*it)["output"];
    } else {
      try {
        actual = evaluate(item, v["input"]);
      } catch (const EvalInputError& e) {
        out.vectors.push_back({name, "", 0.0, 0.0, {std::string("the input is refused: ") + e.what()}});
        continue;
      }
    }
    out.vectors.push_back(compare_outputs(name, v["output"], actual, item.tolerance));
  }
  return out;
}

// [impl->req~conform~1]
std::string format_conformance(const std::vector<ItemConformance>& items) {
  std::ostringstream out;
  std::size_t failed_items = 0, vectors = 0;
  for (const auto& it : items) {
    vectors += it.vectors.size();
    failed_items += it.ok() ? 0 : 1;
    std::size_t failed = 0;
    for (const auto& v : it.vectors) failed += v.ok() ? 0 : 1;
    out << (it.ok() ? "ok   " : "FAIL ") << it.item << ": " << it.vectors.size() << " vectors, " << failed << " failed";
    if (const VectorResult* w = it.worst(); w && w->worst_ratio == 0.0) {
      out << "; every number identical";
    } else if (w && !w->worst_field.empty()) {
      out << "; worst: vector '" << w->vector << "', field '" << w->worst_field << "', |error| "
          << format_number(w->worst_error) << " (" << format_number(w->worst_ratio) << " x its tolerance)";
    }
    out << "  [" << it.source << "]\n";
    for (const auto& p : it.problems) out << "     " << it.item << ": " << p << "\n";
    for (const auto& v : it.vectors) {
      if (v.ok()) continue;
      out << "     " << it.item << " vector '" << v.vector << "':";
      for (const auto& p : v.problems) out << " " << p << ";";
      if (v.worst_ratio > 1.0) {
        out << " field '" << v.worst_field << "' |error| " << format_number(v.worst_error) << " = "
            << format_number(v.worst_ratio) << " x its tolerance";
      }
      out << "\n";
    }
  }
  out << "conform: " << items.size() << " items, " << vectors << " vectors, " << failed_items << " items failed\n";
  return out.str();
}

}  // namespace andi::oracle
