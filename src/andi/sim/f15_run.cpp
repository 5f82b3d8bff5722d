#include "andi/sim/f15_run.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/sim/f15_log_schema.hpp"
#include "andi/sim/f15_summary.hpp"

namespace andi::sim {
namespace {

using aircraft::units::deg_from_rad;
namespace f15 = aircraft::f15;
namespace fc = flightcontrol;

// The regulated outputs' derivatives y1 = (p_s, alpha_dot, beta_dot) of the truth at a state.
Eigen::VectorXd truth_y1(const f15::PlantConfig& config, const Eigen::VectorXd& x, const f15::Effectors& command) {
  const f15::PlantOutputs o = f15::evaluate_plant(config, x, command).outputs;
  return Eigen::Vector3d(o.p_s_rad_s, o.alpha_dot_rad_s, o.beta_dot_rad_s);
}

}  // namespace

// [impl->dsn~sim1-command-timing~1]
// [impl->req~sim1~1]
// [impl->dsn~ref-models-command-filter~1]
fc::F15Commands sim1_commands(const Sim1Timing& c, double t) {
  fc::F15Commands y_c;
  y_c.alpha_rad = (t >= c.alpha_step_s && t < c.alpha_return_s) ? c.alpha_high_rad : 0.0;
  if (t >= c.doublet_start_s && t < c.doublet_start_s + c.doublet_half_period_s) y_c.p_s_rad_s = c.doublet_rad_s;
  if (t >= c.doublet_start_s + c.doublet_half_period_s && t < c.doublet_start_s + 2.0 * c.doublet_half_period_s) {
    y_c.p_s_rad_s = -c.doublet_rad_s;
  }
  return y_c;
}

// [impl->dsn~sim2-command-timing~1]
// [impl->req~sim2~1]
// [impl->dsn~ref-models-command-filter~1]
fc::F15Commands sim2_commands(const Sim2Timing& c, double t, double alpha_trim_rad) {
  fc::F15Commands y_c;
  y_c.alpha_rad = t >= c.start_s ? c.alpha_rad : alpha_trim_rad;
  y_c.p_s_rad_s = t >= c.start_s ? c.p_s_rad_s : 0.0;
  return y_c;
}

fc::F15ControllerConfig f15_controller_config(const F15RunOptions& options, const f15::PlantConfig& trimmed) {
  fc::F15ControllerConfig cc = options.controller;
  cc.adaptation = options.adaptation;
  cc.thrust_vectoring = options.tvc;
  cc.seed = options.seed;
  cc.onboard = f15::onboard_config_for(trimmed);
  return cc;
}

std::string scenario_label(const F15RunOptions& o) {
  std::string s = o.scenario == F15Case::sim1 ? "sim1" : "sim2";
  if (!o.adaptation) s += "-no-adaptation";
  if (!o.rss) s += "-no-rss";
  if (!o.tvc) s += "-no-tvc";
  return s;
}

// [impl->req~sim-setup~1]
// [impl->dsn~sim-setup-controller-discretization~1]
// [impl->dsn~sim-setup-plant-step~1]
// [impl->dsn~fig13-true-inversion-error~1]
F15Run run_f15(const F15RunOptions& options) {
  // The duration: finite and >= 0 (0: the scenario's); a NaN passes std::isless, hence isfinite.
  if (options.plant_substeps < 1 || !std::isgreater(options.derivative_step_s, 0.0) ||
      std::isless(options.duration_s, 0.0) || !std::isfinite(options.duration_s) || options.log_every_frames < 1) {
    throw Error("F-15 run (req~sim-setup~1): substeps " + std::to_string(options.plant_substeps) + ", duration " +
                std::to_string(options.duration_s) + " s, derivative step " +
                std::to_string(options.derivative_step_s) + " s and log interval " +
                std::to_string(options.log_every_frames) +
                " frames must be positive (the duration finite, 0 for the scenario's)");
  }
  // The truth and its trim (dsn~sim-setup-trim~1).
  f15::PlantConfig plant;
  plant.cg_mac_fraction = options.rss ? f15::rss_cg_mac_fraction : f15::baseline_cg_mac_fraction;
  if (!std::isfinite(options.damping_scale) || options.damping_scale < 0.0) {
    throw Error(scenario_label(options) + ": the damping-increment scale must be finite and >= 0, got " +
                std::to_string(options.damping_scale));
  }
  plant.aero.damping.delta_clp *= options.damping_scale;
  plant.aero.damping.delta_cnr *= options.damping_scale;
  const f15::TrimPoint trim = f15::trim_wings_level(plant);
  plant = trim.config;
  const fc::F15ControllerConfig cc = f15_controller_config(options, plant);
  const double T = cc.frame_s;
  const double h = T / options.plant_substeps;
  const double duration = options.duration_s > 0.0            ? options.duration_s
                          : options.scenario == F15Case::sim1 ? options.sim1.duration_s
                                                              : options.sim2.duration_s;
  Eigen::VectorXd x = trim.state;
  f15::PlantEvaluation e = f15::evaluate_plant(plant, x, trim.command);
  const fc::EffectorVector trim_effectors = fc::effector_vector(trim.command);
  fc::F15Controller controller(cc, f15::ideal_measurements(plant, e), trim_effectors);

  const LogSchema<F15FrameRecord> schema = f15_log_schema();
  F15Run run{CsvLog(schema.names()), {}};
  const long long frames = std::llround(duration / T);
  run.log.reserve_rows(static_cast<std::size_t>(frames / options.log_every_frames) + 1);
  F15SummaryAccumulator summary(options, T);
  f15::ExcursionTally tally;
  std::vector<double> row(schema.size());  // one buffer for every frame's row
  Eigen::VectorXd E(5);
  for (long long k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) * T;
    const fc::F15Commands y_c = options.scenario == F15Case::sim1 ? sim1_commands(options.sim1, t)
                                                                  : sim2_commands(options.sim2, t, trim.alpha_rad);
    const fc::Measurements m = f15::ideal_measurements(plant, e);
    // The true error E = y_M - ybar at t_k, with ybar = (p_s, alpha, alpha_dot, beta, beta_dot).
    const f15::PlantOutputs& o = e.outputs;
    F15ErrorVector ybar;
    ybar << o.p_s_rad_s, o.alpha_rad, o.alpha_dot_rad_s, o.beta_rad, o.beta_dot_rad_s;
    E = controller.reference_state() - ybar;
    fc::F15Frame f;
    try {
      f = controller.step(m, y_c, &E);
    } catch (const Error& error) {
      std::ostringstream where;
      where << scenario_label(options) << " stopped at t = " << t << " s (alpha " << deg_from_rad(m.alpha_rad)
            << " deg, beta " << deg_from_rad(m.beta_rad) << " deg): " << error.what();
      throw Error(where.str());
    }
    const f15::Effectors command = fc::effectors_from_vector(f.commands);
    // The truth's y^(r) at t_k under this frame's command; Delta = y^(r) - nu_hat at the
    // estimated positions (dsn~fig13-true-inversion-error~1) and the seen error y^(r) - nu.
    const Eigen::VectorXd f_x = f15::plant_derivative(plant, x, command);
    const Eigen::VectorXd y1_dot = ndi::derivative_along(
        [&](const Eigen::VectorXd& z) { return truth_y1(plant, z, command); }, x, f_x, options.derivative_step_s);
    const Eigen::Vector3d nu_hat = fc::achieved_pseudocontrol(f.model.F, f.model.G, f.model.A, f.model.B, f.u2_hat);
    const Eigen::Vector3d Delta = y1_dot - nu_hat;
    const Eigen::Vector3d Delta_seen = y1_dot - f.nu;
    const F15ErrorVector E_tilde = E - f.E_hat;
    tally.add(e.aero.baseline.evaluation.excursions);
    const F15FrameRecord record{.t_s = t,
                                .y_c = y_c,
                                .truth = e,
                                .x = x,
                                .frame = f,
                                .Delta = Delta,
                                .Delta_seen = Delta_seen,
                                .E_tilde = E_tilde,
                                .aero_excursions = tally.evaluations_with_excursion};

    schema.fill(record, row);
    // [impl->dsn~golden-log-decimation~1]
    if (k % options.log_every_frames == 0) {
      run.log.add_row(row);
    } else {
      run.log.check_row(row);
    }
    if (options.on_frame) options.on_frame({t, controller, trim_effectors, m, f, Delta, E});
    summary.add(record);
    if (k == frames) break;
    // The plant over the frame, command held (zero-order hold).
    for (int j = 0; j < options.plant_substeps; ++j) x = f15::plant_step(plant, x, command, h);
    e = f15::evaluate_plant(plant, x, command);
    if (options.on_progress && (k + 1) % 100 == 0) options.on_progress(t + T, duration);
  }
  run.summary = summary.finish();
  run.summary.duration_s = duration;
  run.summary.alpha_trim_deg = deg_from_rad(trim.alpha_rad);
  run.summary.plant_substeps = options.plant_substeps;
  return run;
}

std::string format_summary(const F15RunOptions& options, const F15Summary& s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  out << scenario_label(options) << ": " << s.duration_s << " s, trim alpha " << s.alpha_trim_deg << " deg, plant RK4 "
      << s.plant_substeps << " steps per 10 ms frame\n";
  out << "  alpha: max " << s.alpha_max_deg << " deg";
  if (options.scenario == F15Case::sim1) {
    out << ", overshoot over 40 deg " << s.alpha_overshoot_deg << " deg, within 1 deg of 40 deg from ";
    if (s.alpha_settle_s >= 0)
      out << s.alpha_settle_s << " s";
    else
      out << "never";
  }
  out << "\n  RMS error after 1 s: alpha " << s.rms_alpha_error_deg << " deg, p_s " << s.rms_p_s_error_deg_s
      << " deg/s; max |beta| " << s.max_abs_beta_deg << " deg\n";
  out << "  RMS(Delta - nu_ad)/RMS(Delta) after 1 s: p_s " << s.nrms_delta_minus_nu_ad[0] << ", alpha "
      << s.nrms_delta_minus_nu_ad[1] << ", beta " << s.nrms_delta_minus_nu_ad[2] << "\n";
  out << "  time limited (s):";
  for (std::size_t i = 0; i < 8; ++i) out << " " << fc::effector_names[i] << " " << s.limited_s[i];
  out << "\n  aerodynamic validity excursions: " << s.aero_excursions << " frames\n";
  return out.str();
}

}  // namespace andi::sim
