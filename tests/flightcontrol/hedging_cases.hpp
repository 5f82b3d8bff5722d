#pragma once
// Generated inputs for the tests of the actuator estimator and the hedge: limits, estimator
// states inside them, commands that no limit touches, and an onboard model (F_hat, G_hat,
// A_hat, B_hat, T_a) shaped like the F-15's (eq60's dominant entries, eq64's allocation), all
// from an explicit seed drawn by RapidCheck.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "andi/aircraft/f15_effectors.hpp"
#include "andi/flightcontrol/actuator_estimator.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/nn/shl_network.hpp"
#include "support/numeric.hpp"

namespace andi::testing {

// Positions in [0.02, 0.6] rad, rates in [0.1, 3] rad/s.
inline flightcontrol::EstimatorModel draw_limits(nn::SeededUniform& draw) {
  flightcontrol::EstimatorModel limits;
  for (auto* limit : {&limits.aileron, &limits.stabilator, &limits.rudder, &limits.nozzle}) {
    limit->position_rad = draw.next(0.02, 0.6);
    limit->rate_rad_s = draw.next(0.1, 3.0);
  }
  return limits;
}

// A point of the disc of radius r: radius fraction in [0, fraction], any angle.
inline aircraft::f15::NozzleAngles draw_in_disc(nn::SeededUniform& draw, double radius, double fraction) {
  const double rho = radius * fraction * draw.next(), angle = draw.next(-M_PI, M_PI);
  return {rho * std::cos(angle), rho * std::sin(angle)};
}

inline void set_nozzle(flightcontrol::EffectorVector& u2, Eigen::Index pitch_index,
                       const aircraft::f15::NozzleAngles& n) {
  u2[pitch_index] = n.pitch_rad;
  u2[pitch_index + 1] = n.yaw_rad;
}

// An estimator state within the limits: each surface and each nozzle's radius within `fraction`
// of its limit.
inline flightcontrol::EffectorVector draw_state(nn::SeededUniform& draw, const flightcontrol::EstimatorModel& limits,
                                                double fraction) {
  namespace e = flightcontrol::effector;
  flightcontrol::EffectorVector u2;
  u2[e::aileron] = fraction * draw.next(-1.0, 1.0) * limits.aileron.position_rad;
  u2[e::rudder] = fraction * draw.next(-1.0, 1.0) * limits.rudder.position_rad;
  const double left = fraction * draw.next(-1.0, 1.0) * limits.stabilator.position_rad;
  const double right = fraction * draw.next(-1.0, 1.0) * limits.stabilator.position_rad;
  u2[e::stabilator] = aircraft::f15::symmetric_stabilator_rad({left, right});
  u2[e::differential_stabilator] = aircraft::f15::differential_stabilator_rad({left, right});
  set_nozzle(u2, e::nozzle_pitch_left, draw_in_disc(draw, limits.nozzle.position_rad, fraction));
  set_nozzle(u2, e::nozzle_pitch_right, draw_in_disc(draw, limits.nozzle.position_rad, fraction));
  return u2;
}

// A command that no limit touches from `previous` (drawn with fraction <= 0.9): each physical
// actuator's move is at most 0.9 of its rate step and lands inside 0.95 of its position limit
// (the margins keep the surface sums and the disc test clear of rounding).
inline flightcontrol::EffectorVector draw_feasible_command(nn::SeededUniform& draw,
                                                           const flightcontrol::EffectorVector& previous,
                                                           const flightcontrol::EstimatorModel& limits, double T) {
  namespace e = flightcontrol::effector;
  const auto move = [&](double from, const aircraft::f15::PositionRateLimit& limit) {
    const double step = 0.9 * limit.rate_rad_s * T, bound = 0.95 * limit.position_rad;
    return std::clamp(from + draw.next(-step, step), -bound, bound);
  };
  flightcontrol::EffectorVector u2;
  u2[e::aileron] = move(previous[e::aileron], limits.aileron);
  u2[e::rudder] = move(previous[e::rudder], limits.rudder);
  const auto surfaces =
      aircraft::f15::stabilator_surfaces(previous[e::stabilator], previous[e::differential_stabilator]);
  const aircraft::f15::StabilatorPair moved{move(surfaces.left_rad, limits.stabilator),
                                            move(surfaces.right_rad, limits.stabilator)};
  u2[e::stabilator] = aircraft::f15::symmetric_stabilator_rad(moved);
  u2[e::differential_stabilator] = aircraft::f15::differential_stabilator_rad(moved);
  for (const Eigen::Index p : {e::nozzle_pitch_left, e::nozzle_pitch_right}) {
    const double step = 0.9 * limits.nozzle.rate_rad_s * T, radius = 0.95 * limits.nozzle.position_rad;
    double pitch = previous[p] + draw.next(-step, step), yaw = previous[p + 1] + draw.next(-step, step);
    while (std::hypot(pitch, yaw) > radius) {  // halve the move: the previous point lies inside 0.9 of it
      pitch = previous[p] + 0.5 * (pitch - previous[p]);
      yaw = previous[p + 1] + 0.5 * (yaw - previous[p + 1]);
    }
    u2[p] = pitch;
    u2[p + 1] = yaw;
  }
  return u2;
}

// eq64: T_a for scheduling values S_p, S_alpha, S_beta (rows eq62's order, columns roll, pitch,
// yaw demand).
inline flightcontrol::AllocationMatrix allocation(double S_p, double S_alpha, double S_beta) {
  namespace e = flightcontrol::effector;
  flightcontrol::AllocationMatrix T_a = flightcontrol::AllocationMatrix::Zero();
  T_a(e::aileron, 0) = 1.0;
  T_a(e::stabilator, 1) = 1.0;
  T_a(e::differential_stabilator, 0) = 0.5;
  T_a(e::rudder, 2) = 1.0;
  T_a(e::nozzle_pitch_left, 0) = S_p;
  T_a(e::nozzle_pitch_left, 1) = S_alpha;
  T_a(e::nozzle_yaw_left, 2) = S_beta;
  T_a(e::nozzle_pitch_right, 0) = -S_p;
  T_a(e::nozzle_pitch_right, 1) = S_alpha;
  T_a(e::nozzle_yaw_right, 2) = S_beta;
  return T_a;
}

// An onboard model of the F-15's shape: G_hat = I + small coupling; B_hat with eq60's dominant
// entries (rad/s^2 per rad) and small cross terms; T_a of eq64 with S in [0, 1]. G_hat B_hat T_a is
// then diagonally dominant (diagonal >= 2, off-diagonal sums < 1): well conditioned.
struct OnboardModel {
  Eigen::Vector3d F_hat;
  Eigen::Matrix3d G_hat;
  Eigen::Vector3d A_hat;
  flightcontrol::EffectivenessMatrix B_hat;
  flightcontrol::AllocationMatrix T_a;
};

inline OnboardModel draw_onboard_model(nn::SeededUniform& draw) {
  namespace e = flightcontrol::effector;
  OnboardModel m;
  for (Eigen::Index i = 0; i < 3; ++i) {
    m.F_hat(i) = draw.next(-2.0, 2.0);
    m.A_hat(i) = draw.next(-2.0, 2.0);
    for (Eigen::Index j = 0; j < 3; ++j) m.G_hat(i, j) = (i == j ? 1.0 : 0.0) + draw.next(-0.05, 0.05);
    for (Eigen::Index j = 0; j < e::count; ++j) m.B_hat(i, j) = draw.next(-0.02, 0.02);
  }
  const double L_TV = draw.next(0.2, 2.0), M_TV = draw.next(0.2, 2.0), N_TV = draw.next(0.2, 2.0);
  m.B_hat(0, e::aileron) += draw.next(2.0, 8.0);
  m.B_hat(0, e::differential_stabilator) += draw.next(1.0, 4.0);
  m.B_hat(2, e::differential_stabilator) += draw.next(-0.3, 0.3);
  m.B_hat(1, e::stabilator) += draw.next(2.0, 8.0);
  m.B_hat(2, e::rudder) += draw.next(2.0, 6.0);
  m.B_hat(0, e::nozzle_pitch_left) += L_TV;
  m.B_hat(0, e::nozzle_pitch_right) -= L_TV;
  m.B_hat(1, e::nozzle_pitch_left) += M_TV;
  m.B_hat(1, e::nozzle_pitch_right) += M_TV;
  m.B_hat(2, e::nozzle_yaw_left) += N_TV;
  m.B_hat(2, e::nozzle_yaw_right) += N_TV;
  m.T_a = allocation(draw.next(), draw.next(), draw.next());
  return m;
}

}  // namespace andi::testing
