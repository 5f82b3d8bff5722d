#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <cmath>
#include <numbers>

#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/aircraft/rigid_body.hpp"
#include "andi/aircraft/units.hpp"

using namespace andi::aircraft;
using namespace andi::aircraft::f15;
using units::rad_from_deg;

namespace {

namespace ix = plant_index;

double angle(int lo_deg, int hi_deg) { return rad_from_deg(*rc::gen::inRange(lo_deg * 100, hi_deg * 100 + 1) / 100.0); }

Quaternion arbitrary_quaternion() {
  Quaternion q(*rc::gen::inRange(-1000, 1001) / 1000.0, *rc::gen::inRange(-1000, 1001) / 1000.0,
               *rc::gen::inRange(-1000, 1001) / 1000.0, *rc::gen::inRange(-1000, 1001) / 1000.0);
  RC_PRE(q.norm() > 0.1);
  return q / q.norm();
}

// A plant configuration with every load removed but gravity.
PlantConfig vacuum() {
  PlantConfig c;
  c.aerodynamics = false;
  c.thrust_N = 0.0;
  return c;
}

}  // namespace

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~rigid-body-frames~1]
TEST_CASE("Frames: quaternion, rotation matrix and Euler angles round-trip", "[aircraft][rigid-body][property]") {
  rc::prop("Euler -> quaternion -> Euler, away from theta = +-90 deg", [] {
    const EulerAngles e{angle(-179, 179), angle(-89, 89), angle(-179, 179)};
    const EulerAngles back = euler_from_quaternion(quaternion_from_euler(e));
    RC_ASSERT(std::abs(back.phi_rad - e.phi_rad) < 1e-9);
    RC_ASSERT(std::abs(back.theta_rad - e.theta_rad) < 1e-9);
    RC_ASSERT(std::abs(back.psi_rad - e.psi_rad) < 1e-9);
  });
  rc::prop("R(q) is a rotation; quaternion -> Euler -> quaternion gives the same rotation", [] {
    const Quaternion q = arbitrary_quaternion();
    const Eigen::Matrix3d R = body_to_ned(q);
    RC_ASSERT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    RC_ASSERT(std::abs(R.determinant() - 1.0) < 1e-14);
    const Eigen::Matrix3d R2 = body_to_ned(quaternion_from_euler(euler_from_quaternion(q)));
    RC_ASSERT((R - R2).norm() < 1e-7);  // asin near theta = +-90 deg limits the digits
  });
  // The 3-2-1 convention: a pure pitch of theta turns the body x axis up by theta.
  const Eigen::Matrix3d R = body_to_ned(quaternion_from_euler({0.0, rad_from_deg(30.0), 0.0}));
  CHECK(R(2, 0) == Approx(-0.5));  // the nose (body x) has an NED down component -sin(theta)
  // At theta = 90 deg the quaternion is regular: the rate equation has no singularity.
  const Quaternion vertical = quaternion_from_euler({0.3, std::numbers::pi / 2, -0.2});
  CHECK(quaternion_rate(vertical, Eigen::Vector3d(0.5, -0.4, 0.3)).allFinite());
  CHECK(std::abs(body_to_ned(vertical)(2, 0) + 1.0) < 1e-15);
  CHECK_THROWS_AS(body_to_ned(Quaternion::Zero()), RigidBodyError);
}

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~rigid-body-frames~1]
// [utest->dsn~eq50-stability-axes~1]
TEST_CASE("Frames: air angles and stability-axis rates round-trip", "[aircraft][rigid-body][property]") {
  rc::prop("(V, alpha, beta) -> body velocity -> (V, alpha, beta)", [] {
    const AirAngles a{*rc::gen::inRange(1, 400) * 1.0, angle(-179, 179), angle(-89, 89)};
    const AirAngles back = air_angles(body_velocity(a));
    RC_ASSERT(std::abs(back.airspeed_m_s - a.airspeed_m_s) < 1e-12 * a.airspeed_m_s);
    RC_ASSERT(std::abs(back.alpha_rad - a.alpha_rad) < 1e-9);
    RC_ASSERT(std::abs(back.beta_rad - a.beta_rad) < 1e-9);
  });
  rc::prop("(p, r) -> (p_s, r_s) -> (p, r), and p_s^2 + r_s^2 = p^2 + r^2", [] {
    const double p = *rc::gen::inRange(-300, 301) / 100.0, r = *rc::gen::inRange(-300, 301) / 100.0;
    const double alpha = angle(-90, 90);
    const StabilityAxisRates s = stability_axis_rates(p, r, alpha);
    const Eigen::Vector2d back = body_roll_yaw_rates(s, alpha);
    RC_ASSERT(std::abs(back(0) - p) < 1e-14);
    RC_ASSERT(std::abs(back(1) - r) < 1e-14);
    RC_ASSERT(std::abs(s.p_s_rad_s * s.p_s_rad_s + s.r_s_rad_s * s.r_s_rad_s - p * p - r * r) < 1e-13);
  });
  // p_s = p cos(alpha) + r sin(alpha): a roll about the velocity vector at alpha has r = p tan(alpha).
  const double alpha = rad_from_deg(30.0);
  const StabilityAxisRates s = stability_axis_rates(1.0, std::tan(alpha), alpha);
  CHECK(s.r_s_rad_s == Approx(0.0).margin(1e-15));
  CHECK(s.p_s_rad_s == Approx(1.0 / std::cos(alpha)));
}

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~inertia-ixz-sign~1]
TEST_CASE("Inertia: the printed ixz is the tensor entry, Jxz = -ixz > 0", "[aircraft][rigid-body]") {
  const RigidBodyInertia in = rigid_body_inertia(plant_mass_properties);
  CHECK(in.jxz_kg_m2 == Approx(units::kg_m2_from_slug_ft2(1000.0)));
  const Eigen::Matrix3d J = inertia_tensor(in);
  CHECK(J(0, 2) == Approx(davison_1992.ixz_kg_m2));
  CHECK(J(2, 0) == J(0, 2));
  CHECK(J(0, 1) == 0.0);
  // A pure roll rate then carries angular momentum with a negative z component (J_zx p = -Jxz p).
  RigidBodyState x;
  x.rates_body_rad_s = Eigen::Vector3d(1.0, 0.0, 0.0);
  CHECK(angular_momentum_ned(x, in)(2) == Approx(-in.jxz_kg_m2));
}

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~rigid-body-frames~1]
TEST_CASE("6-DOF: with aerodynamics and thrust removed, angular momentum and energy are conserved",
          "[aircraft][rigid-body][property]") {
  const PlantConfig c = vacuum();
  const RigidBodyInertia in = rigid_body_inertia(c.mass_properties);
  rc::prop("a tumbling aircraft over 5 s (RK4, 1 ms): H in NED and the rotational energy constant", [&] {
    PlantState s;
    s.body.position_ned_m = Eigen::Vector3d(0.0, 0.0, -5000.0);
    s.body.velocity_body_m_s = Eigen::Vector3d(100.0, 5.0, -3.0);
    s.body.attitude = arbitrary_quaternion();
    s.body.rates_body_rad_s =
        Eigen::Vector3d(*rc::gen::inRange(-200, 201) / 100.0, *rc::gen::inRange(-200, 201) / 100.0,
                        *rc::gen::inRange(-200, 201) / 100.0);
    Eigen::VectorXd x = plant_state_vector(s);
    const Eigen::Vector3d H0 = angular_momentum_ned(s.body, in);
    const double E0 = rotational_kinetic_energy(s.body, in);
    for (int k = 0; k < 5000; ++k) x = plant_step(c, x, Effectors{}, 1e-3);
    const PlantState e = plant_state_from_vector(x);
    const double scale = std::max(H0.norm(), 1.0);
    RC_ASSERT((angular_momentum_ned(e.body, in) - H0).norm() < 1e-9 * scale);
    RC_ASSERT(std::abs(rotational_kinetic_energy(e.body, in) - E0) < 1e-9 * std::max(E0, 1.0));
    RC_ASSERT(std::abs(e.body.attitude.norm() - 1.0) < 1e-15);
  });
}

// [utest->req~rigid-body-6dof~1]
// [utest->dsn~rigid-body-frames~1]
TEST_CASE("6-DOF: gravity alone gives a parabola, whatever the tumbling", "[aircraft][rigid-body]") {
  const PlantConfig c = vacuum();
  PlantState s;
  s.body.position_ned_m = Eigen::Vector3d(10.0, -20.0, -5000.0);
  s.body.attitude = quaternion_from_euler({0.4, -0.3, 1.2});
  s.body.velocity_body_m_s = Eigen::Vector3d(120.0, -8.0, 15.0);
  s.body.rates_body_rad_s = Eigen::Vector3d(0.7, -0.5, 0.9);
  const Eigen::Vector3d v0 = body_to_ned(s.body.attitude) * s.body.velocity_body_m_s;
  const Eigen::Vector3d p0 = s.body.position_ned_m;
  Eigen::VectorXd x = plant_state_vector(s);
  const double h = 1e-3, T = 10.0;
  for (int k = 0; k < 10000; ++k) x = plant_step(c, x, Effectors{}, h);
  const Eigen::Vector3d expected = p0 + v0 * T + 0.5 * Eigen::Vector3d(0.0, 0.0, c.gravity_m_s2) * T * T;
  const PlantState e = plant_state_from_vector(x);
  CHECK((e.body.position_ned_m - expected).norm() < 1e-7);
  const Eigen::Vector3d v = body_to_ned(e.body.attitude) * e.body.velocity_body_m_s;
  CHECK((v - (v0 + Eigen::Vector3d(0.0, 0.0, c.gravity_m_s2 * T))).norm() < 1e-9);
}

// [utest->req~rigid-body-6dof~1]
TEST_CASE("6-DOF: non-physical inertias and non-finite states are typed errors", "[aircraft][rigid-body]") {
  RigidBodyInertia in = rigid_body_inertia(plant_mass_properties);
  in.izz_kg_m2 = -1.0;
  CHECK_THROWS_AS(rigid_body_derivative(RigidBodyState{}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), in, 9.8),
                  RigidBodyError);
  in = rigid_body_inertia(plant_mass_properties);
  in.jxz_kg_m2 = 1e6;  // Ixx Izz - Jxz^2 < 0
  CHECK_THROWS_AS(rigid_body_derivative(RigidBodyState{}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), in, 9.8),
                  RigidBodyError);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ix::size);
  x(ix::qw) = 1.0;
  x(ix::r) = std::nan("");
  CHECK_THROWS_WITH(plant_derivative(vacuum(), x, Effectors{}), Catch::Contains("r [rad/s]"));
  CHECK_THROWS_AS(plant_derivative(vacuum(), Eigen::VectorXd::Zero(3), Effectors{}), PlantStateError);
}
