// The registry's items of the F-15 controller's allocation and hedging (Section V.C): eq64,
// eq65, eq68, eq70. Each calls the library's function; none computes anything itself.
#include <cmath>
#include <string>

#include "andi/flightcontrol/allocation.hpp"
#include "andi/flightcontrol/effective_control.hpp"
#include "andi/flightcontrol/hedge.hpp"
#include "andi/flightcontrol/thrust_vector_scheduling.hpp"
#include "andi/oracle/eval_items.hpp"

namespace andi::oracle::detail {
namespace {

namespace fc = flightcontrol;
namespace e = flightcontrol::effector;

// A frame's onboard values for the vectors: eq60's zero pattern and axis signs (+, -, -) of
// dsn~eq62-effector-signs~1, magnitudes in the F-15's range at the trim (rad/s^2 per rad); the
// right pitch nozzle mirrors the left one in roll and equals it in pitch, the yaw nozzles are
// equal; G_hat is eq56's with |beta| <= 20 deg.
struct EffectivenessEntry {
  Eigen::Index row, column;
  double lo, hi;
};
constexpr EffectivenessEntry kDrawnEntries[] = {{0, e::aileron, 0.1, 6.0},
                                                {0, e::differential_stabilator, -1.0, 2.0},
                                                {0, e::nozzle_pitch_left, 0.1, 1.0},
                                                {1, e::stabilator, -3.0, -0.5},
                                                {1, e::nozzle_pitch_left, -1.0, -0.1},
                                                {2, e::differential_stabilator, -1.0, 1.0},
                                                {2, e::rudder, -1.0, -0.05},
                                                {2, e::nozzle_yaw_left, -1.0, -0.1}};

fc::EffectivenessMatrix draw_effectiveness(nn::SeededUniform& draw) {
  fc::EffectivenessMatrix B = fc::EffectivenessMatrix::Zero();
  for (const auto& entry : kDrawnEntries) B(entry.row, entry.column) = draw.next(entry.lo, entry.hi);
  B(0, e::nozzle_pitch_right) = -B(0, e::nozzle_pitch_left);
  B(1, e::nozzle_pitch_right) = B(1, e::nozzle_pitch_left);
  B(2, e::nozzle_yaw_right) = B(2, e::nozzle_yaw_left);
  return B;
}

Eigen::Matrix3d stage1_gain(double beta_rad) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  G(0, 0) = 1.0;
  G(1, 0) = -std::tan(beta_rad);
  G(1, 1) = 1.0;
  G(2, 2) = -1.0;
  return G;
}

Eigen::Vector3d draw3(nn::SeededUniform& draw, double scale) {
  return {draw.next(-scale, scale), draw.next(-scale, scale), draw.next(-scale, scale)};
}

fc::ThrustVectorSchedules schedules_of(const Inputs& in) {
  const Eigen::VectorXd s = in.vector("S");
  return {s(0), s(1), s(2)};
}

// ---- eq64 ------------------------------------------------------------------------------------

// [impl->req~eval-registry~1]
EvalItem allocation_item() {
  EvalItem item;
  item.id = "eq64";
  item.title = "Allocation matrix T_a (8x3, eq62's rows) from the scheduling variables S_p, S_alpha, S_beta";
  item.spec_items = {"req~eq64~1", "req~eq63~1"};
  item.inputs = {vector("S", "3", "1", "S_p, S_alpha, S_beta", Range::closed(0.0, 1.0)),
                 vector("u_e", "3", "rad", "effective control delta_ac, delta_ec, delta_rc")};
  item.outputs = {matrix("T_a", "8", "3", "1", "eq64, rows in eq62's order"),
                  vector("u2", "8", "rad", "T_a u_e (eq63), before the nozzle priority")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const fc::AllocationMatrix T_a = fc::allocation_matrix(schedules_of(in));
    out.set_matrix("T_a", T_a);
    out.set_vector("u2", fc::allocated_effector_commands(T_a, in.vector("u_e")));
  };
  item.vectors = [](nn::SeededUniform& draw) {
    const auto in = [](Eigen::Vector3d s, Eigen::Vector3d u) {
      return nlohmann::json{{"S", json_vector(s)}, {"u_e", json_vector(u)}};
    };
    std::vector<VectorCase> out{{"no vectoring", in({0, 0, 0}, {0.1, -0.2, 0.05})},
                                {"full vectoring", in({1, 1, 1}, {0.1, -0.2, 0.05})},
                                {"zero demand", in({0.5, 0.5, 0.5}, {0, 0, 0})},
                                {"roll only", in({0.7, 0.2, 0.4}, {0.3, 0, 0})}};
    for (int k = 0; k < 18; ++k) {
      out.push_back({"random " + std::to_string(k + 1), in({draw.next(), draw.next(), draw.next()}, draw3(draw, 0.4))});
    }
    return out;
  };
  item.tolerance = arithmetic_tolerance();
  return item;
}

// ---- eq65 ------------------------------------------------------------------------------------

// [impl->req~eval-registry~1]
EvalItem scheduling_item() {
  EvalItem item;
  item.id = "eq65";
  item.title = "Thrust-vector scheduling variable S from the aerodynamic and vectoring margins of one axis";
  item.spec_items = {"req~eq65~1", "dsn~eq65-degenerate-margins~1", "req~fig6~1"};
  item.inputs = {number("L_TV", "rad/s^2", "margin available from thrust vectoring", Range::non_negative()),
                 number("L_aero", "rad/s^2", "margin available from the aerodynamic surfaces", Range::non_negative())};
  item.outputs = {number("S", "1", "scheduling variable in [0, 1]")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    out.set("S", fc::thrust_vector_schedule(in.number("L_TV"), in.number("L_aero")));
  };
  item.vectors = [](nn::SeededUniform& draw) {
    const auto in = [](double tv, double aero) { return nlohmann::json{{"L_TV", tv}, {"L_aero", aero}}; };
    std::vector<VectorCase> out{{"both zero (degenerate)", in(0, 0)},
                                {"no vectoring margin", in(0, 2)},
                                {"no aerodynamic margin", in(1, 0)},
                                {"lower junction L_TV = L_aero/2", in(1, 2)},
                                {"upper junction L_TV = L_aero", in(2, 2)},
                                {"middle branch", in(1.5, 2)},
                                {"vectoring dominant", in(5, 2)}};
    for (int k = 0; k < 16; ++k)
      out.push_back({"random " + std::to_string(k + 1), in(draw.next(0.0, 4.0), draw.next(0.0, 4.0))});
    return out;
  };
  item.tolerance = arithmetic_tolerance();
  return item;
}

// ---- eq68 ------------------------------------------------------------------------------------

// The onboard values of one frame that eq68 and eq70 both take.
std::vector<FieldSpec> onboard_frame_fields(const std::string& nu_description) {
  return {vector("nu", "3", "rad/s^2", nu_description), vector("F_hat", "3", "rad/s^2", "stage-1 drift (eq56)"),
          matrix("G_hat", "3", "3", "1", "stage-1 control matrix (eq56)"),
          vector("A_hat", "3", "rad/s^2", "stage-2 drift (eq59)"),
          matrix("B_hat", "3", "8", "rad/s^2/rad", "effectiveness (eq60)")};
}

nlohmann::json frame_json(nn::SeededUniform& draw) {
  const fc::EffectivenessMatrix B = draw_effectiveness(draw);
  return {{"nu", json_vector(draw3(draw, 5.0))},
          {"F_hat", json_vector(draw3(draw, 5.0))},
          {"G_hat", json_matrix(stage1_gain(draw.next(-0.35, 0.35)))},
          {"A_hat", json_vector(draw3(draw, 5.0))},
          {"B_hat", json_matrix(B)},
          {"S", json_vector(Eigen::Vector3d(draw.next(), draw.next(), draw.next()))}};
}

// [impl->req~eval-registry~1]
EvalItem effective_control_item() {
  EvalItem item;
  item.id = "eq68";
  item.title = "Effective control u_e = (G_hat B_hat T_a)^-1 (nu - F_hat - G_hat A_hat), with T_a from S, checked";
  item.spec_items = {"req~eq68~1", "dsn~eq68-invertibility~1"};
  item.inputs = onboard_frame_fields("pseudocontrol (p_s_dot, alpha_ddot, beta_ddot)");
  item.inputs.push_back(vector("S", "3", "1", "S_p, S_alpha, S_beta", Range::closed(0.0, 1.0)));
  item.outputs = {vector("u_e", "3", "rad", "effective control (eq51)")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const fc::AllocationMatrix T_a = fc::allocation_matrix(schedules_of(in));
    out.set_vector("u_e", fc::effective_control(in.vector("nu"), in.vector("F_hat"), in.matrix("G_hat"),
                                                in.vector("A_hat"), in.matrix("B_hat"), T_a));
  };
  item.vectors = [](nn::SeededUniform& draw) {
    std::vector<VectorCase> out;
    for (int k = 0; k < 22; ++k) out.push_back({"random frame " + std::to_string(k + 1), frame_json(draw)});
    return out;
  };
  item.tolerance = linear_algebra_tolerance();
  item.conditions = {
      "the diagonal of B_hat T_a (roll, pitch, yaw effectiveness) has the signs (+, -, -) of "
      "dsn~eq62-effector-signs~1, none zero",
      "the reciprocal condition number 1/(||M||_1 ||M^-1||_1) of M = G_hat B_hat T_a is at least 1e-3 "
      "(dsn~eq68-invertibility~1)"};
  return item;
}

// ---- eq70 ------------------------------------------------------------------------------------

// [impl->req~eval-registry~1]
EvalItem hedge_item() {
  EvalItem item;
  item.id = "eq70";
  item.title = "Hedge nu_h = nu - (F_hat + G_hat A_hat + G_hat B_hat u2_hat) at the estimated effector positions";
  item.spec_items = {"req~eq70~1", "req~eq69~1"};
  item.inputs = onboard_frame_fields("commanded pseudocontrol");
  item.inputs.push_back(vector("u2_hat", "8", "rad", "estimated effector positions (fig7a), eq62's order"));
  item.outputs = {vector("nu_hat", "3", "rad/s^2", "achieved pseudocontrol"), vector("nu_h", "3", "rad/s^2", "hedge")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const Eigen::Vector3d nu_hat = fc::achieved_pseudocontrol(
        in.vector("F_hat"), in.matrix("G_hat"), in.vector("A_hat"), in.matrix("B_hat"), in.vector("u2_hat"));
    out.set_vector("nu_hat", nu_hat);
    out.set_vector("nu_h", fc::hedge_signal(in.vector("nu"), nu_hat));
  };
  item.vectors = [](nn::SeededUniform& draw) {
    std::vector<VectorCase> out;
    for (int k = 0; k < 22; ++k) {
      nlohmann::json j = frame_json(draw);
      j.erase("S");
      j["u2_hat"] = json_vector(uniform_matrix(draw, 8, 1, 0.3));
      out.push_back({"random frame " + std::to_string(k + 1), j});
    }
    return out;
  };
  item.tolerance = arithmetic_tolerance();
  return item;
}

}  // namespace

void add_flightcontrol_items(std::vector<EvalItem>& items) {
  items.push_back(allocation_item());
  items.push_back(scheduling_item());
  items.push_back(effective_control_item());
  items.push_back(hedge_item());
}

}  // namespace andi::oracle::detail
