// Registry item of Section IV.D: the quantities of Theorem 1 for one network (thm1).
#include "andi/design/control_law.hpp"
#include "andi/design/observer.hpp"
#include "andi/oracle/eval_items.hpp"
#include "andi/stability/theorem1.hpp"

#include <cmath>

namespace andi::oracle::detail {
namespace {

std::optional<double> margin(const stability::Verdict& v) {
  if (v.outcome == stability::Outcome::not_evaluable) return std::nullopt;
  return v.margin;
}

std::vector<FieldSpec> bound_outputs(const std::string& prefix, const std::string& what) {
  return {nullable(number(prefix + "_lambda", "SI", "radius outside which Ldot < 0, " + what + " (eq45)")),
          nullable(number(prefix + "_beta", "SI", "lambda_max(M) lambda^2 (eqA10), " + what)),
          nullable(number(prefix + "_ultimate_bound", "SI", "chi1^-1(chi2(lambda)), " + what)),
          nullable(number(prefix + "_assumption5_margin", "SI", "R - ultimate bound (eq44), " + what)),
          nullable(number(prefix + "_beta_below_alpha_margin", "SI", "alpha - beta (eqA11), " + what))};
}

void set_bound(Outputs& out, const std::string& prefix, const stability::UltimateBound& u) {
  out.set(prefix + "_lambda", u.lambda);
  out.set(prefix + "_beta", u.beta);
  out.set(prefix + "_ultimate_bound", u.ultimate_bound);
  out.set(prefix + "_assumption5_margin", margin(u.assumption5));
  out.set(prefix + "_beta_below_alpha_margin", margin(u.beta_below_alpha));
}

void set_completion(Outputs& out, const std::string& prefix, const stability::CompletionOfSquares& c) {
  out.set(prefix + "_Lambda1_sq", c.Lambda1_sq);
  out.set(prefix + "_Lambda2_sq", c.Lambda2_sq);
  out.set(prefix + "_Lambda3_sq", c.Lambda3_sq);
  out.set(prefix + "_c0", c.c0);
}

std::vector<FieldSpec> completion_outputs(const std::string& prefix, const std::string& what) {
  return {number(prefix + "_Lambda1_sq", "SI", "Lambda_1^2 of eqA7/eq46, " + what),
          number(prefix + "_Lambda2_sq", "SI", "Lambda_2^2, " + what),
          number(prefix + "_Lambda3_sq", "SI", "Lambda_3^2, " + what),
          number(prefix + "_c0", "SI", "constant c0 of eqA7, " + what)};
}

// One design (channels, observer, network sizes, gains, constants) as the item's input.
nlohmann::json theorem_input(nn::SeededUniform& draw, const nlohmann::json& channels, double k_obs, Eigen::Index n1,
                             Eigen::Index n2, double k_em_factor, double d_m, double R) {
  const design::ReferenceModel model = reference_model_of(channels);
  const design::MatchingGains gains = design::matching_gains(model);
  const design::ObserverDesign observer = design::observer_design(model, k_obs);
  const design::IntegratorChain chain = design::integrator_chain(model.r);
  const Eigen::Index r_t = model.r.total();
  return {{"A_M", json_matrix(model.A_M)},
          {"B", json_matrix(chain.B)},
          {"K_e", json_matrix(gains.K_e)},
          {"A_tilde", json_matrix(observer.A_tilde)},
          {"Q", json_matrix(spd_matrix(draw, r_t, 1.0, 0.5))},
          {"Q_tilde", json_matrix(spd_matrix(draw, r_t, 1.0, 0.5))},
          {"Gamma_v", json_matrix(spd_matrix(draw, n1 + 1, 1.0, 0.5))},
          {"Gamma_w", json_matrix(spd_matrix(draw, n2 + 1, 1.0, 0.5))},
          {"kappa_v", draw.next(0.05, 2.0)},
          {"kappa_w", draw.next(0.05, 2.0)},
          {"gamma1", draw.next(0.01, 1.0)},
          {"gamma2", draw.next(0.0, 1.0)},
          {"alpha1", std::sqrt(static_cast<double>(n2 + 1))},
          {"alpha2", draw.next(0.0, 2.0)},
          {"d_m", d_m},
          {"k_em", k_em_factor * design::gain_norm_bounds(gains).norm_K_e},
          {"W_minus_W0_norm", draw.next(0.0, 2.0)},
          {"V_minus_V0_norm", draw.next(0.0, 2.0)},
          {"R", R}};
}

// A 1 x 1 matrix as JSON.
nlohmann::json scalar(double a) { return nlohmann::json::array({nlohmann::json::array({a})}); }

// A first-order channel where every reading of Theorem 1 gives a radius: the plant is stable
// (K_e = 0.2 below |A_M| = 2; for the paper's integrator chains, A_M = -K_e here, the printed and
// repaired forms can give none, dsn~eq46-lambda1-never-real~1), the observer fast (A_tilde = -20)
// with Q_tilde = 20, and kappa = 10, so Lambda_1^2 .. Lambda_3^2 and lambda_min(H) are positive.
// By hand: P = 1/4, Ptilde = 1/2, p_a = 1/2, Lambda_3^2 = 10 - 2 sqrt(3)/2 - 2 (0.05) (1/4).
nlohmann::json every_reading_bounded_input(double R) {
  return {{"A_M", scalar(-2.0)},
          {"B", scalar(1.0)},
          {"K_e", scalar(0.2)},
          {"A_tilde", scalar(-20.0)},
          {"Q", scalar(1.0)},
          {"Q_tilde", scalar(20.0)},
          {"Gamma_v", json_matrix(Eigen::MatrixXd::Identity(2, 2))},
          {"Gamma_w", json_matrix(Eigen::MatrixXd::Identity(3, 3))},
          {"kappa_v", 10.0},
          {"kappa_w", 10.0},
          {"gamma1", 0.05},
          {"gamma2", 0.02},
          {"alpha1", std::sqrt(3.0)},
          {"alpha2", 0.05},
          {"d_m", 0.05},
          {"k_em", 0.2},
          {"W_minus_W0_norm", 1.0},
          {"V_minus_V0_norm", 0.5},
          {"R", R}};
}

std::vector<VectorCase> theorem_vectors(nn::SeededUniform& draw) {
  std::vector<VectorCase> out;
  out.push_back(
      {"one first-order channel, no disturbance", theorem_input(draw, scalar(2.0), 2.0, 1, 2, 1.0, 0.0, 50.0)});
  out.push_back(
      {"one first-order channel, k_em above ||K_e||", theorem_input(draw, scalar(1.0), 3.0, 2, 3, 2.0, 0.1, 50.0)});
  out.push_back({"small R, no radius in any reading: Assumption 5 not evaluable",
                 theorem_input(draw, scalar(2.0), 2.0, 1, 2, 1.0, 0.5, 1e-3)});
  out.push_back(
      {"second-order channel (no radius of the printed form)",
       theorem_input(draw, nlohmann::json::array({nlohmann::json::array({9.0, 9.0})}), 2.0, 2, 3, 1.0, 0.1, 50.0)});
  for (int k = 0; k < 18; ++k) {
    const nlohmann::json channels = random_channels(draw, uniform_size(draw, 1, 3), k < 9 ? 1 : 3);
    out.push_back(
        {"random " + std::to_string(k + 1),
         theorem_input(draw, channels, draw.next(1.5, 5.0), uniform_size(draw, 1, 4), uniform_size(draw, 1, 5),
                       draw.next(1.0, 1.5), draw.next(0.0, 0.5), std::pow(10.0, draw.next(0.0, 3.0)))});
  }
  // After the seeded ones, so that adding them changed none of those (issue 20, finding 3).
  out.push_back({"stable first-order plant, fast observer, kappa 10: a radius in every reading, Assumption 5 holds",
                 every_reading_bounded_input(1000.0)});
  out.push_back({"the same with R = 5 below every reading's ultimate bound: Assumption 5 and beta < alpha fail",
                 every_reading_bounded_input(5.0)});
  return out;
}

// [impl->req~eval-registry~1]
// [impl->dsn~eval-item-inputs~1]
EvalItem theorem1_item() {
  EvalItem item;
  item.id = "thm1";
  item.title = "Theorem 1 quantities for one network: P, Ptilde, constants, class-K bounds, radii and margins";
  item.spec_items = {"req~thm1~1", "req~eq40~1", "req~eq43~1", "req~eq44~1", "req~eq45~1", "req~eq46~1"};
  item.inputs = {matrix("A_M", "r_t", "r_t", "1/s", "reference model matrix (eq23), Hurwitz"),
                 matrix("B", "r_t", "m", "1", "input matrix of eq20"),
                 matrix("K_e", "m", "r_t", "SI", "error gain (eq30)"),
                 matrix("A_tilde", "r_t", "r_t", "1/s", "observer matrix (eq34), Hurwitz"),
                 matrix("Q", "r_t", "r_t", "SI", "weight of eq32, symmetric positive definite"),
                 matrix("Q_tilde", "r_t", "r_t", "SI", "weight of eq36, symmetric positive definite"),
                 matrix("Gamma_v", "n1+1", "n1+1", "1/s", "adaptation gain of V (eq13)"),
                 matrix("Gamma_w", "n2+1", "n2+1", "1/s", "adaptation gain of W (eq13)"),
                 number("kappa_v", "1", "sigma-modification gain of V", Range::positive()),
                 number("kappa_w", "1", "sigma-modification gain of W", Range::positive()),
                 number("gamma1", "SI", "eq16 bound constant", Range::non_negative()),
                 number("gamma2", "SI", "eq16 bound constant", Range::non_negative()),
                 number("alpha1", "SI", "eq18 bound constant", Range::non_negative()),
                 number("alpha2", "SI", "eq18 bound constant", Range::non_negative()),
                 number("d_m", "SI", "disturbance bound (eq22)", Range::non_negative()),
                 number("k_em", "SI", "bound on ||K_e|| (eq28), >= ||K_e||", Range::non_negative()),
                 number("W_minus_W0_norm", "1", "||W - W0||_F of the ideal weights", Range::non_negative()),
                 number("V_minus_V0_norm", "1", "||V - V0||_F of the ideal weights", Range::non_negative()),
                 number("R", "SI", "radius of the ball B_R (eq39)", Range::positive())};
  item.outputs = {
      matrix("P", "r_t", "r_t", "SI", "eq32"),
      matrix("P_tilde", "r_t", "r_t", "SI", "eq36"),
      number("norm_K_e", "SI", "||K_e||"),
      number("b", "SI", "||P B||"),
      number("b_tilde", "SI", "||Ptilde B||"),
      number("p_a", "SI", "max(b, b_tilde)"),
      number("kappa_a", "1", "min(kappa_v, kappa_w)"),
      number("lambda_min_Q", "SI", "smallest eigenvalue of Q"),
      number("lambda_min_Q_tilde", "SI", "smallest eigenvalue of Qtilde"),
      number("K0", "SI", "kappa_w ||W - W0||_F^2 + kappa_v ||V - V0||_F^2"),
      number("c1", "SI", "chi1(s) = c1 s^2, lambda_min(M) (eq43)"),
      number("c2", "SI", "chi2(s) = c2 s^2, lambda_max(M) (eq43)"),
      number("alpha", "SI", "c1 R^2 (eq40)"),
      number("quadratic_h", "SI", "lambda_min(H) of dsn~eq45-completion-of-squares~1"),
      nullable(number("observer_error_margin", "1/s", "-max Re eig(A - F C) (dsn~eq35-observer-error-matrix~1)"))};
  for (auto specs : {completion_outputs("printed", "as printed"), completion_outputs("repaired", "repaired"),
                     bound_outputs("printed", "printed eqA7"), bound_outputs("repaired", "repaired eqA7"),
                     bound_outputs("quadratic", "quadratic form")}) {
    item.outputs.insert(item.outputs.end(), specs.begin(), specs.end());
  }
  item.evaluate = [](const Inputs& in, Outputs& out) {
    stability::Theorem1Inputs t;
    t.A_M = in.matrix("A_M");
    t.B = in.matrix("B");
    t.K_e = in.matrix("K_e");
    t.A_tilde = in.matrix("A_tilde");
    t.Q = in.matrix("Q");
    t.Q_tilde = in.matrix("Q_tilde");
    t.Gamma_v = in.matrix("Gamma_v");
    t.Gamma_w = in.matrix("Gamma_w");
    t.kappa_v = in.number("kappa_v");
    t.kappa_w = in.number("kappa_w");
    t.gamma1 = in.number("gamma1");
    t.gamma2 = in.number("gamma2");
    t.alpha1 = in.number("alpha1");
    t.alpha2 = in.number("alpha2");
    t.d_m = in.number("d_m");
    t.k_em = in.number("k_em");
    t.W_minus_W0_norm = in.number("W_minus_W0_norm");
    t.V_minus_V0_norm = in.number("V_minus_V0_norm");
    t.R = in.number("R");
    const stability::Theorem1Report r = stability::theorem1(t);
    const stability::TheoremConstants& k = r.constants;
    out.set_matrix("P", r.P);
    out.set_matrix("P_tilde", r.P_tilde);
    out.set("norm_K_e", r.norm_K_e);
    out.set("b", k.b);
    out.set("b_tilde", k.b_tilde);
    out.set("p_a", k.p_a);
    out.set("kappa_a", k.kappa_a);
    out.set("lambda_min_Q", k.lambda_min_Q);
    out.set("lambda_min_Q_tilde", k.lambda_min_Q_tilde);
    out.set("K0", k.K0);
    out.set("c1", r.chi.c1);
    out.set("c2", r.chi.c2);
    out.set("alpha", r.alpha);
    out.set("quadratic_h", r.quadratic.h);
    out.set("observer_error_margin", margin(r.observer_error_stable));
    set_completion(out, "printed", r.printed);
    set_completion(out, "repaired", r.repaired);
    set_bound(out, "printed", r.printed_bound);
    set_bound(out, "repaired", r.repaired_bound);
    set_bound(out, "quadratic", r.quadratic_bound);
  };
  item.vectors = theorem_vectors;
  item.tolerance = lyapunov_tolerance();
  return item;
}

}  // namespace

void add_stability_items(std::vector<EvalItem>& items) { items.push_back(theorem1_item()); }

}  // namespace andi::oracle::detail
