#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "andi/aircraft/units.hpp"
#include "andi/design/control_law.hpp"
#include "andi/design/discretization.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "flightcontrol/hedging_cases.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
using andi::aircraft::units::rad_from_deg;
using andi::testing::kEps;
using andi::testing::OnboardModel;

namespace {

using andi::design::kControllerPeriod;

// Induced infinity norm (max row sum) and vector infinity norm: the scales of the rounding bounds.
template <typename M>
double norm_inf(const Eigen::MatrixBase<M>& m) {
  return m.cwiseAbs().rowwise().sum().maxCoeff();
}

// The eight entries grouped by the limit they share: aileron, the stabilator pair (delta_e,
// delta_DT), rudder, the two nozzles.
const std::vector<std::vector<Eigen::Index>> kLimitGroups = {
    {effector::aileron},
    {effector::stabilator, effector::differential_stabilator},
    {effector::rudder},
    {effector::nozzle_pitch_left, effector::nozzle_yaw_left, effector::nozzle_pitch_right, effector::nozzle_yaw_right}};

andi::aircraft::f15::PositionRateLimit& group_limit(EstimatorModel& limits, std::size_t group) {
  switch (group) {
    case 0: return limits.aileron;
    case 1: return limits.stabilator;
    case 2: return limits.rudder;
    default: return limits.nozzle;
  }
}

// The largest deflection of a group as its position limit sees it: the surfaces e +- DT for the
// stabilator pair, the larger radius for the nozzles.
double group_extent(const EffectorVector& u2, std::size_t group) {
  namespace e = effector;
  switch (group) {
    case 1: return std::abs(u2[e::stabilator]) + std::abs(u2[e::differential_stabilator]);
    case 3:
      return std::max(std::hypot(u2[e::nozzle_pitch_left], u2[e::nozzle_yaw_left]),
                      std::hypot(u2[e::nozzle_pitch_right], u2[e::nozzle_yaw_right]));
    default: return std::abs(u2[kLimitGroups[group][0]]);
  }
}

// Limits that leave the move from `previous` to `command` untouched for a group: position limits
// twice the larger extent, rate limits four times the largest axis move, plus a floor.
void make_unlimited(EstimatorModel& limits, std::size_t group, const EffectorVector& previous,
                    const EffectorVector& command) {
  double move = 0.0;
  for (const Eigen::Index j : kLimitGroups[group]) move = std::max(move, std::abs(command[j] - previous[j]));
  auto& limit = group_limit(limits, group);
  limit.position_rad = 2.0 * std::max(group_extent(command, group), group_extent(previous, group)) + 0.01;
  limit.rate_rad_s = 4.0 * move / kControllerPeriod + 0.01;
}

// The model of a generated onboard model with u_e from eq68 for a pseudocontrol nu.
Eigen::Vector3d effective_control(const OnboardModel& m, const Eigen::Vector3d& nu) {
  const Eigen::Matrix3d GBT = m.G_hat * m.B_hat * m.T_a;
  return GBT.partialPivLu().solve(nu - (m.F_hat + m.G_hat * m.A_hat));
}

}  // namespace

// [utest->req~eq70~1]
// [utest->dsn~eq70-hedge-form~1]
TEST_CASE("eq70: one saturated effector hedges G_hat B_hat's column times the clipped amount",
          "[flightcontrol][eq70][hedge]") {
  andi::nn::SeededUniform draw(70);
  const OnboardModel m = andi::testing::draw_onboard_model(draw);
  namespace e = effector;
  struct Case {
    Eigen::Index effector;
    double previous_deg, command_deg, limit_deg;
  };
  // Each effector sits at its Table 2 limit and is commanded beyond it; the stabilator case
  // moves both surfaces together (delta_DT = 0), so only the delta_e column is clipped.
  for (const Case& c :
       {Case{e::aileron, 20.0, 25.0, 20.0}, Case{e::stabilator, -25.0, -30.0, -25.0}, Case{e::rudder, 30.0, 31.0, 30.0},
        Case{e::nozzle_pitch_left, 20.0, 24.0, 20.0}, Case{e::nozzle_yaw_right, -20.0, -20.5, -20.0}}) {
    EffectorVector previous = EffectorVector::Zero();
    previous[c.effector] = rad_from_deg(c.previous_deg);
    AllocationMatrix T_a = AllocationMatrix::Zero();  // route the roll demand to this effector alone
    T_a(c.effector, 0) = 1.0;
    const Eigen::Vector3d u_e(rad_from_deg(c.command_deg), 0.0, 0.0);
    const paper_form::HedgeFrame frame = paper_form::pseudocontrol_hedging_frame(
        paper_form::Hedging::on, previous, m.G_hat, m.B_hat, T_a, u_e, kControllerPeriod);
    CAPTURE(effector_names[static_cast<std::size_t>(c.effector)]);
    CHECK(frame.u2_hat[c.effector] == Approx(rad_from_deg(c.limit_deg)).epsilon(1e-15));
    const Eigen::Vector3d expected = m.G_hat * m.B_hat.col(c.effector) * rad_from_deg(c.command_deg - c.limit_deg);
    // The clipped amount is the difference of two numbers of size 0.5 rad: a few ulps of them,
    // times the column.
    const double tol = 8.0 * kEps * 0.6 * norm_inf(m.G_hat * m.B_hat.col(c.effector));
    CHECK((frame.nu_h - expected).lpNorm<Eigen::Infinity>() <= tol);
    CHECK(expected.norm() > 1e6 * tol);
  }
}

// [utest->req~eq69~1]
// [utest->req~eq70~1]
// [utest->dsn~eq70-hedge-form~1]
TEST_CASE("eq70: the hedge is exactly zero when the estimator limits nothing",
          "[flightcontrol][eq70][hedge][property]") {
  andi::testing::for_each_seed(
      "generated onboard model, u_e, and limits the command stays inside", [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        const OnboardModel m = andi::testing::draw_onboard_model(draw);
        const Eigen::Vector3d u_e(draw.next(-0.3, 0.3), draw.next(-0.3, 0.3), draw.next(-0.3, 0.3));
        const EffectorVector command = m.T_a * u_e;
        // The previous estimate within 0.01 rad of the command on every axis, and limits that cannot clip.
        EffectorVector previous = command;
        for (Eigen::Index j = 0; j < effector::count; ++j) previous[j] += draw.next(-0.01, 0.01);
        EstimatorModel limits;
        for (std::size_t g = 0; g < kLimitGroups.size(); ++g) make_unlimited(limits, g, previous, command);
        for (const paper_form::Hedging hedging : {paper_form::Hedging::on, paper_form::Hedging::off}) {
          const paper_form::HedgeFrame frame = paper_form::pseudocontrol_hedging_frame(
              hedging, previous, m.G_hat, m.B_hat, m.T_a, u_e, kControllerPeriod, limits);
          REQUIRE(frame.u2_command == command);
          REQUIRE(frame.u2_hat == command);
          REQUIRE(frame.nu_h == Eigen::Vector3d::Zero());
        }
        REQUIRE(paper_form::hedge_from_allocation(m.G_hat, m.B_hat, m.T_a, u_e, command) == Eigen::Vector3d::Zero());
      });
}

// [utest->req~eq70~1]
// [utest->dsn~eq70-hedge-form~1]
TEST_CASE(
    "eq70: when the estimator limits, the hedge is the pseudocontrol the limited effectors do not "
    "deliver, column by column",
    "[flightcontrol][eq70][hedge][property]") {
  andi::testing::for_each_seed(
      "each actuator limited or not at random (limits generated to make it so)", [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        const OnboardModel m = andi::testing::draw_onboard_model(draw);
        const Eigen::Vector3d u_e(draw.next(-0.3, 0.3), draw.next(-0.3, 0.3), draw.next(-0.3, 0.3));
        const EffectorVector command = m.T_a * u_e;
        EffectorVector previous = command;
        EstimatorModel limits;
        std::vector<bool> limited(kLimitGroups.size());
        for (std::size_t g = 0; g < kLimitGroups.size(); ++g) {
          limited[g] = draw.next() < 0.5 && group_extent(command, g) > 1e-3;
          if (limited[g]) {
            // From rest, with a rate step of half the command's largest axis (and any position
            // limit): the estimate cannot reach the command in one frame.
            double largest = 0.0;
            for (const Eigen::Index j : kLimitGroups[g]) {
              previous[j] = 0.0;
              largest = std::max(largest, std::abs(command[j]));
            }
            group_limit(limits, g).rate_rad_s = 0.5 * largest / kControllerPeriod;
            group_limit(limits, g).position_rad = draw.next(0.05, 0.5);
          } else {
            for (const Eigen::Index j : kLimitGroups[g]) previous[j] += draw.next(-0.01, 0.01);
            make_unlimited(limits, g, previous, command);
          }
        }

        const paper_form::HedgeFrame frame = paper_form::pseudocontrol_hedging_frame(
            paper_form::Hedging::on, previous, m.G_hat, m.B_hat, m.T_a, u_e, kControllerPeriod, limits);
        const EffectorVector clipped = frame.u2_command - frame.u2_hat;
        Eigen::Vector3d column_sum = Eigen::Vector3d::Zero();
        double scale = 0.0;
        for (std::size_t g = 0; g < kLimitGroups.size(); ++g) {
          bool any = false;
          for (const Eigen::Index j : kLimitGroups[g]) {
            if (!limited[g]) {
              REQUIRE(clipped[j] == 0.0);  // an effector no limit touches contributes exactly nothing
              continue;
            }
            any = any || clipped[j] != 0.0;
            column_sum += m.G_hat * m.B_hat.col(j) * clipped[j];
            scale += norm_inf(m.G_hat * m.B_hat.col(j)) * std::abs(clipped[j]);
          }
          if (limited[g]) REQUIRE(any);
        }
        // Sums of up to 8 products, formed in two different orders: 16 eps of the sum of magnitudes.
        REQUIRE((frame.nu_h - column_sum).lpNorm<Eigen::Infinity>() <= 16.0 * kEps * scale);
        // The same as the pseudocontrol of the command minus that of the estimate (eq70's bracket).
        const Eigen::Vector3d undelivered =
            achieved_pseudocontrol(m.F_hat, m.G_hat, m.A_hat, m.B_hat, frame.u2_command) -
            achieved_pseudocontrol(m.F_hat, m.G_hat, m.A_hat, m.B_hat, frame.u2_hat);
        const double bracket_scale = m.F_hat.lpNorm<Eigen::Infinity>() +
                                     norm_inf(m.G_hat) * m.A_hat.lpNorm<Eigen::Infinity>() +
                                     norm_inf(m.G_hat) * norm_inf(m.B_hat) * frame.u2_command.lpNorm<Eigen::Infinity>();
        REQUIRE((frame.nu_h - undelivered).lpNorm<Eigen::Infinity>() <= 32.0 * kEps * (scale + bracket_scale));
      });
}

// [utest->req~eq69~1]
// [utest->req~eq70~1]
// [utest->dsn~eq70-hedge-form~1]
TEST_CASE("eq69, eq70: nu - nu_hat and G_hat B_hat (T_a u_e - u2_hat) agree to rounding for u_e from eq68",
          "[flightcontrol][eq70][hedge][property]") {
  andi::testing::for_each_seed("generated model, nu, limits and estimator state", [](std::uint64_t case_seed) {
    andi::nn::SeededUniform draw(case_seed);
    const OnboardModel m = andi::testing::draw_onboard_model(draw);
    const Eigen::Vector3d nu(draw.next(-20.0, 20.0), draw.next(-20.0, 20.0), draw.next(-20.0, 20.0));
    const Eigen::Vector3d u_e = effective_control(m, nu);
    const EstimatorModel limits = andi::testing::draw_limits(draw);
    const EffectorVector previous = andi::testing::draw_state(draw, limits, 1.0);
    const EffectorVector u2_hat = actuator_estimate(previous, m.T_a * u_e, kControllerPeriod, limits);

    const Eigen::Vector3d literal =
        hedge_signal(nu, achieved_pseudocontrol(m.F_hat, m.G_hat, m.A_hat, m.B_hat, u2_hat));
    const Eigen::Vector3d factored = paper_form::hedge_from_allocation(m.G_hat, m.B_hat, m.T_a, u_e, u2_hat);
    // They differ by the residual of the eq68 solve and by the rounding of each form: both are
    // bounded by a small multiple of eps times the magnitudes of the terms (products of up to 8
    // terms, a 3 x 3 LU of a diagonally dominant matrix): 64 eps of their sum.
    const double GB = norm_inf(m.G_hat) * norm_inf(m.B_hat);
    const double scale = nu.lpNorm<Eigen::Infinity>() + m.F_hat.lpNorm<Eigen::Infinity>() +
                         norm_inf(m.G_hat) * m.A_hat.lpNorm<Eigen::Infinity>() +
                         GB * (norm_inf(m.T_a) * u_e.lpNorm<Eigen::Infinity>() + u2_hat.lpNorm<Eigen::Infinity>());
    REQUIRE((literal - factored).lpNorm<Eigen::Infinity>() <= 64.0 * kEps * scale);
  });
}

// [utest->req~eq69~1]
// [utest->req~eq70~1]
TEST_CASE("eq69: with PCH off the hedge is zero while the estimator runs as with PCH on, typed errors",
          "[flightcontrol][eq69][hedge]") {
  andi::nn::SeededUniform draw(69);
  const OnboardModel m = andi::testing::draw_onboard_model(draw);
  const Eigen::Vector3d u_e(0.5, -0.4, 0.3);  // beyond the limits' reach in one frame from rest
  const EffectorVector rest = EffectorVector::Zero();
  const paper_form::HedgeFrame on = paper_form::pseudocontrol_hedging_frame(paper_form::Hedging::on, rest, m.G_hat,
                                                                            m.B_hat, m.T_a, u_e, kControllerPeriod);
  const paper_form::HedgeFrame off = paper_form::pseudocontrol_hedging_frame(paper_form::Hedging::off, rest, m.G_hat,
                                                                             m.B_hat, m.T_a, u_e, kControllerPeriod);
  CHECK(on.nu_h.norm() > 1.0);
  CHECK(off.nu_h == Eigen::Vector3d::Zero());
  CHECK(off.u2_hat == on.u2_hat);
  CHECK(off.u2_command == on.u2_command);

  EffectivenessMatrix bad = m.B_hat;
  bad(1, 4) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(paper_form::hedge_from_allocation(m.G_hat, bad, m.T_a, u_e, rest), HedgeInputError);
  CHECK_THROWS_WITH(paper_form::hedge_from_allocation(m.G_hat, bad, m.T_a, u_e, rest),
                    Catch::Matchers::Contains("B_hat(1, 4)"));
  CHECK_THROWS_AS(achieved_pseudocontrol(m.F_hat, m.G_hat, m.A_hat, bad, rest), HedgeInputError);
  CHECK_THROWS_WITH(achieved_pseudocontrol(m.F_hat, m.G_hat, m.A_hat, bad, rest),
                    Catch::Matchers::Contains("req~eq70~1"));
  CHECK_THROWS_AS(hedge_signal(Eigen::Vector3d(0.0, std::nan(""), 0.0), Eigen::Vector3d::Zero()), HedgeInputError);
  CHECK_THROWS_WITH(hedge_signal(Eigen::Vector3d(0.0, std::nan(""), 0.0), Eigen::Vector3d::Zero()),
                    Catch::Matchers::Contains("nu(1, 0)"));
  CHECK_THROWS_AS(paper_form::pseudocontrol_hedging_frame(paper_form::Hedging::off, rest, m.G_hat, bad, m.T_a, u_e,
                                                          kControllerPeriod),
                  HedgeInputError);
}

namespace {

// Where the hedge of frame k goes: into the reference model's step from t_k to t_k+1
// (dsn~fig7-hedge-timing~1), nowhere (PCH off), or one frame late (the step from t_k+1).
enum class HedgeFeed { same_frame, off, one_frame_late };

struct LoopScenario {
  OnboardModel model;                        // F_hat, A_hat at ybar = 0
  Eigen::Matrix<double, 3, 5> dF_dy, dA_dy;  // their dependence on the output state
  EstimatorModel limits;
  Eigen::Vector3d y_c;
  Eigen::VectorXd ybar0, E0;
};

struct LoopResult {
  double departure = 0.0;       // max_k ||E_k - E_k(eq31)||_inf
  double tolerance = 0.0;       // the rounding bound of the hedged run
  double hedge_activity = 0.0;  // sum_k T ||G B (T_a u_e - u2_hat)||_inf: how much saturates
};

// The closed loop on a plant that is exactly the onboard model with the estimator's limited
// effectors: ybar_dot = A ybar + B nu_hat (eq19 with Delta = 0), nu_hat the bracket of eq70 at the
// estimated effectors, both evaluated at the frame's state and held over the frame (forward Euler,
// the rule of the controller). The controller: eq27 with E_hat = E and nu_ad = 0, eq68, the PCH
// frame, the hedged reference model. E is compared with eq31's recursion E_k+1 = E_k + T A_M E_k
// (Delta = nu_ad = d = Etilde = 0) started from the same E0.
LoopResult run_loop(const LoopScenario& s, HedgeFeed feed, int frames) {
  using namespace andi::design;
  const ReferenceModel reference = f15_reference_model();
  const MatchingGains gains = matching_gains(reference);
  const IntegratorChain chain = integrator_chain(reference.r);
  const OnboardModel& m = s.model;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(3);
  const MatchedTerms no_matched_terms{none, none, none, Eigen::VectorXd::Zero(5)};

  Eigen::VectorXd ybar = s.ybar0, y_M = s.ybar0 + s.E0, E_eq31 = s.E0;
  EffectorVector u2_hat = EffectorVector::Zero();
  Eigen::Vector3d late_hedge = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d GBT = m.G_hat * m.B_hat * m.T_a;
  const double GB = norm_inf(m.G_hat) * norm_inf(m.B_hat);
  LoopResult result;
  double scale = 0.0;
  for (int k = 0; k < frames; ++k) {
    const Eigen::Vector3d F = m.F_hat + s.dF_dy * ybar, A = m.A_hat + s.dA_dy * ybar;
    const Eigen::VectorXd E = tracking_error(y_M, ybar);
    const Eigen::Vector3d nu = pseudocontrol(gains, E, y_M, s.y_c, none).nu;
    const Eigen::Vector3d u_e = GBT.partialPivLu().solve(nu - (F + m.G_hat * A));
    const paper_form::HedgeFrame frame = paper_form::pseudocontrol_hedging_frame(
        feed == HedgeFeed::off ? paper_form::Hedging::off : paper_form::Hedging::on, u2_hat, m.G_hat, m.B_hat, m.T_a,
        u_e, kControllerPeriod, s.limits);
    const Eigen::Vector3d nu_achieved = achieved_pseudocontrol(F, m.G_hat, A, m.B_hat, frame.u2_hat);
    const Eigen::Vector3d hedge_into_reference = feed == HedgeFeed::one_frame_late ? late_hedge : frame.nu_h;
    late_hedge = frame.nu_h;

    ybar = ybar + kControllerPeriod * output_dynamics(chain, ybar, nu_achieved, none, none);
    y_M = reference_model_step(reference, y_M, s.y_c, hedge_into_reference, kControllerPeriod);
    E_eq31 = E_eq31 + kControllerPeriod * tracking_error_derivative(reference, gains, E_eq31, no_matched_terms);
    u2_hat = frame.u2_hat;

    result.departure = std::max(result.departure, (tracking_error(y_M, ybar) - E_eq31).lpNorm<Eigen::Infinity>());
    result.hedge_activity +=
        kControllerPeriod *
        paper_form::hedge_from_allocation(m.G_hat, m.B_hat, m.T_a, u_e, frame.u2_hat).lpNorm<Eigen::Infinity>();
    // The magnitudes one frame rounds: the states, and T times every pseudocontrol term.
    const double terms = nu.lpNorm<Eigen::Infinity>() + F.lpNorm<Eigen::Infinity>() +
                         norm_inf(m.G_hat) * A.lpNorm<Eigen::Infinity>() +
                         GB * (norm_inf(m.T_a) * u_e.lpNorm<Eigen::Infinity>() + u2_hat.lpNorm<Eigen::Infinity>()) +
                         norm_inf(reference.A_M) * y_M.lpNorm<Eigen::Infinity>() +
                         norm_inf(reference.B_M) * s.y_c.lpNorm<Eigen::Infinity>();
    scale = std::max({scale, ybar.lpNorm<Eigen::Infinity>(), y_M.lpNorm<Eigen::Infinity>(), kControllerPeriod * terms});
  }
  // Each frame rounds a handful of sums of these magnitudes (a few eps each; the LU residual of
  // eq68 is of the same order for a diagonally dominant G B T_a), and eq31's recursion carries
  // the frame errors on without growth beyond a small factor (|1 + T lambda| < 1 for every pole,
  // mild non-normality of the overdamped blocks): 64 eps per frame of the largest magnitude.
  result.tolerance = 64.0 * kEps * frames * scale;
  return result;
}

}  // namespace

// [utest->req~eq69~1]
// [utest->req~eq70~1]
// [utest->req~fig7~1]
// [utest->dsn~fig7-hedge-timing~1]
TEST_CASE(
    "fig7, eq70: with the hedged reference model the tracking error obeys eq31 whatever saturates, "
    "without the hedge, or with it one frame late, it does not",
    "[flightcontrol][fig7][hedge][closed-loop][property]") {
  andi::testing::for_each_seed(
      "generated onboard model, small limits, large commands, 3 s at 100 Hz", [](std::uint64_t case_seed) {
        andi::nn::SeededUniform draw(case_seed);
        LoopScenario s;
        s.model = andi::testing::draw_onboard_model(draw);
        for (Eigen::Index i = 0; i < 3; ++i) {
          for (Eigen::Index j = 0; j < 5; ++j) {
            s.dF_dy(i, j) = draw.next(-0.5, 0.5);
            s.dA_dy(i, j) = draw.next(-0.5, 0.5);
          }
        }
        for (auto* limit : {&s.limits.aileron, &s.limits.stabilator, &s.limits.rudder, &s.limits.nozzle}) {
          limit->position_rad = draw.next(0.02, 0.15);
          limit->rate_rad_s = draw.next(0.1, 1.0);
        }
        s.y_c = Eigen::Vector3d(draw.next(-1.0, 1.0), draw.next(-0.7, 0.7), draw.next(-0.2, 0.2));
        s.ybar0 = Eigen::VectorXd(5);
        s.E0 = Eigen::VectorXd(5);
        for (Eigen::Index j = 0; j < 5; ++j) {
          s.ybar0(j) = draw.next(-0.05, 0.05);
          s.E0(j) = draw.next(-0.05, 0.05);
        }
        constexpr int frames = 300;
        const LoopResult hedged = run_loop(s, HedgeFeed::same_frame, frames);
        const LoopResult unhedged = run_loop(s, HedgeFeed::off, frames);
        const LoopResult late = run_loop(s, HedgeFeed::one_frame_late, frames);
        INFO("departure " << hedged.departure << " tolerance " << hedged.tolerance << " activity "
                          << hedged.hedge_activity << " unhedged " << unhedged.departure << " late " << late.departure);
        REQUIRE(hedged.hedge_activity > 1e6 * hedged.tolerance);  // the effectors do saturate
        REQUIRE(hedged.departure <= hedged.tolerance);
        REQUIRE(unhedged.departure > 1e3 * hedged.tolerance);
        REQUIRE(late.departure > 1e3 * hedged.tolerance);
      });
}
