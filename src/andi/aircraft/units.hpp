#pragma once
// The unit conversions of the aircraft truth, written once (dsn~aero-units~1). SI inside
// (m, kg, s, rad, N); the public F-15B model (spec/aircraft.md) is written in
// degrees, feet, pounds and slugs, and only the functions of this header cross between them.
#include <numbers>

namespace andi::aircraft::units {

// Degrees per radian, exact to double precision (the K = 57.2957795131 with which the model
// source evaluated its check values is this number to 12 significant digits).
inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;

constexpr double deg_from_rad(double angle_rad) { return angle_rad * deg_per_rad; }
constexpr double rad_from_deg(double angle_deg) { return angle_deg / deg_per_rad; }

// Exact definitions of the international foot, inch, pound and pound-force.
inline constexpr double m_per_ft = 0.3048;
inline constexpr double m_per_in = 0.0254;
inline constexpr double kg_per_lb = 0.45359237;
inline constexpr double N_per_lbf = 4.4482216152605;
// 1 slug ft^2 = (1 lbf s^2/ft) ft^2 = 1 lbf s^2 ft.
inline constexpr double kg_m2_per_slug_ft2 = N_per_lbf * m_per_ft;

constexpr double m_from_ft(double length_ft) { return length_ft * m_per_ft; }
constexpr double m_from_in(double length_in) { return length_in * m_per_in; }
constexpr double m2_from_ft2(double area_ft2) { return area_ft2 * m_per_ft * m_per_ft; }
constexpr double kg_from_lb(double mass_lb) { return mass_lb * kg_per_lb; }
constexpr double kg_m2_from_slug_ft2(double inertia_slug_ft2) { return inertia_slug_ft2 * kg_m2_per_slug_ft2; }

}  // namespace andi::aircraft::units
