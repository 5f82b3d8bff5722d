#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "andi/aircraft/f15_trim.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/flightcontrol/f15_controller.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/sim/f15_run.hpp"

using namespace andi::flightcontrol;
namespace sim = andi::sim;
namespace f15 = andi::aircraft::f15;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The trim measurements with a slow perturbation of every signal the controller reads: the
// arrows of Fig. 1 hold frame by frame whatever the measurements are, so no plant is needed.
Measurements perturbed(const Measurements& trim, int k) {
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

// [utest->req~fig1~1]
// [utest->dsn~f15-frame-order~1]
TEST_CASE("fig1: every arrow of the assembled F-15 controller holds at every frame (reference model, observer, "
          "pseudocontrol, inversion, allocation, nozzle priority, hedge)",
          "[flightcontrol][fig1][f15-controller]") {
  const sim::F15RunOptions options;
  const f15::TrimPoint trim = f15::trim_wings_level(f15::PlantConfig{});
  const Measurements trim_m = andi::sim::ideal_measurements(trim.config, f15::evaluate_plant(trim.config, trim.state, trim.command));
  const F15ControllerConfig config = andi::sim::f15_controller_config(options, trim.config);
  F15Controller controller(config, trim_m, effector_vector(trim.command));
  const auto& design = controller.design();
  F15Commands y_c;
  y_c.alpha_rad = 0.4;
  y_c.p_s_rad_s = 0.1;

  F15Frame previous;
  int unheld_frames = 0;
  for (int k = 0; k < 300; ++k) {
    const Measurements m = perturbed(trim_m, k);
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
      const Eigen::Vector3d factored = hedge_from_allocation(f.model.G, f.model.B, T_a, f.u_e, f.u2_hat);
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
  sim::F15RunOptions options;
  options.adaptation = false;
  const f15::TrimPoint trim = f15::trim_wings_level(f15::PlantConfig{});
  const Measurements trim_m = andi::sim::ideal_measurements(trim.config, f15::evaluate_plant(trim.config, trim.state, trim.command));
  F15Controller controller(andi::sim::f15_controller_config(options, trim.config), trim_m, effector_vector(trim.command));
  F15Commands y_c;
  y_c.alpha_rad = 0.6;  // far enough to hit the stabilator's limits
  bool estimator_moved = false;
  for (int k = 0; k < 200; ++k) {
    const F15Frame f = controller.step(perturbed(trim_m, k), y_c);
    CHECK(f.nu_ad.isZero(0.0));
    CHECK(f.nu_h.isZero(0.0));
    estimator_moved = estimator_moved || f.u2_hat != effector_vector(trim.command);
  }
  CHECK(estimator_moved);
}
