#include "andi/sim/scenarios.hpp"

#include "andi/core/error.hpp"

namespace andi::sim {

// [impl->req~cli-run~1]
// [impl->dsn~fig9-run-configurations~1]
const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all = [] {
    std::vector<Scenario> s;
    WingRockRunOptions o;
    s.push_back({"wingrock", "Section IV design on the wing-rock benchmark, with adaptation", o});
    o.adaptation = false;
    s.push_back({"wingrock-no-adaptation", "the same, NN off", o});
    o = {};
    o.uncertainty = WingRockUncertainty::exact_shl;
    s.push_back({"wingrock-exact-shl", "wing rock with an uncertainty that is exactly an SHL network", o});
    o.adaptation = false;
    s.push_back({"wingrock-exact-shl-no-adaptation", "the same, NN off", o});
    F15RunOptions f;
    s.push_back({"sim1", "F-15 high-alpha manoeuvre: alpha 0, 40 deg at 5 s, back at 15 s, p_s doublet (NN/PCH, RSS, TVC)", f});
    f.adaptation = false;
    s.push_back({"sim1-no-adaptation", "the same, NN and PCH off", f});
    f = {};
    f.rss = false;
    s.push_back({"sim1-no-rss", "sim1 with the baseline (stable) centre of gravity", f});
    f = {};
    f.tvc = false;
    s.push_back({"sim1-no-tvc", "sim1 without thrust vectoring", f});
    f = {};
    f.scenario = F15Case::sim2;
    s.push_back({"sim2", "F-15 simultaneous alpha 30 deg and p_s 25 deg/s from 5 s (NN/PCH, RSS, TVC)", f});
    f.adaptation = false;
    s.push_back({"sim2-no-adaptation", "the same, NN and PCH off", f});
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

ScenarioSteps scenario_steps(const ScenarioOptions& options) {
  if (const auto* w = std::get_if<WingRockRunOptions>(&options)) {
    return {w->frame_s, w->plant_substeps, w->duration_s, w->seed,
            {"req~closed-loop-runner~1", "dsn~wing-rock-scenario~1", "req~golden-files~1"}};
  }
  const auto& f = std::get<F15RunOptions>(options);
  const double duration = f.duration_s > 0 ? f.duration_s
                          : f.scenario == F15Case::sim1 ? f.sim1.duration_s
                                                        : f.sim2.duration_s;
  return {0.01, f.plant_substeps, duration, f.seed,
          {f.scenario == F15Case::sim1 ? "req~sim1~1" : "req~sim2~1", "req~sim-setup~1", "req~golden-files~1"}};
}

}  // namespace andi::sim
