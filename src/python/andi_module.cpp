// The Python module `andi` (req~python-package~1): the oracle's eval registry and conformance
// check, called from Python. It lives under src/ because `andi trace` scans src/, tests/ and
// proofs_checks/ for tags.
//   andi.items()                      the registry's item IDs (andi eval --list)
//   andi.schema(item)                 the item's declaration (andi eval <item> --schema)
//   andi.eval(item, inputs)           the evaluation of andi eval, outputs with numpy arrays
//   andi.conform(item, f, vectors=)   a Python implementation f checked against the item's
//                                     conformance vectors (andi conform --results)
//   andi.compare(ref, other, map=, tolerances=)
//                                     two logs (CSV files or dicts of columns) compared as andi
//                                     compare does
//   andi.scenarios(), andi.parameters()
//                                     the scenarios of andi run, the F-15 run parameters
//   andi.run(scenario, duration_s=, log_every=, config=, parameters=)
//                                     a closed-loop run as andi run flies it, the log as numpy
//                                     arrays
// The library's errors become andi.Error (andi.EvalInputError for input that does not fit),
// with the library's message.
#include <dlfcn.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "andi/oracle/eval_registry.hpp"
#include "andi/oracle/golden.hpp"
#include "andi/oracle/trajectory_compare.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/run_metadata.hpp"
#include "andi/sim/scenarios.hpp"

#ifndef ANDI_VECTORS_DIR
#error "ANDI_VECTORS_DIR (the source tree's golden/vectors) must be defined by the build"
#endif
#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif
#ifndef ANDI_INSTALLED_VECTORS_FROM_MODULE
#error "ANDI_INSTALLED_VECTORS_FROM_MODULE (the installed vectors relative to the installed module) must be defined"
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

// A path given as str or os.PathLike, as text; nullopt for anything else.
std::optional<std::string> path_of(const py::handle& obj) {
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance(obj, py::module_::import("os").attr("PathLike"))) {
    return py::str(py::module_::import("os").attr("fspath")(obj)).cast<std::string>();
  }
  return std::nullopt;
}

// A log to compare: a CSV file by its path, or a dict of columns (name -> numbers, the first the
// time or index grid), as andi.run's "log" gives it.
andi::oracle::Table table_of(const py::handle& obj, const std::string& which) {
  if (const auto path = path_of(obj)) return andi::oracle::parse_csv(andi::read_text_file(*path), *path);
  if (!py::isinstance<py::dict>(obj)) {
    throw py::type_error("andi.compare: " + which + " is a " + std::string(py::str(obj.get_type().attr("__name__"))) +
                         "; give a CSV file's path or a dict of columns (name -> numbers)");
  }
  andi::oracle::Table t;
  t.source = which + " (a dict of columns)";
  for (const auto& [key, value] : obj.cast<py::dict>()) {
    const std::string name = py::str(key);
    const auto column = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!column || column.ndim() != 1) {
      throw py::value_error("andi.compare: column '" + name + "' of " + which + " is not a 1-D array of numbers");
    }
    std::vector<double> data(column.data(), column.data() + column.size());
    for (std::size_t row = 0; row < data.size(); ++row) {
      if (!std::isfinite(data[row])) {
        throw py::value_error("andi.compare: column '" + name + "' of " + which + " is not finite at row " +
                              std::to_string(row) + " (" + std::string(py::str(py::float_(data[row]))) + ")");
      }
    }
    if (!t.data.empty() && data.size() != t.rows()) {
      throw py::value_error("andi.compare: column '" + name + "' of " + which + " has " + std::to_string(data.size()) +
                            " rows, column '" + t.columns.front() + "' " + std::to_string(t.rows()));
    }
    t.columns.push_back(name);
    t.data.push_back(std::move(data));
  }
  return t;
}

// A JSON argument (a column map, tolerances): a file by its path, or the object itself.
std::pair<std::string, std::string> json_argument(const py::handle& obj, const std::string& what) {
  if (const auto path = path_of(obj)) return {andi::read_text_file(*path), *path};
  return {to_json(obj, what).dump(), what};
}

// [impl->dsn~python-compare-run~1]
py::dict compare(const py::object& ref_arg, const py::object& other_arg, const py::object& map,
                 const py::object& tolerances) {
  const andi::oracle::Table ref = table_of(ref_arg, "ref");
  andi::oracle::Table other = table_of(other_arg, "other");
  if (!map.is_none()) {
    const auto [text, source] = json_argument(map, "map");
    andi::oracle::rename_columns(other, andi::oracle::parse_column_map(text, source), source);
  }
  andi::oracle::AppliedTolerances tol;
  if (!tolerances.is_none()) {
    const auto [text, source] = json_argument(tolerances, "tolerances");
    tol = {andi::oracle::parse_tolerances(text, source),
           path_of(tolerances) ? "from " + source + " (tolerances=)" : "given as a dict (tolerances=)", false};
  } else if (const auto path = path_of(ref_arg)) {
    tol = andi::oracle::default_compare_tolerances(*path);
  } else {
    tol.applied = "none given: exact comparison";
  }
  const andi::oracle::Comparison c = andi::oracle::compare(ref, other, tol.tolerances);
  py::list columns;
  for (const andi::oracle::ColumnResult& r : c.columns) {
    py::dict col;
    col["column"] = r.column;
    col["within"] = r.within;
    col["worst_excess"] = r.worst_excess;
    col["worst_error"] = r.worst_error;
    col["time"] = r.time;
    col["first_outside_time"] = r.first_outside_time ? py::object(py::float_(*r.first_outside_time)) : py::none();
    col["stage"] = andi::oracle::stage_name(r.stage);
    columns.append(col);
  }
  const auto name_of = [](const andi::oracle::ColumnResult* r) {
    return r ? py::object(py::str(r->column)) : py::none();
  };
  py::dict out;
  out["within"] = c.within();
  out["grid_ok"] = c.grid_ok;
  out["problems"] = c.problems;
  out["columns"] = columns;
  out["worst"] = name_of(c.worst());
  out["first_departure"] = name_of(c.first_departure());
  out["tolerances"] = tol.applied;
  out["report"] = andi::oracle::format_comparison(c, ref.source, other.source);
  return out;
}

py::list scenarios() {
  py::list out;
  for (const andi::sim::Scenario& s : andi::sim::scenarios()) {
    py::dict d;
    d["name"] = s.name;
    d["description"] = s.description;
    d["kind"] = std::holds_alternative<andi::sim::F15RunOptions>(s.options) ? "F-15" : "wing rock";
    out.append(d);
  }
  return out;
}

py::list parameters() {
  const andi::sim::F15RunOptions defaults;
  py::list out;
  for (const andi::sim::RunParameter& p : andi::sim::f15_run_parameters()) {
    py::dict d;
    d["name"] = p.name;
    d["unit"] = p.unit;
    d["default"] = p.get(defaults);
    d["low"] = p.low;
    d["high"] = p.high;
    d["low_open"] = p.low_open;
    d["whole"] = p.whole;
    d["description"] = p.description;
    out.append(d);
  }
  return out;
}

// [impl->dsn~python-compare-run~1]
py::dict run(const std::string& scenario, const std::optional<double>& duration_s, int log_every,
             const std::string& config, const py::dict& parameters) {
  andi::sim::RunRequest request;
  request.scenario = scenario;
  request.duration_s = duration_s;
  request.log_every_frames = log_every;
  request.config = config;
  for (const auto& [key, value] : parameters) {
    const std::string name = py::str(key);
    if (!py::isinstance<py::bool_>(value) && !py::isinstance<py::int_>(value) && !py::isinstance<py::float_>(value) &&
        !py::hasattr(value, "__float__")) {
      throw py::type_error("andi.run: parameter '" + name + "' is a " +
                           std::string(py::str(value.get_type().attr("__name__"))) + ", not a number");
    }
    request.parameters.emplace_back(name, value.cast<double>());
  }
  const andi::sim::ScenarioOptions options = andi::sim::scenario_options(request);
  andi::sim::ScenarioRun result = [&] {
    py::gil_scoped_release release;
    return andi::sim::run_scenario(options);
  }();
  const andi::sim::CsvLog& log = result.log;
  py::dict columns;
  for (std::size_t c = 0; c < log.columns().size(); ++c) {
    py::array_t<double> column(static_cast<py::ssize_t>(log.rows()));
    auto values = column.mutable_unchecked<1>();
    for (std::size_t row = 0; row < log.rows(); ++row) values(static_cast<py::ssize_t>(row)) = log.at(row, c);
    columns[py::str(log.columns()[c])] = column;
  }
  py::dict out;
  out["log"] = columns;
  out["summary"] = result.summary;
  out["metadata"] = to_python(
      andi::sim::run_metadata(andi::sim::scenario(scenario), options, log, std::string("andi ") + ANDI_VERSION));
  return out;
}

// The conformance vectors (dsn~python-install~1): beside an installed module, at
// ANDI_INSTALLED_VECTORS_FROM_MODULE from the folder of the shared object (found through
// dladdr: an extension module's __file__ is set only after its initialisation), else the source
// tree's golden/vectors.
std::string default_vectors_dir() {
  Dl_info info;
  if (dladdr(reinterpret_cast<const void*>(&default_vectors_dir), &info) != 0 && info.dli_fname != nullptr) {
    const std::filesystem::path installed =
        (std::filesystem::path(info.dli_fname).parent_path() / ANDI_INSTALLED_VECTORS_FROM_MODULE).lexically_normal();
    std::error_code ec;
    if (std::filesystem::is_directory(installed, ec)) return installed.string();
  }
  return ANDI_VECTORS_DIR;
}

}  // namespace

// [impl->req~python-package~1]
// [impl->dsn~python-install~1]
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
  m.def("conform", &conform, py::arg("item"), py::arg("function"), py::arg("vectors") = default_vectors_dir(),
        "Runs function(inputs) -> outputs over the item's conformance vectors (<vectors>/<item>.json) and "
        "checks the outputs: a dict with ok, vectors, failures, failed (name, problems, worst_field, ...), "
        "problems and summary (the text andi conform prints)");
  m.def("compare", &compare, py::arg("ref"), py::arg("other"), py::arg("map") = py::none(),
        py::arg("tolerances") = py::none(),
        "Compares two logs as andi compare does: each a CSV file's path or a dict of columns (name -> numbers, the "
        "first the grid); map renames other's columns ({their: ours}), tolerances ({\"default\": {\"atol\", \"rtol\"}, "
        "\"columns\": {...}}), each a dict or a JSON file's path. Without tolerances a golden file "
        "golden/<case>.approved.csv brings its case's own, anything else is compared exactly. A dict with within, "
        "grid_ok, problems, columns (per column within, worst_excess, worst_error, time, first_outside_time, stage), "
        "worst, first_departure, tolerances (which were applied) and report (the text andi compare prints)");
  m.def("scenarios", &scenarios, "The scenarios of andi run: name, description, kind (wing rock or F-15)");
  m.def("parameters", &parameters,
        "The F-15 run parameters (andi sweep --list-parameters): name, unit, default, low, high, low_open, whole, "
        "description");
  m.def("run", &run, py::arg("scenario"), py::arg("duration_s") = std::nullopt, py::arg("log_every") = 1,
        py::arg("config") = std::string(), py::arg("parameters") = py::dict(),
        "Flies a scenario as andi run does: duration_s in s (default the scenario's), log_every frames, a named "
        "configuration (F-15), parameters by name ({name: value}, andi.parameters(); wing rock takes adaptation, seed "
        "and plant_substeps). A dict with log (column name -> float64 array, units in the names), summary (the "
        "text andi run prints) and metadata (what andi run --out writes beside the log)");
  m.attr("vectors_dir") = default_vectors_dir();
}
