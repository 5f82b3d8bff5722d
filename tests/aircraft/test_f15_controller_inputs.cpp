#include <catch2/catch.hpp>

#include "andi/aircraft/f15_controller_inputs.hpp"
#include "andi/aircraft/f15_plant.hpp"
#include "andi/flightcontrol/onboard_model.hpp"

using namespace andi;

// [utest->dsn~eq47-rss~1]
// [utest->dsn~truth-controller-inputs~1]
TEST_CASE(
    "F-15 controller inputs: the onboard model knows the truth's mass, CG, engines, thrust and gravity, each as configured",
    "[aircraft][f15]") {
  // A configuration that differs from the defaults in every field the controller may know, and in
  // the truth's own options, which it must not.
  aircraft::f15::PlantConfig plant;
  plant.mass_properties = aircraft::f15::harrison_2014;
  plant.cg_mac_fraction = aircraft::f15::baseline_cg_mac_fraction;
  plant.engines.nozzle_station_m += 0.25;
  plant.engines.nozzle_lateral_m += 0.125;
  plant.engines.thrust_line_below_cg_m -= 0.0625;
  plant.thrust_N = 61234.5;
  plant.gravity_m_s2 = 9.5;
  plant.aero.unsteady_pitch = false;
  plant.aero.damping_modification = false;
  const flightcontrol::OnboardModelConfig c = aircraft::f15::onboard_config_for(plant);
  CHECK(c.mass_properties.mass_kg == plant.mass_properties.mass_kg);
  CHECK(c.mass_properties.ixx_kg_m2 == plant.mass_properties.ixx_kg_m2);
  CHECK(c.mass_properties.iyy_kg_m2 == plant.mass_properties.iyy_kg_m2);
  CHECK(c.mass_properties.izz_kg_m2 == plant.mass_properties.izz_kg_m2);
  CHECK(c.mass_properties.ixz_kg_m2 == plant.mass_properties.ixz_kg_m2);
  CHECK(c.cg_mac_fraction == aircraft::f15::baseline_cg_mac_fraction);
  CHECK(c.engines.nozzle_station_m == plant.engines.nozzle_station_m);
  CHECK(c.engines.nozzle_lateral_m == plant.engines.nozzle_lateral_m);
  CHECK(c.engines.thrust_line_below_cg_m == plant.engines.thrust_line_below_cg_m);
  CHECK(c.thrust_N == plant.thrust_N);
  CHECK(c.gravity_m_s2 == plant.gravity_m_s2);
  // The simplifications stay the controller's (all of inv-asm applied), whatever the truth flies.
  const flightcontrol::InversionAssumptions all_applied;
  CHECK(c.assumptions.small_sideslip == all_applied.small_sideslip);
  CHECK(c.assumptions.zero_ixz == all_applied.zero_ixz);
  CHECK(c.assumptions.no_thrust_vector_forces == all_applied.no_thrust_vector_forces);
  CHECK(c.assumptions.no_surface_forces == all_applied.no_surface_forces);
  CHECK(c.assumptions.constant_airspeed == all_applied.constant_airspeed);
  CHECK(c.assumptions.no_cross_effectiveness == all_applied.no_cross_effectiveness);
  // The default configuration's CG is the RSS one, on both sides.
  CHECK(aircraft::f15::onboard_config_for(aircraft::f15::PlantConfig{}).cg_mac_fraction ==
        aircraft::f15::rss_cg_mac_fraction);
}
