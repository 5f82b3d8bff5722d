#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/aircraft/f15_effectors.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/core/integrators.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::deg_from_rad;
using units::rad_from_deg;

namespace {

// Positions, rates and the disc are checked to the rounding of the RK4 update.
constexpr double rounding = 1e-12;

Eigen::VectorXd positions_vector(const ActuatorPositions& a) {
  Eigen::VectorXd v(actuator_state_size);
  v << a.aileron_rad, a.stabilator_left_rad, a.stabilator_right_rad, a.rudder_rad, a.nozzle_left.pitch_rad,
      a.nozzle_left.yaw_rad, a.nozzle_right.pitch_rad, a.nozzle_right.yaw_rad;
  return v;
}

ActuatorPositions from_vector(const Eigen::VectorXd& v) {
  ActuatorPositions a;
  a.aileron_rad = v(0);
  a.stabilator_left_rad = v(1);
  a.stabilator_right_rad = v(2);
  a.rudder_rad = v(3);
  a.nozzle_left = {v(4), v(5)};
  a.nozzle_right = {v(6), v(7)};
  return a;
}

// One RK4 step of the actuators alone for a held command.
ActuatorPositions actuator_step(const ActuatorPositions& x, const Effectors& command, double h) {
  return from_vector(andi::rk4_step(
      [&](const Eigen::VectorXd& y) { return positions_vector(actuator_rates(from_vector(y), command)); },
      positions_vector(x), h));
}

// A command with every effector drawn beyond its limits (up to twice), in hundredths of a degree.
Effectors arbitrary_command() {
  const auto deg = [](int limit) { return rad_from_deg(*rc::gen::inRange(-200 * limit, 200 * limit + 1) / 100.0); };
  Effectors c;
  c.aileron_rad = deg(20);
  c.stabilator_rad = deg(25);
  c.differential_stabilator_rad = deg(25);
  c.rudder_rad = deg(30);
  c.nozzle_pitch_left_rad = deg(20);
  c.nozzle_yaw_left_rad = deg(20);
  c.nozzle_pitch_right_rad = deg(20);
  c.nozzle_yaw_right_rad = deg(20);
  return c;
}

double disc_radius(const NozzleAngles& n) { return std::hypot(n.pitch_rad, n.yaw_rad); }

}  // namespace

// [utest->req~effectors~1]
// [utest->dsn~differential-tail-mapping~1]
// [utest->dsn~eq62-effector-signs~1]
TEST_CASE("F-15 effectors: delta_DT is half the left-minus-right stabilator difference, delta_dt twice delta_DT",
          "[aircraft][effectors]") {
  const StabilatorPair s = stabilator_surfaces(rad_from_deg(4.0), rad_from_deg(1.5));
  CHECK(deg_from_rad(s.left_rad) == Approx(5.5));
  CHECK(deg_from_rad(s.right_rad) == Approx(2.5));
  CHECK(deg_from_rad(symmetric_stabilator_rad(s)) == Approx(4.0));
  CHECK(deg_from_rad(differential_stabilator_rad(s)) == Approx(1.5));
  CHECK(model_differential_tail_rad(rad_from_deg(1.5)) == Approx(rad_from_deg(3.0)));

  Effectors e;
  e.aileron_rad = 0.1;
  e.stabilator_rad = -0.2;
  e.differential_stabilator_rad = 0.05;
  e.rudder_rad = -0.3;
  e.nozzle_pitch_left_rad = 0.2;  // the nozzles do not enter the aerodynamic model
  const Surfaces surfaces = aero_surfaces(e);
  CHECK(surfaces.aileron_rad == 0.1);
  CHECK(surfaces.stabilator_rad == -0.2);
  CHECK(surfaces.differential_tail_rad == 0.1);
  CHECK(surfaces.rudder_rad == -0.3);

  // A positive delta_DT (left surface more trailing edge down) rolls right wing down, as a
  // positive aileron does: the two roll effectors help each other (dsn~eq62-effector-signs~1).
  AirData air;
  air.alpha_rad = rad_from_deg(5.0);
  air.airspeed_m_s = 100.0;
  air.density_kg_m3 = 0.7;
  Effectors dt;
  dt.differential_stabilator_rad = rad_from_deg(2.0);
  Effectors da;
  da.aileron_rad = rad_from_deg(2.0);
  CHECK(aero_loads(air, aero_surfaces(dt)).moment_Nm(0) > 0.0);
  CHECK(aero_loads(air, aero_surfaces(da)).moment_Nm(0) > 0.0);
}

// [utest->dsn~differential-tail-mapping~1]
TEST_CASE("F-15 effectors: the full difference puts the differential tail's lift at the tail booms",
          "[aircraft][effectors]") {
  // The evidence of dsn~differential-tail-mapping~1: the model's own symmetric-stabilator lift
  // slope CL_ds and roll power CLDTD imply the spanwise arm y_t of the surfaces' lift.
  // Each surface carries half of CL_ds; a deflection +x left, -x right rolls by
  // Cl = CL_ds x y_t / b. With delta_dt = 2x (full difference) y_t = 2 b CLDTD / CL_ds, with
  // delta_dt = x (half) y_t = b CLDTD / CL_ds.
  const double h = 1e-6;
  const double cl_ds_per_rad = (cfzb(0.0, h) - cfzb(0.0, -h)) / (2.0 * h);
  const double cl_dt_per_rad = cldtd(0.0, 0.0) * 0.975 * units::deg_per_rad;  // with DTFLX1
  const double y_full = 2.0 * wing_span_m * cl_dt_per_rad / cl_ds_per_rad;
  const double y_half = wing_span_m * cl_dt_per_rad / cl_ds_per_rad;
  CHECK(cl_ds_per_rad == Approx(0.4078).epsilon(1e-3));
  CHECK(y_full == Approx(2.38).epsilon(0.01));
  CHECK(y_half == Approx(1.19).epsilon(0.01));
  // Harrison's public F-15 model (f15a.xml) puts the vertical tails, on the booms that carry
  // the stabilator pivots, at y = +-98 in and the rear fuselage sides at +-58 in.
  const double boom = units::m_from_in(98.0);
  const double rear_fuselage = units::m_from_in(58.0);
  CHECK(std::abs(y_full - boom) < 0.15);  // the full difference: lift at the booms
  CHECK(y_half < rear_fuselage);          // the half: lift inside the rear fuselage
}

// [utest->req~fig3~1]
// [utest->dsn~fig3-nozzle-priority~1]
TEST_CASE("F-15 nozzles: the Fig. 3 priority keeps the disc, pitch first, yaw with what remains",
          "[aircraft][actuators][property]") {
  const double r = nozzle_limit.position_rad;
  CHECK(r == Approx(0.3490658503988659));
  // Full pitch leaves no yaw; full yaw is possible only at zero pitch.
  const NozzleAngles full_pitch = nozzle_priority({rad_from_deg(30.0), rad_from_deg(10.0)});
  CHECK(full_pitch.pitch_rad == r);
  CHECK(full_pitch.yaw_rad == 0.0);
  const NozzleAngles full_yaw = nozzle_priority({0.0, rad_from_deg(-25.0)});
  CHECK(full_yaw.yaw_rad == -r);
  const NozzleAngles both = nozzle_priority({rad_from_deg(12.0), rad_from_deg(19.0)});
  CHECK(deg_from_rad(both.pitch_rad) == Approx(12.0));
  CHECK(deg_from_rad(both.yaw_rad) == Approx(16.0));  // sqrt(20^2 - 12^2)

  rc::prop("output in the disc, pitch = clipped pitch command, yaw of the command's sign, idempotent", [r] {
    const NozzleAngles cmd{rad_from_deg(*rc::gen::inRange(-4000, 4001) / 100.0),
                           rad_from_deg(*rc::gen::inRange(-4000, 4001) / 100.0)};
    const NozzleAngles out = nozzle_priority(cmd);
    RC_ASSERT(disc_radius(out) <= r * (1.0 + 4.0 * std::numeric_limits<double>::epsilon()));
    RC_ASSERT(out.pitch_rad == std::clamp(cmd.pitch_rad, -r, r));
    RC_ASSERT(out.yaw_rad * cmd.yaw_rad >= 0.0);
    RC_ASSERT(std::abs(out.yaw_rad) <= std::abs(cmd.yaw_rad));
    RC_ASSERT(std::abs(out.yaw_rad) <= std::sqrt(r * r - out.pitch_rad * out.pitch_rad) + 1e-15);
    if (disc_radius(cmd) <= r) {
      RC_ASSERT(out.pitch_rad == cmd.pitch_rad);
      RC_ASSERT(out.yaw_rad == cmd.yaw_rad);
    }
    const NozzleAngles again = nozzle_priority(out);
    RC_ASSERT(again.pitch_rad == out.pitch_rad);
    RC_ASSERT(again.yaw_rad == out.yaw_rad);
  });
  CHECK_THROWS_AS(nozzle_priority({std::nan(""), 0.0}), ActuatorInputError);
  CHECK_THROWS_AS(nozzle_priority({0.0, 0.0}, -1.0), ActuatorInputError);
}

// Issue 20, finding 1: the chord sqrt(R^2 - p^2) overflowed at R = 1e155 (yaw 0) and underflowed
// at R = 1e-160 (relative error 1.4e-4) and 1e-163 (yaw 0).
// [utest->req~fig3~1]
// [utest->dsn~fig3-nozzle-priority~1]
TEST_CASE("F-15 nozzles: the chord is right at every radius a double holds, 1e-300 to 1e308", "[aircraft][actuators]") {
  std::vector<double> radii{
      1e155, 1e-160, 1e-163, 1e-300, 1e300, 1e308, std::numeric_limits<double>::max(), nozzle_limit.position_rad};
  for (int k = -300; k <= 308; k += 7) radii.push_back(std::pow(10.0, k));
  for (const double R : radii) {
    INFO("R = " << R);
    // pitch 0.6 R, yaw R: the pitch is kept, the yaw clipped to the chord 0.8 R (a 3-4-5 triangle).
    const NozzleAngles out = nozzle_priority({0.6 * R, R}, R);
    CHECK(out.pitch_rad == 0.6 * R);
    CHECK(std::abs(out.yaw_rad - 0.8 * R) <= 8.0 * std::numeric_limits<double>::epsilon() * 0.8 * R);
    const NozzleAngles negative = nozzle_priority({-0.6 * R, -R}, R);
    CHECK(negative.yaw_rad == -out.yaw_rad);
    // At the rim no yaw is left; inside the disc the command is kept.
    CHECK(nozzle_priority({R, R}, R).yaw_rad == 0.0);
    const NozzleAngles inside = nozzle_priority({0.5 * R, 0.5 * R}, R);
    CHECK(inside.yaw_rad == 0.5 * R);
    // At zero pitch the whole radius is left for the yaw, not an ulp more.
    CHECK(nozzle_priority({0.0, R}, R).yaw_rad == R);
  }
}

// [utest->req~actuators~1]
// [utest->req~tab2~1]
// [utest->dsn~actuator-rate-limit-form~1]
// [utest->dsn~tab2-table-reading~1]
// [utest->dsn~tab2-stabilator-combination~1]
// [utest->dsn~tab2-tvc-limits~1]
TEST_CASE("F-15 actuators: Table 2 limits in SI and the targets of a command", "[aircraft][actuators]") {
  CHECK(aileron_limit.position_rad == Approx(0.3491).margin(5e-5));
  CHECK(aileron_limit.rate_rad_s == Approx(1.7453).margin(5e-5));
  CHECK(stabilator_limit.position_rad == Approx(0.4363).margin(5e-5));
  CHECK(stabilator_limit.rate_rad_s == Approx(0.8029).margin(5e-5));
  CHECK(rudder_limit.position_rad == Approx(0.5236).margin(5e-5));
  CHECK(rudder_limit.rate_rad_s == Approx(1.8326).margin(5e-5));
  CHECK(nozzle_limit.rate_rad_s == Approx(1.3963).margin(5e-5));

  Effectors c;
  c.aileron_rad = rad_from_deg(-35.0);
  c.stabilator_rad = rad_from_deg(20.0);
  c.differential_stabilator_rad = rad_from_deg(10.0);  // left 30 deg (clipped to 25), right 10 deg
  c.rudder_rad = rad_from_deg(31.0);
  c.nozzle_pitch_left_rad = rad_from_deg(-16.0);
  c.nozzle_yaw_left_rad = rad_from_deg(15.0);
  c.nozzle_pitch_right_rad = rad_from_deg(25.0);  // the TVC row holds for each nozzle on its own
  c.nozzle_yaw_right_rad = rad_from_deg(-5.0);
  const ActuatorPositions t = actuator_targets(c);
  CHECK(deg_from_rad(t.aileron_rad) == Approx(-20.0));
  CHECK(deg_from_rad(t.stabilator_left_rad) == Approx(25.0));
  CHECK(deg_from_rad(t.stabilator_right_rad) == Approx(10.0));
  CHECK(deg_from_rad(t.rudder_rad) == Approx(30.0));
  CHECK(deg_from_rad(t.nozzle_left.pitch_rad) == Approx(-16.0));
  CHECK(deg_from_rad(t.nozzle_left.yaw_rad) == Approx(12.0));
  CHECK(deg_from_rad(t.nozzle_right.pitch_rad) == Approx(20.0));
  CHECK(t.nozzle_right.yaw_rad == 0.0);
  // "-20 - + 20" is the range [-20, +20] deg: the same limit on both sides.
  Effectors mirrored;
  mirrored.aileron_rad = rad_from_deg(35.0);
  mirrored.rudder_rad = rad_from_deg(-31.0);
  mirrored.stabilator_rad = rad_from_deg(-30.0);
  const ActuatorPositions tm = actuator_targets(mirrored);
  CHECK(tm.aileron_rad == -t.aileron_rad);
  CHECK(tm.rudder_rad == -t.rudder_rad);
  CHECK(tm.stabilator_left_rad == -stabilator_limit.position_rad);
  CHECK(tm.stabilator_right_rad == -stabilator_limit.position_rad);
  // The achieved symmetric and differential parts follow from the clipped surfaces.
  const Effectors e = effector_positions(t);
  CHECK(deg_from_rad(e.stabilator_rad) == Approx(17.5));
  CHECK(deg_from_rad(e.differential_stabilator_rad) == Approx(7.5));

  // At the target nothing moves; far from it the rate is the limit; near it w (target - x).
  const ActuatorPositions rest = actuator_rates(t, c);
  CHECK(rest.aileron_rad == 0.0);
  CHECK(rest.stabilator_left_rad == 0.0);
  CHECK(rest.nozzle_left.pitch_rad == 0.0);
  CHECK(rest.nozzle_left.yaw_rad == 0.0);
  ActuatorPositions x;  // all zero
  const ActuatorPositions rates = actuator_rates(x, c);
  CHECK(rates.aileron_rad == -aileron_limit.rate_rad_s);
  CHECK(rates.stabilator_left_rad == stabilator_limit.rate_rad_s);
  Effectors small;
  small.rudder_rad = rad_from_deg(1.0);
  CHECK(actuator_rates(x, small).rudder_rad == Approx(20.0 * rad_from_deg(1.0)));
  // A nozzle's rate vector keeps its direction: the larger axis at the limit, the other scaled.
  CHECK(rates.nozzle_left.pitch_rad == -nozzle_limit.rate_rad_s);
  CHECK(rates.nozzle_left.yaw_rad == Approx(nozzle_limit.rate_rad_s * 12.0 / 16.0));

  CHECK_THROWS_AS(actuator_targets(Effectors{std::nan(""), 0, 0, 0, 0, 0, 0, 0}), ActuatorInputError);
  ActuatorBandwidths bad;
  bad.rudder_rad_s = 0.0;
  CHECK_THROWS_AS(actuator_rates(x, c, bad), ActuatorInputError);
}

// [utest->req~actuators~1]
// [utest->req~tab2~1]
// [utest->req~fig3~1]
// [utest->dsn~actuator-bandwidths~1]
// [utest->dsn~actuator-rate-limit-form~1]
// [utest->dsn~fig3-nozzle-priority~1]
// [utest->dsn~tab2-stabilator-combination~1]
// [utest->dsn~tab2-tvc-limits~1]
TEST_CASE("F-15 actuators: over any command history no position, rate or nozzle-disc limit is exceeded",
          "[aircraft][actuators][property]") {
  rc::prop("RK4 steps of 1 to 50 ms, commands held 1 to 40 steps, drawn up to twice each limit", [] {
    const double h = *rc::gen::inRange(1, 51) / 1000.0;
    const int segments = *rc::gen::inRange(1, 12);
    ActuatorPositions x;  // starts at rest at zero
    for (int k = 0; k < segments; ++k) {
      const Effectors command = arbitrary_command();
      const int steps = *rc::gen::inRange(1, 41);
      for (int i = 0; i < steps; ++i) {
        const ActuatorPositions next = actuator_step(x, command, h);
        const Effectors e0 = effector_positions(x), e1 = effector_positions(next);
        const auto within = [](double value, double limit) { return std::abs(value) <= limit + rounding; };
        const auto rate_within = [h](double a, double b, double limit) {
          return std::abs(b - a) <= limit * h + rounding;
        };
        RC_ASSERT(within(next.aileron_rad, aileron_limit.position_rad));
        RC_ASSERT(within(next.stabilator_left_rad, stabilator_limit.position_rad));
        RC_ASSERT(within(next.stabilator_right_rad, stabilator_limit.position_rad));
        RC_ASSERT(within(next.rudder_rad, rudder_limit.position_rad));
        RC_ASSERT(within(e1.stabilator_rad, stabilator_limit.position_rad));
        RC_ASSERT(within(e1.differential_stabilator_rad, stabilator_limit.position_rad));
        RC_ASSERT(disc_radius(next.nozzle_left) <= nozzle_limit.position_rad + rounding);
        RC_ASSERT(disc_radius(next.nozzle_right) <= nozzle_limit.position_rad + rounding);
        RC_ASSERT(rate_within(x.aileron_rad, next.aileron_rad, aileron_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.stabilator_left_rad, next.stabilator_left_rad, stabilator_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.stabilator_right_rad, next.stabilator_right_rad, stabilator_limit.rate_rad_s));
        RC_ASSERT(rate_within(e0.stabilator_rad, e1.stabilator_rad, stabilator_limit.rate_rad_s));
        RC_ASSERT(
            rate_within(e0.differential_stabilator_rad, e1.differential_stabilator_rad, stabilator_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.rudder_rad, next.rudder_rad, rudder_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.nozzle_left.pitch_rad, next.nozzle_left.pitch_rad, nozzle_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.nozzle_left.yaw_rad, next.nozzle_left.yaw_rad, nozzle_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.nozzle_right.pitch_rad, next.nozzle_right.pitch_rad, nozzle_limit.rate_rad_s));
        RC_ASSERT(rate_within(x.nozzle_right.yaw_rad, next.nozzle_right.yaw_rad, nozzle_limit.rate_rad_s));
        // The continuous rates themselves are within the limits at every state.
        const ActuatorPositions r = actuator_rates(x, command);
        RC_ASSERT(std::abs(r.aileron_rad) <= aileron_limit.rate_rad_s);
        RC_ASSERT(std::abs(r.nozzle_left.pitch_rad) <= nozzle_limit.rate_rad_s);
        RC_ASSERT(std::abs(r.nozzle_left.yaw_rad) <= nozzle_limit.rate_rad_s);
        x = next;
      }
    }
  });
}

// [utest->req~actuators~1]
// [utest->dsn~actuator-bandwidths~1]
TEST_CASE("F-15 actuators: a small step is a first-order response with the stated bandwidth", "[aircraft][actuators]") {
  Effectors c;
  c.aileron_rad = rad_from_deg(1.0);  // 20 deg/s at the start: below the 100 deg/s limit
  ActuatorPositions x;
  const double h = 1e-3;
  for (int i = 0; i < 50; ++i) x = actuator_step(x, c, h);  // t = 1/20 s: one time constant
  CHECK(x.aileron_rad / c.aileron_rad == Approx(1.0 - std::exp(-1.0)).epsilon(1e-9));
  // The stabilators (two surfaces), the rudder and the nozzles share the value.
  const ActuatorBandwidths b;
  CHECK(b.aileron_rad_s == 20.0);
  CHECK(b.stabilator_rad_s == 20.0);
  CHECK(b.rudder_rad_s == 20.0);
  CHECK(b.nozzle_rad_s == 20.0);
}
