#include "andi/flightcontrol/effector_vector.hpp"

namespace andi::flightcontrol {

// [impl->req~eq62~1]
EffectorVector effector_vector(const aircraft::f15::Effectors& e) {
  EffectorVector u2;
  u2 << e.aileron_rad, e.stabilator_rad, e.differential_stabilator_rad, e.rudder_rad, e.nozzle_pitch_left_rad,
      e.nozzle_yaw_left_rad, e.nozzle_pitch_right_rad, e.nozzle_yaw_right_rad;
  return u2;
}

// [impl->req~eq62~1]
aircraft::f15::Effectors effectors_from_vector(const EffectorVector& u2) {
  return {u2[effector::aileron],
          u2[effector::stabilator],
          u2[effector::differential_stabilator],
          u2[effector::rudder],
          u2[effector::nozzle_pitch_left],
          u2[effector::nozzle_yaw_left],
          u2[effector::nozzle_pitch_right],
          u2[effector::nozzle_yaw_right]};
}

}  // namespace andi::flightcontrol
