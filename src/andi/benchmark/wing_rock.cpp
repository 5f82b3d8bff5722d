#include "andi/benchmark/wing_rock.hpp"

#include <cmath>

namespace andi::benchmark {

// [impl->dsn~wing-rock-coefficients~1]
Eigen::Matrix<double, 5, 1> PolynomialUncertainty::basis(double phi, double p) {
  Eigen::Matrix<double, 5, 1> b;
  b << phi, p, std::abs(phi) * p, std::abs(p) * p, phi * phi * phi;
  return b;
}

// [impl->dsn~wing-rock-coefficients~1]
PolynomialUncertainty literature_wing_rock() {
  PolynomialUncertainty u;
  u.theta << 0.2314, 0.6918, -0.6245, 0.0095, 0.0214;
  return u;
}

// [impl->dsn~wing-rock-exact-shl~1]
Eigen::VectorXd ShlUncertainty::input(double phi, double p) const {
  return Eigen::Vector3d(1.0, phi / phi_scale, p / p_scale);
}

// [impl->dsn~wing-rock-exact-shl~1]
double ShlUncertainty::operator()(double phi, double p) const { return nn::evaluate(ideal, input(phi, p)).nu_ad(0); }

// [impl->dsn~wing-rock-exact-shl~1]
ShlUncertainty seeded_shl_uncertainty(Eigen::Index n2, std::uint64_t potentials_seed, std::uint64_t weights_seed,
                                      double v_range, double w_range, double phi_scale, double p_scale) {
  ShlUncertainty u;
  u.ideal.activation_potentials = nn::draw_activation_potentials(n2, potentials_seed);
  nn::SeededUniform draw(weights_seed);
  u.ideal.weights.V.resize(3, n2);
  for (Eigen::Index j = 0; j < n2; ++j) {
    for (Eigen::Index i = 0; i < 3; ++i) u.ideal.weights.V(i, j) = draw.next(-v_range, v_range);
  }
  u.ideal.weights.W.resize(n2 + 1, 1);
  for (Eigen::Index i = 0; i <= n2; ++i) u.ideal.weights.W(i, 0) = draw.next(-w_range, w_range);
  u.phi_scale = phi_scale;
  u.p_scale = p_scale;
  nn::validate(u.ideal);
  return u;
}

// [impl->req~wing-rock-plant~1]
WingRockPlant::WingRockPlant(Uncertainty uncertainty, double control_effectiveness)
    : uncertainty_(std::move(uncertainty)), control_effectiveness_(control_effectiveness) {
  if (!std::isgreater(control_effectiveness_, 0.0) || !std::isfinite(control_effectiveness_)) {
    throw ndi::PlantInputError("wing-rock plant (req~wing-rock-plant~1): control effectiveness " +
                               std::to_string(control_effectiveness_) + " must be positive (Assumption 4)");
  }
}

double WingRockPlant::uncertainty(const Eigen::VectorXd& x) const {
  return std::visit([&](const auto& delta) { return delta(x(0), x(1)); }, uncertainty_);
}

// [impl->req~wing-rock-plant~1]
Eigen::VectorXd WingRockPlant::derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return Eigen::Vector2d(x(1), control_effectiveness_ * u(0) + uncertainty(x));
}

// [impl->req~wing-rock-plant~1]
Eigen::VectorXd WingRockPlant::highest_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return Eigen::VectorXd::Constant(1, control_effectiveness_ * u(0) + uncertainty(x));
}

}  // namespace andi::benchmark
