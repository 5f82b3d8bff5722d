#include "andi/sim/bounds_case.hpp"

#include <cmath>
#include <sstream>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/sim/scenarios.hpp"
#include "andi/stability/assumptions.hpp"
#include "andi/stability/design_search.hpp"
#include "andi/stability/direct_bound.hpp"
#include "andi/stability/theorem1.hpp"
#include "andi/stability/worst_case.hpp"

namespace andi::sim {
namespace {

// Every run of a multi-start, by Ipopt's status.
std::vector<std::string> statuses(const stability::MultiStart& m) {
  std::vector<std::string> out;
  for (const auto& r : m.runs) out.push_back(r.status_name);
  return out;
}

// The control box of the assumption checks (dsn~asm3-check-domain~1).
constexpr double kControlBound = 20.0;  // rad/s^2
constexpr int kCheckSamples = 1000;

std::string verdict_md(const stability::Verdict& v) {
  return std::string(stability::outcome_name(v.outcome)) +
         (std::isfinite(v.margin) ? " (margin " + report_number(v.margin) + ")" : "") + ": " + v.detail;
}

struct PlantChecks {
  std::string plant;
  stability::AssumptionCheck asm1, asm2;
  stability::EffectivenessChecks effectiveness;
};

// [impl->dsn~asm3-check-domain~1]
PlantChecks check_plant(const std::string& name, const benchmark::WingRockPlant& plant) {
  const stability::InputBox D = benchmark_domain();
  const stability::CheckDomain domain{
      D.lower,       D.upper, Eigen::VectorXd::Constant(1, -kControlBound), Eigen::VectorXd::Constant(1, kControlBound),
      kCheckSamples, 1};
  const benchmark::DoubleIntegratorModel model;
  return {name, stability::relative_degree_check(plant, domain),
          stability::internal_dynamics_check(plant, stability::sample_domain(domain, plant)),
          stability::effectiveness_checks(plant, model, domain)};
}

nlohmann::json checks_json(const PlantChecks& c) {
  const auto check = [](const stability::AssumptionCheck& a) {
    return nlohmann::json{{"item", a.item}, {"points", a.points}, {"verdict", verdict_json(a.verdict)}};
  };
  return {{"plant", c.plant},
          {"asm1", check(c.asm1)},
          {"asm2", check(c.asm2)},
          {"asm3", check(c.effectiveness.true_effectiveness)},
          {"asm4", check(c.effectiveness.model_effectiveness)},
          {"eq6", check(c.effectiveness.sign_condition)},
          {"eq6_mimo_min_real_part", c.effectiveness.min_mimo_real_part},
          {"eq6_mimo_flag", c.effectiveness.mimo_flag}};
}

std::string checks_md(const PlantChecks& c) {
  std::ostringstream md;
  md << "| " << c.plant << " | verdict |\n|---|---|\n"
     << "| Assumption 1 (`req~asm1~1`) | " << verdict_md(c.asm1.verdict) << " |\n"
     << "| Assumption 2 (`req~asm2~1`) | " << verdict_md(c.asm2.verdict) << " |\n"
     << "| Assumption 3 (`req~asm3~1`) | " << verdict_md(c.effectiveness.true_effectiveness.verdict) << " |\n"
     << "| Assumption 4 (`req~asm4~1`) | " << verdict_md(c.effectiveness.model_effectiveness.verdict) << " |\n"
     << "| eq6 (`req~eq6~1`) | " << verdict_md(c.effectiveness.sign_condition.verdict) << " |\n";
  return md.str();
}

// An Ipopt value for the Markdown report: the number, or "not converged (<status>)".
std::string fmt_ipopt(const stability::MultiStart& search, double value) {
  const std::optional<double> v = converged_value(search, value);
  return v ? report_number(*v) : "not converged (" + search.best.status_name + ")";
}

// The same for the JSON report: the value (null when no start converged) and the status.
nlohmann::json ipopt_json(const stability::MultiStart& search, double value, double closed_form) {
  return {{"ipopt", optional_json(converged_value(search, value))},
          {"closed_form", closed_form},
          {"status", search.best.status_name},
          {"converged_starts", search.converged}};
}

}  // namespace

nlohmann::json design_json(const stability::DesignPoint& p) {
  return {{"q", to_vector(p.q)},
          {"q_tilde", to_vector(p.q_tilde)},
          {"k_obs", p.k_obs},
          {"margin", p.margin},
          {"lambda", optional_json(p.lambda)},
          {"ultimate_bound", optional_json(p.ultimate_bound)},
          {"assumption5", stability::outcome_name(p.assumption5.outcome)}};
}

nlohmann::json search_json(const stability::DesignSearchResult& s) {
  return {{"reading", stability::reading_name(s.reading)},
          {"feasible", s.feasible},
          {"paper", design_json(s.paper)},
          {"best", design_json(s.best)},
          {"starts", s.margin_search.runs.size()},
          {"converged", s.margin_search.converged},
          {"status", s.margin_search.best.status_name},
          {"runs", statuses(s.margin_search)},
          {"summary", s.summary}};
}

// [impl->dsn~eq22-disturbance-bound~1]
DisturbanceSamples logged_disturbance(const CsvLog& log) {
  DisturbanceSamples out;
  const std::size_t c_t = log.column("t_s"), c_seen = log.column("Delta_seen_rad_s2"),
                    c_delta = log.column("Delta_rad_s2");
  for (std::size_t k = 0; k < log.rows(); ++k) {
    out.t.push_back(log.at(k, c_t));
    out.d.push_back(Eigen::VectorXd::Constant(1, log.at(k, c_seen) - log.at(k, c_delta)));
  }
  return out;
}

// [impl->dsn~bounds-case-constants~1]
stability::InputBox benchmark_domain() {
  return {Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, 1.0)};
}

// [impl->dsn~bounds-case-constants~1]
stability::Theorem1Inputs benchmark_theorem_inputs(const design::LinearDesign& design,
                                                   const nn::AdaptiveElement& adaptive, const nn::ShlWeights& ideal) {
  const stability::InputBox D = benchmark_domain();
  const Eigen::Index n2 = ideal.V.cols();
  const double W_star = ideal.W.norm(), V_star = ideal.V.norm();
  const double mu_max = D.mu(D.upper).norm();  // the corner of D: sqrt(1 + (1/0.5)^2 + (2/1)^2) = 3
  const nn::ResidualBoundConstants gammas =
      nn::residual_bound_constants({adaptive.activation_potentials.maxCoeff(), mu_max, V_star, W_star, 0.0, n2});
  const nn::ApproximationBoundConstants alphas = nn::approximation_bound_constants(n2, W_star, 0.0);
  stability::Theorem1Inputs in;
  stability::set_linear_design(in, design.reference, design.gains, design.observer);
  stability::set_adaptation_gains(in, adaptive.gains);
  in.Q = -(design.reference.A_M.transpose() * design.P + design.P * design.reference.A_M);
  in.Q = 0.5 * (in.Q + in.Q.transpose());
  const Eigen::Index r_t = design.reference.r.total();
  in.Q_tilde = Eigen::MatrixXd::Identity(r_t, r_t);
  in.gamma1 = gammas.gamma1;
  in.gamma2 = gammas.gamma2;
  in.alpha1 = alphas.alpha1;
  in.alpha2 = alphas.alpha2;
  in.d_m = 0.0;
  in.W_minus_W0_norm = (ideal.W - adaptive.initial.W).norm();
  in.V_minus_V0_norm = (ideal.V - adaptive.initial.V).norm();
  in.R = 1.0;
  return in;
}

// [impl->req~robust-ipopt-status~1]
std::optional<double> converged_value(const stability::MultiStart& search, double value) {
  if (search.converged == 0) return std::nullopt;
  return value;
}

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-case-constants~1]
BoundsReport bounds_report(const BoundsOptions& options) {
  WingRockRunOptions run_options = wing_rock_options(scenario(options.scenario));
  if (run_options.uncertainty != WingRockUncertainty::exact_shl || !run_options.adaptation) {
    throw Error("bounds (req~bounds-report~1): case '" + options.scenario +
                "' has no known ideal weights; use an adaptive exact-SHL case (wingrock-exact-shl)");
  }
  const stability::InputBox D = benchmark_domain();
  // Fly the case, keeping the design, the reference-state box, and the error norms after the transient.
  std::optional<design::LinearDesign> design;
  std::optional<nn::AdaptiveElement> adaptive;
  std::optional<nn::ShlWeights> ideal;
  std::optional<benchmark::WingRockPlant> exact_plant;
  double sup_E = 0.0, sup_Et = 0.0, sup_Z = 0.0, sup_zeta = 0.0, sup_u = 0.0, worst_delta_gap = 0.0;
  Eigen::Vector2d y_M_lower = Eigen::Vector2d::Constant(1e300), y_M_upper = -y_M_lower;
  const double settle = run_options.duration_s / 2;
  run_options.on_frame = [&](const WingRockFrame& f) {
    if (!design) {
      design = *f.design;
      adaptive = *f.adaptive;
      ideal = *f.ideal;
      // The case's plant, rebuilt from its ideal network and the input scales of D; checked
      // against the logged Delta at every frame below.
      exact_plant.emplace(benchmark::ShlUncertainty{nn::ShlNetwork{adaptive->activation_potentials, *ideal},
                                                    D.input_scale(0), D.input_scale(1)});
    }
    const Eigen::VectorXd y_M = f.E + f.x;  // E = y_M - ybar, ybar = (phi, p)
    y_M_lower = y_M_lower.cwiseMin(y_M);
    y_M_upper = y_M_upper.cwiseMax(y_M);
    sup_u = std::max(sup_u, f.u.cwiseAbs().maxCoeff());
    worst_delta_gap =
        std::max(worst_delta_gap, std::abs(exact_plant->uncertainty(f.x) - f.Delta(0)) / (1.0 + std::abs(f.Delta(0))));
    if (f.t < settle) return;
    const double z = nn::weight_error_norm(ideal->W - f.weights.W, ideal->V - f.weights.V);
    sup_E = std::max(sup_E, f.E.norm());
    sup_Et = std::max(sup_Et, (f.E - f.E_hat).norm());
    sup_Z = std::max(sup_Z, z);
    sup_zeta = std::max(sup_zeta, std::sqrt(f.E.squaredNorm() + (f.E - f.E_hat).squaredNorm() + z * z));
  };
  const WingRockRun run = run_wing_rock(run_options);
  const double sup_L = run.summary.max_lyapunov_late;
  if (!std::islessequal(worst_delta_gap, 1e-12)) {
    throw Error("bounds (req~bounds-report~1): the rebuilt exact-SHL plant disagrees with the run's Delta by " +
                report_number(worst_delta_gap) + " (relative)");
  }

  // The constants in closed form (dsn~bounds-case-constants~1).
  const Eigen::Index n1 = ideal->V.rows() - 1, n2 = ideal->V.cols();
  const double W_star = ideal->W.norm(), V_star = ideal->V.norm(), mu_max = D.mu(D.upper).norm();
  const nn::ApproximationBoundConstants alphas = nn::approximation_bound_constants(n2, W_star, 0.0);
  stability::Theorem1Inputs in = benchmark_theorem_inputs(*design, *adaptive, *ideal);
  const Eigen::Index r_t = design->reference.r.total();

  // eq39: R from D and the reference-state box of the run (dsn~eq39-radius~1), unless given.
  const Eigen::MatrixXd M = stability::theorem1(in).M;
  const stability::DomainRadius radius =
      stability::radius_from_domain(M, D, y_M_lower, y_M_upper, {.starts = 4, .seed = 5});
  if (!options.R && !radius.exists) {
    throw Error("bounds (dsn~eq39-radius~1): the reference states reach the edge of D (room " +
                report_number(radius.room) + "), so no ball B_R maps into D; give --radius");
  }
  in.R = options.R.value_or(radius.R);
  const stability::Theorem1Report t = stability::theorem1(in);

  // gamma1, gamma2 of eq16 and alpha2, W* of eq18 over D and ||Ztilde||_F <= R (dsn~eq45-worst-case-constants~1).
  const stability::ResidualWorstCase worst = stability::residual_worst_case(
      adaptive->activation_potentials, *ideal, D, 0.0, in.R, {.samples = 400, .starts = 6, .seed = 7});
  stability::Theorem1Inputs in_ipopt = in;
  in_ipopt.gamma1 = worst.gamma1;
  in_ipopt.gamma2 = worst.gamma2;
  in_ipopt.alpha2 = worst.alpha2;
  const stability::Theorem1Report t_ipopt = stability::theorem1(in_ipopt);

  // The design search beside the paper's design (eq74's Q, Qtilde = I, the case's k_obs).
  const stability::DesignSearchSpace space;
  const stability::DesignSearchResult search_repaired =
      stability::search_design(in_ipopt, design->reference, run_options.observer_speed,
                               stability::RadiusReading::repaired, space, {.starts = 6, .seed = 11});
  const stability::DesignSearchResult search_quadratic =
      stability::search_design(in_ipopt, design->reference, run_options.observer_speed,
                               stability::RadiusReading::quadratic_form, space, {.starts = 6, .seed = 12});

  // Assumptions 1-4 and eq6 on both benchmark plants, eq22 along the run.
  const PlantChecks checks_exact = check_plant("exact-SHL wing rock", *exact_plant);
  const PlantChecks checks_poly =
      check_plant("polynomial wing rock", benchmark::WingRockPlant(benchmark::literature_wing_rock()));
  const DisturbanceSamples disturbance = logged_disturbance(run.log);
  const stability::Verdict eq22 = stability::disturbance_bound_check(disturbance.t, disturbance.d, in.d_m);

  // Worst cases with Ipopt beside their closed forms.
  const stability::SphereExtreme alpha =
      stability::quadratic_form_on_sphere(t.M, in.R, false, {.starts = 4, .seed = 1});
  nlohmann::json level_set = nullptr;
  std::string level_set_md =
      "no beta: the theorem gives no Omega_beta for this design, so there is no worst case "
      "over it to compute.\n";
  if (t.repaired_bound.beta) {
    const double beta = *t.repaired_bound.beta;
    const auto E = stability::max_norm_on_level_set(t.M, beta, 0, r_t, {.starts = 4, .seed = 2});
    const auto Et = stability::max_norm_on_level_set(t.M, beta, r_t, r_t, {.starts = 4, .seed = 3});
    const auto Z = stability::max_norm_on_level_set(t.M, beta, 2 * r_t, t.M.rows() - 2 * r_t, {.starts = 4, .seed = 4});
    level_set = {{"beta", beta},
                 {"max_E", ipopt_json(E.search, E.ipopt, E.closed_form)},
                 {"max_Etilde", ipopt_json(Et.search, Et.ipopt, Et.closed_form)},
                 {"max_Ztilde", ipopt_json(Z.search, Z.ipopt, Z.closed_form)}};
    level_set_md = "| over Omega_beta (beta = " + report_number(beta) +
                   ") | Ipopt | closed form | simulated sup, second half |\n"
                   "|---|---|---|---|\n| max norm E | " +
                   fmt_ipopt(E.search, E.ipopt) + " | " + report_number(E.closed_form) + " | " + report_number(sup_E) +
                   " |\n| max norm Etilde | " + fmt_ipopt(Et.search, Et.ipopt) + " | " + report_number(Et.closed_form) +
                   " | " + report_number(sup_Et) + " |\n| max norm Ztilde | " + fmt_ipopt(Z.search, Z.ipopt) + " | " +
                   report_number(Z.closed_form) + " | " + report_number(sup_Z) + " |\n";
  }

  // The direct bound (dsn~direct-ultimate-bound~1): the exact eqA3 over D (s = the NN inputs
  // without the bias, mu = (1, phi / 0.5, p / 1)) and B_R.
  const stability::ShlLdotModel ldot{
      {design->reference.A_M, design->observer.A_tilde, in.B, design->gains.K_e, t.P, t.P_tilde},
      adaptive->gains,
      adaptive->activation_potentials,
      *ideal,
      adaptive->initial,
      0.0,
      in.d_m};
  const Eigen::VectorXd s_lower = D.lower.cwiseQuotient(D.input_scale), s_upper = D.upper.cwiseQuotient(D.input_scale);
  const stability::DirectBoundResult direct =
      stability::direct_ultimate_bound({t.M, in.R, s_lower, s_upper, stability::shl_ldot_upper_bound(ldot),
                                        stability::shl_structural_starts(ldot, s_lower, s_upper)});
  const stability::LyapunovDerivative direct_terms =
      stability::shl_ldot_worst_case(ldot, direct.argmax.zeta, direct.argmax.s);
  const stability::CompoundError direct_at = stability::split_compound_error(direct.argmax.zeta, r_t, n1, n2, 1);
  std::ostringstream direct_md;
  direct_md << "## The direct bound (dsn~direct-ultimate-bound~1)\n\n"
            << "c* = max L where the exact dL/dt (eqA3, eps = d = 0 here) is >= 0, over D and B_R: "
            << stability::outcome_name(direct.exists.outcome) << ": " << direct.exists.detail << " (rays "
            << report_number(direct.c_sampled) << ", Ipopt " << report_number(direct.c_ipopt) << ", "
            << direct.ipopt_solved << " of " << direct.ipopt.runs.size() << " starts solved).";
  if (direct.exists.holds()) {
    direct_md << " limsup ||zeta|| <= " << report_number(direct.zeta_bound()) << " against the simulated "
              << report_number(sup_zeta) << ".\n\n";
  } else {
    direct_md << " So L itself is not decreasing on all of B_R for this design: no argument with this Lyapunov "
                 "function and this R can give a bound. Where dL/dt >= 0 at the largest L: ||E|| = "
              << report_number(direct_at.E.norm()) << ", ||Etilde|| = " << report_number(direct_at.E_tilde.norm())
              << ", ||Wtilde||_F = " << report_number(direct_at.W_tilde.norm())
              << ", ||Vtilde||_F = " << report_number(direct_at.V_tilde.norm())
              << ", s = " << report_number(direct.argmax.s) << "; eqA3's terms: reference "
              << report_number(direct_terms.reference) << ", observer " << report_number(direct_terms.observer)
              << ", weight cross " << report_number(direct_terms.weight_cross) << ", residual "
              << report_number(direct_terms.residual) << ", feedback " << report_number(direct_terms.feedback)
              << ", sigma-mod W " << report_number(direct_terms.sigma_mod_w) << ", sigma-mod V "
              << report_number(direct_terms.sigma_mod_v) << ".\n\n";
  }

  BoundsReport out;
  std::ostringstream md;
  md << "# Theorem 1 for `" << options.scenario << "`\n\n"
     << "Design: the wing-rock benchmark of spec/benchmark.md (n1 = " << n1 << ", n2 = " << n2
     << "), ideal weights known (eps_m = 0), Qtilde = I, d_m = 0, R = " << in.R
     << (options.R ? " (given)" : " (from D, dsn~eq39-radius~1)") << ".\n"
     << "Constants: ||W*||_F = " << report_number(W_star) << ", ||V*||_F = " << report_number(V_star)
     << ", mu_max = " << report_number(mu_max) << ", gamma1 = " << report_number(in.gamma1)
     << ", gamma2 = " << report_number(in.gamma2) << ", alpha1 = " << report_number(in.alpha1)
     << ", alpha2 = " << report_number(in.alpha2) << ".\n\n"
     << "```\n"
     << stability::format_report(t) << "```\n\n"
     << "## R of eq39 (dsn~eq39-radius~1)\n\n"
     << "D: |phi| <= 1 rad, |p| <= 2 rad/s; reference states of the run in phi " << report_number(y_M_lower(0))
     << " .. " << report_number(y_M_upper(0)) << " rad, p " << report_number(y_M_lower(1)) << " .. "
     << report_number(y_M_upper(1)) << " rad/s; room " << report_number(radius.room)
     << ". Largest level c = " << report_number(radius.level) << " (closed form "
     << report_number(radius.level_closed_form) << ", set by state " << radius.limiting_axis << "; " << radius.converged
     << " of " << radius.runs << " Ipopt runs converged), R = sqrt(c / lambda_max(M)) = " << report_number(radius.R)
     << " (closed form " << report_number(radius.R_closed_form) << "). The run's sup ||zeta|| over the second half is "
     << report_number(sup_zeta)
     << (sup_zeta > in.R ? ": the trajectory is not in B_R, so the theorem's semiglobal statement does not cover it"
                         : ": inside B_R")
     << ".\n\n"
     << "## gamma1, gamma2 (eq16) and alpha2, W* (eq18) over D and ||Ztilde||_F <= R (Ipopt)\n\n"
     << "| constant | Ipopt | sampled (lower bound) | closed form |\n|---|---|---|---|\n"
     << "| gamma1 | " << report_number(worst.gamma1) << " (" << worst.gamma_search.best.status_name << ", "
     << worst.gamma_search.converged << " of " << worst.gamma_search.runs.size() << ") | "
     << report_number(worst.gamma1_sampled) << " | " << report_number(in.gamma1) << " |\n"
     << "| gamma2 | " << report_number(worst.gamma2) << " | - | " << report_number(in.gamma2) << " |\n"
     << "| alpha2 | " << report_number(worst.alpha2) << " (" << worst.alpha_search.best.status_name << ", "
     << worst.alpha_search.converged << " of " << worst.alpha_search.runs.size() << ") | "
     << report_number(worst.alpha2_sampled) << " | " << report_number(in.alpha2) << " (tight "
     << report_number(alphas.alpha2_tight) << ") |\n"
     << "| W* that eq18 needs | " << report_number(worst.W_star_eq18)
     << " | - | ||W||_F = " << report_number(worst.W_norm) << " |\n\n"
     << "Theorem 1 with the Ipopt constants (estimates: local optima bound the suprema from below):\n\n"
     << "```\n"
     << stability::format_report(t_ipopt) << "```\n\n"
     << "## Design search (dsn~thm1-design-search~1)\n\n"
     << "- " << search_repaired.summary << "\n- " << search_quadratic.summary << "\n\n"
     << "## Worst cases (Ipopt)\n\n"
     << "alpha (eq40) = min of L on ||zeta|| = R: Ipopt " << fmt_ipopt(alpha.search, alpha.ipopt) << " ("
     << alpha.search.best.status_name << ", " << alpha.search.converged << " of " << alpha.search.runs.size()
     << " starts converged), closed form " << report_number(alpha.closed_form) << ".\n\n"
     << level_set_md << "\n"
     << "## Assumptions 1-4, eq6 (on " << kCheckSamples + 1 << " points of D x |u| <= " << kControlBound
     << " rad/s^2; the run's max |u| = " << report_number(sup_u) << ") and eq22\n\n"
     << checks_md(checks_exact) << "\n"
     << checks_md(checks_poly) << "\n"
     << "eq22 (`req~eq22~1`), d = Delta_seen - Delta along the run: " << verdict_md(eq22) << ".\n\n"
     << "## What the simulation reaches (second half of the run)\n\n"
     << "| quantity | simulated sup |\n|---|---|\n"
     << "| norm E | " << report_number(sup_E) << " |\n| norm Etilde | " << report_number(sup_Et)
     << " |\n| norm Ztilde (Frobenius) | " << report_number(sup_Z) << " |\n| L (eq38) | " << report_number(sup_L)
     << " |\n\n"
     << "Ultimate bound chi1^-1(chi2(lambda)): printed " << report_number(t.printed_bound.ultimate_bound)
     << ", repaired " << report_number(t.repaired_bound.ultimate_bound) << ", quadratic form "
     << report_number(t.quadratic_bound.ultimate_bound)
     << "; the simulated norm of zeta stays below sqrt(L / lambda_min(M)) = "
     << report_number(std::sqrt(sup_L / t.chi.c1)) << ".\n\n"
     << direct_md.str()
     << "F-15 cases: `andi bounds sim1` and `andi bounds sim2`, per channel, with constants fitted to the run "
        "(dsn~bounds-f15-constants~1).\n";
  out.markdown = md.str();
  out.json = {{"case", options.scenario},
              {"R", in.R},
              {"direct",
               {{"exists", verdict_json(direct.exists)},
                {"c_star", direct.c_star},
                {"c_sampled", direct.c_sampled},
                {"c_ipopt", optional_json(direct.c_ipopt)},
                {"rays_reaching_R", direct.rays_reaching_R},
                {"zeta_bound", optional_json(direct.zeta_bound())},
                {"argmax_terms",
                 {{"reference", direct_terms.reference},
                  {"observer", direct_terms.observer},
                  {"weight_cross", direct_terms.weight_cross},
                  {"residual", direct_terms.residual},
                  {"feedback", direct_terms.feedback},
                  {"sigma_mod_w", direct_terms.sigma_mod_w},
                  {"sigma_mod_v", direct_terms.sigma_mod_v}}}}},
              {"R_given", options.R.has_value()},
              {"constants",
               {{"W_star", W_star},
                {"V_star", V_star},
                {"mu_max", mu_max},
                {"gamma1", in.gamma1},
                {"gamma2", in.gamma2},
                {"alpha1", in.alpha1},
                {"alpha2", in.alpha2},
                {"p_a", t.constants.p_a},
                {"k_em", t.constants.k_em},
                {"kappa_a", t.constants.kappa_a},
                {"lambda_min_Q", t.constants.lambda_min_Q},
                {"lambda_min_Q_tilde", t.constants.lambda_min_Q_tilde},
                {"c1", t.chi.c1},
                {"c2", t.chi.c2}}},
              {"printed",
               {{"Lambda_sq", {t.printed.Lambda1_sq, t.printed.Lambda2_sq, t.printed.Lambda3_sq}},
                {"c0", t.printed.c0},
                {"lambda", optional_json(t.printed_bound.lambda)},
                {"ultimate_bound", optional_json(t.printed_bound.ultimate_bound)},
                {"bound_exists", stability::outcome_name(t.printed_bound.bound_exists.outcome)}}},
              {"repaired",
               {{"Lambda_sq", {t.repaired.Lambda1_sq, t.repaired.Lambda2_sq, t.repaired.Lambda3_sq}},
                {"c0", t.repaired.c0},
                {"lambda", optional_json(t.repaired_bound.lambda)},
                {"ultimate_bound", optional_json(t.repaired_bound.ultimate_bound)},
                {"bound_exists", stability::outcome_name(t.repaired_bound.bound_exists.outcome)}}},
              {"quadratic_form",
               {{"h", t.quadratic.h},
                {"lambda", optional_json(t.quadratic_bound.lambda)},
                {"ultimate_bound", optional_json(t.quadratic_bound.ultimate_bound)},
                {"bound_exists", stability::outcome_name(t.quadratic_bound.bound_exists.outcome)}}},
              {"radius",
               {{"exists", radius.exists},
                {"level", radius.level},
                {"level_closed_form", radius.level_closed_form},
                {"R", radius.R},
                {"R_closed_form", radius.R_closed_form},
                {"room", to_vector(radius.room)},
                {"y_M_lower", to_vector(y_M_lower)},
                {"y_M_upper", to_vector(y_M_upper)},
                {"converged", radius.converged},
                {"runs", radius.runs}}},
              {"worst_case_constants",
               {{"rho", worst.rho},
                {"gamma1", worst.gamma1},
                {"gamma1_sampled", worst.gamma1_sampled},
                {"gamma2", worst.gamma2},
                {"alpha1", worst.alpha1},
                {"alpha2", worst.alpha2},
                {"alpha2_sampled", worst.alpha2_sampled},
                {"W_star_eq18", worst.W_star_eq18},
                {"W_norm", worst.W_norm},
                {"gamma_status", worst.gamma_search.best.status_name},
                {"gamma_runs", statuses(worst.gamma_search)},
                {"gamma_converged", worst.gamma_search.converged},
                {"alpha_status", worst.alpha_search.best.status_name},
                {"alpha_runs", statuses(worst.alpha_search)},
                {"alpha_converged", worst.alpha_search.converged},
                {"theorem",
                 {{"repaired_Lambda_sq",
                   {t_ipopt.repaired.Lambda1_sq, t_ipopt.repaired.Lambda2_sq, t_ipopt.repaired.Lambda3_sq}},
                  {"quadratic_h", t_ipopt.quadratic.h},
                  {"repaired_bound_exists", stability::outcome_name(t_ipopt.repaired_bound.bound_exists.outcome)},
                  {"quadratic_bound_exists", stability::outcome_name(t_ipopt.quadratic_bound.bound_exists.outcome)}}}}},
              {"design_search", {search_json(search_repaired), search_json(search_quadratic)}},
              {"assumptions", {checks_json(checks_exact), checks_json(checks_poly)}},
              {"eq22", verdict_json(eq22)},
              {"alpha", ipopt_json(alpha.search, alpha.ipopt, alpha.closed_form)},
              {"level_set", level_set},
              {"simulated",
               {{"sup_E", sup_E},
                {"sup_Etilde", sup_Et},
                {"sup_Ztilde", sup_Z},
                {"sup_zeta", sup_zeta},
                {"sup_L", sup_L},
                {"sup_u", sup_u}}},
              {"f15", "andi bounds sim1 | sim2 (dsn~bounds-f15-constants~1)"}};
  return out;
}

}  // namespace andi::sim
