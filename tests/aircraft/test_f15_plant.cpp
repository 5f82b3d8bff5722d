#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/core/integrators.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::deg_from_rad;
using units::rad_from_deg;

namespace {

namespace ix = plant_index;

const TrimPoint& default_trim() {
  static const TrimPoint t = trim_wings_level(PlantConfig{});
  return t;
}

// The state a perturbation away from the trim: alpha and beta shifted (airspeed kept), body rates set.
Eigen::VectorXd perturbed_state(const TrimPoint& t, double d_alpha, double beta, const Eigen::Vector3d& rates) {
  PlantState s = plant_state_from_vector(t.state);
  s.body.velocity_body_m_s = body_velocity({t.airspeed_m_s, t.alpha_rad + d_alpha, beta});
  s.body.rates_body_rad_s = rates;
  return plant_state_vector(s);
}

Eigen::VectorXd fly(const PlantConfig& c, Eigen::VectorXd x, const Effectors& cmd, double h, int steps) {
  for (int k = 0; k < steps; ++k) x = plant_step(c, x, cmd, h);
  return x;
}

}  // namespace

// [utest->req~rigid-body-6dof~1]
// [utest->req~truth-loads~1]
TEST_CASE("F-15 plant: with symmetric state and inputs, beta, p, r, phi, psi stay zero below 35 deg",
          "[aircraft][plant][property]") {
  const TrimPoint& t = default_trim();
  rc::prop("longitudinal command histories (stabilator, symmetric nozzle pitch) over 3 s", [&] {
    Eigen::VectorXd x = t.state;
    for (int segment = 0; segment < 3; ++segment) {
      Effectors cmd = t.command;
      cmd.stabilator_rad += rad_from_deg(*rc::gen::inRange(-300, 301) / 100.0);
      const double pitch = rad_from_deg(*rc::gen::inRange(-1000, 1001) / 100.0);
      cmd.nozzle_pitch_left_rad = pitch;
      cmd.nozzle_pitch_right_rad = pitch;
      x = fly(t.config, x, cmd, 0.01, 100);
      const PlantEvaluation e = evaluate_plant(t.config, x, cmd);
      RC_PRE(e.outputs.alpha_rad < rad_from_deg(35.0) && e.outputs.alpha_rad > rad_from_deg(-10.0));
      for (int i : {ix::east, ix::v, ix::qx, ix::qz, ix::p, ix::r, ix::aileron, ix::rudder, ix::nozzle_yaw_left,
                    ix::nozzle_yaw_right}) {
        RC_ASSERT(x(i) == 0.0);
      }
      RC_ASSERT(x(ix::stabilator_left) == x(ix::stabilator_right));
      RC_ASSERT(e.outputs.beta_rad == 0.0);
      RC_ASSERT(e.outputs.euler.phi_rad == 0.0);
      RC_ASSERT(e.outputs.euler.psi_rad == 0.0);
    }
  });
  // Above 35 deg the public model's asymmetric CYRB/CNRB terms (req~aero-buildup~1) yaw the
  // aircraft out of the symmetric state by themselves.
  PlantConfig c = t.config;
  const Eigen::VectorXd high = perturbed_state(t, rad_from_deg(45.0) - t.alpha_rad, 0.0, Eigen::Vector3d::Zero());
  const PlantEvaluation e = evaluate_plant(c, high, t.command);
  CHECK(e.derivative(ix::r) != 0.0);
}

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~rigid-body-frames~1]
TEST_CASE("F-15 plant: RK4 converges with fourth order on the full model", "[aircraft][plant]") {
  // Every part moves: alpha, beta, all rates, the lag state, aileron, rudder and one nozzle in
  // each axis; the trajectory stays inside one branch of every fit (10 < alpha < 14.4 deg,
  // 1 < beta < 5 deg, no rate limit reached), where the right-hand side is smooth.
  const TrimPoint& t = default_trim();
  const Eigen::VectorXd x0 = perturbed_state(t, 0.01, rad_from_deg(3.0), Eigen::Vector3d(0.0, 0.01, 0.0));
  Effectors cmd = t.command;
  cmd.aileron_rad = rad_from_deg(0.5);
  cmd.rudder_rad = rad_from_deg(1.0);
  cmd.nozzle_pitch_left_rad = rad_from_deg(2.0);
  cmd.nozzle_yaw_right_rad = rad_from_deg(1.5);
  const double T = 0.5;
  double beta_min = 1e9, beta_max = -1e9, alpha_min = 1e9, alpha_max = -1e9;
  Eigen::VectorXd reference = x0;
  const int fine = 800;
  for (int k = 0; k < fine; ++k) {
    reference = plant_step(t.config, reference, cmd, T / fine);
    const PlantOutputs o = evaluate_plant(t.config, reference, cmd).outputs;
    beta_min = std::min(beta_min, o.beta_rad);
    beta_max = std::max(beta_max, o.beta_rad);
    alpha_min = std::min(alpha_min, o.alpha_rad);
    alpha_max = std::max(alpha_max, o.alpha_rad);
  }
  REQUIRE(deg_from_rad(beta_min) > 1.0);
  REQUIRE(deg_from_rad(beta_max) < 5.0);
  REQUIRE(deg_from_rad(alpha_min) > 10.0);
  REQUIRE(deg_from_rad(alpha_max) < 14.4);
  double errors[3];
  const int steps[3] = {25, 50, 100};
  for (int i = 0; i < 3; ++i) {
    errors[i] = (fly(t.config, x0, cmd, T / steps[i], steps[i]) - reference).cwiseAbs().maxCoeff();
  }
  const double ratio1 = errors[0] / errors[1], ratio2 = errors[1] / errors[2];
  INFO("errors " << errors[0] << ", " << errors[1] << ", " << errors[2] << "; ratios " << ratio1 << ", " << ratio2);
  CHECK(ratio1 > 13.0);
  CHECK(ratio1 < 19.0);
  CHECK(ratio2 > 13.0);
  CHECK(ratio2 < 19.0);
}

// [utest->req~rigid-body-6dof~1]
TEST_CASE("F-15 plant: the derived signals are the derivatives of the flown signals", "[aircraft][plant]") {
  const TrimPoint& t = default_trim();
  const Eigen::VectorXd x0 = perturbed_state(t, 0.02, rad_from_deg(2.0), Eigen::Vector3d(0.05, 0.02, -0.03));
  const Effectors cmd = t.command;
  const PlantEvaluation e0 = evaluate_plant(t.config, x0, cmd);
  const double h = 1e-5;
  const PlantOutputs op = evaluate_plant(t.config, plant_step(t.config, x0, cmd, h), cmd).outputs;
  // Central differences along the trajectory: one step forward and one backward.
  const Eigen::VectorXd back =
      andi::rk4_step([&](const Eigen::VectorXd& y) { return plant_derivative(t.config, y, cmd); }, x0, -h);
  const PlantOutputs ob = evaluate_plant(t.config, back, cmd).outputs;
  CHECK((op.alpha_rad - ob.alpha_rad) / (2 * h) == Approx(e0.outputs.alpha_dot_rad_s).epsilon(1e-6));
  CHECK((op.beta_rad - ob.beta_rad) / (2 * h) == Approx(e0.outputs.beta_dot_rad_s).epsilon(1e-6));
  CHECK((op.airspeed_m_s - ob.airspeed_m_s) / (2 * h) == Approx(e0.outputs.airspeed_dot_m_s2).epsilon(1e-6));
  // Mach, dynamic pressure and the stability-axis rates at the trim.
  const PlantOutputs o = evaluate_plant(t.config, t.state, t.command).outputs;
  CHECK(o.mach == Approx(0.32).epsilon(1e-12));
  CHECK(o.dynamic_pressure_Pa == Approx(t.dynamic_pressure_Pa).epsilon(1e-12));
  CHECK(o.altitude_m == 5000.0);
  CHECK(e0.outputs.p_s_rad_s == Approx(0.05 * std::cos(e0.outputs.alpha_rad) - 0.03 * std::sin(e0.outputs.alpha_rad)));
  CHECK(e0.outputs.r_s_rad_s == Approx(-0.03 * std::cos(e0.outputs.alpha_rad) - 0.05 * std::sin(e0.outputs.alpha_rad)));
}

// [utest->req~rigid-body-6dof~1]
// [utest->req~actuators~1]
// [utest->dsn~actuator-rate-limit-form~1]
TEST_CASE("F-15 plant: the actuators inside the plant respect their limits, too long a step is refused",
          "[aircraft][plant]") {
  const TrimPoint& t = default_trim();
  Effectors cmd = t.command;
  cmd.stabilator_rad = rad_from_deg(-40.0);
  cmd.nozzle_pitch_left_rad = rad_from_deg(-30.0);
  cmd.nozzle_yaw_left_rad = rad_from_deg(30.0);
  Eigen::VectorXd x = t.state;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd next = plant_step(t.config, x, cmd, 0.01);
    CHECK(std::abs(next(ix::stabilator_left) - x(ix::stabilator_left)) <= stabilator_limit.rate_rad_s * 0.01 + 1e-12);
    CHECK(std::abs(next(ix::stabilator_left)) <= stabilator_limit.position_rad + 1e-12);
    CHECK(std::hypot(next(ix::nozzle_pitch_left), next(ix::nozzle_yaw_left)) <= nozzle_limit.position_rad + 1e-12);
    x = next;
  }
  CHECK(deg_from_rad(x(ix::stabilator_left)) == Approx(-25.0).margin(1e-6));
  CHECK(deg_from_rad(x(ix::nozzle_pitch_left)) == Approx(-20.0).margin(1e-6));
  CHECK(x(ix::nozzle_yaw_left) == Approx(0.0).margin(1e-8));
  CHECK_THROWS_AS(plant_step(t.config, t.state, cmd, 0.06), PlantStateError);
}

// [utest->req~rigid-body-6dof~1]
TEST_CASE("F-15 plant: a configuration with a non-finite CG or a negative or non-finite gravity is refused, naming it",
          "[aircraft][plant]") {
  const TrimPoint& t = default_trim();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double cg : {nan, inf}) {
    PlantConfig c = t.config;
    c.cg_mac_fraction = cg;
    CHECK_THROWS_AS(evaluate_plant(c, t.state, t.command), PlantStateError);
    CHECK_THROWS_WITH(plant_derivative(c, t.state, t.command), Catch::Contains("configuration CG [fraction of MAC]") &&
                                                                   Catch::Contains("req~rigid-body-6dof~1"));
  }
  for (const double g : {-9.80665, nan, inf}) {
    PlantConfig c = t.config;
    c.gravity_m_s2 = g;
    CHECK_THROWS_AS(plant_derivative(c, t.state, t.command), PlantStateError);
    CHECK_THROWS_WITH(evaluate_plant(c, t.state, t.command), Catch::Contains("configuration gravity [m/s^2]"));
  }
  // Zero gravity is a usable configuration (the bound is >= 0).
  PlantConfig weightless = t.config;
  weightless.gravity_m_s2 = 0.0;
  CHECK(plant_derivative(weightless, t.state, t.command).allFinite());
}
