#pragma once
// The controller's discrete actuator estimator of Fig. 7a (req~fig7~1,
// dsn~fig7-actuator-estimator~1): per frame, each actuator moves from its previous estimate
// toward its command clipped to Table 2's position limits (the nozzles through the Fig. 3
// priority), by at most its rate limit times the frame period; no further dynamics. The
// estimate is the controller's own, never read from the plant. Angles in rad, eq62's order.
#include "andi/aircraft/f15_actuators.hpp"
#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// A non-finite command or estimate, a non-positive limit or frame period, or an initial estimate
// outside the limits (named, with its value).
class ActuatorEstimatorError : public Error {
 public:
  using Error::Error;
};

// The limits the estimator models: Table 2 by default (the truth's constants, req~tab2~1). The
// stabilator limit applies to each physical surface, left = delta_e + delta_DT and
// right = delta_e - delta_DT; the nozzle position limit is the radius of the disc, its rate limit
// applies to each axis.
struct EstimatorLimits {
  aircraft::f15::PositionRateLimit aileron = aircraft::f15::aileron_limit;
  aircraft::f15::PositionRateLimit stabilator = aircraft::f15::stabilator_limit;
  aircraft::f15::PositionRateLimit rudder = aircraft::f15::rudder_limit;
  aircraft::f15::PositionRateLimit nozzle = aircraft::f15::nozzle_limit;
};

// One frame of Fig. 7a: u2_hat,k from u2_hat,k-1 and the command u2_cmd,k (the allocation
// T_a u_e before the nozzle priority; the priority is applied here and is idempotent, so a
// command already through it gives the same estimate). Per physical actuator: target = the
// command clipped to the position limit; the estimate lands on the target when it is within
// rate * frame_period_s of the previous estimate, else moves that far toward it (a nozzle along
// the straight line to its target, both axes within the rate step, so it stays in the disc). A
// command that no limit touches is returned bit for bit.
EffectorVector actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                 double frame_period_s, const EstimatorLimits& limits = {});

// The estimator's initial state (dsn~sim-setup-initial-state~1: the trim deflections), checked
// to lie within the limits; throws ActuatorEstimatorError naming the effector otherwise.
EffectorVector initial_actuator_estimate(const EffectorVector& trim_rad, const EstimatorLimits& limits = {});

}  // namespace andi::flightcontrol
