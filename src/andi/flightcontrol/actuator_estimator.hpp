#pragma once
// The controller's discrete actuator estimator of Fig. 7a (req~fig7~1,
// dsn~fig7-actuator-estimator~1): per frame, each actuator moves from its previous estimate
// toward its command clipped to Table 2's position limits (the nozzles through the Fig. 3
// priority), through an optional first-order lag, by at most its rate limit times the frame
// period. The estimate is the controller's own, never read from the plant. Angles in rad,
// eq62's order.
#include <array>
#include <optional>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// A non-finite command or estimate, a non-positive limit, bandwidth or frame period, or an initial
// estimate outside the limits (named, with its value).
class ActuatorEstimatorError : public Error {
 public:
  using Error::Error;
};

// What the estimator models: Table 2's limits by default (the truth's constants, req~tab2~1),
// and, when `lag` is set, a first-order lag per actuator group. The stabilator limit applies to
// each physical surface, left = delta_e + delta_DT and right = delta_e - delta_DT; the nozzle
// position limit is the radius of the disc, its rate limit applies to each axis. Without a lag
// the estimator is the pure position-and-rate limiter (a reachable target is reached in one
// frame); the F-15 controller sets the nominal lag (dsn~fig7-actuator-estimator~1).
struct EstimatorModel {
  aircraft::f15::PositionRateLimit aileron = aircraft::f15::aileron_limit;
  aircraft::f15::PositionRateLimit stabilator = aircraft::f15::stabilator_limit;
  aircraft::f15::PositionRateLimit rudder = aircraft::f15::rudder_limit;
  aircraft::f15::PositionRateLimit nozzle = aircraft::f15::nozzle_limit;
  std::optional<aircraft::f15::ActuatorBandwidths> lag;
};

// One frame of Fig. 7a: u2_hat,k from u2_hat,k-1 and the command u2_cmd,k (the allocation
// T_a u_e before the nozzle priority; the priority is applied here and is idempotent, so a
// command already through it gives the same estimate). Per physical actuator: target = the
// command clipped to the position limit; the move toward it is the whole distance without a lag,
// and (1 - exp(-omega * frame_period_s)) of it with a lag of bandwidth omega (the exact
// first-order response over a frame with the target held); a move longer than
// rate * frame_period_s is shortened to that length (a nozzle along the straight line to its
// target, both axes within the rate step, so it stays in the disc). Without a lag, a command that
// no limit touches is returned bit for bit.
EffectorVector actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                 double frame_period_s, const EstimatorModel& model = {});

// The same frame, with which effectors a limit acted on: a position limit (for a nozzle the disc
// and the Fig. 3 priority) changed the command, or the rate limit shortened the move (delta_e and
// delta_DT together when either stabilator surface is limited; both axes of a nozzle together).
// The lag alone is not a limit.
struct LimitedEstimate {
  EffectorVector u2 = EffectorVector::Zero();
  std::array<bool, effector::count> limited{};
};
LimitedEstimate limited_actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                          double frame_period_s, const EstimatorModel& model = {});

// The estimator's initial state (dsn~sim-setup-initial-state~1: the trim deflections), checked
// to lie within the limits; throws ActuatorEstimatorError naming the effector otherwise.
EffectorVector initial_actuator_estimate(const EffectorVector& trim_rad, const EstimatorModel& model = {});

}  // namespace andi::flightcontrol
