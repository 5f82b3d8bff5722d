#pragma once
// What the truth adds to the public F-15B aerodynamics (req~truth-loads~1), and only the truth:
// the hypothetical unsteady pitch term of eq47-eq48 with its lag state x_alpha
// (dsn~eq47-unsteady-in-6dof~1, dsn~eq48-units~1), the unstable high-alpha roll and yaw damping
// of Fig. 4 (dsn~fig4-damping-modification~1), and the loads with the moments about the CG of
// dsn~eq47-rss~1 (whose value, a fact both sides know, is in f15_weight_and_balance.hpp). A
// truth header: src/andi/flightcontrol/ cannot include it (dsn~truth-model-wall~1,
// truth_side.hpp).
#include <Eigen/Dense>

#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/truth_side.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"

namespace andi::aircraft::f15 {

// A non-finite or out-of-range argument of the truth terms (named, with its value).
class TruthModelError : public Error {
 public:
  using Error::Error;
};

// eq48: a and c per rad of alpha, b1 in 1/s (dsn~eq48-units~1).
inline constexpr double unsteady_a = 0.25;
inline constexpr double unsteady_c = -0.23;
inline constexpr double unsteady_b1_per_s = 1.0;

// eq48: scale = rho V^2 S c / (2 Iyy) (1/s^2), B = scale a b1 (1/s^3), C = scale c (1/s^2).
struct UnsteadyPitchCoefficients {
  double scale_per_s2 = 0.0;
  double B_per_s3 = 0.0;
  double C_per_s2 = 0.0;
};
UnsteadyPitchCoefficients unsteady_pitch_coefficients(double density_kg_m3, double airspeed_m_s, double iyy_kg_m2);

// eq47 as printed: the linear three-state model x = [alpha, q, x_alpha] with input delta,
//   A = [[Z_alpha, Z_q, 0], [C, M_q, B], [1, 0, -b1]],  b = [Z_delta, M_delta, 0].
// Under dsn~eq47-unsteady-in-6dof~1 our 6-DOF truth linearises to this form with C replaced by
// M_alpha + C (its baseline static stiffness plus eq48's C).
struct Eq47Model {
  double Z_alpha_per_s = 0.0;
  double Z_q = 0.0;
  double M_q_per_s = 0.0;
  double Z_delta_per_s = 0.0;
  double M_delta_per_s2 = 0.0;
  double B_per_s3 = 0.0;
  double C_per_s2 = 0.0;
  double b1_per_s = unsteady_b1_per_s;
};
struct Eq47Matrices {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};
Eq47Matrices eq47_matrices(const Eq47Model& model);
// x_dot = A x + b delta.
Eigen::Vector3d eq47_derivative(const Eq47Model& model, const Eigen::Vector3d& x, double delta);

// dsn~eq47-unsteady-in-6dof~1: the truth's pitching-moment coefficient increment about the CG,
// c alpha + a b1 x_alpha (alpha in rad, x_alpha in rad s), and the lag state's rate and rest value.
double unsteady_pitch_moment_coefficient(double alpha_rad, double x_alpha_rad_s);
double lag_state_rate(double alpha_rad, double x_alpha_rad_s);  // alpha - b1 x_alpha
double lag_state_equilibrium(double alpha_rad);                 // alpha / b1

// dsn~fig4-damping-modification~1: Cl_p,truth = CMLP + dClp w(alpha), Cn_r,truth = CMNR + dCnr w(alpha),
// w a C1 smoothstep from 0 at the onset to 1 at full.
struct DampingModification {
  double onset_rad = units::rad_from_deg(20.0);
  double full_rad = units::rad_from_deg(30.0);
  double delta_clp = 0.35;  // per unit pb = p b / (2V)
  double delta_cnr = 0.15;  // per unit rb = r b / (2V)
};
double damping_window(double alpha_rad, const DampingModification& m = {});
// The roll and yaw damping coefficients the truth flies: the baseline CMLP, CMNR at the alpha
// clamped to the validity domain (req~aero-validity~1) plus the increment at the true alpha.
double truth_roll_damping(double alpha_rad, const DampingModification& m = {});
double truth_yaw_damping(double alpha_rad, const DampingModification& m = {});

struct TruthAeroOptions {
  bool unsteady_pitch = true;        // eq47-eq48
  bool damping_modification = true;  // Fig. 4
  DampingModification damping;
};

struct TruthAeroLoads {
  AeroLoads baseline;                                   // the public model, moments about the CG
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // body axes
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // body axes, about the CG, with the increments
  double unsteady_pitch_moment_Nm = 0.0;
  double damping_roll_moment_Nm = 0.0;
  double damping_yaw_moment_Nm = 0.0;
};

// The truth's aerodynamic loads: aero_loads() about the CG plus qbar S c (c alpha + a b1 x_alpha)
// in pitch and qbar S b dClp w pb, qbar S b dCnr w rb in roll and yaw (true alpha).
TruthAeroLoads truth_aero_loads(const AirData& air, const Surfaces& surfaces, const MomentReferenceOffset& offset,
                                double x_alpha_rad_s, const TruthAeroOptions& options = {});

}  // namespace andi::aircraft::f15
