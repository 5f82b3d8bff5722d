#pragma once
// Truth-plant cases for the onboard-model tests: the trim with the truth's own modifications
// switched off (so that the baseline aerodynamics is the whole truth), perturbed states, the
// ideal measurements of a state (what the closed loop hands the controller), and the plant's
// stage quantities computed from its own state derivative.
#include <Eigen/Dense>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/aircraft/rigid_body.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/measurements.hpp"
#include "andi/flightcontrol/onboard_model.hpp"

namespace andi::testing {

namespace f15 = aircraft::f15;
using aircraft::units::rad_from_deg;

inline const f15::TrimPoint& default_trim() {
  static const f15::TrimPoint t = f15::trim_wings_level(f15::PlantConfig{});
  return t;
}

// The trim's configuration with the unsteady term and the damping modification off.
inline f15::PlantConfig baseline_plant_config() {
  f15::PlantConfig c = default_trim().config;
  c.aero.unsteady_pitch = false;
  c.aero.damping_modification = false;
  return c;
}

// dsn~eq53-rate-feedback~1: ideal sensors, the closed loop's own (dsn~truth-controller-inputs~1).
using f15::ideal_measurements;

// A state away from the trim in every channel: alpha, sideslip, all three rates, bank, every
// actuator deflected (stabilators unequal), scaled by `size` (1 = a few degrees).
inline Eigen::VectorXd perturbed_state(double size, double alpha_deg = 14.0) {
  namespace ix = f15::plant_index;
  const f15::TrimPoint& t = default_trim();
  aircraft::AirAngles air{t.airspeed_m_s, rad_from_deg(alpha_deg), rad_from_deg(4.0 * size)};
  Eigen::VectorXd x = t.state;
  x.segment<3>(ix::u) = aircraft::body_velocity(air);
  x.segment<4>(ix::qw) =
      aircraft::quaternion_from_euler({rad_from_deg(20.0 * size), rad_from_deg(alpha_deg - 2.0), rad_from_deg(30.0)});
  x(ix::p) = rad_from_deg(15.0 * size);
  x(ix::q) = rad_from_deg(4.0 * size);
  x(ix::r) = rad_from_deg(-6.0 * size);
  x(ix::aileron) = rad_from_deg(-4.0 * size);
  x(ix::stabilator_left) = t.stabilator_rad + rad_from_deg(2.0 * size);
  x(ix::stabilator_right) = t.stabilator_rad - rad_from_deg(1.0 * size);
  x(ix::rudder) = rad_from_deg(5.0 * size);
  x(ix::nozzle_pitch_left) = rad_from_deg(3.0 * size);
  x(ix::nozzle_yaw_left) = rad_from_deg(-2.0 * size);
  x(ix::nozzle_pitch_right) = rad_from_deg(-1.5 * size);
  x(ix::nozzle_yaw_right) = rad_from_deg(2.5 * size);
  return x;
}

// A command one degree or so from the perturbed positions, so every actuator moves below its
// rate limit (bandwidth 20 rad/s times at most 1.5 deg is 30 deg/s).
inline f15::Effectors moving_command(const Eigen::VectorXd& x) {
  f15::Effectors e = f15::effector_positions(f15::plant_state_from_vector(x).actuators);
  e.aileron_rad += rad_from_deg(1.0);
  e.stabilator_rad -= rad_from_deg(0.8);
  e.differential_stabilator_rad += rad_from_deg(0.5);
  e.rudder_rad -= rad_from_deg(1.2);
  e.nozzle_pitch_left_rad += rad_from_deg(1.0);
  e.nozzle_yaw_left_rad += rad_from_deg(0.7);
  e.nozzle_pitch_right_rad -= rad_from_deg(1.1);
  e.nozzle_yaw_right_rad -= rad_from_deg(0.6);
  return e;
}

// The effector positions and rates of a state and its derivative, eq62's order.
inline flightcontrol::EffectorVector effector_positions_of(const Eigen::VectorXd& x) {
  return flightcontrol::effector_vector(f15::effector_positions(f15::plant_state_from_vector(x).actuators));
}
inline flightcontrol::EffectorVector effector_rates_of(const Eigen::VectorXd& dx) {
  // effector_positions is linear in the actuator states, so it maps their rates too.
  return flightcontrol::effector_vector(f15::effector_positions(f15::plant_state_from_vector(dx).actuators));
}

// The plant's stability-axis accelerations [p_s_dot, q_dot, r_s_dot] from its derivative
// (dsn~eq50-stability-axes~1), the reference for u1 and for eq55.
inline Eigen::Vector3d plant_stability_accelerations(const f15::PlantEvaluation& e) {
  namespace ix = f15::plant_index;
  const f15::PlantOutputs& o = e.outputs;
  const double ca = std::cos(o.alpha_rad), sa = std::sin(o.alpha_rad);
  const double pd = e.derivative(ix::p), qd = e.derivative(ix::q), rd = e.derivative(ix::r);
  return {pd * ca + rd * sa + o.alpha_dot_rad_s * o.r_s_rad_s, qd,
          -pd * sa + rd * ca - o.alpha_dot_rad_s * o.p_s_rad_s};
}

}  // namespace andi::testing
