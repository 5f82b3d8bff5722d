#pragma once
// The controller's vectors and matrices over the eight effectors of eq62, in one fixed order
// everywhere (eq60 columns, eq64 rows, the actuator estimator, the logs), and the conversion
// to and from the aircraft's named effectors (req~eq62~1, dsn~eq62-effector-signs~1). Angles
// in rad.
#include <array>
#include <string>
#include <string_view>

#include <Eigen/Dense>

#include "andi/aircraft/f15_effectors.hpp"
#include "andi/core/error.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol {

// eq62's order: u2 = [delta_a, delta_e, delta_DT, delta_r, delta_p1, delta_y1, delta_p2, delta_y2],
// engine 1 the left one.
namespace effector {
inline constexpr Eigen::Index aileron = 0;
inline constexpr Eigen::Index stabilator = 1;
inline constexpr Eigen::Index differential_stabilator = 2;
inline constexpr Eigen::Index rudder = 3;
inline constexpr Eigen::Index nozzle_pitch_left = 4;
inline constexpr Eigen::Index nozzle_yaw_left = 5;
inline constexpr Eigen::Index nozzle_pitch_right = 6;
inline constexpr Eigen::Index nozzle_yaw_right = 7;
inline constexpr Eigen::Index count = 8;
}  // namespace effector

using EffectorVector = Eigen::Matrix<double, effector::count, 1>;       // u2 (eq62), rad
using EffectivenessMatrix = Eigen::Matrix<double, 3, effector::count>;  // B of eq60, rad/s^2 per rad
using AllocationMatrix = Eigen::Matrix<double, effector::count, 3>;     // T_a of eq64

// Short names in eq62's order, for logs and reports: delta_a, delta_e, delta_DT, delta_r,
// delta_p1, delta_y1, delta_p2, delta_y2.
inline constexpr std::array<std::string_view, effector::count> effector_names{
    "delta_a", "delta_e", "delta_DT", "delta_r", "delta_p1", "delta_y1", "delta_p2", "delta_y2"};

// Throws ErrorT("<context>: <what> <effector name>[ <unit>] = <value> is not finite") for the first
// entry, in eq62's order, that is not finite; nothing is formatted unless one is not.
template <typename ErrorT>
void require_finite_effectors(const EffectorVector& v, std::string_view context, std::string_view what,
                              std::string_view unit = {}) {
  for (Eigen::Index j = 0; j < effector::count; ++j) {
    if (std::isfinite(v[j])) continue;
    std::string name(what);
    name += ' ';
    name += effector_names[static_cast<std::size_t>(j)];
    if (!unit.empty()) {
      name += ' ';
      name += unit;
    }
    require_finite<ErrorT>(v[j], context, name);
  }
}

EffectorVector effector_vector(const aircraft::f15::Effectors& effectors);
aircraft::f15::Effectors effectors_from_vector(const EffectorVector& u2);

}  // namespace andi::flightcontrol
