#include "andi/aircraft/f15_truth_aero.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/core/require.hpp"

namespace andi::aircraft::f15 {
namespace {

// The check on every evaluation (andi::require_finite formats only when it fails).
inline void require_finite_truth_input(double value, const char* name, const char* item) {
  andi::require_finite<TruthModelError>(value, "F-15 truth", item, name);
}

void require_window(const DampingModification& m) {
  require_finite_truth_input(m.onset_rad, "damping onset alpha [rad]", "dsn~fig4-damping-modification~1");
  require_finite_truth_input(m.full_rad, "damping full alpha [rad]", "dsn~fig4-damping-modification~1");
  require_finite_truth_input(m.delta_clp, "delta Cl_p", "dsn~fig4-damping-modification~1");
  require_finite_truth_input(m.delta_cnr, "delta Cn_r", "dsn~fig4-damping-modification~1");
  if (!std::isgreater(m.full_rad, m.onset_rad)) {
    std::ostringstream os;
    os.precision(17);
    os << "F-15 truth (dsn~fig4-damping-modification~1): the full-effect alpha " << m.full_rad
       << " rad must exceed the onset alpha " << m.onset_rad << " rad";
    throw TruthModelError(os.str());
  }
}

}  // namespace

// [impl->req~eq48~1]
// [impl->dsn~eq48-units~1]
UnsteadyPitchCoefficients unsteady_pitch_coefficients(double density_kg_m3, double airspeed_m_s, double iyy_kg_m2) {
  require_positive<TruthModelError>(density_kg_m3, "F-15 truth (req~eq48~1)", "air density rho [kg/m^3]");
  require_positive<TruthModelError>(airspeed_m_s, "F-15 truth (req~eq48~1)", "true airspeed V [m/s]");
  require_positive<TruthModelError>(iyy_kg_m2, "F-15 truth (req~eq48~1)", "pitch inertia Iyy [kg m^2]");
  UnsteadyPitchCoefficients k;
  k.scale_per_s2 =
      density_kg_m3 * airspeed_m_s * airspeed_m_s * wing_area_m2 * mean_aerodynamic_chord_m / (2.0 * iyy_kg_m2);
  k.B_per_s3 = k.scale_per_s2 * unsteady_a * unsteady_b1_per_s;
  k.C_per_s2 = k.scale_per_s2 * unsteady_c;
  return k;
}

// [impl->req~eq47~1]
// [impl->dsn~eq48-units~1]
Eq47Matrices eq47_matrices(const Eq47Model& m) {
  Eq47Matrices out;
  out.A << m.Z_alpha_per_s, m.Z_q, 0.0,     //
      m.C_per_s2, m.M_q_per_s, m.B_per_s3,  //
      1.0, 0.0, -m.b1_per_s;
  out.b << m.Z_delta_per_s, m.M_delta_per_s2, 0.0;
  return out;
}

// [impl->req~eq47~1]
Eigen::Vector3d eq47_derivative(const Eq47Model& model, const Eigen::Vector3d& x, double delta) {
  const Eq47Matrices m = eq47_matrices(model);
  return m.A * x + m.b * delta;
}

// [impl->req~eq47~1]
// [impl->dsn~eq47-unsteady-in-6dof~1]
double unsteady_pitch_moment_coefficient(double alpha_rad, double x_alpha_rad_s) {
  return unsteady_c * alpha_rad + unsteady_a * unsteady_b1_per_s * x_alpha_rad_s;
}

// [impl->req~eq47~1]
// [impl->dsn~eq47-unsteady-in-6dof~1]
double lag_state_rate(double alpha_rad, double x_alpha_rad_s) { return alpha_rad - unsteady_b1_per_s * x_alpha_rad_s; }

// [impl->dsn~eq47-unsteady-in-6dof~1]
double lag_state_equilibrium(double alpha_rad) { return alpha_rad / unsteady_b1_per_s; }

// [impl->req~fig4~1]
// [impl->dsn~fig4-damping-modification~1]
double damping_window(double alpha_rad, const DampingModification& m) {
  require_window(m);
  require_finite_truth_input(alpha_rad, "alpha [rad]", "dsn~fig4-damping-modification~1");
  const double t = std::clamp((alpha_rad - m.onset_rad) / (m.full_rad - m.onset_rad), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// [impl->req~fig4~1]
// [impl->dsn~fig4-clp-reading~1]
// [impl->dsn~fig4-damping-modification~1]
double truth_roll_damping(double alpha_rad, const DampingModification& m) {
  const double clamped = std::clamp(alpha_rad, alpha_validity.low_rad, alpha_validity.high_rad);
  return cmlp(clamped) + m.delta_clp * damping_window(alpha_rad, m);
}

// [impl->req~fig4~1]
// [impl->dsn~fig4-damping-modification~1]
double truth_yaw_damping(double alpha_rad, const DampingModification& m) {
  const double clamped = std::clamp(alpha_rad, alpha_validity.low_rad, alpha_validity.high_rad);
  return cmnr(clamped) + m.delta_cnr * damping_window(alpha_rad, m);
}

// [impl->req~truth-loads~1]
// [impl->dsn~eq47-unsteady-in-6dof~1]
// [impl->dsn~eq47-rss~1]
// [impl->dsn~fig4-damping-modification~1]
TruthAeroLoads truth_aero_loads(const AirData& air, const Surfaces& surfaces, const MomentReferenceOffset& offset,
                                double x_alpha_rad_s, const TruthAeroOptions& options) {
  require_finite_truth_input(x_alpha_rad_s, "lag state x_alpha [rad s]", "dsn~eq47-unsteady-in-6dof~1");
  TruthAeroLoads out;
  out.baseline = aero_loads(air, surfaces, offset);
  out.force_N = out.baseline.force_N;
  out.moment_Nm = out.baseline.moment_Nm;
  const double qS = out.baseline.dynamic_pressure_Pa * wing_area_m2;
  if (options.unsteady_pitch) {
    out.unsteady_pitch_moment_Nm =
        qS * mean_aerodynamic_chord_m * unsteady_pitch_moment_coefficient(air.alpha_rad, x_alpha_rad_s);
    out.moment_Nm(1) += out.unsteady_pitch_moment_Nm;
  }
  if (options.damping_modification) {
    const double w = damping_window(air.alpha_rad, options.damping);
    if (w > 0.0) {
      const NondimensionalRates& rates = out.baseline.evaluation.evaluated_at.rates;
      out.damping_roll_moment_Nm = qS * wing_span_m * options.damping.delta_clp * w * rates.pb;
      out.damping_yaw_moment_Nm = qS * wing_span_m * options.damping.delta_cnr * w * rates.rb;
      out.moment_Nm(0) += out.damping_roll_moment_Nm;
      out.moment_Nm(2) += out.damping_yaw_moment_Nm;
    }
  }
  return out;
}

}  // namespace andi::aircraft::f15
