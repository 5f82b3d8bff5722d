#pragma once
// Trim of the truth at the paper's condition (req~trim~1, sim-setup): straight, wings-level,
// unaccelerated level flight at a Mach number and geometric altitude; unknowns alpha,
// symmetric stabilator and total thrust (nozzles centred, theta = alpha, beta = 0,
// p = q = r = 0, x_alpha at rest), found by Newton's method on u_dot, w_dot, q_dot of the full
// plant (dsn~trim-solver~1). Also the linearised short period at the trim and the report that
// `andi trim` prints (req~cli-trim~1).
#include <Eigen/Dense>
#include <string>

#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/truth_side.hpp"
#include "andi/core/error.hpp"

namespace andi::aircraft::f15 {

// The trim did not converge or its solution lies outside the model's domain; the message names
// the condition, the last iterate and the residuals.
class TrimError : public Error {
 public:
  using Error::Error;
};

// sim-setup: Mach 0.32 at 5000 m, read as geometric altitude (dsn~plant-mass~1).
struct TrimCondition {
  double mach = 0.32;
  double geometric_altitude_m = 5000.0;
};

struct TrimPoint {
  TrimCondition condition;
  PlantConfig config;  // the input configuration with thrust_N set to the trim thrust
  double alpha_rad = 0.0;
  double stabilator_rad = 0.0;  // delta_e, trailing edge down
  double thrust_N = 0.0;        // both engines
  double airspeed_m_s = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;
  double dynamic_pressure_Pa = 0.0;
  Effectors command;           // the trim command: stabilator only
  Eigen::VectorXd state;       // plant_index order, position north = east = 0
  Eigen::VectorXd derivative;  // at the trim state with the trim command
  // The three solved equations: u_dot, w_dot (m/s^2), q_dot (rad/s^2).
  Eigen::Vector3d residuals = Eigen::Vector3d::Zero();
  // max |derivative| over every entry but the north position (whose rate is the airspeed).
  double largest_residual = 0.0;
  int iterations = 0;
};

// The trim of a configuration (its thrust_N is ignored and solved for).
TrimPoint trim_wings_level(const PlantConfig& config, const TrimCondition& condition = {});

// The mass (kg) for which the configuration trims at the given alpha at the condition
// (dsn~plant-mass~1: how the plant's weight was chosen).
double trim_mass_for_alpha_kg(const PlantConfig& config, const TrimCondition& condition, double alpha_rad);

// The plant state of a wings-level flight condition: airspeed and alpha (beta = 0), theta,
// the lag state at rest, the actuators at rest for the command, at a geometric altitude.
Eigen::VectorXd wings_level_state(double geometric_altitude_m, double airspeed_m_s, double alpha_rad, double theta_rad,
                                  const Effectors& command);

// The short period linearised at a trim by central differences: the Jacobian of
// [alpha_dot, q_dot, x_alpha_dot] with respect to [alpha, q, x_alpha] (airspeed, attitude and
// altitude held), and the stabilator column. Its form is eq47's with C replaced by M_alpha.
struct ShortPeriod {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b_stabilator = Eigen::Vector3d::Zero();  // per rad of delta_e
  double Z_alpha_per_s = 0.0;
  double Z_q = 0.0;
  double M_alpha_per_s2 = 0.0;  // dq_dot/dalpha with x_alpha held (includes eq48's C)
  double M_q_per_s = 0.0;
  double M_x_alpha_per_s3 = 0.0;  // dq_dot/dx_alpha (eq48's B)
  // The pitch stiffness: dq_dot/dalpha with x_alpha at rest for each alpha,
  // M_alpha + M_x_alpha / b1; positive is statically unstable.
  double pitch_stiffness_per_s2 = 0.0;
  Eigen::Vector3cd eigenvalues = Eigen::Vector3cd::Zero();
};
ShortPeriod linearised_short_period(const TrimPoint& trim);

// eq47's model with the linearised numbers: C = M_alpha, B = M_x_alpha.
Eq47Model eq47_model_of(const ShortPeriod& sp);

// The text `andi trim` prints: the condition, the configuration, the trim point with units,
// the residuals and the short-period figures.
std::string format_trim_report(const TrimPoint& trim, const ShortPeriod& short_period);

}  // namespace andi::aircraft::f15
