#include "andi/aircraft/f15_actuators.hpp"
#include "andi/core/require.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace andi::aircraft::f15 {
namespace {

// The check inline on every evaluation; the message is built only when it fails.
inline void require_finite_actuator_input(double value, const char* name) {
  if (!std::isfinite(value)) andi::require_finite<ActuatorInputError>(value, "F-15 actuators (req~actuators~1)", name);
}

void require_bandwidth(double value, const char* name) {
  if (!std::isgreater(value, 0.0) || !std::isfinite(value)) {
    std::ostringstream os;
    os.precision(17);
    os << "F-15 actuators (dsn~actuator-bandwidths~1): bandwidth " << name << " = " << value
       << " rad/s must be positive and finite";
    throw ActuatorInputError(os.str());
  }
}

double clip(double value, double limit) { return std::clamp(value, -limit, limit); }

// First-order rate toward the target, clipped to the rate limit (for a scalar actuator scaling
// and clipping are the same).
double scalar_rate(double position, double target, double bandwidth, double rate_limit) {
  return clip(bandwidth * (target - position), rate_limit);
}

// The same for a nozzle, as a vector: scaled so that both axes respect the per-axis limit.
NozzleAngles nozzle_rate(const NozzleAngles& position, const NozzleAngles& target, double bandwidth,
                         double rate_limit) {
  NozzleAngles v{bandwidth * (target.pitch_rad - position.pitch_rad), bandwidth * (target.yaw_rad - position.yaw_rad)};
  const double largest = std::max(std::abs(v.pitch_rad), std::abs(v.yaw_rad));
  if (largest > rate_limit) {
    const double scale = rate_limit / largest;
    // The clip only removes the rounding of the scaling (the larger axis lands on the limit).
    v.pitch_rad = clip(v.pitch_rad * scale, rate_limit);
    v.yaw_rad = clip(v.yaw_rad * scale, rate_limit);
  }
  return v;
}

}  // namespace

// [impl->req~fig3~1]
// [impl->dsn~fig3-nozzle-priority~1]
NozzleAngles nozzle_priority(const NozzleAngles& command, double radius_rad) {
  require_finite_actuator_input(command.pitch_rad, "nozzle pitch command [rad]");
  require_finite_actuator_input(command.yaw_rad, "nozzle yaw command [rad]");
  if (!std::isgreaterequal(radius_rad, 0.0) || !std::isfinite(radius_rad)) {
    std::ostringstream os;
    os.precision(17);
    os << "nozzle priority (req~fig3~1): radius " << radius_rad << " rad must be non-negative and finite";
    throw ActuatorInputError(os.str());
  }
  NozzleAngles out;
  out.pitch_rad = clip(command.pitch_rad, radius_rad);
  // The chord sqrt(R^2 - p^2) as sqrt(R - |p|) sqrt(R + |p|): no square is formed, so nothing
  // overflows or underflows for any finite R (issue 20: R^2 overflowed at R = 1e155 and
  // underflowed at 1e-160), and R - |p| is exact when |p| >= R/2 (Sterbenz), where the chord is
  // most sensitive. Above 2^1000, R + |p| could overflow: both are scaled by 1/4 first, exactly.
  const double R = radius_rad;
  const double p = std::abs(out.pitch_rad);  // <= R after the clip
  const double s = R > 0x1p1000 ? 0.25 : 1.0;
  // The two roundings of the product can miss R by an ulp at p = 0 (above or below): R itself
  // there, and min() keeps the disc elsewhere.
  const double chord = p == 0.0 ? R : std::min(R, std::sqrt(s * R - s * p) * std::sqrt(s * R + s * p) / s);
  out.yaw_rad = clip(command.yaw_rad, chord);
  return out;
}

// [impl->req~actuators~1]
// [impl->req~tab2~1]
// [impl->dsn~actuator-rate-limit-form~1]
// [impl->dsn~tab2-stabilator-combination~1]
// [impl->dsn~tab2-tvc-limits~1]
ActuatorPositions actuator_targets(const Effectors& command) {
  require_finite_actuator_input(command.aileron_rad, "aileron command [rad]");
  require_finite_actuator_input(command.stabilator_rad, "stabilator command [rad]");
  require_finite_actuator_input(command.differential_stabilator_rad, "differential stabilator command [rad]");
  require_finite_actuator_input(command.rudder_rad, "rudder command [rad]");
  ActuatorPositions t;
  t.aileron_rad = clip(command.aileron_rad, aileron_limit.position_rad);
  const StabilatorPair surfaces = stabilator_surfaces(command.stabilator_rad, command.differential_stabilator_rad);
  t.stabilator_left_rad = clip(surfaces.left_rad, stabilator_limit.position_rad);
  t.stabilator_right_rad = clip(surfaces.right_rad, stabilator_limit.position_rad);
  t.rudder_rad = clip(command.rudder_rad, rudder_limit.position_rad);
  t.nozzle_left = nozzle_priority({command.nozzle_pitch_left_rad, command.nozzle_yaw_left_rad});
  t.nozzle_right = nozzle_priority({command.nozzle_pitch_right_rad, command.nozzle_yaw_right_rad});
  return t;
}

// [impl->req~actuators~1]
// [impl->req~tab2~1]
// [impl->dsn~actuator-bandwidths~1]
// [impl->dsn~tab2-actuator-dynamics~1]
// [impl->dsn~actuator-rate-limit-form~1]
// [impl->dsn~fig3-nozzle-priority~1]
// [impl->dsn~tab2-stabilator-combination~1]
// [impl->dsn~tab2-tvc-limits~1]
ActuatorPositions actuator_rates(const ActuatorPositions& x, const Effectors& command,
                                 const ActuatorBandwidths& bandwidths) {
  require_bandwidth(bandwidths.aileron_rad_s, "aileron");
  require_bandwidth(bandwidths.stabilator_rad_s, "stabilator");
  require_bandwidth(bandwidths.rudder_rad_s, "rudder");
  require_bandwidth(bandwidths.nozzle_rad_s, "nozzle");
  require_finite_actuator_input(x.aileron_rad, "aileron position [rad]");
  require_finite_actuator_input(x.stabilator_left_rad, "left stabilator position [rad]");
  require_finite_actuator_input(x.stabilator_right_rad, "right stabilator position [rad]");
  require_finite_actuator_input(x.rudder_rad, "rudder position [rad]");
  require_finite_actuator_input(x.nozzle_left.pitch_rad, "left nozzle pitch position [rad]");
  require_finite_actuator_input(x.nozzle_left.yaw_rad, "left nozzle yaw position [rad]");
  require_finite_actuator_input(x.nozzle_right.pitch_rad, "right nozzle pitch position [rad]");
  require_finite_actuator_input(x.nozzle_right.yaw_rad, "right nozzle yaw position [rad]");
  const ActuatorPositions t = actuator_targets(command);
  ActuatorPositions r;
  r.aileron_rad = scalar_rate(x.aileron_rad, t.aileron_rad, bandwidths.aileron_rad_s, aileron_limit.rate_rad_s);
  r.stabilator_left_rad = scalar_rate(x.stabilator_left_rad, t.stabilator_left_rad, bandwidths.stabilator_rad_s,
                                      stabilator_limit.rate_rad_s);
  r.stabilator_right_rad = scalar_rate(x.stabilator_right_rad, t.stabilator_right_rad, bandwidths.stabilator_rad_s,
                                       stabilator_limit.rate_rad_s);
  r.rudder_rad = scalar_rate(x.rudder_rad, t.rudder_rad, bandwidths.rudder_rad_s, rudder_limit.rate_rad_s);
  r.nozzle_left = nozzle_rate(x.nozzle_left, t.nozzle_left, bandwidths.nozzle_rad_s, nozzle_limit.rate_rad_s);
  r.nozzle_right = nozzle_rate(x.nozzle_right, t.nozzle_right, bandwidths.nozzle_rad_s, nozzle_limit.rate_rad_s);
  return r;
}

// [impl->req~actuators~1]
// [impl->req~effectors~1]
Effectors effector_positions(const ActuatorPositions& x) {
  const StabilatorPair surfaces{x.stabilator_left_rad, x.stabilator_right_rad};
  Effectors e;
  e.aileron_rad = x.aileron_rad;
  e.stabilator_rad = symmetric_stabilator_rad(surfaces);
  e.differential_stabilator_rad = differential_stabilator_rad(surfaces);
  e.rudder_rad = x.rudder_rad;
  e.nozzle_pitch_left_rad = x.nozzle_left.pitch_rad;
  e.nozzle_yaw_left_rad = x.nozzle_left.yaw_rad;
  e.nozzle_pitch_right_rad = x.nozzle_right.pitch_rad;
  e.nozzle_yaw_right_rad = x.nozzle_right.yaw_rad;
  return e;
}

}  // namespace andi::aircraft::f15
