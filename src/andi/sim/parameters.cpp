#include "andi/sim/parameters.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"

namespace andi::sim {
namespace {

using aircraft::units::deg_from_rad;
using aircraft::units::rad_from_deg;

double flag(bool b) { return b ? 1.0 : 0.0; }
bool on(double v) { return v != 0.0; }

}  // namespace

// [impl->dsn~sweep-parameters~1]
const std::vector<RunParameter>& f15_run_parameters() {
  using O = F15RunOptions;
  static const std::vector<RunParameter> table{
      {"adaptation", "0/1", "NN and PCH on (dsn~sim-setup-nonadaptive~1)", 0, 1, false, true,
       [](const O& o) { return flag(o.adaptation); }, [](O& o, double v) { o.adaptation = on(v); }},
      {"rss", "0/1", "relaxed static stability centre of gravity (dsn~eq47-rss~1)", 0, 1, false, true,
       [](const O& o) { return flag(o.rss); }, [](O& o, double v) { o.rss = on(v); }},
      {"tvc", "0/1", "thrust vectoring", 0, 1, false, true, [](const O& o) { return flag(o.tvc); },
       [](O& o, double v) { o.tvc = on(v); }},
      {"seed", "1", "seed of the activation potentials and V0", 1, 9007199254740992.0, false, true,
       [](const O& o) { return static_cast<double>(o.seed); },
       [](O& o, double v) { o.seed = static_cast<std::uint64_t>(v); }},
      {"plant_substeps", "1", "RK4 plant steps per 10 ms frame (dsn~sim-setup-plant-step~1)", 1, 1000, false, true,
       [](const O& o) { return static_cast<double>(o.plant_substeps); },
       [](O& o, double v) { o.plant_substeps = static_cast<int>(v); }},
      {"truth.damping_scale", "1", "scale of the truth's Fig. 4 damping increments (dsn~fig4-damping-modification~1)",
       0, 10, false, false, [](const O& o) { return o.damping_scale; }, [](O& o, double v) { o.damping_scale = v; }},
      {"sim1.doublet_rate_deg_s", "deg/s", "sim1: amplitude of the p_s doublet (dsn~sim1-command-timing~1)", -90, 90,
       false, false, [](const O& o) { return deg_from_rad(o.sim1.doublet_rad_s); },
       [](O& o, double v) { o.sim1.doublet_rad_s = rad_from_deg(v); }},
      {"sim1.doublet_start_s", "s", "sim1: start of the p_s doublet", 0, 1000, false, false,
       [](const O& o) { return o.sim1.doublet_start_s; }, [](O& o, double v) { o.sim1.doublet_start_s = v; }},
      {"controller.roll_q", "1/s", "roll-channel Lyapunov weight Q_p (dsn~eq74-roll-channel-q~1)", 0, 1000, true, false,
       [](const O& o) { return o.controller.roll_lyapunov_weight; },
       [](O& o, double v) { o.controller.roll_lyapunov_weight = v; }},
      {"controller.observer_speed", "1", "observer pole factor k_obs (dsn~eq33-observer-gain~1)", 1, 1000, true, false,
       [](const O& o) { return o.controller.observer_speed; }, [](O& o, double v) { o.controller.observer_speed = v; }},
      {"controller.v0_scale", "1", "V0 uniform in [-s, s] (dsn~eq13-initial-weights~1)", 0, 10, false, false,
       [](const O& o) { return o.controller.v0_scale; }, [](O& o, double v) { o.controller.v0_scale = v; }},
      {"controller.gamma_scale", "1", "diagnosis: factor on Gamma_v and Gamma_w (dsn~f15-adaptation-diagnosis~1)", 0,
       100, true, false, [](const O& o) { return o.controller.diagnostics.gamma_scale; },
       [](O& o, double v) { o.controller.diagnostics.gamma_scale = v; }},
      {"controller.p_scale.p_s", "1", "diagnosis: factor on the p_s training signal E^T P B", 0, 100, false, false,
       [](const O& o) { return o.controller.diagnostics.training_scale[0]; },
       [](O& o, double v) { o.controller.diagnostics.training_scale[0] = v; }},
      {"controller.p_scale.alpha", "1", "diagnosis: factor on the alpha training signal", 0, 100, false, false,
       [](const O& o) { return o.controller.diagnostics.training_scale[1]; },
       [](O& o, double v) { o.controller.diagnostics.training_scale[1] = v; }},
      {"controller.p_scale.beta", "1", "diagnosis: factor on the beta training signal", 0, 100, false, false,
       [](const O& o) { return o.controller.diagnostics.training_scale[2]; },
       [](O& o, double v) { o.controller.diagnostics.training_scale[2] = v; }},
      {"controller.nn_input_scale", "1", "diagnosis: factor on every NN input scale (> 1: smaller inputs)", 0, 1e6,
       true, false, [](const O& o) { return o.controller.diagnostics.nn_input_scale; },
       [](O& o, double v) { o.controller.diagnostics.nn_input_scale = v; }},
      {"controller.control_quotient_scale", "1",
       "factor on the scales of the control taps' difference quotients (dsn~f15-nn-inputs~1)", 0, 1e6, true, false,
       [](const O& o) { return o.controller.diagnostics.nn_control_quotient_scale; },
       [](O& o, double v) { o.controller.diagnostics.nn_control_quotient_scale = v; }},
      {"controller.nn.p_s", "0/1", "diagnosis: the p_s network adapts", 0, 1, false, true,
       [](const O& o) { return flag(o.controller.diagnostics.network_on[0]); },
       [](O& o, double v) { o.controller.diagnostics.network_on[0] = on(v); }},
      {"controller.nn.alpha", "0/1", "diagnosis: the alpha network adapts", 0, 1, false, true,
       [](const O& o) { return flag(o.controller.diagnostics.network_on[1]); },
       [](O& o, double v) { o.controller.diagnostics.network_on[1] = on(v); }},
      {"controller.nn.beta", "0/1", "diagnosis: the beta network adapts", 0, 1, false, true,
       [](const O& o) { return flag(o.controller.diagnostics.network_on[2]); },
       [](O& o, double v) { o.controller.diagnostics.network_on[2] = on(v); }},
      {"controller.hedge", "0/1", "diagnosis: PCH on while the networks adapt", 0, 1, false, true,
       [](const O& o) { return flag(o.controller.diagnostics.hedge); },
       [](O& o, double v) { o.controller.diagnostics.hedge = on(v); }},
      {"controller.e_modification", "0/1", "diagnosis: e-modification in place of sigma-modification", 0, 1, false,
       true, [](const O& o) { return flag(o.controller.diagnostics.e_modification); },
       [](O& o, double v) { o.controller.diagnostics.e_modification = on(v); }},
      {"controller.true_error", "0/1", "diagnosis: train on the true E in place of E_hat", 0, 1, false, true,
       [](const O& o) { return flag(o.controller.diagnostics.true_error); },
       [](O& o, double v) { o.controller.diagnostics.true_error = on(v); }},
  };
  return table;
}

const RunParameter& f15_run_parameter(const std::string& name) {
  for (const RunParameter& p : f15_run_parameters()) {
    if (p.name == name) return p;
  }
  std::string known;
  for (const RunParameter& p : f15_run_parameters()) known += (known.empty() ? "" : ", ") + p.name;
  throw Error("unknown parameter '" + name + "' (known: " + known + ")");
}

// [impl->dsn~sweep-parameters~1]
void check_run_parameter(const RunParameter& p, double value) {
  const std::string& name = p.name;
  const bool above = p.low_open ? std::isgreater(value, p.low) : std::isgreaterequal(value, p.low);
  if (!std::isfinite(value) || !above || !std::islessequal(value, p.high) || (p.whole && value != std::floor(value))) {
    throw Error("parameter " + name + " = " + shortest_number(value) + " (" + p.unit + ") is not " +
                (p.whole ? "a whole number " : "") + "in " + (p.low_open ? "(" : "[") + shortest_number(p.low) + ", " +
                shortest_number(p.high) + "]");
  }
}

void set_run_parameter(F15RunOptions& options, const std::string& name, double value) {
  const RunParameter& p = f15_run_parameter(name);
  check_run_parameter(p, value);
  p.set(options, value);
}

std::pair<std::string, double> parse_parameter_assignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw Error("'" + text + "' is not name=value");
  const std::string value_text = text.substr(eq + 1);
  double value = 0.0;
  const char* end = value_text.data() + value_text.size();
  const auto [ptr, ec] = std::from_chars(value_text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw Error("'" + text + "': the value '" + value_text + "' is not a finite number");
  }
  return {text.substr(0, eq), value};
}

std::vector<std::pair<std::string, double>> changed_run_parameters(const F15RunOptions& options,
                                                                   const F15RunOptions& reference) {
  std::vector<std::pair<std::string, double>> out;
  for (const RunParameter& p : f15_run_parameters()) {
    if (p.get(options) != p.get(reference)) out.emplace_back(p.name, p.get(options));
  }
  return out;
}

std::string shortest_number(double value) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, ptr) : std::string("?");
}

// [impl->dsn~f15-calibration-protocol~1]
const std::vector<NamedConfiguration>& named_configurations() {
  static const std::vector<NamedConfiguration> all{
      {"calibrated", "the defaults: the point chosen by dsn~f15-calibration-protocol~1", {}},
      {"first-choices",
       "the open choices before the calibration: Q_p = 1/tau, k_obs = 40, V0 in [-0.5, 0.5]",
       {{"controller.roll_q", 1.0 / 0.3}, {"controller.observer_speed", 40.0}, {"controller.v0_scale", 0.5}}},
  };
  return all;
}

void apply_named_configuration(F15RunOptions& options, const std::string& name) {
  std::string known;
  for (const NamedConfiguration& c : named_configurations()) {
    if (c.name == name) {
      for (const auto& [parameter, value] : c.values) set_run_parameter(options, parameter, value);
      return;
    }
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw Error("unknown configuration '" + name + "' (known: " + known + ")");
}

std::string format_run_parameters(const F15RunOptions& defaults) {
  std::ostringstream out;
  for (const RunParameter& p : f15_run_parameters()) {
    out << p.name << " [" << p.unit << "] default " << shortest_number(p.get(defaults)) << ", range "
        << (p.low_open ? "(" : "[") << shortest_number(p.low) << ", " << shortest_number(p.high) << "]"
        << (p.whole ? " whole" : "") << ": " << p.description << "\n";
  }
  return out.str();
}

}  // namespace andi::sim
