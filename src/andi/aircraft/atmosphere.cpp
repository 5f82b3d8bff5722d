#include "andi/aircraft/atmosphere.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace andi::aircraft {
namespace {

// dsn~atmosphere-constants~1: the defining constants of the 1976 standard.
constexpr double g0 = 9.80665;                                          // m/s^2, standard gravity
constexpr double R_star = 8.31432;                                      // J/(mol K), the 1976 standard's gas constant
constexpr double M0 = 0.0289644;                                        // kg/mol, sea-level mean molar mass of air
constexpr double R_air = R_star / M0;                                   // J/(kg K) = 287.0531...
constexpr double gamma_air = 1.4;                                       // ratio of specific heats
constexpr double r0 = 6356766.0;                                        // m, effective Earth radius of the geopotential
constexpr double T0 = 288.15;                                           // K, sea level
constexpr double p0 = 101325.0;                                         // Pa, sea level
constexpr double lapse_troposphere = -0.0065;                           // K/m (geopotential), 0 .. 11 km
constexpr double H_tropopause = 11000.0;                                // m (geopotential)
constexpr double H_top = 20000.0;                                       // m (geopotential), top of the isothermal layer
constexpr double T_tropopause = T0 + lapse_troposphere * H_tropopause;  // 216.65 K

std::string range_message(const char* what, double value, double top) {
  std::ostringstream os;
  os.precision(17);
  os << "atmosphere (req~atmosphere~1): " << what << " " << value << " m is outside [0, " << top << "] m";
  return os.str();
}

}  // namespace

// [impl->req~atmosphere~1]
// [impl->dsn~atmosphere-constants~1]
double geopotential_altitude_m(double geometric_altitude_m) {
  return r0 * geometric_altitude_m / (r0 + geometric_altitude_m);
}

// [impl->req~atmosphere~1]
// [impl->dsn~atmosphere-constants~1]
AtmosphereState atmosphere_at_geopotential_altitude(double H) {
  if (!std::isfinite(H) || H < 0.0 || H > H_top) {
    throw AtmosphereRangeError(range_message("geopotential altitude", H, H_top));
  }
  AtmosphereState s;
  if (H <= H_tropopause) {
    s.temperature_K = T0 + lapse_troposphere * H;
    s.pressure_Pa = p0 * std::pow(s.temperature_K / T0, -g0 / (R_air * lapse_troposphere));
  } else {
    const double p_tropopause = p0 * std::pow(T_tropopause / T0, -g0 / (R_air * lapse_troposphere));
    s.temperature_K = T_tropopause;
    s.pressure_Pa = p_tropopause * std::exp(-g0 * (H - H_tropopause) / (R_air * T_tropopause));
  }
  s.density_kg_m3 = s.pressure_Pa / (R_air * s.temperature_K);
  s.speed_of_sound_m_s = std::sqrt(gamma_air * R_air * s.temperature_K);
  return s;
}

// [impl->req~atmosphere~1]
// [impl->dsn~atmosphere-constants~1]
AtmosphereState atmosphere_at_geometric_altitude(double z) {
  if (!std::isfinite(z) || z < 0.0 || z > H_top) {
    throw AtmosphereRangeError(range_message("geometric altitude", z, H_top));
  }
  return atmosphere_at_geopotential_altitude(geopotential_altitude_m(z));
}

}  // namespace andi::aircraft
