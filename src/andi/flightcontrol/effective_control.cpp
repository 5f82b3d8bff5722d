#include "andi/flightcontrol/effective_control.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/core/require.hpp"

namespace andi::flightcontrol {
namespace {

std::string rows_of(const Eigen::Matrix3d& M) {
  std::ostringstream os;
  os.precision(17);
  const Eigen::IOFormat format(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
  os << M.format(format);
  return os.str();
}

// Every input of eq68 finite, each named in the error.
void require_finite_frame(const char* context, const Eigen::Vector3d& nu, const Eigen::Vector3d& F_hat,
                          const Eigen::Matrix3d& G_hat, const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                          const AllocationMatrix& T_a) {
  require_finite_entries<InversionInputError>(nu, context, "nu");
  require_finite_entries<InversionInputError>(F_hat, context, "F_hat");
  require_finite_entries<InversionInputError>(G_hat, context, "G_hat");
  require_finite_entries<InversionInputError>(A_hat, context, "A_hat");
  require_finite_entries<InversionInputError>(B_hat, context, "B_hat");
  require_finite_entries<InversionInputError>(T_a, context, "T_a");
}

}  // namespace

namespace detail {

Eigen::PartialPivLU<Eigen::Matrix3d> checked_factorization(const Eigen::Matrix3d& M, const char* context,
                                                           const char* name) {
  const double rcond = reciprocal_condition_number(M);
  if (!std::isgreaterequal(rcond, min_reciprocal_condition)) {
    std::ostringstream os;
    os.precision(17);
    os << context << ": " << name << " = " << rows_of(M) << " has reciprocal condition number (1-norm) " << rcond
       << ", below the threshold " << min_reciprocal_condition << " of dsn~eq68-invertibility~1";
    throw SingularInversionError(os.str());
  }
  return Eigen::PartialPivLU<Eigen::Matrix3d>(M);
}

void require_effectiveness_signs(const Eigen::Matrix3d& BT_a, const char* context) {
  static constexpr const char* axis_names[3] = {"roll", "pitch", "yaw"};
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (BT_a(i, i) * axis_effectiveness_signs[i] > 0.0) continue;
    std::ostringstream os;
    os.precision(17);
    os << context << ": the " << axis_names[i] << " control effectiveness (B_hat T_a)(" << i << ", " << i
       << ") = " << BT_a(i, i) << " rad/s^2 per rad must be " << (axis_effectiveness_signs[i] > 0 ? "> 0" : "< 0")
       << " (dsn~eq68-invertibility~1, signs of dsn~eq62-effector-signs~1)";
    throw SingularInversionError(os.str());
  }
}

}  // namespace detail

// [impl->dsn~eq68-invertibility~1]
double reciprocal_condition_number(const Eigen::Matrix3d& M) {
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(M);
  if (lu.determinant() == 0.0) return 0.0;
  const Eigen::Matrix3d inverse = lu.inverse();
  if (!all_finite(inverse)) return 0.0;
  const auto norm1 = [](const Eigen::Matrix3d& A) { return A.cwiseAbs().colwise().sum().maxCoeff(); };
  const double product = norm1(M) * norm1(inverse);
  return std::isfinite(product) ? 1.0 / product : 0.0;
}

// [impl->req~eq68~1]
// [impl->dsn~eq68-invertibility~1]
Eigen::Vector3d effective_control(const Eigen::Vector3d& nu, const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                  const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                  const AllocationMatrix& T_a) {
  const char* context = "effective control (req~eq68~1)";
  require_finite_frame(context, nu, F_hat, G_hat, A_hat, B_hat, T_a);
  const Eigen::Matrix3d BT_a = B_hat * T_a;
  detail::require_effectiveness_signs(BT_a, context);
  const Eigen::Matrix3d GBT_a = G_hat * BT_a;
  return detail::checked_factorization(GBT_a, context, "G_hat B_hat T_a").solve(nu - (F_hat + G_hat * A_hat));
}

// [impl->dsn~eq68-unusable-axis~1]
HeldAxisControl effective_control_holding_unusable_axes(const Eigen::Vector3d& nu, const Eigen::Vector3d& F_hat,
                                                        const Eigen::Matrix3d& G_hat, const Eigen::Vector3d& A_hat,
                                                        const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a,
                                                        const Eigen::Vector3d& u_e_previous) {
  const char* context = "effective control with unusable axes held (dsn~eq68-unusable-axis~1)";
  require_finite_frame(context, nu, F_hat, G_hat, A_hat, B_hat, T_a);
  require_finite_entries<InversionInputError>(u_e_previous, context, "u_e_previous");
  const Eigen::Matrix3d BT_a = B_hat * T_a;
  const Eigen::Matrix3d M = G_hat * BT_a;
  const double floor = min_reciprocal_condition * M.cwiseAbs().colwise().sum().maxCoeff();
  HeldAxisControl out;
  out.u_e = u_e_previous;
  std::array<Eigen::Index, 3> usable{};
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < 3; ++i) {
    const bool ok = BT_a(i, i) * axis_effectiveness_signs[i] > 0.0 && std::abs(BT_a(i, i)) >= floor;
    out.held[static_cast<std::size_t>(i)] = !ok;
    if (ok) usable[static_cast<std::size_t>(n++)] = i;
  }
  if (n == 0) return out;
  // The usable rows and columns, the held axes' contribution moved to the right side.
  const Eigen::Vector3d rhs_full = nu - (F_hat + G_hat * A_hat) - M * u_e_previous;
  Eigen::MatrixXd reduced(n, n);
  Eigen::VectorXd rhs(n), scale(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const Eigen::Index i = usable[static_cast<std::size_t>(a)];
    rhs(a) = rhs_full(i);
    scale(a) = 1.0 / std::abs(BT_a(i, i));
    for (Eigen::Index b = 0; b < n; ++b) reduced(a, b) = M(i, usable[static_cast<std::size_t>(b)]);
  }
  // The reduced system in increments over the previous frame, its columns scaled to unit
  // effectiveness (u_e's entries are deflections of different effectors).
  const Eigen::MatrixXd scaled = reduced * scale.asDiagonal();
  const Eigen::MatrixXd inverse = scaled.inverse();
  const double rcond =
      1.0 / (scaled.cwiseAbs().colwise().sum().maxCoeff() * inverse.cwiseAbs().colwise().sum().maxCoeff());
  if (!std::isgreaterequal(rcond, min_reciprocal_condition)) {
    out.held = {true, true, true};
    return out;
  }
  const Eigen::VectorXd step = scale.asDiagonal() * Eigen::PartialPivLU<Eigen::MatrixXd>(scaled).solve(rhs);
  for (Eigen::Index a = 0; a < n; ++a) out.u_e(usable[static_cast<std::size_t>(a)]) += step(a);
  return out;
}

}  // namespace andi::flightcontrol
