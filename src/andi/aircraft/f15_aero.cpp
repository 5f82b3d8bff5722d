#include "andi/aircraft/f15_aero.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/core/require.hpp"

namespace andi::aircraft::f15 {
namespace {

// Source section 2.2: rudder flexibility factors (side force, roll, yaw), differential-tail
// flexibility factors, and the speedbrake rudder-power multiplier of the clean aircraft.
constexpr double DRFLX5 = 0.89;
constexpr double DRFLX1 = 0.85;
constexpr double DRFLX3 = 0.89;
constexpr double DTFLX5 = 0.975;
constexpr double DTFLX1 = 0.975;
constexpr double DTFLX3 = 0.975;
constexpr double EPA43 = 1.0;

// The check on every evaluation (andi::require_finite formats only when it fails).
inline void require_finite_aero_input(double value, const char* name, const char* item) {
  andi::require_finite<AeroInputError>(value, "F-15 aerodynamics", item, name);
}

// Clamps value into range and records whether it had to.
double clamp_to(double value, const ValidityRange& range, bool& excursion) {
  excursion = value < range.low_rad || value > range.high_rad;
  return std::clamp(value, range.low_rad, range.high_rad);
}

// Source section 2.2 at arguments inside the validity domain: the stability-axis lift and drag and
// the body-axis side force and moments, in the model source's units (per-degree derivatives
// times surface angles and beta in deg, converted here through units.hpp only).
// [impl->req~aero-buildup~1]
// [impl->dsn~aero-units~1]
// [impl->dsn~aero-differential-tail~1]
// [impl->dsn~aero-scope~1]
AeroCoefficients coefficient_sums(const AeroAngles& x) {
  const double R = x.alpha_rad;
  const double B = std::abs(x.beta_rad);
  const double Bs = x.beta_rad;
  const double D = x.surfaces.stabilator_rad;
  const double U = std::abs(x.surfaces.rudder_rad);
  const double beta_deg = units::deg_from_rad(x.beta_rad);
  const double da_deg = units::deg_from_rad(x.surfaces.aileron_rad);
  const double ddt_deg = units::deg_from_rad(x.surfaces.differential_tail_rad);
  const double dr_deg = units::deg_from_rad(x.surfaces.rudder_rad);
  const double A = std::abs(da_deg);
  const NondimensionalRates& w = x.rates;

  AeroCoefficients c;
  c.CFZ = cfzb(R, D);
  c.CFX = cfxb(R, D);
  c.CY = cfy1(R, B, D) * epa02l(beta_deg) + cydad(R) * da_deg + cydrd(R, U) * dr_deg * DRFLX5 * EPA43 +
         cydtd(R, D) * DTFLX5 * ddt_deg + cfyp(R) * w.pb + cfyr(R) * w.rb + cyrb(R, Bs);
  c.CML = cml1(R, B) * epa02s(beta_deg) + cldad(R, D) * da_deg + cldrd(R, U) * dr_deg * DRFLX1 * EPA43 +
          cldtd(R, D) * DTFLX1 * ddt_deg + cmlp(R) * w.pb + cmlr(R) * w.rb + dclb(R) * beta_deg;
  c.CMM = cmm1(R, D) + cmmq(R) * w.qb;
  c.CMN = cmn1(R, B, D) * epa02s(beta_deg) + cndad(R, A) * da_deg + cndrd(R, Bs, U, D) * dr_deg * DRFLX3 * EPA43 +
          cndtd(R, D) * DTFLX3 * ddt_deg + cmnp(R) * w.pb + cmnr(R) * w.rb + dcnb_per_deg * beta_deg + cnrb(R, Bs);
  return c;
}

}  // namespace

// [impl->req~aero-buildup~1]
// [impl->dsn~aero-units~1]
NondimensionalRates nondimensional_rates(double p_rad_s, double q_rad_s, double r_rad_s, double airspeed_m_s) {
  require_finite_aero_input(p_rad_s, "p [rad/s]", "req~aero-buildup~1");
  require_finite_aero_input(q_rad_s, "q [rad/s]", "req~aero-buildup~1");
  require_finite_aero_input(r_rad_s, "r [rad/s]", "req~aero-buildup~1");
  require_positive<AeroInputError>(airspeed_m_s, "F-15 aerodynamics (req~aero-buildup~1)", "true airspeed V", "m/s");
  const double two_v = 2.0 * airspeed_m_s;
  return {p_rad_s * wing_span_m / two_v, q_rad_s * mean_aerodynamic_chord_m / two_v, r_rad_s * wing_span_m / two_v};
}

// [impl->req~aero-validity~1]
// [impl->dsn~aero-clamping~1]
void ExcursionTally::add(const ValidityExcursions& e) {
  ++evaluations;
  if (e.any()) ++evaluations_with_excursion;
  alpha += e.alpha ? 1 : 0;
  beta += e.beta ? 1 : 0;
  stabilator += e.stabilator ? 1 : 0;
  rudder += e.rudder ? 1 : 0;
}

// [impl->req~aero-buildup~1]
// [impl->req~aero-validity~1]
// [impl->dsn~aero-clamping~1]
// [impl->dsn~aero-stability-axes~1]
AeroEvaluation aero_coefficients(const AeroAngles& x) {
  constexpr const char* item = "req~aero-buildup~1";
  require_finite_aero_input(x.alpha_rad, "alpha [rad]", item);
  require_finite_aero_input(x.beta_rad, "beta [rad]", item);
  require_finite_aero_input(x.surfaces.stabilator_rad, "stabilator [rad]", item);
  require_finite_aero_input(x.surfaces.differential_tail_rad, "differential tail [rad]", item);
  require_finite_aero_input(x.surfaces.aileron_rad, "aileron [rad]", item);
  require_finite_aero_input(x.surfaces.rudder_rad, "rudder [rad]", item);
  require_finite_aero_input(x.rates.pb, "pb", item);
  require_finite_aero_input(x.rates.qb, "qb", item);
  require_finite_aero_input(x.rates.rb, "rb", item);

  AeroEvaluation out;
  out.evaluated_at = x;
  AeroAngles& at = out.evaluated_at;
  at.alpha_rad = clamp_to(x.alpha_rad, alpha_validity, out.excursions.alpha);
  at.beta_rad = clamp_to(x.beta_rad, beta_validity, out.excursions.beta);
  at.surfaces.stabilator_rad = clamp_to(x.surfaces.stabilator_rad, stabilator_validity, out.excursions.stabilator);
  at.surfaces.rudder_rad = clamp_to(x.surfaces.rudder_rad, rudder_validity, out.excursions.rudder);

  out.coefficients = coefficient_sums(at);
  // Source section 2.3: stability axes to body axes, a rotation about y by the true alpha.
  AeroCoefficients& c = out.coefficients;
  const double sa = std::sin(x.alpha_rad);
  const double ca = std::cos(x.alpha_rad);
  c.CX = c.CFZ * sa - c.CFX * ca;
  c.CZ = -(c.CFZ * ca + c.CFX * sa);
  return out;
}

// [impl->req~aero-cg-transfer~1]
MomentReferenceOffset moment_reference_offset_for_cg(double cg_mac_fraction, double dz_m) {
  require_finite_aero_input(cg_mac_fraction, "CG [fraction of MAC]", "req~aero-cg-transfer~1");
  require_finite_aero_input(dz_m, "dz [m]", "req~aero-cg-transfer~1");
  // Fuselage stations grow aft: x_ref - x_cg = FS_cg - FS_ref.
  return {station_from_mac_fraction_m(cg_mac_fraction) - moment_reference_station_m, dz_m};
}

// [impl->req~aero-cg-transfer~1]
AeroCoefficients transfer_moment_reference(const AeroCoefficients& c, const MomentReferenceOffset& offset) {
  AeroCoefficients out = c;
  out.CMM = c.CMM - (offset.dx_m / mean_aerodynamic_chord_m) * c.CZ + (offset.dz_m / mean_aerodynamic_chord_m) * c.CX;
  out.CMN = c.CMN + (offset.dx_m / wing_span_m) * c.CY;
  out.CML = c.CML - (offset.dz_m / wing_span_m) * c.CY;
  return out;
}

// [impl->req~aero-buildup~1]
// [impl->req~aero-cg-transfer~1]
// [impl->dsn~aero-units~1]
AeroLoads aero_loads(const AirData& air, const Surfaces& surfaces, const MomentReferenceOffset& offset) {
  require_positive<AeroInputError>(air.density_kg_m3, "F-15 aerodynamics (req~aero-buildup~1)", "air density rho",
                                   "kg/m^3");
  require_finite_aero_input(offset.dx_m, "moment reference offset dx [m]", "req~aero-cg-transfer~1");
  require_finite_aero_input(offset.dz_m, "moment reference offset dz [m]", "req~aero-cg-transfer~1");
  AeroAngles x;
  x.alpha_rad = air.alpha_rad;
  x.beta_rad = air.beta_rad;
  x.surfaces = surfaces;
  x.rates = nondimensional_rates(air.p_rad_s, air.q_rad_s, air.r_rad_s, air.airspeed_m_s);

  AeroLoads out;
  out.evaluation = aero_coefficients(x);
  out.evaluation.coefficients = transfer_moment_reference(out.evaluation.coefficients, offset);
  const AeroCoefficients& c = out.evaluation.coefficients;
  out.dynamic_pressure_Pa = 0.5 * air.density_kg_m3 * air.airspeed_m_s * air.airspeed_m_s;
  const double qS = out.dynamic_pressure_Pa * wing_area_m2;
  out.force_N = Eigen::Vector3d(qS * c.CX, qS * c.CY, qS * c.CZ);
  out.moment_Nm =
      Eigen::Vector3d(qS * wing_span_m * c.CML, qS * mean_aerodynamic_chord_m * c.CMM, qS * wing_span_m * c.CMN);
  return out;
}

}  // namespace andi::aircraft::f15
