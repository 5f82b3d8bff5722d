// The registry's items against closed forms and identities that do not go through the item's
// own library call (req~eval-registry~1).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>

#include "andi/aircraft/f15_geometry.hpp"
#include "andi/oracle/eval_registry.hpp"

namespace {

nlohmann::json eval(const std::string& item, const nlohmann::json& input) {
  return andi::oracle::evaluate(andi::oracle::find_item(item), input);
}

Eigen::MatrixXd to_matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd M(rows.size(), rows[0].size());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = rows[i][j].get<double>();
  }
  return M;
}

Eigen::VectorXd json_vector(const nlohmann::json& v) {
  Eigen::VectorXd x(v.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = v[i].get<double>();
  return x;
}

// The channels of ref-models: roll tau = 0.3 s, pitch and directional omega_n 3, zeta 1.5.
const nlohmann::json kF15Channels = nlohmann::json::parse("[[3.3333333333333335], [9.0, 9.0], [9.0, 9.0]]");

}  // namespace

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq10 with zero weights gives sigma = 1/2 and nu_ad = 0", "[oracle][eval]") {
  const auto out = eval(
      "eq10", {{"V", {{0.0, 0.0}, {0.0, 0.0}}}, {"W", {{0.0}, {0.0}, {0.0}}}, {"a", {0.2, 0.4}}, {"mu", {1.0, 3.0}}});
  CHECK(out["nu_ad"][0].get<double>() == 0.0);
  CHECK(json_vector(out["sigma_bar"]) == Eigen::Vector3d(1.0, 0.5, 0.5));
  // The slope a sigma (1 - sigma) = a / 4 at z = 0, a zero first row for the bias unit.
  CHECK(to_matrix(out["sigma_prime"]) == (Eigen::MatrixXd(3, 2) << 0, 0, 0.05, 0, 0, 0.1).finished());
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq13 rates vanish at the targets with a zero observer state, and the step is W + T W_dot",
          "[oracle][eval]") {
  nlohmann::json in{{"V", {{0.1, 0.2}, {0.3, 0.4}}},
                    {"W", {{1.0}, {2.0}, {3.0}}},
                    {"a", {0.2, 0.3}},
                    {"mu", {1.0, 0.5}},
                    {"E_hat", {0.0, 0.0}},
                    {"P", {{2.0, 0.5}, {0.5, 1.0}}},
                    {"B", {{0.0}, {1.0}}},
                    {"Gamma_v", {{1.0, 0.0}, {0.0, 1.0}}},
                    {"Gamma_w", {{2.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, 2.0}}},
                    {"kappa_v", 0.1},
                    {"kappa_w", 0.2},
                    {"T", 0.01}};
  in["V0"] = in["V"];
  in["W0"] = in["W"];
  auto out = eval("eq13", in);
  CHECK(to_matrix(out["V_dot"]).norm() == 0.0);
  CHECK(to_matrix(out["W_dot"]).norm() == 0.0);
  // With E_hat = (1, 2): r = E_hat^T P B = (1 * 0.5 + 2 * 1) = 2.5.
  in["E_hat"] = {1.0, 2.0};
  out = eval("eq13", in);
  CHECK(out["r"][0].get<double>() == Approx(2.5).epsilon(1e-15));
  const Eigen::MatrixXd W_next = to_matrix(out["W_next"]);
  CHECK((W_next - (to_matrix(in["W"]) + 0.01 * to_matrix(out["W_dot"]))).norm() == 0.0);
  CHECK(to_matrix(out["W_dot"]).norm() > 0.0);
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq14's scalar case and the residual of a full one", "[oracle][eval]") {
  CHECK(eval("eq14", {{"A", {{-4.0}}}, {"Q", {{2.0}}}})["P"][0][0].get<double>() == Approx(0.25).epsilon(1e-15));
  const Eigen::MatrixXd A = (Eigen::MatrixXd(2, 2) << -1.0, 10.0, 0.0, -2.0).finished();
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd P =
      to_matrix(eval("eq14", {{"A", {{-1.0, 10.0}, {0.0, -2.0}}}, {"Q", {{1.0, 0.0}, {0.0, 1.0}}}})["P"]);
  CHECK((A.transpose() * P + P * A + Q).norm() < 1e-12 * P.norm());
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq30's K_e closes A - B K_e = A_M with eq32's A_M", "[oracle][eval]") {
  const auto gains = eval("eq30", {{"channels", kF15Channels}});
  const auto lyap =
      eval("eq32", {{"channels", kF15Channels},
                    {"Q", nlohmann::json::parse("[[1,0,0,0,0],[0,1,0,0,0],[0,0,1,0,0],[0,0,0,1,0],[0,0,0,0,1]]")}});
  // The integrator chains of r = (1, 2, 2) (eq20, eq21).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5), B = Eigen::MatrixXd::Zero(5, 3);
  A(1, 2) = A(3, 4) = 1.0;
  B(0, 0) = B(2, 1) = B(4, 2) = 1.0;
  CHECK((A - B * to_matrix(gains["K_e"]) - to_matrix(lyap["A_M"])).norm() == 0.0);
  CHECK((B * to_matrix(gains["K_r"]) - to_matrix(lyap["B_M"])).norm() == 0.0);
  // eq73 through eq30: the pitch block is [K_P K_D] = [omega_n^2, 2 zeta omega_n].
  const auto pd = eval("eq73", {{"omega_n", 3.0}, {"zeta", 1.5}});
  CHECK(pd["K_P"].get<double>() == 9.0);
  CHECK(pd["K_D"].get<double>() == 9.0);
  CHECK(to_matrix(gains["K_e"])(1, 1) == 9.0);
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq74 gives 364.5 and 40.5 for the paper's channel", "[oracle][eval]") {
  const Eigen::MatrixXd Q = to_matrix(eval("eq74", {{"omega_n", 3.0}, {"zeta", 1.5}})["Q"]);
  CHECK(Q(0, 0) == Approx(364.5).epsilon(1e-15));
  CHECK(Q(1, 1) == Approx(40.5).epsilon(1e-15));
  CHECK(Q(0, 1) == 0.0);
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq23 and eq33 step as state + T rate, z = C y_M - y", "[oracle][eval]") {
  const auto ref = eval("eq23", {{"channels", kF15Channels},
                                 {"y_M", {0.1, 0.2, 0.3, -0.1, 0.0}},
                                 {"y_c", {1.0, 0.5, 0.0}},
                                 {"nu_h", {0.0, 0.0, 0.0}},
                                 {"T", 0.01}});
  const Eigen::VectorXd y_M(Eigen::Vector<double, 5>(0.1, 0.2, 0.3, -0.1, 0.0));
  CHECK((json_vector(ref["y_M_next"]) - (y_M + 0.01 * json_vector(ref["y_M_dot"]))).norm() == 0.0);
  // Roll channel of eq25: y_dot = a (y_c - y) = (1 / 0.3) (1 - 0.1).
  CHECK(ref["y_M_dot"][0].get<double>() == Approx(0.9 / 0.3).epsilon(1e-15));
  const auto obs = eval("eq33", {{"channels", kF15Channels},
                                 {"k_obs", 2.0},
                                 {"E_hat", {0.0, 0.0, 0.0, 0.0, 0.0}},
                                 {"y_M", {0.1, 0.2, 0.3, -0.1, 0.0}},
                                 {"y", {0.0, 0.2, 0.0}},
                                 {"T", 0.01}});
  CHECK(json_vector(obs["z"]) == Eigen::Vector3d(0.1, 0.0, -0.1));
  CHECK((json_vector(obs["E_hat_next"]) - 0.01 * json_vector(obs["E_hat_dot"])).norm() == 0.0);
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: thm1's P is eq32's for the same A_M and Q", "[oracle][eval]") {
  const auto lyap = eval("eq32", {{"channels", {{2.0}}}, {"Q", {{3.0}}}});
  const auto obs = eval("eq36", {{"channels", {{2.0}}}, {"k_obs", 2.0}, {"Q_tilde", {{1.0}}}});
  nlohmann::json in{{"A_M", lyap["A_M"]},
                    {"B", {{1.0}}},
                    {"K_e", {{2.0}}},
                    {"A_tilde", obs["A_tilde"]},
                    {"Q", {{3.0}}},
                    {"Q_tilde", {{1.0}}},
                    {"Gamma_v", {{1.0, 0.0}, {0.0, 1.0}}},
                    {"Gamma_w", {{1.0, 0.0}, {0.0, 1.0}}},
                    {"kappa_v", 0.5},
                    {"kappa_w", 0.5},
                    {"gamma1", 0.1},
                    {"gamma2", 0.1},
                    {"alpha1", 1.0},
                    {"alpha2", 0.1},
                    {"d_m", 0.0},
                    {"k_em", 2.0},
                    {"W_minus_W0_norm", 1.0},
                    {"V_minus_V0_norm", 1.0},
                    {"R", 100.0}};
  const auto out = eval("thm1", in);
  // A_M = -2, Q = 3: P = 3 / 4.
  CHECK(out["P"][0][0].get<double>() == Approx(0.75).epsilon(1e-15));
  CHECK(out["P"] == lyap["P"]);
  CHECK(out["K0"].get<double>() == Approx(1.0).epsilon(1e-15));  // 0.5 * 1 + 0.5 * 1
  // alpha = c1 R^2 (eq40).
  CHECK(out["alpha"].get<double>() == Approx(out["c1"].get<double>() * 1e4).epsilon(1e-14));
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: the sea-level atmosphere and the nozzle disc", "[oracle][eval]") {
  const auto sl = eval("atmosphere", {{"geometric_altitude_m", 0.0}});
  CHECK(sl["temperature_K"].get<double>() == Approx(288.15).epsilon(1e-12));
  CHECK(sl["pressure_Pa"].get<double>() == Approx(101325.0).epsilon(1e-12));
  CHECK(sl["density_kg_m3"].get<double>() == Approx(1.225).epsilon(1e-4));
  const auto n = eval("fig3", {{"pitch_rad", 0.3}, {"yaw_rad", 0.5}, {"radius_rad", 0.5}});
  CHECK(n["pitch_rad"].get<double>() == 0.3);
  CHECK(n["yaw_rad"].get<double>() == Approx(0.4).epsilon(1e-15));  // sqrt(0.25 - 0.09)
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: aero-buildup's loads are qbar S times its coefficients, clamping flagged", "[oracle][eval]") {
  const nlohmann::json in{
      {"alpha_rad", 1.4},   {"beta_rad", 0.0},       {"stabilator_rad", 0.0}, {"differential_tail_rad", 0.0},
      {"aileron_rad", 0.0}, {"rudder_rad", 0.0},     {"p_rad_s", 0.0},        {"q_rad_s", 0.0},
      {"r_rad_s", 0.0},     {"airspeed_m_s", 100.0}, {"density_kg_m3", 1.0},  {"dx_m", 0.0},
      {"dz_m", 0.0}};
  const auto out = eval("aero-buildup", in);
  CHECK(out["alpha_clamped"] == true);  // 1.4 rad = 80 deg > 60 deg
  CHECK(out["beta_clamped"] == false);
  CHECK(out["dynamic_pressure_Pa"].get<double>() == 5000.0);
  const double qS = 5000.0 * andi::aircraft::f15::wing_area_m2;
  CHECK(out["force_N"][0].get<double>() == Approx(qS * out["CX"].get<double>()).epsilon(1e-14));
  CHECK(out["force_N"][2].get<double>() == Approx(qS * out["CZ"].get<double>()).epsilon(1e-14));
}

// [utest->req~eval-registry~1]
TEST_CASE("eval items: eq64, eq65, eq68 and eq70 of the F-15 controller against closed forms", "[oracle][eval]") {
  // eq64: the nozzle rows of T_a and eq63's product.
  const auto ta = eval("eq64", {{"S", {0.25, 0.5, 1.0}}, {"u_e", {0.1, -0.2, 0.05}}});
  const Eigen::MatrixXd T_a = to_matrix(ta["T_a"]);
  CHECK(T_a(2, 0) == 0.5);    // delta_DT = 0.5 delta_ac
  CHECK(T_a(4, 0) == 0.25);   // delta_p1: + S_p delta_ac
  CHECK(T_a(6, 0) == -0.25);  // delta_p2: - S_p delta_ac
  CHECK(T_a(4, 1) == 0.5);    // S_alpha delta_ec on both pitch nozzles
  CHECK(T_a(7, 2) == 1.0);    // S_beta delta_rc on the right yaw nozzle
  CHECK(json_vector(ta["u2"])(4) == Approx(0.25 * 0.1 + 0.5 * -0.2).epsilon(1e-15));
  // eq65: the junctions and the middle branch 2 - L_aero / L_TV.
  CHECK(eval("eq65", {{"L_TV", 1.0}, {"L_aero", 2.0}})["S"].get<double>() == 0.0);
  CHECK(eval("eq65", {{"L_TV", 2.0}, {"L_aero", 2.0}})["S"].get<double>() == 1.0);
  CHECK(eval("eq65", {{"L_TV", 1.6}, {"L_aero", 2.0}})["S"].get<double>() == Approx(2.0 - 2.0 / 1.6).epsilon(1e-15));
  // eq68 then eq70: the u_e of eq68 delivered exactly (u2_hat = T_a u_e) gives a zero hedge.
  const nlohmann::json B = {{2.0, 0.0, 0.5, 0.0, 0.3, 0.0, -0.3, 0.0},
                            {0.0, -1.5, 0.0, 0.0, -0.4, 0.0, -0.4, 0.0},
                            {0.0, 0.0, 0.2, -0.6, 0.0, -0.3, 0.0, -0.3}};
  const nlohmann::json G = {{1.0, 0.0, 0.0}, {-0.1, 1.0, 0.0}, {0.0, 0.0, -1.0}};
  const nlohmann::json frame = {
      {"nu", {0.5, -1.0, 0.2}}, {"F_hat", {0.0, 0.3, -0.1}}, {"G_hat", G}, {"A_hat", {0.1, 0.2, 0.0}}, {"B_hat", B},
      {"S", {0.25, 0.5, 1.0}}};
  const Eigen::VectorXd u_e = json_vector(eval("eq68", frame)["u_e"]);
  const Eigen::VectorXd u2 = T_a * u_e;
  nlohmann::json hedge_in = frame;
  hedge_in.erase("S");
  hedge_in["u2_hat"] = std::vector<double>(u2.data(), u2.data() + u2.size());
  const auto h = eval("eq70", hedge_in);
  CHECK(json_vector(h["nu_h"]).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK((json_vector(h["nu_hat"]) - json_vector(frame["nu"])).cwiseAbs().maxCoeff() <= 1e-14);
}
