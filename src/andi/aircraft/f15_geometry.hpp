#pragma once
// Reference geometry, moment reference point and mass properties of the public F-15B model
// (source section 1.5 of the aerodynamic model, spec/aircraft.md), as named constants, SI inside
// (req~f15-geometry~1). The printed value and unit of each is in its comment.
#include "andi/aircraft/units.hpp"

namespace andi::aircraft::f15 {

// [impl->req~f15-geometry~1]
// [impl->dsn~f15-mass-properties~1]
// Wing reference area S = 608 ft^2.
inline constexpr double wing_area_m2 = units::m2_from_ft2(608.0);
// Wing span b = 42.8 ft.
inline constexpr double wing_span_m = units::m_from_ft(42.8);
// Mean aerodynamic chord c = 15.94 ft, the value of the build-up of source section 2.3
// (191.3 in = 15.942 ft in the table of source section 1.5; dsn~f15-mass-properties~1).
inline constexpr double mean_aerodynamic_chord_m = units::m_from_ft(15.94);

// The %MAC formula of all F-15A-D: %MAC = 100 (x_cg - 408.1 in) / 191.33 in, x a fuselage
// station (positive aft).
inline constexpr double mac_leading_edge_station_m = units::m_from_in(408.1);
inline constexpr double mac_length_for_stations_m = units::m_from_in(191.33);
// The moment reference point of the data: the CG at 25.65 % MAC (FS 457.18 in).
inline constexpr double moment_reference_mac_fraction = 0.2565;
inline constexpr double moment_reference_station_m =
    mac_leading_edge_station_m + moment_reference_mac_fraction * mac_length_for_stations_m;

// Fuselage station of a CG given as a fraction of the MAC (0.2565 for 25.65 %).
constexpr double station_from_mac_fraction_m(double mac_fraction) {
  return mac_leading_edge_station_m + mac_fraction * mac_length_for_stations_m;
}

// [impl->req~f15-geometry~1]
// [impl->dsn~f15-mass-properties~1]
// Mass and inertia about body axes through the CG. ixz as printed by its source; its sign
// convention is not established by the sources (source section 1.5 note 2, dsn~f15-mass-properties~1).
struct MassProperties {
  double mass_kg = 0.0;
  double ixx_kg_m2 = 0.0;
  double iyy_kg_m2 = 0.0;
  double izz_kg_m2 = 0.0;
  double ixz_kg_m2 = 0.0;
};

// Harrison's JSBSim model: inertias 28,700 / 165,100 / 187,900 / -520 slug ft^2 with his empty
// weight 28,000 lb (empty CG at FS 408.0 in, y = z = 0).
inline constexpr MassProperties harrison_2014{units::kg_from_lb(28000.0), units::kg_m2_from_slug_ft2(28700.0),
                                              units::kg_m2_from_slug_ft2(165100.0),
                                              units::kg_m2_from_slug_ft2(187900.0), units::kg_m2_from_slug_ft2(-520.0)};
inline constexpr double harrison_2014_empty_cg_station_m = units::m_from_in(408.0);

// Davison's bifurcation driver (AFIT/GAE/ENY/92M-01, as reported): 37,000 lb;
// Ix 25,480, Iy 166,620, Iz 186,930, Ixz -1,000 slug ft^2.
inline constexpr MassProperties davison_1992{units::kg_from_lb(37000.0), units::kg_m2_from_slug_ft2(25480.0),
                                             units::kg_m2_from_slug_ft2(166620.0), units::kg_m2_from_slug_ft2(186930.0),
                                             units::kg_m2_from_slug_ft2(-1000.0)};

}  // namespace andi::aircraft::f15
