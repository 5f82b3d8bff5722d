#pragma once
// The equation registry of the oracle (req~eval-registry~1): every spec item that computes
// something, evaluated from JSON. An item declares its inputs and outputs (name, shape, unit,
// range) and a function from checked inputs to outputs; the registry reads and checks the JSON
// against the declaration (req~eval-input-validation~1), so that an item's own code only does
// the arithmetic. Adding an item is one EvalItem in one of the *_items() lists of
// eval_items.cpp (see the existing ones).
#include <Eigen/Dense>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/nn/shl_network.hpp"

namespace andi::oracle {

// Input an item cannot evaluate: malformed JSON (with line and column), a missing, unknown or
// mistyped field, a size that does not fit, a non-finite number, a value out of range, or a
// value the library refuses (not Hurwitz, not SPD). The message names the item, the field and
// the value.
class EvalInputError : public Error {
 public:
  using Error::Error;
};

// One dimension of a field: a fixed size, or a symbol (n1, n2, m, r_t) plus an offset, bound by
// the first input field that uses it ("n1+1", "n2", "3").
struct Dim {
  std::string symbol;      // empty for a fixed size
  Eigen::Index value = 0;  // the fixed size, or the offset added to the symbol
  static Dim parse(const std::string& text);
  std::string text() const;
};

enum class FieldKind {
  number,       // a JSON number
  boolean,      // a JSON true/false (outputs only)
  vector,       // a JSON array of numbers, size dims[0]
  matrix,       // a JSON array of rows (row-major), dims[0] x dims[1]
  vector_list,  // a JSON array of number arrays of any positive length: count dims[0], total
                // length dims[1] (the channels of a reference model)
};

// Closed or open bounds that every number of a field must satisfy.
struct Range {
  std::optional<double> low;
  std::optional<double> high;
  bool low_open = false;
  bool high_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range above(double lo) { return {lo, std::nullopt, true, false}; }
  bool contains(double x) const;
  std::string text() const;  // "> 0", "in [0, 20000]", "" for any
};

struct FieldSpec {
  std::string name;
  FieldKind kind = FieldKind::number;
  std::vector<Dim> dims;
  std::string unit;  // SI, "1" for dimensionless
  std::string description;
  Range range;
  bool nullable = false;  // outputs only: null when the quantity does not exist
  std::string shape_text() const;
};

FieldSpec number(std::string name, std::string unit, std::string description, Range range = Range::any());
FieldSpec boolean(std::string name, std::string description);
FieldSpec vector(std::string name, const std::string& size, std::string unit, std::string description,
                 Range range = Range::any());
FieldSpec matrix(std::string name, const std::string& rows, const std::string& cols, std::string unit,
                 std::string description, Range range = Range::any());
FieldSpec vector_list(std::string name, const std::string& count, const std::string& total, std::string unit,
                      std::string description, Range range = Range::any());
FieldSpec nullable(FieldSpec spec);

// The checked inputs of one evaluation (all fields present, sizes bound, numbers finite and in
// range).
struct EvalItem;
class Inputs {
 public:
  // Checks `object` against the item's input declaration, in declaration order (the first
  // field using a size symbol binds it); throws EvalInputError.
  Inputs(const EvalItem& item, const nlohmann::json& object);
  double number(const std::string& name) const;
  Eigen::VectorXd vector(const std::string& name) const;
  Eigen::MatrixXd matrix(const std::string& name) const;
  std::vector<Eigen::VectorXd> vector_list(const std::string& name) const;
  Eigen::Index size(const std::string& symbol) const;  // a bound dimension symbol
  // Refuses a value the declaration cannot express (e.g. k_em >= ||K_e||), naming the field.
  [[noreturn]] void refuse(const std::string& field, const std::string& why) const;

 private:
  const nlohmann::json& field(const std::string& name) const;
  const EvalItem& item_;
  const nlohmann::json& object_;
  std::map<std::string, Eigen::Index> sizes_;
};

// The outputs of one evaluation, set by name; checked against the declaration (every field
// set, finite, of the declared shape) when the evaluation ends.
class Outputs {
 public:
  void set(const std::string& name, double value);
  void set(const std::string& name, bool value);
  void set(const std::string& name, const Eigen::MatrixXd& value, FieldKind as);
  void set_vector(const std::string& name, const Eigen::VectorXd& value) { set(name, value, FieldKind::vector); }
  void set_matrix(const std::string& name, const Eigen::MatrixXd& value) { set(name, value, FieldKind::matrix); }
  void set(const std::string& name, const std::optional<double>& value);
  const nlohmann::json& json() const { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// How conform compares an implementation's output with a vector's, per output field `x`
// against the expected `ref` (all numbers of the field at once):
// max_i |x_i - ref_i| <= atol + rtol * max_i |ref_i| (dsn~conform-tolerance~1).
struct VectorTolerance {
  double rtol = 1e-9;
  double atol = 1e-15;
  std::string reason;
};

// A named input of the conformance vectors.
struct VectorCase {
  std::string name;
  nlohmann::json input;
};

struct EvalItem {
  std::string id;  // the spec ID without req~ / ~1 (eq13, fig3, atmosphere)
  std::string title;
  std::vector<std::string> spec_items;  // the spec items it evaluates, full IDs
  std::vector<FieldSpec> inputs;
  std::vector<FieldSpec> outputs;
  std::function<void(const Inputs&, Outputs&)> evaluate;
  // The inputs of the conformance vectors, from a generator seeded with `seed`
  // (req~conformance-vectors~1): edge cases first, then random draws.
  std::function<std::vector<VectorCase>(nn::SeededUniform&)> vectors;
  VectorTolerance tolerance;
  // Conditions on the inputs that their shapes and ranges cannot say (P symmetric positive
  // definite, mu_0 = 1, eq68's signs and reciprocal condition), as --schema states them; the
  // evaluation refuses an input that breaks one.
  std::vector<std::string> conditions;
};

// Every registered item, in the order of the paper (Section III, IV, VI, then the aircraft).
const std::vector<EvalItem>& eval_items();
// The item with this ID; throws EvalInputError listing the known IDs.
const EvalItem& find_item(const std::string& id);

// The JSON entry point (req~eval-registry~1): evaluates `item` at the input object and returns
// the output object. Throws EvalInputError for input that does not fit.
nlohmann::json evaluate(const EvalItem& item, const nlohmann::json& input);
// Text in, text out (the form a fuzz target calls): parses `input_text` (malformed JSON ->
// EvalInputError with line and column), evaluates, and returns the output as JSON text.
std::string evaluate_json(const std::string& item, const std::string& input_text);

// Parses JSON text; a syntax error becomes EvalInputError("<context>: malformed JSON at line L,
// column C: ...").
nlohmann::json parse_json_text(const std::string& text, const std::string& context);

// The declaration of an item as JSON: inputs and outputs with shapes, units, ranges; the
// tolerance conform uses.
nlohmann::json item_schema(const EvalItem& item);

}  // namespace andi::oracle
