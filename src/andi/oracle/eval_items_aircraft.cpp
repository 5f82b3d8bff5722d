// Registry items of the simulated F-15 (the truth): the atmosphere, the aerodynamic build-up
// with its validity clamping, and the nozzle priority of Fig. 3.
#include <cmath>
#include <limits>
#include <utility>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/oracle/eval_items.hpp"

namespace andi::oracle::detail {
namespace {

using aircraft::units::rad_from_deg;

// ---- atmosphere ------------------------------------------------------------------------------

std::vector<VectorCase> atmosphere_vectors(nn::SeededUniform& draw) {
  // The geometric altitude of the 11 km geopotential layer boundary: z = r0 H / (r0 - H).
  constexpr double r0 = 6356766.0;
  const double tropopause = r0 * 11000.0 / (r0 - 11000.0);
  std::vector<VectorCase> out{{"sea level", {{"geometric_altitude_m", 0.0}}},
                              {"the trim altitude 5000 m", {{"geometric_altitude_m", 5000.0}}},
                              {"just below the tropopause", {{"geometric_altitude_m", tropopause - 1.0}}},
                              {"at the tropopause (H = 11 km)", {{"geometric_altitude_m", tropopause}}},
                              {"just above the tropopause", {{"geometric_altitude_m", tropopause + 1.0}}},
                              {"top of the model, 20 km", {{"geometric_altitude_m", 20000.0}}}};
  for (int k = 0; k < 16; ++k) {
    out.push_back({"random " + std::to_string(k + 1), {{"geometric_altitude_m", draw.next(0.0, 20000.0)}}});
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem atmosphere_item() {
  EvalItem item;
  item.id = "atmosphere";
  item.title = "U.S. Standard Atmosphere 1976, 0 to 20 km";
  item.spec_items = {"req~atmosphere~1", "dsn~atmosphere-constants~1"};
  item.inputs = {number("geometric_altitude_m", "m", "height above mean sea level", Range::closed(0.0, 20000.0))};
  item.outputs = {number("geopotential_altitude_m", "m", "r0 z / (r0 + z)"),
                  number("temperature_K", "K", "temperature"), number("pressure_Pa", "Pa", "pressure"),
                  number("density_kg_m3", "kg/m^3", "density"), number("speed_of_sound_m_s", "m/s", "speed of sound")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const double z = in.number("geometric_altitude_m");
    const aircraft::AtmosphereState s = aircraft::atmosphere_at_geometric_altitude(z);
    out.set("geopotential_altitude_m", aircraft::geopotential_altitude_m(z));
    out.set("temperature_K", s.temperature_K);
    out.set("pressure_Pa", s.pressure_Pa);
    out.set("density_kg_m3", s.density_kg_m3);
    out.set("speed_of_sound_m_s", s.speed_of_sound_m_s);
  };
  item.vectors = atmosphere_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

// ---- aero-buildup ----------------------------------------------------------------------------

const char* const kCoefficientNames[] = {"CFZ", "CFX", "CX", "CY", "CZ", "CML", "CMM", "CMN"};

nlohmann::json aero_input(double alpha_deg, double beta_deg, double stabilator_deg, double differential_deg,
                          double aileron_deg, double rudder_deg, double p, double q, double r, double airspeed,
                          double density, double dx, double dz) {
  return {{"alpha_rad", rad_from_deg(alpha_deg)},
          {"beta_rad", rad_from_deg(beta_deg)},
          {"stabilator_rad", rad_from_deg(stabilator_deg)},
          {"differential_tail_rad", rad_from_deg(differential_deg)},
          {"aileron_rad", rad_from_deg(aileron_deg)},
          {"rudder_rad", rad_from_deg(rudder_deg)},
          {"p_rad_s", p},
          {"q_rad_s", q},
          {"r_rad_s", r},
          {"airspeed_m_s", airspeed},
          {"density_kg_m3", density},
          {"dx_m", dx},
          {"dz_m", dz}};
}

std::vector<VectorCase> aero_vectors(nn::SeededUniform& draw) {
  // The edges of the validity domain are approached to within 1e-6 deg, never met exactly, so
  // that the clamping flags do not hinge on the last bit of a degree-to-radian conversion.
  constexpr double just = 1e-6;
  std::vector<VectorCase> out{
      {"zero state at 100 m/s", aero_input(0, 0, 0, 0, 0, 0, 0, 0, 0, 100.0, 1.225, 0, 0)},
      {"trim-like, alpha 11.5 deg", aero_input(11.5, 0, -3.0, 0, 0, 0, 0, 0, 0, 105.0, 0.736, 0, 0)},
      {"alpha just inside 60 deg", aero_input(60.0 - just, 0, 0, 0, 0, 0, 0, 0, 0, 80.0, 0.9, 0, 0)},
      {"alpha beyond 60 deg: clamped", aero_input(75.0, 0, 0, 0, 0, 0, 0, 0.2, 0, 80.0, 0.9, 0, 0)},
      {"alpha below -10 deg: clamped", aero_input(-15.0, 2.0, 5.0, 0, 0, 0, 0, 0, 0, 150.0, 1.0, 0, 0)},
      {"beta beyond 20 deg: clamped", aero_input(20.0, 25.0, 0, 0, 0, 0, 0.1, 0, 0.1, 120.0, 1.0, 0, 0)},
      {"beta beyond -20 deg: clamped", aero_input(20.0, -25.0, 0, 0, 0, 0, 0, 0, 0, 120.0, 1.0, 0, 0)},
      {"stabilator beyond 30 deg: clamped", aero_input(5.0, 0, 35.0, 0, 0, 0, 0, 0, 0, 200.0, 1.1, 0, 0)},
      {"rudder beyond -30 deg: clamped", aero_input(5.0, 3.0, 0, 0, 0, -35.0, 0, 0, 0, 200.0, 1.1, 0, 0)},
      {"every argument clamped", aero_input(70.0, -30.0, -40.0, 5.0, 10.0, 40.0, 0.5, -0.3, 0.2, 90.0, 0.8, 0, 0)},
      {"alpha 45 deg, rates, CG ahead of the reference",
       aero_input(45.0, 5.0, -10.0, 3.0, 5.0, 8.0, 0.5, 0.2, -0.3, 90.0, 0.8, -0.3, 0.1)},
      {"high alpha above the CYRB/CNRB window, beta 0", aero_input(55.0, 0, 0, 0, 0, 0, 0, 0, 0, 70.0, 0.7, 0, 0)}};
  for (int k = 0; k < 14; ++k) {
    out.push_back({"random " + std::to_string(k + 1),
                   aero_input(draw.next(-10.0, 60.0), draw.next(-20.0, 20.0), draw.next(-25.0, 25.0),
                              draw.next(-10.0, 10.0), draw.next(-20.0, 20.0), draw.next(-30.0, 30.0),
                              draw.next(-2.0, 2.0), draw.next(-1.0, 1.0), draw.next(-1.0, 1.0), draw.next(60.0, 300.0),
                              draw.next(0.1, 1.225), draw.next(-0.5, 0.5), draw.next(-0.2, 0.2))});
  }
  return out;
}

// [impl->req~eval-registry~1]
// [impl->dsn~eval-item-inputs~1]
EvalItem aero_item() {
  EvalItem item;
  item.id = "aero-buildup";
  item.title = "F-15B aerodynamic coefficients, forces and moments about the CG, with validity clamping";
  item.spec_items = {"req~aero-buildup~1", "req~aero-model~1", "req~aero-cg-transfer~1", "req~aero-validity~1"};
  item.inputs = {number("alpha_rad", "rad", "angle of attack"),
                 number("beta_rad", "rad", "sideslip, positive with the wind from the right"),
                 number("stabilator_rad", "rad", "symmetric stabilator, trailing edge down"),
                 number("differential_tail_rad", "rad", "differential stabilator, right wing down"),
                 number("aileron_rad", "rad", "aileron, right wing down"),
                 number("rudder_rad", "rad", "rudder, trailing edge left"),
                 number("p_rad_s", "rad/s", "body roll rate"),
                 number("q_rad_s", "rad/s", "body pitch rate"),
                 number("r_rad_s", "rad/s", "body yaw rate"),
                 number("airspeed_m_s", "m/s", "true airspeed", Range::positive()),
                 number("density_kg_m3", "kg/m^3", "air density", Range::positive()),
                 number("dx_m", "m", "moment reference minus CG, body x (req~aero-cg-transfer~1)"),
                 number("dz_m", "m", "moment reference minus CG, body z (req~aero-cg-transfer~1)")};
  for (const char* c : kCoefficientNames) {
    item.outputs.push_back(number(c, "1", std::string(c) + " (moments about the CG)"));
  }
  item.outputs.push_back(vector("force_N", "3", "N", "body-axis force X, Y, Z"));
  item.outputs.push_back(vector("moment_Nm", "3", "N m", "body-axis moment L, M, N about the CG"));
  item.outputs.push_back(number("dynamic_pressure_Pa", "Pa", "rho V^2 / 2"));
  for (const char* arg : {"alpha", "beta", "stabilator", "rudder"}) {
    item.outputs.push_back(
        boolean(std::string(arg) + "_clamped", std::string(arg) + " was outside its validity range"));
  }
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const aircraft::f15::AirData air{in.number("alpha_rad"),    in.number("beta_rad"), in.number("p_rad_s"),
                                     in.number("q_rad_s"),      in.number("r_rad_s"),  in.number("airspeed_m_s"),
                                     in.number("density_kg_m3")};
    const aircraft::f15::Surfaces surfaces{in.number("stabilator_rad"), in.number("differential_tail_rad"),
                                           in.number("aileron_rad"), in.number("rudder_rad")};
    const aircraft::f15::AeroLoads loads =
        aircraft::f15::aero_loads(air, surfaces, {in.number("dx_m"), in.number("dz_m")});
    const aircraft::f15::AeroCoefficients& c = loads.evaluation.coefficients;
    const double values[] = {c.CFZ, c.CFX, c.CX, c.CY, c.CZ, c.CML, c.CMM, c.CMN};
    for (std::size_t i = 0; i < 8; ++i) out.set(kCoefficientNames[i], values[i]);
    out.set_vector("force_N", loads.force_N);
    out.set_vector("moment_Nm", loads.moment_Nm);
    out.set("dynamic_pressure_Pa", loads.dynamic_pressure_Pa);
    const aircraft::f15::ValidityExcursions& e = loads.evaluation.excursions;
    out.set("alpha_clamped", e.alpha);
    out.set("beta_clamped", e.beta);
    out.set("stabilator_clamped", e.stabilator);
    out.set("rudder_clamped", e.rudder);
  };
  item.vectors = aero_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

// ---- fig3 ------------------------------------------------------------------------------------

std::vector<VectorCase> nozzle_vectors(nn::SeededUniform& draw) {
  const double R = aircraft::f15::nozzle_limit.position_rad;
  const auto in = [](double pitch, double yaw, double radius) {
    return nlohmann::json{{"pitch_rad", pitch}, {"yaw_rad", yaw}, {"radius_rad", radius}};
  };
  std::vector<VectorCase> out{{"zero command", in(0.0, 0.0, R)},
                              {"inside the disc: unchanged", in(0.5 * R, 0.5 * R, R)},
                              {"pitch at the radius: no yaw left", in(R, 0.1, R)},
                              {"pitch beyond the radius: clipped, no yaw", in(1.5 * R, -0.2, R)},
                              {"negative pitch beyond the radius", in(-2.0 * R, 0.3, R)},
                              {"yaw only, beyond the radius", in(0.0, 3.0 * R, R)},
                              {"both beyond the disc: pitch kept, yaw on the chord", in(0.8 * R, -0.9 * R, R)},
                              {"zero radius: everything clipped to 0", in(0.1, -0.1, 0.0)},
                              {"another radius, 10 deg", in(rad_from_deg(8.0), rad_from_deg(9.0), rad_from_deg(10.0))}};
  // Radii where R^2 overflows or underflows (issue 20, finding 1): pitch 0.6 R, yaw R, the yaw
  // clipped to the chord 0.8 R.
  for (const auto& [text, radius] : {std::pair<const char*, double>{"1e155", 1e155},
                                     {"1e-160", 1e-160},
                                     {"1e-163", 1e-163},
                                     {"1e300", 1e300},
                                     {"1e-300", 1e-300}}) {
    out.push_back(
        {std::string("extreme radius ") + text + ": pitch 0.6 R, yaw R -> 0.8 R", in(0.6 * radius, radius, radius)});
  }
  for (int k = 0; k < 15; ++k) {
    out.push_back(
        {"random " + std::to_string(k + 1), in(draw.next(-1.5 * R, 1.5 * R), draw.next(-1.5 * R, 1.5 * R), R)});
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem nozzle_item() {
  EvalItem item;
  item.id = "fig3";
  item.title = "Nozzle priority: pitch clipped to the disc, yaw to the chord the pitch leaves (Fig. 3)";
  item.spec_items = {"req~fig3~1", "dsn~fig3-nozzle-priority~1"};
  item.inputs = {number("pitch_rad", "rad", "commanded nozzle pitch angle"),
                 number("yaw_rad", "rad", "commanded nozzle yaw angle"),
                 number("radius_rad", "rad", "radius of the disc (Table 2: 20 deg)", Range::non_negative())};
  item.outputs = {number("pitch_rad", "rad", "limited pitch angle"), number("yaw_rad", "rad", "limited yaw angle")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const aircraft::f15::NozzleAngles a =
        aircraft::f15::nozzle_priority({in.number("pitch_rad"), in.number("yaw_rad")}, in.number("radius_rad"));
    out.set("pitch_rad", a.pitch_rad);
    out.set("yaw_rad", a.yaw_rad);
  };
  item.vectors = nozzle_vectors;
  item.tolerance = arithmetic_tolerance();
  // The extreme radii (1e-300 rad) would pass any answer under an atol of 1e-15: the smallest
  // normal double instead, so the angles are checked relative to their size at every radius.
  item.tolerance.atol = std::numeric_limits<double>::min();
  item.tolerance.reason +=
      "; fig3: atol is the smallest normal double, so that the angles are checked relative to "
      "their size at the extreme radii of its vectors too (down to 1e-300 rad)";
  return item;
}

}  // namespace

void add_aircraft_items(std::vector<EvalItem>& items) {
  items.push_back(atmosphere_item());
  items.push_back(aero_item());
  items.push_back(nozzle_item());
}

}  // namespace andi::oracle::detail
