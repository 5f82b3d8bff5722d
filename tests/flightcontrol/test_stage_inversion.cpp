#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "support/fp_traps.hpp"
#include "andi/flightcontrol/stage_inversion.hpp"
#include "andi/flightcontrol/paper_forms.hpp"
#include "flightcontrol/plant_cases.hpp"
#include "support/random.hpp"
#include "support/seeded_cases.hpp"

using namespace andi::flightcontrol;
namespace f15 = andi::aircraft::f15;
using andi::aircraft::f15::onboard_config_for;

// [utest->req~eq52~1]
TEST_CASE("eq52: the stage inversion's residual vanishes for well-conditioned stages", "[flightcontrol][eq52]") {
  andi::testing::for_each_seed("C a + C b u = nu", [](std::uint64_t seed) {
    Eigen::Matrix3d Cb = andi::testing::random_matrix(3, 3, seed);
    Cb.diagonal().array() += 4.0;  // diagonally dominant: rcond well above 0.1
    const Eigen::Vector3d Ca = andi::testing::random_matrix(3, 1, seed ^ 1u, 10.0);
    const Eigen::Vector3d nu = andi::testing::random_matrix(3, 1, seed ^ 2u, 10.0);
    const Eigen::Vector3d u = invert_stage(Cb, Ca, nu, 1e-6);
    // Backward-stable LU: residual ~ eps |Cb| |u| with |Cb| |u| <= ~1e2.
    REQUIRE((Ca + Cb * u - nu).norm() <= 1e-12);
  });
}

// [utest->req~eq52~1]
TEST_CASE("eq52: a singular or ill-conditioned Cb is a typed error naming the item", "[flightcontrol][eq52]") {
  // This test feeds non-finite or out-of-range values on purpose (the bad-input paths).
  const andi::testing::FpTrapsOff bad_input_on_purpose;
  Eigen::Matrix3d Cb;
  Cb << 1, 2, 3, 2, 4, 6, 0, 0, 1;  // rank 2
  CHECK_THROWS_AS(invert_stage(Cb, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1e-9), SingularInversionError);
  CHECK_THROWS_WITH(invert_stage(Cb, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1e-9),
                    Catch::Contains("req~eq52~1") && Catch::Contains("reciprocal condition number"));
  const Eigen::Matrix3d nearly = Eigen::Vector3d(1.0, 1.0, 1e-10).asDiagonal();
  CHECK_THROWS_AS(invert_stage(nearly, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1e-9), SingularInversionError);
  CHECK_NOTHROW(invert_stage(nearly, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1e-11));
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(1, 2) = std::nan("");
  CHECK_THROWS_AS(invert_stage(with_nan, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1e-9),
                  SingularInversionError);
}

// [utest->req~eq50~1]
// [utest->req~eq51~1]
TEST_CASE("eq50, eq51: u1 reproduces the commanded y1_dot through eq56, u_e the commanded accelerations through eq57",
          "[flightcontrol][eq50][eq51]") {
  const f15::PlantConfig c = andi::testing::baseline_plant_config();
  const Eigen::VectorXd x = andi::testing::perturbed_state(1.0, 20.0);
  const f15::PlantEvaluation e = f15::evaluate_plant(c, x, andi::testing::moving_command(x));
  const InversionModel model =
      inversion_model(onboard_config_for(c), andi::testing::ideal_measurements(c, e),
                      andi::testing::effector_positions_of(x), andi::testing::effector_rates_of(e.derivative));
  const Eigen::Vector3d nu(0.4, -1.2, 0.3);  // p_s_dot, alpha_ddot, beta_ddot commanded
  const Eigen::Vector3d u1 = paper_form::stage_one_controls(model, nu, 1e-6);
  CHECK((model.F + model.G * u1 - nu).norm() <= 1e-14 * (1.0 + nu.norm() + model.F.norm()));
  const Eigen::Vector3d ue = paper_form::conventional_effective_control(model, u1, 1e-9);
  CHECK((model.A + conventional_effectiveness(model.B) * ue - u1).norm() <= 1e-13 * (1.0 + model.A.norm()));
  // The eight-effector form of eq66 with T_a reduced to the aerodynamic rows gives the same u_e.
  AllocationMatrix Ta = AllocationMatrix::Zero();
  Ta(effector::aileron, 0) = Ta(effector::stabilator, 1) = Ta(effector::rudder, 2) = 1.0;
  const Eigen::Matrix3d BTa = model.B * Ta;
  CHECK(BTa == conventional_effectiveness(model.B));
  CHECK((invert_stage(BTa, model.A, u1, 1e-9) - ue).norm() == 0.0);
}
