#include "andi/flightcontrol/thrust_vector_scheduling.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <initializer_list>
#include <utility>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol {
namespace {

void require_margin(double value, const char* name) {
  if (value >= 0.0 && std::isfinite(value)) return;
  std::ostringstream os;
  os.precision(17);
  os << "thrust-vector scheduling (req~eq65~1): margin " << name << " = " << value
     << " rad/s^2 must be finite and >= 0";
  throw SchedulingInputError(os.str());
}

// Travel left from |position| to the limit, never negative.
double travel_left(double limit_rad, double position_rad) { return std::max(0.0, limit_rad - std::abs(position_rad)); }

}  // namespace

// [impl->dsn~eq65-moment-margins~1]
MomentMargins moment_margins(const EffectivenessMatrix& B_hat, const EffectorVector& u) {
  const char* context = "moment margins (dsn~eq65-moment-margins~1)";
  // The names are built only for the message.
  for (Eigen::Index j = 0; !(all_finite(B_hat) && all_finite(u)) && j < effector::count; ++j) {
    const std::string column = std::string(effector_names[static_cast<std::size_t>(j)]);
    require_finite<SchedulingInputError>(u[j], context, "estimated position " + column + " [rad]");
    for (Eigen::Index i = 0; i < 3; ++i) {
      require_finite<SchedulingInputError>(B_hat(i, j), context,
                                           "B_hat(" + std::to_string(i) + ", " + column + ") [rad/s^2 per rad]");
    }
  }
  using aircraft::f15::aileron_limit;
  using aircraft::f15::nozzle_limit;
  using aircraft::f15::rudder_limit;
  using aircraft::f15::stabilator_limit;
  namespace e = effector;
  EffectorVector travel;
  travel[e::aileron] = travel_left(aileron_limit.position_rad, u[e::aileron]);
  // Each physical stabilator sits at delta_e +- delta_DT: the more deflected one has
  // |delta_e| + |delta_DT|, and both the symmetric and the differential effector are limited by it.
  const double stabilator_travel =
      travel_left(stabilator_limit.position_rad - std::abs(u[e::stabilator]), u[e::differential_stabilator]);
  travel[e::stabilator] = stabilator_travel;
  travel[e::differential_stabilator] = stabilator_travel;
  travel[e::rudder] = travel_left(rudder_limit.position_rad, u[e::rudder]);
  const double radius = nozzle_limit.position_rad;
  for (const auto& [pitch, yaw] :
       {std::pair{e::nozzle_pitch_left, e::nozzle_yaw_left}, std::pair{e::nozzle_pitch_right, e::nozzle_yaw_right}}) {
    travel[pitch] = travel_left(radius, u[pitch]);
    const double chord = std::sqrt(std::max(0.0, radius * radius - u[pitch] * u[pitch]));
    travel[yaw] = travel_left(chord, u[yaw]);
  }
  // An effector adds margin to an axis only where, deflected the way T_a routes that axis's
  // demand to it, it moves the axis the intended way (e.g. not a differential tail whose
  // stability-axis roll effectiveness has turned negative at high alpha).
  const AllocationMatrix routing = allocation_matrix({1.0, 1.0, 1.0});
  const auto margin = [&](Eigen::Index axis, std::initializer_list<Eigen::Index> effectors) {
    double sum = 0.0;
    for (const Eigen::Index j : effectors) {
      const double along_routing = routing(j, axis) > 0.0 ? B_hat(axis, j) : -B_hat(axis, j);
      sum += std::max(0.0, axis_effectiveness_signs[axis] * along_routing) * travel[j];
    }
    return sum;
  };
  MomentMargins m;
  m.roll = {margin(0, {e::aileron, e::differential_stabilator}),
            margin(0, {e::nozzle_pitch_left, e::nozzle_pitch_right})};
  m.pitch = {margin(1, {e::stabilator}), margin(1, {e::nozzle_pitch_left, e::nozzle_pitch_right})};
  m.yaw = {margin(2, {e::rudder}), margin(2, {e::nozzle_yaw_left, e::nozzle_yaw_right})};
  return m;
}

// [impl->req~eq65~1]
// [impl->dsn~eq65-degenerate-margins~1]
double thrust_vector_schedule(double tv, double aero) {
  require_margin(tv, "thrust-vector (L_TV, M_TV or N_TV)");
  require_margin(aero, "aerodynamic (L_aero, M_aero or N_aero)");
  if (tv <= 0.0) return 0.0;  // no vectoring margin: nothing to schedule (also avoids 0/0)
  if (tv < 0.5 * aero) return 0.0;
  if (tv > aero) return 1.0;
  // The printed form: a correctly rounded aero/tv lies in [1, 2] here, so the result is in
  // [0, 1] and nondecreasing in tv, nonincreasing in aero, also in floating point.
  return 2.0 - aero / tv;
}

// [impl->req~fig6~1]
double thrust_vector_schedule_of_ratio(double rho) { return thrust_vector_schedule(rho, 1.0); }

// [impl->req~eq65~1]
ThrustVectorSchedules thrust_vector_schedules(const MomentMargins& m) {
  return {thrust_vector_schedule(m.roll.thrust_vector_rad_s2, m.roll.aero_rad_s2),
          thrust_vector_schedule(m.pitch.thrust_vector_rad_s2, m.pitch.aero_rad_s2),
          thrust_vector_schedule(m.yaw.thrust_vector_rad_s2, m.yaw.aero_rad_s2)};
}

}  // namespace andi::flightcontrol
