#include "andi/oracle/conformance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "andi/linalg/spectra.hpp"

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

// A JSON value as a message shows it: nlohmann writes a non-finite double as null, here it is
// NaN, Infinity or -Infinity as the results file had it.
std::string describe(const nlohmann::json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double x = v.get<double>();
    return std::isnan(x) ? "NaN" : (x > 0 ? "Infinity" : "-Infinity");
  }
  return v.dump();
}

// Pairs of numbers of two JSON values of the same shape; a shape, boolean or null difference, or
// a number that is not finite, is a problem sentence.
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
    if (!a.is_number() || !std::isfinite(a.get<double>())) {
      out.problem = where + " is " + describe(a) + ", expected " + (a.is_number() ? e.dump() : "a number");
      return;
    }
    out.expected.push_back(e.get<double>());
    out.actual.push_back(a.get<double>());
  } else if (e != a) {  // booleans and null compare exactly
    out.problem = where + " is " + describe(a) + ", expected " + e.dump();
  }
}

// The largest error of `actual` against `expected` over the allowance, or nullopt when they do
// not have the same shape (or differ in a boolean, a null, a non-finite number).
std::optional<double> ratio_of(const nlohmann::json& expected, const nlohmann::json& actual, const VectorTolerance& t) {
  Flattened f;
  flatten(expected, actual, "", f);
  if (f.problem) return std::nullopt;
  double scale = 0.0, error = 0.0;
  for (std::size_t i = 0; i < f.expected.size(); ++i) {
    scale = std::max(scale, std::abs(f.expected[i]));
    error = std::max(error, std::abs(f.actual[i] - f.expected[i]));
  }
  return error == 0.0 ? 0.0 : error / (t.atol + t.rtol * scale);
}

// `v` with every number multiplied by `factor`.
nlohmann::json scaled(const nlohmann::json& v, double factor) {
  if (v.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : v) out.push_back(scaled(e, factor));
    return out;
  }
  return v.is_number() ? nlohmann::json(factor * v.get<double>()) : v;
}

// The transpose of a matrix (an array of rows of equal length), or nullopt.
std::optional<nlohmann::json> transposed(const nlohmann::json& m) {
  if (!m.is_array() || m.empty() || !m[0].is_array() || m[0].empty()) return std::nullopt;
  for (const auto& row : m) {
    if (!row.is_array() || row.size() != m[0].size()) return std::nullopt;
  }
  nlohmann::json t = nlohmann::json::array();
  for (std::size_t j = 0; j < m[0].size(); ++j) {
    nlohmann::json row = nlohmann::json::array();
    for (const auto& r : m) row.push_back(r[j]);
    t.push_back(row);
  }
  return t;
}

// The number of largest magnitude in `e`, and the number at its place in `a` (same shapes).
void largest_pair(const nlohmann::json& e, const nlohmann::json& a, double& best_e, double& best_a) {
  if (e.is_array() && a.is_array() && e.size() == a.size()) {
    for (std::size_t i = 0; i < e.size(); ++i) largest_pair(e[i], a[i], best_e, best_a);
  } else if (e.is_number() && a.is_number() && std::abs(e.get<double>()) > std::abs(best_e)) {
    best_e = e.get<double>();
    best_a = a.get<double>();
  }
}

// What a failing field's numbers are, when it is one of the structural mistakes an
// implementation makes: a transposed matrix, a flipped sign, a constant factor. Checked under
// the same tolerance as the field itself.
std::optional<std::string> structure_of(const nlohmann::json& expected, const nlohmann::json& actual,
                                        const VectorTolerance& t) {
  const auto within = [&](const nlohmann::json& candidate) {
    const auto r = ratio_of(candidate, actual, t);
    return r && *r <= 1.0;
  };
  if (const auto T = transposed(expected); T && *T != expected && within(*T)) return std::string("transposed");
  double e = 0.0, a = 0.0;
  largest_pair(expected, actual, e, a);
  if (e == 0.0 || !std::isfinite(a) || a == 0.0) return std::nullopt;
  if (within(scaled(expected, -1.0))) return std::string("sign flipped");
  // A factor beyond 1e12 either way is not a units slip; the test keeps the division finite.
  const bool huge = std::abs(e) >= 1.0 ? std::abs(a) / std::abs(e) > 1e12 : std::abs(a) > 1e12 * std::abs(e);
  const bool tiny = std::abs(a) >= 1.0 ? std::abs(e) / std::abs(a) > 1e12 : std::abs(e) > 1e12 * std::abs(a);
  if (huge || tiny) return std::nullopt;
  // A factor says something only of a field of several nonzero numbers (any single number is some
  // multiple of its reference), and only when it is not close to 1.
  std::size_t nonzero = 0;
  const std::function<void(const nlohmann::json&)> count = [&](const nlohmann::json& v) {
    if (v.is_array()) {
      for (const auto& x : v) count(x);
    } else if (v.is_number() && v.get<double>() != 0.0) {
      ++nonzero;
    }
  };
  count(expected);
  const double factor = a / e;
  if (nonzero < 2 || std::abs(factor - 1.0) < 1e-3) return std::nullopt;
  if (within(scaled(expected, factor))) return "scaled by " + format_number(factor);
  return std::nullopt;
}

// The "name" of a vector entry; empty when the entry is not an object with a string "name" (a
// file another tool wrote may hold anything there, dsn~json-errors-name-the-place~1).
std::string name_of(const nlohmann::json& v) {
  if (!v.is_object() || !v.contains("name") || !v["name"].is_string()) return {};
  return v["name"].get<std::string>();
}

}  // namespace

// [impl->dsn~conform-tolerance~1]
std::optional<double> lyapunov_condition(const std::string& item, const nlohmann::json& input,
                                         const nlohmann::json& output) {
  // The matrices whose Lyapunov equation A^T P + P A = -Q each item solves.
  static const std::map<std::string, std::vector<std::string>> matrices{
      {"eq14", {"A"}}, {"eq32", {"A_M"}}, {"eq36", {"A_tilde"}}, {"thm1", {"A_M", "A_tilde"}}};
  const auto it = matrices.find(item);
  if (it == matrices.end()) return std::nullopt;
  double worst = 0.0;
  for (const auto& name : it->second) {
    const nlohmann::json& m = input.contains(name) ? input.at(name) : output.at(name);
    const auto n = static_cast<Eigen::Index>(m.size());
    Eigen::MatrixXd A(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j)
        A(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
    }
    // vec(A^T P + P A) = (I (x) A^T + A^T (x) I) vec(P).
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      K.block(i * n, i * n, n, n) += A.transpose();
      for (Eigen::Index j = 0; j < n; ++j) K.block(i * n, j * n, n, n).diagonal().array() += A(j, i);
    }
    const Eigen::VectorXd s = linalg::singular_values(K);
    worst = std::max(worst, s(0) / s(s.size() - 1));
  }
  // Two significant digits: the file records the size, not the last bits of an SVD.
  std::ostringstream os;
  os.precision(2);
  os << worst;
  return std::stod(os.str());
}

// [impl->req~conformance-vectors~1]
// [impl->dsn~conformance-vector-generation~1]
nlohmann::json make_vector_file(const EvalItem& item, const std::string& generated_by) {
  nn::SeededUniform draw(kVectorSeed);
  nlohmann::json vectors = nlohmann::json::array();
  for (const VectorCase& c : item.vectors(draw)) {
    nlohmann::json v{{"name", c.name}, {"input", c.input}, {"output", evaluate(item, c.input)}};
    if (const auto kappa = lyapunov_condition(item.id, v["input"], v["output"])) v["lyapunov_condition"] = *kappa;
    vectors.push_back(v);
  }
  if (vectors.size() < kMinimumVectors) {
    throw std::logic_error("eval " + item.id + ": the generator gives " + std::to_string(vectors.size()) +
                           " vectors, fewer than " + std::to_string(kMinimumVectors));
  }
  return {{"item", item.id},         {"title", item.title},
          {"spec", item.spec_items}, {"generated_by", generated_by},
          {"seed", kVectorSeed},     {"tolerance", tolerance_json(item.tolerance)},
          {"vectors", vectors}};
}

// [impl->req~conform~1]
// [impl->dsn~conform-tolerance~1]
VectorResult compare_outputs(const std::string& vector, const nlohmann::json& expected, const nlohmann::json& actual,
                             const VectorTolerance& tolerance, const std::vector<std::string>& fields) {
  VectorResult r{vector, "", 0.0, 0.0, {}, {}};
  if (!expected.is_object() || !actual.is_object()) {
    r.problems.push_back("the output is not a JSON object");
    return r;
  }
  const auto compared = [&fields](const std::string& name) {
    return fields.empty() || std::find(fields.begin(), fields.end(), name) != fields.end();
  };
  for (const auto& [name, value] : expected.items()) {
    if (!compared(name)) continue;
    if (!actual.contains(name)) {
      r.problems.push_back("field '" + name + "' is missing");
      continue;
    }
    Flattened f;
    flatten(value, actual.at(name), "field '" + name + "'", f);
    if (f.problem) {
      r.problems.push_back(*f.problem);
      if (const auto what = structure_of(value, actual.at(name), tolerance)) {
        r.structure.push_back("field '" + name + "' " + *what);
      }
      continue;
    }
    double scale = 0.0, error = 0.0;
    for (std::size_t i = 0; i < f.expected.size(); ++i) {
      scale = std::max(scale, std::abs(f.expected[i]));
      error = std::max(error, std::abs(f.actual[i] - f.expected[i]));
    }
    const double allowed = tolerance.atol + tolerance.rtol * scale;
    const double ratio = error == 0.0 ? 0.0 : error / allowed;
    if (ratio > 1.0) {
      if (const auto what = structure_of(value, actual.at(name), tolerance)) {
        r.structure.push_back("field '" + name + "' " + *what);
      }
    }
    if (r.worst_field.empty() || ratio > r.worst_ratio) {
      r.worst_field = name;
      r.worst_ratio = ratio;
      r.worst_error = error;
    }
  }
  for (const auto& [name, value] : actual.items()) {
    if (!expected.contains(name) && compared(name)) r.problems.push_back("unexpected field '" + name + "'");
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

namespace {

// The item of a usable vector file; throws EvalInputError naming the source.
const EvalItem& item_of_vector_file(const nlohmann::json& file, const std::string& source) {
  if (!file.is_object() || !file.contains("item") || !file["item"].is_string() || !file.contains("vectors") ||
      !file["vectors"].is_array()) {
    throw EvalInputError(source + ": not a vector file (an object with \"item\" and \"vectors\")");
  }
  const EvalItem& item = find_item(file["item"].get<std::string>());
  if (file["vectors"].empty()) throw EvalInputError(source + ": no vectors");
  return item;
}

void check_fields(const EvalItem& item, const std::vector<std::string>& fields) {
  for (const auto& f : fields) {
    const bool known =
        std::any_of(item.outputs.begin(), item.outputs.end(), [&f](const FieldSpec& o) { return o.name == f; });
    if (known) continue;
    std::string outputs;
    for (const auto& o : item.outputs) outputs.append(outputs.empty() ? "" : ", ").append(o.name);
    throw EvalInputError("conform " + item.id + ": '" + f + "' is not an output of " + item.id + " (the outputs are " +
                         outputs + ")");
  }
}

// The findings of a results file that are not one vector's: another item, names given twice,
// entries without a name, names the vector file does not have. `counts` gets how often each
// name is given.
void check_results_file(const EvalItem& item, const nlohmann::json& file, const nlohmann::json& results,
                        std::map<std::string, std::size_t>& counts, std::vector<std::string>& problems) {
  if (!results.contains("item") || !results["item"].is_string()) {
    problems.push_back("the results file has no \"item\" (it must be \"" + item.id + "\")");
  } else if (results["item"] != item.id) {
    problems.push_back("the results file is for item '" + results["item"].get<std::string>() + "', not '" + item.id +
                       "'");
  }
  std::set<std::string> ours;
  for (const auto& v : file["vectors"]) ours.insert(name_of(v));
  std::vector<std::string> order;  // the names in the order of the results, each once
  const auto& theirs = results["vectors"];
  for (std::size_t k = 0; k < theirs.size(); ++k) {
    const std::string name = name_of(theirs[k]);
    if (name.empty()) {
      problems.push_back("results entry " + std::to_string(k) + " has no name");
      continue;
    }
    if (counts[name]++ == 0) order.push_back(name);
  }
  for (const auto& name : order) {
    if (counts[name] > 1) {
      problems.push_back("vector '" + name + "' is given " + std::to_string(counts[name]) + " times in the results");
    }
    if (ours.count(name) == 0)
      problems.push_back("the results hold vector '" + name + "', which is not in the vector file");
  }
}

}  // namespace

// [impl->req~conform~1]
// [impl->dsn~json-errors-name-the-place~1]
ItemConformance conform_vector_file(const nlohmann::json& file, const std::string& source,
                                    const nlohmann::json* results, const std::vector<std::string>& fields) {
  const EvalItem& item = item_of_vector_file(file, source);
  check_fields(item, fields);
  ItemConformance out{source, item.id, {}, {}, 0, fields};
  if (!file.contains("tolerance") || file["tolerance"] != tolerance_json(item.tolerance)) {
    out.problems.push_back("the file's tolerance is not the registry's: regenerate it with andi eval " + item.id +
                           " --make-vectors");
  }
  if (results && (!results->is_object() || !results->contains("vectors") || !(*results)["vectors"].is_array())) {
    out.problems.push_back("the results are not a results file (an object with \"item\" and \"vectors\")");
    out.unchecked = file["vectors"].size();
    return out;
  }
  std::map<std::string, std::size_t> counts;
  if (results) check_results_file(item, file, *results, counts, out.problems);
  for (const auto& v : file["vectors"]) {
    const std::string named = name_of(v);
    const std::string name = named.empty() ? "(unnamed)" : named;
    if (!v.is_object() || !v.contains("input") || !v.contains("output")) {
      out.vectors.push_back({name, "", 0.0, 0.0, {"the vector has no input or no output"}, {}});
      continue;
    }
    nlohmann::json actual;
    if (results) {
      const auto& candidates = (*results)["vectors"];
      const auto it = std::find_if(candidates.begin(), candidates.end(),
                                   [&](const nlohmann::json& c) { return name_of(c) == name; });
      if (it == candidates.end() || !it->contains("output")) {
        out.vectors.push_back({name, "", 0.0, 0.0, {"no output for this vector in the results"}, {}});
        continue;
      }
      if (counts[name] > 1) {
        out.vectors.push_back(
            {name, "", 0.0, 0.0, {"given " + std::to_string(counts[name]) + " times in the results"}, {}});
        continue;
      }
      actual = (*it)["output"];
    } else {
      try {
        actual = evaluate(item, v["input"]);
      } catch (const EvalInputError& e) {
        out.vectors.push_back({name, "", 0.0, 0.0, {std::string("the input is refused: ") + e.what()}, {}});
        continue;
      }
    }
    out.vectors.push_back(compare_outputs(name, v["output"], actual, item.tolerance, fields));
  }
  return out;
}

// [impl->req~conform~1]
ItemConformance conform_without_results(const nlohmann::json& file, const std::string& source,
                                        const std::string& problem) {
  const EvalItem& item = item_of_vector_file(file, source);
  ItemConformance out{source, item.id, {}, {problem}, file["vectors"].size(), {}};
  return out;
}

namespace {

// The structural failure most of an item's failing vectors share ("field 'T_a' transposed in 22
// of 22 failed vectors"), or empty; ties go to the first in sorted order.
std::string common_structure(const ItemConformance& it, std::size_t failed) {
  std::map<std::string, std::size_t> counts;
  for (const auto& v : it.vectors) {
    if (v.ok()) continue;
    for (const auto& s : std::set<std::string>(v.structure.begin(), v.structure.end())) ++counts[s];
  }
  const auto best =
      std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  if (best == counts.end()) return {};
  return best->first + " in " + std::to_string(best->second) + " of " + std::to_string(failed) + " failed vectors";
}

}  // namespace

// [impl->req~conform~1]
std::string format_conformance(const std::vector<ItemConformance>& items) {
  std::ostringstream out;
  std::size_t failed_items = 0, vectors = 0;
  for (const auto& it : items) {
    vectors += it.vectors.size() + it.unchecked;
    failed_items += it.ok() ? 0 : 1;
    std::size_t failed = 0;
    for (const auto& v : it.vectors) failed += v.ok() ? 0 : 1;
    out << (it.ok() ? "ok   " : "FAIL ") << it.item << ": " << it.vectors.size() + it.unchecked << " vectors, ";
    if (it.unchecked > 0 && it.vectors.empty()) {
      out << "none checked";
    } else {
      out << failed << " failed";
    }
    if (!it.fields.empty()) {
      std::string list;
      for (const auto& f : it.fields) list.append(list.empty() ? "" : ", ").append(f);
      out << " (fields " << list << " only)";
    }
    const VectorResult* w = it.worst();
    if (const std::string s = common_structure(it, failed); !s.empty()) out << "; " << s;
    if (w && w->worst_ratio == 0.0 && failed == 0) {
      out << "; every number identical";
    } else if (w && !w->worst_field.empty() && w->worst_ratio > 0.0) {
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
      for (const auto& s : v.structure) out << " (" << s << ")";
      out << "\n";
    }
  }
  out << "conform: " << items.size() << " items, " << vectors << " vectors, " << failed_items << " items failed\n";
  return out.str();
}

// [impl->req~cli-conform~1]
std::vector<std::filesystem::path> vector_files_in(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw EvalInputError("conform: " + dir.string() + " is not a folder");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw EvalInputError("conform: no vector files (*.json) in " + dir.string());
  return files;
}

}  // namespace andi::oracle
