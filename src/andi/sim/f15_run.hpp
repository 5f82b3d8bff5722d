#pragma once
// The F-15 closed loop of Section VI (req~sim-setup~1): the truth of src/andi/aircraft/ trimmed
// at Mach 0.32 and 5000 m, the controller of src/andi/flightcontrol/ at 100 Hz with the
// effector commands held between frames, the plant integrated by fixed-step RK4 at a finer step
// (dsn~sim-setup-plant-step~1); the only place that sees both sides, so it also logs the true
// inversion error (dsn~fig13-true-inversion-error~1). Scenarios sim1 and sim2 with their
// command timing (dsn~sim1-command-timing~1, dsn~sim2-command-timing~1).
#include <array>
#include <functional>
#include <string>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/sim/csv_log.hpp"

namespace andi::sim {

enum class F15Case { sim1, sim2 };

// One frame's signals beyond the log, for analyses that need the controller's own values
// (andi bounds, dsn~bounds-f15-constants~1): the measurements the controller read, its frame,
// the true inversion error Delta and the true tracking error E = y_M - ybar.
struct F15FrameSignals {
  double t_s = 0.0;
  const flightcontrol::F15Controller& controller;
  const flightcontrol::EffectorVector& trim_effectors;
  const flightcontrol::Measurements& measurements;
  const flightcontrol::F15Frame& frame;
  const Eigen::Vector3d& Delta;
  const Eigen::VectorXd& E;
};

// dsn~sim1-command-timing~1: alpha_c = 0 until 5 s, 40 deg until 15 s, then 0; a p_s doublet of
// +-5 deg/s, + from 6 to 8 s, - from 8 to 10 s; 30 s in all.
struct Sim1Timing {
  double alpha_step_s = 5.0;
  double alpha_return_s = 15.0;
  double alpha_high_rad = aircraft::units::rad_from_deg(40.0);
  double doublet_start_s = 6.0;
  double doublet_half_period_s = 2.0;
  double doublet_rad_s = aircraft::units::rad_from_deg(5.0);
  double duration_s = 30.0;
};
// dsn~sim2-command-timing~1: alpha_c at the trim alpha and p_s,c = 0 until 5 s, then alpha_c =
// 30 deg and p_s,c = 25 deg/s held to the end; 20 s in all.
struct Sim2Timing {
  double start_s = 5.0;
  double alpha_rad = aircraft::units::rad_from_deg(30.0);
  double p_s_rad_s = aircraft::units::rad_from_deg(25.0);
  double duration_s = 20.0;
};

flightcontrol::F15Commands sim1_commands(const Sim1Timing& timing, double t_s);
flightcontrol::F15Commands sim2_commands(const Sim2Timing& timing, double t_s, double alpha_trim_rad);

struct F15RunOptions {
  F15Case scenario = F15Case::sim1;
  Sim1Timing sim1;
  Sim2Timing sim2;
  double duration_s = 0.0;  // 0: the scenario's
  bool adaptation = true;   // NN and PCH (dsn~sim-setup-nonadaptive~1)
  bool rss = true;          // false: the baseline CG (dsn~eq47-rss~1)
  bool tvc = true;          // false: no thrust vectoring
  // Scale of the truth's high-alpha damping increments (dsn~fig4-damping-modification~1): 1 is
  // the design value, 0 the public model's damping; for the sensitivity of dsn~sim1-lateral-margin~1.
  double damping_scale = 1.0;
  int plant_substeps = 4;  // RK4 steps per 10 ms frame (dsn~sim-setup-plant-step~1)
  std::uint64_t seed = 1;
  // The controller's open choices that a run may change (roll_lyapunov_weight, observer_speed,
  // v0_scale) and the diagnostic switches of the adaptive element (dsn~f15-adaptation-diagnosis~1);
  // adaptation, thrust vectoring, seed and onboard model come from the fields above and the trim.
  flightcontrol::F15ControllerConfig controller;
  // Log every N-th frame (t = 0, N T, 2 N T, ...); controller, plant and summary still run every
  // frame (dsn~golden-log-decimation~1).
  int log_every_frames = 1;
  // Step of the central difference along the flow that gives the true y^(r) (s).
  double derivative_step_s = 1e-4;
  std::function<void(double t_s, double duration_s)> on_progress;  // once per simulated second
  std::function<void(const F15FrameSignals&)> on_frame;            // once per frame, after the log row
};

struct F15Summary {
  double duration_s = 0.0;
  double alpha_trim_deg = 0.0;
  double alpha_max_deg = 0.0;
  double alpha_overshoot_deg = 0.0;  // sim1: max alpha minus 40 deg while alpha_c = 40 deg
  double alpha_settle_s =
      -1.0;  // sim1: first time after the step from which |alpha - alpha_c| <= 1 deg until the return
  double rms_alpha_error_deg = 0.0;  // |alpha - alpha_c| after the first second
  double rms_p_s_error_deg_s = 0.0;
  double max_abs_beta_deg = 0.0;
  // Per effector (eq62 order): time during which a position, rate or nozzle-cone limit of the
  // actuator estimator acts on the allocated command T_a u_e (LimitedEstimate; the lag alone is
  // not a limit) (s).
  std::array<double, 8> limited_s{};
  std::array<double, 3> nrms_delta_minus_nu_ad{};  // RMS(Delta - nu_ad) / RMS(Delta), t >= 1 s
  long long aero_excursions = 0;                   // plant evaluations outside the aero model's validity range
  int plant_substeps = 0;
};

struct F15Run {
  CsvLog log;
  F15Summary summary;
};

// The controller of a run: the options' switches, and the onboard model of the trimmed truth
// configuration (the controller knows its mass, CG, engines and thrust: aircraft::f15::
// onboard_config_for, dsn~truth-controller-inputs~1).
flightcontrol::F15ControllerConfig f15_controller_config(const F15RunOptions& options,
                                                         const aircraft::f15::PlantConfig& trimmed);

// Trims the configuration, flies the scenario, logs every signal of a frame (of every
// log_every_frames-th frame).
F15Run run_f15(const F15RunOptions& options);

std::string format_summary(const F15RunOptions& options, const F15Summary& summary);
std::string scenario_label(const F15RunOptions& options);

}  // namespace andi::sim
