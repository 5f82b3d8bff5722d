#include <catch2/catch.hpp>

#include "andi/aircraft/f15_effectors.hpp"
#include "andi/flightcontrol/effector_vector.hpp"

using namespace andi::flightcontrol;

// [utest->req~eq62~1]
TEST_CASE("eq62: each named effector sits at its index, and the conversion round-trips", "[flightcontrol][eq62]") {
  andi::aircraft::f15::Effectors e;
  e.aileron_rad = 0.1;
  e.stabilator_rad = 0.2;
  e.differential_stabilator_rad = 0.3;
  e.rudder_rad = 0.4;
  e.nozzle_pitch_left_rad = 0.5;
  e.nozzle_yaw_left_rad = 0.6;
  e.nozzle_pitch_right_rad = 0.7;
  e.nozzle_yaw_right_rad = 0.8;
  const EffectorVector u2 = effector_vector(e);
  CHECK(u2[effector::aileron] == 0.1);
  CHECK(u2[effector::stabilator] == 0.2);
  CHECK(u2[effector::differential_stabilator] == 0.3);
  CHECK(u2[effector::rudder] == 0.4);
  CHECK(u2[effector::nozzle_pitch_left] == 0.5);
  CHECK(u2[effector::nozzle_yaw_left] == 0.6);
  CHECK(u2[effector::nozzle_pitch_right] == 0.7);
  CHECK(u2[effector::nozzle_yaw_right] == 0.8);
  CHECK(effector_vector(effectors_from_vector(u2)) == u2);
  CHECK(effector_names[effector::differential_stabilator] == "delta_DT");
  CHECK(effector_names[effector::nozzle_yaw_right] == "delta_y2");
}

// [utest->req~eq62~1]
TEST_CASE("eq62: the vector reaches the public model's inputs through the aircraft's one mapping",
          "[flightcontrol][eq62]") {
  EffectorVector u2 = EffectorVector::Zero();
  u2[effector::stabilator] = -0.05;
  u2[effector::differential_stabilator] = 0.02;
  u2[effector::aileron] = 0.1;
  u2[effector::rudder] = -0.2;
  const auto surfaces = andi::aircraft::f15::aero_surfaces(effectors_from_vector(u2));
  CHECK(surfaces.stabilator_rad == -0.05);
  CHECK(surfaces.differential_tail_rad == 2.0 * 0.02);  // dsn~differential-tail-mapping~1
  CHECK(surfaces.aileron_rad == 0.1);
  CHECK(surfaces.rudder_rad == -0.2);
}
