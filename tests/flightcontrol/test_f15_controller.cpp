#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/design/adaptive_loop.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "flightcontrol/plant_cases.hpp"
#include "support/numeric.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
namespace design = andi::design;
namespace linalg = andi::linalg;
using andi::testing::kEps;
using andi::testing::rad_from_deg;

namespace {

// The controller's view of the default trim: its ideal measurements and effector positions, and
// the default controller with the onboard model of the trimmed configuration (what the closed
// loop flies with its default options, dsn~truth-controller-inputs~1).
struct TrimView {
  Measurements m;
  EffectorVector u2;
  F15ControllerConfig config;
};

TrimView trim_view() {
  const f15::TrimPoint& t = andi::testing::default_trim();
  TrimView v;
  v.m = andi::testing::ideal_measurements(t.config, f15::evaluate_plant(t.config, t.state, t.command));
  v.u2 = effector_vector(t.command);
  v.config.onboard = f15::onboard_config_for(t.config);
  return v;
}

// sim1's alpha step (40 deg) with the measurements held at the trim: the controller is driven
// open loop, so its error, its adaptation, its limits and its hedge all grow within a few frames.
F15Commands alpha_step() {
  F15Commands c;
  c.alpha_rad = rad_from_deg(40.0);
  return c;
}

std::vector<F15Frame> run_frames(F15Controller& controller, const Measurements& m, const F15Commands& c, int frames) {
  std::vector<F15Frame> out;
  for (int k = 0; k < frames; ++k) out.push_back(controller.step(m, c));
  return out;
}

// The trim measurements with a slow perturbation of every signal the controller reads: the
// wiring checks below (each signal recomputed from its inputs by its own function) hold frame by
// frame whatever the measurements are, so no plant is needed.
Measurements perturbed_measurements(const Measurements& trim, int k) {
  Measurements m = trim;
  const double s = std::sin(0.07 * k), c = std::cos(0.05 * k);
  m.alpha_rad += 0.2 * s;
  m.beta_rad += 0.03 * c;
  m.p_rad_s += 0.2 * c;
  m.q_rad_s += 0.1 * s;
  m.r_rad_s += 0.05 * s * c;
  m.phi_rad += 0.3 * s;
  m.airspeed_m_s += 5.0 * c;
  return m;
}

double norm_sum(std::initializer_list<double> norms) {
  double total = 0.0;
  for (const double n : norms) total += n;
  return total;
}

}  // namespace

// [utest->dsn~sim-setup-initial-state~1]
TEST_CASE("dsn~sim-setup-initial-state: the controller starts at rest at the trim", "[flightcontrol][f15-controller]") {
  const TrimView v = trim_view();
  F15Controller controller(v.config, v.m, v.u2);
  const StageStates s = stage_states(v.m, v.config.onboard.gravity_m_s2);
  F15Commands hold;
  hold.alpha_rad = v.m.alpha_rad;
  const F15Frame f = controller.step(v.m, hold);
  // Reference models at the measured outputs with zero derivatives: E(0) = 0 and z = 0 exactly.
  REQUIRE(f.y_M.size() == 5);
  CHECK(f.y_M(0) == s.p_s_rad_s);
  CHECK(f.y_M(1) == v.m.alpha_rad);
  CHECK(f.y_M(2) == 0.0);
  CHECK(f.y_M(3) == v.m.beta_rad);
  CHECK(f.y_M(4) == 0.0);
  CHECK(f.z.isZero(0.0));
  CHECK(f.E_hat.isZero(0.0));
  // W0 = 0: no NN output in the first frame.
  for (std::size_t i = 0; i < 3; ++i) CHECK(f.W_norm[i] == 0.0);
  CHECK(f.nu_ad.isZero(0.0));
  // The onboard model of the first frame is taken about the estimator's initial state: the trim
  // positions at rest (the same call, so bit for bit).
  const InversionModel at_trim = inversion_model(v.config.onboard, v.m, v.u2, EffectorVector::Zero());
  CHECK(f.model.F == at_trim.F);
  CHECK(f.model.G == at_trim.G);
  CHECK(f.model.A == at_trim.A);
  CHECK(f.model.B == at_trim.B);
  // An initial estimate outside Table 2 is refused.
  EffectorVector beyond = v.u2;
  beyond[effector::rudder] = rad_from_deg(31.0);
  CHECK_THROWS_AS(F15Controller(v.config, v.m, beyond), ActuatorEstimatorError);
}

// [utest->dsn~f15-frame-order~1]
TEST_CASE(
    "dsn~f15-frame-order: frame k's onboard model is taken at frame k-1's estimate and rate, its schedules "
    "at centred effectors, its estimate from frame k-1's and this frame's T_a u_e, and y_M, E_hat at t_k are "
    "frame k-1's advanced with its own values",
    "[flightcontrol][f15-controller]") {
  const TrimView v = trim_view();
  F15Controller controller(v.config, v.m, v.u2);
  const F15Commands c = alpha_step();
  const double T = v.config.frame_s;
  const std::vector<F15Frame> f = run_frames(controller, v.m, c, 40);
  bool hedged = false, limited = false;
  for (std::size_t k = 2; k < f.size(); ++k) {
    INFO("frame " << k);
    const F15Frame &now = f[k], &before = f[k - 1];
    // (4) the onboard model about the previous frame's estimate and its rate (the same calls and
    // inputs, so bit for bit).
    const InversionModel model =
        inversion_model(v.config.onboard, v.m, before.u2_hat, (before.u2_hat - f[k - 2].u2_hat) / T);
    CHECK(now.model.B == model.B);
    CHECK(now.model.A == model.A);
    // (5) the schedules from the margins at centred effectors (dsn~eq65-moment-margins~1), T_a u_e
    // and the nozzle priority.
    const ThrustVectorSchedules S = thrust_vector_schedules(moment_margins(now.model.B, EffectorVector::Zero()));
    CHECK(now.schedules.roll == S.roll);
    CHECK(now.schedules.pitch == S.pitch);
    CHECK(now.schedules.yaw == S.yaw);
    CHECK(now.allocated == allocated_effector_commands(allocation_matrix(S), now.u_e));
    CHECK(now.commands == nozzle_limited_commands(now.allocated));
    // (6) the estimate of frame k from that of frame k-1 and this frame's allocation.
    CHECK(now.u2_hat == actuator_estimate(before.u2_hat, now.allocated, T, v.config.estimator));
    // (7) the states reached at t_k are the previous frame's, advanced with its own values: the
    // observer by its exact step, the reference model with the hedge of frame k-1.
    CHECK(now.E_hat == design::observer_frame(controller.design(), before.E_hat, before.z));
    CHECK(now.y_M ==
          design::reference_model_step(controller.design().reference, before.y_M, c.vector(), before.nu_h, T));
    hedged = hedged || !before.nu_h.isZero(0.0);
    limited = limited || std::any_of(now.limited.begin(), now.limited.end(), [](bool b) { return b; });
  }
  // The case exercises the hedge and the limits, not only the linear frame.
  CHECK(hedged);
  CHECK(limited);
}

// [utest->dsn~ref-models-command-filter~1]
// [utest->req~fig8~1]
TEST_CASE(
    "fig8: the raw command drives the hedged reference models, and each channel's pseudocontrol is "
    "Fig. 8's sum nu_rm + K_P e_hat + K_D e_dot_hat - nu_ad",
    "[flightcontrol][f15-controller][fig8]") {
  const TrimView v = trim_view();
  const double wn = v.config.reference.omega_n, zeta = v.config.reference.zeta;
  const double tau = v.config.reference.roll_time_constant, T = v.config.frame_s;
  for (const bool adaptation : {true, false}) {
    INFO("adaptation " << adaptation);
    F15ControllerConfig config = v.config;
    config.adaptation = adaptation;
    F15Controller controller(config, v.m, v.u2);
    F15Commands c = alpha_step();
    c.p_s_rad_s = rad_from_deg(5.0);
    CHECK(c.beta_rad == 0.0);  // dsn~ref-models-command-filter~1: beta_c = 0 unless set
    const std::vector<F15Frame> f = run_frames(controller, v.m, c, 30);
    bool adapted = false;
    for (std::size_t k = 0; k < f.size(); ++k) {
      INFO("frame " << k);
      const F15Frame& x = f[k];
      const Eigen::VectorXd& y = x.y_M;
      const Eigen::VectorXd& e = x.E_hat;
      // nu_rm is the unhedged reference model's highest derivative for the raw command (eq27 with
      // K_r = K_P = omega_n^2): omega_n^2 (alpha_c - alpha_M) - 2 zeta omega_n alpha_M'.
      const Eigen::VectorXd y_M_dot = design::reference_model_derivative(controller.design().reference, y, c.vector());
      const std::vector<std::pair<Eigen::Index, Eigen::Index>> second_order{{1, 1}, {2, 3}};  // channel, offset
      for (const auto& [i, o] : second_order) {
        const double y_c = c.vector()(i);
        const double rm = wn * wn * (y_c - y(o)) - 2.0 * zeta * wn * y(o + 1);
        const double dc = wn * wn * e(o) + 2.0 * zeta * wn * e(o + 1);
        // A handful of roundings of terms no larger than their magnitudes' sum.
        const double scale = std::abs(wn * wn * y_c) + std::abs(wn * wn * y(o)) + std::abs(2.0 * zeta * wn * y(o + 1)) +
                             std::abs(dc) + std::abs(x.nu_ad(i));
        CHECK(std::abs(x.nu_rm(i) - rm) <= 8.0 * kEps * scale);
        CHECK(std::abs(x.nu_rm(i) - y_M_dot(o + 1)) <= 8.0 * kEps * scale);
        CHECK(std::abs(x.nu_dc(i) - dc) <= 8.0 * kEps * scale);
        CHECK(std::abs(x.nu(i) - (rm + dc - x.nu_ad(i))) <= 8.0 * kEps * scale);
      }
      // The first-order roll channel (dsn~eq71-roll-channel~1): (p_c - p_M)/tau + e_hat_p/tau - nu_ad,p.
      const double roll = (c.p_s_rad_s - y(0)) / tau + e(0) / tau - x.nu_ad(0);
      const double roll_scale = (std::abs(c.p_s_rad_s) + std::abs(y(0)) + std::abs(e(0))) / tau + std::abs(x.nu_ad(0));
      CHECK(std::abs(x.nu(0) - roll) <= 8.0 * kEps * roll_scale);
      // The hedged reference model, driven by the raw command and nothing else (no prefilter):
      // one Euler step of y_M' = A_M y_M + B_M y_c - B nu_h (the same call, bit for bit).
      if (k + 1 < f.size()) {
        CHECK(f[k + 1].y_M == design::reference_model_step(controller.design().reference, y, c.vector(), x.nu_h, T));
      }
      adapted = adapted || !x.nu_ad.isZero(0.0);
    }
    CHECK(adapted == adaptation);
  }
}

// [utest->dsn~sim-setup-nonadaptive~1]
TEST_CASE(
    "dsn~sim-setup-nonadaptive: without adaptation nu_ad and nu_h are zero and the weights frozen, the "
    "rest of the controller is the adaptive one's",
    "[flightcontrol][f15-controller]") {
  const TrimView v = trim_view();
  F15ControllerConfig off = v.config;
  off.adaptation = false;
  F15Controller adaptive(v.config, v.m, v.u2), baseline(off, v.m, v.u2);
  const F15Commands c = alpha_step();
  const std::vector<F15Frame> a = run_frames(adaptive, v.m, c, 60), b = run_frames(baseline, v.m, c, 60);
  // Frame 0: W0 = 0 and no hedge yet, so both controllers compute the same frame bit for bit
  // (reference models, observer, gains, inversion, scheduling, allocation, nozzle priority,
  // estimator).
  CHECK(a[0].nu == b[0].nu);
  CHECK(a[0].u_e == b[0].u_e);
  CHECK(a[0].commands == b[0].commands);
  CHECK(a[0].u2_hat == b[0].u2_hat);
  bool estimator_limited = false, adaptive_hedged = false, adaptive_learned = false;
  for (std::size_t k = 0; k < b.size(); ++k) {
    INFO("frame " << k);
    CHECK(b[k].nu_ad.isZero(0.0));
    CHECK(b[k].nu_h.isZero(0.0));
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(b[k].W_norm[i] == b[0].W_norm[i]);
      CHECK(b[k].V_norm[i] == b[0].V_norm[i]);
    }
    // The estimator still runs (its estimate and limit flags are logged).
    if (k > 0) CHECK(b[k].u2_hat != b[k - 1].u2_hat);
    estimator_limited =
        estimator_limited || std::any_of(b[k].limited.begin(), b[k].limited.end(), [](bool x) { return x; });
    adaptive_hedged = adaptive_hedged || !a[k].nu_h.isZero(0.0);
    adaptive_learned = adaptive_learned || a[k].W_norm[1] != a[0].W_norm[1];
  }
  CHECK(estimator_limited);
  // The same frames with adaptation do hedge and learn, so the zeros above are the switch's doing.
  CHECK(adaptive_hedged);
  CHECK(adaptive_learned);
}

// [utest->dsn~f15-controller-parameters~1]
TEST_CASE("dsn~f15-controller-parameters: the defaults, the observer they give and the adaptive-loop margin",
          "[flightcontrol][f15-controller]") {
  const F15ControllerConfig defaults;
  // The calibrated open choices (dsn~f15-calibration-protocol~1): k_obs 60, Q_p = 1/tau^3, V0 = 0.
  CHECK(defaults.observer_speed == 60.0);
  CHECK(defaults.roll_lyapunov_weight == 37.03703703703704);
  CHECK(defaults.roll_lyapunov_weight == Approx(1.0 / (0.3 * 0.3 * 0.3)).epsilon(4 * kEps));
  CHECK(defaults.reference.roll_time_constant == 0.3);
  CHECK(defaults.reference.omega_n == 3.0);
  CHECK(defaults.reference.zeta == 1.5);
  CHECK(defaults.frame_s == 0.01);
  CHECK(defaults.seed == 1);
  CHECK(defaults.v0_scale == 0.0);
  CHECK(defaults.adaptation);
  CHECK(defaults.thrust_vectoring);
  REQUIRE(defaults.estimator.lag.has_value());
  CHECK(defaults.estimator.lag->stabilator_rad_s == 20.0);
  CHECK(min_reciprocal_condition == 1e-3);

  const TrimView v = trim_view();
  F15Controller controller(v.config, v.m, v.u2);
  const design::LinearDesign& d = controller.design();
  CHECK(d.stepping == design::ObserverStepping::zero_order_hold);
  // P_p = Q_p tau / 2 = 1 / (2 tau^2) = 5.56 (dsn~eq74-roll-channel-q~1), to the Lyapunov solve's rounding.
  CHECK(d.P(0, 0) == Approx(defaults.roll_lyapunov_weight * 0.3 / 2.0).epsilon(8 * kEps));
  // A - F C of the pitch block: k_obs = 60 times the reference poles -(9 -+ sqrt(45))/2, i.e.
  // -68.76 and -471.24 rad/s (eigenvalues of a 2x2 block with entries up to 3.4e4: 1e-9 relative
  // is far above their rounding and far below the item's four figures).
  const std::vector<std::complex<double>> pitch = linalg::eigenvalues(d.observer.A_tilde.block(1, 1, 2, 2));
  std::vector<double> poles{pitch[0].real(), pitch[1].real()};
  std::sort(poles.begin(), poles.end());
  CHECK(poles[0] == Approx(-60.0 * (9.0 + std::sqrt(45.0)) / 2.0).epsilon(1e-9));
  CHECK(poles[1] == Approx(-60.0 * (9.0 - std::sqrt(45.0)) / 2.0).epsilon(1e-9));
  CHECK(pitch[0].imag() == 0.0);
  // The adaptive-loop limit c* (dsn~adaptive-loop-gain-limit~1, bisection to 1e-6) in the pitch and
  // directional channels: 45.8 at k_obs = 60 (25.7 at the first choices' 40), above Table 1's loop
  // gains at rest, 14 and 10.5.
  for (const Eigen::Index channel : {design::kPitchChannel, design::kDirectionalChannel}) {
    const double c_star = design::adaptive_loop_gain_limit(d, channel);
    CHECK(c_star == Approx(45.8).margin(0.05));
    const double gamma_w = v.config.table1.channels[static_cast<std::size_t>(channel)].gamma_w;
    CHECK(design::network_loop_gain_at_rest(gamma_w, v.config.table1.n2) < c_star);
  }
  // The calibrated V0 = 0: every weight starts at zero.
  const F15Frame at_zero = controller.step(v.m, F15Commands{});
  for (int i = 0; i < 3; ++i) CHECK(at_zero.V_norm[static_cast<std::size_t>(i)] == 0.0);
  // Seeds, with the first choices' V0 scale 0.5: channel i's potentials from s + i, its V0 from
  // s + 1000 + i, W0 = 0.
  F15ControllerConfig seeded = v.config;
  seeded.v0_scale = 0.5;
  F15Controller first(seeded, v.m, v.u2);
  const F15Frame f = first.step(v.m, F15Commands{});
  for (int i = 0; i < 3; ++i) {
    const andi::nn::AdaptiveElement expected = channel_network(v.config.table1, i, 1 + static_cast<std::uint64_t>(i),
                                                               1001 + static_cast<std::uint64_t>(i), 0.5);
    CHECK(f.V_norm[static_cast<std::size_t>(i)] == expected.initial.V.norm());
    CHECK(f.W_norm[static_cast<std::size_t>(i)] == 0.0);
    // V0 uniform in [-0.5, 0.5], not all equal.
    CHECK(expected.initial.V.cwiseAbs().maxCoeff() <= 0.5);
    CHECK(expected.initial.V.maxCoeff() > expected.initial.V.minCoeff());
  }
  F15ControllerConfig other = seeded;
  other.seed = 2;
  F15Controller reseeded(other, v.m, v.u2);
  CHECK(reseeded.step(v.m, F15Commands{}).V_norm[1] != f.V_norm[1]);
}

// [utest->req~fig1~1]
// [utest->dsn~f15-frame-order~1]
TEST_CASE(
    "fig1 wiring over 300 perturbed frames: y_M and E_hat are one step from the previous frame, z = C y_M - y, "
    "nu = nu_rm + K_e E_hat - nu_ad, the commands are fig3 of T_a u_e, and where no axis is held u_e solves "
    "eq68 and nu_h equals eq70's second form",
    "[flightcontrol][fig1][f15-controller]") {
  const TrimView v = trim_view();
  const Measurements& trim_m = v.m;
  const F15ControllerConfig& config = v.config;
  F15Controller controller(config, trim_m, v.u2);
  const auto& design = controller.design();
  F15Commands y_c;
  y_c.alpha_rad = 0.4;
  y_c.p_s_rad_s = 0.1;

  F15Frame previous;
  int unheld_frames = 0;
  for (int k = 0; k < 300; ++k) {
    const Measurements m = perturbed_measurements(trim_m, k);
    const F15Frame f = controller.step(m, y_c);
    CAPTURE(k);
    // The state arrows from the previous frame: the hedged reference model (Fig. 7b, with the
    // previous frame's hedge) and the observer (eq33) advanced one frame.
    if (k > 0) {
      CHECK(f.y_M == andi::design::reference_model_step(design.reference, previous.y_M, y_c.vector(), previous.nu_h,
                                                        config.frame_s));
      CHECK(f.E_hat == andi::design::observer_frame(design, previous.E_hat, previous.z));
    }
    // z = C y_M - y, with y = (p_s, alpha, beta).
    const StageStates s = stage_states(m, config.onboard.gravity_m_s2);
    CHECK(f.z(0) == f.y_M(0) - s.p_s_rad_s);
    CHECK(f.z(1) == f.y_M(1) - m.alpha_rad);
    CHECK(f.z(2) == f.y_M(3) - m.beta_rad);
    // eq27: nu = nu_rm + nu_dc - nu_ad, with nu_dc = K_e E_hat (three additions, each rounded).
    const double nu_scale = norm_sum({f.nu_rm.norm(), f.nu_dc.norm(), f.nu_ad.norm()});
    CHECK((f.nu - (f.nu_rm + f.nu_dc - f.nu_ad)).norm() <= 4.0 * kEps * nu_scale);
    CHECK((f.nu_dc - design.gains.K_e * f.E_hat).norm() <= 8.0 * kEps * design.gains.K_e.norm() * f.E_hat.norm());
    // Allocation (eq63) and the nozzle priority (fig3) of what the inversion chose.
    const AllocationMatrix T_a = allocation_matrix(f.schedules);
    CHECK(f.allocated == allocated_effector_commands(T_a, f.u_e));
    CHECK(f.commands == nozzle_limited_commands(f.allocated));
    const bool held = f.held[0] || f.held[1] || f.held[2];
    if (!held) {
      ++unheld_frames;
      // eq68 solved: F + G (A + B T_a u_e) = nu. The solve's residual is eps times the condition
      // number (below 1e3 by eq68's rcond threshold) times the terms' size: 1e-10 of it is loose.
      const Eigen::Vector3d u1 = f.model.A + f.model.B * (T_a * f.u_e);
      const double scale = norm_sum({f.model.F.norm(), (f.model.G * u1).norm(), f.nu.norm()});
      CHECK((f.model.F + f.model.G * u1 - f.nu).norm() <= 1e-10 * scale);
      // eq70's two forms agree when u_e solves eq68 (dsn~eq70-hedge-form~1): 64 eps of the terms.
      const Eigen::Vector3d factored = paper_form::hedge_from_allocation(f.model.G, f.model.B, T_a, f.u_e, f.u2_hat);
      const double hedge_scale = norm_sum({f.nu.norm(), f.model.F.norm(), (f.model.G * u1).norm()});
      CHECK((f.nu_h - factored).norm() <= 1e-10 * hedge_scale);
    }
    previous = f;
  }
  CHECK(unheld_frames > 250);  // the inversion checks above ran on most frames
}

// [utest->req~fig1~1]
// [utest->dsn~sim-setup-nonadaptive~1]
TEST_CASE("fig1 without adaptation: the NN output and the hedge are zero at every frame, the estimator still runs",
          "[flightcontrol][fig1][f15-controller]") {
  const TrimView v = trim_view();
  F15ControllerConfig config = v.config;
  config.adaptation = false;
  F15Controller controller(config, v.m, v.u2);
  F15Commands y_c;
  y_c.alpha_rad = 0.6;  // far enough to hit the stabilator's limits
  bool estimator_moved = false;
  for (int k = 0; k < 200; ++k) {
    const F15Frame f = controller.step(perturbed_measurements(v.m, k), y_c);
    CHECK(f.nu_ad.isZero(0.0));
    CHECK(f.nu_h.isZero(0.0));
    estimator_moved = estimator_moved || f.u2_hat != v.u2;
  }
  CHECK(estimator_moved);
}

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("F-15 controller: each diagnostic switch changes only what it names", "[flightcontrol][f15-controller]") {
  const TrimView v = trim_view();
  const F15Commands c = alpha_step();
  F15Controller design(v.config, v.m, v.u2);
  const std::vector<F15Frame> base = run_frames(design, v.m, c, 30);
  CHECK(v.config.diagnostics.is_design());

  SECTION("a unit Gamma scale and unit factors reproduce the design bit for bit") {
    F15ControllerConfig config = v.config;
    config.diagnostics.gamma_scale = 1.0;
    config.diagnostics.nn_input_scale = 1.0;
    F15Controller same(config, v.m, v.u2);
    const std::vector<F15Frame> frames = run_frames(same, v.m, c, 30);
    for (std::size_t k = 0; k < frames.size(); ++k) CHECK(frames[k].nu_ad == base[k].nu_ad);
  }
  SECTION("a channel switched off has nu_ad = 0 and frozen weights; the others are unchanged") {
    F15ControllerConfig config = v.config;
    config.diagnostics.network_on = {true, false, true};
    F15Controller off(config, v.m, v.u2);
    const std::vector<F15Frame> frames = run_frames(off, v.m, c, 30);
    CHECK_FALSE(config.diagnostics.is_design());
    for (const F15Frame& f : frames) {
      CHECK(f.nu_ad(1) == 0.0);
      CHECK(f.W_norm[1] == base.front().W_norm[1]);
    }
    CHECK(base.back().nu_ad(1) != 0.0);  // the alpha network does adapt in the design
  }
  SECTION("no hedge: nu_h = 0 while the networks adapt") {
    F15ControllerConfig config = v.config;
    config.diagnostics.hedge = false;
    F15Controller unhedged(config, v.m, v.u2);
    for (const F15Frame& f : run_frames(unhedged, v.m, c, 30)) CHECK(f.nu_h.isZero(0.0));
    CHECK_FALSE(base.back().nu_h.isZero(0.0));
  }
  SECTION("a zero training scale leaves only the leakage, which keeps W at W0 = 0") {
    F15ControllerConfig config = v.config;
    config.diagnostics.training_scale = {0.0, 0.0, 0.0};
    F15Controller untrained(config, v.m, v.u2);
    for (const F15Frame& f : run_frames(untrained, v.m, c, 30)) CHECK(f.nu_ad.isZero(0.0));
  }
  SECTION("the terms of eq13 are reported: training and leakage of W, and ||W - W0||") {
    const F15Frame& f = base.back();
    CHECK(f.terms[1].W_training > 0.0);
    CHECK(f.terms[1].W_change == Approx(f.W_norm[1]).epsilon(1e-12));  // W0 = 0
    CHECK(f.terms[1].W_leakage == Approx(v.config.table1.channels[1].kappa * f.terms[1].W_change).epsilon(1e-12));
  }
  SECTION("the true-error switch refuses a frame without the true error") {
    F15ControllerConfig config = v.config;
    config.diagnostics.true_error = true;
    F15Controller truth(config, v.m, v.u2);
    CHECK_THROWS_WITH(truth.step(v.m, c), Catch::Contains("true E"));
    const Eigen::VectorXd E = Eigen::VectorXd::Zero(5);
    CHECK_NOTHROW(truth.step(v.m, c, &E));
  }
}
