#include <catch2/catch.hpp>
#include <cmath>

#include "andi/aircraft/rigid_body.hpp"
#include "andi/flightcontrol/measurements.hpp"
#include "flightcontrol/plant_cases.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
namespace ix = f15::plant_index;

// [utest->req~eq53~1]
// [utest->dsn~eq53-rate-feedback~1]
TEST_CASE("eq53: alpha_dot, beta_dot and V_dot from ideal measurements equal the plant's derivatives",
          "[flightcontrol][eq53]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  for (double size : {0.0, 0.5, 1.0, 2.0}) {
    const Eigen::VectorXd x = andi::testing::perturbed_state(size, 10.0 + 10.0 * size);
    const f15::PlantEvaluation e = f15::evaluate_plant(c, x, andi::testing::moving_command(x));
    const Measurements m = andi::testing::ideal_measurements(c, e);
    const StageStates s = stage_states(m, c.gravity_m_s2);
    // Both sides are the same exact kinematics written differently (the plant's from the body
    // accelerations, ours from specific force plus gravity): agreement to rounding of the
    // largest term, |a| / V ~ 0.1 rad/s, times a few eps.
    CHECK(s.alpha_dot_rad_s == Approx(e.outputs.alpha_dot_rad_s).margin(1e-13));
    CHECK(s.beta_dot_rad_s == Approx(e.outputs.beta_dot_rad_s).margin(1e-13));
    CHECK(s.airspeed_dot_m_s2 == Approx(e.outputs.airspeed_dot_m_s2).margin(1e-11));
    CHECK(s.p_s_rad_s == Approx(e.outputs.p_s_rad_s).margin(1e-15));
    CHECK(s.r_s_rad_s == Approx(e.outputs.r_s_rad_s).margin(1e-15));
    CHECK(s.altitude_dot_m_s == Approx(-e.derivative(ix::down)).margin(1e-11));
    // y2 = x2, and y1 = [p_s, alpha_dot, beta_dot].
    CHECK(s.y2() == s.x2());
    CHECK(s.y1() == Eigen::Vector3d(s.p_s_rad_s, s.alpha_dot_rad_s, s.beta_dot_rad_s));
  }
}

TEST_CASE("eq53: the Euler rates equal the quaternion's motion", "[flightcontrol][eq53]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0);
  const f15::PlantEvaluation e = f15::evaluate_plant(c, x, andi::testing::moving_command(x));
  const StageStates s = stage_states(andi::testing::ideal_measurements(c, e), c.gravity_m_s2);
  // Central difference of the Euler angles along q_dot: truncation ~ h^2 |q'''| with
  // |omega| ~ 0.3 rad/s is ~1e-13, rounding eps / h ~ 1e-10.
  const double h = 1e-6;
  const andi::aircraft::Quaternion q = x.segment<4>(ix::qw), qd = e.derivative.segment<4>(ix::qw);
  const auto ep = andi::aircraft::euler_from_quaternion(q + h * qd);
  const auto em = andi::aircraft::euler_from_quaternion(q - h * qd);
  CHECK(s.phi_dot_rad_s == Approx((ep.phi_rad - em.phi_rad) / (2 * h)).margin(1e-9));
  CHECK(s.theta_dot_rad_s == Approx((ep.theta_rad - em.theta_rad) / (2 * h)).margin(1e-9));
}

// [utest->req~eq61~1]
// [utest->dsn~eq50-stability-axes~1]
TEST_CASE("eq61: x2 = [p_s, q, r_s] and the map back to body rates round-trip", "[flightcontrol][eq61]") {
  Measurements m;
  m.airspeed_m_s = 100.0;
  m.p_rad_s = 0.4;
  m.q_rad_s = -0.1;
  m.r_rad_s = 0.25;
  for (double alpha_deg : {-10.0, 0.0, 11.5, 40.0, 60.0}) {
    m.alpha_rad = andi::testing::rad_from_deg(alpha_deg);
    const StageStates s = stage_states(m, 9.80665);
    const Eigen::Vector2d pr = andi::aircraft::body_roll_yaw_rates({s.p_s_rad_s, s.r_s_rad_s}, m.alpha_rad);
    CHECK(pr(0) == Approx(m.p_rad_s).margin(1e-15));
    CHECK(pr(1) == Approx(m.r_rad_s).margin(1e-15));
    CHECK(s.x2()(1) == m.q_rad_s);
    // The sign convention: at alpha = 90 deg a body yaw rate would be a stability roll rate;
    // at any alpha, r_s = r cos a - p sin a.
    CHECK(s.r_s_rad_s == Approx(m.r_rad_s * std::cos(m.alpha_rad) - m.p_rad_s * std::sin(m.alpha_rad)));
  }
}

TEST_CASE("measurements: a non-finite entry or a non-positive airspeed is a typed error", "[flightcontrol][eq53]") {
  Measurements m;
  m.airspeed_m_s = 100.0;
  CHECK_NOTHROW(stage_states(m, 9.8));
  m.theta_rad = std::nan("");
  CHECK_THROWS_AS(stage_states(m, 9.8), MeasurementError);
  m.theta_rad = 0.0;
  m.airspeed_m_s = 0.0;
  CHECK_THROWS_WITH(stage_states(m, 9.8), Catch::Contains("airspeed = 0"));
}
