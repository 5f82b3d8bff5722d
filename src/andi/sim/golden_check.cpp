#include "andi/sim/golden_check.hpp"

#include <cmath>
#include <sstream>

#include "andi/core/error.hpp"
#include "andi/core/json_text.hpp"
#include "andi/core/text_file.hpp"

namespace andi::sim {

namespace fs = std::filesystem;

// [impl->req~robust-bad-input~1]
nlohmann::json read_golden_metadata(const fs::path& meta) {
  const nlohmann::json m = parse_json(read_text_file(meta), "golden metadata '" + meta.string() + "'");
  if (!m.is_object() || !m.contains("tolerances")) {
    throw Error("golden metadata '" + meta.string() + "': no \"tolerances\" entry");
  }
  if (m.contains("log_every_frames") && !(m["log_every_frames"].is_number_integer() && m["log_every_frames"] >= 1)) {
    throw Error("golden metadata '" + meta.string() + "': \"log_every_frames\" must be an integer >= 1, not " +
                m["log_every_frames"].dump());
  }
  if (m.contains("check_until_s") && !(m["check_until_s"].is_number() && m["check_until_s"] > 0)) {
    throw Error("golden metadata '" + meta.string() + "': \"check_until_s\" must be a number > 0, not " +
                m["check_until_s"].dump());
  }
  return m;
}

namespace {

// The rows of `table` up to time t_max (its first column), to the grid's comparison allowance.
oracle::Table rows_until(oracle::Table table, double t_max) {
  const auto& t = table.data.front();
  std::size_t n = 0;
  while (n < t.size() && t[n] <= t_max + 1e-9 * (1.0 + std::abs(t_max))) ++n;
  for (auto& column : table.data) column.resize(n);
  return table;
}

}  // namespace

std::string GoldenCheck::report() const {
  std::ostringstream out;
  if (check_until_s) {
    out << case_name << ": checked up to t = " << *check_until_s << " s of " << approved_end_s
        << " s (check_until_s: " << check_until_reason << ")\n";
  }
  out << oracle::format_comparison(comparison, approved.string(), "run " + case_name);
  return out.str();
}

// [impl->req~golden-files~1]
// [impl->dsn~golden-check-until~1]
GoldenCheck check_golden_case(const Scenario& s, const fs::path& dir) {
  GoldenCheck g;
  g.case_name = s.name;
  g.approved = dir / (s.name + ".approved.csv");
  const fs::path meta = dir / (s.name + ".json");
  const nlohmann::json m = read_golden_metadata(meta);
  const oracle::Tolerances tol = oracle::parse_tolerances(m.at("tolerances").dump(), meta.string());
  ScenarioOptions options = s.options;
  set_log_every_frames(options, m.value("log_every_frames", 1));
  oracle::Table reference = oracle::parse_csv(read_text_file(g.approved), g.approved.string());
  // A log without rows is refused by oracle::compare below (dsn~cli-log-needs-rows~1).
  if (!reference.data.front().empty()) g.approved_end_s = reference.data.front().back();
  // A case checked only up to check_until_s is flown only that far (the run is causal: its rows
  // up to there are those of the full run).
  if (m.contains("check_until_s")) {
    g.check_until_s = m["check_until_s"].get<double>();
    g.check_until_reason = m.value("check_until_reason", std::string("no reason given"));
    set_duration(options, *g.check_until_s);
    reference = rows_until(std::move(reference), *g.check_until_s);
  }
  g.received_csv = run_scenario(options).log.to_csv();
  g.comparison = oracle::compare(reference, oracle::parse_csv(g.received_csv, "run " + s.name), tol);
  return g;
}

}  // namespace andi::sim
