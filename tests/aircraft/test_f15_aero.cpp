#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/units.hpp"
#include "printed_values.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::deg_from_rad;
using units::rad_from_deg;

using andi::testing::printed_tolerance;

namespace {

AeroAngles state_deg(double alpha, double beta, double ds, double da, double ddt, double dr, double pb, double qb,
                     double rb) {
  AeroAngles x;
  x.alpha_rad = rad_from_deg(alpha);
  x.beta_rad = rad_from_deg(beta);
  x.surfaces.stabilator_rad = rad_from_deg(ds);
  x.surfaces.aileron_rad = rad_from_deg(da);
  x.surfaces.differential_tail_rad = rad_from_deg(ddt);
  x.surfaces.rudder_rad = rad_from_deg(dr);
  x.rates = {pb, qb, rb};
  return x;
}

// A state drawn in the validity box (angles in hundredths of a degree).
AeroAngles arbitrary_state(double alpha_low_deg, double alpha_high_deg) {
  const auto deg = [](int lo, int hi) { return *rc::gen::inRange(lo * 100, hi * 100 + 1) / 100.0; };
  return state_deg(deg(static_cast<int>(alpha_low_deg), static_cast<int>(alpha_high_deg)), deg(-20, 20), deg(-30, 30),
                   deg(-20, 20), deg(-20, 20), deg(-30, 30), *rc::gen::inRange(-100, 101) / 1000.0,
                   *rc::gen::inRange(-100, 101) / 1000.0, *rc::gen::inRange(-100, 101) / 1000.0);
}

AeroAngles mirrored(AeroAngles x) {
  x.beta_rad = -x.beta_rad;
  x.surfaces.aileron_rad = -x.surfaces.aileron_rad;
  x.surfaces.differential_tail_rad = -x.surfaces.differential_tail_rad;
  x.surfaces.rudder_rad = -x.surfaces.rudder_rad;
  x.rates.pb = -x.rates.pb;
  x.rates.rb = -x.rates.rb;
  return x;
}

constexpr double eps = std::numeric_limits<double>::epsilon();

}  // namespace

// [utest->req~aero-buildup~1]
// [utest->dsn~aero-stability-axes~1]
// [utest->dsn~aero-units~1]
// [utest->dsn~aero-differential-tail~1]
// [utest->dsn~aero-scope~1]
TEST_CASE("F-15 model: the total coefficients of source section 5.2 (T1-T5)", "[aircraft][aero][check-values]") {
  struct Total {
    const char* id;
    AeroAngles x;
    std::vector<const char*> printed;  // CFZ, CFX, CX, CZ, CY, CML, CMM, CMN
  };
  const std::vector<Total> totals{
      {"T1",
       state_deg(2, 0, -3, 0, 0, 0, 0, 0, 0),
       {"0.1078206", "0.01979489", "-0.01601995", "-0.1084458", "0", "0", "0.02280705", "0"}},
      {"T2",
       state_deg(8, 3, -6, 5, 1.5, -4, 0.02, 0.004, -0.01),
       {"0.4831572", "0.0557974", "0.0119881", "-0.4862206", "-0.08474975", "-0.01334317", "-0.02552278",
        "0.02123559"}},
      {"T3",
       state_deg(25, -6, -12, -10, -3, 10, -0.05, 0.01, 0.03),
       {"1.351651", "0.7376148", "-0.09727345", "-1.536742", "0.06789826", "0.01525653", "-0.1610591", "0.003118888"}},
      {"T4",
       state_deg(45, 8, -20, 0, 0, -15, 0.1, -0.005, 0.05),
       {"1.579604", "1.419352", "0.1133153", "-2.120582", "-0.04276094", "-0.03091083", "-0.2205325", "-0.02369935"}},
      {"T5",
       state_deg(58, -12, 5, 12, 3.6, 20, 0, 0, 0),
       {"1.423604", "1.782814", "0.2625375", "-2.266308", "0.07390247", "0.03104892", "-0.5260474", "0.02478144"}},
  };
  const char* names[] = {"CFZ", "CFX", "CX", "CZ", "CY", "CML", "CMM", "CMN"};
  int passed = 0;
  for (const Total& t : totals) {
    const AeroEvaluation e = aero_coefficients(t.x);
    CHECK(e.excursions.count() == 0);
    const AeroCoefficients& c = e.coefficients;
    const double computed[] = {c.CFZ, c.CFX, c.CX, c.CZ, c.CY, c.CML, c.CMM, c.CMN};
    for (int k = 0; k < 8; ++k) {
      const double expected = std::stod(t.printed[k]);
      const double tol = printed_tolerance(t.printed[k], 7);
      INFO(t.id << " " << names[k] << ": computed " << computed[k] << ", printed " << t.printed[k]);
      CHECK(std::abs(computed[k] - expected) <= tol);
      if (std::abs(computed[k] - expected) <= tol) ++passed;
    }
  }
  CHECK(passed == 40);
}

// [utest->req~aero-buildup~1]
// [utest->dsn~aero-stability-axes~1]
TEST_CASE("F-15 model: lift and drag are stability-axis coefficients (source section 1.3)", "[aircraft][aero]") {
  // At alpha = 45 deg, delta_s = 0 the model source gives normal and axial force coefficients
  // of 2.24 and -0.18 for this reading (1.71 and 1.46 for the rejected body-axis one).
  const AeroCoefficients c = aero_coefficients(state_deg(45, 0, 0, 0, 0, 0, 0, 0, 0)).coefficients;
  CHECK(std::abs(-c.CZ - 2.24) <= 0.005);
  CHECK(std::abs(-c.CX - -0.18) <= 0.005);
  // The rotation preserves the magnitude of the force.
  CHECK(std::hypot(c.CX, c.CZ) == Approx(std::hypot(c.CFZ, c.CFX)).epsilon(1e-15));
}

// [utest->req~aero-buildup~1]
TEST_CASE("F-15 model: the positive senses of the surfaces at low alpha (source section 1.3)", "[aircraft][aero]") {
  const AeroAngles x0 = state_deg(5, 0, 0, 0, 0, 0, 0, 0, 0);
  const AeroCoefficients c0 = aero_coefficients(x0).coefficients;
  const auto with = [&](auto set) {
    AeroAngles x = x0;
    set(x);
    return aero_coefficients(x).coefficients;
  };
  const double one = rad_from_deg(1.0);
  const AeroCoefficients s = with([&](AeroAngles& x) { x.surfaces.stabilator_rad = one; });
  CHECK(s.CFZ > c0.CFZ);  // trailing edge down: more lift
  CHECK(s.CMM < c0.CMM);  // and nose down
  const AeroCoefficients a = with([&](AeroAngles& x) { x.surfaces.aileron_rad = one; });
  CHECK(a.CML > 0.0);  // right wing down
  const AeroCoefficients t = with([&](AeroAngles& x) { x.surfaces.differential_tail_rad = one; });
  CHECK(t.CML > 0.0);  // right wing down
  const AeroCoefficients r = with([&](AeroAngles& x) { x.surfaces.rudder_rad = one; });
  CHECK(r.CY > 0.0);   // trailing edge left: side force to the right
  CHECK(r.CMN < 0.0);  // nose left
  CHECK(r.CML > 0.0);
}

// [utest->req~aero-buildup~1]
// [utest->dsn~aero-differential-tail~1]
TEST_CASE("F-15 model: the differential tail is an input of its own, not slaved to the aileron",
          "[aircraft][aero][property]") {
  rc::prop("delta_dt adds exactly its own three terms, whatever the aileron does", [] {
    const AeroAngles x = arbitrary_state(-10, 60);
    AeroAngles y = x;
    y.surfaces.differential_tail_rad = 0.0;
    const AeroCoefficients with = aero_coefficients(x).coefficients;
    const AeroCoefficients without = aero_coefficients(y).coefficients;
    const double R = x.alpha_rad;
    const double D = x.surfaces.stabilator_rad;
    const double ddt = deg_from_rad(x.surfaces.differential_tail_rad);
    const double tol = 64.0 * eps;
    RC_ASSERT(std::abs((with.CY - without.CY) - cydtd(R, D) * 0.975 * ddt) <= tol);
    RC_ASSERT(std::abs((with.CML - without.CML) - cldtd(R, D) * 0.975 * ddt) <= tol);
    RC_ASSERT(std::abs((with.CMN - without.CMN) - cndtd(R, D) * 0.975 * ddt) <= tol);
    RC_ASSERT(with.CFZ == without.CFZ);
    RC_ASSERT(with.CMM == without.CMM);
  });
}

// [utest->req~aero-buildup~1]
TEST_CASE("F-15 model: with beta = 0 and no lateral input the lateral coefficients are the asymmetric terms only",
          "[aircraft][aero][property]") {
  rc::prop("CY = CYRB(alpha, 0), CML = 0, CMN = CNRB(alpha, 0)", [] {
    const double alpha_deg = *rc::gen::inRange(-1000, 6001) / 100.0;
    const double ds_deg = *rc::gen::inRange(-3000, 3001) / 100.0;
    const double qb = *rc::gen::inRange(-100, 101) / 1000.0;
    const AeroAngles x = state_deg(alpha_deg, 0, ds_deg, 0, 0, 0, 0, qb, 0);
    const AeroCoefficients c = aero_coefficients(x).coefficients;
    RC_ASSERT(c.CML == 0.0);
    RC_ASSERT(c.CY == cyrb(x.alpha_rad, 0.0));
    RC_ASSERT(c.CMN == cnrb(x.alpha_rad, 0.0));
    // Below the windows of the high-alpha asymmetries (35 and 40 deg) all three vanish.
    if (x.alpha_rad < 0.6108652) RC_ASSERT(c.CY == 0.0);
    if (x.alpha_rad < 0.69813) RC_ASSERT(c.CMN == 0.0);
  });
  // Above them they need not: the model's vortex asymmetry (source sections 3.12, 3.26). CNRB's bump
  // is 0.79 of its peak at beta = 0; CYRB's nearly vanishes there (3e-6), because the factor
  // 5 zeta^2 - 4 zeta xi - 1 of its beta bump (zeta = 1/3) is zero at xi = -1/3, i.e. beta = 0.
  const double cy55 = aero_coefficients(state_deg(55, 0, 0, 0, 0, 0, 0, 0, 0)).coefficients.CY;
  CHECK(cy55 != 0.0);
  CHECK(std::abs(cy55) < 1e-5);
  CHECK(aero_coefficients(state_deg(55, 5, 0, 0, 0, 0, 0, 0, 0)).coefficients.CY ==
        Approx(cfy1(rad_from_deg(55.0), rad_from_deg(5.0), 0.0) + 0.164).epsilon(1e-6));
  const double cn60 = aero_coefficients(state_deg(60, 0, 0, 0, 0, 0, 0, 0, 0)).coefficients.CMN;
  CHECK(cn60 == Approx(0.034 * 0.79).epsilon(0.01));
}

// [utest->req~aero-buildup~1]
TEST_CASE("F-15 model: mirror symmetry below the asymmetric windows, except CNDRD's odd terms in beta",
          "[aircraft][aero][property]") {
  rc::prop("mirroring the lateral state negates CY and CML, and CMN but for CNDRD's beta-odd part", [] {
    const AeroAngles x = arbitrary_state(-10, 34);
    const AeroAngles m = mirrored(x);
    const AeroCoefficients c = aero_coefficients(x).coefficients;
    const AeroCoefficients d = aero_coefficients(m).coefficients;
    // The longitudinal coefficients do not see the lateral state at all.
    RC_ASSERT(c.CFZ == d.CFZ);
    RC_ASSERT(c.CFX == d.CFX);
    RC_ASSERT(c.CMM == d.CMM);
    // Each lateral sum has at most ten terms of size up to 0.5 (beta, surfaces and rates in
    // the box): rounding below 64 eps.
    const double tol = 64.0 * eps;
    RC_ASSERT(std::abs(c.CY + d.CY) <= tol);
    RC_ASSERT(std::abs(c.CML + d.CML) <= tol);
    // CNDRD takes signed beta (source section 3.21): its odd part in beta times delta_r is even
    // under the mirror and does not change sign.
    const double R = x.alpha_rad;
    const double Bs = x.beta_rad;
    const double U = std::abs(x.surfaces.rudder_rad);
    const double D = x.surfaces.stabilator_rad;
    const double odd = 0.5 * (cndrd(R, Bs, U, D) - cndrd(R, -Bs, U, D));
    RC_ASSERT(std::abs((c.CMN + d.CMN) - 2.0 * odd * deg_from_rad(x.surfaces.rudder_rad) * 0.89) <= tol);
  });
}

// [utest->req~aero-buildup~1]
TEST_CASE("F-15 model: the sign of beta enters the basic lateral terms through EPA02 (source section 3.1)",
          "[aircraft][aero]") {
  // Basic terms at |beta| = 3 deg: side force through EPA02L (0.568 at 3 deg), moments through
  // EPA02S (1 beyond 1 deg).
  const double R = rad_from_deg(10.0);
  const double B = rad_from_deg(3.0);
  const double cy_pos = cfy1(R, B, 0.0) * epa02l(3.0);
  const double cy_neg = cfy1(R, B, 0.0) * epa02l(-3.0);
  CHECK(epa02l(3.0) == Approx(-1.0 + 0.06 * 64.0 - 0.004 * 512.0));
  CHECK(cy_pos == Approx(-cy_neg).epsilon(1e-15));
  CHECK(cy_pos < 0.0);  // positive beta (wind from the right) pushes to the left
  const AeroCoefficients p = aero_coefficients(state_deg(10, 3, 0, 0, 0, 0, 0, 0, 0)).coefficients;
  const AeroCoefficients n = aero_coefficients(state_deg(10, -3, 0, 0, 0, 0, 0, 0, 0)).coefficients;
  CHECK(p.CY == Approx(cy_pos).epsilon(1e-14));
  CHECK(n.CY == Approx(cy_neg).epsilon(1e-14));
  CHECK(p.CML == Approx(cml1(R, B) + dclb(R) * 3.0).epsilon(1e-14));
  CHECK(n.CML == Approx(-cml1(R, B) - dclb(R) * 3.0).epsilon(1e-14));
  CHECK(p.CMN == Approx(cmn1(R, B, 0.0) + dcnb_per_deg * 3.0).epsilon(1e-14));
}

// [utest->req~aero-validity~1]
// [utest->dsn~aero-clamping~1]
TEST_CASE("F-15 model: arguments outside the validity domain are clamped and counted", "[aircraft][aero]") {
  SECTION("alpha above 60 deg: the coefficients of 60 deg, rotated by the true alpha") {
    const AeroEvaluation e = aero_coefficients(state_deg(70, 2, -5, 1, 1, 2, 0.01, 0.01, 0.01));
    const AeroEvaluation at = aero_coefficients(state_deg(60, 2, -5, 1, 1, 2, 0.01, 0.01, 0.01));
    CHECK(e.excursions.alpha);
    CHECK(e.excursions.count() == 1);
    CHECK(at.excursions.count() == 0);
    CHECK(e.evaluated_at.alpha_rad == alpha_validity.high_rad);
    CHECK(e.coefficients.CFZ == at.coefficients.CFZ);
    CHECK(e.coefficients.CFX == at.coefficients.CFX);
    CHECK(e.coefficients.CY == at.coefficients.CY);
    CHECK(e.coefficients.CML == at.coefficients.CML);
    CHECK(e.coefficients.CMM == at.coefficients.CMM);
    CHECK(e.coefficients.CMN == at.coefficients.CMN);
    const double a = rad_from_deg(70.0);
    CHECK(e.coefficients.CX == Approx(at.coefficients.CFZ * std::sin(a) - at.coefficients.CFX * std::cos(a)));
    CHECK(e.coefficients.CZ == Approx(-(at.coefficients.CFZ * std::cos(a) + at.coefficients.CFX * std::sin(a))));
  }
  SECTION("every clamped argument is reported") {
    const AeroEvaluation e = aero_coefficients(state_deg(-15, 25, -35, 0, 0, 40, 0, 0, 0));
    CHECK(e.excursions.alpha);
    CHECK(e.excursions.beta);
    CHECK(e.excursions.stabilator);
    CHECK(e.excursions.rudder);
    CHECK(e.excursions.count() == 4);
    CHECK(e.evaluated_at.alpha_rad == alpha_validity.low_rad);
    CHECK(e.evaluated_at.beta_rad == beta_validity.high_rad);
    CHECK(e.evaluated_at.surfaces.stabilator_rad == stabilator_validity.low_rad);
    CHECK(e.evaluated_at.surfaces.rudder_rad == rudder_validity.high_rad);
    const AeroEvaluation n = aero_coefficients(state_deg(5, -25, 0, 0, 0, -40, 0, 0, 0));
    CHECK(n.evaluated_at.beta_rad == beta_validity.low_rad);
    CHECK(n.evaluated_at.surfaces.rudder_rad == rudder_validity.low_rad);
    CHECK(n.excursions.count() == 2);
  }
  SECTION("the limits themselves are inside; aileron and differential tail are not limited") {
    AeroAngles x;
    x.alpha_rad = alpha_validity.high_rad;
    x.beta_rad = beta_validity.low_rad;
    x.surfaces.stabilator_rad = stabilator_validity.high_rad;
    x.surfaces.rudder_rad = rudder_validity.low_rad;
    x.surfaces.aileron_rad = rad_from_deg(45.0);
    x.surfaces.differential_tail_rad = rad_from_deg(-45.0);
    const AeroEvaluation e = aero_coefficients(x);
    CHECK_FALSE(e.excursions.any());
    CHECK(e.evaluated_at.surfaces.aileron_rad == x.surfaces.aileron_rad);
    CHECK(e.evaluated_at.surfaces.differential_tail_rad == x.surfaces.differential_tail_rad);
  }
  SECTION("a run counts its excursions") {
    ExcursionTally tally;
    tally.add(aero_coefficients(state_deg(5, 0, 0, 0, 0, 0, 0, 0, 0)).excursions);
    tally.add(aero_coefficients(state_deg(65, 0, 0, 0, 0, 0, 0, 0, 0)).excursions);
    tally.add(aero_coefficients(state_deg(65, 21, 0, 0, 0, 0, 0, 0, 0)).excursions);
    CHECK(tally.evaluations == 3);
    CHECK(tally.evaluations_with_excursion == 2);
    CHECK(tally.alpha == 2);
    CHECK(tally.beta == 1);
    CHECK(tally.stabilator == 0);
    CHECK(tally.rudder == 0);
  }
  SECTION("inside the box nothing is changed") {
    rc::prop("no excursion, arguments passed through", [] {
      const AeroAngles x = arbitrary_state(-10, 60);
      const AeroEvaluation e = aero_coefficients(x);
      RC_ASSERT(!e.excursions.any());
      RC_ASSERT(e.evaluated_at.alpha_rad == x.alpha_rad);
      RC_ASSERT(e.evaluated_at.beta_rad == x.beta_rad);
      RC_ASSERT(e.evaluated_at.surfaces.stabilator_rad == x.surfaces.stabilator_rad);
      RC_ASSERT(e.evaluated_at.surfaces.rudder_rad == x.surfaces.rudder_rad);
    });
  }
}

// [utest->req~aero-buildup~1]
TEST_CASE("F-15 model: non-finite inputs, airspeed and density are typed errors", "[aircraft][aero]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AeroAngles x = state_deg(5, 0, 0, 0, 0, 0, 0, 0, 0);
  x.alpha_rad = nan;
  CHECK_THROWS_AS(aero_coefficients(x), AeroInputError);
  x = state_deg(5, 0, 0, 0, 0, 0, 0, 0, 0);
  x.surfaces.differential_tail_rad = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(aero_coefficients(x), Catch::Contains("differential tail") && Catch::Contains("inf"));
  CHECK_THROWS_WITH(nondimensional_rates(0.1, 0.0, 0.0, 0.0), Catch::Contains("airspeed") && Catch::Contains("0"));
  CHECK_THROWS_AS(nondimensional_rates(0.1, 0.0, 0.0, -5.0), AeroInputError);
  AirData air{0.1, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0};
  CHECK_THROWS_WITH(aero_loads(air, {}), Catch::Contains("density"));
  air.density_kg_m3 = 1.0;
  air.q_rad_s = nan;
  CHECK_THROWS_AS(aero_loads(air, {}), AeroInputError);
}

// [utest->req~aero-buildup~1]
// [utest->dsn~aero-units~1]
TEST_CASE("F-15 model: SI loads are qbar S times the coefficients, rates nondimensionalised with V",
          "[aircraft][aero]") {
  const AirData air{rad_from_deg(12.0), rad_from_deg(-2.0), 0.3, -0.1, 0.05, 150.0, 0.7361};
  const Surfaces surfaces{rad_from_deg(-4.0), rad_from_deg(1.0), rad_from_deg(3.0), rad_from_deg(-2.0)};
  const AeroLoads loads = aero_loads(air, surfaces);
  const NondimensionalRates w = nondimensional_rates(air.p_rad_s, air.q_rad_s, air.r_rad_s, air.airspeed_m_s);
  CHECK(w.pb == Approx(0.3 * 42.8 * 0.3048 / 300.0).epsilon(1e-15));
  CHECK(w.qb == Approx(-0.1 * 15.94 * 0.3048 / 300.0).epsilon(1e-15));
  CHECK(w.rb == Approx(0.05 * 42.8 * 0.3048 / 300.0).epsilon(1e-15));
  AeroAngles x{air.alpha_rad, air.beta_rad, surfaces, w};
  const AeroCoefficients c = aero_coefficients(x).coefficients;
  const double qbar = 0.5 * 0.7361 * 150.0 * 150.0;
  CHECK(loads.dynamic_pressure_Pa == Approx(qbar).epsilon(1e-15));
  const double qS = qbar * 608.0 * 0.3048 * 0.3048;
  CHECK(loads.force_N.x() == Approx(qS * c.CX).epsilon(1e-14));
  CHECK(loads.force_N.y() == Approx(qS * c.CY).epsilon(1e-14));
  CHECK(loads.force_N.z() == Approx(qS * c.CZ).epsilon(1e-14));
  CHECK(loads.moment_Nm.x() == Approx(qS * 42.8 * 0.3048 * c.CML).epsilon(1e-14));
  CHECK(loads.moment_Nm.y() == Approx(qS * 15.94 * 0.3048 * c.CMM).epsilon(1e-14));
  CHECK(loads.moment_Nm.z() == Approx(qS * 42.8 * 0.3048 * c.CMN).epsilon(1e-14));
  // The same loads in the model source's units (lbf, lbf ft) and back: the model is unit-free
  // apart from the conversions of units.hpp.
  const double qbar_psf = qbar / units::N_per_lbf * 0.3048 * 0.3048;
  CHECK(loads.force_N.z() == Approx(qbar_psf * 608.0 * c.CZ * units::N_per_lbf).epsilon(1e-13));
  CHECK(loads.moment_Nm.y() ==
        Approx(qbar_psf * 608.0 * 15.94 * c.CMM * units::N_per_lbf * units::m_per_ft).epsilon(1e-13));
}

// [utest->req~aero-cg-transfer~1]
TEST_CASE("F-15 model: moving the moment reference to the CG is M_cg = M_ref + r x F (source section 2.4)",
          "[aircraft][aero][property]") {
  rc::prop("coefficient transfer equals the cross product of the dimensional loads", [] {
    const AeroAngles x = arbitrary_state(-10, 60);
    const double V = *rc::gen::inRange(50, 300);
    const double dx = *rc::gen::inRange(-1000, 1001) / 1000.0;  // m
    const double dz = *rc::gen::inRange(-300, 301) / 1000.0;
    const AirData air{x.alpha_rad, x.beta_rad, 0.2, -0.1, 0.05, V, 0.9};
    const AeroLoads at_ref = aero_loads(air, x.surfaces);
    const AeroLoads at_cg = aero_loads(air, x.surfaces, {dx, dz});
    const Eigen::Vector3d r(dx, 0.0, dz);  // from the CG to the reference point
    const Eigen::Vector3d expected = at_ref.moment_Nm + r.cross(at_ref.force_N);
    const double scale = at_ref.force_N.norm() * 14.0 + at_ref.moment_Nm.norm();
    RC_ASSERT((at_cg.moment_Nm - expected).norm() <= 64.0 * eps * scale);
    RC_ASSERT(at_cg.force_N == at_ref.force_N);
  });
}

// [utest->req~aero-cg-transfer~1]
// [utest->req~f15-geometry~1]
TEST_CASE("F-15 model: a CG given in percent MAC, and the sense of the transfer", "[aircraft][aero]") {
  CHECK(moment_reference_offset_for_cg(0.2565).dx_m == Approx(0.0).margin(1e-15));
  const MomentReferenceOffset aft = moment_reference_offset_for_cg(0.30);
  CHECK(aft.dx_m == Approx((0.30 - 0.2565) * 191.33 * 0.0254).epsilon(1e-12));
  CHECK(aft.dz_m == 0.0);
  // An aft CG (reference ahead of it) with positive lift gives a nose-up increment: less
  // static stability.
  const AeroCoefficients c = aero_coefficients(state_deg(10, 0, 0, 0, 0, 0, 0, 0, 0)).coefficients;
  const AeroCoefficients t = transfer_moment_reference(c, aft);
  CHECK(t.CMM > c.CMM);
  CHECK(t.CMM == Approx(c.CMM - aft.dx_m / mean_aerodynamic_chord_m * c.CZ).epsilon(1e-15));
  CHECK(t.CFZ == c.CFZ);
  CHECK(t.CX == c.CX);
}

// [utest->req~f15-geometry~1]
// [utest->dsn~f15-mass-properties~1]
TEST_CASE("F-15 model: reference geometry and mass properties of source section 1.5 in SI", "[aircraft][aero]") {
  CHECK(wing_area_m2 == Approx(56.48504832).epsilon(1e-15));
  CHECK(wing_span_m == Approx(13.04544).epsilon(1e-15));
  CHECK(mean_aerodynamic_chord_m == Approx(4.858512).epsilon(1e-15));
  // 408.1 + 0.2565 * 191.33 = 457.176145 in ("457.18 in").
  CHECK(moment_reference_station_m / units::m_per_in == Approx(457.176145).epsilon(1e-12));
  CHECK(std::abs(moment_reference_station_m / units::m_per_in - 457.18) <= 0.005);
  CHECK(station_from_mac_fraction_m(0.0) == mac_leading_edge_station_m);
  // 1 slug ft^2 = 1.3558179483 kg m^2; 1 lb = 0.45359237 kg.
  CHECK(harrison_2014.iyy_kg_m2 == Approx(165100.0 * 1.3558179483314004).epsilon(1e-15));
  CHECK(std::abs(harrison_2014.iyy_kg_m2 - 223846.0) <= 0.5);  // spec eq48's example
  CHECK(harrison_2014.mass_kg == Approx(28000.0 * 0.45359237).epsilon(1e-15));
  CHECK(harrison_2014.ixz_kg_m2 < 0.0);
  CHECK(davison_1992.mass_kg == Approx(16782.91769).epsilon(1e-10));
  CHECK(davison_1992.ixx_kg_m2 == Approx(25480.0 * 1.3558179483314004).epsilon(1e-15));
  CHECK(davison_1992.izz_kg_m2 == Approx(186930.0 * 1.3558179483314004).epsilon(1e-15));
  CHECK(davison_1992.ixz_kg_m2 == Approx(-1000.0 * 1.3558179483314004).epsilon(1e-15));
  CHECK(harrison_2014_empty_cg_station_m == Approx(408.0 * 0.0254).epsilon(1e-15));
}
