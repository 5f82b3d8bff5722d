// The Python module `andi` (req~python-package~1): the oracle's eval registry and conformance
// check, called from Python. It lives under src/ because `andi trace` scans src/, tests/ and
// proofs_checks/ for tags.
//   andi.items()                      the registry's item IDs (andi eval --list)
//   andi.schema(item)                 the item's declaration (andi eval <item> --schema)
//   andi.eval(item, inputs)           the evaluation of andi eval, outputs with numpy arrays
//   andi.conform(item, f, vectors=)   a Python implementation f checked against the item's
//                                     conformance vectors (andi conform --results)
// The library's errors become andi.Error (andi.EvalInputError for input that does not fit),
// with the library's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "andi/oracle/eval_registry.hpp"

#ifndef ANDI_VECTORS_DIR
#error "ANDI_VECTORS_DIR (the source tree's golden/vectors) must be defined by the build"
#endif

namespace py = pybind11;
using nlohmann::json;

namespace {

// Python -> JSON: dict, list/tuple, bool, int, float, str, None; a numpy array or scalar through
// its tolist(). Anything else is a TypeError naming the type and where it is.
json to_json(const py::handle& obj, const std::string& where) {
  if (obj.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::isinstance<py::int_>(obj)) return obj.cast<long long>();
  if (py::isinstance<py::float_>(obj)) return obj.cast<double>();
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::dict>(obj)) {
    json out = json::object();
    for (const auto& [key, value] : obj.cast<py::dict>()) {
      const std::string name = py::str(key);
      out[name] = to_json(value, where + "['" + name + "']");
    }
    return out;
  }
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj)) {
    json out = json::array();
    std::size_t i = 0;
    for (const auto& value : obj) out.push_back(to_json(value, where + "[" + std::to_string(i++) + "]"));
    return out;
  }
  if (py::hasattr(obj, "tolist")) return to_json(obj.attr("tolist")(), where);  // numpy
  throw py::type_error("andi: " + where + " is a " + std::string(py::str(obj.get_type().attr("__name__"))) +
                       ", which has no JSON form (give numbers, lists, dicts, numpy arrays, None)");
}

// JSON -> Python: objects as dicts, numbers as int or float, null as None. With `spec`, a
// vector or a matrix becomes a float64 numpy array (1-D, 2-D) and a number a float.
py::object to_python(const json& j, const andi::oracle::FieldSpec* spec = nullptr) {
  using andi::oracle::FieldKind;
  if (spec && !j.is_null() && (spec->kind == FieldKind::vector || spec->kind == FieldKind::matrix)) {
    py::array array = py::array_t<double>::ensure(to_python(j));
    if (!array) throw py::value_error("andi: field '" + spec->name + "' is not an array of numbers");
    // An empty matrix (no rows) stays 2-D.
    if (spec->kind == FieldKind::matrix && array.ndim() == 1 && array.size() == 0) {
      return array.reshape(std::vector<py::ssize_t>{0, 0});
    }
    return array;
  }
  switch (j.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      if (spec) return py::float_(j.get<double>());
      return py::int_(j.get<long long>());
    case json::value_t::number_float: return py::float_(j.get<double>());
    case json::value_t::string: return py::str(j.get<std::string>());
    case json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(to_python(e));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    default: throw py::value_error("andi: JSON value of an unsupported type");
  }
}

// The fields of an object (an item's inputs or outputs) in Python, each by its declaration.
py::dict fields_to_python(const json& object, const std::vector<andi::oracle::FieldSpec>& specs) {
  py::dict out;
  for (const auto& [key, value] : object.items()) {
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.name == key; });
    out[py::str(key)] = to_python(value, spec == specs.end() ? nullptr : &*spec);
  }
  return out;
}

py::list items() {
  py::list out;
  for (const auto& item : andi::oracle::eval_items()) out.append(item.id);
  return out;
}

py::object schema(const std::string& id) { return to_python(andi::oracle::item_schema(andi::oracle::find_item(id))); }

py::dict evaluate(const std::string& id, const py::dict& inputs) {
  const auto& item = andi::oracle::find_item(id);
  const json output = andi::oracle::evaluate(item, to_json(inputs, "inputs"));
  return fields_to_python(output, item.outputs);
}

// The report of one item's conformance: the counts, each failing vector, and format_conformance's
// summary (the text andi conform prints).
py::dict report(const andi::oracle::ItemConformance& c) {
  py::list failed;
  for (const auto& v : c.vectors) {
    if (v.ok()) continue;
    py::dict f;
    f["name"] = v.vector;
    f["problems"] = v.problems;
    f["worst_field"] = v.worst_field;
    f["worst_error"] = v.worst_error;
    f["worst_ratio"] = v.worst_ratio;
    f["structure"] = v.structure;
    failed.append(f);
  }
  py::dict out;
  out["ok"] = c.ok();
  out["item"] = c.item;
  out["source"] = c.source;
  out["vectors"] = c.vectors.size() + c.unchecked;
  out["failures"] = failed.size();
  out["failed"] = failed;
  out["problems"] = c.problems;
  out["summary"] = andi::oracle::format_conformance({c});
  return out;
}

// Runs `function` on every vector of <vectors>/<item>.json and checks its outputs as andi
// conform --results checks another implementation's results file. An exception raised by
// `function` propagates unchanged.
py::dict conform(const std::string& id, const py::function& function, const std::string& vectors) {
  const std::filesystem::path path = std::filesystem::path(vectors) / (id + ".json");
  const json file = andi::oracle::parse_json_text(andi::read_text_file(path), path.string());
  if (!file.is_object() || !file.contains("vectors") || !file["vectors"].is_array()) {
    throw andi::oracle::EvalInputError(path.string() + ": not a vector file (no \"vectors\" array)");
  }
  const auto& item = andi::oracle::find_item(file.value("item", id));
  json results{{"item", item.id}, {"vectors", json::array()}};
  for (const auto& v : file["vectors"]) {
    const std::string name = v.value("name", "");
    const py::object output = function(fields_to_python(v.value("input", json::object()), item.inputs));
    results["vectors"].push_back({{"name", name}, {"output", to_json(output, "output of vector '" + name + "'")}});
  }
  return report(andi::oracle::conform_vector_file(file, path.string(), &results));
}

}  // namespace

// [impl->req~python-package~1]
PYBIND11_MODULE(andi, m) {
  m.doc() = "The andi oracle (req~python-package~1): evaluate spec items and check Python implementations";
  // Each translator catches its type and those derived from it; the later registered is tried
  // first, so EvalInputError before Error.
  auto& error = py::register_exception<andi::Error>(m, "Error", PyExc_Exception);
  py::register_exception<andi::oracle::EvalInputError>(m, "EvalInputError", error.ptr());
  m.def("items", &items, "The IDs of the eval registry's items, in the order of andi eval --list");
  m.def("schema", &schema, py::arg("item"),
        "The item's inputs and outputs (name, kind, shape, unit, range, nullable), as andi eval <item> --schema");
  m.def("eval", &evaluate, py::arg("item"), py::arg("inputs"),
        "Evaluates the item at the inputs (a dict: numbers, lists, numpy arrays); the outputs as a dict, "
        "vectors and matrices as float64 numpy arrays, null as None");
  m.def("conform", &conform, py::arg("item"), py::arg("function"), py::arg("vectors") = std::string(ANDI_VECTORS_DIR),
        "Runs function(inputs) -> outputs over the item's conformance vectors (<vectors>/<item>.json) and "
        "checks the outputs: a dict with ok, vectors, failures, failed (name, problems, worst_field, ...), "
        "problems and summary (the text andi conform prints)");
  m.attr("vectors_dir") = ANDI_VECTORS_DIR;
}
