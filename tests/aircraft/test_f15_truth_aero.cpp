#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_truth_aero.hpp"
#include "andi/aircraft/units.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::deg_from_rad;
using units::rad_from_deg;

namespace {

double cm_at_cg(double alpha_deg, double stabilator_deg, double cg_mac_fraction) {
  AeroAngles x;
  x.alpha_rad = rad_from_deg(alpha_deg);
  x.surfaces.stabilator_rad = rad_from_deg(stabilator_deg);
  return transfer_moment_reference(aero_coefficients(x).coefficients, moment_reference_offset_for_cg(cg_mac_fraction))
      .CMM;
}

}  // namespace

// [utest->req~eq48~1]
// [utest->dsn~eq48-units~1]
TEST_CASE("Unsteady term: eq48's B and C at Mach 0.32, 5000 m with the plant's pitch inertia", "[aircraft][eq48]") {
  CHECK(unsteady_a == 0.25);
  CHECK(unsteady_c == -0.23);
  CHECK(unsteady_b1_per_s == 1.0);
  const AtmosphereState atm = atmosphere_at_geometric_altitude(5000.0);
  const double V = 0.32 * atm.speed_of_sound_m_s;
  CHECK(V == Approx(102.5746).margin(5e-5));
  // Davison's Iyy = 166,620 slug ft^2 = 225,906 kg m^2 (dsn~plant-mass~1).
  CHECK(plant_mass_properties.iyy_kg_m2 == Approx(225906.39).margin(0.005));
  const UnsteadyPitchCoefficients k =
      unsteady_pitch_coefficients(atm.density_kg_m3, V, plant_mass_properties.iyy_kg_m2);
  CHECK(k.scale_per_s2 == Approx(4.7064).margin(5e-5));
  CHECK(k.B_per_s3 == Approx(1.1766).margin(5e-5));
  CHECK(k.C_per_s2 == Approx(-1.0825).margin(5e-5));
  // req~eq48~1's first example: Harrison's Iyy = 165,100 slug ft^2 and qbar = 3872 Pa, the
  // geopotential reading of 5000 m.
  const AtmosphereState geo = atmosphere_at_geopotential_altitude(5000.0);
  const double Vg = 0.32 * geo.speed_of_sound_m_s;
  CHECK(0.5 * geo.density_kg_m3 * Vg * Vg == Approx(3872.0).margin(0.5));
  const UnsteadyPitchCoefficients h = unsteady_pitch_coefficients(geo.density_kg_m3, Vg, harrison_2014.iyy_kg_m2);
  CHECK(h.scale_per_s2 == Approx(4.747).margin(5e-4));
  CHECK(h.C_per_s2 == Approx(-1.092).margin(5e-4));
  CHECK(h.B_per_s3 == Approx(1.187).margin(5e-4));
  // Dimensions (dsn~eq48-units~1): scale = qbar S c / Iyy is 1/s^2: doubling V quadruples it,
  // doubling Iyy halves it; B x_alpha with x_alpha in rad s is rad/s^2 and at rest (x_alpha =
  // alpha / b1) equals scale a alpha, independent of b1.
  CHECK(unsteady_pitch_coefficients(atm.density_kg_m3, 2 * V, plant_mass_properties.iyy_kg_m2).scale_per_s2 ==
        Approx(4.0 * k.scale_per_s2));
  CHECK(unsteady_pitch_coefficients(atm.density_kg_m3, V, 2 * plant_mass_properties.iyy_kg_m2).scale_per_s2 ==
        Approx(0.5 * k.scale_per_s2));
  const double alpha = 0.2;
  CHECK(k.B_per_s3 * lag_state_equilibrium(alpha) == Approx(k.scale_per_s2 * unsteady_a * alpha));
  CHECK_THROWS_AS(unsteady_pitch_coefficients(0.0, V, 1.0), TruthModelError);
  CHECK_THROWS_AS(unsteady_pitch_coefficients(1.0, V, -1.0), TruthModelError);
}

// [utest->req~eq47~1]
// [utest->dsn~eq47-unsteady-in-6dof~1]
TEST_CASE("Unsteady term: eq47's matrices as printed and the lag state", "[aircraft][eq47]") {
  Eq47Model m;
  m.Z_alpha_per_s = -0.4;
  m.Z_q = 0.98;
  m.M_q_per_s = -0.6;
  m.Z_delta_per_s = -0.05;
  m.M_delta_per_s2 = -2.0;
  m.B_per_s3 = 1.18;
  m.C_per_s2 = -1.08;
  const Eq47Matrices e = eq47_matrices(m);
  Eigen::Matrix3d A;
  A << -0.4, 0.98, 0.0, -1.08, -0.6, 1.18, 1.0, 0.0, -1.0;
  CHECK(e.A == A);
  CHECK(e.b == Eigen::Vector3d(-0.05, -2.0, 0.0));
  // The x_alpha row is [1, 0, -b1]: b1 x_alpha is alpha through b1/(s + b1).
  const Eigen::Vector3d x(0.1, 0.02, 0.03);
  CHECK(eq47_derivative(m, x, 0.01)(2) == Approx(0.1 - 0.03));
  CHECK(lag_state_rate(0.1, 0.03) == Approx(0.07));
  CHECK(lag_state_rate(0.2, lag_state_equilibrium(0.2)) == 0.0);
  // The truth's pitching-moment increment: c alpha + a b1 x_alpha; at rest (a + c) alpha = 0.02 alpha.
  CHECK(unsteady_pitch_moment_coefficient(0.2, lag_state_equilibrium(0.2)) == Approx(0.02 * 0.2));
  // A fast change of alpha first meets c (the lag state has not moved yet).
  CHECK(unsteady_pitch_moment_coefficient(0.2 + rad_from_deg(40.0), lag_state_equilibrium(0.2)) -
            unsteady_pitch_moment_coefficient(0.2, lag_state_equilibrium(0.2)) ==
        Approx(-0.23 * rad_from_deg(40.0)));
}

// [utest->req~truth-loads~1]
// [utest->dsn~eq47-unsteady-in-6dof~1]
// [utest->dsn~fig4-damping-modification~1]
TEST_CASE("Truth loads: the baseline model plus the unsteady and damping increments, each switchable",
          "[aircraft][truth]") {
  AirData air;
  air.alpha_rad = rad_from_deg(40.0);
  air.beta_rad = rad_from_deg(2.0);
  air.p_rad_s = 0.3;
  air.q_rad_s = 0.1;
  air.r_rad_s = -0.2;
  air.airspeed_m_s = 100.0;
  air.density_kg_m3 = 0.74;
  Surfaces s;
  s.stabilator_rad = rad_from_deg(-10.0);
  const MomentReferenceOffset off = moment_reference_offset_for_cg(rss_cg_mac_fraction);
  const double x_alpha = 0.3;
  TruthAeroOptions none;
  none.unsteady_pitch = false;
  none.damping_modification = false;
  const TruthAeroLoads base = truth_aero_loads(air, s, off, x_alpha, none);
  const AeroLoads direct = aero_loads(air, s, off);
  CHECK(base.force_N == direct.force_N);
  CHECK(base.moment_Nm == direct.moment_Nm);

  const TruthAeroLoads full = truth_aero_loads(air, s, off, x_alpha);
  const double qS = direct.dynamic_pressure_Pa * wing_area_m2;
  CHECK(full.force_N == direct.force_N);  // the increments are moments only
  CHECK(full.unsteady_pitch_moment_Nm ==
        Approx(qS * mean_aerodynamic_chord_m * (-0.23 * air.alpha_rad + 0.25 * 1.0 * x_alpha)));
  CHECK(full.moment_Nm(1) == Approx(direct.moment_Nm(1) + full.unsteady_pitch_moment_Nm));
  const NondimensionalRates w = nondimensional_rates(air.p_rad_s, air.q_rad_s, air.r_rad_s, air.airspeed_m_s);
  CHECK(full.damping_roll_moment_Nm == Approx(qS * wing_span_m * 0.35 * w.pb));
  CHECK(full.damping_yaw_moment_Nm == Approx(qS * wing_span_m * 0.15 * w.rb));
  CHECK(full.moment_Nm(0) == Approx(direct.moment_Nm(0) + full.damping_roll_moment_Nm));
  CHECK(full.moment_Nm(2) == Approx(direct.moment_Nm(2) + full.damping_yaw_moment_Nm));
  CHECK_THROWS_AS(truth_aero_loads(air, s, off, std::nan("")), TruthModelError);
}

// [utest->req~fig4~1]
// [utest->dsn~fig4-clp-reading~1]
// [utest->dsn~fig4-damping-modification~1]
TEST_CASE("Fig. 4: roll and yaw damping turn positive (unstable) at high alpha, baseline below the onset",
          "[aircraft][fig4]") {
  const DampingModification m;
  CHECK(deg_from_rad(m.onset_rad) == Approx(20.0));
  CHECK(deg_from_rad(m.full_rad) == Approx(30.0));
  // Below the onset the truth is the public model's CMLP and CMNR.
  for (double a = -10.0; a <= 20.0; a += 0.5) {
    CHECK(truth_roll_damping(rad_from_deg(a)) == cmlp(rad_from_deg(a)));
    CHECK(truth_yaw_damping(rad_from_deg(a)) == cmnr(rad_from_deg(a)));
  }
  // The public model's damping is stable everywhere; the truth's is unstable from 30 to 60 deg
  // (and beyond, where the model is clamped).
  double smallest_clp = 1e9, smallest_cnr = 1e9;
  for (double a = 30.0; a <= 70.0; a += 0.25) {
    CHECK(cmlp(rad_from_deg(std::min(a, 60.0))) < 0.0);
    CHECK(cmnr(rad_from_deg(std::min(a, 60.0))) < 0.0);
    smallest_clp = std::min(smallest_clp, truth_roll_damping(rad_from_deg(a)));
    smallest_cnr = std::min(smallest_cnr, truth_yaw_damping(rad_from_deg(a)));
  }
  CHECK(smallest_clp > 0.02);
  CHECK(smallest_cnr > 0.03);
  CHECK(truth_roll_damping(rad_from_deg(40.0)) == Approx(cmlp(rad_from_deg(40.0)) + 0.35));
  CHECK(truth_yaw_damping(rad_from_deg(40.0)) == Approx(cmnr(rad_from_deg(40.0)) + 0.15));
  // The window is a C1 smoothstep: continuous, zero slope at both ends.
  const double h = 1e-7;
  CHECK(damping_window(m.onset_rad) == 0.0);
  CHECK(damping_window(m.full_rad) == 1.0);
  CHECK(damping_window(0.5 * (m.onset_rad + m.full_rad)) == Approx(0.5));
  CHECK(std::abs(damping_window(m.onset_rad + h) - damping_window(m.onset_rad)) < 1e-10);
  CHECK(std::abs(damping_window(m.full_rad) - damping_window(m.full_rad - h)) < 1e-10);
  rc::prop("the window is continuous and monotone", [] {
    const double a = rad_from_deg(*rc::gen::inRange(-1000, 7001) / 100.0);
    const double b = a + rad_from_deg(*rc::gen::inRange(1, 101) / 1000.0);
    RC_ASSERT(damping_window(b) >= damping_window(a));
    RC_ASSERT(damping_window(b) - damping_window(a) <= 1.5 * (b - a) / rad_from_deg(10.0) + 1e-15);
  });
  DampingModification bad;
  bad.full_rad = bad.onset_rad;
  CHECK_THROWS_AS(damping_window(0.5, bad), TruthModelError);
}

// [utest->dsn~eq47-rss~1]
TEST_CASE("RSS: the 40 % MAC CG lies inside the window the shift must meet", "[aircraft][rss]") {
  CHECK(rss_cg_mac_fraction == 0.40);
  CHECK(baseline_cg_mac_fraction == 0.2565);
  // Without RSS the stabilator cannot hold 40 deg: full nose-up (-25 deg) leaves a nose-down Cm,
  // and the nozzles' nose-up moment at the trim thrust (about 0.05 in Cm) does not close the gap.
  CHECK(cm_at_cg(40.0, -25.0, baseline_cg_mac_fraction) < -0.15);
  // Highest alpha the stabilator alone can trim without RSS: about 26 deg.
  CHECK(cm_at_cg(25.0, -25.0, baseline_cg_mac_fraction) > 0.0);
  CHECK(cm_at_cg(26.0, -25.0, baseline_cg_mac_fraction) < 0.0);
  // With RSS 40 deg is held by the stabilator with margin, and full nose-down (+25 deg) still
  // gives a nose-down moment at every alpha from 0 to 50 deg (the aircraft can be recovered).
  CHECK(cm_at_cg(40.0, -25.0, rss_cg_mac_fraction) > 0.1);
  for (double a = 0.0; a <= 50.0; a += 0.5) CHECK(cm_at_cg(a, 25.0, rss_cg_mac_fraction) < -0.076);
  // The neutral point at the trim (dCm/dalpha = 0 at the CG, alpha = 11.5 deg, delta_s = 10 deg):
  // at 36.1 % MAC, between the baseline and 40 % MAC, so that RSS makes the aircraft unstable.
  const auto dcm = [](double f) { return (cm_at_cg(11.6, 10.0, f) - cm_at_cg(11.4, 10.0, f)) / rad_from_deg(0.2); };
  CHECK(dcm(baseline_cg_mac_fraction) < -0.35);
  CHECK(dcm(0.355) < 0.0);
  CHECK(dcm(0.365) > 0.0);
  CHECK(dcm(rss_cg_mac_fraction) > 0.1);
  // An aft CG beyond about 44 % MAC would lose the nose-down authority near 25 deg.
  CHECK(cm_at_cg(25.0, 25.0, 0.43) < 0.0);
  CHECK(cm_at_cg(25.0, 25.0, 0.45) > 0.0);
}
