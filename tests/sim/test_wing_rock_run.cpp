#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/output_structure.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/matrix_exponential.hpp"
#include "andi/sim/wing_rock_run.hpp"
#include "support/fp_traps.hpp"

using namespace andi;
using sim::WingRockUncertainty;

namespace {

double column_at(const sim::CsvLog& log, const char* name, std::size_t row) { return log.at(row, log.column(name)); }

// Delta = 0, no NN, the plant started 0.2 rad off the controller's reference, and a fast
// controller (T = 1e-4 s) so that the sampled loop approximates the continuous eq31/eq35.
sim::WingRockRun linear_run(double duration_s) {
  sim::WingRockRunOptions options;
  options.adaptation = false;
  options.uncertainty = WingRockUncertainty::none;
  options.frame_s = 1e-4;
  options.plant_substeps = 1;
  options.duration_s = duration_s;
  options.initial_phi_rad = 0.2;
  return sim::run_wing_rock(options);
}

const double kObserverSpeed = sim::WingRockRunOptions{}.observer_speed;

}  // namespace

// [itest->req~closed-loop-runner~1]
// [itest->req~eq31~1]
// [itest->req~eq35~1]
TEST_CASE("closed loop, Delta = 0 and no NN: E and Etilde follow the linear error dynamics of eq31 and eq35",
          "[sim][wing-rock]") {
  const sim::WingRockRun run = linear_run(0.2);

  // The same design, continuous: [E; Etilde]' = [[A_M, B K_e], [0, Atilde + B K_e]] [E; Etilde]
  // (eq31 and eq35 with Delta = nu_ad = d = 0), from E(0) = (-0.2, 0), Etilde(0) = E(0).
  const auto model = design::reference_model({design::ChannelModel::second_order(2.0, 1.0)});
  const auto gains = design::matching_gains(model);
  const auto observer = design::observer_design(model, kObserverSpeed);
  const Eigen::MatrixXd BKe = design::integrator_chain(model.r).B * gains.K_e;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4, 4);
  M.topLeftCorner(2, 2) = model.A_M;
  M.topRightCorner(2, 2) = BKe;
  M.bottomRightCorner(2, 2) = observer.A_tilde + BKe;
  Eigen::Vector4d zeta0(-0.2, 0.0, -0.2, 0.0);
  // Forward Euler at T has a relative error of about |lambda| T / 2 per unit of decay; the
  // fastest mode here has |lambda| ~ 100 1/s, so |lambda| T = 1e-2: we allow 1e-2 of the
  // largest ||zeta(t)|| reached (Etilde_p peaks near 4.6 rad/s at t = 0.02 s).
  double worst = 0.0, peak = 0.0;
  for (std::size_t row = 0; row < run.log.rows(); row += 50) {
    const double t = column_at(run.log, "t_s", row);
    const Eigen::Vector4d expected = andi::linalg::matrix_exponential(M * t) * zeta0;
    const Eigen::Vector2d E(column_at(run.log, "E_phi_rad", row), column_at(run.log, "E_p_rad_s", row));
    const Eigen::Vector2d E_hat(column_at(run.log, "Ehat_phi_rad", row), column_at(run.log, "Ehat_p_rad_s", row));
    worst = std::max({worst, (E - expected.head(2)).norm(), (E - E_hat - expected.tail(2)).norm()});
    peak = std::max(peak, expected.norm());
  }
  INFO("largest deviation " << worst << ", peak ||zeta|| " << peak);
  CHECK(worst <= 1e-2 * peak);
}

// [itest->dsn~eq35-observer-error-matrix~1]
TEST_CASE("observer error decays at the rate of Atilde + B K_e = A - F C, not of Atilde (finding)",
          "[sim][wing-rock]") {
  const sim::WingRockRun run = linear_run(0.1);
  const auto model = design::reference_model({design::ChannelModel::second_order(2.0, 1.0)});
  const auto observer = design::observer_design(model, kObserverSpeed);
  const auto chain = design::integrator_chain(model.r);
  const Eigen::MatrixXd A_minus_FC = chain.A - observer.F * chain.C;
  // Etilde is independent of E here (block-triangular system): compare the logged Etilde
  // with both predictions from Etilde(0) = E(0) = (-0.2, 0) over the first 0.1 s, where it is
  // far above the O(T) floor that sampling adds.
  const Eigen::Vector2d etilde0(-0.2, 0.0);
  double off_actual = 0.0, off_atilde = 0.0, peak = 0.0;
  for (std::size_t row = 0; row <= 1000; row += 20) {
    const double t = column_at(run.log, "t_s", row);
    const Eigen::Vector2d etilde(column_at(run.log, "E_phi_rad", row) - column_at(run.log, "Ehat_phi_rad", row),
                                 column_at(run.log, "E_p_rad_s", row) - column_at(run.log, "Ehat_p_rad_s", row));
    const Eigen::Vector2d by_actual = andi::linalg::matrix_exponential(A_minus_FC * t) * etilde0;
    off_actual = std::max(off_actual, (etilde - by_actual).norm());
    off_atilde =
        std::max(off_atilde, (etilde - andi::linalg::matrix_exponential(observer.A_tilde * t) * etilde0).norm());
    peak = std::max(peak, by_actual.norm());
  }
  INFO("deviation from A - F C: " << off_actual << ", from Atilde: " << off_atilde << ", peak " << peak);
  CHECK(off_actual <= 1e-2 * peak);  // as in the previous test: |lambda| T = 1e-2
  CHECK(off_atilde >= 10.0 * off_actual);
}

// [itest->req~closed-loop-runner~1]
// [itest->dsn~wing-rock-scenario~1]
// [itest->req~eq9~1]
// [itest->req~nn-inputs~1]
// [itest->dsn~nn-inputs-composition~1]
// [itest->dsn~fig1-frame-order~1]
TEST_CASE("wing rock: adaptation cuts the tracking error and nu_ad follows Delta", "[sim][wing-rock]") {
  for (const auto kind : {WingRockUncertainty::polynomial, WingRockUncertainty::exact_shl}) {
    sim::WingRockRunOptions options;
    options.uncertainty = kind;
    const auto adaptive = sim::run_wing_rock(options).summary;
    options.adaptation = false;
    const auto baseline = sim::run_wing_rock(options).summary;
    const double factor = baseline.rms_tracking_error_late_rad / adaptive.rms_tracking_error_late_rad;
    INFO((kind == WingRockUncertainty::exact_shl ? "exact SHL" : "polynomial")
         << ": tracking error (second half) " << adaptive.rms_tracking_error_late_rad << " rad with, "
         << baseline.rms_tracking_error_late_rad << " rad without adaptation; NRMS(Delta - nu_ad) "
         << adaptive.nrms_delta_minus_nu_ad_late);
    // The claims of dsn~wing-rock-scenario~1.
    if (kind == WingRockUncertainty::polynomial) {
      CHECK(factor >= 5.0);
      CHECK(adaptive.nrms_delta_minus_nu_ad_late <= 0.5);
    } else {
      CHECK(factor >= 10.0);
      CHECK(adaptive.nrms_delta_minus_nu_ad_late <= 0.1);
      CHECK(adaptive.max_lyapunov_late <= baseline.max_lyapunov_late);
    }
  }
}

// [itest->req~eq8~1]
// [itest->dsn~eq9-applied-control~1]
TEST_CASE("wing rock: with ideal actuators the seen and the model error agree at every frame", "[sim][wing-rock]") {
  sim::WingRockRunOptions options;
  options.duration_s = 5.0;
  const sim::CsvLog log = sim::run_wing_rock(options).log;
  const std::size_t model = log.column("Delta_rad_s2"), seen = log.column("Delta_seen_rad_s2");
  double worst = 0.0, size = 0.0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    worst = std::max(worst, std::abs(log.at(r, model) - log.at(r, seen)));
    size = std::max(size, std::abs(log.at(r, model)));
  }
  CHECK(worst <= 1e-14 * (1.0 + size));  // the control is nu itself: only rounding separates them
}

// [itest->req~closed-loop-runner~1]
TEST_CASE("wing rock: the same run twice gives byte-identical logs", "[sim][wing-rock]") {
  sim::WingRockRunOptions options;
  options.duration_s = 5.0;
  CHECK(sim::run_wing_rock(options).log.to_csv() == sim::run_wing_rock(options).log.to_csv());
}

// [itest->req~closed-loop-runner~1]
TEST_CASE("wing rock: bad options are refused", "[sim][wing-rock]") {
  sim::WingRockRunOptions options;
  options.duration_s = -1.0;
  CHECK_THROWS_WITH(sim::run_wing_rock(options), Catch::Contains("must be positive"));
}

// [utest->req~robust-nonfinite-signal~1]
TEST_CASE("wing rock: non-finite options are refused before the run, naming the option",
          "[sim][wing-rock][robustness]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto& [name, value] : {std::pair{"duration_s", nan}, std::pair{"duration_s", inf},
                                    std::pair{"frame_s", nan}, std::pair{"initial_phi_rad", nan}}) {
    sim::WingRockRunOptions options;
    options.duration_s = 1.0;
    if (std::string(name) == "duration_s") options.duration_s = value;
    if (std::string(name) == "frame_s") options.frame_s = value;
    if (std::string(name) == "initial_phi_rad") options.initial_phi_rad = value;
    INFO(name << " = " << value);
    CHECK_THROWS_WITH(sim::run_wing_rock(options),
                      Catch::Contains(std::string(name) + " = ") && Catch::Contains("not finite"));
  }
}

// [utest->req~robust-nonfinite-signal~1]
TEST_CASE("wing rock: the first non-finite signal stops the run with its name and time",
          "[sim][wing-rock][robustness]") {
  // The plant started at phi = 1e60 rad: in the first RK4 step, k1 holds theta5 phi^3 ~ 1e180,
  // the second stage has p ~ h/2 k1 ~ 1e176, its |p| p term overflows, and the third stage's p
  // is infinite: the run stops at that stage of the substep that starts at t = 0, naming p.
  // The overflow is what this test is about, so the runner's floating-point traps are off
  // here (dsn~test-fp-traps~1).
  const testing::FpTrapsOff overflow_on_purpose;
  sim::WingRockRunOptions options;
  options.duration_s = 1.0;
  options.initial_phi_rad = 1e60;
  try {
    sim::run_wing_rock(options);
    FAIL("the run went through a non-finite state");
  } catch (const sim::NonFiniteSignalError& e) {
    INFO(e.what());
    CHECK(e.signal == "p_rad_s");
    CHECK(e.t_s == 0.0);
    CHECK_FALSE(std::isfinite(e.value));
  }
}
