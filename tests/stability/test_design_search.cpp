#include <catch2/catch.hpp>

#include <cmath>

#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/stability/design_search.hpp"

using namespace andi;
using namespace andi::stability;

namespace {

// A design of the eq25 / eq30 form with its observer, scalar adaptation gains, the NN constants
// of a small network (n1 = 1, n2 = 4) and R.
struct SearchCase {
  design::ReferenceModel reference;
  double k_obs = 0.0;
  Theorem1Inputs in;
};

SearchCase search_case(const design::ChannelModel& channel, const Eigen::MatrixXd& Q, double k_obs) {
  SearchCase c{design::reference_model({channel}), k_obs, {}};
  const design::MatchingGains gains = design::matching_gains(c.reference);
  set_linear_design(c.in, c.reference, gains, design::observer_design(c.reference, k_obs));
  set_adaptation_gains(c.in, nn::AdaptationGains::scalar(1, 4, 1.0, 1.0, 1.0, 1.0));
  const Eigen::Index r = c.reference.r.total();
  c.in.Q = Q;
  c.in.Q_tilde = Eigen::MatrixXd::Identity(r, r);
  c.in.gamma1 = 1e-3;
  c.in.gamma2 = 0.5;
  c.in.alpha1 = std::sqrt(5.0);
  c.in.alpha2 = 1.0;
  c.in.W_minus_W0_norm = 1.0;
  c.in.V_minus_V0_norm = 1.0;
  c.in.R = 2000.0;
  return c;
}

// The first-order channel of the proof checks' closed loop (tau = 1 s, Q = 0.02, k_obs = 10).
SearchCase first_order_case() {
  return search_case(design::ChannelModel::first_order(1.0), Eigen::MatrixXd::Constant(1, 1, 0.02), 10.0);
}

// The benchmark's reference model (omega_n = 2 rad/s, zeta = 1) with eq74's rule for Q.
SearchCase second_order_case() {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2);
  Q.diagonal() << 32.0, 8.0;  // zeta omega_n^5, zeta omega_n^3
  return search_case(design::ChannelModel::second_order(2.0, 1.0), Q, 40.0);
}

Theorem1Report report_at(const SearchCase& c, const DesignPoint& p) {
  Theorem1Inputs in = c.in;
  in.Q = p.q.asDiagonal();
  in.Q_tilde = p.q_tilde.asDiagonal();
  in.A_tilde = design::observer_design(c.reference, p.k_obs).A_tilde;
  return theorem1(in);
}

}  // namespace

// [utest->dsn~thm1-design-search~1]
TEST_CASE(
    "design search, first-order channel: the quadratic-form radius is minimised below the paper-style design's "
    "and below every one of 200 seeded feasible designs of the box",
    "[stability][design-search][ipopt]") {
  const SearchCase c = first_order_case();
  const DesignSearchSpace space;
  const DesignSearchResult s =
      search_design(c.in, c.reference, c.k_obs, RadiusReading::quadratic_form, space, {.starts = 4, .seed = 3});
  INFO(s.summary);
  REQUIRE(s.paper.lambda.has_value());  // lambda_min(H) = 0.0199 for this design
  REQUIRE(s.feasible);
  REQUIRE(s.radius_search.has_value());
  CHECK(s.radius_search->converged >= 1);
  REQUIRE(s.best.lambda.has_value());
  CHECK(s.best.margin > 0.0);
  CHECK(*s.best.lambda <= *s.paper.lambda);
  // The reported design is what theorem1() says of it.
  const Theorem1Report at_best = report_at(c, s.best);
  CHECK(*at_best.quadratic_bound.lambda == Approx(*s.best.lambda).epsilon(1e-12));
  // Sampled cross-check: no seeded design of the box has a smaller lambda (Ipopt's tolerance
  // 1e-8 on a radius of order 10^2 allows 1e-6 relative).
  nn::SeededUniform draw(99);
  int feasible = 0;
  for (int k = 0; k < 200; ++k) {
    DesignPoint p;
    p.q = Eigen::VectorXd::Constant(1, std::pow(10.0, draw.next(space.log10_q_min, space.log10_q_max)));
    p.q_tilde = Eigen::VectorXd::Constant(1, std::pow(10.0, draw.next(space.log10_q_min, space.log10_q_max)));
    p.k_obs = std::pow(10.0, draw.next(std::log10(space.k_obs_min), std::log10(space.k_obs_max)));
    const Theorem1Report r = report_at(c, p);
    if (!r.quadratic_bound.lambda) continue;
    ++feasible;
    CHECK(*s.best.lambda <= *r.quadratic_bound.lambda * (1.0 + 1e-6));
  }
  CHECK(feasible >= 10);
}

// [utest->dsn~thm1-design-search~1]
TEST_CASE(
    "design search, repaired radius: no design exists even for a first-order channel, and the best margin "
    "respects Lambda_1^2 <= -(gamma1 + gamma2) ||PB|| (dsn~eq46-lambda1-never-real~1)",
    "[stability][design-search][ipopt]") {
  for (const SearchCase& c : {first_order_case(), second_order_case()}) {
    const DesignSearchResult s =
        search_design(c.in, c.reference, c.k_obs, RadiusReading::repaired, {}, {.starts = 4, .seed = 5});
    INFO(s.summary);
    CHECK_FALSE(s.feasible);
    CHECK_FALSE(s.radius_search.has_value());
    CHECK(s.best.margin < 0.0);
    CHECK(s.summary.find("no design in the box satisfies the conditions") != std::string::npos);
    const Theorem1Report r = report_at(c, s.best);
    CHECK(s.best.margin <= -(c.in.gamma1 + c.in.gamma2) * r.constants.b);
    // The search starts at the paper's design and only improves on it.
    CHECK(s.best.margin >= s.paper.margin - 1e-9 * std::abs(s.paper.margin));
  }
}

// [utest->dsn~thm1-design-search~1]
// [utest->dsn~eq45-completion-of-squares~1]
TEST_CASE(
    "design search, quadratic form on the benchmark's second-order channel: no design exists, and the best "
    "lambda_min(H) respects H22 <= 2 ||Ptilde B|| (sqrt(1 + a_r^2) - k_em) < 0",
    "[stability][design-search][ipopt]") {
  const SearchCase c = second_order_case();
  const DesignSearchResult s =
      search_design(c.in, c.reference, c.k_obs, RadiusReading::quadratic_form, {}, {.starts = 4, .seed = 7});
  INFO(s.summary);
  CHECK_FALSE(s.feasible);
  CHECK(s.best.margin < 0.0);
  CHECK(s.best.margin >= s.paper.margin - 1e-9 * std::abs(s.paper.margin));
  const Theorem1Report r = report_at(c, s.best);
  const double a_r = c.reference.channels[0].a(1);
  CHECK(s.best.margin <= 2.0 * r.constants.b_tilde * (std::sqrt(1.0 + a_r * a_r) - r.constants.k_em));
}

// [utest->dsn~thm1-design-search~1]
TEST_CASE("design search refuses an inverted box", "[stability][design-search]") {
  const SearchCase c = first_order_case();
  DesignSearchSpace space;
  space.k_obs_min = 1.0;
  CHECK_THROWS_AS(search_design(c.in, c.reference, c.k_obs, RadiusReading::repaired, space, {.starts = 2, .seed = 1}),
                  StabilityInputError);
  space = {};
  space.log10_q_min = 4.0;
  CHECK_THROWS_WITH(search_design(c.in, c.reference, c.k_obs, RadiusReading::repaired, space, {.starts = 2, .seed = 1}),
                    Catch::Contains("dsn~thm1-design-search~1"));
}

// [utest->dsn~bounds-f15-design-search~1]
TEST_CASE(
    "design search: the quadratic form is obstructed exactly for relative degree >= 2 with "
    "a_1^2 + .. + a_(r-1)^2 >= 1, and there no design of the box has lambda_min(H) > 0",
    "[stability][design-search]") {
  CHECK_FALSE(quadratic_form_obstructed(design::ChannelModel::first_order(0.01)));  // a_1 = 100: r = 1 is never
  CHECK_FALSE(quadratic_form_obstructed(design::ChannelModel::first_order(1.0)));
  CHECK(quadratic_form_obstructed(design::ChannelModel::second_order(2.0, 1.0)));        // the benchmark: a_1 = 4
  CHECK(quadratic_form_obstructed(design::ChannelModel::second_order(3.0, 1.5)));        // the F-15's a = (9, 9)
  CHECK(quadratic_form_obstructed(design::ChannelModel::second_order(1.0, 0.3)));        // a_1 = 1: the edge counts
  CHECK_FALSE(quadratic_form_obstructed(design::ChannelModel::second_order(0.9, 2.0)));  // a_1 = 0.81, a_2 = 3.6
  // Third order: a_1^2 + a_2^2 decides, a_3 does not.
  CHECK_FALSE(quadratic_form_obstructed(design::ChannelModel{Eigen::Vector3d(0.6, 0.7, 50.0)}));
  CHECK(quadratic_form_obstructed(design::ChannelModel{Eigen::Vector3d(0.6, 0.9, 0.1)}));
  // The claim behind it, on the benchmark's channel (obstructed): every sampled design of the box has
  // lambda_min(H) <= H22 <= 0.
  const SearchCase c = second_order_case();
  REQUIRE(quadratic_form_obstructed(c.reference.channels[0]));
  nn::SeededUniform draw(2026);
  for (int k = 0; k < 50; ++k) {
    DesignPoint p;
    p.q = Eigen::Vector2d(std::pow(10.0, draw.next(-3.0, 3.0)), std::pow(10.0, draw.next(-3.0, 3.0)));
    p.q_tilde = Eigen::Vector2d(std::pow(10.0, draw.next(-3.0, 3.0)), std::pow(10.0, draw.next(-3.0, 3.0)));
    p.k_obs = draw.next(1.5, 100.0);
    CHECK(report_at(c, p).quadratic.h <= 0.0);
  }
}
