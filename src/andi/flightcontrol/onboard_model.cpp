#include "andi/flightcontrol/onboard_model.hpp"

#include <cmath>
#include <string>

#include "andi/aircraft/atmosphere.hpp"
#include "andi/aircraft/f15_aero.hpp"
#include "andi/aircraft/f15_effectors.hpp"
#include "andi/aircraft/rigid_body.hpp"

namespace andi::flightcontrol {
namespace {

namespace f15 = aircraft::f15;
constexpr const char* kOnboardContext = "F-15 onboard model (dsn~eq57-control-affine~1)";

// The arguments of the onboard loads, in one vector so that the chain rule is one loop
// (dsn~eq54-stage1-derivation~1): air data, altitude, body rates, attitude, then eq62's effectors.
namespace arg {
inline constexpr int alpha = 0, beta = 1, airspeed = 2, altitude = 3, p = 4, q = 5, r = 6, phi = 7, theta = 8;
inline constexpr int effectors = 9;
inline constexpr int count = effectors + effector::count;
}  // namespace arg
using LoadArguments = Eigen::Matrix<double, arg::count, 1>;
using LoadJacobian = Eigen::Matrix<double, 3, arg::count>;

LoadArguments load_arguments(const Measurements& m, const EffectorVector& positions) {
  LoadArguments z;
  z.head<arg::effectors>() << m.alpha_rad, m.beta_rad, m.airspeed_m_s, m.altitude_m, m.p_rad_s, m.q_rad_s, m.r_rad_s,
      m.phi_rad, m.theta_rad;
  z.tail<effector::count>() = positions;
  return z;
}

f15::PropulsionLoads thrust_at(const OnboardModelConfig& config, const f15::Effectors& e) {
  return f15::thrust_loads(config.thrust_N, {e.nozzle_pitch_left_rad, e.nozzle_yaw_left_rad},
                           {e.nozzle_pitch_right_rad, e.nozzle_yaw_right_rad}, config.engines,
                           f15::station_from_mac_fraction_m(config.cg_mac_fraction));
}

// The aerodynamic loads depend on the air data, the altitude (density), the rates and the four
// surfaces; the thrust loads on the four nozzle angles alone; neither on the attitude (gravity's
// part is added analytically). load_derivatives differences only the part an argument moves.
OnboardLoads aero_loads_at(const OnboardModelConfig& config, const LoadArguments& z) {
  f15::AirData air;
  air.alpha_rad = z(arg::alpha);
  air.beta_rad = z(arg::beta);
  air.airspeed_m_s = z(arg::airspeed);
  air.p_rad_s = z(arg::p);
  air.q_rad_s = z(arg::q);
  air.r_rad_s = z(arg::r);
  air.density_kg_m3 = aircraft::atmosphere_at_geometric_altitude(z(arg::altitude)).density_kg_m3;
  const f15::Effectors e = effectors_from_vector(z.tail<effector::count>());
  const f15::AeroLoads aero =
      f15::aero_loads(air, f15::aero_surfaces(e), f15::moment_reference_offset_for_cg(config.cg_mac_fraction));
  return {aero.force_N, aero.moment_Nm};
}

OnboardLoads thrust_loads_at(const OnboardModelConfig& config, const LoadArguments& z) {
  const f15::PropulsionLoads thrust = thrust_at(config, effectors_from_vector(z.tail<effector::count>()));
  return {thrust.force_N, thrust.moment_Nm};
}

OnboardLoads loads_at(const OnboardModelConfig& config, const LoadArguments& z) {
  const OnboardLoads aero = aero_loads_at(config, z), thrust = thrust_loads_at(config, z);
  return {aero.force_N + thrust.force_N, aero.moment_Nm + thrust.moment_Nm};
}

bool is_nozzle_argument(int i) { return i >= arg::effectors + effector::nozzle_pitch_left; }
bool is_attitude_argument(int i) { return i == arg::phi || i == arg::theta; }

// The validity range of the arguments that the aerodynamic model clamps (req~aero-validity~1).
const f15::ValidityRange* clamped_range(int i) {
  if (i == arg::alpha) return &f15::alpha_validity;
  if (i == arg::beta) return &f15::beta_validity;
  if (i == arg::effectors + effector::stabilator) return &f15::stabilator_validity;
  if (i == arg::effectors + effector::rudder) return &f15::rudder_validity;
  return nullptr;
}

struct LoadDerivatives {
  OnboardLoads at;
  LoadJacobian force = LoadJacobian::Zero();   // N per unit argument
  LoadJacobian moment = LoadJacobian::Zero();  // N m per unit argument
};

// [impl->dsn~eq54-stage1-derivation~1]
// [impl->dsn~eq60-effectiveness-entries~1]
// Partial derivatives of the onboard loads by central differences (the public model's fits
// have no analytic derivatives). Step h = 6e-6 s_i, about eps^(1/3) times the argument's scale
// s_i (1 rad, 1 rad/s, V, 1000 m), balancing truncation h^2 f'''/6 against rounding eps f/h;
// both are below 1e-9 relative for the smooth fits. Within h of a clamping boundary the
// second-order one-sided formula on the inner side is used, so that a saturated surface keeps
// its full derivative instead of the average across the kink; beyond it the model is flat and
// the derivative zero.
LoadDerivatives load_derivatives(const OnboardModelConfig& config, const LoadArguments& z) {
  LoadDerivatives d;
  const OnboardLoads aero = aero_loads_at(config, z), thrust = thrust_loads_at(config, z);
  d.at = {aero.force_N + thrust.force_N, aero.moment_Nm + thrust.moment_Nm};
  for (int i = 0; i < arg::count; ++i) {
    if (is_attitude_argument(i)) continue;  // no load depends on it: the column stays zero
    const bool nozzle = is_nozzle_argument(i);
    const OnboardLoads& base = nozzle ? thrust : aero;
    const double scale = i == arg::airspeed ? z(arg::airspeed) : (i == arg::altitude ? 1000.0 : 1.0);
    const double h = 6e-6 * scale;
    const auto at = [&](double offset) {
      LoadArguments zi = z;
      zi(i) += offset;
      return nozzle ? thrust_loads_at(config, zi) : aero_loads_at(config, zi);
    };
    const f15::ValidityRange* range = clamped_range(i);
    const bool near_high = range && z(i) <= range->high_rad && z(i) + h > range->high_rad;
    const bool near_low = range && z(i) >= range->low_rad && z(i) - h < range->low_rad;
    if (near_high || near_low) {
      const double s = near_high ? -h : h;  // step toward the inside
      const OnboardLoads one = at(s), two = at(2.0 * s);
      d.force.col(i) = (-3.0 * base.force_N + 4.0 * one.force_N - two.force_N) / (2.0 * s);
      d.moment.col(i) = (-3.0 * base.moment_Nm + 4.0 * one.moment_Nm - two.moment_Nm) / (2.0 * s);
    } else {
      const OnboardLoads plus = at(h), minus = at(-h);
      d.force.col(i) = (plus.force_N - minus.force_N) / (2.0 * h);
      d.moment.col(i) = (plus.moment_Nm - minus.moment_Nm) / (2.0 * h);
    }
  }
  return d;
}

// Body (p, q, r) to stability (p_s, q, r_s) axes (dsn~eq50-stability-axes~1).
Eigen::Matrix3d body_to_stability(double alpha_rad) {
  const double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  Eigen::Matrix3d R;
  R << ca, 0.0, sa, 0.0, 1.0, 0.0, -sa, 0.0, ca;
  return R;
}

Eigen::Matrix3d onboard_inertia(const OnboardModelConfig& config) {
  f15::MassProperties mp = config.mass_properties;
  if (config.assumptions.zero_ixz) mp.ixz_kg_m2 = 0.0;  // assumption 2
  return aircraft::inertia_tensor(aircraft::rigid_body_inertia(mp));
}

// [impl->dsn~eq55-stage2-derivation~1]
// omega_dot = J^-1 (M - omega x J omega), rotated to stability axes, plus the alpha_dot terms of
// the rotation: p_s_dot += alpha_dot r_s, r_s_dot -= alpha_dot p_s.
Eigen::Vector3d stability_accelerations(const Eigen::Matrix3d& J, const Measurements& m, const StageStates& s,
                                        const Eigen::Vector3d& moment_Nm) {
  const Eigen::Vector3d w(m.p_rad_s, m.q_rad_s, m.r_rad_s);
  const Eigen::Vector3d omega_dot = J.inverse() * (moment_Nm - w.cross(J * w));
  return body_to_stability(m.alpha_rad) * omega_dot +
         Eigen::Vector3d(s.alpha_dot_rad_s * s.r_s_rad_s, 0.0, -s.alpha_dot_rad_s * s.p_s_rad_s);
}

// eq60's zero pattern (dsn~eq60-b-matrix-typo~1): columns aileron, stabilator, DT, rudder,
// p1, y1, p2, y2; rows p_s, q, r_s.
EffectivenessMatrix eq60_pattern() {
  EffectivenessMatrix P;
  P << 1, 0, 1, 0, 1, 0, 1, 0,  //
      0, 1, 0, 0, 1, 0, 1, 0,   //
      0, 0, 1, 1, 0, 1, 0, 1;
  return P;
}

}  // namespace

// [impl->req~eq49~1]
JointStageState joint_stage_state(const Measurements& m, const StageStates& s) {
  JointStageState x;
  x << m.alpha_rad, s.alpha_dot_rad_s, m.beta_rad, s.beta_dot_rad_s, m.phi_rad, m.theta_rad, m.airspeed_m_s,
      s.p_s_rad_s, s.q_rad_s, s.r_s_rad_s;
  return x;
}

// [impl->req~eq49~1]
// [impl->dsn~eq49-stage1-output~1]
Eigen::Matrix<double, 3, joint_stage_state_size> stage_one_output_selection() {
  Eigen::Matrix<double, 3, joint_stage_state_size> C = Eigen::Matrix<double, 3, joint_stage_state_size>::Zero();
  C(0, stage_one_state_size + 0) = 1.0;  // p_s, from x2
  C(1, 1) = 1.0;                         // alpha_dot
  C(2, 3) = 1.0;                         // beta_dot
  return C;
}

// [impl->req~eq49~1]
Eigen::Matrix3d stage_two_output_selection() { return Eigen::Matrix3d::Identity(); }

// [impl->req~eq58~1]
OnboardLoads onboard_loads(const OnboardModelConfig& config, const Measurements& m, const EffectorVector& positions) {
  require_usable(m);
  require_finite_effectors<OnboardModelError>(positions, kOnboardContext, "position");
  return loads_at(config, load_arguments(m, positions));
}

// [impl->req~eq55~1]
// [impl->dsn~eq55-stage2-derivation~1]
Eigen::Vector3d onboard_stability_accelerations(const OnboardModelConfig& config, const Measurements& m,
                                                const EffectorVector& positions) {
  const StageStates s = stage_states(m, config.gravity_m_s2);
  return stability_accelerations(onboard_inertia(config), m, s, onboard_loads(config, m, positions).moment_Nm);
}

// [impl->req~eq54~1]
// [impl->req~eq55~1]
// [impl->req~eq56~1]
// [impl->req~eq57~1]
// [impl->req~eq58~1]
// [impl->req~eq59~1]
// [impl->req~eq60~1]
// [impl->req~inv-asm~1]
// [impl->dsn~inv-asm-reading~1]
// [impl->dsn~eq54-stage1-derivation~1]
// [impl->dsn~eq56-fhat~1]
// [impl->dsn~eq56-g-matrix~1]
// [impl->dsn~eq57-control-affine~1]
// [impl->dsn~eq60-b-matrix-typo~1]
// [impl->dsn~eq60-effectiveness-entries~1]
// [impl->dsn~eq60-tvc-model~1]
OnboardEvaluation evaluate_onboard_model(const OnboardModelConfig& config, const Measurements& m,
                                         const EffectorVector& positions, const EffectorVector& rates) {
  require_finite_effectors<OnboardModelError>(positions, kOnboardContext, "position");
  require_finite_effectors<OnboardModelError>(rates, kOnboardContext, "rate");
  if (!std::isgreater(config.mass_properties.mass_kg, 0.0) || !std::isfinite(config.thrust_N)) {
    throw OnboardModelError("F-15 onboard model (dsn~eq57-control-affine~1): mass " +
                            std::to_string(config.mass_properties.mass_kg) + " kg or thrust " +
                            std::to_string(config.thrust_N) + " N is not usable");
  }
  const InversionAssumptions& as = config.assumptions;
  OnboardEvaluation out;
  const StageStates& s = out.states = stage_states(m, config.gravity_m_s2);
  const LoadDerivatives d = load_derivatives(config, load_arguments(m, positions));
  const double mass = config.mass_properties.mass_kg;
  const double V = m.airspeed_m_s;
  const double sa = std::sin(m.alpha_rad), ca = std::cos(m.alpha_rad);
  const double sb = std::sin(m.beta_rad), cb = std::cos(m.beta_rad), tb = std::tan(m.beta_rad);

  // ---- Stage 1 (eq54, eq56; dsn~eq54-stage1-derivation~1) ----
  // Acceleration a = F/m + g and its partial derivatives, with the terms each assumption drops.
  Eigen::Vector3d a = d.at.force_N / mass + gravity_body_m_s2(m.phi_rad, m.theta_rad, config.gravity_m_s2);
  if (as.no_thrust_vector_forces) {  // 3): the thrust of centred nozzles, T along body x
    const Eigen::Vector3d deflected = thrust_at(config, effectors_from_vector(positions)).force_N;
    a += (Eigen::Vector3d(config.thrust_N, 0.0, 0.0) - deflected) / mass;
  }
  LoadJacobian Ja = d.force / mass;
  {
    // Gravity's part, analytic: d/dphi and d/dtheta of g [-st, sf ct, cf ct].
    const double g = config.gravity_m_s2;
    const double sf = std::sin(m.phi_rad), cf = std::cos(m.phi_rad);
    const double st = std::sin(m.theta_rad), ct = std::cos(m.theta_rad);
    Ja.col(arg::phi) += g * Eigen::Vector3d(0.0, cf * ct, -sf * ct);
    Ja.col(arg::theta) += g * Eigen::Vector3d(-ct, -sf * st, -cf * st);
  }
  const int nozzle_first = arg::effectors + effector::nozzle_pitch_left;
  if (as.no_thrust_vector_forces) Ja.middleCols(nozzle_first, 4).setZero();  // 3)
  if (as.no_surface_forces) {                                                // 4)
    Ja.middleCols(arg::effectors, 4).setZero();                              // aileron, stabilator, DT, rudder
    Ja(1, arg::alpha) = 0.0;                                                 // Y(alpha)
    Ja(0, arg::beta) = 0.0;                                                  // X(beta), Z(beta)
    Ja(2, arg::beta) = 0.0;
    Ja.middleCols(arg::p, 3).setZero();  // rate-dependent forces (keeps eq56's printed G)
  }
  if (as.constant_airspeed) {  // 5)
    Ja.col(arg::airspeed).setZero();
    Ja.col(arg::altitude).setZero();
  }
  // Time derivatives of the arguments: z_dot = z0_dot + Zu u1. Body p_dot, r_dot from the
  // stability-axis ones: [p_dot, r_dot] = R^T ([p_s_dot, r_s_dot] + alpha_dot [-r_s, p_s]).
  LoadArguments z0_dot = LoadArguments::Zero();
  z0_dot(arg::alpha) = s.alpha_dot_rad_s;
  z0_dot(arg::beta) = s.beta_dot_rad_s;
  z0_dot(arg::airspeed) = s.airspeed_dot_m_s2;
  z0_dot(arg::altitude) = s.altitude_dot_m_s;
  z0_dot(arg::p) = ca * (-s.alpha_dot_rad_s * s.r_s_rad_s) - sa * (s.alpha_dot_rad_s * s.p_s_rad_s);
  z0_dot(arg::r) = sa * (-s.alpha_dot_rad_s * s.r_s_rad_s) + ca * (s.alpha_dot_rad_s * s.p_s_rad_s);
  z0_dot(arg::phi) = s.phi_dot_rad_s;
  z0_dot(arg::theta) = s.theta_dot_rad_s;
  z0_dot.tail<effector::count>() = rates;
  Eigen::Matrix<double, arg::count, 3> Zu = Eigen::Matrix<double, arg::count, 3>::Zero();
  Zu.row(arg::p) << ca, 0.0, -sa;
  Zu.row(arg::q) << 0.0, 1.0, 0.0;
  Zu.row(arg::r) << sa, 0.0, ca;
  const Eigen::Vector3d a_dot0 = Ja * z0_dot;
  const Eigen::Matrix3d a_dot_u = Ja * Zu;

  // Force terms alpha_dot = ... + P_alpha a / V, beta_dot = ... + P_beta a / V and the partials of
  // the projections (assumption 1: cos b = 1, sin b = 0 there).
  Eigen::RowVector3d P_alpha, P_beta, dP_alpha_da, dP_alpha_db, dP_beta_da, dP_beta_db;
  if (as.small_sideslip) {
    P_alpha << -sa, 0.0, ca;
    dP_alpha_da << -ca, 0.0, -sa;
    dP_alpha_db.setZero();
    P_beta << 0.0, 1.0, 0.0;
    dP_beta_da.setZero();
    dP_beta_db.setZero();
  } else {
    P_alpha << -sa / cb, 0.0, ca / cb;
    dP_alpha_da << -ca / cb, 0.0, -sa / cb;
    dP_alpha_db = P_alpha * tb;
    P_beta << -ca * sb, cb, -sa * sb;
    dP_beta_da << sa * sb, 0.0, -ca * sb;
    dP_beta_db << -ca * cb, -sb, -sa * cb;
  }
  const double V_dot = as.constant_airspeed ? 0.0 : s.airspeed_dot_m_s2;
  const auto force_term_rate = [&](const Eigen::RowVector3d& P, const Eigen::RowVector3d& dPa,
                                   const Eigen::RowVector3d& dPb) {
    return ((dPa * s.alpha_dot_rad_s + dPb * s.beta_dot_rad_s).dot(a) + P.dot(a_dot0)) / V - P.dot(a) * V_dot / (V * V);
  };
  StageOneDynamics& one = out.stage_one;
  one.f(0) = s.alpha_dot_rad_s;
  one.f(1) = -s.p_s_rad_s * s.beta_dot_rad_s / (cb * cb) + force_term_rate(P_alpha, dP_alpha_da, dP_alpha_db);
  one.f(2) = s.beta_dot_rad_s;
  one.f(3) = force_term_rate(P_beta, dP_beta_da, dP_beta_db);
  one.f(4) = s.phi_dot_rad_s;
  one.f(5) = s.theta_dot_rad_s;
  one.f(6) = s.airspeed_dot_m_s2;
  one.g.row(1) = Eigen::RowVector3d(-tb, 1.0, 0.0) + P_alpha * a_dot_u / V;
  one.g.row(3) = Eigen::RowVector3d(0.0, 0.0, -1.0) + P_beta * a_dot_u / V;

  // eq49 -> eq56: the joint dynamics a = [f1; 0], b = [g1; I] (x2 follows u1), F = C1 a, G = C1 b.
  Eigen::Matrix<double, joint_stage_state_size, 1> a_joint = Eigen::Matrix<double, joint_stage_state_size, 1>::Zero();
  Eigen::Matrix<double, joint_stage_state_size, 3> b_joint = Eigen::Matrix<double, joint_stage_state_size, 3>::Zero();
  a_joint.head<stage_one_state_size>() = one.f;
  b_joint.topRows<stage_one_state_size>() = one.g;
  b_joint.bottomRows<3>().setIdentity();
  const auto C1 = stage_one_output_selection();
  out.inversion.F = C1 * a_joint;
  out.inversion.G = C1 * b_joint;

  // ---- Stage 2 (eq55, eq57-eq60; dsn~eq57-control-affine~1) ----
  const Eigen::Matrix3d J = onboard_inertia(config);
  const Eigen::Matrix3d Rs = body_to_stability(m.alpha_rad);
  const Eigen::Matrix3d K = Rs * J.inverse();  // stability-axis acceleration per body moment
  Eigen::Matrix<double, 3, effector::count> B_body = d.moment.rightCols<effector::count>();
  StageTwoModel& two = out.stage_two;
  if (as.no_cross_effectiveness) {       // 6)
    B_body(2, effector::aileron) = 0.0;  // N_da
    B_body(0, effector::rudder) = 0.0;   // L_dr
    two.B = (K * B_body).cwiseProduct(eq60_pattern());
    // Cross damping in stability axes: the aerodynamic moments are linear in the rates, so
    // L_r = d p_s_dot / d r_s and N_p = d r_s_dot / d p_s are exact and L_r r_s, N_p p_s are
    // the terms removed from f9-hat and f11-hat.
    const Eigen::Matrix3d rate_damping = K * d.moment.middleCols<3>(arg::p) * Rs.transpose();
    out.cross_damping_roll_rad_s2 = rate_damping(0, 2) * s.r_s_rad_s;
    out.cross_damping_yaw_rad_s2 = rate_damping(2, 0) * s.p_s_rad_s;
  } else {
    two.B = K * B_body;
  }
  two.A = stability_accelerations(J, m, s, d.at.moment_Nm) - two.B * positions -
          Eigen::Vector3d(out.cross_damping_roll_rad_s2, 0.0, out.cross_damping_yaw_rad_s2);
  out.inversion.A = stage_two_output_selection() * two.A;
  out.inversion.B = stage_two_output_selection() * two.B;
  return out;
}

// [impl->req~eq56~1]
// [impl->req~eq58~1]
InversionModel inversion_model(const OnboardModelConfig& config, const Measurements& m, const EffectorVector& positions,
                               const EffectorVector& rates) {
  return evaluate_onboard_model(config, m, positions, rates).inversion;
}

}  // namespace andi::flightcontrol
