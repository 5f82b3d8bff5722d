#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/f15_propulsion.hpp"
#include "andi/aircraft/units.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::rad_from_deg;

namespace {

NozzleAngles arbitrary_nozzle() {
  return nozzle_priority(
      {rad_from_deg(*rc::gen::inRange(-2000, 2001) / 100.0), rad_from_deg(*rc::gen::inRange(-2000, 2001) / 100.0)});
}

}  // namespace

// [utest->req~engines-nozzles~1]
// [utest->dsn~eq60-tvc-model~1]
// [utest->dsn~engine-geometry~1]
TEST_CASE("F-15 engines: centred nozzles give the thrust along x and the thrust-line moment only",
          "[aircraft][engines]") {
  const EngineGeometry g;
  CHECK(g.nozzle_station_m == Approx(17.3228));        // FS 682 in
  CHECK(g.nozzle_lateral_m == Approx(0.635));          // 25 in
  CHECK(g.thrust_line_below_cg_m == Approx(0.00635));  // 0.25 in
  const double cg = station_from_mac_fraction_m(0.40);
  const PropulsionLoads l = thrust_loads(40000.0, {}, {}, g, cg);
  CHECK(l.force_N(0) == Approx(40000.0));
  CHECK(l.force_N(1) == 0.0);
  CHECK(l.force_N(2) == 0.0);
  CHECK(l.moment_Nm(0) == 0.0);  // the two engines' moments cancel exactly
  CHECK(l.moment_Nm(2) == 0.0);
  // The thrust line 0.25 in below the CG: nose up (source section 2.3, dsn~engine-geometry~1).
  CHECK(l.moment_Nm(1) == Approx(40000.0 * units::m_from_in(0.25)));
  // The nozzle point relative to a CG at 40 % MAC: FS 484.63 in - FS 682 in, aft.
  const Eigen::Vector3d left = nozzle_position_from_cg(EngineSide::left, g, cg);
  CHECK(units::m_from_in(408.1 + 0.40 * 191.33) - units::m_from_in(682.0) == Approx(left(0)));
  CHECK(left(1) == -g.nozzle_lateral_m);
  CHECK(nozzle_position_from_cg(EngineSide::right, g, cg)(1) == g.nozzle_lateral_m);
}

// [utest->req~engines-nozzles~1]
// [utest->dsn~eq60-tvc-model~1]
// [utest->dsn~eq62-effector-signs~1]
TEST_CASE("F-15 engines: the signs of pitch and yaw vectoring (dsn~eq62-effector-signs~1)", "[aircraft][engines]") {
  const EngineGeometry g;
  const double cg = station_from_mac_fraction_m(0.40);
  const double T = 40000.0;
  const double d = rad_from_deg(10.0);
  // Both nozzles pitched +: force up at the tail, nose down, like a trailing-edge-down stabilator.
  const PropulsionLoads pitch = thrust_loads(T, {d, 0.0}, {d, 0.0}, g, cg);
  CHECK(pitch.force_N(2) < 0.0);
  CHECK(pitch.moment_Nm(1) < 0.0);
  // Both yawed +: force to the right at the tail, nose left, like a trailing-edge-left rudder.
  const PropulsionLoads yaw = thrust_loads(T, {0.0, d}, {0.0, d}, g, cg);
  CHECK(yaw.force_N(1) > 0.0);
  CHECK(yaw.moment_Nm(2) < 0.0);
  // Left nozzle + and right nozzle - (the +-S_p of eq64): right wing down, with the aileron.
  const PropulsionLoads roll = thrust_loads(T, {d, 0.0}, {-d, 0.0}, g, cg);
  CHECK(roll.moment_Nm(0) > 0.0);
  CHECK(roll.moment_Nm(0) == Approx(2.0 * g.nozzle_lateral_m * 0.5 * T * std::sin(d)));
  // The centred-nozzle effectiveness (derivative per rad of one nozzle) is x_n T_i in pitch
  // and yaw and y_n T_i in roll (dsn~eq60-tvc-model~1).
  const double h = 1e-6;
  const PropulsionLoads lp = thrust_loads(T, {h, 0.0}, {}, g, cg), lm = thrust_loads(T, {-h, 0.0}, {}, g, cg);
  const Eigen::Vector3d dM = (lp.moment_Nm - lm.moment_Nm) / (2.0 * h);
  const Eigen::Vector3d r = nozzle_position_from_cg(EngineSide::left, g, cg);
  CHECK(dM(1) == Approx(r(0) * 0.5 * T).epsilon(1e-6));
  CHECK(dM(0) == Approx(g.nozzle_lateral_m * 0.5 * T).epsilon(1e-6));
}

// [utest->req~engines-nozzles~1]
// [utest->dsn~eq60-tvc-model~1]
TEST_CASE("F-15 engines: thrust magnitude is held, moments are r x F about the CG", "[aircraft][engines][property]") {
  rc::prop("|F| <= T, each engine T/2 along a unit vector, M = sum r_i x F_i", [] {
    const EngineGeometry g;
    const double cg = station_from_mac_fraction_m(*rc::gen::inRange(2000, 4501) / 10000.0);
    const double T = *rc::gen::inRange(0, 200001) * 1.0;
    const NozzleAngles left = arbitrary_nozzle(), right = arbitrary_nozzle();
    const Eigen::Vector3d dl = nozzle_thrust_direction(left), dr = nozzle_thrust_direction(right);
    RC_ASSERT(std::abs(dl.norm() - 1.0) < 1e-15);
    RC_ASSERT(std::abs(dr.norm() - 1.0) < 1e-15);
    // The angle between the thrust and the body x axis is at most the 20 deg disc radius.
    RC_ASSERT(dl(0) >= std::cos(nozzle_limit.position_rad) - 1e-15);
    const PropulsionLoads l = thrust_loads(T, left, right, g, cg);
    RC_ASSERT(l.force_N.norm() <= T * (1.0 + 1e-15));
    const Eigen::Vector3d M = nozzle_position_from_cg(EngineSide::left, g, cg).cross(0.5 * T * dl) +
                              nozzle_position_from_cg(EngineSide::right, g, cg).cross(0.5 * T * dr);
    RC_ASSERT((l.moment_Nm - M).norm() <= 1e-12 * (1.0 + T));
  });
  CHECK_THROWS_AS(thrust_loads(-1.0, {}, {}, EngineGeometry{}, 12.0), PropulsionInputError);
  CHECK_THROWS_AS(thrust_loads(1.0, {std::nan(""), 0.0}, {}, EngineGeometry{}, 12.0), PropulsionInputError);
}
