#pragma once
// Computation of the effective control, Section V.C.4: eq68, the composition of the stage-1
// inversion (eq67) and the stage-2 inversion with allocation (eq66) in one solve, with the
// invertibility check of dsn~eq68-invertibility~1, and the form the controller flies,
// effective_control_holding_unusable_axes (dsn~eq68-unusable-axis~1). The two stages one by one
// and fig5 as one chain are paper_form::stage1_acceleration_commands,
// paper_form::stage2_effective_control and paper_form::invert_and_allocate (paper_forms.hpp).
// Every function works on the onboard model's plain values of the frame: F_hat (3, rad/s^2),
// G_hat (3x3, dimensionless), A_hat (3, rad/s^2), B_hat (3x8, rad/s^2 per rad), and T_a (eq64).
#include <array>

#include <Eigen/Dense>

#include "andi/core/error.hpp"
#include "andi/flightcontrol/effector_vector.hpp"
#include "andi/flightcontrol/stage_inversion.hpp"

namespace andi::flightcontrol {

// A non-finite model value or demand (named, with its value).
class InversionInputError : public Error {
 public:
  using Error::Error;
};

// A matrix that dsn~eq68-invertibility~1 refuses (reciprocal condition number below the threshold,
// or a diagonal entry of B_hat T_a without the sign of axis_effectiveness_signs) raises the
// SingularInversionError of stage_inversion.hpp, naming the item, the matrix and the offending
// values; the caller adds the time of the frame.

// dsn~eq68-invertibility~1: the smallest accepted reciprocal condition number (1-norm).
inline constexpr double min_reciprocal_condition = 1e-3;

// 1 / (||M||_1 ||M^-1||_1), computed from the exact 3x3 inverse; 0 for a singular matrix.
double reciprocal_condition_number(const Eigen::Matrix3d& M);

namespace detail {
// The checks shared by eq68 and the paper's stage-by-stage forms (paper_forms.cpp).
// The LU factorization of M after the reciprocal-condition check of dsn~eq68-invertibility~1;
// SingularInversionError naming `context`, `name` and M otherwise.
Eigen::PartialPivLU<Eigen::Matrix3d> checked_factorization(const Eigen::Matrix3d& M, const char* context,
                                                           const char* name);
// dsn~eq68-invertibility~1: each axis's control effectiveness (diagonal of B_hat T_a) has the
// sign of dsn~eq62-effector-signs~1; SingularInversionError otherwise.
void require_effectiveness_signs(const Eigen::Matrix3d& BT_a, const char* context);
}  // namespace detail

// eq68: u_e = (G_hat B_hat T_a)^-1 [nu - (F_hat + G_hat A_hat)], rad, one 3x3 solve after the
// check of dsn~eq68-invertibility~1.
// The controller flies effective_control_holding_unusable_axes below, which gives this u_e when
// no axis is held; this literal form serves the oracle (`andi eval eq68`) and paper_form::invert_and_allocate.
Eigen::Vector3d effective_control(const Eigen::Vector3d& pseudocontrol, const Eigen::Vector3d& F_hat,
                                  const Eigen::Matrix3d& G_hat, const Eigen::Vector3d& A_hat,
                                  const EffectivenessMatrix& B_hat, const AllocationMatrix& T_a);

// dsn~eq68-unusable-axis~1: eq68 in the closed loop. An axis whose control effectiveness (the
// diagonal of B_hat T_a) has the wrong sign or is below min_reciprocal_condition times the
// 1-norm of G_hat B_hat T_a is unusable: its effective control is held at the previous frame's
// value and its row of eq68 is dropped; the usable axes solve their rows with the held ones
// moved to the right side, if the reduced matrix with its columns scaled to unit diagonal
// passes the reciprocal-condition threshold; otherwise every axis is held. The axes that could
// not deliver their pseudocontrol show up in the hedge (eq69, first form).
struct HeldAxisControl {
  Eigen::Vector3d u_e = Eigen::Vector3d::Zero();
  std::array<bool, 3> held{};  // roll, pitch, yaw
};
HeldAxisControl effective_control_holding_unusable_axes(const Eigen::Vector3d& pseudocontrol,
                                                        const Eigen::Vector3d& F_hat, const Eigen::Matrix3d& G_hat,
                                                        const Eigen::Vector3d& A_hat, const EffectivenessMatrix& B_hat,
                                                        const AllocationMatrix& T_a,
                                                        const Eigen::Vector3d& u_e_previous);

}  // namespace andi::flightcontrol
