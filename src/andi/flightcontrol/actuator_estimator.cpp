#include "andi/flightcontrol/actuator_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace andi::flightcontrol {
namespace {

using aircraft::f15::NozzleAngles;
using aircraft::f15::PositionRateLimit;
using aircraft::f15::StabilatorPair;

constexpr const char* kContext = "actuator estimator (req~fig7~1)";

[[noreturn]] void fail(const std::string& what, double value, const char* unit, const std::string& requirement) {
  std::ostringstream os;
  os.precision(17);
  os << kContext << ": " << what << " = " << value << " " << unit << " " << requirement;
  throw ActuatorEstimatorError(os.str());
}

void require_positive(double value, const std::string& name, const char* unit) {
  if (!std::isgreater(value, 0.0) || !std::isfinite(value)) fail(name, value, unit, "must be positive and finite");
}

void require_limits(const EstimatorLimits& limits) {
  const std::pair<const char*, const PositionRateLimit*> rows[] = {{"aileron", &limits.aileron},
                                                                   {"stabilator", &limits.stabilator},
                                                                   {"rudder", &limits.rudder},
                                                                   {"nozzle", &limits.nozzle}};
  for (const auto& [name, limit] : rows) {
    require_positive(limit->position_rad, std::string(name) + " position limit", "rad");
    require_positive(limit->rate_rad_s, std::string(name) + " rate limit", "rad/s");
  }
}

void require_finite_vector(const EffectorVector& u2, const char* what) {
  for (Eigen::Index j = 0; j < effector::count; ++j) {
    andi::require_finite<ActuatorEstimatorError>(
        u2[j], kContext, std::string(what) + " " + std::string(effector_names[static_cast<std::size_t>(j)]) + " [rad]");
  }
}

double clip(double value, double limit) { return std::clamp(value, -limit, limit); }

// A rate-limited move toward a target: the target itself when within max_step (so an unlimited
// command passes bit for bit), else max_step toward it. The result lies between previous and
// target (rounding is monotone and the target is representable).
double rate_limited_move(double previous, double target, double max_step) {
  const double step = target - previous;
  if (std::abs(step) <= max_step) return target;
  return previous + std::copysign(max_step, step);
}

// A nozzle: the target from the Fig. 3 priority, then the two-axis step scaled as a vector so
// that its larger axis is max_step (the point stays on the segment to the target, inside the
// disc); the clip removes the rounding of the scaling, as in the truth's nozzle rate.
NozzleAngles nozzle_move(const NozzleAngles& previous, const NozzleAngles& command, const PositionRateLimit& limit,
                         double max_step) {
  const NozzleAngles target = aircraft::f15::nozzle_priority(command, limit.position_rad);
  const double step_pitch = target.pitch_rad - previous.pitch_rad;
  const double step_yaw = target.yaw_rad - previous.yaw_rad;
  const double largest = std::max(std::abs(step_pitch), std::abs(step_yaw));
  if (largest <= max_step) return target;
  const double scale = max_step / largest;
  return {previous.pitch_rad + clip(step_pitch * scale, max_step), previous.yaw_rad + clip(step_yaw * scale, max_step)};
}

}  // namespace

// Fig. 7a, one frame: position limit on the command, then the rate limit on the move.
// [impl->req~fig7~1]
// [impl->dsn~fig7-actuator-estimator~1]
EffectorVector actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                 double frame_period_s, const EstimatorLimits& limits) {
  require_positive(frame_period_s, "frame period", "s");
  require_limits(limits);
  require_finite_vector(previous_rad, "previous estimate");
  require_finite_vector(command_rad, "command");
  namespace e = effector;
  EffectorVector next;

  next[e::aileron] = rate_limited_move(previous_rad[e::aileron], clip(command_rad[e::aileron], limits.aileron.position_rad),
                                       limits.aileron.rate_rad_s * frame_period_s);
  next[e::rudder] = rate_limited_move(previous_rad[e::rudder], clip(command_rad[e::rudder], limits.rudder.position_rad),
                                      limits.rudder.rate_rad_s * frame_period_s);

  // The two stabilators, each limited on its own (dsn~tab2-stabilator-combination~1).
  const StabilatorPair previous_surfaces =
      aircraft::f15::stabilator_surfaces(previous_rad[e::stabilator], previous_rad[e::differential_stabilator]);
  const StabilatorPair command_surfaces =
      aircraft::f15::stabilator_surfaces(command_rad[e::stabilator], command_rad[e::differential_stabilator]);
  const double stabilator_step = limits.stabilator.rate_rad_s * frame_period_s;
  const StabilatorPair surfaces{
      rate_limited_move(previous_surfaces.left_rad, clip(command_surfaces.left_rad, limits.stabilator.position_rad),
                        stabilator_step),
      rate_limited_move(previous_surfaces.right_rad, clip(command_surfaces.right_rad, limits.stabilator.position_rad),
                        stabilator_step)};
  if (surfaces.left_rad == command_surfaces.left_rad && surfaces.right_rad == command_surfaces.right_rad) {
    // Nothing limited: the command itself (the round trip through the surfaces would round).
    next[e::stabilator] = command_rad[e::stabilator];
    next[e::differential_stabilator] = command_rad[e::differential_stabilator];
  } else {
    next[e::stabilator] = aircraft::f15::symmetric_stabilator_rad(surfaces);
    next[e::differential_stabilator] = aircraft::f15::differential_stabilator_rad(surfaces);
  }

  const double nozzle_step = limits.nozzle.rate_rad_s * frame_period_s;
  const NozzleAngles left =
      nozzle_move({previous_rad[e::nozzle_pitch_left], previous_rad[e::nozzle_yaw_left]},
                  {command_rad[e::nozzle_pitch_left], command_rad[e::nozzle_yaw_left]}, limits.nozzle, nozzle_step);
  const NozzleAngles right =
      nozzle_move({previous_rad[e::nozzle_pitch_right], previous_rad[e::nozzle_yaw_right]},
                  {command_rad[e::nozzle_pitch_right], command_rad[e::nozzle_yaw_right]}, limits.nozzle, nozzle_step);
  next[e::nozzle_pitch_left] = left.pitch_rad;
  next[e::nozzle_yaw_left] = left.yaw_rad;
  next[e::nozzle_pitch_right] = right.pitch_rad;
  next[e::nozzle_yaw_right] = right.yaw_rad;
  return next;
}

// [impl->dsn~fig7-actuator-estimator~1]
EffectorVector initial_actuator_estimate(const EffectorVector& trim_rad, const EstimatorLimits& limits) {
  require_limits(limits);
  require_finite_vector(trim_rad, "initial estimate");
  namespace e = effector;
  const auto require_within = [](double value, double limit, const char* name) {
    if (std::abs(value) > limit) {
      std::ostringstream requirement;
      requirement.precision(17);
      requirement << "lies outside the limit +-" << limit << " rad";
      fail(std::string("initial ") + name, value, "rad", requirement.str());
    }
  };
  require_within(trim_rad[e::aileron], limits.aileron.position_rad, "aileron");
  require_within(trim_rad[e::rudder], limits.rudder.position_rad, "rudder");
  const StabilatorPair surfaces =
      aircraft::f15::stabilator_surfaces(trim_rad[e::stabilator], trim_rad[e::differential_stabilator]);
  require_within(surfaces.left_rad, limits.stabilator.position_rad, "left stabilator surface");
  require_within(surfaces.right_rad, limits.stabilator.position_rad, "right stabilator surface");
  require_within(std::hypot(trim_rad[e::nozzle_pitch_left], trim_rad[e::nozzle_yaw_left]),
                 limits.nozzle.position_rad, "left nozzle deflection (disc radius)");
  require_within(std::hypot(trim_rad[e::nozzle_pitch_right], trim_rad[e::nozzle_yaw_right]),
                 limits.nozzle.position_rad, "right nozzle deflection (disc radius)");
  return trim_rad;
}

}  // namespace andi::flightcontrol
