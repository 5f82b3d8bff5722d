#include <catch2/catch.hpp>
#include <cmath>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/aircraft/f15_aero_coefficients.hpp"
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/flightcontrol/onboard_model.hpp"
#include "flightcontrol/plant_cases.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
using andi::aircraft::f15::onboard_config_for;
namespace ix = f15::plant_index;
using andi::testing::rad_from_deg;

namespace {

OnboardModelConfig full_scale_config(const f15::PlantConfig& plant) {
  OnboardModelConfig c = onboard_config_for(plant);
  c.assumptions = InversionAssumptions::none();
  return c;
}

struct PlantPoint {
  f15::PlantEvaluation e;
  Measurements m;
  EffectorVector positions;
  EffectorVector rates;
};

PlantPoint plant_point(const f15::PlantConfig& c, const Eigen::VectorXd& x, const f15::Effectors& command) {
  PlantPoint p{f15::evaluate_plant(c, x, command), {}, andi::testing::effector_positions_of(x), {}};
  p.m = andi::testing::ideal_measurements(c, p.e);
  p.rates = andi::testing::effector_rates_of(p.e.derivative);
  return p;
}

// Central difference of a plant output along the state's own motion, x +- eps x_dot: the time
// derivative along the 6-DOF trajectory through x.
template <typename Output>
double derivative_along_motion(const f15::PlantConfig& c, const Eigen::VectorXd& x, const f15::Effectors& cmd,
                               double eps, Output output) {
  const Eigen::VectorXd dx = f15::plant_derivative(c, x, cmd);
  return (output(f15::evaluate_plant(c, x + eps * dx, cmd).outputs) -
          output(f15::evaluate_plant(c, x - eps * dx, cmd).outputs)) /
         (2.0 * eps);
}

}  // namespace

// [utest->req~eq54~1]
// [utest->dsn~eq54-stage1-derivation~1]
TEST_CASE("eq54: the kinematic rows of the full-scale stage 1 equal the plant's derivatives", "[flightcontrol][eq54]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  for (double size : {0.0, 1.0, 2.0}) {
    const Eigen::VectorXd x = andi::testing::perturbed_state(size, 12.0 + 12.0 * size);
    const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
    const StageOneDynamics one = evaluate_onboard_model(full_scale_config(c), p.m, p.positions, p.rates).stage_one;
    CHECK(one.f(0) == Approx(p.e.outputs.alpha_dot_rad_s).margin(1e-13));
    CHECK(one.f(2) == Approx(p.e.outputs.beta_dot_rad_s).margin(1e-13));
    CHECK(one.f(6) == Approx(p.e.outputs.airspeed_dot_m_s2).margin(1e-11));
    for (int row : {0, 2, 4, 5, 6}) CHECK(one.g.row(row).isZero(0.0));
  }
}

// [utest->req~eq54~1]
// [utest->dsn~eq54-stage1-derivation~1]
// [utest->dsn~eq50-stability-axes~1]
TEST_CASE("eq54: the alpha_ddot and beta_ddot rows agree with finite differences along a 6-DOF trajectory",
          "[flightcontrol][eq54]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  Eigen::VectorXd x = andi::testing::perturbed_state(1.5, 25.0);
  const f15::Effectors cmd = andi::testing::moving_command(x);
  for (int k = 0; k <= 40; ++k) {
    if (k % 10 == 0) {
      const PlantPoint p = plant_point(c, x, cmd);
      const StageOneDynamics one = evaluate_onboard_model(full_scale_config(c), p.m, p.positions, p.rates).stage_one;
      const Eigen::Vector3d u1 = andi::testing::plant_stability_accelerations(p.e);
      const double alpha_ddot = one.f(1) + one.g.row(1).dot(u1);
      const double beta_ddot = one.f(3) + one.g.row(3).dot(u1);
      const auto alpha_dot = [](const f15::PlantOutputs& o) { return o.alpha_dot_rad_s; };
      const auto beta_dot = [](const f15::PlantOutputs& o) { return o.beta_dot_rad_s; };
      // Step eps = 1e-5 s: with the fastest motion ~20 rad/s (actuators) the truncation of the
      // central difference is ~(20 eps)^2/6 ~ 7e-9 relative; it is estimated from the data as
      // |D(2 eps) - D(eps)| (three times the error of D(eps)). Rounding: eps_machine |alpha_dot|
      // / eps ~ 1e-12. The model's own partials (central differences, dsn~eq54-stage1-derivation~1)
      // carry ~1e-9 relative of each term; 1e-8 (1 + |value|) covers both.
      const double eps = 1e-5;
      const double Da = derivative_along_motion(c, x, cmd, eps, alpha_dot);
      const double Da2 = derivative_along_motion(c, x, cmd, 2 * eps, alpha_dot);
      const double Db = derivative_along_motion(c, x, cmd, eps, beta_dot);
      const double Db2 = derivative_along_motion(c, x, cmd, 2 * eps, beta_dot);
      INFO("k = " << k << " alpha_ddot " << alpha_ddot << " fd " << Da << " beta_ddot " << beta_ddot << " fd " << Db);
      CHECK(std::abs(alpha_ddot - Da) <= std::abs(Da2 - Da) + 1e-8 * (1.0 + std::abs(Da)));
      CHECK(std::abs(beta_ddot - Db) <= std::abs(Db2 - Db) + 1e-8 * (1.0 + std::abs(Db)));
      // The rows are not trivially satisfied: without the force terms' rates they would miss.
      CHECK(std::abs(Da - u1(1)) > 1e-3);
      // dsn~eq50-stability-axes~1: the stability-axis accelerations are the time derivatives of p_s, r_s.
      const auto p_s = [](const f15::PlantOutputs& o) { return o.p_s_rad_s; };
      const auto r_s = [](const f15::PlantOutputs& o) { return o.r_s_rad_s; };
      CHECK(u1(0) == Approx(derivative_along_motion(c, x, cmd, eps, p_s)).margin(1e-8));
      CHECK(u1(2) == Approx(derivative_along_motion(c, x, cmd, eps, r_s)).margin(1e-8));
    }
    x = f15::plant_step(c, x, cmd, 0.01);
  }
}

// [utest->req~eq55~1]
// [utest->dsn~eq55-stage2-derivation~1]
// [utest->req~eq59~1]
TEST_CASE("eq55: the full-scale stage 2 at the positions equals the plant's stability-axis accelerations",
          "[flightcontrol][eq55]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  for (double size : {0.0, 1.0, 2.0}) {
    const Eigen::VectorXd x = andi::testing::perturbed_state(size, 12.0 + 12.0 * size);
    const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
    const StageTwoModel two = evaluate_onboard_model(full_scale_config(c), p.m, p.positions, p.rates).stage_two;
    const Eigen::Vector3d truth = andi::testing::plant_stability_accelerations(p.e);
    // Same loads, inertia and rotation: rounding of A and B delta (~1 rad/s^2 each) only.
    CHECK((two.A + two.B * p.positions - truth).norm() <= 1e-12 * (1.0 + truth.norm() + two.A.norm()));
  }
}

// [utest->req~eq58~1]
// [utest->dsn~eq57-control-affine~1]
// [utest->req~eq59~1]
TEST_CASE("eq58: A + B u2 matches the onboard nonlinear moments to second order about the positions",
          "[flightcontrol][eq58]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 20.0);
  const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
  const OnboardModelConfig full = full_scale_config(c);
  const StageTwoModel two = evaluate_onboard_model(full, p.m, p.positions, p.rates).stage_two;
  EffectorVector direction;
  direction << 1.0, -0.5, 0.7, -1.0, 0.8, -0.6, -0.9, 0.4;
  direction *= rad_from_deg(2.0);  // no component crosses zero (the |delta_r| kink) or a limit
  const auto expansion_error = [&](double t) {
    const EffectorVector u2 = p.positions + t * direction;
    return (two.A + two.B * u2 - onboard_stability_accelerations(full, p.m, u2)).norm();
  };
  // Exact at the linearisation point (rounding), then quadratic: halving the step quarters the error.
  CHECK(expansion_error(0.0) <= 1e-12 * (1.0 + two.A.norm()));
  const double e1 = expansion_error(1.0), e2 = expansion_error(0.5), e4 = expansion_error(0.25);
  INFO("errors " << e1 << " " << e2 << " " << e4);
  CHECK(e1 > 1e-6);  // the model is really nonlinear there
  CHECK(e1 / e2 == Approx(4.0).epsilon(0.25));
  CHECK(e2 / e4 == Approx(4.0).epsilon(0.25));

  // With the assumptions applied, A + B u2hat is the onboard model at the positions minus the
  // cross-damping terms that assumption 6 removes (eq59).
  const OnboardModelConfig simplified = onboard_config_for(c);
  const OnboardEvaluation ev = evaluate_onboard_model(simplified, p.m, p.positions, p.rates);
  const Eigen::Vector3d at_positions = onboard_stability_accelerations(simplified, p.m, p.positions);
  const Eigen::Vector3d removed(ev.cross_damping_roll_rad_s2, 0.0, ev.cross_damping_yaw_rad_s2);
  CHECK((ev.stage_two.A + ev.stage_two.B * p.positions + removed - at_positions).norm() <=
        1e-12 * (1.0 + at_positions.norm() + ev.stage_two.A.norm()));
  CHECK(removed.norm() > 1e-4);
}

// [utest->req~eq60~1]
// [utest->dsn~eq60-effectiveness-entries~1]
TEST_CASE("eq60: each entry of the full-scale B agrees with finite differences of the onboard accelerations",
          "[flightcontrol][eq60]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 30.0);
  SECTION("inside the limits") {}
  SECTION("rudder saturated at the aerodynamic model's 30 deg validity limit") { x(ix::rudder) = rad_from_deg(30.0); }
  const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
  const OnboardModelConfig full = full_scale_config(c);
  const EffectivenessMatrix B = evaluate_onboard_model(full, p.m, p.positions, p.rates).stage_two.B;
  for (int j = 0; j < effector::count; ++j) {
    // Second-order one-sided differences into the inside (so that the rudder at its limit is
    // differentiated on the side the model is defined), steps h and h/2 with h = 1e-3 rad:
    // D(h/2) carries an error of about |D(h) - D(h/2)| / 3, the tolerance is three times that
    // plus rounding eps |s| / h ~ 1e-12.
    const auto one_sided = [&](double h) {
      EffectorVector e1 = p.positions, e2 = p.positions;
      e1(j) -= h;
      e2(j) -= 2 * h;
      return Eigen::Vector3d((3.0 * onboard_stability_accelerations(full, p.m, p.positions) -
                              4.0 * onboard_stability_accelerations(full, p.m, e1) +
                              onboard_stability_accelerations(full, p.m, e2)) /
                             (2.0 * h));
    };
    const Eigen::Vector3d D = one_sided(1e-3), D2 = one_sided(5e-4);
    INFO("effector " << effector_names[static_cast<size_t>(j)] << " B " << B.col(j).transpose() << " fd "
                     << D2.transpose());
    CHECK((B.col(j) - D2).norm() <= (D - D2).norm() + 1e-9 * (1.0 + D2.norm()));
  }
}

// [utest->req~eq60~1]
// [utest->dsn~eq60-b-matrix-typo~1]
// [utest->dsn~eq60-effectiveness-entries~1]
// [utest->dsn~eq60-tvc-model~1]
// [utest->req~eq57~1]
// [utest->dsn~eq62-effector-signs~1]
TEST_CASE("eq60: B-hat at trim has the corrected zero pattern, the signs and the closed-form entries",
          "[flightcontrol][eq60][eq57]") {
  const f15::TrimPoint& t = andi::testing::default_trim();
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const PlantPoint p = plant_point(c, t.state, t.command);
  const OnboardModelConfig config = onboard_config_for(c);
  const EffectivenessMatrix B = inversion_model(config, p.m, p.positions, p.rates).B;
  namespace e = effector;
  // Zero pattern of eq60 as corrected: exact zeros.
  const std::pair<int, Eigen::Index> zeros[] = {{0, e::stabilator},
                                                {0, e::rudder},
                                                {0, e::nozzle_yaw_left},
                                                {0, e::nozzle_yaw_right},
                                                {1, e::aileron},
                                                {1, e::differential_stabilator},
                                                {1, e::rudder},
                                                {1, e::nozzle_yaw_left},
                                                {1, e::nozzle_yaw_right},
                                                {2, e::aileron},
                                                {2, e::stabilator},
                                                {2, e::nozzle_pitch_left},
                                                {2, e::nozzle_pitch_right}};
  for (const auto& [row, col] : zeros) {
    CHECK(B(row, col) == 0.0);
  }
  // Signs (dsn~eq62-effector-signs~1), and the two nozzles' opposite roll and equal pitch and yaw
  // power at centred nozzles (dsn~eq60-b-matrix-typo~1).
  CHECK(B(0, e::aileron) > 0.0);
  CHECK(B(0, e::differential_stabilator) > 0.0);
  CHECK(B(0, e::nozzle_pitch_left) > 0.0);
  CHECK(B(0, e::nozzle_pitch_right) == Approx(-B(0, e::nozzle_pitch_left)).epsilon(1e-9));
  CHECK(B(1, e::stabilator) < 0.0);
  CHECK(B(1, e::nozzle_pitch_left) < 0.0);
  CHECK(B(1, e::nozzle_pitch_right) == Approx(B(1, e::nozzle_pitch_left)).epsilon(1e-9));
  CHECK(B(2, e::rudder) < 0.0);
  CHECK(B(2, e::nozzle_yaw_left) < 0.0);
  CHECK(B(2, e::nozzle_yaw_right) == Approx(B(2, e::nozzle_yaw_left)).epsilon(1e-9));

  // Closed forms with I_xz = 0 (dsn~eq60-effectiveness-entries~1, dsn~eq60-tvc-model~1). Relative
  // 1e-9: the central differences of the code are exact for the aileron (linear in delta_a) and
  // carry h^2/6 ~ 6e-12 for the nozzles' sines and cosines; rounding eps |M| / h ~ 1e-12.
  const double alpha = p.m.alpha_rad, ca = std::cos(alpha), sa = std::sin(alpha);
  const double rho = andi::aircraft::atmosphere_at_geometric_altitude(p.m.altitude_m).density_kg_m3;
  const double qbar = 0.5 * rho * p.m.airspeed_m_s * p.m.airspeed_m_s;
  const f15::MassProperties& mp = config.mass_properties;
  const double L_da = qbar * f15::wing_area_m2 * f15::wing_span_m * f15::cldad(alpha, t.stabilator_rad) * 180.0 / M_PI;
  CHECK(B(0, e::aileron) == Approx(ca * L_da / mp.ixx_kg_m2).epsilon(1e-9));
  const Eigen::Vector3d r_left = f15::nozzle_position_from_cg(f15::EngineSide::left, c.engines, f15::cg_station_m(c));
  const double T_i = 0.5 * c.thrust_N;
  CHECK(B(0, e::nozzle_pitch_left) == Approx(ca * (-r_left(1)) * T_i / mp.ixx_kg_m2).epsilon(1e-9));
  CHECK(B(1, e::nozzle_pitch_left) == Approx(r_left(0) * T_i / mp.iyy_kg_m2).epsilon(1e-9));
  CHECK(B(2, e::nozzle_yaw_left) ==
        Approx(-sa * (-r_left(2) * T_i) / mp.ixx_kg_m2 + ca * r_left(0) * T_i / mp.izz_kg_m2).epsilon(1e-9));

  // eq64's T_a (written out here as the test's oracle): B T_a is lower triangular with the
  // diagonal of eq64's reading.
  const double Sp = 0.6, Sa = 0.3, Sb = 0.8;
  AllocationMatrix Ta = AllocationMatrix::Zero();
  Ta(e::aileron, 0) = 1.0;
  Ta(e::stabilator, 1) = 1.0;
  Ta(e::differential_stabilator, 0) = 0.5;
  Ta(e::rudder, 2) = 1.0;
  Ta(e::nozzle_pitch_left, 0) = Sp;
  Ta(e::nozzle_pitch_left, 1) = Sa;
  Ta(e::nozzle_yaw_left, 2) = Sb;
  Ta(e::nozzle_pitch_right, 0) = -Sp;
  Ta(e::nozzle_pitch_right, 1) = Sa;
  Ta(e::nozzle_yaw_right, 2) = Sb;
  const Eigen::Matrix3d BT = B * Ta;
  const double scale = BT.norm();
  CHECK(std::abs(BT(0, 1)) <= 1e-9 * scale);
  CHECK(BT(0, 2) == 0.0);
  CHECK(BT(1, 0) == 0.0);
  CHECK(BT(1, 2) == 0.0);
  CHECK(BT(2, 1) == 0.0);
  CHECK(BT(0, 0) ==
        Approx(B(0, e::aileron) + 0.5 * B(0, e::differential_stabilator) + 2 * Sp * B(0, e::nozzle_pitch_left)));
  CHECK(BT(1, 1) == Approx(B(1, e::stabilator) + 2 * Sa * B(1, e::nozzle_pitch_left)));

  // eq57: the conventional 3x3 block is diagonal.
  Eigen::Matrix3d B3;
  B3 << B.col(e::aileron), B.col(e::stabilator), B.col(e::rudder);
  CHECK(B3.isDiagonal(0.0));
}

// [utest->req~eq56~1]
// [utest->dsn~eq56-g-matrix~1]
// [utest->dsn~eq49-stage1-output~1]
TEST_CASE("eq56: G-hat is exactly the printed matrix, with -tan(beta), at any state", "[flightcontrol][eq56]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  for (double size : {0.0, 0.7, 1.5, 3.0}) {
    const Eigen::VectorXd x = andi::testing::perturbed_state(size, 5.0 + 15.0 * size);
    const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
    const InversionModel model = inversion_model(onboard_config_for(c), p.m, p.positions, p.rates);
    Eigen::Matrix3d printed;
    printed << 1, 0, 0, -std::tan(p.m.beta_rad), 1, 0, 0, 0, -1;
    CHECK(model.G == printed);
    CHECK(model.F(0) == 0.0);
    Eigen::Matrix3d G_inverse;
    G_inverse << 1, 0, 0, std::tan(p.m.beta_rad), 1, 0, 0, 0, -1;
    CHECK((model.G * G_inverse - Eigen::Matrix3d::Identity()).isZero(1e-15));
  }
}

// [utest->req~eq56~1]
// [utest->dsn~eq56-fhat~1]
// [utest->dsn~inv-asm-reading~1]
TEST_CASE("eq56: F-hat + G-hat u1 is the time derivative of the simplified alpha_dot, beta_dot along the motion",
          "[flightcontrol][eq56]") {
  // The oracle composes the simplified relations from onboard_loads() directly: alpha_dot =
  // q - p_s tan(beta) + (-a_x sin(alpha) + a_z cos(alpha)) / V and beta_dot = -r_s + a_y / V
  // (assumption 1) with the forces at the estimated positions (3, 4), V and altitude held (5),
  // a_x, a_z at the initial beta, a_y at the initial alpha, the forces at the initial rates (4),
  // every other argument moving linearly with its rate; then differentiates them in time.
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const OnboardModelConfig config = onboard_config_for(c);
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 22.0);
  const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
  const OnboardEvaluation ev = evaluate_onboard_model(config, p.m, p.positions, p.rates);
  const StageStates& s = ev.states;
  const Eigen::Vector3d u1(0.3, -0.2, 0.15);
  const double ca = std::cos(p.m.alpha_rad), sa = std::sin(p.m.alpha_rad);
  const double p_dot = ca * (u1(0) - s.alpha_dot_rad_s * s.r_s_rad_s) - sa * (u1(2) + s.alpha_dot_rad_s * s.p_s_rad_s);
  const double r_dot = sa * (u1(0) - s.alpha_dot_rad_s * s.r_s_rad_s) + ca * (u1(2) + s.alpha_dot_rad_s * s.p_s_rad_s);
  const auto simplified_rates = [&](double t) {
    Measurements mt = p.m;
    mt.alpha_rad += t * s.alpha_dot_rad_s;
    mt.beta_rad += t * s.beta_dot_rad_s;
    mt.phi_rad += t * s.phi_dot_rad_s;
    mt.theta_rad += t * s.theta_dot_rad_s;
    mt.p_rad_s += t * p_dot;
    mt.q_rad_s += t * u1(1);
    mt.r_rad_s += t * r_dot;
    Measurements longitudinal = p.m, lateral = p.m;  // forces at frozen beta / alpha and rates
    longitudinal.alpha_rad = mt.alpha_rad;
    lateral.beta_rad = mt.beta_rad;
    const double mass = config.mass_properties.mass_kg;
    const Eigen::Vector3d g = gravity_body_m_s2(mt.phi_rad, mt.theta_rad, config.gravity_m_s2);
    const Eigen::Vector3d a_lon = onboard_loads(config, longitudinal, p.positions).force_N / mass + g;
    const Eigen::Vector3d a_lat = onboard_loads(config, lateral, p.positions).force_N / mass + g;
    const double a = mt.alpha_rad, V = p.m.airspeed_m_s;
    const double p_s = mt.p_rad_s * std::cos(a) + mt.r_rad_s * std::sin(a);
    const double r_s = mt.r_rad_s * std::cos(a) - mt.p_rad_s * std::sin(a);
    // (3): the thrust of the estimated nozzles replaced by that of centred ones (T along body x).
    EffectorVector centred = p.positions;
    centred.tail<4>().setZero();
    const Eigen::Vector3d tvc_removed =
        (onboard_loads(config, p.m, centred).force_N - onboard_loads(config, p.m, p.positions).force_N) / mass;
    const Eigen::Vector3d lon = a_lon + tvc_removed, lat = a_lat + tvc_removed;
    return Eigen::Vector2d(
        mt.q_rad_s - p_s * std::tan(mt.beta_rad) + (-lon(0) * std::sin(a) + lon(2) * std::cos(a)) / V,
        -r_s + lat(1) / V);
  };
  // Step 1e-4 s; truncation (|rates| ~ 0.5 rad/s, so ~(0.5e-4)^2/6 ~ 4e-10 relative) estimated
  // from D(2 eps) - D(eps); rounding eps_machine / 1e-4 ~ 1e-12; the model's partials ~1e-9.
  const auto D = [&](double eps) {
    return Eigen::Vector2d((simplified_rates(eps) - simplified_rates(-eps)) / (2 * eps));
  };
  const Eigen::Vector2d D1 = D(1e-4), D2 = D(2e-4);
  const Eigen::Vector3d y1_dot = ev.inversion.F + ev.inversion.G * u1;
  INFO("model " << y1_dot.transpose() << " fd " << D1.transpose());
  CHECK(y1_dot(0) == u1(0));
  CHECK(std::abs(y1_dot(1) - D1(0)) <= (D2 - D1).norm() + 1e-8 * (1.0 + std::abs(D1(0))));
  CHECK(std::abs(y1_dot(2) - D1(1)) <= (D2 - D1).norm() + 1e-8 * (1.0 + std::abs(D1(1))));
}

// [utest->req~inv-asm~1]
// [utest->dsn~inv-asm-reading~1]
TEST_CASE("inv-asm: every assumption changes nothing where its neglected quantity is zero, and something elsewhere",
          "[flightcontrol][inv-asm]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const f15::TrimPoint& t = andi::testing::default_trim();
  const auto with_only = [&](int k) {
    OnboardModelConfig o = onboard_config_for(c);
    o.assumptions = InversionAssumptions::none();
    bool* flags[] = {&o.assumptions.small_sideslip,          &o.assumptions.zero_ixz,
                     &o.assumptions.no_thrust_vector_forces, &o.assumptions.no_surface_forces,
                     &o.assumptions.constant_airspeed,       &o.assumptions.no_cross_effectiveness};
    if (k >= 0) *flags[k] = true;
    return o;
  };
  const auto outputs = [&](const OnboardModelConfig& o, const PlantPoint& p, const Eigen::Vector3d& u1) {
    const InversionModel m = inversion_model(o, p.m, p.positions, p.rates);
    Eigen::Matrix<double, 6, 1> y;
    y << m.F + m.G * u1, m.A + m.B * p.positions;
    return y;
  };
  // At the trim (beta = beta_dot = 0, p = r = 0, nozzles centred and at rest, surfaces at rest,
  // V_dot = 0 to the trim's residual 1e-10, no lateral forces or moments) with a pitch-only u1,
  // each assumption neglects exactly zero.
  const PlantPoint trim = plant_point(c, t.state, t.command);
  const Eigen::Vector3d pitch_only(0.0, 0.2, 0.0);
  const auto reference = outputs(with_only(-1), trim, pitch_only);
  for (int k = 0; k < 6; ++k) {
    INFO("assumption " << k + 1);
    CHECK((outputs(with_only(k), trim, pitch_only) - reference).norm() <= 1e-8 * (1.0 + reference.norm()));
  }
  // At a perturbed state, each one removes something.
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 20.0);
  const PlantPoint moving = plant_point(c, x, andi::testing::moving_command(x));
  const Eigen::Vector3d u1(0.3, -0.2, 0.15);
  const auto full = outputs(with_only(-1), moving, u1);
  for (int k = 0; k < 6; ++k) {
    INFO("assumption " << k + 1);
    CHECK((outputs(with_only(k), moving, u1) - full).norm() > 1e-6);
  }
}

// [utest->req~eq49~1]
TEST_CASE("eq49: the output selections pick y1 and y2 from the joint stage state, and C b is 3x3",
          "[flightcontrol][eq49]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0);
  const PlantPoint p = plant_point(c, x, andi::testing::moving_command(x));
  const OnboardEvaluation ev = evaluate_onboard_model(onboard_config_for(c), p.m, p.positions, p.rates);
  const JointStageState xj = joint_stage_state(p.m, ev.states);
  CHECK(stage_one_output_selection() * xj == ev.states.y1());
  CHECK(stage_two_output_selection() * ev.states.x2() == ev.states.y2());
  static_assert(decltype(stage_one_output_selection() *
                         Eigen::Matrix<double, joint_stage_state_size, 3>())::RowsAtCompileTime == 3);
  static_assert(decltype(stage_one_output_selection() *
                         Eigen::Matrix<double, joint_stage_state_size, 3>())::ColsAtCompileTime == 3);
  CHECK(xj(0) == p.m.alpha_rad);
  CHECK(xj(6) == p.m.airspeed_m_s);
}

TEST_CASE("onboard model: a non-finite effector estimate is a typed error", "[flightcontrol][eq57]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const PlantPoint p = plant_point(c, andi::testing::default_trim().state, andi::testing::default_trim().command);
  EffectorVector bad = p.positions;
  bad(effector::rudder) = std::nan("");
  CHECK_THROWS_AS(inversion_model(onboard_config_for(c), p.m, bad, p.rates), OnboardModelError);
  CHECK_THROWS_WITH(inversion_model(onboard_config_for(c), p.m, p.positions, bad), Catch::Contains("delta_r"));
}
