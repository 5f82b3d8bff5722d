#include "andi/aircraft/f15_propulsion.hpp"
#include "andi/core/require.hpp"

#include <cmath>
#include <sstream>

namespace andi::aircraft::f15 {
namespace {

// The check inline on every evaluation; the message is built only when it fails.
inline void require_finite_engine_input(double value, const char* name) {
  if (!std::isfinite(value))
    andi::require_finite<PropulsionInputError>(value, "F-15 engines (req~engines-nozzles~1)", name);
}

}  // namespace

// [impl->req~engines-nozzles~1]
// [impl->dsn~eq60-tvc-model~1]
// [impl->dsn~eq62-effector-signs~1]
Eigen::Vector3d nozzle_thrust_direction(const NozzleAngles& nozzle) {
  require_finite_engine_input(nozzle.pitch_rad, "nozzle pitch [rad]");
  require_finite_engine_input(nozzle.yaw_rad, "nozzle yaw [rad]");
  const double cp = std::cos(nozzle.pitch_rad);
  return {cp * std::cos(nozzle.yaw_rad), cp * std::sin(nozzle.yaw_rad), -std::sin(nozzle.pitch_rad)};
}

// [impl->req~engines-nozzles~1]
// [impl->dsn~engine-geometry~1]
Eigen::Vector3d nozzle_position_from_cg(EngineSide side, const EngineGeometry& geometry, double cg_station_m) {
  require_finite_engine_input(cg_station_m, "CG station [m]");
  require_finite_engine_input(geometry.nozzle_station_m, "nozzle station [m]");
  require_finite_engine_input(geometry.nozzle_lateral_m, "nozzle lateral distance [m]");
  require_finite_engine_input(geometry.thrust_line_below_cg_m, "thrust line below the CG [m]");
  // Stations grow aft, body x forward.
  const double y = side == EngineSide::left ? -geometry.nozzle_lateral_m : geometry.nozzle_lateral_m;
  return {cg_station_m - geometry.nozzle_station_m, y, geometry.thrust_line_below_cg_m};
}

// [impl->req~engines-nozzles~1]
// [impl->dsn~eq60-tvc-model~1]
// [impl->dsn~engine-geometry~1]
PropulsionLoads thrust_loads(double total_thrust_N, const NozzleAngles& left, const NozzleAngles& right,
                             const EngineGeometry& geometry, double cg_station_m) {
  if (!std::isgreaterequal(total_thrust_N, 0.0) || !std::isfinite(total_thrust_N)) {
    std::ostringstream os;
    os.precision(17);
    os << "F-15 engines (req~engines-nozzles~1): total thrust " << total_thrust_N
       << " N must be non-negative and finite";
    throw PropulsionInputError(os.str());
  }
  const double per_engine = 0.5 * total_thrust_N;
  const Eigen::Vector3d f_left = per_engine * nozzle_thrust_direction(left);
  const Eigen::Vector3d f_right = per_engine * nozzle_thrust_direction(right);
  PropulsionLoads out;
  out.force_N = f_left + f_right;
  out.moment_Nm = nozzle_position_from_cg(EngineSide::left, geometry, cg_station_m).cross(f_left) +
                  nozzle_position_from_cg(EngineSide::right, geometry, cg_station_m).cross(f_right);
  return out;
}

}  // namespace andi::aircraft::f15
