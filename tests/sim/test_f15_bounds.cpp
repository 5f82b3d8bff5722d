#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "andi/design/f15_channels.hpp"
#include "andi/design/linear_design.hpp"
#include "andi/design/observer.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/sim/f15_bounds.hpp"

using namespace andi;

namespace {

// n samples of mu = (1, x) with x uniform in [-1, 1]^n1, from a seed.
std::vector<Eigen::VectorXd> random_inputs(Eigen::Index n1, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::VectorXd> mu;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd m(n1 + 1);
    m(0) = 1.0;
    for (Eigen::Index j = 1; j <= n1; ++j) m(j) = u(rng);
    mu.push_back(m);
  }
  return mu;
}

// The fitted channel of a short adaptive sim2 (the commands come at 5 s; 6 s covers the step).
const sim::F15RunSamples& short_sim2() {
  static const sim::F15RunSamples samples = [] {
    sim::F15RunOptions o;
    o.scenario = sim::F15Case::sim2;
    o.duration_s = 6.0;
    return sim::f15_run_samples(o, 0.0);
  }();
  return samples;
}

}  // namespace

// [utest->dsn~bounds-f15-constants~1]
TEST_CASE(
    "F-15 bounds: the output-layer fit recovers a W it can represent and leaves a residual orthogonal to the "
    "hidden outputs otherwise",
    "[sim][bounds][f15bounds]") {
  const Eigen::Index n1 = 4, n2 = 6;
  const Eigen::VectorXd a = nn::draw_activation_potentials(n2, 3);
  const nn::ShlWeights truth = nn::initial_weights(n1, n2, 1, 4, 0.8);
  Eigen::VectorXd W = Eigen::VectorXd::LinSpaced(n2 + 1, -1.0, 2.0);
  const std::vector<Eigen::VectorXd> mu = random_inputs(n1, 200, 5);
  std::vector<double> exact, other;
  for (const auto& m : mu) {
    const double net = W.dot(nn::hidden_layer(a, truth.V.transpose() * m).sigma_bar);
    exact.push_back(net);
    other.push_back(net + std::sin(3.0 * m(1)) * m(2));  // not in the span of the hidden outputs
  }
  const sim::OutputLayerFit fit = sim::fit_output_layer(a, truth.V, mu, exact);
  CHECK(fit.weights.V == truth.V);
  CHECK(fit.rank == n2 + 1);
  // The hidden-layer matrix of 200 well-spread samples is well conditioned here; the fit's
  // error is rounding times its condition number, far below 1e-8 of ||W|| (about 3).
  CHECK((fit.weights.W - W).norm() <= 1e-8 * W.norm());
  CHECK(fit.max_residual <= 1e-10);

  const sim::OutputLayerFit approx = sim::fit_output_layer(a, truth.V, mu, other);
  CHECK(approx.max_residual > 1e-3);
  CHECK(approx.max_residual >= approx.rms_residual);
  // The least-squares optimality condition S^T r = 0, to rounding of ||S|| ||y||.
  Eigen::VectorXd normal = Eigen::VectorXd::Zero(n2 + 1);
  double residual_max = 0.0, y_norm = 0.0;
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const Eigen::VectorXd s = nn::hidden_layer(a, truth.V.transpose() * mu[k]).sigma_bar;
    const double r = other[k] - approx.weights.W.col(0).dot(s);
    normal += r * s;
    residual_max = std::max(residual_max, std::abs(r));
    y_norm += other[k] * other[k];
  }
  CHECK(residual_max == Approx(approx.max_residual).epsilon(1e-12));
  CHECK(normal.norm() <= 1e-10 * std::sqrt(static_cast<double>(mu.size() * (n2 + 1))) * std::sqrt(y_norm));

  CHECK_THROWS_AS(sim::fit_output_layer(a, truth.V, mu, std::vector<double>(3, 0.0)), Error);
}

// [utest->dsn~bounds-f15-constants~1]
TEST_CASE(
    "F-15 bounds: with V0 = 0 every hidden unit gives the same output, the fit has rank 1 and the minimum-norm W, "
    "not one made of rounding",
    "[sim][bounds][f15bounds]") {
  // The F-15 controller's V0 is zero (dsn~bounds-f15-constants~1: ||V*||_F = 0), so sigma(V0^T mu)
  // is the same constant for every unit and sample: the hidden-layer matrix S = [1, c, ..., c] has
  // rank 1 exactly. Its least-squares W of least norm spreads the fit over the equal columns.
  const Eigen::Index n1 = 22, n2 = 10;
  const Eigen::VectorXd a = nn::draw_activation_potentials(n2, 3);
  const Eigen::MatrixXd V0 = Eigen::MatrixXd::Zero(n1 + 1, n2);
  const std::vector<Eigen::VectorXd> mu = random_inputs(n1, 2001, 11);
  std::vector<double> target;
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.3, 0.4);
  for (std::size_t k = 0; k < mu.size(); ++k) target.push_back(noise(rng));
  const sim::OutputLayerFit fit = sim::fit_output_layer(a, V0, mu, target);
  CHECK(fit.rank == 1);
  // The best constant is the mean; the minimum-norm W puts it on the direction (1, c, ..., c).
  const Eigen::VectorXd s = nn::hidden_layer(a, Eigen::VectorXd::Zero(n2)).sigma_bar;
  double mean = 0.0;
  for (const double t : target) mean += t;
  mean /= static_cast<double>(target.size());
  const Eigen::VectorXd W_min = mean * s / s.squaredNorm();
  INFO("||W|| = " << fit.weights.W.norm() << ", minimum norm " << W_min.norm());
  // Rounding of the mean and of the decomposition: a few eps of |mean| / ||s|| per entry.
  CHECK((fit.weights.W.col(0) - W_min).norm() <= 1e-12 * (1.0 + W_min.norm()));
}

// [utest->dsn~bounds-f15-constants~1]
// [utest->dsn~eq37-per-channel~1]
TEST_CASE(
    "F-15 bounds: the replayed networks are the controller's, the channel designs are the blocks of its design, "
    "and each channel's theorem is assembled from the fitted constants",
    "[sim][bounds][f15bounds]") {
  const sim::F15RunSamples& s = short_sim2();
  CHECK(s.replay_gap <= 1e-12);  // f15_run_samples throws above this; the run must also have fed the NN
  CHECK(s.window_end_s == Approx(6.0));
  // The per-channel P are the blocks of the controller's 5 x 5 P (block-diagonal eq32).
  const flightcontrol::F15ControllerConfig c;
  const design::LinearDesign full =
      design::linear_design({design::ChannelModel::first_order(c.reference.roll_time_constant),
                             design::ChannelModel::second_order(c.reference.omega_n, c.reference.zeta),
                             design::ChannelModel::second_order(c.reference.omega_n, c.reference.zeta)},
                            design::f15_lyapunov_weight(c.roll_lyapunov_weight, c.reference), c.observer_speed,
                            c.frame_s, design::ObserverStepping::zero_order_hold);
  const Eigen::Index offsets[3] = {0, 1, 3}, orders[3] = {1, 2, 2};
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("channel " << i);
    const Eigen::Index o = offsets[i], r = orders[i];
    CHECK(s.designs[i].reference.r.total() == r);
    // Two solves of the same Lyapunov equation, one of them embedded in a block-diagonal one:
    // equal to rounding of ||P|| (about 230 for the pitch block).
    CHECK((s.designs[i].P - full.P.block(o, o, r, r)).norm() <= 1e-10 * full.P.norm());
    CHECK(s.channels[i].mu.size() == 601);
    CHECK(s.channels[i].E.front().size() == r);
  }

  for (std::size_t i = 0; i < 3; ++i) {
    INFO("channel " << i);
    const sim::F15ChannelBounds b = sim::f15_channel_bounds(s, i, {});
    const sim::F15ChannelSamples& ch = s.channels[i];
    const nn::AdaptiveElement& net = s.networks[i];
    CHECK(b.order == orders[i]);
    CHECK(b.samples == ch.mu.size());
    CHECK(b.inputs.gamma2 == nn::residual_bound_constants({net.activation_potentials.maxCoeff(), b.mu_max, b.V_star,
                                                           b.W_star, b.fit.max_residual, 10})
                                 .gamma2);
    CHECK(b.V_star == net.initial.V.norm());
    CHECK(b.inputs.W_minus_W0_norm == (b.fit.weights.W - net.initial.W).norm());
    CHECK(b.inputs.V_minus_V0_norm == 0.0);
    // D holds every sample, and mu_max is at least every sample's ||mu||.
    double sup_E = 0.0, sup_mu = 0.0;
    for (std::size_t k = 0; k < ch.mu.size(); ++k) {
      const Eigen::VectorXd x = ch.mu[k].tail(23);
      CHECK(((x - b.domain.lower).minCoeff() >= 0.0 && (b.domain.upper - x).minCoeff() >= 0.0));
      sup_E = std::max(sup_E, ch.E[k].norm());
      sup_mu = std::max(sup_mu, ch.mu[k].norm());
    }
    CHECK(b.sup_E == sup_E);
    CHECK(b.mu_max >= sup_mu);
    CHECK(b.theorem.R == (b.R_from_domain ? b.radius.R : b.sup_zeta));
    CHECK(b.sup_zeta >= std::max({b.sup_E, b.sup_E_tilde, b.sup_Z_tilde}));
    // The finding: with these constants no channel meets the theorem's conditions (the repaired
    // radicands of eq46 are not all positive), as for the benchmark (dsn~thm1-design-search~1).
    CHECK_FALSE(b.theorem.repaired_bound.bound_exists.holds());
  }
}

// [utest->req~bounds-report~1]
TEST_CASE("F-15 bounds report: every channel in the Markdown and the JSON, and a run without adaptation is refused",
          "[sim][bounds][f15bounds]") {
  sim::F15BoundsOptions o;
  o.scenario = sim::F15Case::sim2;
  o.until_s = 6.5;
  o.ipopt_starts = 0;
  const sim::BoundsReport r = sim::f15_bounds_report(o);
  INFO(r.markdown);
  REQUIRE(r.json["channels"].size() == 3);
  const char* names[3] = {"p_s", "alpha", "beta"};
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(r.json["channels"][i]["channel"] == names[i]);
    CHECK(r.markdown.find(std::string("### ") + names[i]) != std::string::npos);
    CHECK(r.json["channels"][i]["fit"]["eps_m_lower_bound"].get<double>() >= 0.0);
  }
  CHECK(r.json["window_end_s"].get<double>() == Approx(6.5));

  sim::F15RunOptions fixed;
  fixed.adaptation = false;
  CHECK_THROWS_AS(sim::f15_run_samples(fixed, 1.0), Error);
}

// [utest->dsn~bounds-f15-constants~1]
TEST_CASE("F-15 bounds: the output-layer fit refuses no samples, unequal counts and a non-finite target, naming them",
          "[sim][bounds][f15bounds]") {
  const Eigen::VectorXd a = nn::draw_activation_potentials(3, 2);
  const nn::ShlWeights w = nn::initial_weights(2, 3, 1, 4, 0.8);
  CHECK_THROWS_AS(sim::fit_output_layer(a, w.V, {}, {}), Error);
  CHECK_THROWS_WITH(
      sim::fit_output_layer(a, w.V, {}, {}),
      Catch::Contains("the fit needs as many targets as NN inputs and at least one, got 0 inputs and 0 targets"));
  const std::vector<Eigen::VectorXd> mu = random_inputs(2, 3, 9);
  CHECK_THROWS_WITH(sim::fit_output_layer(a, w.V, mu, {1.0, 2.0}), Catch::Contains("got 3 inputs and 2 targets"));
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    CHECK_THROWS_AS(sim::fit_output_layer(a, w.V, mu, {1.0, bad, 2.0}), Error);
    CHECK_THROWS_WITH(
        sim::fit_output_layer(a, w.V, mu, {1.0, bad, 2.0}),
        Catch::Contains("bounds (dsn~bounds-f15-constants~1): fit target = ") && Catch::Contains("is not finite"));
  }
  // One sample is enough: the minimum-norm W meets it exactly.
  const sim::OutputLayerFit one = sim::fit_output_layer(a, w.V, {mu[0]}, {0.75});
  CHECK(one.rank == 1);
  CHECK(one.max_residual <= 1e-12);
  CHECK(one.rms_target == 0.75);
}

// [utest->req~bounds-report~1]
TEST_CASE("F-15 bounds: a run without adaptation is refused with its scenario label", "[sim][bounds][f15bounds]") {
  sim::F15RunOptions o;
  o.adaptation = false;
  CHECK_THROWS_WITH(sim::f15_run_samples(o, 1.0),
                    Catch::Contains("bounds (req~bounds-report~1): sim1-no-adaptation flies without the networks"));
  o.scenario = sim::F15Case::sim2;
  o.rss = false;
  o.tvc = false;
  CHECK_THROWS_AS(sim::f15_run_samples(o, 1.0), Error);
  CHECK_THROWS_WITH(sim::f15_run_samples(o, 1.0), Catch::Contains("sim2-no-adaptation-no-rss-no-tvc flies without"));
}

// [utest->dsn~eq37-per-channel~1]
TEST_CASE("F-15 bounds: a channel index past the three channels is refused as an Error naming it",
          "[sim][bounds][f15bounds]") {
  const sim::F15RunSamples none;
  CHECK_THROWS_AS(sim::f15_channel_bounds(none, 3, {1, true}), Error);
  CHECK_THROWS_WITH(sim::f15_channel_bounds(none, 3, {1, true}),
                    Catch::Contains("channel 3 does not exist (the F-15 has 3: p_s, alpha, beta)"));
}

// [utest->dsn~bounds-f15-design-search~1]
TEST_CASE(
    "F-15 bounds: the design search runs on the roll channel only, and the design it finds has the bound it "
    "reports when the theorem is evaluated there again",
    "[sim][bounds][f15bounds][ipopt]") {
  const sim::F15RunSamples& s = short_sim2();
  for (std::size_t i = 1; i < 3; ++i) {
    INFO("channel " << i);
    const sim::F15ChannelBounds b = sim::f15_channel_bounds(s, i, {.ipopt_starts = 0, .design_search = true});
    CHECK(b.quadratic_form_obstructed);  // a = (9, 9): H22 <= 0 for every design
    CHECK_FALSE(b.design_search);
  }
  CHECK_FALSE(sim::f15_channel_bounds(s, 0, {}).design_search);  // not asked

  const sim::F15ChannelBounds b = sim::f15_channel_bounds(s, 0, {.ipopt_starts = 0, .design_search = true});
  CHECK_FALSE(b.quadratic_form_obstructed);
  REQUIRE(b.design_search);
  const stability::DesignSearchResult& ds = *b.design_search;
  INFO(ds.summary);
  CHECK(ds.reading == stability::RadiusReading::quadratic_form);
  // The controller's design is the search's reference point: the report's own h.
  CHECK(ds.paper.margin == Approx(b.theorem.quadratic.h).epsilon(1e-12));
  // The finding of dsn~bounds-f15-design-search~1 on this window: a design of the box is bounded.
  REQUIRE(ds.feasible);
  REQUIRE(ds.best.lambda);
  stability::Theorem1Inputs in = b.inputs;
  in.Q = ds.best.q.asDiagonal();
  in.Q_tilde = ds.best.q_tilde.asDiagonal();
  in.A_tilde = design::observer_design(s.designs[0].reference, ds.best.k_obs).A_tilde;
  const stability::Theorem1Report again = stability::theorem1(in);
  CHECK(again.quadratic.h > 0.0);
  CHECK(again.quadratic.h == Approx(ds.best.margin).epsilon(1e-12));
  REQUIRE(again.quadratic_bound.lambda);
  CHECK(*again.quadratic_bound.lambda == Approx(*ds.best.lambda).epsilon(1e-12));
  CHECK(ds.best.k_obs >= 1.5);
  CHECK(ds.best.k_obs <= 100.0);
}
