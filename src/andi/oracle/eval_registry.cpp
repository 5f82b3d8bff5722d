#include "andi/oracle/eval_registry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "andi/core/json_text.hpp"

namespace andi::oracle {
namespace {

std::string format_double(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

const char* kind_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::number: return "number";
    case FieldKind::boolean: return "boolean";
    case FieldKind::vector: return "vector";
    case FieldKind::matrix: return "matrix";
    case FieldKind::vector_list: return "vector list";
  }
  return "?";
}

}  // namespace

Dim Dim::parse(const std::string& text) {
  const auto plus = text.find('+');
  const std::string head = text.substr(0, plus);
  const Eigen::Index offset = plus == std::string::npos ? 0 : std::stol(text.substr(plus + 1));
  if (!head.empty() && std::isdigit(static_cast<unsigned char>(head.front()))) return {"", std::stol(head)};
  return {head, offset};
}

std::string Dim::text() const {
  if (symbol.empty()) return std::to_string(value);
  return value == 0 ? symbol : symbol + "+" + std::to_string(value);
}

bool Range::contains(double x) const {
  if (low && (low_open ? !(x > *low) : !(x >= *low))) return false;
  if (high && (high_open ? !(x < *high) : !(x <= *high))) return false;
  return true;
}

std::string Range::text() const {
  if (low && high) {
    return std::string("in ") + (low_open ? "(" : "[") + format_double(*low) + ", " + format_double(*high) +
           (high_open ? ")" : "]");
  }
  if (low) return (low_open ? "> " : ">= ") + format_double(*low);
  if (high) return (high_open ? "< " : "<= ") + format_double(*high);
  return "";
}

std::string FieldSpec::shape_text() const {
  switch (kind) {
    case FieldKind::number:
    case FieldKind::boolean: return "scalar";
    case FieldKind::vector: return dims[0].text();
    case FieldKind::matrix: return dims[0].text() + " x " + dims[1].text();
    case FieldKind::vector_list: return dims[0].text() + " vectors, " + dims[1].text() + " entries in all";
  }
  return "?";
}

FieldSpec number(std::string name, std::string unit, std::string description, Range range) {
  return {std::move(name), FieldKind::number, {}, std::move(unit), std::move(description), range, false};
}
FieldSpec boolean(std::string name, std::string description) {
  return {std::move(name), FieldKind::boolean, {}, "1", std::move(description), {}, false};
}
FieldSpec vector(std::string name, const std::string& size, std::string unit, std::string description, Range range) {
  return {
      std::move(name), FieldKind::vector, {Dim::parse(size)}, std::move(unit), std::move(description), range, false};
}
FieldSpec matrix(std::string name, const std::string& rows, const std::string& cols, std::string unit,
                 std::string description, Range range) {
  return {std::move(name),
          FieldKind::matrix,
          {Dim::parse(rows), Dim::parse(cols)},
          std::move(unit),
          std::move(description),
          range,
          false};
}
FieldSpec vector_list(std::string name, const std::string& count, const std::string& total, std::string unit,
                      std::string description, Range range) {
  return {std::move(name),
          FieldKind::vector_list,
          {Dim::parse(count), Dim::parse(total)},
          std::move(unit),
          std::move(description),
          range,
          false};
}
FieldSpec nullable(FieldSpec spec) {
  spec.nullable = true;
  return spec;
}

// ---- Inputs ----------------------------------------------------------------------------------

namespace {

// Checks one input field and binds its size symbols. `sizes` holds the symbols bound so far.
class FieldChecker {
 public:
  FieldChecker(const std::string& item, const FieldSpec& spec, std::map<std::string, Eigen::Index>& sizes,
               std::map<std::string, std::string>& bound_by)
      : item_(item), spec_(spec), sizes_(sizes), bound_by_(bound_by) {}

  void check(const nlohmann::json& value) {
    switch (spec_.kind) {
      case FieldKind::number: check_number(value, {}); return;
      case FieldKind::boolean:
        if (!value.is_boolean()) fail("must be true or false, got " + value.dump());
        return;
      case FieldKind::vector:
        check_array(value, {});
        bind(spec_.dims[0], value.size(), "entries");
        for (std::size_t i = 0; i < value.size(); ++i) check_number(value[i], at(i));
        return;
      case FieldKind::matrix: {
        check_array(value, {});
        bind(spec_.dims[0], value.size(), "rows");
        for (std::size_t i = 0; i < value.size(); ++i) {
          check_array(value[i], at(i));
          if (i == 0) bind(spec_.dims[1], value[0].size(), "columns");
          if (value[i].size() != value[0].size()) {
            fail("row " + std::to_string(i) + " has " + std::to_string(value[i].size()) + " entries, row 0 has " +
                 std::to_string(value[0].size()));
          }
          for (std::size_t j = 0; j < value[i].size(); ++j) check_number(value[i][j], at(i, j));
        }
        return;
      }
      case FieldKind::vector_list: {
        check_array(value, {});
        bind(spec_.dims[0], value.size(), "vectors");
        std::size_t total = 0;
        for (std::size_t i = 0; i < value.size(); ++i) {
          check_array(value[i], at(i));
          if (value[i].empty()) fail(at(i).text() + " is empty");
          for (std::size_t j = 0; j < value[i].size(); ++j) check_number(value[i][j], at(i, j));
          total += value[i].size();
        }
        bind(spec_.dims[1], total, "entries in all");
        return;
      }
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw EvalInputError("eval " + item_ + ": input '" + spec_.name + "' " + what);
  }

  // Where in the field a number sits: nothing, [i] or [i][j]; its text is built only for a message.
  struct Location {
    std::optional<std::size_t> i, j;
    std::string text() const {
      std::string s;
      for (const auto& k : {i, j}) {
        if (!k) continue;
        s += '[';
        s += std::to_string(*k);
        s += ']';
      }
      return s;
    }
    std::string prefix() const { return i ? text() + " " : std::string(); }
  };
  static Location at(std::size_t i) { return {i, std::nullopt}; }
  static Location at(std::size_t i, std::size_t j) { return {i, j}; }

  void check_array(const nlohmann::json& value, const Location& where) const {
    if (!value.is_array()) fail(where.prefix() + "must be an array, got " + value.dump());
  }

  // JSON has no NaN or infinity: the tokens are a syntax error and a number too large for a
  // double (1e400) a number overflow, both refused by parse_json_text. A JSON value built in
  // code (a fuzz target, a caller of evaluate()) can still hold one: refused here.
  void check_number(const nlohmann::json& value, const Location& where) const {
    if (!value.is_number()) fail(where.prefix() + "must be a number, got " + value.dump());
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where.prefix() + "= " + value.dump() + " is not a finite double");
    if (!spec_.range.contains(x)) {
      fail(where.prefix() + "= " + value.dump() + " is out of range (must be " + spec_.range.text() + ")");
    }
  }

  void bind(const Dim& dim, std::size_t actual_size, const char* what) {
    const auto actual = static_cast<Eigen::Index>(actual_size);
    if (dim.symbol.empty()) {
      if (actual != dim.value) {
        fail("has " + std::to_string(actual) + " " + what + ", expected " + std::to_string(dim.value));
      }
      return;
    }
    const auto it = sizes_.find(dim.symbol);
    if (it == sizes_.end()) {
      if (actual - dim.value < 1) {
        fail("has " + std::to_string(actual) + " " + what + ", expected " + dim.text() + " with " + dim.symbol +
             " >= 1");
      }
      sizes_[dim.symbol] = actual - dim.value;
      bound_by_[dim.symbol] = spec_.name;
      return;
    }
    if (actual != it->second + dim.value) {
      fail("has " + std::to_string(actual) + " " + what + ", expected " + dim.text() + " = " +
           std::to_string(it->second + dim.value) + " (" + dim.symbol + " = " + std::to_string(it->second) + " from '" +
           bound_by_[dim.symbol] + "')");
    }
  }

  const std::string& item_;
  const FieldSpec& spec_;
  std::map<std::string, Eigen::Index>& sizes_;
  std::map<std::string, std::string>& bound_by_;
};

}  // namespace

// [impl->req~eval-input-validation~1]
Inputs::Inputs(const EvalItem& item, const nlohmann::json& object) : item_(item), object_(object) {
  if (!object.is_object())
    throw EvalInputError("eval " + item.id + ": the input must be a JSON object, got " + object.dump());
  for (const auto& [key, value] : object.items()) {
    const std::string& name = key;  // a structured binding cannot be captured before C++20's clang 16
    const bool known =
        std::any_of(item.inputs.begin(), item.inputs.end(), [&name](const FieldSpec& f) { return f.name == name; });
    if (!known) {
      std::string expected;
      for (const auto& f : item.inputs) expected += (expected.empty() ? "" : ", ") + f.name;
      throw EvalInputError("eval " + item.id + ": unknown input '" + key + "' (the inputs are " + expected + ")");
    }
  }
  std::map<std::string, std::string> bound_by;
  for (const auto& spec : item.inputs) {
    if (!object.contains(spec.name)) {
      throw EvalInputError("eval " + item.id + ": input '" + spec.name + "' is missing (" + kind_name(spec.kind) +
                           ", " + spec.shape_text() + ", " + spec.unit + ")");
    }
    FieldChecker(item.id, spec, sizes_, bound_by).check(object.at(spec.name));
  }
}

const nlohmann::json& Inputs::field(const std::string& name) const {
  if (!object_.contains(name)) throw std::logic_error("eval " + item_.id + ": no input field '" + name + "' declared");
  return object_.at(name);
}

double Inputs::number(const std::string& name) const { return field(name).get<double>(); }

Eigen::VectorXd Inputs::vector(const std::string& name) const {
  const auto& v = field(name);
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (Eigen::Index i = 0; i < out.size(); ++i) out(i) = v[static_cast<std::size_t>(i)].get<double>();
  return out;
}

Eigen::MatrixXd Inputs::matrix(const std::string& name) const {
  const auto& m = field(name);
  const auto rows = static_cast<Eigen::Index>(m.size());
  const auto cols = rows == 0 ? Eigen::Index{0} : static_cast<Eigen::Index>(m[0].size());
  Eigen::MatrixXd out(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j)
      out(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  }
  return out;
}

std::vector<Eigen::VectorXd> Inputs::vector_list(const std::string& name) const {
  std::vector<Eigen::VectorXd> out;
  for (const auto& entry : field(name)) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(entry.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = entry[static_cast<std::size_t>(i)].get<double>();
    out.push_back(v);
  }
  return out;
}

Eigen::Index Inputs::size(const std::string& symbol) const {
  const auto it = sizes_.find(symbol);
  if (it == sizes_.end()) throw std::logic_error("eval " + item_.id + ": size symbol '" + symbol + "' is not bound");
  return it->second;
}

void Inputs::refuse(const std::string& field_name, const std::string& why) const {
  throw EvalInputError("eval " + item_.id + ": input '" + field_name + "' = " + field(field_name).dump() + " " + why);
}

// ---- Outputs ---------------------------------------------------------------------------------

void Outputs::set(const std::string& name, double value) { json_[name] = value; }
void Outputs::set(const std::string& name, bool value) { json_[name] = value; }
void Outputs::set(const std::string& name, const std::optional<double>& value) {
  json_[name] = value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}
void Outputs::set(const std::string& name, const Eigen::MatrixXd& value, FieldKind as) {
  nlohmann::json j = nlohmann::json::array();
  if (as == FieldKind::vector) {
    for (Eigen::Index i = 0; i < value.size(); ++i) j.push_back(value(i));
  } else {
    for (Eigen::Index i = 0; i < value.rows(); ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index k = 0; k < value.cols(); ++k) row.push_back(value(i, k));
      j.push_back(row);
    }
  }
  json_[name] = j;
}

namespace {

// Every declared output set, of its kind, finite: a failure here is a defect of the item's
// code (or an overflow the input caused), reported naming the item and the field.
void check_outputs(const EvalItem& item, const nlohmann::json& out) {
  for (const auto& spec : item.outputs) {
    if (!out.contains(spec.name))
      throw std::logic_error("eval " + item.id + ": output '" + spec.name + "' was not set");
    const auto& v = out.at(spec.name);
    if (v.is_null() && spec.nullable) continue;
    bool finite = true;
    const std::function<void(const nlohmann::json&)> visit = [&](const nlohmann::json& x) {
      if (x.is_array()) {
        for (const auto& e : x) visit(e);
      } else if (x.is_number_float()) {
        finite = finite && std::isfinite(x.get<double>());
      } else if (x.is_null()) {
        finite = false;
      }
    };
    visit(v);
    if (!finite) throw EvalInputError("eval " + item.id + ": output '" + spec.name + "' is not finite for this input");
  }
  for (const auto& [key, value] : out.items()) {
    const std::string& name = key;  // a structured binding cannot be captured before C++20's clang 16
    const bool declared =
        std::any_of(item.outputs.begin(), item.outputs.end(), [&name](const FieldSpec& f) { return f.name == name; });
    if (!declared) throw std::logic_error("eval " + item.id + ": output '" + key + "' is not declared");
  }
}

}  // namespace

// ---- Entry points ----------------------------------------------------------------------------

const EvalItem& find_item(const std::string& id) {
  const auto& items = eval_items();
  const auto it = std::find_if(items.begin(), items.end(), [&](const EvalItem& i) { return i.id == id; });
  if (it != items.end()) return *it;
  std::string known;
  for (const auto& i : items) known += (known.empty() ? "" : ", ") + i.id;
  throw EvalInputError("eval: unknown item '" + id + "' (known: " + known + ")");
}

// [impl->req~eval-registry~1]
nlohmann::json evaluate(const EvalItem& item, const nlohmann::json& input) {
  const Inputs inputs(item, input);
  Outputs outputs;
  try {
    item.evaluate(inputs, outputs);
  } catch (const EvalInputError&) {
    throw;
  } catch (const Error& e) {  // the library refuses the value (not Hurwitz, not SPD, ...)
    throw EvalInputError("eval " + item.id + ": " + e.what());
  }
  check_outputs(item, outputs.json());
  return outputs.json();
}

// [impl->req~eval-input-validation~1]
nlohmann::json parse_json_text(const std::string& text, const std::string& context) {
  try {
    return parse_json(text, context);
  } catch (const JsonFormatError& e) {
    throw EvalInputError(e.what());
  }
}

// [impl->req~eval-registry~1]
std::string evaluate_json(const std::string& item, const std::string& input_text) {
  const EvalItem& it = find_item(item);
  return evaluate(it, parse_json_text(input_text, "eval " + item)).dump(2) + "\n";
}

nlohmann::json item_schema(const EvalItem& item) {
  const auto fields = [](const std::vector<FieldSpec>& specs) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& f : specs) {
      nlohmann::json j{{"name", f.name},
                       {"kind", kind_name(f.kind)},
                       {"shape", f.shape_text()},
                       {"unit", f.unit},
                       {"description", f.description}};
      if (!f.range.text().empty()) j["range"] = f.range.text();
      if (f.nullable) j["nullable"] = true;
      out.push_back(j);
    }
    return out;
  };
  return {{"item", item.id},
          {"title", item.title},
          {"spec", item.spec_items},
          {"json", "vectors as arrays, matrices as arrays of rows; SI units; numbers must be finite"},
          {"inputs", fields(item.inputs)},
          {"conditions", item.conditions},
          {"outputs", fields(item.outputs)},
          {"tolerance",
           {{"rtol", item.tolerance.rtol},
            {"atol", item.tolerance.atol},
            {"rule", "per output field: max |x - ref| <= atol + rtol * max |ref|"},
            {"reason", item.tolerance.reason}}}};
}

}  // namespace andi::oracle
