#include "andi/ndi/plant.hpp"
#include "andi/core/require.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace andi::ndi {
namespace {

void require_state(const Plant& plant, const Eigen::VectorXd& x, const char* item) {
  if (x.size() != plant.state_size()) {
    throw PlantInputError(std::string(item) + ": state has " + std::to_string(x.size()) + " entries, the plant " +
                          std::to_string(plant.state_size()));
  }
  if (!all_finite(x)) throw PlantInputError(std::string(item) + ": the state has a non-finite entry");
}

void require_control(const Plant& plant, const Eigen::VectorXd& u, const char* item) {
  if (u.size() != plant.control_size()) {
    throw PlantInputError(std::string(item) + ": control has " + std::to_string(u.size()) + " entries, the plant " +
                          std::to_string(plant.control_size()));
  }
  if (!all_finite(u)) throw PlantInputError(std::string(item) + ": the control has a non-finite entry");
}

}  // namespace

// [impl->req~eq3~1]
int total_relative_degree(const Plant& plant) {
  const std::vector<int> r = plant.relative_degree();
  if (static_cast<Eigen::Index>(r.size()) != plant.control_size()) {
    throw PlantInputError("relative degree (req~asm1~1): " + std::to_string(r.size()) + " channels for " +
                          std::to_string(plant.control_size()) + " controls; the plant must be square (req~eq1~1)");
  }
  for (const int ri : r) {
    if (ri < 1) throw PlantInputError("relative degree (req~asm1~1): r_i = " + std::to_string(ri) + " < 1");
  }
  const int r_t = std::accumulate(r.begin(), r.end(), 0);
  if (r_t > plant.state_size()) {
    throw PlantInputError("internal dynamics (req~eq3~1): r_t = " + std::to_string(r_t) +
                          " exceeds n = " + std::to_string(plant.state_size()));
  }
  return r_t;
}

// [impl->req~eq1~1]
Eigen::VectorXd regulated_output(const Plant& plant, const Eigen::VectorXd& x) {
  require_state(plant, x, "output (req~eq1~1)");
  const Eigen::VectorXd chain = plant.output_chain(x);
  const std::vector<int> r = plant.relative_degree();
  Eigen::VectorXd y(static_cast<Eigen::Index>(r.size()));
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    y(static_cast<Eigen::Index>(i)) = chain(at);
    at += r[i];
  }
  return y;
}

// [impl->req~eq2~1]
// [impl->req~eq3~1]
NormalForm normal_form(const Plant& plant, const Eigen::VectorXd& x) {
  require_state(plant, x, "normal form (req~eq2~1)");
  const int r_t = total_relative_degree(plant);
  NormalForm nf{plant.output_chain(x), plant.internal_state(x)};
  if (nf.xi.size() != r_t || nf.phi.size() != plant.state_size() - r_t) {
    throw PlantInputError("normal form (req~eq2~1): the plant returns " + std::to_string(nf.xi.size()) + " chain and " +
                          std::to_string(nf.phi.size()) + " internal entries; expected r_t = " + std::to_string(r_t) +
                          " and n - r_t = " + std::to_string(plant.state_size() - r_t));
  }
  return nf;
}

// [impl->req~eq3~1]
// [impl->dsn~eq3-internal-dynamics-input~1]
Eigen::VectorXd internal_dynamics(const Plant& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  require_state(plant, x, "internal dynamics (req~eq3~1)");
  require_control(plant, u, "internal dynamics (req~eq3~1)");
  const Eigen::VectorXd f = plant.derivative(x, u);
  const double h = 1e-6 * std::max(1.0, x.norm()) / std::max(1.0, f.norm());
  return derivative_along([&plant](const Eigen::VectorXd& z) { return plant.internal_state(z); }, x, f, h);
}

// [impl->dsn~eq2-numerical-normal-form~1]
Eigen::VectorXd derivative_along(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& map,
                                 const Eigen::VectorXd& x, const Eigen::VectorXd& f, double tau_s) {
  if (x.size() != f.size()) {
    throw PlantInputError("derivative along a flow (dsn~eq2-numerical-normal-form~1): x has " +
                          std::to_string(x.size()) + " entries, f has " + std::to_string(f.size()));
  }
  if (!(std::isfinite(tau_s) && tau_s > 0.0)) {
    throw PlantInputError("derivative along a flow (dsn~eq2-numerical-normal-form~1): step tau = " +
                          std::to_string(tau_s) + " s must be finite and > 0");
  }
  return (map(x + tau_s * f) - map(x - tau_s * f)) / (2.0 * tau_s);
}

// [impl->req~eq8~1]
// [impl->dsn~eq9-applied-control~1]
Eigen::VectorXd seen_modeling_error(const Plant& plant, const Eigen::VectorXd& x, const Eigen::VectorXd& u_applied,
                                    const Eigen::VectorXd& nu) {
  require_state(plant, x, "output dynamics (req~eq8~1)");
  require_control(plant, u_applied, "output dynamics (req~eq8~1)");
  return plant.highest_derivative(x, u_applied) - nu;
}

// [impl->req~eq9~1]
// [impl->req~eq4~1]
Eigen::VectorXd inversion_error(const Plant& plant, const OnboardModel& model, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& nu) {
  require_state(plant, x, "inversion error (req~eq9~1)");
  const Eigen::VectorXd meas = plant.measurement(x);
  const Eigen::VectorXd u = model.inverse(meas, nu);  // eq4
  require_control(plant, u, "inversion error (req~eq9~1)");
  return plant.highest_derivative(x, u) - model.pseudocontrol(meas, u);
}

// [impl->dsn~eq9-applied-control~1]
Eigen::VectorXd modeling_error_at(const Plant& plant, const OnboardModel& model, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& u_applied) {
  require_state(plant, x, "modeling error (dsn~eq9-applied-control~1)");
  require_control(plant, u_applied, "modeling error (dsn~eq9-applied-control~1)");
  return plant.highest_derivative(x, u_applied) - model.pseudocontrol(plant.measurement(x), u_applied);
}

}  // namespace andi::ndi
