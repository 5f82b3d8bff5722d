#include "andi/sim/wing_rock_run.hpp"

#include <cmath>
#include <sstream>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/core/integrators.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/nn/input_history.hpp"
#include "andi/controller/output_feedback_controller.hpp"
#include "andi/core/require.hpp"
#include "andi/sim/log_schema.hpp"

namespace andi::sim {
namespace {

// dsn~wing-rock-scenario~1: the numbers of the benchmark run.
constexpr double kOmegaN = 2.0;  // rad/s, reference model
constexpr double kZeta = 1.0;
constexpr Eigen::Index kHidden = 10;              // n2, as in Table 1
constexpr double kPhiScale = 0.5, kPScale = 1.0;  // rad, rad/s: NN input scaling

// phi_c(t): 0, then +-0.5 rad steps every 10 s, back to 0 for the last part.
double roll_command(double t) {
  if (t < 1.0) return 0.0;
  if (t < 11.0) return 0.5;
  if (t < 21.0) return -0.5;
  if (t < 31.0) return 0.5;
  return 0.0;
}

nn::InputLayout output_feedback_layout(double frame_s) {
  nn::InputLayout layout;
  // phi now, and its first and second backward difference quotients (~p and ~p_dot).
  layout.measurements = {{"phi", 3, {kPhiScale, kPScale, 5.0}}};
  // The control one frame back.
  layout.controls = {{"u", 1, {5.0}}};
  layout.delay_s = frame_s;
  layout.difference_quotients = true;
  return layout;
}

// The plant state's names, as in the log's columns.
constexpr const char* kStateSignals[] = {"phi_rad", "p_rad_s"};

// The first non-finite entry of the plant state stops the run with its name and the time
// (req~robust-nonfinite-signal~1); the plant itself would refuse it without the time.
void require_finite_state(const Eigen::VectorXd& x, double t_s) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) throw NonFiniteSignalError(kStateSignals[i], "t_s", t_s, x(i));
  }
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

// What one frame of the loop produced at t_k, before the controller's state advances: the log's
// row is a function of it.
struct WingRockLogRecord {
  double t_s = 0.0;
  const controller::FrameInput& in;
  const controller::ControllerState& state;  // at t_k
  const Eigen::VectorXd& x;                  // the plant state
  const controller::FrameOutput& out;
  double Delta = 0.0;       // modeling error at the applied control
  double Delta_seen = 0.0;  // the error the commanded pseudocontrol sees
  const Eigen::VectorXd& E;
  // The exact-SHL variant's weight errors and its Lyapunov function (eq38); not logged otherwise.
  double Wtilde_norm = 0.0, Vtilde_norm = 0.0, lyapunov = 0.0;
};

LogSchema<WingRockLogRecord> wing_rock_log_schema(bool exact_shl) {
  using R = WingRockLogRecord;
  LogSchema<R> s;
  s.add("t_s", [](const R& r) { return r.t_s; });
  s.add("phi_cmd_rad", [](const R& r) { return r.in.y_c(0); });
  s.add("phi_ref_rad", [](const R& r) { return r.state.y_M(0); });
  s.add("p_ref_rad_s", [](const R& r) { return r.state.y_M(1); });
  s.add("phi_rad", [](const R& r) { return r.x(0); });
  s.add("p_rad_s", [](const R& r) { return r.x(1); });
  s.add("u_rad_s2", [](const R& r) { return r.out.u(0); });
  s.add("nu_rad_s2", [](const R& r) { return r.out.pseudocontrol.nu(0); });
  s.add("nu_dc_rad_s2", [](const R& r) { return r.out.pseudocontrol.nu_dc(0); });
  s.add("nu_rm_rad_s2", [](const R& r) { return r.out.pseudocontrol.nu_rm(0); });
  s.add("nu_ad_rad_s2", [](const R& r) { return r.out.pseudocontrol.nu_ad(0); });
  s.add("Delta_rad_s2", [](const R& r) { return r.Delta; });
  s.add("Delta_seen_rad_s2", [](const R& r) { return r.Delta_seen; });
  s.add("E_phi_rad", [](const R& r) { return r.E(0); });
  s.add("E_p_rad_s", [](const R& r) { return r.E(1); });
  s.add("Ehat_phi_rad", [](const R& r) { return r.state.E_hat(0); });
  s.add("Ehat_p_rad_s", [](const R& r) { return r.state.E_hat(1); });
  s.add("W_norm", [](const R& r) { return r.state.weights.W.norm(); });
  s.add("V_norm", [](const R& r) { return r.state.weights.V.norm(); });
  if (exact_shl) {
    s.add("Wtilde_norm", [](const R& r) { return r.Wtilde_norm; });
    s.add("Vtilde_norm", [](const R& r) { return r.Vtilde_norm; });
    s.add("lyapunov", [](const R& r) { return r.lyapunov; });
  }
  return s;
}

}  // namespace

// [impl->req~closed-loop-runner~1]
// [impl->dsn~wing-rock-scenario~1]
// [impl->req~robust-nonfinite-signal~1]
WingRockRun run_wing_rock(const WingRockRunOptions& options) {
  constexpr const char* kWhat = "wing-rock run (req~closed-loop-runner~1)";
  require_finite<Error>(options.duration_s, kWhat, "duration_s");
  require_finite<Error>(options.frame_s, kWhat, "frame_s");
  require_finite<Error>(options.initial_phi_rad, kWhat, "initial_phi_rad");
  if (!std::isgreater(options.duration_s, 0.0) || !std::isgreater(options.frame_s, 0.0) || options.plant_substeps < 1) {
    throw Error("wing-rock run (req~closed-loop-runner~1): duration " + std::to_string(options.duration_s) +
                " s, frame " + std::to_string(options.frame_s) + " s and substeps " +
                std::to_string(options.plant_substeps) + " must be positive");
  }
  const double frame_s = options.frame_s;
  const bool exact_shl = options.uncertainty == WingRockUncertainty::exact_shl;
  // The plant and its uncertainty.
  const Eigen::VectorXd potentials = nn::draw_activation_potentials(kHidden, options.seed);
  benchmark::Uncertainty uncertainty = benchmark::literature_wing_rock();
  if (options.uncertainty == WingRockUncertainty::none) {
    std::get<benchmark::PolynomialUncertainty>(uncertainty).theta.setZero();
  } else if (exact_shl) {
    uncertainty =
        benchmark::seeded_shl_uncertainty(kHidden, options.seed, options.seed + 1000, 2.0, 1.0, kPhiScale, kPScale);
  }
  const benchmark::WingRockPlant plant(uncertainty);
  const benchmark::DoubleIntegratorModel model;

  // The controller.
  const Eigen::MatrixXd Q = design::second_order_lyapunov_weight(kOmegaN, kZeta);
  const design::LinearDesign lin =
      design::linear_design({design::ChannelModel::second_order(kOmegaN, kZeta)}, Q, options.observer_speed, frame_s);
  // Ptilde of eq36 with Qtilde = I, for the logged Lyapunov function of eq38.
  // [impl->dsn~eq36-qtilde-choice~1]
  const Eigen::MatrixXd P_tilde =
      design::observer_lyapunov_matrix(lin.reference, lin.observer, Eigen::MatrixXd::Identity(2, 2));
  const nn::InputLayout layout = output_feedback_layout(frame_s);
  nn::require_frame_delay(layout, frame_s);
  const bool state_inputs = exact_shl || options.state_nn_inputs;
  const Eigen::Index n1 = state_inputs ? 2 : layout.input_count();
  nn::AdaptiveElement adaptive{
      potentials, nn::initial_weights(n1, kHidden, 1, options.seed + 2000, options.v0_scale),
      nn::AdaptationGains::scalar(n1, kHidden, options.gamma_v, options.gamma_w, options.kappa, options.kappa),
      options.adaptation};

  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  controller::ControllerState state = controller::initial_controller_state(lin, adaptive, plant.measurement(x));
  x(0) = options.initial_phi_rad;
  nn::InputHistory history(layout, plant.measurement(x), Eigen::VectorXd::Zero(1));

  const LogSchema<WingRockLogRecord> schema = wing_rock_log_schema(exact_shl);
  WingRockRun run{CsvLog(schema.names()), {}};
  std::vector<double> row(schema.size());  // one buffer for every frame's row

  const auto frames = static_cast<std::size_t>(std::llround(options.duration_s / frame_s));
  run.log.reserve_rows(frames + 1);
  const double h = frame_s / options.plant_substeps;
  const auto* exact = std::get_if<benchmark::ShlUncertainty>(&plant.uncertainty_model());
  const Eigen::MatrixXd Gv_inv = adaptive.gains.Gamma_v.inverse(), Gw_inv = adaptive.gains.Gamma_w.inverse();
  std::vector<double> tracking, tracking_late, command_late, delta_late, residual_late, lyapunov_late;
  double max_observer_error = 0.0, last_lyapunov = -1.0;

  for (std::size_t k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) * frame_s;
    const Eigen::VectorXd meas = plant.measurement(x);
    controller::FrameInput in{
        meas, meas, Eigen::VectorXd::Constant(1, roll_command(t)),
        state_inputs ? Eigen::VectorXd(Eigen::Vector3d(1.0, x(0) / kPhiScale, x(1) / kPScale)) : history.assemble(meas),
        Eigen::VectorXd::Zero(1)};
    const controller::FrameOutput out = controller::controller_frame(lin, adaptive, model, state, in);

    // Truth beside the controller's signals (only sim/ sees both).
    const double delta = ndi::modeling_error_at(plant, model, x, out.u)(0);
    const double delta_seen = ndi::seen_modeling_error(plant, x, out.u, out.pseudocontrol.nu)(0);
    const Eigen::VectorXd E = design::tracking_error(state.y_M, plant.output_chain(x));
    const double e_tilde = (E - state.E_hat).norm();
    WingRockLogRecord record{
        .t_s = t, .in = in, .state = state, .x = x, .out = out, .Delta = delta, .Delta_seen = delta_seen, .E = E};
    const bool late = t >= options.duration_s / 2;
    if (exact) {
      const Eigen::MatrixXd Wt = exact->ideal.weights.W - state.weights.W;
      const Eigen::MatrixXd Vt = exact->ideal.weights.V - state.weights.V;
      const Eigen::VectorXd Et = E - state.E_hat;
      // eq38 with Qtilde = I for Ptilde (dsn~wing-rock-scenario~1).
      last_lyapunov = E.dot(lin.P * E) + Et.dot(P_tilde * Et) + (Wt.transpose() * Gw_inv * Wt).trace() +
                      (Vt.transpose() * Gv_inv * Vt).trace();
      record.Wtilde_norm = Wt.norm();
      record.Vtilde_norm = Vt.norm();
      record.lyapunov = last_lyapunov;
      if (late) lyapunov_late.push_back(last_lyapunov);
    }
    schema.fill(record, row);
    run.log.add_row(row);
    if (options.on_frame) {
      options.on_frame(WingRockFrame{t, x, E, state.E_hat, in.mu, out.pseudocontrol.nu_ad,
                                     Eigen::VectorXd::Constant(1, delta), out.u, state.weights,
                                     exact ? &exact->ideal.weights : nullptr, &lin, &adaptive});
    }

    tracking.push_back(E(0));
    max_observer_error = std::max(max_observer_error, e_tilde);
    if (late) {
      tracking_late.push_back(E(0));
      command_late.push_back(in.y_c(0) - x(0));
      delta_late.push_back(delta);
      residual_late.push_back(delta - out.pseudocontrol.nu_ad(0));
    }
    if (k == frames) break;

    // The plant over the frame with the control held.
    const Eigen::VectorXd u = out.u;
    for (int s = 0; s < options.plant_substeps; ++s) {
      const double t_s = t + s * h;
      x = rk4_step(
          [&](const Eigen::VectorXd& xs) {
            require_finite_state(xs, t_s);  // an RK4 stage that left the doubles
            return plant.derivative(xs, u);
          },
          x, h);
    }
    require_finite_state(x, t + frame_s);
    history.push(meas, out.u);
    state = out.next;
  }

  WingRockSummary& s = run.summary;
  s.frames = frames + 1;
  s.rms_tracking_error_rad = rms(tracking);
  s.rms_tracking_error_late_rad = rms(tracking_late);
  for (const double e : tracking) s.max_tracking_error_rad = std::max(s.max_tracking_error_rad, std::abs(e));
  s.rms_command_error_late_rad = rms(command_late);
  s.rms_delta_late = rms(delta_late);
  s.nrms_delta_minus_nu_ad_late = s.rms_delta_late > 0.0 ? rms(residual_late) / s.rms_delta_late : 0.0;
  s.max_observer_error = max_observer_error;
  if (exact) {
    s.final_lyapunov = last_lyapunov;
    s.max_lyapunov_late = 0.0;
    for (const double l : lyapunov_late) s.max_lyapunov_late = std::max(s.max_lyapunov_late, l);
  }
  return run;
}

std::string format_summary(const WingRockRunOptions& options, const WingRockSummary& s) {
  std::ostringstream out;
  out.precision(4);
  out << "wing rock"
      << (options.uncertainty == WingRockUncertainty::exact_shl ? " (exact SHL uncertainty)"
          : options.uncertainty == WingRockUncertainty::none    ? " (no uncertainty)"
                                                                : "")
      << ", " << (options.adaptation ? "with adaptation" : "without adaptation") << ", " << options.duration_s << " s, "
      << s.frames << " frames of " << options.frame_s * 1e3 << " ms\n"
      << "  tracking error y_M - phi: RMS " << s.rms_tracking_error_rad << " rad (second half "
      << s.rms_tracking_error_late_rad << " rad), max " << s.max_tracking_error_rad << " rad\n"
      << "  command error phi_c - phi, second half: RMS " << s.rms_command_error_late_rad << " rad\n"
      << "  Delta, second half: RMS " << s.rms_delta_late << " rad/s^2; RMS(Delta - nu_ad)/RMS(Delta) "
      << s.nrms_delta_minus_nu_ad_late << "\n"
      << "  observer error max ||E - Ehat||: " << s.max_observer_error << "\n";
  if (s.final_lyapunov >= 0.0) {
    out << "  Lyapunov function (eq38): final " << s.final_lyapunov << ", max over the second half "
        << s.max_lyapunov_late << "\n";
  }
  return out.str();
}

}  // namespace andi::sim
