#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/aircraft/units.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::deg_from_rad;
using units::rad_from_deg;

namespace {

namespace ix = plant_index;

PlantConfig without_rss() {
  PlantConfig c;
  c.cg_mac_fraction = baseline_cg_mac_fraction;
  return c;
}

const TrimPoint& rss_trim() {
  static const TrimPoint t = trim_wings_level(PlantConfig{});
  return t;
}

const TrimPoint& baseline_trim() {
  static const TrimPoint t = trim_wings_level(without_rss());
  return t;
}

}  // namespace

// [utest->req~trim~1]
// [utest->dsn~trim-solver~1]
// [utest->dsn~plant-mass~1]
// [utest->dsn~sim-setup-trim~1]
TEST_CASE("Trim: Mach 0.32, 5000 m, wings level, every state rate below 1e-9", "[aircraft][trim]") {
  const TrimPoint& t = rss_trim();
  INFO("alpha " << deg_from_rad(t.alpha_rad) << " deg, stabilator " << deg_from_rad(t.stabilator_rad) << " deg, thrust "
                << t.thrust_N << " N, residuals " << t.residuals.transpose());
  // The paper's trim alpha, to its printed digit (dsn~plant-mass~1).
  CHECK(deg_from_rad(t.alpha_rad) == Approx(11.5).margin(0.005));
  CHECK(deg_from_rad(t.stabilator_rad) == Approx(10.584).margin(0.001));
  CHECK(t.thrust_N == Approx(37955.0).margin(1.0));
  CHECK(t.airspeed_m_s == Approx(102.5746).margin(5e-5));
  CHECK(t.dynamic_pressure_Pa == Approx(3874.18).margin(0.01));
  for (int i = 0; i < 3; ++i) CHECK(std::abs(t.residuals(i)) < 1e-9);
  // Every equation: all state rates but the north position (the flight itself) vanish.
  for (int i = 1; i < ix::size; ++i) {
    INFO("state rate " << i << " = " << t.derivative(i));
    CHECK(std::abs(t.derivative(i)) < 1e-9);
  }
  CHECK(t.derivative(ix::north) == Approx(t.airspeed_m_s));
  // Wings level and symmetric: the lateral rates are exactly zero, theta = alpha, nozzles centred.
  CHECK(t.derivative(ix::v) == 0.0);
  CHECK(t.derivative(ix::p) == 0.0);
  CHECK(t.derivative(ix::r) == 0.0);
  const PlantOutputs o = evaluate_plant(t.config, t.state, t.command).outputs;
  CHECK(o.euler.theta_rad == Approx(t.alpha_rad).epsilon(1e-14));
  CHECK(o.beta_rad == 0.0);
  CHECK(t.command.nozzle_pitch_left_rad == 0.0);
  CHECK(t.config.thrust_N == t.thrust_N);
}

// [utest->req~trim~1]
// [utest->dsn~plant-mass~1]
// [utest->dsn~eq47-unsteady-in-6dof~1]
TEST_CASE("Trim: the plant's weight is the one that trims at 11.5 deg, the unsteady term moves the trim",
          "[aircraft][trim]") {
  const double m = trim_mass_for_alpha_kg(PlantConfig{}, TrimCondition{}, rad_from_deg(11.5));
  CHECK(m / units::kg_per_lb == Approx(42260.7).margin(0.5));
  CHECK(plant_weight_lb == Approx(m / units::kg_per_lb).epsilon(2e-5));
  // Davison's 37,000 lb with Davison's inertias (dsn~plant-mass~1).
  CHECK(plant_mass_properties.ixx_kg_m2 == davison_1992.ixx_kg_m2);
  // The unsteady term is part of the trim: at rest it adds (a + c) alpha = 0.02 alpha to Cm.
  PlantConfig no_lag;
  no_lag.aero.unsteady_pitch = false;
  const TrimPoint t0 = trim_wings_level(no_lag);
  const TrimPoint& t1 = rss_trim();
  CHECK(deg_from_rad(t0.alpha_rad) == Approx(11.571).margin(0.001));
  CHECK(deg_from_rad(t0.stabilator_rad) == Approx(9.996).margin(0.001));
  CHECK(deg_from_rad(t1.stabilator_rad - t0.stabilator_rad) > 0.5);
  // Without RSS the same aircraft trims at a higher alpha with the stabilator trailing edge up.
  const TrimPoint& b = baseline_trim();
  CHECK(deg_from_rad(b.alpha_rad) == Approx(13.813).margin(0.001));
  CHECK(deg_from_rad(b.stabilator_rad) == Approx(-9.729).margin(0.001));
  for (int i = 1; i < ix::size; ++i) CHECK(std::abs(b.derivative(i)) < 1e-9);
}

// [utest->req~trim~1]
// [utest->req~rigid-body-6dof~1]
TEST_CASE("Trim: with no inputs the aircraft holds the trim for 10 s (RK4, 1 ms)", "[aircraft][trim]") {
  // Both configurations are unstable at the trim (RSS: a real root at +1.15/s; no RSS: the thesis
  // CMMQ's anti-damping near 13 deg, +0.41/s), so the residuals of 1e-15 grow by up to e^11.5 = 1e5
  // over 10 s; the tolerances below leave two more orders of magnitude.
  for (const TrimPoint* t : {&rss_trim(), &baseline_trim()}) {
    Eigen::VectorXd x = t->state;
    for (int k = 0; k < 10000; ++k) x = plant_step(t->config, x, t->command, 1e-3);
    const PlantOutputs o = evaluate_plant(t->config, x, t->command).outputs;
    const PlantOutputs o0 = evaluate_plant(t->config, t->state, t->command).outputs;
    CHECK(std::abs(o.alpha_rad - o0.alpha_rad) < 1e-8);
    CHECK(std::abs(o.airspeed_m_s - o0.airspeed_m_s) < 1e-7);
    CHECK(std::abs(o.euler.theta_rad - o0.euler.theta_rad) < 1e-8);
    CHECK(std::abs(o.q_rad_s) < 1e-8);
    CHECK(std::abs(o.altitude_m - 5000.0) < 1e-6);
    CHECK(x(ix::north) == Approx(10.0 * t->airspeed_m_s).epsilon(1e-12));
    CHECK(std::abs(x(ix::x_alpha) - t->state(ix::x_alpha)) < 1e-8);
    CHECK(o.beta_rad == 0.0);
    CHECK(o.p_rad_s == 0.0);
    CHECK(o.r_rad_s == 0.0);
  }
}

// [utest->req~trim~1]
// [utest->req~eq47~1]
// [utest->dsn~eq47-rss~1]
TEST_CASE("Short period: positive pitch stiffness with RSS (unstable), negative without", "[aircraft][trim]") {
  const ShortPeriod rss = linearised_short_period(rss_trim());
  const ShortPeriod base = linearised_short_period(baseline_trim());
  INFO("RSS: stiffness " << rss.pitch_stiffness_per_s2 << ", M_alpha " << rss.M_alpha_per_s2 << ", eigenvalues "
                         << rss.eigenvalues.transpose());
  INFO("no RSS: stiffness " << base.pitch_stiffness_per_s2 << ", M_alpha " << base.M_alpha_per_s2 << ", eigenvalues "
                            << base.eigenvalues.transpose());
  CHECK(rss.pitch_stiffness_per_s2 == Approx(0.818).margin(0.001));
  CHECK(base.pitch_stiffness_per_s2 == Approx(-2.348).margin(0.001));
  // Static instability shows as a real eigenvalue in the right half plane with RSS; without
  // RSS none is real and positive (the complex pair is the thesis CMMQ's anti-damping).
  int real_unstable_rss = 0, real_unstable_base = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(rss.eigenvalues(i).imag()) < 1e-9 && rss.eigenvalues(i).real() > 0.0) ++real_unstable_rss;
    if (std::abs(base.eigenvalues(i).imag()) < 1e-9 && base.eigenvalues(i).real() > 0.0) ++real_unstable_base;
  }
  CHECK(real_unstable_rss == 1);
  CHECK(real_unstable_base == 0);
  // With the unsteady term removed the stiffness is the plain M_alpha, with the same signs.
  PlantConfig no_lag;
  no_lag.aero.unsteady_pitch = false;
  PlantConfig no_lag_base = without_rss();
  no_lag_base.aero.unsteady_pitch = false;
  CHECK(linearised_short_period(trim_wings_level(no_lag)).pitch_stiffness_per_s2 > 0.5);
  CHECK(linearised_short_period(trim_wings_level(no_lag_base)).pitch_stiffness_per_s2 < -2.0);
}

// [utest->req~eq47~1]
// [utest->req~eq48~1]
// [utest->dsn~eq47-unsteady-in-6dof~1]
TEST_CASE("Short period: the 6-DOF truth linearises to eq47's form, with eq48's B and C", "[aircraft][trim]") {
  const TrimPoint& t = rss_trim();
  const ShortPeriod on = linearised_short_period(t);
  TrimPoint same_state = t;
  same_state.config.aero.unsteady_pitch = false;
  const ShortPeriod off = linearised_short_period(same_state);
  const UnsteadyPitchCoefficients k =
      unsteady_pitch_coefficients(t.density_kg_m3, t.airspeed_m_s, t.config.mass_properties.iyy_kg_m2);
  // The x_alpha row is [1, 0, -b1]; dq_dot/dx_alpha = B; the term adds C to dq_dot/dalpha.
  CHECK(on.A(2, 0) == Approx(1.0).epsilon(1e-9));
  CHECK(on.A(2, 1) == Approx(0.0).margin(1e-9));
  CHECK(on.A(2, 2) == Approx(-unsteady_b1_per_s).epsilon(1e-9));
  CHECK(on.M_x_alpha_per_s3 == Approx(k.B_per_s3).epsilon(1e-7));
  CHECK(on.M_alpha_per_s2 - off.M_alpha_per_s2 == Approx(k.C_per_s2).epsilon(1e-6));
  CHECK(off.M_x_alpha_per_s3 == 0.0);
  // Without the term the truth is the baseline: the other entries do not change.
  CHECK(on.M_q_per_s == Approx(off.M_q_per_s).epsilon(1e-9));
  CHECK(on.Z_alpha_per_s == Approx(off.Z_alpha_per_s).epsilon(1e-9));
  // eq47's matrices from the linearised numbers reproduce the Jacobian.
  const Eq47Matrices m = eq47_matrices(eq47_model_of(on));
  CHECK((m.A - on.A).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(m.b(2) == 0.0);
  CHECK(on.b_stabilator(1) < 0.0);  // M_delta: trailing edge down, nose down
}

// [utest->req~trim~1]
// [utest->dsn~trim-solver~1]
TEST_CASE("Trim: a condition the aircraft cannot trim is a typed error with the residuals", "[aircraft][trim]") {
  TrimCondition slow;
  slow.mach = 0.12;
  CHECK_THROWS_AS(trim_wings_level(PlantConfig{}, slow), TrimError);
  CHECK_THROWS_WITH(trim_wings_level(PlantConfig{}, slow), Catch::Contains("trim (req~trim~1) failed") &&
                                                               Catch::Contains("residuals u_dot") &&
                                                               Catch::Contains("Mach 0.12"));
  TrimCondition bad;
  bad.mach = -1.0;
  CHECK_THROWS_AS(trim_wings_level(PlantConfig{}, bad), TrimError);
}

// [utest->req~cli-trim~1]
TEST_CASE("Trim report: the trim point with units, the residuals and the short period", "[aircraft][trim][cli]") {
  const std::string r = format_trim_report(rss_trim(), linearised_short_period(rss_trim()));
  CHECK_THAT(r, Catch::Contains("alpha          11.4998"));
  CHECK_THAT(r, Catch::Contains(" deg\n"));
  CHECK_THAT(r, Catch::Contains("stabilator     10.584"));
  CHECK_THAT(r, Catch::Contains("thrust         37954."));
  CHECK_THAT(r, Catch::Contains(" N (both engines"));
  CHECK_THAT(r, Catch::Contains("V 102.5746 m/s"));
  CHECK_THAT(r, Catch::Contains("residuals      u_dot"));
  CHECK_THAT(r, Catch::Contains("m/s^2"));
  CHECK_THAT(r, Catch::Contains("CG 40.00 % MAC (RSS)"));
  CHECK_THAT(r, Catch::Contains("statically unstable"));
  const std::string b = format_trim_report(baseline_trim(), linearised_short_period(baseline_trim()));
  CHECK_THAT(b, Catch::Contains("CG 25.65 % MAC (no RSS)"));
  CHECK_THAT(b, Catch::Contains("statically stable"));
}
