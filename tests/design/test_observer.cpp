#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <limits>

#include "andi/design/f15_channels.hpp"
#include "andi/design/discretization.hpp"
#include "andi/design/linear_design.hpp"
#include "andi/design/observer.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/matrix_exponential.hpp"
#include "andi/linalg/spectra.hpp"
#include "design/design_cases.hpp"
#include "support/fp_traps.hpp"

using namespace andi::design;
namespace linalg = andi::linalg;
using andi::testing::generate_design;
using andi::testing::GeneratedDesign;
using andi::testing::kEps;
using andi::testing::lyapunov_residual_ratio;
using andi::testing::max_real_part;
using andi::testing::random_spd;
using andi::testing::random_vector;
using andi::testing::spectrum_residual;

namespace {

Eigen::MatrixXd block_diagonal_spd(const RelativeDegree& r, std::uint64_t seed) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(r.total(), r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    Q.block(r.offset(i), r.offset(i), r.order(i), r.order(i)) =
        random_spd(r.order(i), seed + static_cast<std::uint64_t>(i));
  }
  return Q;
}

bool is_block_diagonal(const RelativeDegree& r, const Eigen::MatrixXd& M) {
  Eigen::MatrixXd off = M;
  for (Eigen::Index i = 0; i < r.channels(); ++i) off.block(r.offset(i), r.offset(i), r.order(i), r.order(i)).setZero();
  return off.isZero(0.0);
}

}  // namespace

// [utest->dsn~eq33-observer-gain~1]
// [utest->req~eq34~1]
TEST_CASE("observer gain: the poles of A_Mi - F_i c_i are k_obs times those of A_Mi, F block-diagonal, Atilde Hurwitz",
          "[design][observer][property]") {
  rc::prop("generated designs and k_obs", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const double k_obs = *rc::gen::element(1.5, 2.0, 3.0, 5.0, 10.0);
    const ObserverDesign observer = observer_design(model, k_obs);
    RC_ASSERT(observer.F.rows() == model.r.total());
    RC_ASSERT(observer.F.cols() == model.r.channels());
    RC_ASSERT(observer.A_tilde == model.A_M - observer.F * integrator_chain(model.r).C);
    RC_ASSERT(is_block_diagonal(model.r, observer.A_tilde));
    for (Eigen::Index i = 0; i < model.r.channels(); ++i) {
      const Eigen::Index o = model.r.offset(i), r = model.r.order(i);
      Eigen::MatrixXd F_off = observer.F;
      F_off.block(o, i, r, 1).setZero();
      RC_ASSERT(F_off.block(o, 0, r, model.r.channels()).isZero(0.0));
      std::vector<std::complex<double>> target;
      for (const auto& p : g.poles[static_cast<std::size_t>(i)]) target.push_back(k_obs * p);
      // Cayley-Hamilton against the scaled poles; the rounding of F (Horner, r_i steps) and
      // of the coefficients is bounded as in the eq25 check, with the larger norms.
      const auto check = spectrum_residual(observer.A_tilde.block(o, o, r, r), target);
      RC_ASSERT(check.residual <= 64.0 * static_cast<double>(r * r) * kEps * check.scale);
    }
    // Every scaled pole has Re <= -0.15; eigenvalue clusters move by far less.
    RC_ASSERT(max_real_part(observer.A_tilde) < -0.05);
  });
}

// [utest->dsn~eq33-observer-gain~1]
TEST_CASE("observer gain: the closed forms of the dsn item for r_i = 1 and r_i = 2", "[design][observer]") {
  const ReferenceModel model = f15_reference_model();
  const double k = 4.0;
  const Eigen::MatrixXd F = observer_gain(model, k);
  const double a11 = 1.0 / 0.3;
  CHECK(F(0, 0) == Approx((k - 1.0) * a11).epsilon(4 * kEps));
  // r = 2: d2 = k a2, d1 = k^2 a1, F = [d2 - a2, d1 - a1 - a2 (d2 - a2)] = [27, 144 - 9 - 243].
  for (const Eigen::Index i : {kPitchChannel, kDirectionalChannel}) {
    const Eigen::Index o = 2 * i - 1;
    const double a1 = 9.0, a2 = 9.0, d2 = k * a2, d1 = k * k * a1;
    CHECK(F(o, i) == d2 - a2);
    CHECK(F(o + 1, i) == d1 - a1 - a2 * (d2 - a2));
  }
  CHECK(F(0, 1) == 0.0);
  CHECK(F(1, 0) == 0.0);
  CHECK_THROWS_AS(observer_gain(model, 1.0), DesignError);
  CHECK_THROWS_WITH(observer_gain(model, 0.5),
                    Catch::Contains("k_obs = 0.5") && Catch::Contains("dsn~eq33-observer-gain~1"));
  {
    // A NaN on purpose: the check's ordered comparison (k > 1) raises FE_INVALID, as IEEE 754
    // says it must, so the runner's trap is off for this call (dsn~test-fp-traps~1, finding F4).
    const andi::testing::FpTrapsOff nan_input;
    CHECK_THROWS_AS(observer_gain(model, std::nan("")), DesignError);
  }
}

// [utest->req~eq34~1]
// [utest->req~eq33~1]
TEST_CASE("eq34: an explicit F is accepted when A_M - F C is Hurwitz and refused naming the channel otherwise",
          "[design][observer]") {
  const ReferenceModel model = f15_reference_model();
  // F = 0 is allowed: Atilde = A_M (eq33 needs only Hurwitz).
  CHECK(observer_design(model, Eigen::MatrixXd::Zero(5, 3)).A_tilde == model.A_M);
  // Roll: A_Mp - F_p = -10/3 - F_p is unstable for F_p = -4.
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(5, 3);
  F(0, 0) = -4.0;
  try {
    observer_design(model, F);
    FAIL("no exception");
  } catch (const NotHurwitzDesignError& e) {
    REQUIRE(e.channel.has_value());
    CHECK(*e.channel == kRollChannel);
    REQUIRE(e.poles.size() == 1);
    CHECK(e.poles[0].real() == Approx(4.0 - 10.0 / 3.0));
    CHECK_THAT(std::string(e.what()), Catch::Contains("channel 1 of 3") && Catch::Contains("req~eq34~1"));
  }
  // A gain coupling the channels is checked as a whole.
  Eigen::MatrixXd coupled = observer_gain(model, 3.0);
  coupled(0, 1) = 0.2;
  CHECK(max_real_part(observer_design(model, coupled).A_tilde) < 0.0);
  coupled(1, 0) = 1e3;
  coupled(0, 1) = 1e3;
  try {
    observer_design(model, coupled);
    FAIL("no exception");
  } catch (const NotHurwitzDesignError& e) {
    CHECK_FALSE(e.channel.has_value());
    CHECK_THAT(std::string(e.what()), Catch::Contains("couples the channels"));
  }
  CHECK_THROWS_AS(observer_design(model, Eigen::MatrixXd::Zero(5, 2)), DimensionError);
}

// [utest->req~eq33~1]
// [utest->req~eq35~1]
// [utest->dsn~eq33-innovation~1]
TEST_CASE("eq33, eq35: the observer derivative is A_M Ehat + F (z - C Ehat) and, with z = C E, eq31 minus eq33 is eq35",
          "[design][observer][property]") {
  rc::prop("generated designs and instants", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const Eigen::Index n = model.r.total(), m = model.r.channels();
    const MatchingGains gains = matching_gains(model);
    const ObserverDesign observer = observer_design(model, *rc::gen::element(2.0, 4.0));
    const Eigen::VectorXd y_M = random_vector(n, g.seed + 1, 2.0), ybar = random_vector(n, g.seed + 2, 2.0);
    const Eigen::VectorXd E_hat = random_vector(n, g.seed + 3);
    const Eigen::VectorXd E = tracking_error(y_M, ybar);
    const Eigen::VectorXd z = measured_error(model.r, y_M, apply_C(model.r, ybar));
    RC_ASSERT(z == apply_C(model.r, E));  // z_i = y_Mi - y_i = first entry of E_i (the same subtraction)

    const Eigen::VectorXd rate = observer_derivative(model, observer, E_hat, z);
    // Against the rearranged form Atilde Ehat + F z: sums of <= 2 r_t + m products, two orders.
    const Eigen::VectorXd scale = model.A_M.cwiseAbs() * E_hat.cwiseAbs() +
                                  observer.F.cwiseAbs() * (z.cwiseAbs() + apply_C(model.r, E_hat).cwiseAbs()) +
                                  observer.A_tilde.cwiseAbs() * E_hat.cwiseAbs();
    const double k = 2.0 * static_cast<double>(2 * n + m);
    RC_ASSERT(
        (((rate - (observer.A_tilde * E_hat + observer.F * z)).cwiseAbs()).array() <= k * kEps * scale.array()).all());

    // eq35 = eq31 - eq33 along E, Ehat with z = C E.
    const MatchedTerms terms{random_vector(m, g.seed + 4, 3.0), random_vector(m, g.seed + 5),
                             random_vector(m, g.seed + 6, 0.5), E - E_hat};
    const Eigen::VectorXd difference = tracking_error_derivative(model, gains, E, terms) - rate;
    const Eigen::VectorXd eq35 = observer_error_derivative(model, observer, gains, terms);
    const Eigen::VectorXd w_scale = terms.Delta.cwiseAbs() + terms.nu_ad.cwiseAbs() + terms.d.cwiseAbs() +
                                    gains.K_e.cwiseAbs() * terms.E_tilde.cwiseAbs();
    const Eigen::VectorXd scale35 = scale + model.A_M.cwiseAbs() * (E.cwiseAbs() + terms.E_tilde.cwiseAbs()) +
                                    observer.F.cwiseAbs() * apply_C(model.r, terms.E_tilde.cwiseAbs()) +
                                    apply_B(model.r, w_scale);
    RC_ASSERT((((difference - eq35).cwiseAbs()).array() <= 2.0 * k * kEps * scale35.array()).all());
  });
}

// [utest->dsn~eq33-innovation~1]
TEST_CASE(
    "dsn~eq33-innovation: z = C y_M - y, from y_M(0) at the trim output and Ehat(0) = 0, z(0) = 0 and the "
    "observer rests",
    "[design][observer]") {
  const ReferenceModel model = f15_reference_model();
  const ObserverDesign observer = observer_design(model, 3.0);
  const Eigen::Vector3d y_trim(0.0, 0.2007, 0.0);  // alpha_trim = 11.5 deg
  const Eigen::VectorXd y_M0 = initial_reference_state(model.r, y_trim);
  CHECK(y_M0 == (Eigen::VectorXd(5) << 0.0, 0.2007, 0.0, 0.0, 0.0).finished());
  const Eigen::VectorXd z0 = measured_error(model.r, y_M0, y_trim);
  CHECK(z0.isZero(0.0));
  const Eigen::VectorXd E_hat0 = Eigen::VectorXd::Zero(5);
  CHECK(observer_derivative(model, observer, E_hat0, z0).isZero(0.0));
  // p_M - p_s, alpha_M - alpha, beta_M - beta.
  const Eigen::VectorXd y_M = (Eigen::VectorXd(5) << 0.1, 0.5, 0.2, -0.05, 0.0).finished();
  CHECK(measured_error(model.r, y_M, Eigen::Vector3d(0.04, 0.3, 0.01)) ==
        Eigen::Vector3d(0.1 - 0.04, 0.5 - 0.3, -0.05 - 0.01));
  CHECK_THROWS_AS(measured_error(model.r, y_M, Eigen::Vector2d::Zero()), DimensionError);
}

// [utest->req~eq33~1]
// [utest->dsn~sim-setup-controller-discretization~1]
TEST_CASE(
    "discrete observer: the error matrix of one frame is I + T Atilde with eigenvalues 1 + T k lambda, the "
    "Euler check fails exactly when one of them leaves the unit disk",
    "[design][observer][discretization][property]") {
  rc::prop("generated designs and k_obs", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const double k_obs = *rc::gen::element(1.5, 2.0, 3.0, 6.0);
    const double T = kControllerPeriod;
    const ObserverDesign observer = observer_design(model, k_obs);
    const Eigen::Index n = model.r.total();
    // With E = 0 (so z = 0) the observer error Etilde = -Ehat obeys Etilde_{k+1} = M Etilde_k:
    // read M column by column off the step function.
    Eigen::MatrixXd M(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      M.col(j) =
          -observer_step(model, observer, -Eigen::VectorXd::Unit(n, j), Eigen::VectorXd::Zero(model.r.channels()), T);
    }
    // Forward Euler: M = I + T Atilde, entry by entry one product and one sum of <= r_t + 1 terms.
    const Eigen::MatrixXd euler = Eigen::MatrixXd::Identity(n, n) + T * observer.A_tilde;
    RC_ASSERT((M - euler).cwiseAbs().maxCoeff() <=
              4.0 * static_cast<double>(n + 1) * kEps *
                  (1.0 + T * observer.A_tilde.cwiseAbs().maxCoeff() * static_cast<double>(n)));

    double radius = 0.0;
    for (Eigen::Index i = 0; i < model.r.channels(); ++i) {
      const Eigen::Index o = model.r.offset(i), r = model.r.order(i);
      std::vector<std::complex<double>> mu;
      for (const auto& p : g.poles[static_cast<std::size_t>(i)]) {
        mu.push_back(1.0 + T * k_obs * p);
        radius = std::max(radius, std::abs(mu.back()));
      }
      const auto check = spectrum_residual(M.block(o, o, r, r), mu);
      RC_ASSERT(check.residual <= 64.0 * static_cast<double>(r * r) * kEps * check.scale);
    }
    RC_PRE(std::abs(radius - 1.0) > 0.02);  // away from the boundary, the Euler check agrees
    bool stable = true;
    try {
      require_forward_euler_stable(observer.A_tilde, T, "observer");
    } catch (const DiscretizationError&) {
      stable = false;
    }
    RC_ASSERT(stable == (radius < 1.0));
  });
}

// [utest->req~eq33~1]
// [utest->dsn~sim-setup-controller-discretization~1]
TEST_CASE(
    "discrete observer on the F-15: against the exact error trajectory e^{A_M t} E0, Etilde decays at the rate "
    "of Atilde's poles down to Euler's truncation term",
    "[design][observer][discretization][f15]") {
  const ReferenceModel model = f15_reference_model();
  const double T = kControllerPeriod;
  for (const double k_obs : {2.0, 5.0, 10.0}) {
    const ObserverDesign observer = observer_design(model, k_obs);
    const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(5, 5) + T * observer.A_tilde;
    // Real distinct poles: M = V D V^-1 and ||M^k|| <= kappa(V) rho^k.
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(M);
    const Eigen::MatrixXcd V = eig.eigenvectors();
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(V);
    const double kappa = svd.singularValues()(0) / svd.singularValues()(4);
    double rho = 0.0;
    for (Eigen::Index j = 0; j < 5; ++j) rho = std::max(rho, std::abs(eig.eigenvalues()(j)));
    // rho = 1 + T k_obs (-1.146) for the slowest observer pole (pitch/directional, < roll's 3.33).
    const double slowest = -T * k_obs * (9.0 - std::sqrt(45.0)) / 2.0;
    CHECK(rho == Approx(1.0 + slowest).epsilon(1e-10));
    // (The continuous observer's decay per frame is e^slowest; Euler's 1 + x is within x^2 / 2
    // of it: 0.0003 for k_obs = 2, 0.007 for k_obs = 10.)

    // The true error follows eq31 without forcing: E(t_k) = e^{A_M t_k} E0. The observer sees
    // z_k = C E(t_k) and starts at Ehat = 0. Then Etilde_{k+1} = M Etilde_k + delta_k with
    // delta_k = E_{k+1} - (I + T A_M) E_k, so ||Etilde_k|| <= kappa (rho^k ||Etilde_0|| +
    // sum_j rho^(k-1-j) ||delta_j||).
    const Eigen::MatrixXd Phi = andi::linalg::matrix_exponential(model.A_M * T);
    Eigen::VectorXd E = (Eigen::VectorXd(5) << 0.2, 0.3, -0.5, -0.1, 0.4).finished();
    Eigen::VectorXd E_hat = Eigen::VectorXd::Zero(5);
    const double tilde0 = E.norm();
    double forced = 0.0;  // sum_j rho^(k-1-j) ||delta_j||
    double worst_ratio = 0.0;
    for (int k = 1; k <= 300; ++k) {
      const Eigen::VectorXd E_next = Phi * E;
      const Eigen::VectorXd delta = E_next - (E + T * model.A_M * E);
      E_hat = observer_step(model, observer, E_hat, apply_C(model.r, E), T);
      E = E_next;
      forced = rho * forced + delta.norm();
      const double bound = kappa * (std::pow(rho, k) * tilde0 + forced);
      worst_ratio = std::max(worst_ratio, (E - E_hat).norm() / bound);
    }
    INFO("k_obs = " << k_obs << ", kappa(V) = " << kappa << ", rho = " << rho);
    CHECK(worst_ratio <= 1.0 + 1e-9);
    // After 3 s Etilde is down to the truncation term, which is O(T |A_M|^2) times E.
    CHECK((E - E_hat).norm() <= 0.1 * tilde0);
  }
}

// [utest->req~eq32~1]
// [utest->dsn~eq32-lyapunov-matrix~1]
// [utest->req~eq36~1]
TEST_CASE(
    "eq32, eq36: P and Ptilde symmetric positive definite with a small Lyapunov residual, block-diagonal for "
    "a block-diagonal weight",
    "[design][observer][lyapunov][property]") {
  rc::prop("generated designs, full and block-diagonal Q", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const Eigen::Index n = model.r.total();
    const ObserverDesign observer = observer_design(model, *rc::gen::element(1.5, 3.0, 8.0));
    const bool block = *rc::gen::arbitrary<bool>();
    const Eigen::MatrixXd Q = block ? block_diagonal_spd(model.r, g.seed + 1) : random_spd(n, g.seed + 1);
    const Eigen::MatrixXd Q_tilde = block ? block_diagonal_spd(model.r, g.seed + 2) : random_spd(n, g.seed + 2);
    const Eigen::MatrixXd P = reference_lyapunov_matrix(model, Q);
    const Eigen::MatrixXd P_tilde = observer_lyapunov_matrix(model, observer, Q_tilde);
    for (const auto& [A, W, X] : {std::tuple{model.A_M, Q, P}, std::tuple{observer.A_tilde, Q_tilde, P_tilde}}) {
      RC_ASSERT(X == X.transpose());
      RC_ASSERT(linalg::cholesky_succeeds(X));
      RC_ASSERT(lyapunov_residual_ratio(A, W, X) <= 10.0 * static_cast<double>(n));
      if (block) RC_ASSERT(is_block_diagonal(model.r, X));
    }
  });
  const ReferenceModel model = f15_reference_model();
  CHECK_THROWS_AS(reference_lyapunov_matrix(model, Eigen::MatrixXd::Identity(4, 4)), DimensionError);
  CHECK_THROWS_AS(reference_lyapunov_matrix(model, -Eigen::MatrixXd::Identity(5, 5)),
                  andi::linalg::InvalidLyapunovInput);
}

// [utest->dsn~eq35-observer-error-matrix~1]
TEST_CASE("observer error matrix: Atilde + B K_e = A - F C, Atilde Hurwitz does not make it Hurwitz (finding)",
          "[design][observer]") {
  // The paper's pitch channel, omega_n = 3, zeta = 1.5, with the observer poles k times those
  // of A_M. For r = 2, A - F C has characteristic polynomial s^2 + f1 s + f2 with
  // f2 = omega_n^2 (k - 1)(k + 1 - 4 zeta^2): negative for k < 4 zeta^2 - 1 = 8.
  const ReferenceModel model = reference_model({ChannelModel::second_order(3.0, 1.5)});
  const MatchingGains gains = matching_gains(model);
  const IntegratorChain chain = integrator_chain(model.r);
  for (const double k : {5.0, 10.0}) {
    const ObserverDesign observer = observer_design(model, k);  // Atilde is Hurwitz for any k > 1
    const Eigen::MatrixXd M = observer_error_matrix(model, observer, gains);
    CHECK((M - (chain.A - observer.F * chain.C)).cwiseAbs().maxCoeff() <= 1e-12 * M.norm());
    if (k < 8.0) {
      CHECK_THROWS_AS(require_stable_observer_error(model, observer, gains), NotHurwitzDesignError);
      CHECK_THROWS_WITH(require_stable_observer_error(model, observer, gains),
                        Catch::Contains("A - F C is not Hurwitz"));
    } else {
      CHECK_NOTHROW(require_stable_observer_error(model, observer, gains));
    }
  }
}

// [utest->dsn~eq36-qtilde-choice~1]
TEST_CASE(
    "dsn~eq36-qtilde-choice: Ptilde is linear in a scalar Qtilde = s I, so lambda_min(Qtilde)/||Ptilde B|| "
    "does not depend on s",
    "[design][observer][lyapunov][property]") {
  rc::prop("generated designs and scales", [] {
    const GeneratedDesign g = generate_design();
    const ReferenceModel& model = g.model;
    const Eigen::Index n = model.r.total();
    const ObserverDesign observer = observer_design(model, *rc::gen::element(1.5, 3.0, 8.0));
    const double s = *rc::gen::element(1e-3, 0.5, 7.0, 1e3);
    const Eigen::MatrixXd B = andi::design::integrator_chain(model.r).B;
    const Eigen::MatrixXd P1 = observer_lyapunov_matrix(model, observer, Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd Ps = observer_lyapunov_matrix(model, observer, s * Eigen::MatrixXd::Identity(n, n));
    // Both solves carry a relative error of order n eps cond(Atilde) (the residual bound of the
    // eq32/eq36 test); 1e3 n eps relative to ||Ps|| leaves room for that conditioning.
    const double tol = 1e3 * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * Ps.norm();
    RC_ASSERT((Ps - s * P1).norm() <= tol);
    const double ratio_1 = 1.0 / (P1 * B).norm();
    const double ratio_s = s / (Ps * B).norm();
    RC_ASSERT(std::abs(ratio_s - ratio_1) <=
              1e3 * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * ratio_1);
  });
}

// [utest->dsn~f15-observer-discretization~1]
TEST_CASE(
    "dsn~f15-observer-discretization: the exact step equals eq33 integrated over a frame with z held, and "
    "stays stable where forward Euler does not",
    "[design][observer]") {
  const ReferenceModel model = f15_reference_model();
  const ObserverDesign observer = observer_design(model, 40.0);
  const double T = 0.01;
  const DiscreteObserver d = zero_order_hold_observer(observer, T);
  Eigen::VectorXd E_hat(5), z(3);
  E_hat << 0.01, -0.02, 0.3, 0.004, -0.1;
  z << 0.02, -0.01, 0.005;
  // RK4 over the frame in 1000 substeps: its error is below 1e-14 of the state here.
  Eigen::VectorXd x = E_hat;
  const int n = 1000;
  const double h = T / n;
  const auto f = [&](const Eigen::VectorXd& e) { return observer_derivative(model, observer, e, z); };
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::VectorXd step = observer_step(d, E_hat, z);
  CHECK((step - x).norm() <= 1e-12 * (x.norm() + z.norm()));
  CHECK(linalg::spectral_radius(d.Phi) < 1.0);
  CHECK(andi::design::forward_euler_spectral_radius(observer.A_tilde, T) > 1.0);
  CHECK_THROWS(andi::design::linear_design({ChannelModel::second_order(3.0, 1.5)},
                                           second_order_lyapunov_weight(3.0, 1.5), 40.0, T));
  CHECK_NOTHROW(andi::design::linear_design({ChannelModel::second_order(3.0, 1.5)},
                                            second_order_lyapunov_weight(3.0, 1.5), 40.0, T,
                                            andi::design::ObserverStepping::zero_order_hold));
}
