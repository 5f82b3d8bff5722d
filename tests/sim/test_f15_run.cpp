#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/f15_trim.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/core/text_file.hpp"
#include "andi/ndi/plant.hpp"
#include "andi/sim/f15_run.hpp"

using namespace andi;

namespace {

double column_max_abs_difference(const sim::CsvLog& a, const sim::CsvLog& b, const std::string& name) {
  const std::size_t ca = a.column(name), cb = b.column(name);
  double worst = 0.0;
  for (std::size_t r = 0; r < std::min(a.rows(), b.rows()); ++r)
    worst = std::max(worst, std::abs(a.at(r, ca) - b.at(r, cb)));
  return worst;
}

// sim2's commands held at the trim (alpha_c = alpha_trim, p_s,c = 0) for the whole run.
sim::F15RunOptions hold_trim(double duration_s, bool adaptation) {
  sim::F15RunOptions o;
  o.scenario = sim::F15Case::sim2;
  o.sim2.start_s = std::numeric_limits<double>::infinity();
  o.duration_s = duration_s;
  o.adaptation = adaptation;
  return o;
}

}  // namespace

// [utest->dsn~ref-models-command-filter~1]
TEST_CASE("sim1 and sim2 command alpha and p_s only: beta_c = 0 on every 10 ms frame of 30 s", "[sim][f15]") {
  const sim::Sim1Timing sim1;
  const sim::Sim2Timing sim2;
  const double alpha_trim_rad = aircraft::f15::trim_wings_level(aircraft::f15::PlantConfig{}).alpha_rad;
  for (int k = 0; k <= 3000; ++k) {
    const double t = 0.01 * k;
    CHECK(sim::sim1_commands(sim1, t).beta_rad == 0.0);
    CHECK(sim::sim2_commands(sim2, t, alpha_trim_rad).beta_rad == 0.0);
  }
}

// [utest->dsn~f15-frame-order~1]
// [utest->req~sim-setup~1]
TEST_CASE("F-15 closed loop: commanded to hold the trim, the inverting controller holds it", "[sim][f15]") {
  for (const bool adaptation : {false, true}) {
    const sim::F15Run run = sim::run_f15(hold_trim(5.0, adaptation));
    const auto& log = run.log;
    const std::size_t alpha = log.column("alpha_deg"), beta = log.column("beta_deg"), p_s = log.column("p_s_deg_s");
    double worst_alpha = 0, worst_beta = 0, worst_p = 0;
    for (std::size_t r = 0; r < log.rows(); ++r) {
      worst_alpha = std::max(worst_alpha, std::abs(log.at(r, alpha) - run.summary.alpha_trim_deg));
      worst_beta = std::max(worst_beta, std::abs(log.at(r, beta)));
      worst_p = std::max(worst_p, std::abs(log.at(r, p_s)));
    }
    INFO("adaptation " << adaptation << ": max |alpha - trim| " << worst_alpha << " deg, |beta| " << worst_beta
                       << " deg, |p_s| " << worst_p << " deg/s");
    // The truth differs from the onboard model (inv-asm, unsteady term, damping), so the trim
    // is held by the feedback, not exactly: "tracking" is |y - y_M| <= 1 deg
    // (dsn~sim-setup-figure-acceptance~1), and y_M stays at the trim. The symmetric flight
    // stays symmetric to rounding.
    CHECK(worst_alpha <= 1.0);
    CHECK(worst_beta <= 1e-9);
    CHECK(worst_p <= 1e-9);
  }
}

// [utest->dsn~sim-setup-plant-step~1]
TEST_CASE("F-15 closed loop: halving the plant step does not move the figures", "[sim][f15]") {
  sim::F15RunOptions o;
  o.duration_s = 10.0;
  o.adaptation = false;
  const sim::F15Run coarse = sim::run_f15(o);
  o.plant_substeps *= 2;
  const sim::F15Run fine = sim::run_f15(o);
  // A figure of 50 deg full scale resolves about 0.05 deg; the RK4 error at 2.5 ms must be far below.
  for (const char* c : {"alpha_deg", "beta_deg", "p_s_deg_s", "delta_e_deg", "delta_a_deg", "delta_p1_deg"}) {
    INFO(c);
    INFO("max difference " << column_max_abs_difference(coarse.log, fine.log, c));
    CHECK(column_max_abs_difference(coarse.log, fine.log, c) <= 0.005);
  }
}

// [utest->req~sim-setup~1]
TEST_CASE("F-15 closed loop: the same run twice gives byte-identical logs", "[sim][f15][determinism]") {
  sim::F15RunOptions o;
  o.duration_s = 3.0;
  CHECK(sim::run_f15(o).log.to_csv() == sim::run_f15(o).log.to_csv());
}

// [utest->dsn~golden-log-decimation~1]
TEST_CASE("F-15 closed loop: a log of every 5th frame is the full log's rows 0, 5, 10, ... and the same summary",
          "[sim][f15][golden]") {
  sim::F15RunOptions o;
  o.duration_s = 2.0;
  const sim::F15Run full = sim::run_f15(o);
  o.log_every_frames = 5;
  const sim::F15Run decimated = sim::run_f15(o);
  REQUIRE(full.log.rows() == 201);
  REQUIRE(decimated.log.rows() == 41);
  const std::size_t columns = full.log.columns().size();
  for (std::size_t r = 0; r < decimated.log.rows(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) REQUIRE(decimated.log.at(r, c) == full.log.at(5 * r, c));
  }
  // The summary is over every frame, not over the logged ones.
  CHECK(decimated.summary.rms_alpha_error_deg == full.summary.rms_alpha_error_deg);
  CHECK(decimated.summary.limited_s == full.summary.limited_s);
  o.log_every_frames = 0;
  CHECK_THROWS_WITH(sim::run_f15(o), Catch::Contains("log interval 0 frames must be positive"));
}

// [utest->req~eq47~1]
// [utest->req~fig4~1]
TEST_CASE("F-15 closed loop: the log carries the truth's lag state and the moments of eq47 and Fig. 4", "[sim][f15]") {
  sim::F15RunOptions o;
  o.duration_s = 10.0;
  o.adaptation = false;
  const sim::F15Run run = sim::run_f15(o);
  const auto& log = run.log;
  const std::size_t x_alpha = log.column("x_alpha_rad_s"), alpha = log.column("alpha_deg");
  // At the trim the lag state rests at alpha_0 / b1 (b1 = 1/s, dsn~eq47-unsteady-in-6dof~1).
  CHECK(log.at(0, x_alpha) == Approx(aircraft::units::rad_from_deg(run.summary.alpha_trim_deg)).epsilon(1e-12));
  double unsteady = 0, roll = 0, yaw = 0, max_alpha = 0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    unsteady = std::max(unsteady, std::abs(log.at(r, log.column("M_unsteady_Nm"))));
    roll = std::max(roll, std::abs(log.at(r, log.column("L_damping_Nm"))));
    yaw = std::max(yaw, std::abs(log.at(r, log.column("N_damping_Nm"))));
    max_alpha = std::max(max_alpha, log.at(r, alpha));
  }
  // sim1 passes the 20 deg onset of the damping window during the doublet: both increments act.
  CHECK(max_alpha > 30.0);
  CHECK(unsteady > 1e4);
  CHECK(roll > 0.0);
  CHECK(yaw > 0.0);
}

// [utest->req~sim-setup~1]
TEST_CASE("F-15 closed loop: the log header kept for the plot tests is the logger's own", "[sim][f15][figures]") {
  sim::F15RunOptions o;
  o.duration_s = 0.01;
  const sim::F15Run run = sim::run_f15(o);
  const std::vector<std::string>& columns = run.log.columns();
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
  std::string file = andi::read_text_file(ANDI_F15_LOG_HEADER);
  file.erase(file.find_last_not_of("\r\n") + 1);
  CHECK(file == header);
}

// [utest->dsn~eq2-numerical-normal-form~1]
TEST_CASE(
    "F-15 truth: the step tau = 1e-4 s of the derivative along the flow that gives y^(r) for Delta errs by "
    "less than 1e-5 rad/s^2",
    "[sim][f15][normal-form]") {
  namespace f15 = aircraft::f15;
  namespace pi = f15::plant_index;
  const f15::TrimPoint trim = f15::trim_wings_level(f15::PlantConfig{});
  // A high-alpha, rolling, sideslipping state with two actuators moving at their rate limits.
  Eigen::VectorXd x = trim.state;
  const double V = 95.0, alpha = aircraft::units::rad_from_deg(35.0), beta = aircraft::units::rad_from_deg(3.0);
  x(pi::u) = V * std::cos(alpha) * std::cos(beta);
  x(pi::v) = V * std::sin(beta);
  x(pi::w) = V * std::sin(alpha) * std::cos(beta);
  x(pi::p) = 0.3;
  x(pi::q) = 0.1;
  x(pi::r) = 0.2;
  f15::Effectors command = trim.command;
  command.aileron_rad = 0.1;
  command.rudder_rad = -0.2;
  const Eigen::VectorXd f = f15::plant_derivative(trim.config, x, command);
  const auto y1 = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    const f15::PlantOutputs o = f15::evaluate_plant(trim.config, z, command).outputs;
    return Eigen::Vector3d(o.p_s_rad_s, o.alpha_dot_rad_s, o.beta_dot_rad_s);
  };
  const sim::F15RunOptions options;
  const Eigen::VectorXd used = ndi::derivative_along(y1, x, f, options.derivative_step_s);
  // The reference: tau = 1e-6 s, where truncation is below 1e-6 rad/s^2 and rounding (about
  // eps |y1| / tau = 1e-10 times the evaluation's condition) still far below. The tables'
  // polynomial breakpoints make the convergence first order here (measured: 4e-6 rad/s^2 at
  // 1e-4 s, 1.6e-6 at 5e-5 s in the beta channel), not second: the bound 1e-5 rad/s^2 is 1e-4 of
  // the 0.1 rad/s^2 inversion errors the networks learn.
  const Eigen::VectorXd reference = ndi::derivative_along(y1, x, f, 1e-6);
  CHECK(options.derivative_step_s == 1e-4);
  CHECK((used - reference).cwiseAbs().maxCoeff() <= 1e-5);
}

// [utest->req~sim-setup~1]
TEST_CASE(
    "F-15 closed loop: a duration that is not finite, or a damping scale that is negative or not finite, is "
    "refused before the trim",
    "[sim][f15]") {
  // A NaN duration used to pass the check (std::isless(NaN, 0) is false) and then raise FE_INVALID
  // in `duration_s > 0` and llround(duration / T); an infinite one would never end.
  for (const double d : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    sim::F15RunOptions o;
    o.duration_s = d;
    CHECK_THROWS_WITH(sim::run_f15(o), Catch::Contains("F-15 run (req~sim-setup~1)") && Catch::Contains("duration"));
  }
  for (const double scale : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    sim::F15RunOptions o;
    o.damping_scale = scale;
    CHECK_THROWS_WITH(sim::run_f15(o), Catch::Contains("the damping-increment scale must be finite and >= 0"));
  }
}
