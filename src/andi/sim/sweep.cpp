#include "andi/sim/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"
#include "andi/core/json_text.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/sim/claims.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/scenarios.hpp"

namespace andi::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A run has departed when the sideslip passes 10 deg or alpha leaves the aerodynamic tables
// (60 deg): neither design comes back from there in any run of dsn~sim1-lateral-margin~1.
constexpr double kDepartureBetaDeg = 10.0, kDepartureAlphaDeg = 60.0;

const std::vector<std::string>& f15_metric_names() {
  static const std::vector<std::string> names{
      "alpha_max_deg",    "alpha_overshoot_deg", "alpha_settle_s", "rms_alpha_error_deg", "rms_p_s_error_deg_s",
      "max_abs_beta_deg", "ratio_p_s",           "ratio_alpha",    "ratio_beta",          "departed",
      "sup_E_norm",       "sup_Etilde_norm",     "sup_Z_norm"};
  return names;
}

std::vector<std::string> claims_metric_names() {
  std::vector<std::string> names{"claims_agree",          "claims_agree_training", "claims_agree_held_out",
                                 "claims_not_comparable", "sim2_ratio_p_s",        "sim2_ratio_alpha",
                                 "sim2_ratio_beta"};
  for (const ClaimResult& c : evaluate_claims({})) names.push_back("claim." + c.id);
  return names;
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t x = seed ^ (index * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

F15RunOptions case_options(const F15RunOptions& base, const SweepSpec& spec, const std::vector<double>& values) {
  F15RunOptions o = base;
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) set_run_parameter(o, spec.parameters[j].name, values[j]);
  return o;
}

std::string json_number(double v) { return std::isfinite(v) ? shortest_number(v) : "null"; }
std::string csv_number(double v) { return std::isfinite(v) ? shortest_number(v) : "nan"; }

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += (c == '"') ? std::string("\"\"") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a partial last line (an interrupted write) is dropped
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

long long row_index(const std::string& line, const std::string& path) {
  try {
    std::size_t used = 0;
    const long long i = std::stoll(line.substr(0, line.find(',')), &used);
    if (i >= 0) return i;
  } catch (const std::exception&) {}
  throw Error(path + ": the row '" + line.substr(0, 40) + "' does not start with a case index");
}

}  // namespace

// [impl->dsn~sweep-runs~1]
SweepSpec parse_sweep(const std::string& json_text, const std::string& source_name) {
  const nlohmann::json j = parse_json(json_text, source_name);
  auto fail = [&](const std::string& why) { return Error(source_name + ": " + why + " (dsn~sweep-runs~1)"); };
  if (!j.is_object()) throw fail("a sweep file is a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "scenario" && key != "parameters" && key != "samples" && key != "seed") {
      throw fail("unknown key '" + key + "' (known: scenario, parameters, samples, seed)");
    }
  }
  SweepSpec spec;
  if (!j.contains("scenario") || !j["scenario"].is_string())
    throw fail("'scenario' must name a scenario or \"claims\"");
  spec.scenario = j["scenario"].get<std::string>();
  if (spec.scenario != "claims") {
    const Scenario& s = scenario(spec.scenario);
    if (!std::holds_alternative<F15RunOptions>(s.options))
      throw fail("'" + spec.scenario + "' is not an F-15 scenario");
  }
  if (j.contains("samples")) {
    if (!j["samples"].is_number_integer() || j["samples"].get<long long>() < 1 ||
        j["samples"].get<long long>() > 1000000) {
      throw fail("'samples' must be a whole number in [1, 1000000]");
    }
    spec.samples = j["samples"].get<long long>();
  }
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) throw fail("'seed' must be a whole number >= 0");
    spec.seed = j["seed"].get<std::uint64_t>();
  }
  if (!j.contains("parameters") || !j["parameters"].is_array() || j["parameters"].empty()) {
    throw fail("'parameters' must be a non-empty array of {\"name\": ..., \"grid\" | \"uniform\" | \"normal\": ...}");
  }
  const F15RunOptions probe;
  for (const nlohmann::json& p : j["parameters"]) {
    if (!p.is_object() || !p.contains("name") || !p["name"].is_string()) throw fail("each parameter needs a \"name\"");
    SweepParameter sp;
    sp.name = p["name"].get<std::string>();
    const RunParameter& known = f15_run_parameter(sp.name);
    for (const SweepParameter& other : spec.parameters) {
      if (other.name == sp.name) throw fail("parameter '" + sp.name + "' is given twice");
    }
    if (spec.scenario == "claims" && (sp.name == "adaptation" || sp.name == "rss" || sp.name == "tvc")) {
      throw fail("'" + sp.name + "' is fixed by each of the claims' runs");
    }
    const int kinds = static_cast<int>(p.contains("grid")) + static_cast<int>(p.contains("uniform")) +
                      static_cast<int>(p.contains("normal"));
    if (kinds != 1 || p.size() != 2)
      throw fail("parameter '" + sp.name + "' needs exactly one of grid, uniform, normal");
    auto numbers = [&](const nlohmann::json& a, const char* what) {
      std::vector<double> v;
      if (!a.is_array()) throw fail("'" + sp.name + "': " + what + " must be an array of numbers");
      for (const auto& x : a) {
        if (!x.is_number()) throw fail("'" + sp.name + "': " + what + " must be an array of numbers");
        v.push_back(x.get<double>());
      }
      return v;
    };
    if (p.contains("grid")) {
      sp.values = numbers(p["grid"], "grid");
      if (sp.values.empty()) throw fail("'" + sp.name + "': the grid is empty");
      F15RunOptions check = probe;
      for (double v : sp.values) set_run_parameter(check, sp.name, v);  // range checked once, here
    } else {
      sp.kind = p.contains("uniform") ? SweepParameter::Kind::uniform : SweepParameter::Kind::normal;
      const std::vector<double> ab = numbers(p.contains("uniform") ? p["uniform"] : p["normal"], "a distribution");
      if (ab.size() != 2) throw fail("'" + sp.name + "': a distribution takes two numbers");
      sp.a = ab[0];
      sp.b = ab[1];
      if (known.whole) throw fail("'" + sp.name + "' is a whole number or a switch: give it a grid");
      if (sp.kind == SweepParameter::Kind::uniform && !std::isless(sp.a, sp.b))
        throw fail("'" + sp.name + "': uniform needs a < b");
      if (sp.kind == SweepParameter::Kind::normal && !std::isgreater(sp.b, 0.0))
        throw fail("'" + sp.name + "': normal needs sd > 0");
    }
    spec.parameters.push_back(std::move(sp));
  }
  return spec;
}

long long sweep_case_count(const SweepSpec& spec) {
  long long n = 1;
  bool drawn = false;
  for (const SweepParameter& p : spec.parameters) {
    if (p.kind == SweepParameter::Kind::grid)
      n *= static_cast<long long>(p.values.size());
    else
      drawn = true;
  }
  return drawn ? n * spec.samples : n;
}

// [impl->dsn~sweep-runs~1]
std::vector<double> sweep_case_values(const SweepSpec& spec, long long index) {
  std::vector<double> values(spec.parameters.size());
  long long rest = index;
  bool drawn = false;
  for (const SweepParameter& p : spec.parameters) drawn = drawn || p.kind != SweepParameter::Kind::grid;
  if (drawn) rest /= spec.samples;  // the grid point; index % samples is the draw
  for (std::size_t j = spec.parameters.size(); j-- > 0;) {
    const SweepParameter& p = spec.parameters[j];
    if (p.kind != SweepParameter::Kind::grid) continue;
    const auto n = static_cast<long long>(p.values.size());
    values[j] = p.values[static_cast<std::size_t>(rest % n)];
    rest /= n;
  }
  nn::SeededUniform draw(mix(spec.seed, static_cast<std::uint64_t>(index)));
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    const SweepParameter& p = spec.parameters[j];
    if (p.kind == SweepParameter::Kind::uniform) values[j] = draw.next(p.a, p.b);
    if (p.kind == SweepParameter::Kind::normal) {
      const double u1 = 1.0 - draw.next(), u2 = draw.next();  // Box-Muller, u1 in (0, 1]
      values[j] = p.a + p.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
  }
  return values;
}

std::vector<std::string> sweep_metric_names(const std::string& scenario_name) {
  return scenario_name == "claims" ? claims_metric_names() : f15_metric_names();
}

// [impl->dsn~sweep-runs~1]
SweepCaseResult run_sweep_case(const SweepSpec& spec, long long index) {
  SweepCaseResult r;
  r.index = index;
  r.values = sweep_case_values(spec, index);
  const std::vector<std::string> names = sweep_metric_names(spec.scenario);
  r.metrics.assign(names.size(), kNaN);
  const double cpu0 = thread_cpu_seconds();
  try {
    if (spec.scenario == "claims") {
      const std::vector<double>& values = r.values;
      const ClaimLogs logs = fly_claim_runs({}, [&](F15RunOptions& o) { o = case_options(o, spec, values); });
      const std::vector<ClaimResult> claims = evaluate_claims(logs);
      double agree = 0, training = 0, held_out = 0, not_comparable = 0;
      for (std::size_t i = 0; i < claims.size(); ++i) {
        const ClaimResult& c = claims[i];
        const bool yes = c.verdict == Verdict::agrees;
        agree += yes;
        (training_claim(c.id) ? training : held_out) += yes;
        not_comparable += c.verdict == Verdict::not_comparable;
        r.metrics[7 + i] = c.verdict == Verdict::not_comparable ? kNaN : yes ? 1.0 : 0.0;
        if (c.id == "sim2-nu_ad-tracks-Delta") {
          for (const auto& [key, slot] :
               {std::pair{"p_s_all", 4}, std::pair{"alpha_all", 5}, std::pair{"beta_all", 6}}) {
            if (auto it = c.values.find(key); it != c.values.end())
              r.metrics[static_cast<std::size_t>(slot)] = it->second;
          }
        }
      }
      r.metrics[0] = agree;
      r.metrics[1] = training;
      r.metrics[2] = held_out;
      r.metrics[3] = not_comparable;
    } else {
      F15RunOptions o = case_options(std::get<F15RunOptions>(scenario(spec.scenario).options), spec, r.values);
      o.log_every_frames = 1000000;  // only the summary and the frame callback are read
      double sup_E = 0.0, sup_Etilde = 0.0, sup_Z = 0.0;
      o.on_frame = [&](const F15FrameSignals& f) {
        sup_E = std::max(sup_E, f.E.norm());
        sup_Etilde = std::max(sup_Etilde, (f.E - f.frame.E_hat).norm());
        // ||Z||_F of the three channels' weights together: ||Z||_F^2 = sum of ||W||_F^2 + ||V||_F^2 (eq17).
        double z2 = 0.0;
        for (std::size_t c = 0; c < 3; ++c)
          z2 += f.frame.W_norm[c] * f.frame.W_norm[c] + f.frame.V_norm[c] * f.frame.V_norm[c];
        sup_Z = std::max(sup_Z, std::sqrt(z2));
      };
      const F15Summary s = run_f15(o).summary;
      const bool departed = s.max_abs_beta_deg > kDepartureBetaDeg || s.alpha_max_deg > kDepartureAlphaDeg;
      r.metrics = {s.alpha_max_deg,
                   s.alpha_overshoot_deg,
                   s.alpha_settle_s,
                   s.rms_alpha_error_deg,
                   s.rms_p_s_error_deg_s,
                   s.max_abs_beta_deg,
                   s.nrms_delta_minus_nu_ad[0],
                   s.nrms_delta_minus_nu_ad[1],
                   s.nrms_delta_minus_nu_ad[2],
                   departed ? 1.0 : 0.0,
                   sup_E,
                   sup_Etilde,
                   sup_Z};
    }
  } catch (const Error& e) {
    r.status = "error";
    r.error = e.what();
  }
  r.cpu_s = thread_cpu_seconds() - cpu0;
  return r;
}

// (Built with append: GCC 12 warns falsely, -Wrestrict, on "," + std::string temporaries.)
std::string sweep_csv_header(const SweepSpec& spec) {
  std::string h = "case,status";
  for (const SweepParameter& p : spec.parameters) h.append(",").append(p.name);
  for (const std::string& m : sweep_metric_names(spec.scenario)) h.append(",").append(m);
  return h.append(",error");
}

std::string sweep_csv_row(const SweepSpec& spec, const SweepCaseResult& r) {
  (void)spec;
  std::string row = std::to_string(r.index);
  row.append(",").append(r.status);
  for (double v : r.values) row.append(",").append(csv_number(v));
  for (double v : r.metrics) row.append(",").append(csv_number(v));
  return row.append(",").append(csv_field(r.error));
}

std::string sweep_json_line(const SweepSpec& spec, const SweepCaseResult& r) {
  // Written by hand so that every number has its shortest round-trip form.
  std::string s = "{\"case\":";
  s.append(std::to_string(r.index))
      .append(",\"status\":")
      .append(nlohmann::json(r.status).dump())
      .append(",\"parameters\":{");
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    s.append(j ? "," : "")
        .append(nlohmann::json(spec.parameters[j].name).dump())
        .append(":")
        .append(json_number(r.values[j]));
  }
  s.append("},\"metrics\":{");
  const std::vector<std::string> names = sweep_metric_names(spec.scenario);
  for (std::size_t j = 0; j < names.size(); ++j) {
    s.append(j ? "," : "").append(nlohmann::json(names[j]).dump()).append(":").append(json_number(r.metrics[j]));
  }
  return s.append("},\"error\":").append(nlohmann::json(r.error).dump()).append("}");
}

namespace {

// One CSV line split into fields (a quoted field may hold commas and doubled quotes).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        fields.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

// [impl->dsn~sweep-runs~1]
std::string sweep_heat_map_script(const std::string& csv_text, const std::string& source, const std::string& x,
                                  const std::string& y, const std::string& metric,
                                  const std::vector<std::pair<std::string, double>>& where) {
  std::istringstream in(csv_text);
  std::string line;
  if (!std::getline(in, line)) throw Error(source + ": empty");
  const std::vector<std::string> header = csv_fields(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    std::string known;
    for (std::size_t i = 2; i + 1 < header.size(); ++i) known += (known.empty() ? "" : ", ") + header[i];
    throw Error(source + ": no column '" + name + "' (columns: " + known + ")");
  };
  const std::size_t cx = column(x), cy = column(y), cm = column(metric), cs = column("status");
  const std::optional<std::size_t> cd = [&]() -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == "departed") return i;
    return std::nullopt;
  }();
  std::vector<std::pair<std::size_t, double>> filters;
  for (const auto& [name, value] : where) filters.emplace_back(column(name), value);
  struct Cell {
    double x, y, value;
    bool departed, failed;
  };
  std::vector<Cell> cells;
  std::vector<double> xs, ys;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() != header.size())
      throw Error(source + ": a row has " + std::to_string(f.size()) + " fields, the header " +
                  std::to_string(header.size()));
    bool keep = true;
    for (const auto& [c, v] : filters) keep = keep && std::stod(f[c]) == v;
    if (!keep) continue;
    Cell cell{std::stod(f[cx]), std::stod(f[cy]), std::stod(f[cm]), cd && f[*cd] == "1", f[cs] != "ok"};
    for (const Cell& other : cells) {
      if (other.x == cell.x && other.y == cell.y) {
        throw Error(source + ": several rows at " + x + " = " + shortest_number(cell.x) + ", " + y + " = " +
                    shortest_number(cell.y) + "; fix the other parameters with --where NAME=VALUE");
      }
    }
    cells.push_back(cell);
    if (std::find(xs.begin(), xs.end(), cell.x) == xs.end()) xs.push_back(cell.x);
    if (std::find(ys.begin(), ys.end(), cell.y) == ys.end()) ys.push_back(cell.y);
  }
  if (cells.empty()) throw Error(source + ": no row matches the --where filters");
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  auto index_of = [](const std::vector<double>& v, double a) { return std::find(v.begin(), v.end(), a) - v.begin(); };
  auto tics = [](const std::vector<double>& v) {
    std::string t = "(";
    for (std::size_t i = 0; i < v.size(); ++i)
      t.append(i ? ", " : "").append("\"").append(shortest_number(v[i])).append("\" ").append(std::to_string(i));
    return t.append(")");
  };
  std::string filter_text;
  for (const auto& [name, value] : where)
    filter_text.append(filter_text.empty() ? "" : ", ").append(name).append(" = ").append(shortest_number(value));
  std::ostringstream g;
  g << "# andi sweep plot: " << metric << " over " << x << " and " << y << " from " << source << "\n"
    << "if (!exists(\"png\")) png = 'sweep.png'\n"
    << "set terminal pngcairo size 1000,750 font ',11' noenhanced\nset output png\n"
    << "set title \"" << metric << " (" << source << (filter_text.empty() ? "" : "; " + filter_text)
    << ")\\nD: departed (|beta| > 10 deg or alpha > 60 deg), E: the run failed, blank: no finite value\"\n"
    << "set xlabel \"" << x << "\"\nset ylabel \"" << y << "\"\nset cblabel \"" << metric << "\"\n"
    << "set xtics " << tics(xs) << "\nset ytics " << tics(ys) << "\n"
    << "set xrange [-0.5:" << xs.size() - 0.5 << "]\nset yrange [-0.5:" << ys.size() - 0.5 << "]\n"
    << "set palette rgbformulae 22,13,-31\nset view map\n$cells << EOD\n";
  // Every cell of the grid, x by x: gnuplot's image needs the whole grid, so a failed case, a
  // non-finite value and a pair of values without a row are NaN, which it leaves blank.
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (std::size_t j = 0; j < ys.size(); ++j) {
      const auto c =
          std::find_if(cells.begin(), cells.end(), [&](const Cell& k) { return k.x == xs[i] && k.y == ys[j]; });
      const bool value = c != cells.end() && !c->failed && std::isfinite(c->value);
      g << i << " " << j << " " << (value ? shortest_number(c->value) : std::string("NaN")) << "\n";
    }
  }
  g << "EOD\n$marks << EOD\n";
  for (const Cell& c : cells) {
    if (c.failed || c.departed)
      g << index_of(xs, c.x) << " " << index_of(ys, c.y) << " " << (c.failed ? "E" : "D") << "\n";
  }
  g << "0 0 \"\"\nEOD\n"
    << "plot $cells using 1:2:3 with image notitle, $marks using 1:2:3 with labels font ',16' tc rgb 'black' notitle\n";
  return g.str();
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int k = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n >= 1 && k >= 0 && k < n) return {k, n};
    }
  } catch (const std::exception&) {}
  throw Error("shard '" + text + "' is not K/N with 0 <= K < N (dsn~sweep-runs~1)");
}

// [impl->dsn~sweep-runs~1]
SweepRunSummary run_sweep(const SweepSpec& spec, const SweepRunOptions& options) {
  if (options.threads < 1 || options.shard_count < 1 || options.shard < 0 || options.shard >= options.shard_count) {
    throw Error("sweep (dsn~sweep-runs~1): need threads >= 1 and 0 <= shard < shard count");
  }
  if (options.out_prefix.empty()) throw Error("sweep (dsn~sweep-runs~1): no output prefix");
  const std::string csv_path = options.out_prefix + ".csv", jsonl_path = options.out_prefix + ".jsonl",
                    cpu_path = options.out_prefix + ".cpu.csv";
  const std::string header = sweep_csv_header(spec);
  SweepRunSummary summary;
  summary.total = sweep_case_count(spec);
  std::vector<long long> todo;
  for (long long i = options.shard; i < summary.total; i += options.shard_count) todo.push_back(i);
  // Resume: the rows already written (complete lines only), which must be a prefix of the shard's cases.
  std::size_t done_rows = 0;
  if (std::filesystem::exists(csv_path)) {
    const std::vector<std::string> lines = read_lines(csv_path);
    if (lines.empty() || lines[0] != header) {
      throw Error(csv_path + ": exists with another header; not this sweep's output (delete it to start anew)");
    }
    done_rows = lines.size() - 1;
    const std::vector<std::string> json_lines = read_lines(jsonl_path);
    if (done_rows > todo.size()) throw Error(csv_path + ": more rows than the shard has cases");
    for (std::size_t k = 0; k < done_rows; ++k) {
      if (row_index(lines[k + 1], csv_path) != todo[k])
        throw Error(csv_path + ": row " + std::to_string(k + 2) + " is not case " + std::to_string(todo[k]));
    }
    done_rows = std::min(done_rows, json_lines.size());  // both files end at the same case
    // Rewrite both files to the common prefix (drops a partial last line).
    std::ofstream csv(csv_path, std::ios::binary | std::ios::trunc),
        jsonl(jsonl_path, std::ios::binary | std::ios::trunc);
    csv << header << "\n";
    for (std::size_t k = 0; k < done_rows; ++k) {
      csv << lines[k + 1] << "\n";
      jsonl << json_lines[k] << "\n";
    }
  } else {
    std::ofstream csv(csv_path, std::ios::binary), jsonl(jsonl_path, std::ios::binary);
    if (!csv || !jsonl) throw Error(csv_path + ": cannot write");
    csv << header << "\n";
  }
  summary.skipped = static_cast<long long>(done_rows);
  std::ofstream csv(csv_path, std::ios::binary | std::ios::app), jsonl(jsonl_path, std::ios::binary | std::ios::app),
      cpu(cpu_path, std::ios::binary | (done_rows ? std::ios::app : std::ios::trunc));
  if (!csv || !jsonl || !cpu) throw Error(csv_path + ": cannot write");
  if (!done_rows) cpu << "case,cpu_s\n";
  // The pool: workers take the next case; the calling thread writes rows in order.
  const std::size_t n = todo.size() - done_rows;
  std::vector<std::optional<SweepCaseResult>> results(n);
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::condition_variable ready;
  auto worker = [&] {
    for (std::size_t k = next++; k < n; k = next++) {
      SweepCaseResult r = run_sweep_case(spec, todo[done_rows + k]);
      std::lock_guard<std::mutex> lock(m);
      results[k] = std::move(r);
      ready.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < options.threads; ++t) pool.emplace_back(worker);
  for (std::size_t k = 0; k < n; ++k) {
    SweepCaseResult r;
    {
      std::unique_lock<std::mutex> lock(m);
      ready.wait(lock, [&] { return results[k].has_value(); });
      r = std::move(*results[k]);
      results[k].reset();
    }
    csv << sweep_csv_row(spec, r) << "\n" << std::flush;
    jsonl << sweep_json_line(spec, r) << "\n" << std::flush;
    cpu << r.index << "," << shortest_number(r.cpu_s) << "\n";
    ++summary.run;
    if (r.status != "ok") ++summary.failed;
    if (options.on_progress)
      options.on_progress(static_cast<long long>(done_rows + k + 1), static_cast<long long>(todo.size()));
  }
  for (std::thread& t : pool) t.join();
  return summary;
}

// [impl->dsn~sweep-runs~1]
void merge_sweep(const std::vector<std::string>& shard_prefixes, const std::string& out_prefix) {
  if (shard_prefixes.empty()) throw Error("sweep merge (dsn~sweep-runs~1): no shard outputs given");
  std::string header;
  std::map<long long, std::pair<std::string, std::string>> rows;
  for (const std::string& prefix : shard_prefixes) {
    const std::string csv_path = prefix + ".csv";
    if (!std::filesystem::exists(csv_path)) throw Error(csv_path + ": no such file");
    const std::vector<std::string> lines = read_lines(csv_path), json_lines = read_lines(prefix + ".jsonl");
    if (lines.empty()) throw Error(csv_path + ": empty");
    if (header.empty()) header = lines[0];
    if (lines[0] != header) throw Error(csv_path + ": its header differs from " + shard_prefixes[0] + ".csv's");
    if (json_lines.size() != lines.size() - 1) throw Error(prefix + ".jsonl: not as many rows as " + csv_path);
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const long long i = row_index(lines[k], csv_path);
      if (!rows.emplace(i, std::pair{lines[k], json_lines[k - 1]}).second) {
        throw Error(csv_path + ": case " + std::to_string(i) + " is in two shards");
      }
    }
  }
  long long expect = 0;
  for (const auto& [i, row] : rows) {
    if (i != expect) throw Error("sweep merge: case " + std::to_string(expect) + " is in no shard");
    ++expect;
  }
  std::ostringstream csv, jsonl;
  csv << header << "\n";
  for (const auto& [i, row] : rows) {
    csv << row.first << "\n";
    jsonl << row.second << "\n";
  }
  std::ofstream(out_prefix + ".csv", std::ios::binary) << csv.str();
  std::ofstream(out_prefix + ".jsonl", std::ios::binary) << jsonl.str();
}

}  // namespace andi::sim
