#include "andi/aircraft/f15_controller_inputs.hpp"

namespace andi::aircraft::f15 {

// [impl->dsn~eq53-rate-feedback~1]
// [impl->dsn~truth-controller-inputs~1]
flightcontrol::Measurements ideal_measurements(const PlantConfig& config, const PlantEvaluation& e) {
  const PlantOutputs& o = e.outputs;
  flightcontrol::Measurements m;
  m.alpha_rad = o.alpha_rad;
  m.beta_rad = o.beta_rad;
  m.airspeed_m_s = o.airspeed_m_s;
  m.p_rad_s = o.p_rad_s;
  m.q_rad_s = o.q_rad_s;
  m.r_rad_s = o.r_rad_s;
  m.phi_rad = o.euler.phi_rad;
  m.theta_rad = o.euler.theta_rad;
  m.altitude_m = o.altitude_m;
  m.specific_force_m_s2 = e.force_N / config.mass_properties.mass_kg;
  return m;
}

// [impl->dsn~eq47-rss~1]
// [impl->dsn~truth-controller-inputs~1]
flightcontrol::OnboardModelConfig onboard_config_for(const PlantConfig& plant) {
  flightcontrol::OnboardModelConfig c;
  c.mass_properties = plant.mass_properties;
  c.cg_mac_fraction = plant.cg_mac_fraction;
  c.engines = plant.engines;
  c.thrust_N = plant.thrust_N;
  c.gravity_m_s2 = plant.gravity_m_s2;
  return c;
}

}  // namespace andi::aircraft::f15
