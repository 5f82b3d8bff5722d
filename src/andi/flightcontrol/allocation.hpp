#pragma once
// Control allocation of Section V.C.2: the effective demands u_e = [delta_ac, delta_ec,
// delta_rc] (eq51) mapped to the eight effectors of eq62 by T_a (eq63, eq64), and the nozzle
// commands passed through the 20 deg disc with pitch/roll first (fig3) before they go to the
// actuators. Angles in rad; the scheduling values S_p, S_alpha, S_beta are dimensionless.
#include <Eigen/Dense>

#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// A scheduling value outside [0, 1] or a non-finite input (named, with its value).
class AllocationInputError : public Error {
 public:
  using Error::Error;
};

// The thrust-vector scheduling values of eq64 (eq65 computes them), each in [0, 1].
struct ThrustVectorSchedules {
  double roll = 0.0;   // S_p
  double pitch = 0.0;  // S_alpha
  double yaw = 0.0;    // S_beta
};

// The signs of each axis's control effectiveness (roll, pitch, yaw) under
// dsn~eq62-effector-signs~1: L > 0, M < 0, N < 0. T_a adds, per axis, deflections with
// nonnegative weights (up to the left/right sign of the roll nozzles) on the assumption that the
// effectors of one axis share this sign.
inline const Eigen::Vector3d axis_effectiveness_signs{1.0, -1.0, -1.0};

// eq64: T_a (8x3), rows in eq62's order, columns the roll, pitch and yaw demand.
AllocationMatrix allocation_matrix(const ThrustVectorSchedules& schedules);

// eq63: u2 = T_a u_e, the effector commands before the nozzle limit; this is the vector the
// hedge compares the actuator estimates with (dsn~eq70-hedge-form~1).
EffectorVector allocated_effector_commands(const AllocationMatrix& T_a, const Eigen::Vector3d& effective_control);

// fig3 on the controller side: each nozzle's (pitch, yaw) command through
// aircraft::f15::nozzle_priority (the pitch angle clipped to the 20 deg radius, the yaw angle
// to the chord it leaves); the four surface commands are returned unchanged (their position
// and rate limits belong to the actuators and to the actuator estimator).
EffectorVector nozzle_limited_commands(const EffectorVector& allocated);

}  // namespace andi::flightcontrol
