#include "andi/aircraft/f15_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/core/integrators.hpp"

namespace andi::aircraft::f15 {
namespace {

namespace ix = plant_index;

constexpr const char* state_names[ix::size] = {"north [m]",
                                               "east [m]",
                                               "down [m]",
                                               "u [m/s]",
                                               "v [m/s]",
                                               "w [m/s]",
                                               "q_w",
                                               "q_x",
                                               "q_y",
                                               "q_z",
                                               "p [rad/s]",
                                               "q [rad/s]",
                                               "r [rad/s]",
                                               "x_alpha [rad s]",
                                               "aileron [rad]",
                                               "left stabilator [rad]",
                                               "right stabilator [rad]",
                                               "rudder [rad]",
                                               "left nozzle pitch [rad]",
                                               "left nozzle yaw [rad]",
                                               "right nozzle pitch [rad]",
                                               "right nozzle yaw [rad]"};

void require_state(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != ix::size) {
    throw PlantStateError("F-15 plant (req~rigid-body-6dof~1): the state has " + std::to_string(x.size()) +
                          " entries, the plant " + std::to_string(ix::size));
  }
  for (int i = 0; i < ix::size; ++i) {
    if (!std::isfinite(x(i))) {
      std::ostringstream os;
      os.precision(17);
      os << "F-15 plant (req~rigid-body-6dof~1): state entry " << i << " (" << state_names[i] << ") = " << x(i)
         << " is not finite";
      throw PlantStateError(os.str());
    }
  }
}

void require_config(const PlantConfig& c) {
  const auto bad = [](const char* name, double value) {
    std::ostringstream os;
    os.precision(17);
    os << "F-15 plant (req~rigid-body-6dof~1): configuration " << name << " = " << value << " is not usable";
    throw PlantStateError(os.str());
  };
  if (!std::isfinite(c.cg_mac_fraction)) bad("CG [fraction of MAC]", c.cg_mac_fraction);
  if (!std::isgreaterequal(c.gravity_m_s2, 0.0) || !std::isfinite(c.gravity_m_s2))
    bad("gravity [m/s^2]", c.gravity_m_s2);
}

}  // namespace

// [impl->req~rigid-body-6dof~1]
Eigen::VectorXd plant_state_vector(const PlantState& s) {
  Eigen::VectorXd x(ix::size);
  x.segment<3>(ix::north) = s.body.position_ned_m;
  x.segment<3>(ix::u) = s.body.velocity_body_m_s;
  x.segment<4>(ix::qw) = s.body.attitude;
  x.segment<3>(ix::p) = s.body.rates_body_rad_s;
  x(ix::x_alpha) = s.x_alpha_rad_s;
  const ActuatorPositions& a = s.actuators;
  x(ix::aileron) = a.aileron_rad;
  x(ix::stabilator_left) = a.stabilator_left_rad;
  x(ix::stabilator_right) = a.stabilator_right_rad;
  x(ix::rudder) = a.rudder_rad;
  x(ix::nozzle_pitch_left) = a.nozzle_left.pitch_rad;
  x(ix::nozzle_yaw_left) = a.nozzle_left.yaw_rad;
  x(ix::nozzle_pitch_right) = a.nozzle_right.pitch_rad;
  x(ix::nozzle_yaw_right) = a.nozzle_right.yaw_rad;
  return x;
}

// [impl->req~rigid-body-6dof~1]
PlantState plant_state_from_vector(const Eigen::Ref<const Eigen::VectorXd>& x) {
  require_state(x);
  PlantState s;
  s.body.position_ned_m = x.segment<3>(ix::north);
  s.body.velocity_body_m_s = x.segment<3>(ix::u);
  s.body.attitude = x.segment<4>(ix::qw);
  s.body.rates_body_rad_s = x.segment<3>(ix::p);
  s.x_alpha_rad_s = x(ix::x_alpha);
  ActuatorPositions& a = s.actuators;
  a.aileron_rad = x(ix::aileron);
  a.stabilator_left_rad = x(ix::stabilator_left);
  a.stabilator_right_rad = x(ix::stabilator_right);
  a.rudder_rad = x(ix::rudder);
  a.nozzle_left = {x(ix::nozzle_pitch_left), x(ix::nozzle_yaw_left)};
  a.nozzle_right = {x(ix::nozzle_pitch_right), x(ix::nozzle_yaw_right)};
  return s;
}

// [impl->req~truth-loads~1]
// [impl->dsn~eq47-rss~1]
double cg_station_m(const PlantConfig& config) { return station_from_mac_fraction_m(config.cg_mac_fraction); }

// [impl->req~truth-loads~1]
// [impl->dsn~eq47-rss~1]
MomentReferenceOffset cg_offset(const PlantConfig& config) {
  return moment_reference_offset_for_cg(config.cg_mac_fraction);
}

namespace {

// The loads and the right-hand side; with derived_outputs also the signals of PlantOutputs that
// the derivative does not need (Euler angles, stability-axis rates, alpha_dot, beta_dot, V_dot),
// which the RK4 stages skip.
PlantEvaluation evaluate(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                         const Effectors& command, bool derived_outputs) {
  require_config(config);
  const PlantState s = plant_state_from_vector(x);
  const RigidBodyInertia inertia = rigid_body_inertia(config.mass_properties);
  const AirAngles air = air_angles(s.body.velocity_body_m_s);
  const Effectors positions = effector_positions(s.actuators);
  const double altitude = -s.body.position_ned_m(2);

  PlantEvaluation out;
  PlantOutputs& o = out.outputs;
  if (config.aerodynamics) {
    const AtmosphereState atm = atmosphere_at_geometric_altitude(altitude);
    AirData data;
    data.alpha_rad = air.alpha_rad;
    data.beta_rad = air.beta_rad;
    data.p_rad_s = s.body.rates_body_rad_s(0);
    data.q_rad_s = s.body.rates_body_rad_s(1);
    data.r_rad_s = s.body.rates_body_rad_s(2);
    data.airspeed_m_s = air.airspeed_m_s;
    data.density_kg_m3 = atm.density_kg_m3;
    out.aero = truth_aero_loads(data, aero_surfaces(positions), cg_offset(config), s.x_alpha_rad_s, config.aero);
    o.mach = air.airspeed_m_s / atm.speed_of_sound_m_s;
    o.dynamic_pressure_Pa = out.aero.baseline.dynamic_pressure_Pa;
  }
  out.thrust = thrust_loads(config.thrust_N, s.actuators.nozzle_left, s.actuators.nozzle_right, config.engines,
                            cg_station_m(config));
  out.force_N = out.aero.force_N + out.thrust.force_N;
  out.moment_Nm = out.aero.moment_Nm + out.thrust.moment_Nm;

  const RigidBodyDerivative d = rigid_body_derivative(s.body, out.force_N, out.moment_Nm, inertia, config.gravity_m_s2);
  const ActuatorPositions ar = actuator_rates(s.actuators, command, config.actuators);

  PlantStateVector& dx = out.derivative;
  dx.segment<3>(ix::north) = d.position_ned_m_s;
  dx.segment<3>(ix::u) = d.velocity_body_m_s2;
  dx.segment<4>(ix::qw) = d.attitude_per_s;
  dx.segment<3>(ix::p) = d.rates_body_rad_s2;
  dx(ix::x_alpha) = lag_state_rate(air.alpha_rad, s.x_alpha_rad_s);
  dx(ix::aileron) = ar.aileron_rad;
  dx(ix::stabilator_left) = ar.stabilator_left_rad;
  dx(ix::stabilator_right) = ar.stabilator_right_rad;
  dx(ix::rudder) = ar.rudder_rad;
  dx(ix::nozzle_pitch_left) = ar.nozzle_left.pitch_rad;
  dx(ix::nozzle_yaw_left) = ar.nozzle_left.yaw_rad;
  dx(ix::nozzle_pitch_right) = ar.nozzle_right.pitch_rad;
  dx(ix::nozzle_yaw_right) = ar.nozzle_right.yaw_rad;

  if (!derived_outputs) return out;
  // Derived signals (req~rigid-body-6dof~1): V_dot, alpha_dot, beta_dot from the body
  // accelerations; alpha = atan2(w, u), beta = asin(v / V).
  const Eigen::Vector3d& v = s.body.velocity_body_m_s;
  const Eigen::Vector3d& vd = d.velocity_body_m_s2;
  const double V = air.airspeed_m_s;
  const double uw2 = v(0) * v(0) + v(2) * v(2);
  o.airspeed_m_s = V;
  o.alpha_rad = air.alpha_rad;
  o.beta_rad = air.beta_rad;
  o.airspeed_dot_m_s2 = V > 0.0 ? v.dot(vd) / V : 0.0;
  o.alpha_dot_rad_s = uw2 > 0.0 ? (v(0) * vd(2) - v(2) * vd(0)) / uw2 : 0.0;
  o.beta_dot_rad_s = uw2 > 0.0 ? (vd(1) * V - v(1) * o.airspeed_dot_m_s2) / (V * std::sqrt(uw2)) : 0.0;
  o.p_rad_s = s.body.rates_body_rad_s(0);
  o.q_rad_s = s.body.rates_body_rad_s(1);
  o.r_rad_s = s.body.rates_body_rad_s(2);
  const StabilityAxisRates sr = stability_axis_rates(o.p_rad_s, o.r_rad_s, air.alpha_rad);
  o.p_s_rad_s = sr.p_s_rad_s;
  o.r_s_rad_s = sr.r_s_rad_s;
  o.euler = euler_from_quaternion(s.body.attitude);
  o.altitude_m = altitude;
  o.effectors = positions;
  return out;
}

}  // namespace

// [impl->req~rigid-body-6dof~1]
// [impl->req~truth-loads~1]
// [impl->req~engines-nozzles~1]
// [impl->req~actuators~1]
// [impl->dsn~rigid-body-frames~1]
// [impl->dsn~eq47-unsteady-in-6dof~1]
PlantEvaluation evaluate_plant(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                               const Effectors& command) {
  return evaluate(config, x, command, true);
}

// [impl->req~rigid-body-6dof~1]
PlantStateVector plant_derivative(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                                  const Effectors& command) {
  return evaluate(config, x, command, false).derivative;
}

// [impl->req~rigid-body-6dof~1]
// [impl->dsn~rigid-body-frames~1]
// [impl->dsn~actuator-rate-limit-form~1]
// [impl->dsn~frame-no-heap~1]
PlantStateVector plant_step(const PlantConfig& config, const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Effectors& command, double h) {
  const double fastest = std::max({config.actuators.aileron_rad_s, config.actuators.stabilator_rad_s,
                                   config.actuators.rudder_rad_s, config.actuators.nozzle_rad_s});
  if (!std::isgreater(h, 0.0) || !std::isfinite(h) || h * fastest > 1.0) {
    std::ostringstream os;
    os.precision(17);
    os << "F-15 plant (dsn~actuator-rate-limit-form~1): step h = " << h << " s must be positive with h * " << fastest
       << " rad/s <= 1";
    throw PlantStateError(os.str());
  }
  require_state(x);  // before the copy into the fixed-size state
  PlantStateVector next =
      rk4_step([&](const PlantStateVector& y) { return plant_derivative(config, y, command); }, PlantStateVector(x), h);
  next.segment<4>(ix::qw).normalize();
  return next;
}

}  // namespace andi::aircraft::f15
