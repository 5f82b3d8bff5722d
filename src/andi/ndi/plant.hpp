#pragma once
// Section II: the plant of eq1 in normal form (eq2, eq3), the onboard model that defines the
// pseudocontrol (eq5, eq7) and its inverse (eq4), and the modeling error (eq8, eq9).
// Interfaces of plain vectors; a plant or a model is an object with pure const methods.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "andi/core/error.hpp"

namespace andi::ndi {

// Sizes that do not fit, a relative degree that exceeds the state, non-finite values.
class PlantInputError : public Error {
 public:
  using Error::Error;
};

// eq1 with the normal form of eq2-eq3: x_dot = f(x, u), y = g(x), y_i^(r_i) = h_i(x, u).
class Plant {
 public:
  virtual ~Plant() = default;
  virtual Eigen::Index state_size() const = 0;
  virtual Eigen::Index control_size() const = 0;
  // The vector relative degree r = (r_1 .. r_m) of the regulated outputs (Assumption 1).
  virtual std::vector<int> relative_degree() const = 0;
  // f(x, u) of eq1.
  virtual Eigen::VectorXd derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  // ybar of eq20 = xi of eq2: (y_1, y_1', .., y_1^(r_1 - 1), .., y_m^(r_m - 1)), r_t entries.
  virtual Eigen::VectorXd output_chain(const Eigen::VectorXd& x) const = 0;
  // h(xi, phi, u) of eq2: the r_i-th derivatives y^(r), m entries.
  virtual Eigen::VectorXd highest_derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const = 0;
  // phi of eq3, the internal state (n - r_t entries; empty when n = r_t).
  virtual Eigen::VectorXd internal_state(const Eigen::VectorXd& x) const = 0;
  // What the controller measures (dsn~eq4-inverse-arguments~1).
  virtual Eigen::VectorXd measurement(const Eigen::VectorXd& x) const = 0;
};

// eq4, eq5, eq7: the onboard (approximate) model nu = hhat(meas, u) and its inverse in u,
// both of the whole control vector and of the measurement vector meas.
// [impl->req~eq5~1]
// [impl->req~eq7~1]
// [impl->dsn~eq4-inverse-arguments~1]
// [impl->dsn~eq2-control-dependence~1]
class OnboardModel {
 public:
  virtual ~OnboardModel() = default;
  virtual Eigen::VectorXd pseudocontrol(const Eigen::VectorXd& meas, const Eigen::VectorXd& u) const = 0;
  virtual Eigen::VectorXd inverse(const Eigen::VectorXd& meas, const Eigen::VectorXd& nu) const = 0;
};

// r_t = sum of r_i (eq3); throws PlantInputError unless every r_i >= 1 and r_t <= n.
int total_relative_degree(const Plant& plant);

// The regulated outputs y = g(x) of eq1: the first entry of each channel's chain.
Eigen::VectorXd regulated_output(const Plant& plant, const Eigen::VectorXd& x);

// The split of x into (xi, phi) of eq2-eq3, checked against the declared sizes.
struct NormalForm {
  Eigen::VectorXd xi;
  Eigen::VectorXd phi;
};
NormalForm normal_form(const Plant& plant, const Eigen::VectorXd& x);

// dsn~eq2-numerical-normal-form~1: the rate of change of a map m(x) along the trajectory through x
// of the vector field f (the plant's derivative at x with its input held), by the central
// difference (m(x + tau f) - m(x - tau f)) / (2 tau), tau in s. Exact to rounding for maps
// quadratic in x; otherwise the error is tau^2/6 times the third derivative of m along f.
Eigen::VectorXd derivative_along(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map,
                                 const Eigen::VectorXd& x, const Eigen::VectorXd& f, double tau_s);

// eq3 with the control argument of dsn~eq3-internal-dynamics-input~1: phi_dot = f_o(phi, xi, u),
// the derivative of the plant's internal_state map along f(x, u), by central differences of the
// map with a relative step of 1e-6 (exact for maps linear in x, as the plants' selections are).
Eigen::VectorXd internal_dynamics(const Plant& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u);

// eq8 rearranged: y^(r) - nu, the modeling error the output dynamics show at the applied
// control u_a for the commanded pseudocontrol nu (Delta_seen of dsn~eq9-applied-control~1).
Eigen::VectorXd seen_modeling_error(const Plant& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u_applied,
                                    const Eigen::VectorXd& nu);

// eq9 as printed: Delta = h(x, hhat^-1(meas, nu)) - hhat(meas, hhat^-1(meas, nu)), the
// modeling error at the control the inverse commands.
Eigen::VectorXd inversion_error(const Plant& plant, const OnboardModel& model, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& nu);

// The modeling error at an applied control u_a (dsn~eq9-applied-control~1, Delta_model):
// h(x, u_a) - hhat(meas, u_a).
Eigen::VectorXd modeling_error_at(const Plant& plant, const OnboardModel& model, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& u_applied);

}  // namespace andi::ndi
