#pragma once
// The weight and balance of the simulated F-15 ACTIVE: its mass and inertias (dsn~plant-mass~1),
// its CG (dsn~eq47-rss~1) and the gravity that makes the mass a weight. Shared facts of the
// configuration, not truth model: the plant flies them and the controller's onboard model knows
// them (dsn~truth-model-wall~1).
#include "andi/aircraft/f15_geometry.hpp"
#include "andi/aircraft/units.hpp"

namespace andi::aircraft::f15 {

// dsn~plant-mass~1: Davison's inertias (dsn~f15-mass-properties~1) with the weight that trims
// the default configuration at the paper's alpha = 11.5 deg (Mach 0.32, 5000 m geometric):
// 42,260 lb.
inline constexpr double plant_weight_lb = 42260.0;
inline constexpr MassProperties plant_mass_properties{units::kg_from_lb(plant_weight_lb), davison_1992.ixx_kg_m2,
                                                      davison_1992.iyy_kg_m2, davison_1992.izz_kg_m2,
                                                      davison_1992.ixz_kg_m2};
inline constexpr double standard_gravity_m_s2 = 9.80665;

// dsn~eq47-rss~1: the CG of the truth, as a fraction of the MAC. RSS is the default; the
// baseline (the data's moment reference) is kept as an option.
inline constexpr double rss_cg_mac_fraction = 0.40;
inline constexpr double baseline_cg_mac_fraction = moment_reference_mac_fraction;

}  // namespace andi::aircraft::f15
