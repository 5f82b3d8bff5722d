#include "andi/flightcontrol/allocation.hpp"

#include <sstream>
#include <string>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol {
namespace {

void require_schedule(double value, const char* name) {
  if (value >= 0.0 && value <= 1.0) return;  // also false for NaN
  std::ostringstream os;
  os.precision(17);
  os << "allocation matrix (req~eq64~1): " << name << " = " << value << " must lie in [0, 1]";
  throw AllocationInputError(os.str());
}

}  // namespace

// [impl->req~eq64~1]
// [impl->dsn~eq62-effector-signs~1]
AllocationMatrix allocation_matrix(const ThrustVectorSchedules& s) {
  require_schedule(s.roll, "S_p");
  require_schedule(s.pitch, "S_alpha");
  require_schedule(s.yaw, "S_beta");
  AllocationMatrix T_a = AllocationMatrix::Zero();
  // Roll demand: aileron, half of it as differential stabilator, differential pitch vectoring.
  T_a(effector::aileron, 0) = 1.0;
  T_a(effector::differential_stabilator, 0) = 0.5;
  T_a(effector::nozzle_pitch_left, 0) = s.roll;
  T_a(effector::nozzle_pitch_right, 0) = -s.roll;
  // Pitch demand: symmetric stabilator and symmetric pitch vectoring.
  T_a(effector::stabilator, 1) = 1.0;
  T_a(effector::nozzle_pitch_left, 1) = s.pitch;
  T_a(effector::nozzle_pitch_right, 1) = s.pitch;
  // Yaw demand: rudder and symmetric yaw vectoring.
  T_a(effector::rudder, 2) = 1.0;
  T_a(effector::nozzle_yaw_left, 2) = s.yaw;
  T_a(effector::nozzle_yaw_right, 2) = s.yaw;
  return T_a;
}

// [impl->req~eq63~1]
EffectorVector allocated_effector_commands(const AllocationMatrix& T_a, const Eigen::Vector3d& u_e) {
  for (Eigen::Index i = 0; !all_finite(u_e) && i < 3; ++i) {  // the names are built only for the message
    require_finite<AllocationInputError>(u_e[i], "control allocation (req~eq63~1)",
                                         "effective control u_e[" + std::to_string(i) + "]");
  }
  return T_a * u_e;
}

// [impl->req~fig3~1]
EffectorVector nozzle_limited_commands(const EffectorVector& allocated) {
  EffectorVector out = allocated;
  const auto limit_nozzle = [&out](Eigen::Index pitch, Eigen::Index yaw) {
    const aircraft::f15::NozzleAngles limited = aircraft::f15::nozzle_priority({out[pitch], out[yaw]});
    out[pitch] = limited.pitch_rad;
    out[yaw] = limited.yaw_rad;
  };
  limit_nozzle(effector::nozzle_pitch_left, effector::nozzle_yaw_left);
  limit_nozzle(effector::nozzle_pitch_right, effector::nozzle_yaw_right);
  return out;
}

}  // namespace andi::flightcontrol
