#pragma once
// Generated onboard-model values for the tests of the allocation, scheduling and effective
// control (src/andi/flightcontrol/): an effectiveness matrix with eq60's zero pattern and the
// signs of dsn~eq62-effector-signs~1, a G_hat with eq56's structure, scheduling values, all
// drawn from an explicit seed (RapidCheck draws the seed, so a failure prints it).
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <limits>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/nn/shl_network.hpp"
#include "support/numeric.hpp"

namespace andi::testing {

// eq60 as corrected (dsn~eq60-b-matrix-typo~1), magnitudes around those of the F-15 at the
// trim condition (rad/s^2 per rad): roll 0.1..6, pitch 0.5..3, yaw 0.05..1, nozzles 0.1..1.
inline flightcontrol::EffectivenessMatrix draw_effectiveness(nn::SeededUniform& draw) {
  namespace e = flightcontrol::effector;
  flightcontrol::EffectivenessMatrix B = flightcontrol::EffectivenessMatrix::Zero();
  B(0, e::aileron) = draw.next(0.1, 6.0);
  B(0, e::differential_stabilator) = draw.next(0.0, 2.0);
  B(0, e::nozzle_pitch_left) = draw.next(0.1, 1.0);
  B(0, e::nozzle_pitch_right) = -B(0, e::nozzle_pitch_left);
  B(1, e::stabilator) = -draw.next(0.5, 3.0);
  B(1, e::nozzle_pitch_left) = B(1, e::nozzle_pitch_right) = -draw.next(0.1, 1.0);
  B(2, e::differential_stabilator) = draw.next(-1.0, 1.0);
  B(2, e::rudder) = -draw.next(0.05, 1.0);
  B(2, e::nozzle_yaw_left) = B(2, e::nozzle_yaw_right) = -draw.next(0.1, 1.0);
  return B;
}

// eq56's G: rows [1 0 0], [-tan(beta) 1 0], [0 0 -1], |beta| <= 20 deg.
inline Eigen::Matrix3d draw_stage1_gain(nn::SeededUniform& draw) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G(1, 0) = -std::tan(draw.next(-0.35, 0.35));
  G(2, 2) = -1.0;
  return G;
}

inline flightcontrol::ThrustVectorSchedules draw_schedules(nn::SeededUniform& draw) {
  return {draw.next(), draw.next(), draw.next()};
}

inline Eigen::Vector3d draw_vector(nn::SeededUniform& draw, double scale) {
  return {draw.next(-scale, scale), draw.next(-scale, scale), draw.next(-scale, scale)};
}

}  // namespace andi::testing
