#include <catch2/catch.hpp>

#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"
#include "andi/sim/f15_summary.hpp"

using namespace andi;

namespace {

// One frame of the summary's inputs: alpha and alpha_c, beta, nu_ad and Delta of every channel,
// the rudder's limit flag.
struct SummaryTestFrame {
  flightcontrol::F15Commands y_c;
  aircraft::f15::PlantEvaluation truth;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(aircraft::f15::plant_index::size);
  flightcontrol::F15Frame frame;
  Eigen::Vector3d Delta = Eigen::Vector3d::Zero();
  Eigen::Vector3d Delta_seen = Eigen::Vector3d::Zero();
  sim::F15ErrorVector E_tilde = sim::F15ErrorVector::Zero();
  SummaryTestFrame(double alpha_deg, double alpha_c_deg, double beta_deg, bool rudder_limited) {
    truth.outputs.alpha_rad = aircraft::units::rad_from_deg(alpha_deg);
    truth.outputs.beta_rad = aircraft::units::rad_from_deg(beta_deg);
    y_c.alpha_rad = aircraft::units::rad_from_deg(alpha_c_deg);
    frame.nu_ad = Eigen::Vector3d(1.0, 1.0, 0.0);
    Delta = Eigen::Vector3d(1.0, 2.0, 0.0);
    frame.limited[flightcontrol::effector::rudder] = rudder_limited;
  }
  sim::F15FrameRecord at(double t_s) const { return {t_s, y_c, truth, x, frame, Delta, Delta_seen, E_tilde, 3}; }
};

}  // namespace

TEST_CASE("F-15 summary accumulator: maxima, windows and the readings of empty metrics", "[sim][f15][summary]") {
  const double T = 0.01;
  sim::F15RunOptions o;  // sim1: the 40 deg step from 5 to 15 s
  sim::F15SummaryAccumulator summary(o, T);
  CHECK_THROWS_AS(summary.finish(), Error);
  // Before 1 s: no error statistics yet, and alpha below 40 deg outside the step.
  summary.add(SummaryTestFrame(10.0, 0.0, -3.0, true).at(0.0));
  summary.add(SummaryTestFrame(12.0, 0.0, 2.0, true).at(0.5));
  sim::F15Summary s = summary.finish();
  CHECK(s.alpha_max_deg == Approx(12.0).epsilon(1e-14));
  CHECK(s.max_abs_beta_deg == Approx(3.0).epsilon(1e-14));
  // Empty RMS and ratio print 0; no frame in the step: overshoot 0, never settled.
  CHECK(s.rms_alpha_error_deg == 0.0);
  CHECK(s.nrms_delta_minus_nu_ad[1] == 0.0);
  CHECK(s.alpha_overshoot_deg == 0.0);
  CHECK(s.alpha_settle_s == -1.0);
  CHECK(s.limited_s[flightcontrol::effector::rudder] == 2 * T);
  CHECK(s.limited_s[flightcontrol::effector::aileron] == 0.0);
  CHECK(s.aero_excursions == 3);

  // In the step, alpha 39.5 deg: within the 1 deg band (settled from 6 s) but below 40 deg,
  // where the summary's overshoot is floored at 0.
  summary.add(SummaryTestFrame(39.5, 40.0, 0.0, false).at(6.0));
  summary.add(SummaryTestFrame(39.5, 40.0, 0.0, false).at(6.01));
  s = summary.finish();
  CHECK(s.alpha_overshoot_deg == 0.0);
  CHECK(s.alpha_settle_s == 6.0);
  CHECK(s.rms_alpha_error_deg == Approx(0.5).epsilon(1e-12));
  // RMS(nu_ad - Delta) / RMS(Delta) per channel: 0 where they agree, 1/2 in alpha, none in beta.
  CHECK(s.nrms_delta_minus_nu_ad[0] == 0.0);
  CHECK(s.nrms_delta_minus_nu_ad[1] == Approx(0.5).epsilon(1e-14));
  CHECK(s.nrms_delta_minus_nu_ad[2] == 0.0);
  // 41 deg in the step: the overshoot is the excess over 40 deg, and the band restarts after it.
  summary.add(SummaryTestFrame(41.5, 40.0, 0.0, false).at(6.02));
  s = summary.finish();
  CHECK(s.alpha_overshoot_deg == Approx(1.5).epsilon(1e-12));
  CHECK(s.alpha_settle_s == -1.0);
  CHECK(s.alpha_max_deg == Approx(41.5).epsilon(1e-14));
}
