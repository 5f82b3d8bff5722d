#include "andi/sim/scenarios.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "andi/core/error.hpp"
#include "andi/sim/parameters.hpp"

namespace andi::sim {

namespace {

// The items every golden run of a kind exercises, then the items of the case's own features.
std::vector<std::string> wing_rock_items() {
  return {"req~closed-loop-runner~1", "dsn~wing-rock-scenario~1", "req~golden-files~1"};
}
std::vector<std::string> f15_items(const F15RunOptions& f, bool manoeuvre, std::vector<std::string> case_items) {
  std::vector<std::string> items{"req~golden-files~1", "req~sim-setup~1"};
  if (manoeuvre) {
    // The commands, the lag state x_alpha and the Fig. 4 damping moments (logged, non-zero:
    // alpha leaves the trim and passes the 20 deg onset), the true Delta beside nu_ad.
    const bool sim1 = f.scenario == F15Case::sim1;
    items.insert(items.end(),
                 {sim1 ? "req~sim1~1" : "req~sim2~1", sim1 ? "dsn~sim1-command-timing~1" : "dsn~sim2-command-timing~1",
                  "req~eq47~1", "req~fig4~1", "dsn~fig4-damping-modification~1", "dsn~fig13-true-inversion-error~1"});
    if (f.adaptation) items.insert(items.end(), {"req~fig7~1", "req~eq70~1"});  // estimator and hedge in the loop
    if (f.tvc) items.push_back("dsn~eq65-moment-margins~1");                    // S_p, S_alpha, S_beta logged
  }
  items.insert(items.end(), case_items.begin(), case_items.end());
  return items;
}

}  // namespace

// [impl->req~cli-run~1]
// [impl->dsn~fig9-run-configurations~1]
const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all = [] {
    std::vector<Scenario> s;
    WingRockRunOptions o;
    s.push_back({"wingrock", "Section IV design on the wing-rock benchmark, with adaptation", o, wing_rock_items()});
    o.adaptation = false;
    s.push_back({"wingrock-no-adaptation", "the same, NN off", o, wing_rock_items()});
    o = {};
    o.uncertainty = WingRockUncertainty::exact_shl;
    s.push_back(
        {"wingrock-exact-shl", "wing rock with an uncertainty that is exactly an SHL network", o, wing_rock_items()});
    o.adaptation = false;
    s.push_back({"wingrock-exact-shl-no-adaptation", "the same, NN off", o, wing_rock_items()});
    // The trim held: sim2's commands before its start (alpha_c = alpha_trim, p_s,c = 0) for 10 s.
    F15RunOptions f;
    f.scenario = F15Case::sim2;
    f.sim2.start_s = std::numeric_limits<double>::infinity();
    f.duration_s = 10.0;
    f.adaptation = false;
    s.push_back({"trim", "F-15 trim (Mach 0.32, 5000 m, RSS) held 10 s by the controller, NN and PCH off", f,
                 f15_items(f, false, {})});
    f = {};
    s.push_back({"sim1",
                 "F-15 high-alpha manoeuvre: alpha 0, 40 deg at 5 s, back at 15 s, p_s doublet (NN/PCH, RSS, TVC)", f,
                 f15_items(f, true, {"dsn~fig9-run-configurations~1", "dsn~eq47-rss~1"})});
    f.adaptation = false;
    s.push_back({"sim1-no-adaptation", "the same, NN and PCH off", f,
                 f15_items(f, true, {"dsn~fig9-run-configurations~1", "dsn~eq47-rss~1"})});
    f = {};
    f.rss = false;
    s.push_back({"sim1-no-rss", "sim1 with the baseline (stable) centre of gravity", f,
                 f15_items(f, true, {"dsn~fig9-run-configurations~1", "dsn~eq47-rss~1"})});
    f.adaptation = false;
    s.push_back({"sim1-no-adaptation-no-rss",
                 "sim1-no-adaptation with the baseline centre of gravity (RSS alone changed)", f,
                 f15_items(f, true, {"dsn~eq47-rss~1"})});
    f = {};
    f.tvc = false;
    s.push_back(
        {"sim1-no-tvc", "sim1 without thrust vectoring", f, f15_items(f, true, {"dsn~fig9-run-configurations~1"})});
    f = {};
    f.scenario = F15Case::sim2;
    s.push_back({"sim2", "F-15 simultaneous alpha 30 deg and p_s 25 deg/s from 5 s (NN/PCH, RSS, TVC)", f,
                 f15_items(f, true, {})});
    f.adaptation = false;
    s.push_back({"sim2-no-adaptation", "the same, NN and PCH off", f, f15_items(f, true, {})});
    return s;
  }();
  return all;
}

const Scenario& scenario(const std::string& name) {
  for (const auto& s : scenarios()) {
    if (s.name == name) return s;
  }
  std::string known;
  for (const auto& s : scenarios()) known += (known.empty() ? "" : ", ") + s.name;
  throw Error("unknown scenario '" + name + "' (known: " + known + ")");
}

const WingRockRunOptions& wing_rock_options(const Scenario& s) {
  if (const auto* o = std::get_if<WingRockRunOptions>(&s.options)) return *o;
  throw Error("scenario '" + s.name + "' is an F-15 case; this tool exists for the wing-rock benchmark only");
}

ScenarioRun run_scenario(const ScenarioOptions& options) {
  if (const auto* w = std::get_if<WingRockRunOptions>(&options)) {
    WingRockRun run = run_wing_rock(*w);
    return {std::move(run.log), format_summary(*w, run.summary)};
  }
  const auto& f = std::get<F15RunOptions>(options);
  F15Run run = run_f15(f);
  return {std::move(run.log), format_summary(f, run.summary)};
}

void set_log_every_frames(ScenarioOptions& options, int n) {
  if (n < 1) throw Error("log interval " + std::to_string(n) + " frames: must be at least 1");
  if (auto* f = std::get_if<F15RunOptions>(&options)) {
    f->log_every_frames = n;
  } else if (n != 1) {
    throw Error("a log interval of " + std::to_string(n) + " frames applies to the F-15 scenarios only");
  }
}

void set_duration(ScenarioOptions& options, double duration_s) {
  if (!std::isgreater(duration_s, 0.0) || !std::isfinite(duration_s)) {  // quiet on NaN (dsn~test-fp-traps~1)
    throw Error("duration " + std::to_string(duration_s) + " s: must be a finite number > 0");
  }
  std::visit([duration_s](auto& o) { o.duration_s = duration_s; }, options);
}

namespace {

// The three parameters of the F-15 table that a wing-rock run has too, with the same names and
// ranges (dsn~run-request~1).
void set_wing_rock_parameter(WingRockRunOptions& w, const std::string& scenario_name, const std::string& name,
                             double value) {
  if (name != "adaptation" && name != "seed" && name != "plant_substeps") {
    throw Error("parameter " + name + " applies to the F-15 scenarios; '" + scenario_name +
                "' takes adaptation, seed and plant_substeps");
  }
  check_run_parameter(f15_run_parameter(name), value);
  if (name == "adaptation") {
    w.adaptation = value != 0.0;
  } else if (name == "seed") {
    w.seed = static_cast<std::uint64_t>(value);
  } else {
    w.plant_substeps = static_cast<int>(value);
  }
}

}  // namespace

// [impl->dsn~run-request~1]
ScenarioOptions scenario_options(const RunRequest& request) {
  const Scenario& s = scenario(request.scenario);
  ScenarioOptions options = s.options;
  if (request.duration_s) {
    const double d = *request.duration_s;
    if (!std::isgreaterequal(d, kMinRunDurationS) || !std::islessequal(d, kMaxRunDurationS)) {  // quiet on NaN
      throw Error("duration " + shortest_number(d) + " s of '" + s.name +
                  "' is not in [0.01, 1000] s: at least one 10 ms frame, at most 1000 s (the log keeps every "
                  "frame's row in memory)");
    }
    set_duration(options, d);
  }
  set_log_every_frames(options, request.log_every_frames);
  if (auto* w = std::get_if<WingRockRunOptions>(&options)) {
    if (!request.config.empty()) {
      throw Error("the configuration '" + request.config + "' applies to the F-15 scenarios, not to '" + s.name + "'");
    }
    for (const auto& [name, value] : request.parameters) set_wing_rock_parameter(*w, s.name, name, value);
    return options;
  }
  auto& f = std::get<F15RunOptions>(options);
  if (!request.config.empty()) apply_named_configuration(f, request.config);
  for (const auto& [name, value] : request.parameters) set_run_parameter(f, name, value);
  return options;
}

ScenarioSteps scenario_steps(const ScenarioOptions& options) {
  if (const auto* w = std::get_if<WingRockRunOptions>(&options)) {
    return {w->frame_s, w->plant_substeps, w->duration_s, w->seed, 1};
  }
  const auto& f = std::get<F15RunOptions>(options);
  const double duration = f.duration_s > 0              ? f.duration_s
                          : f.scenario == F15Case::sim1 ? f.sim1.duration_s
                                                        : f.sim2.duration_s;
  return {0.01, f.plant_substeps, duration, f.seed, f.log_every_frames};
}

}  // namespace andi::sim
