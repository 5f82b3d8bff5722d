// Registry items of Section III: the SHL network output (eq10-eq12) and the weight laws (eq13).
#include <limits>
#include <sstream>

#include "andi/linalg/spectra.hpp"
#include "andi/nn/weight_laws.hpp"
#include "andi/oracle/eval_items.hpp"

namespace andi::oracle::detail {
namespace {

std::vector<FieldSpec> network_inputs() {
  return {matrix("V", "n1+1", "n2", "1", "input-layer weights; row 0 multiplies the bias input mu_0 (eq10)"),
          matrix("W", "n2+1", "n3", "1", "output-layer weights; row 0 multiplies the bias unit of eq11"),
          vector("a", "n2", "1", "activation potentials a_j of eq12", Range::positive()),
          vector("mu", "n1+1", "SI", "NN input, mu_0 = 1 the bias input (nn-inputs)")};
}

nn::ShlWeights read_weights(const Inputs& in, const char* V, const char* W) { return {in.matrix(V), in.matrix(W)}; }

// mu_0 is the bias input of eq10: 1, as the schema says (issue 20: stated, not enforced).
const char* const kBiasCondition = "mu[0] = 1: the bias input of eq10";
void require_bias_input(const Inputs& in) {
  const double mu0 = in.vector("mu")(0);
  if (mu0 != 1.0) {
    std::ostringstream os;
    os.precision(17);
    os << "has mu[0] = " << mu0 << ": mu[0] is the bias input of eq10 and must be 1";
    in.refuse("mu", os.str());
  }
}

// P of eq13 is the solution of eq32: symmetric (to rounding, the allowance of eq14's Q) and
// positive definite, as Gamma_v and Gamma_w are checked by nn::validate.
const char* const kPCondition =
    "P symmetric (||P - P^T||_F <= 100 n eps ||P||_F) and positive definite: the solution of eq32";
void require_spd(const Inputs& in, const std::string& name) {
  const Eigen::MatrixXd P = in.matrix(name);
  const double asymmetry = (P - P.transpose()).norm();
  const double threshold = 100.0 * static_cast<double>(P.rows()) * std::numeric_limits<double>::epsilon() * P.norm();
  std::ostringstream os;
  os.precision(3);
  if (asymmetry > threshold) {
    os << "is not symmetric: ||" << name << " - " << name << "^T||_F = " << asymmetry
       << " exceeds the rounding allowance 100 n eps ||" << name << "||_F = " << threshold;
    in.refuse(name, os.str());
  }
  const double lambda_min = linalg::symmetric_eigenvalues(0.5 * (P + P.transpose()))(0);
  if (lambda_min <= 0.0) {
    os << "is not positive definite: its smallest eigenvalue is " << lambda_min;
    in.refuse(name, os.str());
  }
}

struct RandomNetwork {
  nlohmann::json V, W, a, mu;
};
RandomNetwork random_network(nn::SeededUniform& draw, Eigen::Index n1, Eigen::Index n2, Eigen::Index n3, double v_scale,
                             double mu_scale) {
  Eigen::VectorXd mu = uniform_matrix(draw, n1 + 1, 1, mu_scale);
  mu(0) = 1.0;
  Eigen::VectorXd a(n2);
  for (Eigen::Index j = 0; j < n2; ++j) a(j) = draw.next(0.1, 0.5);  // act-potentials' range
  return {json_matrix(uniform_matrix(draw, n1 + 1, n2, v_scale)), json_matrix(uniform_matrix(draw, n2 + 1, n3, 1.0)),
          json_vector(a), json_vector(mu)};
}

std::vector<VectorCase> network_output_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  const auto add = [&out](std::string name, const RandomNetwork& n) {
    out.push_back({std::move(name), {{"V", n.V}, {"W", n.W}, {"a", n.a}, {"mu", n.mu}}});
  };
  RandomNetwork zero = random_network(draw, 2, 3, 2, 1.0, 1.0);
  zero.V = json_matrix(Eigen::MatrixXd::Zero(3, 3));
  zero.W = json_matrix(Eigen::MatrixXd::Zero(4, 2));
  add("zero weights: nu_ad = 0, sigma = 1/2", zero);
  RandomNetwork zero_input = random_network(draw, 2, 3, 2, 1.0, 1.0);
  zero_input.mu = json_vector(Eigen::Vector3d(1.0, 0.0, 0.0));
  add("zero input (bias only)", zero_input);
  RandomNetwork saturated = random_network(draw, 2, 4, 1, 1.0, 1.0);
  saturated.V = json_matrix(Eigen::MatrixXd::Constant(3, 4, 200.0));
  saturated.mu = json_vector(Eigen::Vector3d(1.0, 2.0, -1.0));
  add("saturated high: sigma -> 1, slope -> 0", saturated);
  saturated.mu = json_vector(Eigen::Vector3d(1.0, -3.0, -1.0));
  add("saturated low: sigma -> 0, slope -> 0", saturated);
  add("one input, one neuron, one output", random_network(draw, 1, 1, 1, 1.0, 1.0));
  for (int k = 0; k < 19; ++k) {
    const Eigen::Index n1 = uniform_size(draw, 1, 5), n2 = uniform_size(draw, 1, 6), n3 = uniform_size(draw, 1, 3);
    add("random " + std::to_string(k + 1) + ": n1 " + std::to_string(n1) + ", n2 " + std::to_string(n2) + ", n3 " +
            std::to_string(n3),
        random_network(draw, n1, n2, n3, k < 10 ? 1.0 : 10.0, k < 10 ? 1.0 : 5.0));
  }
  return out;
}

// [impl->req~eval-registry~1]
EvalItem network_output_item() {
  EvalItem item;
  item.id = "eq10";
  item.title = "SHL network output with the hidden layer (eq10, eq11, eq12)";
  item.spec_items = {"req~eq10~1", "req~eq11~1", "req~eq12~1"};
  item.inputs = network_inputs();
  item.outputs = {vector("nu_ad", "n3", "SI", "NN output W^T sigmabar(V^T mu) (eq10)"),
                  vector("z", "n2", "1", "hidden-layer input V^T mu"),
                  vector("sigma_bar", "n2+1", "1", "hidden-layer output with the bias unit first (eq11)"),
                  matrix("sigma_prime", "n2+1", "n2", "1", "d sigmabar / dz, zero first row (eq12's slopes)")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    require_bias_input(in);
    nn::ShlNetwork network{in.vector("a"), read_weights(in, "V", "W")};
    nn::validate(network);
    const nn::NetworkEvaluation e = nn::evaluate(network, in.vector("mu"));
    out.set_vector("nu_ad", e.nu_ad);
    out.set_vector("z", e.hidden.z);
    out.set_vector("sigma_bar", e.hidden.sigma_bar);
    out.set_matrix("sigma_prime", e.hidden.sigma_prime);
  };
  item.vectors = network_output_vectors;
  item.tolerance = arithmetic_tolerance();
  item.conditions = {kBiasCondition};
  return item;
}

std::vector<VectorCase> weight_rate_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  const auto add = [&out, &draw](std::string name, Eigen::Index n1, Eigen::Index n2, Eigen::Index m, double e_scale,
                                 bool at_targets, double kappa) {
    const RandomNetwork n = random_network(draw, n1, n2, m, 1.0, 2.0);
    // The error state of m second-order channels, r_t = 2 m, with B of eq20.
    const Eigen::Index r_t = 2 * m;
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(r_t, m);
    for (Eigen::Index i = 0; i < m; ++i) B(2 * i + 1, i) = 1.0;
    nlohmann::json V0 = at_targets ? n.V : json_matrix(uniform_matrix(draw, n1 + 1, n2, 0.5));
    nlohmann::json W0 = at_targets ? n.W : json_matrix(Eigen::MatrixXd::Zero(n2 + 1, m));
    out.push_back({std::move(name),
                   {{"V", n.V},
                    {"W", n.W},
                    {"a", n.a},
                    {"mu", n.mu},
                    {"V0", V0},
                    {"W0", W0},
                    {"E_hat", json_vector(uniform_matrix(draw, r_t, 1, e_scale))},
                    {"P", json_matrix(spd_matrix(draw, r_t, 2.0, 0.5))},
                    {"B", json_matrix(B)},
                    {"Gamma_v", json_matrix(spd_matrix(draw, n1 + 1, 1.0, 0.5))},
                    {"Gamma_w", json_matrix(spd_matrix(draw, n2 + 1, 1.0, 0.5))},
                    {"kappa_v", kappa},
                    {"kappa_w", 2.0 * kappa},
                    {"T", 0.01}}});
  };
  add("zero observer state at the targets: zero rates", 2, 3, 1, 0.0, true, 0.1);
  add("zero observer state: sigma-modification only", 2, 3, 1, 0.0, false, 0.1);
  add("at the targets: training signal only", 3, 4, 2, 1.0, true, 0.1);
  add("small sigma-modification", 2, 5, 1, 1.0, false, 1e-6);
  add("large observer error", 1, 2, 1, 100.0, false, 0.5);
  for (int k = 0; k < 17; ++k) {
    const Eigen::Index n1 = uniform_size(draw, 1, 5), n2 = uniform_size(draw, 1, 6), m = uniform_size(draw, 1, 3);
    add("random " + std::to_string(k + 1) + ": n1 " + std::to_string(n1) + ", n2 " + std::to_string(n2) + ", n3 " +
            std::to_string(m),
        n1, n2, m, 1.0, false, draw.next(0.01, 2.0));
  }
  return out;
}

// [impl->req~eval-registry~1]
// [impl->dsn~eval-item-inputs~1]
EvalItem weight_rates_item() {
  EvalItem item;
  item.id = "eq13";
  item.title = "NN weight rates with sigma-modification and the frame's Euler step (eq13)";
  item.spec_items = {"req~eq13~1", "dsn~eq13-observer-error~1", "dsn~eq13-discrete-update~1"};
  item.inputs = network_inputs();
  item.inputs.push_back(matrix("V0", "n1+1", "n2", "1", "target of the sigma-modification for V"));
  item.inputs.push_back(matrix("W0", "n2+1", "n3", "1", "target of the sigma-modification for W"));
  // P and B before E_hat: the size r_t is bound by the matrices, so that an E_hat of another
  // length is the field named (issue 20: a too long E_hat bound r_t and P was blamed).
  item.inputs.push_back(matrix("P", "r_t", "r_t", "SI", "solution of eq32, symmetric positive definite"));
  item.inputs.push_back(matrix("B", "r_t", "n3", "1", "input matrix of eq20"));
  item.inputs.push_back(vector("E_hat", "r_t", "SI", "observer state Ehat (eq33)"));
  item.inputs.push_back(matrix("Gamma_v", "n1+1", "n1+1", "1/s", "adaptation gain of V, symmetric positive definite"));
  item.inputs.push_back(matrix("Gamma_w", "n2+1", "n2+1", "1/s", "adaptation gain of W, symmetric positive definite"));
  item.inputs.push_back(number("kappa_v", "1", "sigma-modification gain of V", Range::positive()));
  item.inputs.push_back(number("kappa_w", "1", "sigma-modification gain of W", Range::positive()));
  item.inputs.push_back(number("T", "s", "controller frame of the Euler step", Range::positive()));
  item.outputs = {vector("r", "n3", "SI", "training signal Ehat^T P B"),
                  vector("nu_ad", "n3", "SI", "NN output at the current weights (eq10)"),
                  matrix("V_dot", "n1+1", "n2", "1/s", "rate of V (eq13)"),
                  matrix("W_dot", "n2+1", "n3", "1/s", "rate of W (eq13)"),
                  matrix("V_next", "n1+1", "n2", "1", "V + T V_dot"),
                  matrix("W_next", "n2+1", "n3", "1", "W + T W_dot")};
  item.evaluate = [](const Inputs& in, Outputs& out) {
    require_bias_input(in);
    require_spd(in, "P");
    const nn::ShlWeights current = read_weights(in, "V", "W");
    const nn::ShlWeights initial = read_weights(in, "V0", "W0");
    nn::ShlNetwork network{in.vector("a"), current};
    nn::validate(network);
    const nn::AdaptationGains gains{in.matrix("Gamma_v"), in.matrix("Gamma_w"), in.number("kappa_v"),
                                    in.number("kappa_w")};
    nn::validate(gains, current);
    const Eigen::VectorXd mu = in.vector("mu");
    const nn::NetworkEvaluation at = nn::evaluate(network, mu);
    const Eigen::RowVectorXd r = nn::training_signal(in.vector("E_hat"), in.matrix("P"), in.matrix("B"));
    const nn::WeightRates rates = nn::weight_rates(mu, at, r, current, initial, gains);
    const nn::ShlWeights next = nn::euler_step(current, rates, in.number("T"));
    out.set_vector("r", r.transpose());
    out.set_vector("nu_ad", at.nu_ad);
    out.set_matrix("V_dot", rates.V_dot);
    out.set_matrix("W_dot", rates.W_dot);
    out.set_matrix("V_next", next.V);
    out.set_matrix("W_next", next.W);
  };
  item.vectors = weight_rate_vectors;
  item.tolerance = arithmetic_tolerance();
  item.conditions = {kBiasCondition, kPCondition, "Gamma_v, Gamma_w symmetric positive definite (nn::validate)"};
  return item;
}

}  // namespace

void add_network_items(std::vector<EvalItem>& items) {
  items.push_back(network_output_item());
  items.push_back(weight_rates_item());
}

}  // namespace andi::oracle::detail
