#include "andi/flightcontrol/stage_inversion.hpp"
#include "andi/core/require.hpp"

#include <cmath>
#include <sstream>

namespace andi::flightcontrol {

// [impl->req~eq52~1]
Eigen::Vector3d invert_stage(const Eigen::Matrix3d& Cb, const Eigen::Vector3d& Ca, const Eigen::Vector3d& nu,
                             double min_reciprocal_condition, const char* item) {
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(Cb);
  const double rcond = all_finite(Cb) ? lu.rcond() : 0.0;
  if (!std::isgreaterequal(rcond, min_reciprocal_condition)) {
    std::ostringstream os;
    os.precision(17);
    os << "singular inversion (" << item << "): reciprocal condition number of Cb = " << rcond
       << " is below the threshold " << min_reciprocal_condition << "; Cb = ["
       << Cb.format(Eigen::IOFormat(17, 0, ", ", "; ")) << "]";
    throw SingularInversionError(os.str());
  }
  return lu.solve(nu - Ca);
}

// [impl->req~eq57~1]
// [impl->dsn~eq51-u2-two-meanings~1]
Eigen::Matrix3d conventional_effectiveness(const EffectivenessMatrix& B) {
  Eigen::Matrix3d B3;
  B3 << B.col(effector::aileron), B.col(effector::stabilator), B.col(effector::rudder);
  return B3;
}

}  // namespace andi::flightcontrol
