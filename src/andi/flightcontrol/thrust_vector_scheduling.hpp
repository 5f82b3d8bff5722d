#pragma once
// Thrust-vector scheduling of Section V.C.3: the margins of the aerodynamic and the
// thrust-vectoring effectors per axis (dsn~eq65-moment-margins~1), and the scheduling values
// S_p, S_alpha, S_beta of eq64 from their ratio (eq65, fig6, dsn~eq65-degenerate-margins~1).
// Margins are angular accelerations in rad/s^2.
#include "andi/core/error.hpp"
#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// A negative or non-finite margin, a non-finite effectiveness entry or effector estimate.
class SchedulingInputError : public Error {
 public:
  using Error::Error;
};

// The margins of one axis: what the aerodynamic surfaces and what the nozzles that T_a
// routes to that axis can still add, rad/s^2, each >= 0.
struct AxisMargins {
  double aero_rad_s2 = 0.0;
  double thrust_vector_rad_s2 = 0.0;
};

struct MomentMargins {
  AxisMargins roll;   // L_aero, L_TV of eq65
  AxisMargins pitch;  // M_aero, M_TV
  AxisMargins yaw;    // N_aero, N_TV
};

// dsn~eq65-moment-margins~1: per axis, sum over the effectors T_a routes to it of the
// magnitude of their B_hat entry (0 for an effector that, deflected the way T_a routes it,
// works against the axis: sign by axis_effectiveness_signs) times the travel left from the estimated position (previous frame) to the
// Table 2 limit: aileron 20 deg - |delta_a|; both stabilator effectors 25 deg - |delta_e| -
// |delta_DT| (the travel of the more deflected surface); rudder 30 deg - |delta_r|; nozzle
// pitch 20 deg - |delta_p,i|; nozzle yaw sqrt((20 deg)^2 - delta_p,i^2) - |delta_y,i| (what
// the pitch/roll priority of fig3 leaves); each travel clipped below at 0.
MomentMargins moment_margins(const EffectivenessMatrix& B_hat, const EffectorVector& estimated_positions);

// eq65 with dsn~eq65-degenerate-margins~1: 0 if tv <= 0 or tv < aero/2; 2 - aero/tv if
// aero/2 <= tv <= aero; 1 if tv > aero. Both margins must be finite and >= 0.
double thrust_vector_schedule(double thrust_vector_margin, double aero_margin);

// fig6: the same rule as a function of the margin ratio rho = tv/aero alone (aero = 1).
double thrust_vector_schedule_of_ratio(double margin_ratio);

// eq65 for the three axes: S_p from (L_TV, L_aero), S_alpha from (M_TV, M_aero), S_beta from
// (N_TV, N_aero).
ThrustVectorSchedules thrust_vector_schedules(const MomentMargins& margins);

}  // namespace andi::flightcontrol
