#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/design/discretization.hpp"
#include "andi/flightcontrol/actuator_estimator.hpp"
#include "flightcontrol/hedging_cases.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
using andi::aircraft::units::deg_from_rad;
using andi::aircraft::units::rad_from_deg;
using andi::testing::kEps;

namespace {

using andi::design::kControllerPeriod;

// The physical actuators of an estimate, in the order of f15::ActuatorPositions.
f15::ActuatorPositions physical(const EffectorVector& u2) {
  namespace e = effector;
  const auto s = f15::stabilator_surfaces(u2[e::stabilator], u2[e::differential_stabilator]);
  return {u2[e::aileron],
          s.left_rad,
          s.right_rad,
          u2[e::rudder],
          {u2[e::nozzle_pitch_left], u2[e::nozzle_yaw_left]},
          {u2[e::nozzle_pitch_right], u2[e::nozzle_yaw_right]}};
}

// Rounding slack for quantities recomputed from the estimate: the surfaces e +- DT (from
// (L + R)/2, (L - R)/2 and the sum again: a few half-ulps of numbers up to 2 limits) and
// differences of consecutive positions. 8 eps times the limit covers them with margin.
double slack(double limit) { return 8.0 * kEps * limit; }

// Checks every position, rate and disc limit between two consecutive estimates.
void check_limits(const EffectorVector& before, const EffectorVector& after, const EstimatorModel& limits) {
  const f15::ActuatorPositions a = physical(before), b = physical(after);
  // Aileron and rudder land between the previous estimate and a clipped target: exact.
  RC_ASSERT(std::abs(b.aileron_rad) <= limits.aileron.position_rad);
  RC_ASSERT(std::abs(b.rudder_rad) <= limits.rudder.position_rad);
  RC_ASSERT(std::abs(b.aileron_rad - a.aileron_rad) <=
            limits.aileron.rate_rad_s * kControllerPeriod + slack(limits.aileron.position_rad));
  RC_ASSERT(std::abs(b.rudder_rad - a.rudder_rad) <=
            limits.rudder.rate_rad_s * kControllerPeriod + slack(limits.rudder.position_rad));
  const double s_pos = limits.stabilator.position_rad, s_step = limits.stabilator.rate_rad_s * kControllerPeriod;
  for (const auto& [x, y] : {std::pair{a.stabilator_left_rad, b.stabilator_left_rad},
                             std::pair{a.stabilator_right_rad, b.stabilator_right_rad}}) {
    RC_ASSERT(std::abs(y) <= s_pos + slack(s_pos));
    RC_ASSERT(std::abs(y - x) <= s_step + slack(s_pos));
  }
  const double radius = limits.nozzle.position_rad, n_step = limits.nozzle.rate_rad_s * kControllerPeriod;
  for (const auto& [x, y] : {std::pair{a.nozzle_left, b.nozzle_left}, std::pair{a.nozzle_right, b.nozzle_right}}) {
    RC_ASSERT(std::hypot(y.pitch_rad, y.yaw_rad) <= radius + slack(radius));
    RC_ASSERT(std::abs(y.pitch_rad - x.pitch_rad) <= n_step + slack(radius));
    RC_ASSERT(std::abs(y.yaw_rad - x.yaw_rad) <= n_step + slack(radius));
  }
}

// A command with every component up to `reach` times its position limit.
EffectorVector draw_wide_command(andi::nn::SeededUniform& draw, const EstimatorModel& limits, double reach) {
  namespace e = effector;
  EffectorVector u;
  u[e::aileron] = reach * draw.next(-1.0, 1.0) * limits.aileron.position_rad;
  u[e::stabilator] = reach * draw.next(-1.0, 1.0) * limits.stabilator.position_rad;
  u[e::differential_stabilator] = reach * draw.next(-1.0, 1.0) * limits.stabilator.position_rad;
  u[e::rudder] = reach * draw.next(-1.0, 1.0) * limits.rudder.position_rad;
  for (const Eigen::Index j : {e::nozzle_pitch_left, e::nozzle_yaw_left, e::nozzle_pitch_right, e::nozzle_yaw_right}) {
    u[j] = reach * draw.next(-1.0, 1.0) * limits.nozzle.position_rad;
  }
  return u;
}

}  // namespace

// [utest->req~fig7~1]
// [utest->dsn~fig7-actuator-estimator~1]
// [utest->dsn~tab2-stabilator-combination~1]
// [utest->dsn~tab2-tvc-limits~1]
TEST_CASE(
    "fig7a: Table 2's limits frame by frame for commands beyond them (aileron, both stabilators, "
    "rudder, nozzle priority)",
    "[flightcontrol][fig7][estimator]") {
  namespace e = effector;
  EffectorVector command = EffectorVector::Zero();
  command[e::aileron] = rad_from_deg(30.0);
  command[e::stabilator] = rad_from_deg(20.0);  // left surface 30 deg (beyond 25), right 10 deg
  command[e::differential_stabilator] = rad_from_deg(10.0);
  command[e::rudder] = rad_from_deg(-40.0);
  command[e::nozzle_pitch_left] = rad_from_deg(30.0);  // priority: (20, 0) deg
  command[e::nozzle_yaw_left] = rad_from_deg(10.0);
  command[e::nozzle_pitch_right] = rad_from_deg(12.0);  // priority: (12, 16) deg, chord sqrt(20^2 - 12^2)
  command[e::nozzle_yaw_right] = rad_from_deg(20.0);

  EffectorVector u2 = initial_actuator_estimate(EffectorVector::Zero());
  u2 = actuator_estimate(u2, command, kControllerPeriod);
  // One frame: 100 deg/s, 46 deg/s (each surface, so delta_e moves and delta_DT stays 0),
  // 105 deg/s, 80 deg/s on the nozzle's larger axis with the direction kept.
  CHECK(deg_from_rad(u2[e::aileron]) == Approx(1.0).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::stabilator]) == Approx(0.46).epsilon(1e-12));
  CHECK(u2[e::differential_stabilator] == 0.0);
  CHECK(deg_from_rad(u2[e::rudder]) == Approx(-1.05).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::nozzle_pitch_left]) == Approx(0.8).epsilon(1e-12));
  CHECK(u2[e::nozzle_yaw_left] == 0.0);
  CHECK(deg_from_rad(u2[e::nozzle_pitch_right]) == Approx(0.6).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::nozzle_yaw_right]) == Approx(0.8).epsilon(1e-12));

  for (int k = 1; k < 100; ++k) u2 = actuator_estimate(u2, command, kControllerPeriod);  // 1 s: every target reached
  CHECK(u2[e::aileron] == f15::aileron_limit.position_rad);
  CHECK(u2[e::rudder] == -f15::rudder_limit.position_rad);
  const auto surfaces = f15::stabilator_surfaces(u2[e::stabilator], u2[e::differential_stabilator]);
  CHECK(deg_from_rad(surfaces.left_rad) == Approx(25.0).epsilon(1e-12));
  CHECK(deg_from_rad(surfaces.right_rad) == Approx(10.0).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::stabilator]) == Approx(17.5).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::differential_stabilator]) == Approx(7.5).epsilon(1e-12));
  CHECK(u2[e::nozzle_pitch_left] == f15::nozzle_limit.position_rad);
  CHECK(u2[e::nozzle_yaw_left] == 0.0);
  CHECK(deg_from_rad(u2[e::nozzle_pitch_right]) == Approx(12.0).epsilon(1e-12));
  CHECK(deg_from_rad(u2[e::nozzle_yaw_right]) == Approx(16.0).epsilon(1e-12));
}

// [utest->req~fig7~1]
// [utest->dsn~fig7-actuator-estimator~1]
// [utest->dsn~tab2-tvc-limits~1]
TEST_CASE("fig7a: over generated limits and command histories no position, rate or disc limit is exceeded",
          "[flightcontrol][fig7][estimator][property]") {
  andi::testing::for_each_seed(
      "commands up to 3x every limit, held 1 to 5 frames, 80 frames, with and without a lag",
      [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        EstimatorModel limits = andi::testing::draw_limits(draw);
        if (draw.next() < 0.5) {
          limits.lag = f15::ActuatorBandwidths{draw.next(1.0, 200.0), draw.next(1.0, 200.0), draw.next(1.0, 200.0),
                                               draw.next(1.0, 200.0)};
        }
        EffectorVector u2 = initial_actuator_estimate(andi::testing::draw_state(draw, limits, 1.0), limits);
        EffectorVector command = u2;
        for (int k = 0; k < 80; ++k) {
          if (draw.next() < 0.4) command = draw_wide_command(draw, limits, 3.0);
          const EffectorVector next = actuator_estimate(u2, command, kControllerPeriod, limits);
          check_limits(u2, next, limits);
          u2 = next;
        }
      });
}

// [utest->req~fig7~1]
// [utest->dsn~fig7-actuator-estimator~1]
TEST_CASE(
    "fig7a: a command no limit touches passes through bit for bit, frame after frame, and no effector "
    "counts as limited",
    "[flightcontrol][fig7][estimator][property]") {
  andi::testing::for_each_seed("generated limits, 40 feasible frames", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const EstimatorModel limits = andi::testing::draw_limits(draw);
    EffectorVector u2 = initial_actuator_estimate(andi::testing::draw_state(draw, limits, 0.9), limits);
    for (int k = 0; k < 40; ++k) {
      const EffectorVector command = andi::testing::draw_feasible_command(draw, u2, limits, kControllerPeriod);
      const LimitedEstimate estimate = limited_actuator_estimate(u2, command, kControllerPeriod, limits);
      u2 = estimate.u2;
      REQUIRE(u2 == command);
      REQUIRE(std::none_of(estimate.limited.begin(), estimate.limited.end(), [](bool b) { return b; }));
    }
  });
}

// [utest->req~fig7~1]
// [utest->dsn~fig7-actuator-estimator~1]
TEST_CASE(
    "fig7a: a held command brings the estimate to the truth actuators' rest state, the nozzle priority "
    "before the estimator changes nothing",
    "[flightcontrol][fig7][estimator][property]") {
  andi::testing::for_each_seed(
      "Table 2's limits, commands up to 2x each, from a random state", [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        const EstimatorModel limits;  // Table 2: the truth's actuator_targets uses the same constants
        const EffectorVector start = andi::testing::draw_state(draw, limits, 1.0);
        const EffectorVector command = draw_wide_command(draw, limits, 2.0);
        EffectorVector prioritized = command;
        namespace e = effector;
        for (const Eigen::Index p : {e::nozzle_pitch_left, e::nozzle_pitch_right}) {
          const auto n = f15::nozzle_priority({command[p], command[p + 1]});
          prioritized[p] = n.pitch_rad;
          prioritized[p + 1] = n.yaw_rad;
        }
        REQUIRE(actuator_estimate(start, command, kControllerPeriod, limits) ==
                actuator_estimate(start, prioritized, kControllerPeriod, limits));

        // The slowest actuator (stabilator, 0.46 deg per frame) crosses its 50 deg range in 109 frames.
        EffectorVector u2 = start;
        for (int k = 0; k < 120; ++k) u2 = actuator_estimate(u2, command, kControllerPeriod, limits);
        const f15::ActuatorPositions rest = f15::actuator_targets(effectors_from_vector(command));
        const EffectorVector truth_rest = effector_vector(f15::effector_positions(rest));
        REQUIRE((u2 - truth_rest).cwiseAbs().maxCoeff() <= slack(f15::stabilator_limit.position_rad));
      });
}

// [utest->dsn~fig7-actuator-estimator~1]
// [utest->dsn~tab2-actuator-dynamics~1]
TEST_CASE(
    "fig7a with the lag: a held command within reach gives the first-order step response at every frame, "
    "and the lag alone limits nothing",
    "[flightcontrol][fig7][estimator]") {
  namespace e = effector;
  EstimatorModel model;
  model.lag = f15::ActuatorBandwidths{30.0, 20.0, 15.0, 25.0};  // aileron, stabilator, rudder, nozzle (rad/s)
  EffectorVector start = EffectorVector::Zero(), command = EffectorVector::Zero();
  start[e::aileron] = rad_from_deg(-3.0);
  command[e::aileron] = rad_from_deg(-1.0);
  start[e::stabilator] = rad_from_deg(4.0);
  command[e::stabilator] = rad_from_deg(5.0);  // surfaces move by 1.5 and 0.5 deg
  command[e::differential_stabilator] = rad_from_deg(0.5);
  command[e::rudder] = rad_from_deg(2.0);
  start[e::nozzle_pitch_left] = rad_from_deg(-1.0);
  command[e::nozzle_pitch_left] = rad_from_deg(1.0);
  command[e::nozzle_yaw_left] = rad_from_deg(1.5);
  command[e::nozzle_yaw_right] = rad_from_deg(-2.0);
  // Each first move is below the rate step (0.18-0.31 of at most 2 deg against 0.46 deg and more).
  const auto bandwidth = [&](Eigen::Index j) {
    if (j == e::aileron) return model.lag->aileron_rad_s;
    if (j == e::stabilator || j == e::differential_stabilator) return model.lag->stabilator_rad_s;
    if (j == e::rudder) return model.lag->rudder_rad_s;
    return model.lag->nozzle_rad_s;
  };
  // Rounding: a few half-ulps per frame of values below 0.1 rad, contracted by the lag (the error
  // of frame k decays like the distance): 64 eps * 0.1 rad bounds the sum.
  const double tolerance = 64.0 * kEps * 0.1;
  EffectorVector u2 = initial_actuator_estimate(start, model);
  double worst = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const LimitedEstimate estimate = limited_actuator_estimate(u2, command, kControllerPeriod, model);
    u2 = estimate.u2;
    CHECK(std::none_of(estimate.limited.begin(), estimate.limited.end(), [](bool b) { return b; }));
    for (Eigen::Index j = 0; j < effector::count; ++j) {
      const double expected = command[j] - std::exp(-bandwidth(j) * k * kControllerPeriod) * (command[j] - start[j]);
      worst = std::max(worst, std::abs(u2[j] - expected));
    }
  }
  CHECK(worst <= tolerance);
  CHECK(u2 != command);  // after 0.5 s of a 15 rad/s lag the rudder is still e^-7.5 short
}

// [utest->dsn~fig7-actuator-estimator~1]
TEST_CASE("fig7a: LimitedEstimate names the effectors a position, rate or disc limit acts on",
          "[flightcontrol][fig7][estimator]") {
  namespace e = effector;
  EffectorVector command = EffectorVector::Zero();
  command[e::aileron] = rad_from_deg(0.5);             // within reach: free
  command[e::stabilator] = rad_from_deg(2.0);          // beyond 0.46 deg per frame: rate-limited
  command[e::rudder] = rad_from_deg(35.0);             // beyond 30 deg: position-limited
  command[e::nozzle_pitch_right] = rad_from_deg(0.1);  // free
  const LimitedEstimate first = limited_actuator_estimate(EffectorVector::Zero(), command, kControllerPeriod);
  CHECK_FALSE(first.limited[e::aileron]);
  CHECK(first.limited[e::stabilator]);
  CHECK(first.limited[e::differential_stabilator]);  // the pair counts together
  CHECK(first.limited[e::rudder]);
  CHECK_FALSE(first.limited[e::nozzle_pitch_right]);
  CHECK_FALSE(first.limited[e::nozzle_pitch_left]);
  EffectorVector at_rest = first.u2;
  for (int k = 0; k < 400; ++k) at_rest = actuator_estimate(at_rest, command, kControllerPeriod);
  const LimitedEstimate settled = limited_actuator_estimate(at_rest, command, kControllerPeriod);
  CHECK_FALSE(settled.limited[e::stabilator]);  // target reached
  CHECK(settled.limited[e::rudder]);            // held at 30 deg against a 35 deg command
  CHECK(settled.u2[e::rudder] == f15::rudder_limit.position_rad);
}

// [utest->dsn~fig7-actuator-estimator~1]
TEST_CASE("fig7a: typed errors for non-finite inputs, bad limits or bandwidths and an initial state outside the limits",
          "[flightcontrol][fig7][estimator]") {
  namespace e = effector;
  const EffectorVector zero = EffectorVector::Zero();
  EffectorVector bad = zero;
  bad[e::rudder] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(actuator_estimate(zero, bad, kControllerPeriod), ActuatorEstimatorError);
  CHECK_THROWS_WITH(actuator_estimate(zero, bad, kControllerPeriod), Catch::Matchers::Contains("command delta_r"));
  CHECK_THROWS_AS(actuator_estimate(bad, zero, kControllerPeriod), ActuatorEstimatorError);
  CHECK_THROWS_WITH(actuator_estimate(bad, zero, kControllerPeriod),
                    Catch::Matchers::Contains("previous estimate delta_r"));
  CHECK_THROWS_AS(actuator_estimate(zero, zero, 0.0), ActuatorEstimatorError);
  CHECK_THROWS_WITH(actuator_estimate(zero, zero, 0.0), Catch::Matchers::Contains("frame period"));
  EstimatorModel limits;
  limits.nozzle.rate_rad_s = -1.0;
  CHECK_THROWS_AS(actuator_estimate(zero, zero, kControllerPeriod, limits), ActuatorEstimatorError);
  CHECK_THROWS_WITH(actuator_estimate(zero, zero, kControllerPeriod, limits),
                    Catch::Matchers::Contains("nozzle rate limit"));
  EstimatorModel lagged;
  lagged.lag = f15::ActuatorBandwidths{};
  lagged.lag->rudder_rad_s = 0.0;
  CHECK_THROWS_WITH(actuator_estimate(zero, zero, kControllerPeriod, lagged),
                    Catch::Matchers::Contains("rudder bandwidth"));
  EffectorVector outside = zero;
  outside[e::stabilator] = rad_from_deg(20.0);
  outside[e::differential_stabilator] = rad_from_deg(10.0);  // left surface at 30 deg
  CHECK_THROWS_AS(initial_actuator_estimate(outside), ActuatorEstimatorError);
  CHECK_THROWS_WITH(initial_actuator_estimate(outside), Catch::Matchers::Contains("left stabilator surface"));
  outside = zero;
  outside[e::nozzle_pitch_right] = rad_from_deg(15.0);
  outside[e::nozzle_yaw_right] = rad_from_deg(15.0);  // 21.2 deg from the axis
  CHECK_THROWS_AS(initial_actuator_estimate(outside), ActuatorEstimatorError);
  CHECK_THROWS_WITH(initial_actuator_estimate(outside), Catch::Matchers::Contains("right nozzle"));
}
