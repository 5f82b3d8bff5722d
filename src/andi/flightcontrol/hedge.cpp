#include "andi/flightcontrol/hedge.hpp"
#include "andi/core/require.hpp"

#include <cmath>
#include <sstream>

namespace andi::flightcontrol {
namespace {

constexpr const char* kEq70 = "hedge (req~eq70~1)";

}  // namespace

// eq70, the bracket: F_hat + G_hat A_hat + G_hat B_hat u2_hat.
// [impl->req~eq70~1]
Eigen::Vector3d achieved_pseudocontrol(const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                       const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                       const EffectorVector& u2_hat) {
  require_finite_entries<HedgeInputError>(F_hat, kEq70, "F_hat");
  require_finite_entries<HedgeInputError>(G_hat, kEq70, "G_hat");
  require_finite_entries<HedgeInputError>(A_hat, kEq70, "A_hat");
  require_finite_entries<HedgeInputError>(B_hat, kEq70, "B_hat");
  require_finite_entries<HedgeInputError>(u2_hat, kEq70, "u2_hat");
  return F_hat + G_hat * A_hat + G_hat * (B_hat * u2_hat);
}

// eq69: nu_h = nu - nu_hat.
// [impl->req~eq69~1]
Eigen::Vector3d hedge_signal(const Eigen::Vector3d& nu, const Eigen::Vector3d& nu_hat) {
  require_finite_entries<HedgeInputError>(nu, "hedge (req~eq69~1)", "nu");
  require_finite_entries<HedgeInputError>(nu_hat, "hedge (req~eq69~1)", "nu_hat");
  return nu - nu_hat;
}

}  // namespace andi::flightcontrol
