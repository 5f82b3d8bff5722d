#include "andi/sim/f15_run.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/sim/run_metrics.hpp"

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

  std::vector<std::string> columns{"t_s", "p_s_c_deg_s", "alpha_c_deg", "beta_c_deg", "p_M_deg_s", "alpha_M_deg",
                                   "beta_M_deg", "p_s_deg_s", "alpha_deg", "beta_deg", "q_deg_s", "r_s_deg_s",
                                   "phi_deg", "theta_deg", "V_m_s", "altitude_m",
                                   // The truth's own terms, which the onboard model never sees: the lag
                                   // state of eq47 and the moments it and the Fig. 4 damping add.
                                   "x_alpha_rad_s", "M_unsteady_Nm", "L_damping_Nm", "N_damping_Nm"};
  for (const auto& n : fc::effector_names) columns.push_back(std::string(n) + "_cmd_deg");
  for (const auto& n : fc::effector_names) columns.push_back(std::string(n) + "_deg");
  const char* channel[3] = {"p_s", "alpha", "beta"};
  for (const char* sig : {"nu", "nu_ad", "Delta", "Delta_seen", "nu_h"}) {
    for (const char* ch : channel) columns.push_back(std::string(sig) + "_" + ch + "_rad_s2");
  }
  for (const char* n :
       {"Etilde_p_s_rad_s", "Etilde_alpha_rad", "Etilde_alpha_dot_rad_s", "Etilde_beta_rad", "Etilde_beta_dot_rad_s"}) {
    columns.push_back(n);
  }
  for (const char* ch : channel) columns.push_back(std::string("W_norm_") + ch);
  for (const char* ch : channel) columns.push_back(std::string("V_norm_") + ch);
  columns.insert(columns.end(), {"S_p", "S_alpha", "S_beta", "aero_excursions"});
  // 1 when a position, rate or disc limit of the actuator estimator acts on the effector this frame.
  for (const auto& n : fc::effector_names) columns.push_back(std::string(n) + "_limited");
  F15Run run{CsvLog(columns), {}};
  F15Summary& s = run.summary;
  s.duration_s = duration;
  s.alpha_trim_deg = deg_from_rad(trim.alpha_rad);
  s.plant_substeps = options.plant_substeps;

  const long long frames = std::llround(duration / T);
  run.log.reserve_rows(static_cast<std::size_t>(frames / options.log_every_frames) + 1);
  // The summary's metrics (run_metrics.hpp, shared with the claims table), fed every frame.
  const TimeWindow high_alpha = sim1_high_alpha_window(options.sim1);
  const double high_deg = deg_from_rad(options.sim1.alpha_high_rad);
  RunningMax alpha_max, abs_beta_max, alpha_above_high;
  RootMeanSquare alpha_error, p_s_error;
  std::array<RmsRatio, 3> nu_ad_vs_Delta{};
  SettleTime alpha_settle(alpha_settle_band_deg);
  f15::ExcursionTally tally;
  for (long long k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) * T;
    const fc::F15Commands y_c = options.scenario == F15Case::sim1 ? sim1_commands(options.sim1, t)
                                                                  : sim2_commands(options.sim2, t, trim.alpha_rad);
    const fc::Measurements m = f15::ideal_measurements(plant, e);
    // The true error E = y_M - ybar at t_k, with ybar = (p_s, alpha, alpha_dot, beta, beta_dot).
    const f15::PlantOutputs& o = e.outputs;
    Eigen::VectorXd ybar(5);
    ybar << o.p_s_rad_s, o.alpha_rad, o.alpha_dot_rad_s, o.beta_rad, o.beta_dot_rad_s;
    const Eigen::VectorXd E = controller.reference_state() - ybar;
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
    const Eigen::VectorXd E_tilde = E - f.E_hat;
    tally.add(e.aero.baseline.evaluation.excursions);

    std::vector<double> row{t,
                            deg_from_rad(y_c.p_s_rad_s),
                            deg_from_rad(y_c.alpha_rad),
                            deg_from_rad(y_c.beta_rad),
                            deg_from_rad(f.y_M(0)),
                            deg_from_rad(f.y_M(1)),
                            deg_from_rad(f.y_M(3)),
                            deg_from_rad(o.p_s_rad_s),
                            deg_from_rad(o.alpha_rad),
                            deg_from_rad(o.beta_rad),
                            deg_from_rad(o.q_rad_s),
                            deg_from_rad(o.r_s_rad_s),
                            deg_from_rad(o.euler.phi_rad),
                            deg_from_rad(o.euler.theta_rad),
                            o.airspeed_m_s,
                            o.altitude_m,
                            x(f15::plant_index::x_alpha),
                            e.aero.unsteady_pitch_moment_Nm,
                            e.aero.damping_roll_moment_Nm,
                            e.aero.damping_yaw_moment_Nm};
    const fc::EffectorVector achieved = fc::effector_vector(o.effectors);
    for (Eigen::Index i = 0; i < fc::effector::count; ++i) row.push_back(deg_from_rad(f.commands(i)));
    for (Eigen::Index i = 0; i < fc::effector::count; ++i) row.push_back(deg_from_rad(achieved(i)));
    for (const Eigen::Vector3d* v :
         std::array<const Eigen::Vector3d*, 5>{&f.nu, &f.nu_ad, &Delta, &Delta_seen, &f.nu_h})
      row.insert(row.end(), v->data(), v->data() + 3);
    row.insert(row.end(), E_tilde.data(), E_tilde.data() + 5);
    row.insert(row.end(), f.W_norm.begin(), f.W_norm.end());
    row.insert(row.end(), f.V_norm.begin(), f.V_norm.end());
    row.insert(row.end(), {f.schedules.roll, f.schedules.pitch, f.schedules.yaw,
                           static_cast<double>(tally.evaluations_with_excursion)});
    for (const bool limited : f.limited) row.push_back(limited ? 1.0 : 0.0);
    // [impl->dsn~golden-log-decimation~1]
    if (k % options.log_every_frames == 0) {
      run.log.add_row(row);
    } else {
      run.log.check_row(row);
    }
    if (options.on_frame) options.on_frame({t, controller, trim_effectors, m, f, Delta, E});

    // The summary.
    const double alpha_deg = deg_from_rad(o.alpha_rad);
    alpha_max.add(alpha_deg);
    abs_beta_max.add(std::abs(deg_from_rad(o.beta_rad)));
    if (error_statistics_window.contains(t)) {
      alpha_error.add(alpha_deg - deg_from_rad(y_c.alpha_rad));
      p_s_error.add(deg_from_rad(o.p_s_rad_s - y_c.p_s_rad_s));
      for (Eigen::Index i = 0; i < 3; ++i) nu_ad_vs_Delta[static_cast<std::size_t>(i)].add(f.nu_ad(i), Delta(i));
    }
    if (options.scenario == F15Case::sim1 && high_alpha.contains(t)) {
      alpha_above_high.add(alpha_deg - high_deg);
      alpha_settle.add(t, alpha_deg - high_deg);
    }
    for (Eigen::Index i = 0; i < fc::effector::count; ++i) {
      if (f.limited[static_cast<std::size_t>(i)]) s.limited_s[static_cast<std::size_t>(i)] += T;
    }
    if (k == frames) break;
    // The plant over the frame, command held (zero-order hold).
    for (int j = 0; j < options.plant_substeps; ++j) x = f15::plant_step(plant, x, command, h);
    e = f15::evaluate_plant(plant, x, command);
    if (options.on_progress && (k + 1) % 100 == 0) options.on_progress(t + T, duration);
  }
  // Frame 0 always runs, so the maxima have a sample.
  s.alpha_max_deg = *alpha_max.value();
  s.max_abs_beta_deg = *abs_beta_max.value();
  // The summary's overshoot is never negative: 0 when alpha stays below 40 deg or the run ends
  // before the step (the claim sim1-alpha-overshoot, claims.cpp, reports the signed difference).
  s.alpha_overshoot_deg = std::max(0.0, alpha_above_high.value().value_or(0.0));
  s.alpha_settle_s = alpha_settle.value_s().value_or(-1.0);
  // A run of at most 1 s has no error sample, a zero Delta no ratio: the summary prints 0.
  s.rms_alpha_error_deg = alpha_error.value().value_or(0.0);
  s.rms_p_s_error_deg_s = p_s_error.value().value_or(0.0);
  for (std::size_t i = 0; i < 3; ++i) s.nrms_delta_minus_nu_ad[i] = nu_ad_vs_Delta[i].value().value_or(0.0);
  s.aero_excursions = tally.evaluations_with_excursion;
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
