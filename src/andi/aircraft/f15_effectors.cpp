#include "andi/aircraft/f15_effectors.hpp"

namespace andi::aircraft::f15 {

// [impl->req~effectors~1]
// [impl->dsn~differential-tail-mapping~1]
double model_differential_tail_rad(double differential_stabilator_rad) {
  return model_differential_tail_per_delta_dt * differential_stabilator_rad;
}

// [impl->req~effectors~1]
// [impl->dsn~differential-tail-mapping~1]
// [impl->dsn~eq62-effector-signs~1]
// [impl->dsn~tab2-stabilator-combination~1]
StabilatorPair stabilator_surfaces(double stabilator_rad, double differential_stabilator_rad) {
  return {stabilator_rad + differential_stabilator_rad, stabilator_rad - differential_stabilator_rad};
}

// [impl->req~effectors~1]
double symmetric_stabilator_rad(const StabilatorPair& surfaces) {
  return 0.5 * (surfaces.left_rad + surfaces.right_rad);
}

// [impl->req~effectors~1]
// [impl->dsn~differential-tail-mapping~1]
// [impl->dsn~eq62-effector-signs~1]
// [impl->dsn~tab2-stabilator-combination~1]
double differential_stabilator_rad(const StabilatorPair& surfaces) {
  return 0.5 * (surfaces.left_rad - surfaces.right_rad);
}

// [impl->req~effectors~1]
// [impl->dsn~differential-tail-mapping~1]
Surfaces aero_surfaces(const Effectors& effectors) {
  Surfaces s;
  s.stabilator_rad = effectors.stabilator_rad;
  s.differential_tail_rad = model_differential_tail_rad(effectors.differential_stabilator_rad);
  s.aileron_rad = effectors.aileron_rad;
  s.rudder_rad = effectors.rudder_rad;
  return s;
}

}  // namespace andi::aircraft::f15
