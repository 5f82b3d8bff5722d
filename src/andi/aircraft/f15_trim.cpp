#include "andi/aircraft/f15_trim.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <iomanip>
#include <sstream>
#include <vector>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/core/require.hpp"

namespace andi::aircraft::f15 {
namespace {

namespace ix = plant_index;

// dsn~trim-solver~1: Newton's method with central-difference Jacobians and step halving.
constexpr int max_iterations = 40;
constexpr double converged = 1e-13;  // stop: every residual below this
constexpr double accepted = 1e-10;   // success: every residual below this (m/s^2, rad/s^2)

struct ConditionAir {
  double airspeed = 0.0;
  AtmosphereState atm;
};

ConditionAir condition_air(const TrimCondition& c) {
  if (!std::isgreater(c.mach, 0.0) || !std::isfinite(c.mach)) {
    std::ostringstream os;
    os.precision(17);
    os << "trim (req~trim~1): Mach " << c.mach << " must be positive and finite";
    throw TrimError(os.str());
  }
  ConditionAir a;
  a.atm = atmosphere_at_geometric_altitude(c.geometric_altitude_m);
  a.airspeed = c.mach * a.atm.speed_of_sound_m_s;
  return a;
}

Effectors stabilator_command(double stabilator_rad) {
  Effectors e;
  e.stabilator_rad = stabilator_rad;
  return e;
}

double largest_abs(const Eigen::VectorXd& r) { return r.cwiseAbs().maxCoeff(); }

// The three solved equations at a wings-level state.
Eigen::Vector3d solved_residuals(const Eigen::VectorXd& derivative) {
  return {derivative(ix::u), derivative(ix::w), derivative(ix::q)};
}

// The unknowns, their box and their difference steps.
struct Unknowns {
  Eigen::Vector3d z;
  Eigen::Vector3d low;
  Eigen::Vector3d high;
  Eigen::Vector3d step;
};

struct NewtonResult {
  Eigen::Vector3d z;
  Eigen::Vector3d r;
  int iterations = 0;
};

NewtonResult newton(const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f, Unknowns u) {
  NewtonResult out;
  out.z = u.z;
  out.r = f(out.z);
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    if (largest_abs(out.r) < converged) break;
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d zp = out.z, zm = out.z;
      zp(j) += u.step(j);
      zm(j) -= u.step(j);
      J.col(j) = (f(zp) - f(zm)) / (2.0 * u.step(j));
    }
    const Eigen::Vector3d dz = J.fullPivLu().solve(-out.r);
    if (!all_finite(dz)) break;
    double lambda = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, lambda *= 0.5) {
      const Eigen::Vector3d trial = (out.z + lambda * dz).cwiseMax(u.low).cwiseMin(u.high);
      const Eigen::Vector3d rt = f(trial);
      if (all_finite(rt) && rt.norm() < out.r.norm()) {
        out.z = trial;
        out.r = rt;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return out;
}

std::string describe(const TrimCondition& c, const PlantConfig& config) {
  std::ostringstream os;
  os.precision(6);
  os << "Mach " << c.mach << ", geometric altitude " << c.geometric_altitude_m << " m, CG "
     << 100.0 * config.cg_mac_fraction << " % MAC, mass " << config.mass_properties.mass_kg << " kg";
  return os.str();
}

[[noreturn]] void fail(const TrimCondition& c, const PlantConfig& config, const std::string& why,
                       const Eigen::Vector3d& z, const Eigen::Vector3d& r, const char* z2_name) {
  std::ostringstream os;
  os.precision(6);
  os << "trim (req~trim~1) failed at " << describe(c, config) << ": " << why << "; last iterate alpha "
     << units::deg_from_rad(z(0)) << " deg, stabilator " << units::deg_from_rad(z(1)) << " deg, " << z2_name << " "
     << z(2) << "; residuals u_dot " << r(0) << " m/s^2, w_dot " << r(1) << " m/s^2, q_dot " << r(2) << " rad/s^2";
  throw TrimError(os.str());
}

}  // namespace

// [impl->req~trim~1]
// [impl->dsn~sim-setup-trim~1]
Eigen::VectorXd wings_level_state(double geometric_altitude_m, double airspeed_m_s, double alpha_rad, double theta_rad,
                                  const Effectors& command) {
  PlantState s;
  s.body.position_ned_m = Eigen::Vector3d(0.0, 0.0, -geometric_altitude_m);
  s.body.velocity_body_m_s = body_velocity({airspeed_m_s, alpha_rad, 0.0});
  s.body.attitude = quaternion_from_euler({0.0, theta_rad, 0.0});
  s.x_alpha_rad_s = lag_state_equilibrium(alpha_rad);
  s.actuators = actuator_targets(command);
  return plant_state_vector(s);
}

// [impl->req~trim~1]
// [impl->dsn~trim-solver~1]
// [impl->dsn~sim-setup-trim~1]
TrimPoint trim_wings_level(const PlantConfig& config_in, const TrimCondition& condition) {
  const ConditionAir air = condition_air(condition);
  PlantConfig config = config_in;
  const double weight = config.mass_properties.mass_kg * config.gravity_m_s2;
  const auto residual = [&](const Eigen::Vector3d& z) {
    PlantConfig c = config;
    c.thrust_N = z(2);
    const Effectors cmd = stabilator_command(z(1));
    const Eigen::VectorXd x = wings_level_state(condition.geometric_altitude_m, air.airspeed, z(0), z(0), cmd);
    return solved_residuals(plant_derivative(c, x, cmd));
  };
  Unknowns u;
  u.z = Eigen::Vector3d(units::rad_from_deg(10.0), 0.0, 0.2 * weight);
  u.low = Eigen::Vector3d(alpha_validity.low_rad, stabilator_validity.low_rad, 0.0);
  u.high = Eigen::Vector3d(alpha_validity.high_rad, stabilator_validity.high_rad, 10.0 * weight);
  u.step = Eigen::Vector3d(1e-7, 1e-7, 1e-7 * weight);
  const NewtonResult n = newton(residual, u);

  // The actuators clip the stabilator at its travel, so a trim beyond it cannot converge; say why.
  const bool at_travel = std::abs(n.z(1)) >= stabilator_limit.position_rad;
  const bool at_edge = n.z(0) <= alpha_validity.low_rad || n.z(0) >= alpha_validity.high_rad;
  const char* reason = at_travel ? "the stabilator reaches its +-25 deg travel (req~tab2~1) before the moments balance"
                       : at_edge ? "alpha reaches the edge of the validity domain (req~aero-validity~1)"
                                 : "Newton did not converge";
  if (!std::isless(largest_abs(n.r), accepted) || at_travel || at_edge)
    fail(condition, config, reason, n.z, n.r, "thrust [N]");

  TrimPoint t;
  t.condition = condition;
  config.thrust_N = n.z(2);
  t.config = config;
  t.alpha_rad = n.z(0);
  t.stabilator_rad = n.z(1);
  t.thrust_N = n.z(2);
  t.airspeed_m_s = air.airspeed;
  t.density_kg_m3 = air.atm.density_kg_m3;
  t.speed_of_sound_m_s = air.atm.speed_of_sound_m_s;
  t.dynamic_pressure_Pa = 0.5 * air.atm.density_kg_m3 * air.airspeed * air.airspeed;
  t.command = stabilator_command(t.stabilator_rad);
  t.state = wings_level_state(condition.geometric_altitude_m, air.airspeed, t.alpha_rad, t.alpha_rad, t.command);
  t.derivative = plant_derivative(config, t.state, t.command);
  t.residuals = solved_residuals(t.derivative);
  t.largest_residual = largest_abs(t.derivative.tail(ix::size - 1));
  t.iterations = n.iterations;
  return t;
}

// [impl->req~trim~1]
// [impl->dsn~plant-mass~1]
double trim_mass_for_alpha_kg(const PlantConfig& config, const TrimCondition& condition, double alpha_rad) {
  const ConditionAir air = condition_air(condition);
  const double m0 = config.mass_properties.mass_kg;
  const auto residual = [&](const Eigen::Vector3d& z) {
    PlantConfig c = config;
    c.mass_properties.mass_kg = z(0);
    c.thrust_N = z(2);
    const Effectors cmd = stabilator_command(z(1));
    const Eigen::VectorXd x =
        wings_level_state(condition.geometric_altitude_m, air.airspeed, alpha_rad, alpha_rad, cmd);
    return solved_residuals(plant_derivative(c, x, cmd));
  };
  Unknowns u;
  u.z = Eigen::Vector3d(m0, 0.0, 0.2 * m0 * config.gravity_m_s2);
  u.low = Eigen::Vector3d(0.01 * m0, stabilator_validity.low_rad, 0.0);
  u.high = Eigen::Vector3d(100.0 * m0, stabilator_validity.high_rad, 1000.0 * m0 * config.gravity_m_s2);
  u.step = Eigen::Vector3d(1e-7 * m0, 1e-7, 1e-7 * m0 * config.gravity_m_s2);
  const NewtonResult n = newton(residual, u);
  if (!std::isless(largest_abs(n.r), accepted)) {
    const Eigen::Vector3d z(alpha_rad, n.z(1), n.z(0));
    fail(condition, config, "the mass for the requested alpha did not converge", z, n.r, "mass [kg]");
  }
  return n.z(0);
}

// [impl->req~trim~1]
// [impl->req~eq47~1]
ShortPeriod linearised_short_period(const TrimPoint& trim) {
  const PlantConfig& c = trim.config;
  const PlantState s0 = plant_state_from_vector(trim.state);
  const double V = trim.airspeed_m_s;
  // [alpha_dot, q_dot, x_alpha_dot] at the trim state with alpha, q, x_alpha, stabilator shifted.
  const auto f = [&](double d_alpha, double d_q, double d_x, double d_stab) {
    PlantState s = s0;
    s.body.velocity_body_m_s = body_velocity({V, trim.alpha_rad + d_alpha, 0.0});
    s.body.rates_body_rad_s(1) += d_q;
    s.x_alpha_rad_s += d_x;
    s.actuators.stabilator_left_rad += d_stab;
    s.actuators.stabilator_right_rad += d_stab;
    const PlantEvaluation e = evaluate_plant(c, plant_state_vector(s), trim.command);
    return Eigen::Vector3d(e.outputs.alpha_dot_rad_s, e.derivative(ix::q), e.derivative(ix::x_alpha));
  };
  constexpr double h = 1e-6;
  ShortPeriod sp;
  sp.A.col(0) = (f(h, 0, 0, 0) - f(-h, 0, 0, 0)) / (2 * h);
  sp.A.col(1) = (f(0, h, 0, 0) - f(0, -h, 0, 0)) / (2 * h);
  sp.A.col(2) = (f(0, 0, h, 0) - f(0, 0, -h, 0)) / (2 * h);
  sp.b_stabilator = (f(0, 0, 0, h) - f(0, 0, 0, -h)) / (2 * h);
  sp.Z_alpha_per_s = sp.A(0, 0);
  sp.Z_q = sp.A(0, 1);
  sp.M_alpha_per_s2 = sp.A(1, 0);
  sp.M_q_per_s = sp.A(1, 1);
  sp.M_x_alpha_per_s3 = sp.A(1, 2);
  sp.pitch_stiffness_per_s2 = sp.M_alpha_per_s2 + sp.M_x_alpha_per_s3 / unsteady_b1_per_s;
  const std::vector<std::complex<double>> lambda = linalg::eigenvalues(sp.A);
  for (Eigen::Index i = 0; i < 3; ++i) sp.eigenvalues(i) = lambda[static_cast<std::size_t>(i)];
  return sp;
}

// [impl->req~eq47~1]
Eq47Model eq47_model_of(const ShortPeriod& sp) {
  Eq47Model m;
  m.Z_alpha_per_s = sp.Z_alpha_per_s;
  m.Z_q = sp.Z_q;
  m.M_q_per_s = sp.M_q_per_s;
  m.Z_delta_per_s = sp.b_stabilator(0);
  m.M_delta_per_s2 = sp.b_stabilator(1);
  m.B_per_s3 = sp.M_x_alpha_per_s3;
  m.C_per_s2 = sp.M_alpha_per_s2;
  m.b1_per_s = -sp.A(2, 2);
  return m;
}

// [impl->req~cli-trim~1]
std::string format_trim_report(const TrimPoint& t, const ShortPeriod& sp) {
  const PlantConfig& c = t.config;
  std::ostringstream os;
  os << std::fixed;
  const auto fix = [&os](int digits) -> std::ostringstream& {
    os << std::fixed << std::setprecision(digits);
    return os;
  };
  const auto sci = [&os](int digits) -> std::ostringstream& {
    os << std::scientific << std::setprecision(digits);
    return os;
  };
  os << "F-15 truth trim (req~trim~1): straight, wings-level, unaccelerated flight\n";
  fix(4) << "condition      Mach " << t.condition.mach << " at ";
  fix(1) << t.condition.geometric_altitude_m << " m geometric altitude: V ";
  fix(4) << t.airspeed_m_s << " m/s, rho ";
  fix(6) << t.density_kg_m3 << " kg/m^3, a ";
  fix(4) << t.speed_of_sound_m_s << " m/s, qbar ";
  fix(2) << t.dynamic_pressure_Pa << " Pa\n";
  const char* cg_kind = c.cg_mac_fraction == rss_cg_mac_fraction        ? "RSS"
                        : c.cg_mac_fraction == baseline_cg_mac_fraction ? "no RSS"
                                                                        : "user CG";
  fix(2) << "configuration  CG " << 100.0 * c.cg_mac_fraction << " % MAC (" << cg_kind << "), mass ";
  fix(1) << c.mass_properties.mass_kg << " kg (";
  fix(0) << c.mass_properties.mass_kg / units::kg_per_lb << " lb), unsteady pitch term "
         << (c.aero.unsteady_pitch ? "on" : "off") << ", high-alpha damping "
         << (c.aero.damping_modification ? "on" : "off") << "\n";
  fix(6) << "alpha          " << units::deg_from_rad(t.alpha_rad) << " deg\n";
  fix(6) << "theta          " << units::deg_from_rad(t.alpha_rad) << " deg (flight-path angle 0)\n";
  fix(6) << "stabilator     " << units::deg_from_rad(t.stabilator_rad)
         << " deg (symmetric, trailing edge down positive; nozzles centred)\n";
  fix(3) << "thrust         " << t.thrust_N << " N (both engines, held constant)\n";
  fix(6) << "x_alpha        " << lag_state_equilibrium(t.alpha_rad) << " rad s (lag state at rest)\n";
  sci(3) << "residuals      u_dot " << t.residuals(0) << " m/s^2, w_dot " << t.residuals(1) << " m/s^2, q_dot "
         << t.residuals(2) << " rad/s^2; largest of all state rates " << t.largest_residual << " (" << t.iterations
         << " Newton iterations)\n";
  fix(4) << "short period   M_alpha " << sp.M_alpha_per_s2 << " 1/s^2, M_x_alpha " << sp.M_x_alpha_per_s3
         << " 1/s^3, pitch stiffness M_alpha + M_x_alpha/b1 " << sp.pitch_stiffness_per_s2 << " 1/s^2 ("
         << (sp.pitch_stiffness_per_s2 > 0.0 ? "statically unstable" : "statically stable") << "), M_q " << sp.M_q_per_s
         << " 1/s, Z_alpha " << sp.Z_alpha_per_s << " 1/s\n";
  os << "eigenvalues    (alpha, q, x_alpha):";
  for (int i = 0; i < 3; ++i) {
    fix(4) << " " << sp.eigenvalues(i).real() << std::showpos << sp.eigenvalues(i).imag() << std::noshowpos << "i";
  }
  os << " 1/s\n";
  return os.str();
}

}  // namespace andi::aircraft::f15
