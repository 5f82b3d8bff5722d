#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>

#include "andi/design/f15_channels.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/matrix_exponential.hpp"
#include "design/design_cases.hpp"

using namespace andi::design;
using andi::testing::generate_design;
using andi::testing::GeneratedDesign;
using andi::testing::kEps;
using andi::testing::max_real_part;
using andi::testing::random_vector;
using andi::testing::spectrum_residual;

// [utest->req~eq24~1]
// [utest->req~eq25~1]
// [utest->dsn~eq24-dimensions~1]
// [utest->dsn~eq25-companion-coefficients~1]
TEST_CASE("eq24, eq25: companion blocks with the generated poles, unit DC gain, A_M Hurwitz",
          "[design][reference-model][property]") {
  rc::prop("m = 1..4, r_i = 1..4, real and complex poles", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const Eigen::Index n = model.r.total(), m = model.r.channels();
    RC_ASSERT(model.A_M.rows() == n);
    RC_ASSERT(model.A_M.cols() == n);
    RC_ASSERT(model.B_M.rows() == n);
    RC_ASSERT(model.B_M.cols() == m);
    Eigen::MatrixXd expected_A = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd expected_B = Eigen::MatrixXd::Zero(n, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXd& a = model.channels[static_cast<std::size_t>(i)].a;
      const Eigen::Index o = model.r.offset(i), r = model.r.order(i);
      for (Eigen::Index j = 0; j + 1 < r; ++j) expected_A(o + j, o + j + 1) = 1.0;
      for (Eigen::Index j = 0; j < r; ++j) expected_A(o + r - 1, o + j) = -a(j);
      expected_B(o + r - 1, i) = a(0);
      // The block's characteristic polynomial has the generated roots. The coefficients were
      // multiplied out with rounding, so the residual is bounded by rounding of the product
      // and of the coefficients: a few r^2 eps times prod (||A_Mi|| + |lambda_j|).
      const auto check = spectrum_residual(model.A_M.block(o, o, r, r), g.poles[static_cast<std::size_t>(i)]);
      RC_ASSERT(check.residual <= 32.0 * static_cast<double>(r * r) * kEps * check.scale);
      // Hurwitz: the eigenvalues sit near the generated poles, whose real parts are <= -0.1;
      // a 4-fold cluster moves by at most ~(eps ||A||)^(1/4) ~ 1e-3, well inside the margin.
      RC_ASSERT(max_real_part(channel_poles(model, i)) < -0.05);
    }
    RC_ASSERT(model.A_M == expected_A);
    RC_ASSERT(model.B_M == expected_B);
    // Unit DC gain: y_M = (y_c, 0, ..., 0) per channel is an equilibrium. The last row is
    // -a_1 y_c + a_1 y_c, zero up to one rounding of a_1 y_c (exactly zero without FMA).
    const Eigen::VectorXd y_c = random_vector(m, g.seed + 7, 2.0);
    const Eigen::VectorXd y_ss = initial_reference_state(model.r, y_c);
    Eigen::VectorXd rate = reference_model_derivative(model, y_ss, y_c);
    for (Eigen::Index i = 0; i < m; ++i) {
      RC_ASSERT(std::abs(rate(model.r.last(i))) <=
                2.0 * kEps * std::abs(model.channels[static_cast<std::size_t>(i)].a(0) * y_c(i)));
      rate(model.r.last(i)) = 0.0;
    }
    RC_ASSERT(rate.isZero(0.0));
  });
}

// [utest->req~eq25~1]
// [utest->req~eq23~1]
// [utest->dsn~eq25-companion-coefficients~1]
TEST_CASE("eq25: named constructors, and refusal of non-Hurwitz models naming channel and poles",
          "[design][reference-model]") {
  CHECK(ChannelModel::first_order(0.5).a == Eigen::VectorXd::Constant(1, 2.0));
  CHECK(ChannelModel::second_order(3.0, 1.5).a == Eigen::Vector2d(9.0, 9.0));
  CHECK(ChannelModel::second_order(2.0, 0.25).a == Eigen::Vector2d(4.0, 1.0));
  CHECK_THROWS_AS(ChannelModel::first_order(0.0), DesignError);
  CHECK_THROWS_WITH(ChannelModel::first_order(-0.3), Catch::Contains("tau = -0.3"));
  CHECK_THROWS_AS(ChannelModel::second_order(-3.0, -1.5), DesignError);  // same a, but omega_n < 0
  CHECK_THROWS_AS(ChannelModel::second_order(3.0, std::nan("")), DesignError);

  // zeta = 0: poles +-3i on the imaginary axis, in channel 2 of 3.
  try {
    reference_model(
        {ChannelModel::first_order(0.3), ChannelModel::second_order(3.0, 0.0), ChannelModel::second_order(3.0, 1.5)});
    FAIL("no exception");
  } catch (const NotHurwitzDesignError& e) {
    REQUIRE(e.channel.has_value());
    CHECK(*e.channel == 1);
    REQUIRE(e.poles.size() == 2);
    CHECK(std::abs(e.poles[0].imag()) == Approx(3.0));
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("channel 2 of 3") && Catch::Contains("req~eq23~1") && Catch::Contains("0 + 3i"));
  }
  // An unstable real pole in a third-order channel: s^3 + s^2 - s - 1 = (s - 1)(s + 1)^2.
  try {
    reference_model({ChannelModel{Eigen::Vector3d(-1.0, -1.0, 1.0)}});
    FAIL("no exception");
  } catch (const NotHurwitzDesignError& e) {
    REQUIRE(e.poles.size() == 1);
    CHECK(e.poles[0].real() == Approx(1.0));
    CHECK(*e.channel == 0);
  }
  CHECK_THROWS_AS(reference_model({}), DimensionError);
  CHECK_THROWS_AS(reference_model({ChannelModel{Eigen::VectorXd(0)}}), DesignError);
  CHECK_THROWS_AS(reference_model({ChannelModel{Eigen::Vector2d(1.0, std::nan(""))}}), DesignError);
}

// [utest->req~eq23~1]
// [utest->dsn~eq23-hedge-input~1]
TEST_CASE(
    "eq23: the derivative is A_M y_M + B_M y_c, a zero hedge gives it bitwise, the hedge enters the "
    "highest derivative only",
    "[design][reference-model][property]") {
  rc::prop("generated designs, states, commands and hedges", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const Eigen::Index n = model.r.total(), m = model.r.channels();
    const Eigen::VectorXd y_M = random_vector(n, g.seed + 1, 2.0);
    const Eigen::VectorXd y_c = random_vector(m, g.seed + 2, 2.0);
    const Eigen::VectorXd nu_h = random_vector(m, g.seed + 3, 5.0);
    const Eigen::VectorXd unhedged = reference_model_derivative(model, y_M, y_c);

    // An independent evaluation of eq23 from the coefficients: y_M_i^(j+1) below the last
    // row, -sum_j a_ij y_M_i^(j) + a_i1 y_c_i in it. A dot product of r_i + 1 terms differs
    // from another summation order by at most 2 (r_i + 1) eps times the sum of |terms|.
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXd& a = model.channels[static_cast<std::size_t>(i)].a;
      const Eigen::Index r = model.r.order(i);
      for (Eigen::Index j = 0; j + 1 < r; ++j) RC_ASSERT(unhedged(model.r.index(i, j)) == y_M(model.r.index(i, j + 1)));
      double expected = a(0) * y_c(i), magnitude = std::abs(a(0) * y_c(i));
      for (Eigen::Index j = 0; j < r; ++j) {
        expected -= a(j) * y_M(model.r.index(i, j));
        magnitude += std::abs(a(j) * y_M(model.r.index(i, j)));
      }
      RC_ASSERT(std::abs(unhedged(model.r.last(i)) - expected) <= 2.0 * static_cast<double>(r + 1) * kEps * magnitude);
    }

    // Zero hedge: eq23 exactly.
    const Eigen::VectorXd zero_hedge = reference_model_derivative(model, y_M, y_c, Eigen::VectorXd::Zero(m));
    RC_ASSERT(zero_hedge == unhedged);

    // A hedge: -B nu_h, the highest derivative of each channel minus nu_h_i (one subtraction).
    const Eigen::VectorXd hedged = reference_model_derivative(model, y_M, y_c, nu_h);
    Eigen::VectorXd expected = unhedged;
    for (Eigen::Index i = 0; i < m; ++i) expected(model.r.last(i)) = unhedged(model.r.last(i)) - nu_h(i);
    RC_ASSERT(hedged == expected);
    RC_ASSERT(hedged != unhedged);
  });
  const ReferenceModel model = f15_reference_model();
  CHECK_THROWS_WITH(
      reference_model_derivative(model, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2)),
      Catch::Contains("nu_h has 2 entries, expected 3") && Catch::Contains("dsn~eq23-hedge-input~1"));
  CHECK_THROWS_WITH(reference_model_derivative(model, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(3)),
                    Catch::Contains("y_M has 4 entries, expected 5"));
}

// [utest->req~ref-models~1]
// [utest->req~eq23~1]
TEST_CASE("ref-models: F-15 poles, unit DC gain, and a constant hedge shifting the steady state by -nu_h / a_i1",
          "[design][reference-model][f15]") {
  const ReferenceModel model = f15_reference_model();
  REQUIRE(model.r.orders() == std::vector<Eigen::Index>{1, 2, 2});
  const auto roll = channel_poles(model, kRollChannel);
  REQUIRE(roll.size() == 1);
  CHECK(roll[0].real() == Approx(-10.0 / 3.0).epsilon(1e-15));
  for (const Eigen::Index i : {kPitchChannel, kDirectionalChannel}) {
    auto poles = channel_poles(model, i);
    REQUIRE(poles.size() == 2);
    std::sort(poles.begin(), poles.end(), [](auto x, auto y) { return x.real() < y.real(); });
    // s^2 + 9 s + 9: -(9 +- sqrt(45)) / 2 = -7.854, -1.146 rad/s (eigenvalue solver accuracy).
    CHECK(poles[0].real() == Approx(-(9.0 + std::sqrt(45.0)) / 2.0).epsilon(1e-13));
    CHECK(poles[1].real() == Approx(-(9.0 - std::sqrt(45.0)) / 2.0).epsilon(1e-13));
    CHECK(poles[0].imag() == 0.0);
  }

  // Steady state of A_M y + B_M y_c - B nu_h = 0: y_i = y_c_i - nu_h_i / a_i1, derivatives 0.
  const Eigen::Vector3d y_c(0.4, 0.7, 0.0);
  const Eigen::Vector3d nu_h(0.5, -0.9, 0.3);
  const Eigen::Vector3d a1(1.0 / 0.3, 9.0, 9.0);
  const Eigen::VectorXd y_ss = initial_reference_state(model.r, y_c - nu_h.cwiseQuotient(a1));
  // Each last row is -a_1 (y_c - nu_h / a_1) + a_1 y_c - nu_h: a few roundings of terms <= 7.
  CHECK(reference_model_derivative(model, y_ss, y_c, nu_h).cwiseAbs().maxCoeff() <= 16.0 * kEps * 7.0);
  CHECK(reference_model_derivative(model, y_ss, y_c).cwiseAbs().maxCoeff() > 0.1);  // the hedge is what holds it

  // The Euler-discrete model converges to the same point (spectral radius 0.98854, so 2000
  // frames shrink the initial distance ~1 by 0.98854^2000 < 1e-9 times the eigenvector
  // condition number, which is modest for these well-separated real poles).
  Eigen::VectorXd y = Eigen::VectorXd::Zero(5);
  for (int k = 0; k < 2000; ++k) y = reference_model_step(model, y, y_c, nu_h, kControllerPeriod);
  CHECK((y - y_ss).cwiseAbs().maxCoeff() < 1e-9);
}

// [utest->dsn~sim-setup-controller-discretization~1]
TEST_CASE(
    "controller discretization: forward Euler on the F-15 reference models is stable and within 0.7 % of "
    "the continuous step response",
    "[design][reference-model][discretization]") {
  const ReferenceModel model = f15_reference_model();
  const double T = kControllerPeriod;
  // The spectral radius is set by the slowest pole, -1.146 rad/s: 1 - 0.01146 = 0.98854. The
  // fastest, -7.854 rad/s, gives 1 - 0.07854 = 0.92146, far from -1 (Euler's limit for a real
  // pole is lambda > -2 / T = -200 rad/s).
  CHECK(require_forward_euler_stable(model.A_M, T, "F-15 reference model") ==
        Approx(1.0 - T * (9.0 - std::sqrt(45.0)) / 2.0).epsilon(1e-12));

  // The step is y + T y_dot.
  const Eigen::VectorXd y0 = (Eigen::VectorXd(5) << 0.1, -0.2, 0.3, 0.05, -0.4).finished();
  const Eigen::Vector3d y_c(1.0, 1.0, 1.0), nu_h(0.2, -0.1, 0.0);
  CHECK(reference_model_step(model, y0, y_c, nu_h, T) == y0 + T * reference_model_derivative(model, y0, y_c, nu_h));

  // Unit step from rest against the exact solution y(t_k) = y_ss + e^{A_M t_k} (y0 - y_ss)
  // (the command is constant, so this is the continuous model sampled). Largest sampled
  // difference, computed once: 0.0062 (roll, t = 0.3 s) and 0.0024 (pitch, t = 0.94 s) of
  // the step: Euler's half-frame lag of a 0.3 s and a 0.13 s mode.
  const Eigen::VectorXd y_ss = initial_reference_state(model.r, y_c);
  const Eigen::MatrixXd Phi = andi::linalg::matrix_exponential(model.A_M * T);
  Eigen::VectorXd euler = Eigen::VectorXd::Zero(5), exact = Eigen::VectorXd::Zero(5);
  double worst_roll = 0.0, worst_pitch = 0.0;
  for (int k = 0; k < 1000; ++k) {
    euler = reference_model_step(model, euler, y_c, Eigen::Vector3d::Zero(), T);
    exact = y_ss + Phi * (exact - y_ss);
    worst_roll = std::max(worst_roll, std::abs(euler(0) - exact(0)));
    worst_pitch = std::max(worst_pitch, std::abs(euler(1) - exact(1)));
  }
  CHECK(worst_roll < 0.007);
  CHECK(worst_roll > 0.005);
  CHECK(worst_pitch < 0.003);
  CHECK(worst_pitch > 0.002);

  // A lightly damped fast model is not a contraction at 100 Hz: omega_n = 20 rad/s,
  // zeta = 0.05 gives |1 + T lambda|^2 = 1 - 2 T zeta omega_n + T^2 omega_n^2 = 1.02.
  const ReferenceModel fast = reference_model({ChannelModel::second_order(20.0, 0.05)});
  try {
    require_forward_euler_stable(fast.A_M, T, "fast model");
    FAIL("no exception");
  } catch (const DiscretizationError& e) {
    CHECK(e.spectral_radius == Approx(std::sqrt(1.02)).epsilon(1e-12));
    CHECK_THAT(std::string(e.what()), Catch::Contains("fast model") && Catch::Contains("-1 + 19.975i"));
  }
  CHECK_THROWS_AS(reference_model_step(model, y0, y_c, nu_h, 0.0), DesignError);
  CHECK_THROWS_AS(forward_euler_spectral_radius(model.A_M, -T), DesignError);
}

// [utest->dsn~sim-setup-controller-discretization~1]
TEST_CASE("controller discretization: the Euler check fails exactly when some |1 + T lambda| >= 1",
          "[design][reference-model][discretization][property]") {
  rc::prop("generated designs, poles scaled by 1..40", [] {
    const GeneratedDesign g = generate_design();
    const double scale = *rc::gen::element(1.0, 5.0, 15.0, 40.0);
    const double T = kControllerPeriod;
    double radius = 0.0;
    std::vector<ChannelModel> scaled;
    for (std::size_t i = 0; i < g.poles.size(); ++i) {
      std::vector<std::complex<double>> poles;
      for (const auto& p : g.poles[i]) {
        poles.push_back(scale * p);
        radius = std::max(radius, std::abs(1.0 + T * scale * p));
      }
      scaled.push_back(andi::testing::channel_from_poles(poles));
    }
    // Skip radii within rounding of the stability boundary (eigenvalues of companion matrices
    // move by up to ~1e-3 relative for 4-fold clusters).
    RC_PRE(std::abs(radius - 1.0) > 0.02);
    const ReferenceModel model = reference_model(scaled);
    bool stable = true;
    try {
      const double computed = require_forward_euler_stable(model.A_M, T, "generated");
      RC_ASSERT(std::abs(computed - radius) <= 0.01);
    } catch (const DiscretizationError& e) {
      stable = false;
      RC_ASSERT(e.spectral_radius >= 1.0);
    }
    RC_ASSERT(stable == (radius < 1.0));
  });
}
