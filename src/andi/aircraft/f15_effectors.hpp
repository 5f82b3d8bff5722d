#pragma once
// The eight effectors of the simulated F-15 ACTIVE (eq62's order and positive senses,
// dsn~eq62-effector-signs~1) and the one mapping from them to the public aerodynamic model's
// four surface inputs (req~effectors~1, dsn~differential-tail-mapping~1). Angles in rad.
#include "andi/aircraft/f15_aero.hpp"

namespace andi::aircraft::f15 {

// eq62: u2 = [delta_a, delta_e, delta_DT, delta_r, delta_p1, delta_y1, delta_p2, delta_y2].
// Engine 1 is the left engine, engine 2 the right one.
struct Effectors {
  double aileron_rad = 0.0;                  // delta_a, + right wing down
  double stabilator_rad = 0.0;               // delta_e, symmetric, + trailing edge down (nose down)
  double differential_stabilator_rad = 0.0;  // delta_DT, + right wing down: (delta_e,left - delta_e,right)/2
  double rudder_rad = 0.0;                   // delta_r, + trailing edge left (nose left)
  double nozzle_pitch_left_rad = 0.0;        // delta_p1, + exhaust down (force up at the tail, nose down)
  double nozzle_yaw_left_rad = 0.0;          // delta_y1, + exhaust left (force to the right, nose left)
  double nozzle_pitch_right_rad = 0.0;       // delta_p2
  double nozzle_yaw_right_rad = 0.0;         // delta_y2
};

// The two physical stabilators, each + trailing edge down.
struct StabilatorPair {
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// dsn~differential-tail-mapping~1: the model's differential-tail input is the full
// left-minus-right difference, delta_dt = 2 delta_DT.
inline constexpr double model_differential_tail_per_delta_dt = 2.0;

// delta_dt of the aerodynamic model (req~aero-buildup~1) for a differential stabilator
// delta_DT of eq62.
double model_differential_tail_rad(double differential_stabilator_rad);

// The surfaces for a symmetric and a differential command: left = delta_e + delta_DT,
// right = delta_e - delta_DT.
StabilatorPair stabilator_surfaces(double stabilator_rad, double differential_stabilator_rad);
// delta_e = (left + right)/2 and delta_DT = (left - right)/2 of two surface angles.
double symmetric_stabilator_rad(const StabilatorPair& surfaces);
double differential_stabilator_rad(const StabilatorPair& surfaces);

// The aerodynamic model's four inputs for the effector positions (the nozzles do not enter):
// delta_s = delta_e, delta_dt = 2 delta_DT, delta_a, delta_r.
Surfaces aero_surfaces(const Effectors& effectors);

}  // namespace andi::aircraft::f15
