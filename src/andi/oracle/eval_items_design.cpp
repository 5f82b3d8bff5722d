// Registry items of Section IV and VI.A: the Lyapunov equations (eq14, eq32, eq36), the
// reference model step (eq23), the gains (eq30 with eq28, eq73), the observer step (eq33) and the
// Lyapunov weight (eq74).
#include <cmath>

#include "andi/design/control_law.hpp"
#include "andi/design/f15_channels.hpp"
#include "andi/design/observer.hpp"
#include "andi/design/reference_model.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/oracle/eval_items.hpp"

namespace andi::oracle::detail {
namespace {

FieldSpec channels_input() {
  return vector_list("channels", "m", "r_t", "SI",
                     "per channel the coefficients a_i1..a_ir of s^r + a_ir s^(r-1) + ... + a_i1 (eq25); the order "
                     "r_i is the length");
}

// The reference model of the channel polynomials (dsn~eval-item-inputs~1).
// [impl->dsn~eval-item-inputs~1]
design::ReferenceModel read_reference_model(const Inputs& in) {
  std::vector<design::ChannelModel> channels;
  for (const auto& a : in.vector_list("channels")) channels.push_back({a});
  return design::reference_model(std::move(channels));
}

// A channel list of the generators, with its total order r_t and its channel count m.
struct ChannelCase {
  std::string name;
  nlohmann::json channels;
  Eigen::Index r_t = 0;
  Eigen::Index m = 0;
};

// Channel lists for the generators: the F-15's (ref-models), single channels of each order,
// then random ones.
std::vector<ChannelCase> channel_cases(nn::SeededUniform& draw, int random_cases) {
  const design::ReferenceModel f15 = design::f15_reference_model();
  nlohmann::json f15_channels = nlohmann::json::array();
  for (const auto& c : f15.channels) f15_channels.push_back(json_vector(c.a));
  std::vector<std::pair<std::string, nlohmann::json>> out{
      {"F-15 channels (ref-models)", f15_channels},
      {"one first-order channel", nlohmann::json::array({json_vector(Eigen::VectorXd::Constant(1, 2.0))})},
      {"one second-order channel, omega_n 3, zeta 1.5",
       nlohmann::json::array({json_vector(design::ChannelModel::second_order(3.0, 1.5).a)})},
      {"lightly damped channel, zeta 0.05",
       nlohmann::json::array({json_vector(design::ChannelModel::second_order(2.0, 0.05).a)})},
      {"fourth-order channel", nlohmann::json::array({json_vector(hurwitz_channel(draw, 4, 0.5, 3.0))})}};
  for (int k = 0; k < random_cases; ++k) {
    out.emplace_back("random " + std::to_string(k + 1), random_channels(draw, uniform_size(draw, 1, 4), 3));
  }
  std::vector<ChannelCase> cases;
  for (auto& [name, channels] : out) {
    const Eigen::Index r_t = total_order(channels);
    const auto m = static_cast<Eigen::Index>(channels.size());
    cases.push_back({std::move(name), std::move(channels), r_t, m});
  }
  return cases;
}

// ---- eq14 ------------------------------------------------------------------------------------

std::vector<VectorCase> lyapunov_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  const auto add = [&out](std::string name, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
    out.push_back({std::move(name), {{"A", json_matrix(A)}, {"Q", json_matrix(Q)}}});
  };
  add("scalar: P = q / (2 |a|)", Eigen::MatrixXd::Constant(1, 1, -4.0), Eigen::MatrixXd::Constant(1, 1, 2.0));
  add("A = -I, Q = I: P = I / 2", -Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3));
  Eigen::Matrix2d lightly;
  lightly << -0.05, 1.0, -1.0, -0.05;
  add("lightly damped pair, Re = -0.05", lightly, Eigen::MatrixXd::Identity(2, 2));
  Eigen::Matrix2d jordan;
  jordan << -1.0, 10.0, 0.0, -1.0;
  add("non-normal (Jordan-like) block", jordan, Eigen::MatrixXd::Identity(2, 2));
  for (int k = 0; k < 18; ++k) {
    const Eigen::Index n = uniform_size(draw, 1, 6);
    // Hurwitz: symmetric part -(S + 0.1 I) < 0 plus a skew part (complex eigenvalues).
    const Eigen::MatrixXd K = uniform_matrix(draw, n, n, 2.0);
    const Eigen::MatrixXd A = -spd_matrix(draw, n, 2.0, 0.1) + 0.5 * (K - K.transpose());
    add("random " + std::to_string(k + 1) + ": n " + std::to_string(n), A, spd_matrix(draw, n, 1.0, 0.1));
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem lyapunov_item() {
  EvalItem item;
  item.id = "eq14";
  item.title = "Continuous Lyapunov equation A^T P + P A = -Q, A Hurwitz, Q > 0 (eq14)";
  item.spec_items = {"req~eq14~1"};
  item.inputs = {matrix("A", "n", "n", "1/s", "Hurwitz matrix"),
                 matrix("Q", "n", "n", "SI", "symmetric positive definite weight")};
  item.outputs = {matrix("P", "n", "n", "SI", "the unique symmetric positive definite solution")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    out.set_matrix("P", linalg::solve_lyapunov_positive_definite(in.matrix("A"), in.matrix("Q")));
  };
  item.vectors = lyapunov_vectors;
  item.tolerance = lyapunov_tolerance();
  item.conditions = {"A Hurwitz (every eigenvalue with negative real part)",
                     "Q symmetric (||Q - Q^T||_F <= 100 n eps ||Q||_F) and positive definite"};
  return item;
}

// ---- eq32, eq36 ------------------------------------------------------------------------------

std::vector<VectorCase> reference_lyapunov_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  for (const ChannelCase& c : channel_cases(draw, 17)) {
    out.push_back(
        {c.name + ", Q = I", {{"channels", c.channels}, {"Q", json_matrix(Eigen::MatrixXd::Identity(c.r_t, c.r_t))}}});
  }
  // Q of eq74 for the F-15's second-order channels with a roll weight of 1 (dsn~eq74-roll-channel-q~1).
  out[0].name = "F-15 channels, Q of eq74 with Q_roll = 1";
  out[0].input["Q"] = json_matrix(design::f15_lyapunov_weight(1.0));
  for (std::size_t k = 5; k < out.size(); ++k) {
    const Eigen::Index r_t = total_order(out[k].input["channels"]);
    out[k].name += ", full Q";
    out[k].input["Q"] = json_matrix(spd_matrix(draw, r_t, 1.0, 0.1));
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem reference_lyapunov_item() {
  EvalItem item;
  item.id = "eq32";
  item.title = "Reference model A_M, B_M (eq24, eq25) and P of A_M^T P + P A_M = -Q (eq32)";
  item.spec_items = {"req~eq32~1", "req~eq24~1", "req~eq25~1"};
  item.inputs = {channels_input(), matrix("Q", "r_t", "r_t", "SI", "symmetric positive definite weight")};
  item.outputs = {matrix("A_M", "r_t", "r_t", "1/s", "companion blocks (eq25)"),
                  matrix("B_M", "r_t", "m", "1/s", "a_i1 in the last row of block i (eq25)"),
                  matrix("P", "r_t", "r_t", "SI", "solution of eq32")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::ReferenceModel model = read_reference_model(in);
    out.set_matrix("A_M", model.A_M);
    out.set_matrix("B_M", model.B_M);
    out.set_matrix("P", design::reference_lyapunov_matrix(model, in.matrix("Q")));
  };
  item.vectors = reference_lyapunov_vectors;
  item.tolerance = lyapunov_tolerance();
  return item;
}

std::vector<VectorCase> observer_lyapunov_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  const double k_obs[] = {1.5, 2.0, 3.0, 5.0};
  int k = 0;
  for (const ChannelCase& c : channel_cases(draw, 17)) {
    const std::string& name = c.name;
    const nlohmann::json& channels = c.channels;
    const Eigen::Index r_t = c.r_t;
    const double kk = k_obs[k++ % 4];
    out.push_back({name + ", k_obs " + std::to_string(kk).substr(0, 3),
                   {{"channels", channels}, {"k_obs", kk}, {"Q_tilde", json_matrix(spd_matrix(draw, r_t, 1.0, 0.1))}}});
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem observer_lyapunov_item() {
  EvalItem item;
  item.id = "eq36";
  item.title = "Observer gain F, Atilde = A_M - F C (eq34) and Ptilde of eq36";
  item.spec_items = {"req~eq36~1", "req~eq34~1", "dsn~eq33-observer-gain~1"};
  item.inputs = {channels_input(),
                 number("k_obs", "1", "observer poles at k_obs times the reference poles", Range::above(1.0)),
                 matrix("Q_tilde", "r_t", "r_t", "SI", "symmetric positive definite weight")};
  item.outputs = {matrix("F", "r_t", "m", "1/s", "observer gain (dsn~eq33-observer-gain~1)"),
                  matrix("A_tilde", "r_t", "r_t", "1/s", "A_M - F C (eq34)"),
                  matrix("P_tilde", "r_t", "r_t", "SI", "solution of eq36")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::ReferenceModel model = read_reference_model(in);
    const design::ObserverDesign observer = design::observer_design(model, in.number("k_obs"));
    out.set_matrix("F", observer.F);
    out.set_matrix("A_tilde", observer.A_tilde);
    out.set_matrix("P_tilde", design::observer_lyapunov_matrix(model, observer, in.matrix("Q_tilde")));
  };
  item.vectors = observer_lyapunov_vectors;
  item.tolerance = lyapunov_tolerance();
  return item;
}

// ---- eq23, eq33: one controller frame ----------------------------------------------------------

std::vector<VectorCase> reference_step_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  int k = 0;
  for (const ChannelCase& c : channel_cases(draw, 17)) {
    const std::string& name = c.name;
    const nlohmann::json& channels = c.channels;
    const Eigen::Index r_t = c.r_t, m = c.m;
    const bool rest = k == 0;          // zero state and command: stays at rest
    const bool unhedged = k % 3 == 1;  // nu_h = 0: eq23 as printed
    out.push_back(
        {name + (rest       ? ", at rest"
                 : unhedged ? ", no hedge"
                            : ", hedged"),
         {{"channels", channels},
          {"y_M", json_vector(rest ? Eigen::VectorXd::Zero(r_t) : Eigen::VectorXd(uniform_matrix(draw, r_t, 1, 1.0)))},
          {"y_c", json_vector(rest ? Eigen::VectorXd::Zero(m) : Eigen::VectorXd(uniform_matrix(draw, m, 1, 1.0)))},
          {"nu_h",
           json_vector(rest || unhedged ? Eigen::VectorXd::Zero(m) : Eigen::VectorXd(uniform_matrix(draw, m, 1, 5.0)))},
          {"T", 0.01}}});
    ++k;
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem reference_step_item() {
  EvalItem item;
  item.id = "eq23";
  item.title = "Hedged reference model derivative and its Euler step over one frame (eq23)";
  item.spec_items = {"req~eq23~1", "dsn~eq23-hedge-input~1", "dsn~sim-setup-controller-discretization~1"};
  item.inputs = {channels_input(), vector("y_M", "r_t", "SI", "reference state, channel-major (eq20)"),
                 vector("y_c", "m", "SI", "command"), vector("nu_h", "m", "SI/s^r", "hedge signal (eq70)"),
                 number("T", "s", "controller frame", Range::positive())};
  item.outputs = {vector("y_M_dot", "r_t", "SI/s", "A_M y_M + B_M y_c - B nu_h"),
                  vector("y_M_next", "r_t", "SI", "y_M + T y_M_dot")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::ReferenceModel model = read_reference_model(in);
    const Eigen::VectorXd y_M = in.vector("y_M"), y_c = in.vector("y_c"), nu_h = in.vector("nu_h");
    out.set_vector("y_M_dot", design::reference_model_derivative(model, y_M, y_c, nu_h));
    out.set_vector("y_M_next", design::reference_model_step(model, y_M, y_c, nu_h, in.number("T")));
  };
  item.vectors = reference_step_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

std::vector<VectorCase> observer_step_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  int k = 0;
  for (const ChannelCase& c : channel_cases(draw, 17)) {
    const std::string& name = c.name;
    const nlohmann::json& channels = c.channels;
    const Eigen::Index r_t = c.r_t, m = c.m;
    const bool zero = k == 0;  // no error, no estimate: stays at zero
    const Eigen::VectorXd y_M = uniform_matrix(draw, r_t, 1, 1.0);
    const design::RelativeDegree r([&] {
      std::vector<Eigen::Index> orders;
      for (const auto& c : channels) orders.push_back(static_cast<Eigen::Index>(c.size()));
      return orders;
    }());
    // y = C y_M for the zero case (z = 0), a measured output off the reference otherwise.
    const Eigen::VectorXd y = zero ? design::apply_C(r, y_M) : Eigen::VectorXd(uniform_matrix(draw, m, 1, 1.0));
    out.push_back({name + (zero ? ", no error" : ""),
                   {{"channels", channels},
                    {"k_obs", 2.0 + k % 3},
                    {"E_hat", json_vector(zero ? Eigen::VectorXd::Zero(r_t)
                                               : Eigen::VectorXd(uniform_matrix(draw, r_t, 1, 0.5)))},
                    {"y_M", json_vector(y_M)},
                    {"y", json_vector(y)},
                    {"T", 0.01}}});
    ++k;
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem observer_step_item() {
  EvalItem item;
  item.id = "eq33";
  item.title = "Error observer: measured error, derivative and Euler step over one frame (eq33)";
  item.spec_items = {"req~eq33~1", "dsn~eq33-observer-gain~1", "dsn~eq33-innovation~1",
                     "dsn~sim-setup-controller-discretization~1"};
  item.inputs = {channels_input(),
                 number("k_obs", "1", "observer poles at k_obs times the reference poles", Range::above(1.0)),
                 vector("E_hat", "r_t", "SI", "observer state"),
                 vector("y_M", "r_t", "SI", "reference state"),
                 vector("y", "m", "SI", "measured output"),
                 number("T", "s", "controller frame", Range::positive())};
  item.outputs = {vector("z", "m", "SI", "C y_M - y (dsn~eq33-innovation~1)"),
                  vector("E_hat_dot", "r_t", "SI/s", "A_M Ehat + F (z - C Ehat)"),
                  vector("E_hat_next", "r_t", "SI", "Ehat + T Ehat_dot")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::ReferenceModel model = read_reference_model(in);
    const design::ObserverDesign observer = design::observer_design(model, in.number("k_obs"));
    const Eigen::VectorXd z = design::measured_error(model.r, in.vector("y_M"), in.vector("y"));
    const Eigen::VectorXd E_hat = in.vector("E_hat");
    out.set_vector("z", z);
    out.set_vector("E_hat_dot", design::observer_derivative(model, observer, E_hat, z));
    out.set_vector("E_hat_next", design::observer_step(model, observer, E_hat, z, in.number("T")));
  };
  item.vectors = observer_step_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

// ---- eq30 (with eq28), eq73, eq74 ----------------------------------------------------------------

std::vector<VectorCase> matching_gain_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  for (const ChannelCase& c : channel_cases(draw, 17)) out.push_back({c.name, {{"channels", c.channels}}});
  return out;
}

// [impl->req~eval-registry~1]
EvalItem matching_gains_item() {
  EvalItem item;
  item.id = "eq30";
  item.title = "Gains K_e, K_r with A - B K_e = A_M, B K_r = B_M (eq30) and their norms (eq28)";
  item.spec_items = {"req~eq30~1", "dsn~eq30-gain-solution~1", "req~eq28~1"};
  item.inputs = {channels_input()};
  item.outputs = {matrix("K_e", "m", "r_t", "SI", "error gain"), matrix("K_r", "m", "m", "SI", "command gain"),
                  number("norm_K_e", "SI", "induced 2-norm ||K_e|| (eq28)"),
                  number("norm_K_r", "SI", "induced 2-norm ||K_r|| (eq28)")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::MatchingGains gains = design::matching_gains(read_reference_model(in));
    const design::GainNormBounds norms = design::gain_norm_bounds(gains);
    out.set_matrix("K_e", gains.K_e);
    out.set_matrix("K_r", gains.K_r);
    out.set("norm_K_e", norms.norm_K_e);
    out.set("norm_K_r", norms.norm_K_r);
  };
  item.vectors = matching_gain_vectors;
  item.tolerance = linear_algebra_tolerance();
  return item;
}

std::vector<VectorCase> second_order_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out{{"the paper's omega_n 3, zeta 1.5", {{"omega_n", 3.0}, {"zeta", 1.5}}},
                              {"critically damped", {{"omega_n", 1.0}, {"zeta", 1.0}}},
                              {"lightly damped", {{"omega_n", 10.0}, {"zeta", 0.01}}},
                              {"slow", {{"omega_n", 0.05}, {"zeta", 0.7}}},
                              {"fast", {{"omega_n", 1e3}, {"zeta", 0.7}}}};
  for (int k = 0; k < 17; ++k) {
    out.push_back({"random " + std::to_string(k + 1),
                   {{"omega_n", std::pow(10.0, draw.next(-1.0, 2.0))}, {"zeta", draw.next(0.05, 3.0)}}});
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem pd_gains_item() {
  EvalItem item;
  item.id = "eq73";
  item.title = "PD gains of a second-order channel from omega_n and zeta (eq73 through eq30)";
  item.spec_items = {"req~eq73~1"};
  item.inputs = {number("omega_n", "rad/s", "natural frequency", Range::positive()),
                 number("zeta", "1", "damping ratio", Range::positive())};
  item.outputs = {number("K_P", "1/s^2", "omega_n^2"), number("K_D", "1/s", "2 zeta omega_n")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    const design::PdGains g = design::pd_gains(in.number("omega_n"), in.number("zeta"));
    out.set("K_P", g.K_P);
    out.set("K_D", g.K_D);
  };
  item.vectors = second_order_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

// [impl->req~eval-registry~1]
EvalItem lyapunov_weight_item() {
  EvalItem item;
  item.id = "eq74";
  item.title = "Lyapunov weight Q = diag(zeta omega_n^5, zeta omega_n^3) of a second-order channel (eq74)";
  item.spec_items = {"req~eq74~1", "dsn~eq74-q-value~1"};
  item.inputs = {number("omega_n", "rad/s", "natural frequency", Range::positive()),
                 number("zeta", "1", "damping ratio", Range::positive())};
  item.outputs = {matrix("Q", "2", "2", "SI", "the weight of eq32 for the channel")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    out.set_matrix("Q", design::second_order_lyapunov_weight(in.number("omega_n"), in.number("zeta")));
  };
  item.vectors = second_order_vectors;
  item.tolerance = arithmetic_tolerance();
  return item;
}

}  // namespace

void add_design_items(std::vector<EvalItem>& items) {
  items.push_back(lyapunov_item());
  items.push_back(reference_step_item());
  items.push_back(matching_gains_item());
  items.push_back(reference_lyapunov_item());
  items.push_back(observer_step_item());
  items.push_back(observer_lyapunov_item());
  items.push_back(pd_gains_item());
  items.push_back(lyapunov_weight_item());
}

}  // namespace andi::oracle::detail
