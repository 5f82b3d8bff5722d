#include "andi/sim/bounds_case.hpp"

#include <cmath>
#include <sstream>

#include "andi/nn/approximation_error.hpp"
#include "andi/sim/scenarios.hpp"
#include "andi/stability/theorem1.hpp"
#include "andi/stability/worst_case.hpp"

namespace andi::sim {
namespace {

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

std::string fmt(const std::optional<double>& v) { return v ? fmt(*v) : std::string("none"); }

// An Ipopt value for the Markdown report: the number, or "not converged (<status>)".
std::string fmt_ipopt(const stability::MultiStart& search, double value) {
  const std::optional<double> v = converged_value(search, value);
  return v ? fmt(*v) : "not converged (" + search.best.status_name + ")";
}

// The same for the JSON report: the value (null when no start converged) and the status.
nlohmann::json ipopt_json(const stability::MultiStart& search, double value, double closed_form) {
  return {{"ipopt", optional_json(converged_value(search, value))},
          {"closed_form", closed_form},
          {"status", search.best.status_name},
          {"converged_starts", search.converged}};
}

}  // namespace

// [impl->req~robust-ipopt-status~1]
std::optional<double> converged_value(const stability::MultiStart& search, double value) {
  if (search.converged == 0) return std::nullopt;
  return value;
}

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-case-constants~1]
BoundsReport bounds_report(const BoundsOptions& options) {
  WingRockRunOptions run_options = scenario(options.scenario).options;
  if (run_options.uncertainty != WingRockUncertainty::exact_shl || !run_options.adaptation) {
    throw Error("bounds (req~bounds-report~1): case '" + options.scenario +
                "' has no known ideal weights; use an adaptive exact-SHL case (wingrock-exact-shl)");
  }
  // Fly the case, keeping the design and the error norms after the transient.
  std::optional<LinearDesign> design;
  std::optional<AdaptiveElement> adaptive;
  std::optional<nn::ShlWeights> ideal;
  double sup_E = 0.0, sup_Et = 0.0, sup_Z = 0.0, sup_L = 0.0;
  const double settle = run_options.duration_s / 2;
  run_options.on_frame = [&](const WingRockFrame& f) {
    if (!design) {
      design = *f.design;
      adaptive = *f.adaptive;
      ideal = *f.ideal;
    }
    if (f.t < settle) return;
    sup_E = std::max(sup_E, f.E.norm());
    sup_Et = std::max(sup_Et, (f.E - f.E_hat).norm());
    sup_Z = std::max(sup_Z, nn::weight_error_norm(ideal->W - f.weights.W, ideal->V - f.weights.V));
  };
  const WingRockRun run = run_wing_rock(run_options);
  sup_L = run.summary.max_lyapunov_late;

  // The constants (dsn~bounds-case-constants~1).
  const Eigen::Index n1 = ideal->V.rows() - 1, n2 = ideal->V.cols();
  const double W_star = ideal->W.norm(), V_star = ideal->V.norm();
  const double mu_max = std::sqrt(1.0 + std::pow(1.0 / 0.5, 2) + std::pow(2.0 / 1.0, 2));  // D: |phi| <= 1, |p| <= 2
  const nn::ResidualBoundConstants gammas =
      nn::residual_bound_constants({adaptive->activation_potentials.maxCoeff(), mu_max, V_star, W_star, 0.0, n2});
  const nn::ApproximationBoundConstants alphas = nn::approximation_bound_constants(n2, W_star, 0.0);
  stability::Theorem1Inputs in;
  stability::set_linear_design(in, design->reference, design->gains, design->observer);
  stability::set_adaptation_gains(in, adaptive->gains);
  in.Q = -(design->reference.A_M.transpose() * design->P + design->P * design->reference.A_M);
  in.Q = 0.5 * (in.Q + in.Q.transpose());
  in.Q_tilde = Eigen::MatrixXd::Identity(design->reference.r.total(), design->reference.r.total());
  in.gamma1 = gammas.gamma1;
  in.gamma2 = gammas.gamma2;
  in.alpha1 = alphas.alpha1;
  in.alpha2 = alphas.alpha2;
  in.d_m = 0.0;
  in.W_minus_W0_norm = (ideal->W - adaptive->initial.W).norm();
  in.V_minus_V0_norm = (ideal->V - adaptive->initial.V).norm();
  in.R = options.R;
  const stability::Theorem1Report t = stability::theorem1(in);

  // Worst cases with Ipopt beside their closed forms.
  const stability::SphereExtreme alpha = stability::quadratic_form_on_sphere(t.M, options.R, false, 4, 1);
  nlohmann::json level_set = nullptr;
  std::string level_set_md = "no beta: the theorem gives no Omega_beta for this design, so there is no worst case "
                             "over it to compute.\n";
  if (t.repaired_bound.beta) {
    const double beta = *t.repaired_bound.beta;
    const Eigen::Index r_t = design->reference.r.total();
    const auto E = stability::max_norm_on_level_set(t.M, beta, 0, r_t, 4, 2);
    const auto Et = stability::max_norm_on_level_set(t.M, beta, r_t, r_t, 4, 3);
    const auto Z = stability::max_norm_on_level_set(t.M, beta, 2 * r_t, t.M.rows() - 2 * r_t, 4, 4);
    level_set = {{"beta", beta},
                 {"max_E", ipopt_json(E.search, E.ipopt, E.closed_form)},
                 {"max_Etilde", ipopt_json(Et.search, Et.ipopt, Et.closed_form)},
                 {"max_Ztilde", ipopt_json(Z.search, Z.ipopt, Z.closed_form)}};
    level_set_md = "| over Omega_beta (beta = " + fmt(beta) + ") | Ipopt | closed form | simulated sup, second half |\n"
                   "|---|---|---|---|\n| max norm E | " + fmt_ipopt(E.search, E.ipopt) + " | " + fmt(E.closed_form) + " | " +
                   fmt(sup_E) + " |\n| max norm Etilde | " + fmt_ipopt(Et.search, Et.ipopt) + " | " + fmt(Et.closed_form) +
                   " | " + fmt(sup_Et) + " |\n| max norm Ztilde | " + fmt_ipopt(Z.search, Z.ipopt) + " | " +
                   fmt(Z.closed_form) + " | " + fmt(sup_Z) + " |\n";
  }

  BoundsReport out;
  std::ostringstream md;
  md << "# Theorem 1 for `" << options.scenario << "`\n\n"
     << "Design: the wing-rock benchmark of spec/benchmark.md (n1 = " << n1 << ", n2 = " << n2
     << "), ideal weights known (eps_m = 0), Qtilde = I, d_m = 0, R = " << options.R << ".\n"
     << "Constants: ||W*||_F = " << fmt(W_star) << ", ||V*||_F = " << fmt(V_star) << ", mu_max = " << fmt(mu_max)
     << ", gamma1 = " << fmt(in.gamma1) << ", gamma2 = " << fmt(in.gamma2) << ", alpha1 = " << fmt(in.alpha1)
     << ", alpha2 = " << fmt(in.alpha2) << ".\n\n"
     << "```\n" << stability::format_report(t) << "```\n\n"
     << "## Worst cases (Ipopt)\n\n"
     << "alpha (eq40) = min of L on ||zeta|| = R: Ipopt " << fmt_ipopt(alpha.search, alpha.ipopt) << " (" << alpha.search.best.status_name
     << ", " << alpha.search.converged << " of " << alpha.search.runs.size() << " starts converged), closed form "
     << fmt(alpha.closed_form) << ".\n\n" << level_set_md << "\n"
     << "## What the simulation reaches (second half of the run)\n\n"
     << "| quantity | simulated sup |\n|---|---|\n"
     << "| norm E | " << fmt(sup_E) << " |\n| norm Etilde | " << fmt(sup_Et) << " |\n| norm Ztilde (Frobenius) | "
     << fmt(sup_Z) << " |\n| L (eq38) | " << fmt(sup_L) << " |\n\n"
     << "Ultimate bound chi1^-1(chi2(lambda)): printed " << fmt(t.printed_bound.ultimate_bound) << ", repaired "
     << fmt(t.repaired_bound.ultimate_bound) << ", quadratic form " << fmt(t.quadratic_bound.ultimate_bound)
     << "; the simulated norm of zeta stays below sqrt(L / lambda_min(M)) = " << fmt(std::sqrt(sup_L / t.chi.c1)) << ".\n";
  out.markdown = md.str();
  out.json = {{"case", options.scenario},
              {"R", options.R},
              {"constants",
               {{"W_star", W_star}, {"V_star", V_star}, {"mu_max", mu_max}, {"gamma1", in.gamma1}, {"gamma2", in.gamma2},
                {"alpha1", in.alpha1}, {"alpha2", in.alpha2}, {"p_a", t.constants.p_a}, {"k_em", t.constants.k_em},
                {"kappa_a", t.constants.kappa_a}, {"lambda_min_Q", t.constants.lambda_min_Q},
                {"lambda_min_Q_tilde", t.constants.lambda_min_Q_tilde}, {"c1", t.chi.c1}, {"c2", t.chi.c2}}},
              {"printed", {{"Lambda_sq", {t.printed.Lambda1_sq, t.printed.Lambda2_sq, t.printed.Lambda3_sq}},
                           {"c0", t.printed.c0}, {"lambda", optional_json(t.printed_bound.lambda)},
                           {"ultimate_bound", optional_json(t.printed_bound.ultimate_bound)},
                           {"bound_exists", stability::outcome_name(t.printed_bound.bound_exists.outcome)}}},
              {"repaired", {{"Lambda_sq", {t.repaired.Lambda1_sq, t.repaired.Lambda2_sq, t.repaired.Lambda3_sq}},
                            {"c0", t.repaired.c0}, {"lambda", optional_json(t.repaired_bound.lambda)},
                            {"ultimate_bound", optional_json(t.repaired_bound.ultimate_bound)},
                            {"bound_exists", stability::outcome_name(t.repaired_bound.bound_exists.outcome)}}},
              {"quadratic_form", {{"h", t.quadratic.h}, {"lambda", optional_json(t.quadratic_bound.lambda)},
                                  {"ultimate_bound", optional_json(t.quadratic_bound.ultimate_bound)},
                                  {"bound_exists", stability::outcome_name(t.quadratic_bound.bound_exists.outcome)}}},
              {"alpha", ipopt_json(alpha.search, alpha.ipopt, alpha.closed_form)},
              {"level_set", level_set},
              {"simulated", {{"sup_E", sup_E}, {"sup_Etilde", sup_Et}, {"sup_Ztilde", sup_Z}, {"sup_L", sup_L}}}};
  return out;
}

}  // namespace andi::sim
