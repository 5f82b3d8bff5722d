#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "andi/sim/adaptation_diagnosis.hpp"
#include "andi/sim/parameters.hpp"

namespace sim = andi::sim;

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("adaptation diagnosis: the steady error gains of the F-15 design are tau P_p and P_12 / K_P") {
  const andi::flightcontrol::F15ControllerConfig config;
  sim::F15RunOptions options;
  options.scenario = sim::F15Case::sim2;
  options.duration_s = 0.01;  // one frame: only the design is read
  sim::apply_named_configuration(options, "first-choices");
  const sim::AdaptationDiagnosis d = sim::diagnose_adaptation(options, 0.0, 0.01);
  // p_s: A_M = -1/tau, P_p = Q_p tau / 2 = 1/2 at Q_p = 1/tau (dsn~eq74-roll-channel-q~1): c = tau P_p = 0.15 s.
  // alpha, beta: eq74's Q with K_P = K_D = 9 gives P_12 = 364.5 / 18 = 20.25, c = P_12 / K_P = 2.25.
  const double tau = config.reference.roll_time_constant;
  CHECK(d.channels[0].error_gain == Approx(tau * 0.5).epsilon(1e-12));
  CHECK(d.channels[1].error_gain == Approx(20.25 / 9.0).epsilon(1e-12));
  CHECK(d.channels[2].error_gain == Approx(20.25 / 9.0).epsilon(1e-12));
}

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("adaptation diagnosis: the sigma-modification share is the equilibrium of a simulated scalar loop") {
  // A first-order channel E_dot = -E/tau + (nu_ad - Delta) with a frozen basis b (b^T b = s)
  // and eq13's W law, W_dot = -Gamma (b r + kappa W), r = P E, stepped to its equilibrium.
  const double tau = 0.3, P = 0.5, kappa = 0.5, Gamma = 3.0, Delta = 0.6;
  const Eigen::Vector3d b(1.0, 0.6, 0.3);
  double E = 0.0;
  Eigen::Vector3d W = Eigen::Vector3d::Zero();
  const double h = 1e-3;
  for (int k = 0; k < 200000; ++k) {  // 200 s: far beyond the slowest time constant (about 1 s)
    const double nu_ad = W.dot(b);
    const double r = P * E;
    E += h * (-E / tau + nu_ad - Delta);
    W += h * (-Gamma * (b * r + kappa * W));
  }
  const double measured = (Delta - W.dot(b)) / Delta;
  // c = -B^T P A_M^-1 B = tau P for this channel.
  CHECK(measured == Approx(sim::sigma_modification_share(b.squaredNorm(), tau * P, kappa)).epsilon(1e-9));
  CHECK_THROWS_WITH(sim::sigma_modification_share(1.0, 1.0, 0.0), Catch::Contains("kappa"));
}

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("adaptation diagnosis: the frame-oscillation index is 0 for a ramp and 1 for a period-3 cycle") {
  std::vector<double> ramp, cycle, offset_cycle;
  for (int k = 0; k < 302; ++k) {  // 300 inner frames: whole cycles
    ramp.push_back(0.5 + 0.01 * k);
    const double c = (k % 3 == 0) ? 2.0 : -1.0;  // mean zero over every three frames
    cycle.push_back(c);
    offset_cycle.push_back(3.0 + c);
  }
  CHECK(sim::frame_oscillation_index(ramp) == Approx(0.0).margin(1e-14));
  CHECK(sim::frame_oscillation_index(cycle) == Approx(1.0).epsilon(1e-12));
  // About a mean of 3: RMS(c) / RMS(3 + c) = sqrt(2) / sqrt(11).
  CHECK(sim::frame_oscillation_index(offset_cycle) == Approx(std::sqrt(2.0 / 11.0)).epsilon(1e-12));
  CHECK(sim::frame_oscillation_index({}) == 0.0);
  CHECK(sim::frame_oscillation_index({0.0, 0.0, 0.0}) == 0.0);
}

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("adaptation diagnosis: sim2's measured share agrees with the equilibrium once the frame-rate cycle is gone") {
  // The finding of dsn~f15-adaptation-diagnosis~1 on the first choices: with the control taps'
  // difference quotients scaled out of the loop, every channel's uncancelled share of Delta over
  // [10, 20] s is the static equilibrium of eq13 within 0.01 of Delta (the prediction neglects V's
  // law, whose terms are two orders smaller, and Delta's variation over the window).
  sim::F15RunOptions options;
  options.scenario = sim::F15Case::sim2;
  sim::apply_named_configuration(options, "first-choices");
  options.controller.diagnostics.nn_control_quotient_scale = 1e6;
  const sim::AdaptationDiagnosis d = sim::diagnose_adaptation(options, 10.0, 20.0);
  for (const sim::ChannelDiagnosis& c : d.channels) {
    CHECK(c.measured_share == Approx(c.predicted_share).margin(0.01));
    CHECK(c.frame_oscillation < 0.01);
    CHECK(c.V_training < 0.05 * c.W_training);
  }
  // At the first choices' scales the beta network's output cycles with a period of three frames.
  options.controller.diagnostics.nn_control_quotient_scale = 1.0;
  const sim::AdaptationDiagnosis first = sim::diagnose_adaptation(options, 10.0, 20.0);
  CHECK(first.channels[2].frame_oscillation > 0.2);
  CHECK(first.channels[2].rms_ratio > 0.25);
  // The calibrated defaults (V0 = 0, Q_p = 1/tau^3, k_obs = 60): no cycle, the equilibrium holds,
  // and the roll share falls to 1 / (1 + s tau P_p / kappa_p) with P_p = 1/(2 tau^2), below 0.1.
  sim::F15RunOptions calibrated;
  calibrated.scenario = sim::F15Case::sim2;
  const sim::AdaptationDiagnosis c = sim::diagnose_adaptation(calibrated, 10.0, 20.0);
  for (const sim::ChannelDiagnosis& ch : c.channels) {
    CHECK(ch.measured_share == Approx(ch.predicted_share).margin(0.01));
    CHECK(ch.frame_oscillation < 0.01);
  }
  CHECK(c.channels[0].measured_share < 0.1);
}

// [utest->dsn~f15-adaptation-diagnosis~1]
TEST_CASE("adaptation diagnosis: an empty window is refused") {
  sim::F15RunOptions options;
  options.duration_s = 0.05;
  CHECK_THROWS_WITH(sim::diagnose_adaptation(options, 2.0, 1.0), Catch::Contains("empty"));
  CHECK_THROWS_WITH(sim::diagnose_adaptation(options, 5.0, 6.0), Catch::Contains("no frame"));
}
