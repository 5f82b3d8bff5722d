#pragma once
// The aerodynamic forces and moments of the public F-15B model (source sections 2.2-2.4, see
// spec/aircraft.md; req~aero-buildup~1, req~aero-cg-transfer~1) with an SI interface: angles in
// rad, rates in rad/s, airspeed in m/s, density in kg/m^3, forces in N, moments in N m
// (dsn~aero-units~1). The arguments of the
// coefficient fits are clamped to their validity domain and every clamping is reported
// (req~aero-validity~1); the coefficients themselves are in f15_aero_coefficients.hpp.
#include <Eigen/Dense>

#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"

namespace andi::aircraft::f15 {

// A non-finite input, or a non-positive airspeed or density (named, with its value).
class AeroInputError : public Error {
 public:
  using Error::Error;
};

// The model's four surfaces, rad, with the model source's positive senses (source section 1.3).
struct Surfaces {
  double stabilator_rad = 0.0;         // delta_s, symmetric stabilator, trailing edge down
  double differential_tail_rad = 0.0;  // delta_dt, the model's own differential-stabilator input,
                                       // positive right wing down (dsn~aero-differential-tail~1)
  double aileron_rad = 0.0;            // delta_a, positive right wing down
  double rudder_rad = 0.0;             // delta_r, trailing edge left (+side force, nose left)
};

// pb = p b/(2V), qb = q c/(2V), rb = r b/(2V) with the true airspeed V.
struct NondimensionalRates {
  double pb = 0.0;
  double qb = 0.0;
  double rb = 0.0;
};
NondimensionalRates nondimensional_rates(double p_rad_s, double q_rad_s, double r_rad_s, double airspeed_m_s);

// The arguments of the coefficient sums of source section 2.2.
struct AeroAngles {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;  // positive: relative wind from the right
  Surfaces surfaces;
  NondimensionalRates rates;
};

// Coefficients about the moment reference point (25.65 % MAC unless transferred):
// lift CFZ and drag CFX in stability axes, body-axis forces CX (forward), CY (right), CZ
// (down), body-axis moments CML (roll, right wing down), CMM (pitch, nose up), CMN (yaw,
// nose right).
struct AeroCoefficients {
  double CFZ = 0.0;
  double CFX = 0.0;
  double CX = 0.0;
  double CY = 0.0;
  double CZ = 0.0;
  double CML = 0.0;
  double CMM = 0.0;
  double CMN = 0.0;
};

// The validity domain of the fits (dsn~aero-clamping~1), closed intervals in rad.
struct ValidityRange {
  double low_rad = 0.0;
  double high_rad = 0.0;
};
inline constexpr ValidityRange alpha_validity{units::rad_from_deg(-10.0), units::rad_from_deg(60.0)};
inline constexpr ValidityRange beta_validity{units::rad_from_deg(-20.0), units::rad_from_deg(20.0)};
inline constexpr ValidityRange stabilator_validity{units::rad_from_deg(-30.0), units::rad_from_deg(30.0)};
inline constexpr ValidityRange rudder_validity{units::rad_from_deg(-30.0), units::rad_from_deg(30.0)};

// Which arguments were outside their validity range and were clamped to it.
struct ValidityExcursions {
  bool alpha = false;
  bool beta = false;
  bool stabilator = false;
  bool rudder = false;
  int count() const { return int{alpha} + int{beta} + int{stabilator} + int{rudder}; }
  bool any() const { return count() > 0; }
};

// A run's count of excursions: add() every evaluation's report.
struct ExcursionTally {
  long long evaluations = 0;
  long long evaluations_with_excursion = 0;
  long long alpha = 0;
  long long beta = 0;
  long long stabilator = 0;
  long long rudder = 0;
  void add(const ValidityExcursions& e);
};

struct AeroEvaluation {
  AeroCoefficients coefficients;
  ValidityExcursions excursions;
  AeroAngles evaluated_at;  // the arguments after clamping (what the fits saw)
};

// Source sections 2.2 and 2.3: the coefficient sums at the clamped arguments, rotated to body axes
// with the true angle of attack.
AeroEvaluation aero_coefficients(const AeroAngles& x);

// Source section 2.4: the offset of the moment reference point from the CG, body axes, m:
// dx = x_ref - x_cg (positive when the reference is ahead of the CG), dz = z_ref - z_cg.
struct MomentReferenceOffset {
  double dx_m = 0.0;
  double dz_m = 0.0;
};
// The offset for a CG at a fraction of the MAC (0.2565 gives zero dx), on the reference's
// waterline unless dz_m is given.
MomentReferenceOffset moment_reference_offset_for_cg(double cg_mac_fraction, double dz_m = 0.0);
// CMM_cg = CMM - (dx/c) CZ + (dz/c) CX, CMN_cg = CMN + (dx/b) CY, CML_cg = CML - (dz/b) CY.
AeroCoefficients transfer_moment_reference(const AeroCoefficients& c, const MomentReferenceOffset& offset);

// The air-relative state the loads need.
struct AirData {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double p_rad_s = 0.0;
  double q_rad_s = 0.0;
  double r_rad_s = 0.0;
  double airspeed_m_s = 0.0;  // true airspeed, > 0
  double density_kg_m3 = 0.0;
};

struct AeroLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // body axes: X forward, Y right, Z down
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();  // body axes, about the CG: L, M, N
  double dynamic_pressure_Pa = 0.0;
  AeroEvaluation evaluation;  // coefficients with the moments about the CG
};

// Source section 2.3 in SI: X, Y, Z = qbar S (CX, CY, CZ); L, N = qbar S b (CML, CMN); M = qbar S c CMM,
// qbar = rho V^2 / 2, moments transferred to the CG by source section 2.4.
AeroLoads aero_loads(const AirData& air, const Surfaces& surfaces, const MomentReferenceOffset& offset = {});

}  // namespace andi::aircraft::f15
