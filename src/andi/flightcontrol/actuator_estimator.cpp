#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/core/require.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace andi::flightcontrol {
namespace {

using aircraft::f15::ActuatorBandwidths;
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

// The setting's name is put together only when the check fails: this runs every frame
// (dsn~frame-no-heap~1).
void require_positive_setting(double value, const char* effector, const char* setting, const char* unit) {
  if (std::isgreater(value, 0.0) && std::isfinite(value)) return;
  require_positive<ActuatorEstimatorError>(value, kContext, std::string(effector) + " " + setting, unit);
}

void require_model(const EstimatorModel& model) {
  const std::pair<const char*, const PositionRateLimit*> rows[] = {{"aileron", &model.aileron},
                                                                   {"stabilator", &model.stabilator},
                                                                   {"rudder", &model.rudder},
                                                                   {"nozzle", &model.nozzle}};
  for (const auto& [name, limit] : rows) {
    require_positive_setting(limit->position_rad, name, "position limit", "rad");
    require_positive_setting(limit->rate_rad_s, name, "rate limit", "rad/s");
  }
  if (!model.lag) return;
  const std::pair<const char*, double> bandwidths[] = {{"aileron", model.lag->aileron_rad_s},
                                                       {"stabilator", model.lag->stabilator_rad_s},
                                                       {"rudder", model.lag->rudder_rad_s},
                                                       {"nozzle", model.lag->nozzle_rad_s}};
  for (const auto& [name, bandwidth] : bandwidths) require_positive_setting(bandwidth, name, "bandwidth", "rad/s");
}

// The fraction of the distance to a held target that a first-order lag of this bandwidth covers
// in one frame, 1 - exp(-omega T); exactly 1 without a lag.
double lag_fraction(const std::optional<ActuatorBandwidths>& lag, double ActuatorBandwidths::*bandwidth,
                    double frame_period_s) {
  return lag ? -std::expm1(-((*lag).*bandwidth) * frame_period_s) : 1.0;
}

double clip(double value, double limit) { return std::clamp(value, -limit, limit); }

// A move toward a target: `fraction` of the distance (1 without a lag), shortened to max_step
// when longer. Without a lag and within reach the result is the target itself (so an unlimited
// command passes bit for bit). The result lies between previous and target (fraction <= 1, and
// rounding is monotone).
struct Move {
  double value;
  bool limited;
};
Move lagged_move(double previous, double target, double fraction, double max_step) {
  const double move = fraction * (target - previous);
  if (std::abs(move) <= max_step) return {fraction == 1.0 ? target : previous + move, false};
  return {previous + std::copysign(max_step, move), true};
}

// One surface: its command clipped to the position limit, then the move; limited when either acts.
Move surface_move(double previous, double command, const PositionRateLimit& limit, double fraction,
                  double frame_period_s) {
  const double target = clip(command, limit.position_rad);
  const Move m = lagged_move(previous, target, fraction, limit.rate_rad_s * frame_period_s);
  return {m.value, m.limited || target != command};
}

// A nozzle: the target from the Fig. 3 priority, the lagged two-axis move, then, when its larger
// axis exceeds max_step, the move scaled as a vector to that length (the point stays on the
// segment to the target, inside the disc); the clip removes the rounding of the scaling, as in
// the truth's nozzle rate.
struct NozzleMove {
  NozzleAngles angles;
  bool limited;  // the disc/priority changed the command, or the rate shortened the move
};
NozzleMove nozzle_move(const NozzleAngles& previous, const NozzleAngles& command, const PositionRateLimit& limit,
                       double fraction, double max_step) {
  const NozzleAngles target = aircraft::f15::nozzle_priority(command, limit.position_rad);
  const bool position_limited = target.pitch_rad != command.pitch_rad || target.yaw_rad != command.yaw_rad;
  const double move_pitch = fraction * (target.pitch_rad - previous.pitch_rad);
  const double move_yaw = fraction * (target.yaw_rad - previous.yaw_rad);
  const double largest = std::max(std::abs(move_pitch), std::abs(move_yaw));
  if (largest <= max_step) {
    if (fraction == 1.0) return {target, position_limited};
    return {{previous.pitch_rad + move_pitch, previous.yaw_rad + move_yaw}, position_limited};
  }
  const double scale = max_step / largest;
  return {
      {previous.pitch_rad + clip(move_pitch * scale, max_step), previous.yaw_rad + clip(move_yaw * scale, max_step)},
      true};
}

}  // namespace

// Fig. 7a, one frame: position limit on the command, the lag, then the rate limit on the move.
// [impl->req~fig7~1]
// [impl->dsn~fig7-actuator-estimator~1]
// [impl->dsn~tab2-actuator-dynamics~1]
// [impl->dsn~tab2-stabilator-combination~1]
// [impl->dsn~tab2-tvc-limits~1]
LimitedEstimate limited_actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                          double frame_period_s, const EstimatorModel& model) {
  require_positive<ActuatorEstimatorError>(frame_period_s, kContext, "frame period", "s");
  require_model(model);
  require_finite_effectors<ActuatorEstimatorError>(previous_rad, kContext, "previous estimate", "[rad]");
  require_finite_effectors<ActuatorEstimatorError>(command_rad, kContext, "command", "[rad]");
  namespace e = effector;
  LimitedEstimate out;
  const auto fraction = [&](double ActuatorBandwidths::*bandwidth) {
    return lag_fraction(model.lag, bandwidth, frame_period_s);
  };
  const auto set = [&](Eigen::Index j, const Move& m) {
    out.u2[j] = m.value;
    out.limited[static_cast<std::size_t>(j)] = m.limited;
  };
  set(e::aileron, surface_move(previous_rad[e::aileron], command_rad[e::aileron], model.aileron,
                               fraction(&ActuatorBandwidths::aileron_rad_s), frame_period_s));
  set(e::rudder, surface_move(previous_rad[e::rudder], command_rad[e::rudder], model.rudder,
                              fraction(&ActuatorBandwidths::rudder_rad_s), frame_period_s));

  // The two stabilators, each limited on its own (dsn~tab2-stabilator-combination~1); delta_e and
  // delta_DT count as limited when either surface is.
  const StabilatorPair previous_surfaces =
      aircraft::f15::stabilator_surfaces(previous_rad[e::stabilator], previous_rad[e::differential_stabilator]);
  const StabilatorPair command_surfaces =
      aircraft::f15::stabilator_surfaces(command_rad[e::stabilator], command_rad[e::differential_stabilator]);
  const double stabilator_fraction = fraction(&ActuatorBandwidths::stabilator_rad_s);
  const Move left_surface = surface_move(previous_surfaces.left_rad, command_surfaces.left_rad, model.stabilator,
                                         stabilator_fraction, frame_period_s);
  const Move right_surface = surface_move(previous_surfaces.right_rad, command_surfaces.right_rad, model.stabilator,
                                          stabilator_fraction, frame_period_s);
  const StabilatorPair surfaces{left_surface.value, right_surface.value};
  if (surfaces.left_rad == command_surfaces.left_rad && surfaces.right_rad == command_surfaces.right_rad) {
    // Nothing limited and no lag: the command itself (the round trip through the surfaces would round).
    out.u2[e::stabilator] = command_rad[e::stabilator];
    out.u2[e::differential_stabilator] = command_rad[e::differential_stabilator];
  } else {
    out.u2[e::stabilator] = aircraft::f15::symmetric_stabilator_rad(surfaces);
    out.u2[e::differential_stabilator] = aircraft::f15::differential_stabilator_rad(surfaces);
  }
  const bool stabilator_limited = left_surface.limited || right_surface.limited;
  out.limited[e::stabilator] = stabilator_limited;
  out.limited[e::differential_stabilator] = stabilator_limited;

  const double nozzle_step = model.nozzle.rate_rad_s * frame_period_s;
  const double nozzle_fraction = fraction(&ActuatorBandwidths::nozzle_rad_s);
  const auto set_nozzle = [&](Eigen::Index pitch, Eigen::Index yaw) {
    const NozzleMove m = nozzle_move({previous_rad[pitch], previous_rad[yaw]}, {command_rad[pitch], command_rad[yaw]},
                                     model.nozzle, nozzle_fraction, nozzle_step);
    out.u2[pitch] = m.angles.pitch_rad;
    out.u2[yaw] = m.angles.yaw_rad;
    out.limited[static_cast<std::size_t>(pitch)] = m.limited;
    out.limited[static_cast<std::size_t>(yaw)] = m.limited;
  };
  set_nozzle(e::nozzle_pitch_left, e::nozzle_yaw_left);
  set_nozzle(e::nozzle_pitch_right, e::nozzle_yaw_right);
  return out;
}

EffectorVector actuator_estimate(const EffectorVector& previous_rad, const EffectorVector& command_rad,
                                 double frame_period_s, const EstimatorModel& model) {
  return limited_actuator_estimate(previous_rad, command_rad, frame_period_s, model).u2;
}

// [impl->dsn~fig7-actuator-estimator~1]
EffectorVector initial_actuator_estimate(const EffectorVector& trim_rad, const EstimatorModel& model) {
  require_model(model);
  require_finite_effectors<ActuatorEstimatorError>(trim_rad, kContext, "initial estimate", "[rad]");
  namespace e = effector;
  const auto require_within = [](double value, double limit, const char* name) {
    if (std::abs(value) > limit) {
      std::ostringstream requirement;
      requirement.precision(17);
      requirement << "lies outside the limit +-" << limit << " rad";
      fail(std::string("initial ") + name, value, "rad", requirement.str());
    }
  };
  require_within(trim_rad[e::aileron], model.aileron.position_rad, "aileron");
  require_within(trim_rad[e::rudder], model.rudder.position_rad, "rudder");
  const StabilatorPair surfaces =
      aircraft::f15::stabilator_surfaces(trim_rad[e::stabilator], trim_rad[e::differential_stabilator]);
  require_within(surfaces.left_rad, model.stabilator.position_rad, "left stabilator surface");
  require_within(surfaces.right_rad, model.stabilator.position_rad, "right stabilator surface");
  require_within(std::hypot(trim_rad[e::nozzle_pitch_left], trim_rad[e::nozzle_yaw_left]), model.nozzle.position_rad,
                 "left nozzle deflection (disc radius)");
  require_within(std::hypot(trim_rad[e::nozzle_pitch_right], trim_rad[e::nozzle_yaw_right]), model.nozzle.position_rad,
                 "right nozzle deflection (disc radius)");
  return trim_rad;
}

}  // namespace andi::flightcontrol
