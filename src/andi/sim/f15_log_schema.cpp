#include "andi/sim/f15_log_schema.hpp"

#include <array>
#include <string>

#include "andi/aircraft/units.hpp"

namespace andi::sim {

// [impl->dsn~fig13-true-inversion-error~1]
LogSchema<F15FrameRecord> f15_log_schema() {
  using aircraft::units::deg_from_rad;
  namespace fc = flightcontrol;
  using R = F15FrameRecord;
  LogSchema<R> s;
  s.add("t_s", [](const R& r) { return r.t_s; });
  s.add("p_s_c_deg_s", [](const R& r) { return deg_from_rad(r.y_c.p_s_rad_s); });
  s.add("alpha_c_deg", [](const R& r) { return deg_from_rad(r.y_c.alpha_rad); });
  s.add("beta_c_deg", [](const R& r) { return deg_from_rad(r.y_c.beta_rad); });
  // The hedged reference state y_M = (p_M, alpha_M, alpha_M', beta_M, beta_M').
  s.add("p_M_deg_s", [](const R& r) { return deg_from_rad(r.frame.y_M(0)); });
  s.add("alpha_M_deg", [](const R& r) { return deg_from_rad(r.frame.y_M(1)); });
  s.add("beta_M_deg", [](const R& r) { return deg_from_rad(r.frame.y_M(3)); });
  s.add("p_s_deg_s", [](const R& r) { return deg_from_rad(r.truth.outputs.p_s_rad_s); });
  s.add("alpha_deg", [](const R& r) { return deg_from_rad(r.truth.outputs.alpha_rad); });
  s.add("beta_deg", [](const R& r) { return deg_from_rad(r.truth.outputs.beta_rad); });
  s.add("q_deg_s", [](const R& r) { return deg_from_rad(r.truth.outputs.q_rad_s); });
  s.add("r_s_deg_s", [](const R& r) { return deg_from_rad(r.truth.outputs.r_s_rad_s); });
  s.add("phi_deg", [](const R& r) { return deg_from_rad(r.truth.outputs.euler.phi_rad); });
  s.add("theta_deg", [](const R& r) { return deg_from_rad(r.truth.outputs.euler.theta_rad); });
  s.add("V_m_s", [](const R& r) { return r.truth.outputs.airspeed_m_s; });
  s.add("altitude_m", [](const R& r) { return r.truth.outputs.altitude_m; });
  // The truth's own terms, which the onboard model never sees: the lag state of eq47 and the
  // moments it and the Fig. 4 damping add.
  s.add("x_alpha_rad_s", [](const R& r) { return r.x(aircraft::f15::plant_index::x_alpha); });
  s.add("M_unsteady_Nm", [](const R& r) { return r.truth.aero.unsteady_pitch_moment_Nm; });
  s.add("L_damping_Nm", [](const R& r) { return r.truth.aero.damping_roll_moment_Nm; });
  s.add("N_damping_Nm", [](const R& r) { return r.truth.aero.damping_yaw_moment_Nm; });
  // Per effector (eq62 order): the command the actuators receive, then the achieved position.
  for (Eigen::Index i = 0; i < fc::effector::count; ++i) {
    s.add(std::string(fc::effector_names[static_cast<std::size_t>(i)]) + "_cmd_deg",
          [i](const R& r) { return deg_from_rad(r.frame.commands(i)); });
  }
  for (Eigen::Index i = 0; i < fc::effector::count; ++i) {
    s.add(std::string(fc::effector_names[static_cast<std::size_t>(i)]) + "_deg",
          [i](const R& r) { return deg_from_rad(fc::effector_vector(r.truth.outputs.effectors)(i)); });
  }
  // The pseudocontrols of eq27 and the hedge (eq70), the true and the seen inversion error, per channel.
  constexpr std::array<const char*, 3> channels{"p_s", "alpha", "beta"};
  const std::array<std::pair<const char*, const Eigen::Vector3d& (*)(const R&)>, 5> per_channel{{
      {"nu", [](const R& r) -> const Eigen::Vector3d& { return r.frame.nu; }},
      {"nu_ad", [](const R& r) -> const Eigen::Vector3d& { return r.frame.nu_ad; }},
      {"Delta", [](const R& r) -> const Eigen::Vector3d& { return r.Delta; }},
      {"Delta_seen", [](const R& r) -> const Eigen::Vector3d& { return r.Delta_seen; }},
      {"nu_h", [](const R& r) -> const Eigen::Vector3d& { return r.frame.nu_h; }},
  }};
  for (const auto& [signal, of] : per_channel) {
    for (Eigen::Index c = 0; c < 3; ++c) {
      s.add(std::string(signal) + "_" + channels[static_cast<std::size_t>(c)] + "_rad_s2",
            [of = of, c](const R& r) { return of(r)(c); });
    }
  }
  constexpr std::array<const char*, 5> e_tilde{"Etilde_p_s_rad_s", "Etilde_alpha_rad", "Etilde_alpha_dot_rad_s",
                                               "Etilde_beta_rad", "Etilde_beta_dot_rad_s"};
  for (Eigen::Index i = 0; i < 5; ++i) {
    s.add(e_tilde[static_cast<std::size_t>(i)], [i](const R& r) { return r.E_tilde(i); });
  }
  // The Frobenius norms of each channel's weights.
  for (std::size_t c = 0; c < 3; ++c) {
    s.add(std::string("W_norm_") + channels[c], [c](const R& r) { return r.frame.W_norm[c]; });
  }
  for (std::size_t c = 0; c < 3; ++c) {
    s.add(std::string("V_norm_") + channels[c], [c](const R& r) { return r.frame.V_norm[c]; });
  }
  s.add("S_p", [](const R& r) { return r.frame.schedules.roll; });
  s.add("S_alpha", [](const R& r) { return r.frame.schedules.pitch; });
  s.add("S_beta", [](const R& r) { return r.frame.schedules.yaw; });
  s.add("aero_excursions", [](const R& r) { return static_cast<double>(r.aero_excursions); });
  // 1 when a position, rate or disc limit of the actuator estimator acts on the effector this frame.
  for (std::size_t i = 0; i < fc::effector_names.size(); ++i) {
    s.add(std::string(fc::effector_names[i]) + "_limited", [i](const R& r) { return r.frame.limited[i] ? 1.0 : 0.0; });
  }
  return s;
}

}  // namespace andi::sim
