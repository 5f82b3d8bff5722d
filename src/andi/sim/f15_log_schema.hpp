#pragma once
// The F-15 run log (run_f15, f15_run.cpp): what one frame produced, and the schema that turns it
// into the log's columns (units in the names), each column's name and value declared together.
#include <Eigen/Dense>

#include "andi/aircraft/f15_plant.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/sim/log_schema.hpp"

namespace andi::sim {

// The true tracking error E = y_M - ybar and its observer miss, ybar = (p_s, alpha, alpha_dot,
// beta, beta_dot).
using F15ErrorVector = Eigen::Matrix<double, 5, 1>;

// What one frame of the closed loop produced at t_k, before the plant steps: the commands, the
// truth there, the controller's frame and the errors only the loop sees (the log's row and the
// summary's samples are functions of it).
struct F15FrameRecord {
  double t_s = 0.0;
  const flightcontrol::F15Commands& y_c;
  const aircraft::f15::PlantEvaluation& truth;  // outputs and the truth-only aero terms at t_k
  const Eigen::VectorXd& x;                     // the truth's state at t_k
  const flightcontrol::F15Frame& frame;
  const Eigen::Vector3d& Delta;       // y^(r) - nu_hat (dsn~fig13-true-inversion-error~1)
  const Eigen::Vector3d& Delta_seen;  // y^(r) - nu, the commanded pseudocontrol's error
  const F15ErrorVector& E_tilde;      // E - E_hat
  long long aero_excursions = 0;      // frames so far whose truth left the aero model's validity range
};

// The columns of the F-15 log, in the order of the CSV file.
LogSchema<F15FrameRecord> f15_log_schema();

}  // namespace andi::sim
