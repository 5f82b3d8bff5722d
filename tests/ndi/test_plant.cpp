#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <limits>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/ndi/plant.hpp"
#include "support/fp_traps.hpp"

using namespace andi;

namespace {

// A two-channel plant with r = (2, 1) and one internal state, the model exact up to a
// known offset in each channel: x = (y1, y1', y2, w), u = (u1, u2),
// y1'' = 2 u1 + x4, y2' = -u2 + y1, w' = -w + u1.
class TwoChannelPlant : public ndi::Plant {
 public:
  Eigen::Index state_size() const override { return 4; }
  Eigen::Index control_size() const override { return 2; }
  std::vector<int> relative_degree() const override { return {2, 1}; }
  Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    Eigen::VectorXd d(4);
    d << x(1), 2 * u(0) + x(3), -u(1) + x(0), -x(3) + u(0);
    return d;
  }
  Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const override { return x.head(3); }
  Eigen::VectorXd highest_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    return Eigen::Vector2d(2 * u(0) + x(3), -u(1) + x(0));
  }
  Eigen::VectorXd internal_state(const Eigen::VectorXd& x) const override { return x.tail(1); }
  Eigen::VectorXd measurement(const Eigen::VectorXd& x) const override { return Eigen::Vector2d(x(0), x(2)); }
};

// The model knows the effectiveness (2, -1) but not the couplings x4 and y1.
class TwoChannelModel : public ndi::OnboardModel {
 public:
  Eigen::VectorXd pseudocontrol(const Eigen::VectorXd&, const Eigen::VectorXd& u) const override {
    return Eigen::Vector2d(2 * u(0), -u(1));
  }
  Eigen::VectorXd inverse(const Eigen::VectorXd&, const Eigen::VectorXd& nu) const override {
    return Eigen::Vector2d(nu(0) / 2, -nu(1));
  }
};

}  // namespace

// [utest->req~eq1~1]
// [utest->req~eq3~1]
// [utest->req~eq2~1]
// [utest->dsn~eq2-chain-subscript~1]
TEST_CASE("plant interface: sizes, relative degree, normal-form split and regulated outputs", "[ndi]") {
  const TwoChannelPlant plant;
  CHECK(ndi::total_relative_degree(plant) == 3);
  Eigen::Vector4d x(0.1, 0.2, 0.3, 0.4);
  const auto nf = ndi::normal_form(plant, x);
  CHECK(nf.xi == Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(nf.phi == Eigen::VectorXd::Constant(1, 0.4));
  CHECK(ndi::regulated_output(plant, x) == Eigen::Vector2d(0.1, 0.3));
  // The chain property of eq2 (dsn~eq2-chain-subscript~1): xi_1^1' = xi_1^2.
  CHECK(plant.derivative(x, Eigen::Vector2d(1, 1))(0) == nf.xi(1));
  CHECK_THROWS_AS(ndi::normal_form(plant, Eigen::Vector3d::Zero()), ndi::PlantInputError);
  Eigen::Vector4d bad = x;
  bad(2) = std::numeric_limits<double>::infinity();
  {
    // An infinity on purpose: Eigen's allFinite() computes x - x, and inf - inf raises
    // FE_INVALID, so the runner's trap is off for this call (dsn~test-fp-traps~1, finding F4).
    const andi::testing::FpTrapsOff infinite_input;
    CHECK_THROWS_WITH(ndi::regulated_output(plant, bad), Catch::Contains("non-finite"));
  }
}

// [utest->req~eq4~1]
// [utest->req~eq5~1]
// [utest->req~eq7~1]
// [utest->req~eq9~1]
// [utest->dsn~eq4-inverse-arguments~1]
// [utest->dsn~eq2-control-dependence~1]
TEST_CASE("eq4/eq5/eq9: inverse and model are mutual inverses, Delta is what the model does not know",
          "[ndi][property]") {
  const TwoChannelPlant plant;
  const TwoChannelModel model;
  rc::prop("Delta = (x4, y1) for any state and pseudocontrol", [&] {
    const auto k = *rc::gen::container<std::vector<int>>(6, rc::gen::inRange(-1000, 1001));
    const Eigen::Vector4d x(k[0] / 100.0, k[1] / 100.0, k[2] / 100.0, k[3] / 100.0);
    const Eigen::Vector2d nu(k[4] / 10.0, k[5] / 10.0);
    const Eigen::VectorXd meas = plant.measurement(x);
    RC_ASSERT((model.pseudocontrol(meas, model.inverse(meas, nu)) - nu).norm() <= 1e-15 * (1 + nu.norm()));
    const Eigen::VectorXd delta = ndi::inversion_error(plant, model, x, nu);
    RC_ASSERT((delta - Eigen::Vector2d(x(3), x(0))).norm() <= 1e-15 * (1 + nu.norm() + x.norm()));
    // At the commanded control, the applied-control form equals eq9 (dsn~eq9-applied-control~1).
    RC_ASSERT(ndi::modeling_error_at(plant, model, x, model.inverse(meas, nu)) == delta);
  });
}

// [utest->req~eq3~1]
// [utest->dsn~eq3-internal-dynamics-input~1]
TEST_CASE("eq3: the internal dynamics, with the control argument", "[ndi]") {
  const TwoChannelPlant plant;
  const Eigen::Vector4d x(0.1, 0.2, 0.3, 0.4);
  // w' = -w + u1
  const Eigen::VectorXd phi_dot = ndi::internal_dynamics(plant, x, Eigen::Vector2d(1.5, 0.0));
  REQUIRE(phi_dot.size() == 1);
  CHECK(phi_dot(0) == Approx(-0.4 + 1.5).epsilon(1e-9));
}

// [utest->req~eq8~1]
// [utest->dsn~eq8-output-derivative-symbol~1]
// [utest->dsn~eq9-applied-control~1]
TEST_CASE("eq8: y^(r) - nu at the applied control is eq9's Delta when the commanded control is applied",
          "[ndi][benchmark]") {
  const benchmark::WingRockPlant plant(benchmark::literature_wing_rock());
  const benchmark::DoubleIntegratorModel model;
  const Eigen::Vector2d x(-0.2, 0.7);
  const Eigen::VectorXd nu = Eigen::VectorXd::Constant(1, -1.25);
  const Eigen::VectorXd u = model.inverse(plant.measurement(x), nu);
  CHECK(ndi::seen_modeling_error(plant, x, u, nu)(0) == Approx(ndi::inversion_error(plant, model, x, nu)(0)));
  // A control that falls short of the command: the seen error carries the shortfall, the model
  // error does not.
  const Eigen::VectorXd short_u = 0.5 * u;
  CHECK(ndi::seen_modeling_error(plant, x, short_u, nu)(0) ==
        Approx(ndi::modeling_error_at(plant, model, x, short_u)(0) + (short_u - nu)(0)));
}

// [utest->dsn~eq9-applied-control~1]
// [utest->req~eq9~1]
TEST_CASE("eq9 on the wing-rock benchmark: Delta is the known uncertainty, zero when the model is exact",
          "[ndi][benchmark]") {
  const benchmark::WingRockPlant plant(benchmark::literature_wing_rock());
  const benchmark::DoubleIntegratorModel model;
  const Eigen::Vector2d x(0.3, -0.5);
  const Eigen::VectorXd nu = Eigen::VectorXd::Constant(1, 2.0);
  CHECK(ndi::inversion_error(plant, model, x, nu)(0) == Approx(plant.uncertainty(x)).epsilon(1e-15));
  benchmark::PolynomialUncertainty none;
  none.theta.setZero();
  const benchmark::WingRockPlant exact(none);
  CHECK(ndi::inversion_error(exact, model, x, nu)(0) == 0.0);
  // An effectiveness error adds (L - 1) u to the applied-control Delta.
  const benchmark::WingRockPlant weak(none, 0.5);
  CHECK(ndi::modeling_error_at(weak, model, x, nu)(0) == Approx(-1.0));
}

// [utest->dsn~eq2-numerical-normal-form~1]
TEST_CASE(
    "dsn~eq2-numerical-normal-form: the derivative along the flow recovers h of the wing-rock normal form "
    "and converges at second order",
    "[ndi][normal-form]") {
  const benchmark::WingRockPlant plant(benchmark::literature_wing_rock());
  const Eigen::Vector2d x(0.3, -0.8);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.25);
  const Eigen::VectorXd f = plant.derivative(x, u);
  // The chain's last entry is phi_dot, linear in x: its rate along f is h (eq2) to rounding.
  const auto phi_dot = [](const Eigen::VectorXd& z) { return Eigen::VectorXd::Constant(1, z(1)); };
  const Eigen::VectorXd h = plant.highest_derivative(x, u);
  // Rounding only: x1 + tau f1 carries eps (|x1| + tau |f1|), divided by 2 tau.
  const double tau = 1e-3;
  const double eps = std::numeric_limits<double>::epsilon();
  CHECK(std::abs(ndi::derivative_along(phi_dot, x, f, tau)(0) - h(0)) <= 2.0 * eps * (x.norm() + tau * f.norm()) / tau);
  // A cubic map m(z) = z0^3 z1: exact rate 3 z0^2 z1 f0 + z0^3 f1; the central difference errs by
  // tau^2/6 m''' with m''' = 6 f0^2 (f0 z1 + 3 z0 f1) along f, so halving tau quarters the error.
  const auto cubic = [](const Eigen::VectorXd& z) { return Eigen::VectorXd::Constant(1, z(0) * z(0) * z(0) * z(1)); };
  const double exact = 3 * x(0) * x(0) * x(1) * f(0) + x(0) * x(0) * x(0) * f(1);
  const double m3 = 6 * f(0) * f(0) * (f(0) * x(1) + 3 * x(0) * f(1));
  for (const double tau : {1e-2, 5e-3}) {
    const double error = ndi::derivative_along(cubic, x, f, tau)(0) - exact;
    CHECK(error == Approx(tau * tau / 6.0 * m3).epsilon(1e-6));
  }
  CHECK_THROWS_AS(ndi::derivative_along(phi_dot, x, f, 0.0), ndi::PlantInputError);
  CHECK_THROWS_AS(ndi::derivative_along(phi_dot, x, Eigen::VectorXd::Zero(3), 1e-3), ndi::PlantInputError);
}

namespace {

// A plant whose declared structure can be set wrong on purpose: `orders` is its relative
// degree, `controls` its control count, `internal` the size internal_state returns; the
// state is (chain of 3 entries, 1 internal entry) and the chain is x.head(3).
class PlantProbeStructure : public ndi::Plant {
 public:
  PlantProbeStructure(std::vector<int> orders, Eigen::Index controls, Eigen::Index internal)
      : orders_(std::move(orders)), controls_(controls), internal_(internal) {}
  Eigen::Index state_size() const override { return 4; }
  Eigen::Index control_size() const override { return controls_; }
  std::vector<int> relative_degree() const override { return orders_; }
  Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd&) const override { return 100.0 * x; }
  Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const override { return x.head(3); }
  Eigen::VectorXd highest_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd&) const override {
    return x.head(controls_);
  }
  Eigen::VectorXd internal_state(const Eigen::VectorXd& x) const override { return x.tail(internal_); }
  Eigen::VectorXd measurement(const Eigen::VectorXd& x) const override { return x; }

 private:
  std::vector<int> orders_;
  Eigen::Index controls_;
  Eigen::Index internal_;
};

}  // namespace

// [utest->req~eq3~1]
TEST_CASE(
    "eq3: a relative degree that is not square, has an r_i below 1 or exceeds the state is refused with the "
    "offending number named",
    "[ndi]") {
  CHECK(ndi::total_relative_degree(PlantProbeStructure({2, 1}, 2, 1)) == 3);
  CHECK_THROWS_AS(ndi::total_relative_degree(PlantProbeStructure({2, 1}, 3, 1)), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::total_relative_degree(PlantProbeStructure({2, 1}, 3, 1)),
                    Catch::Contains("2 channels for 3 controls"));
  CHECK_THROWS_AS(ndi::total_relative_degree(PlantProbeStructure({2, 0}, 2, 1)), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::total_relative_degree(PlantProbeStructure({2, 0}, 2, 1)), Catch::Contains("r_i = 0 < 1"));
  CHECK_THROWS_AS(ndi::total_relative_degree(PlantProbeStructure({3, 2}, 2, 1)), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::total_relative_degree(PlantProbeStructure({3, 2}, 2, 1)),
                    Catch::Contains("r_t = 5 exceeds n = 4"));
}

// [utest->req~eq2~1]
TEST_CASE(
    "eq2: a plant whose chain or internal state disagrees with its relative degree is refused with both "
    "sizes named",
    "[ndi]") {
  const Eigen::Vector4d x(0.1, 0.2, 0.3, 0.4);
  // r_t = 2 but the chain has 3 entries.
  CHECK_THROWS_AS(ndi::normal_form(PlantProbeStructure({1, 1}, 2, 1), x), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::normal_form(PlantProbeStructure({1, 1}, 2, 1), x),
                    Catch::Contains("3 chain and 1 internal entries; expected r_t = 2 and n - r_t = 2"));
  // The chain is right (r_t = 3) but the internal state has 2 entries, not 1.
  CHECK_THROWS_WITH(ndi::normal_form(PlantProbeStructure({2, 1}, 2, 2), x),
                    Catch::Contains("3 chain and 2 internal entries"));
  const ndi::NormalForm nf = ndi::normal_form(PlantProbeStructure({2, 1}, 2, 1), x);
  CHECK(nf.phi == Eigen::VectorXd::Constant(1, 0.4));
}

// [utest->req~eq3~1]
// [utest->req~eq8~1]
// [utest->dsn~eq9-applied-control~1]
TEST_CASE("eq3, eq8, eq9: a control of the wrong size or with a non-finite entry is refused by name", "[ndi]") {
  const TwoChannelPlant plant;
  const TwoChannelModel model;
  const Eigen::Vector4d x(0.1, 0.2, 0.3, 0.4);
  CHECK_THROWS_AS(ndi::internal_dynamics(plant, x, Eigen::Vector3d::Zero()), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::internal_dynamics(plant, x, Eigen::Vector3d::Zero()),
                    Catch::Contains("internal dynamics (req~eq3~1): control has 3 entries, the plant 2"));
  CHECK_THROWS_WITH(ndi::seen_modeling_error(plant, x, Eigen::VectorXd::Zero(1), Eigen::Vector2d::Zero()),
                    Catch::Contains("output dynamics (req~eq8~1): control has 1 entries"));
  CHECK_THROWS_WITH(
      ndi::seen_modeling_error(plant, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()),
      Catch::Contains("output dynamics (req~eq8~1): state has 2 entries, the plant 4"));
  Eigen::Vector2d bad(0.0, std::numeric_limits<double>::quiet_NaN());
  {
    // A NaN on purpose: the check must refuse it before the plant computes with it.
    const andi::testing::FpTrapsOff nan_input;
    CHECK_THROWS_AS(ndi::modeling_error_at(plant, model, x, bad), ndi::PlantInputError);
    CHECK_THROWS_WITH(
        ndi::modeling_error_at(plant, model, x, bad),
        Catch::Contains("modeling error (dsn~eq9-applied-control~1): the control has a non-finite entry"));
    // eq9: a pseudocontrol that the inverse turns into a NaN control.
    CHECK_THROWS_WITH(ndi::inversion_error(plant, model, x, bad),
                      Catch::Contains("inversion error (req~eq9~1): the control has a non-finite entry"));
  }
}

// [utest->dsn~eq3-internal-dynamics-input~1]
TEST_CASE(
    "eq3: with |x| and |f| above 1 the step is relative and the internal rate of a linear map is exact to "
    "rounding",
    "[ndi]") {
  // derivative = 100 x, internal state = x(3): the rate is 100 x(3).
  const PlantProbeStructure plant({2, 1}, 2, 1);
  const Eigen::Vector4d x(3.0, -2.0, 1.0, 4.0);
  const Eigen::VectorXd phi_dot = ndi::internal_dynamics(plant, x, Eigen::Vector2d::Zero());
  REQUIRE(phi_dot.size() == 1);
  CHECK(phi_dot(0) == Approx(400.0).epsilon(1e-9));
}

// [utest->dsn~eq2-numerical-normal-form~1]
TEST_CASE("dsn~eq2-numerical-normal-form: a negative, infinite or NaN step is refused with its value", "[ndi]") {
  const auto identity = [](const Eigen::VectorXd& z) { return z; };
  const Eigen::Vector2d x(0.3, -0.8), f(1.0, 2.0);
  CHECK_THROWS_AS(ndi::derivative_along(identity, x, f, -1e-3), ndi::PlantInputError);
  CHECK_THROWS_WITH(ndi::derivative_along(identity, x, f, -1e-3), Catch::Contains("step tau = -0.001"));
  CHECK_THROWS_WITH(ndi::derivative_along(identity, x, f, std::numeric_limits<double>::infinity()),
                    Catch::Contains("must be finite and > 0"));
  {
    // A NaN step on purpose: std::isfinite refuses it before the comparison tau > 0 runs.
    const andi::testing::FpTrapsOff nan_step;
    CHECK_THROWS_AS(ndi::derivative_along(identity, x, f, std::numeric_limits<double>::quiet_NaN()),
                    ndi::PlantInputError);
  }
  CHECK_THROWS_WITH(ndi::derivative_along(identity, x, Eigen::VectorXd::Zero(3), 1e-3),
                    Catch::Contains("x has 2 entries, f has 3"));
}
