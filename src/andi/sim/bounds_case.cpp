#include "andi/sim/bounds_case.hpp"

#include <cmath>

#include "andi/benchmark/wing_rock.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/sim/report_document.hpp"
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

namespace {

// An Ipopt value (req~robust-ipopt-status~1): the number when a start converged, else "not
// converged (<status>)" in Markdown and null in JSON.
ReportOptional ipopt_value(const stability::MultiStart& search, double value) {
  return {converged_value(search, value), "not converged (" + search.best.status_name + ")"};
}

// A worst case by Ipopt beside its closed form (the JSON's {ipopt, closed_form, status,
// converged_starts}): the two numbers for the Markdown, the rest for the record.
struct IpoptFacts {
  ReportFact ipopt, closed_form;
  std::vector<ReportFact> detail;
};
IpoptFacts ipopt_facts(const std::string& prefix, const stability::MultiStart& search, double value,
                       double closed_form) {
  return {fact(prefix + "ipopt", ipopt_value(search, value)),
          fact(prefix + "closed_form", closed_form),
          {fact(prefix + "status", search.best.status_name), fact(prefix + "converged_starts", search.converged)}};
}

// One plant's checks of Assumptions 1-4 and eq6: a table, its facts under `prefix`.
void add_plant_checks(ReportDocument& doc, const std::string& prefix, const PlantChecks& c) {
  ReportTable table{{fact(prefix + "plant", c.plant), "verdict"}, {}};
  ReportRecord detail;
  const auto check = [&](const std::string& label, const std::string& key, const stability::AssumptionCheck& a) {
    table.rows.push_back(
        {label, fact(prefix + key + ".verdict", ReportVerdict{a.verdict, VerdictText::outcome_margin_detail})});
    detail.facts.push_back(fact(prefix + key + ".item", a.item));
    detail.facts.push_back(fact(prefix + key + ".points", a.points));
  };
  check("Assumption 1 (`req~asm1~1`)", "asm1", c.asm1);
  check("Assumption 2 (`req~asm2~1`)", "asm2", c.asm2);
  check("Assumption 3 (`req~asm3~1`)", "asm3", c.effectiveness.true_effectiveness);
  check("Assumption 4 (`req~asm4~1`)", "asm4", c.effectiveness.model_effectiveness);
  check("eq6 (`req~eq6~1`)", "eq6", c.effectiveness.sign_condition);
  detail.facts.push_back(fact(prefix + "eq6_mimo_min_real_part", c.effectiveness.min_mimo_real_part));
  detail.facts.push_back(fact(prefix + "eq6_mimo_flag", c.effectiveness.mimo_flag));
  doc.blocks.emplace_back(table);
  doc.blocks.emplace_back(detail);
}

// eq45's readings of a theorem as the JSON's printed / repaired / quadratic_form objects.
ReportFactSet readings_facts(const std::string& prefix, const stability::Theorem1Report& t) {
  ReportFactSet s;
  const auto completion = [&](const std::string& key, const stability::CompletionOfSquares& c,
                              const stability::UltimateBound& b) {
    s.add(fact(prefix + key + ".Lambda_sq.0", c.Lambda1_sq));
    s.add(fact(prefix + key + ".Lambda_sq.1", c.Lambda2_sq));
    s.add(fact(prefix + key + ".Lambda_sq.2", c.Lambda3_sq));
    s.add(fact(prefix + key + ".c0", c.c0));
    s.add(fact(prefix + key + ".lambda", b.lambda));
    s.add(fact(prefix + key + ".ultimate_bound", b.ultimate_bound));
    s.add(fact(prefix + key + ".bound_exists", stability::outcome_name(b.bound_exists.outcome)));
  };
  completion("printed", t.printed, t.printed_bound);
  completion("repaired", t.repaired, t.repaired_bound);
  s.add(fact(prefix + "quadratic_form.h", t.quadratic.h));
  s.add(fact(prefix + "quadratic_form.lambda", t.quadratic_bound.lambda));
  s.add(fact(prefix + "quadratic_form.ultimate_bound", t.quadratic_bound.ultimate_bound));
  s.add(fact(prefix + "quadratic_form.bound_exists", stability::outcome_name(t.quadratic_bound.bound_exists.outcome)));
  return s;
}

// Worst cases over Omega_beta of the repaired reading (absent without beta).
struct LevelSetWorstCases {
  double beta = 0.0;
  stability::LevelSetExtreme E, E_tilde, Z_tilde;
};

// Everything `andi bounds` computes for a wing-rock case, for its report.
struct WingRockBounds {
  std::string scenario;
  bool R_given = false;
  Eigen::Index n1 = 0, n2 = 0;
  double W_star = 0.0, V_star = 0.0, mu_max = 0.0;
  nn::ApproximationBoundConstants alphas;
  stability::Theorem1Inputs in;
  stability::Theorem1Report t, t_ipopt;
  Eigen::Vector2d y_M_lower, y_M_upper;  // the reference states of the run
  stability::DomainRadius radius;
  stability::ResidualWorstCase worst;
  stability::DesignSearchResult search_repaired, search_quadratic;
  PlantChecks checks_exact, checks_poly;
  stability::Verdict eq22;
  stability::SphereExtreme alpha;
  std::optional<LevelSetWorstCases> level_set;
  stability::DirectBoundResult direct;
  stability::LyapunovDerivative direct_terms;  // eqA3's terms where dL/dt >= 0 at the largest L
  stability::CompoundError direct_at;
  // Over the second half of the run.
  double sup_E = 0.0, sup_Et = 0.0, sup_Z = 0.0, sup_zeta = 0.0, sup_L = 0.0, sup_u = 0.0;
};

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-case-constants~1]
WingRockBounds wing_rock_bounds(const BoundsOptions& options) {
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
  std::optional<LevelSetWorstCases> level_set;
  if (t.repaired_bound.beta) {
    const double beta = *t.repaired_bound.beta;
    level_set = {beta, stability::max_norm_on_level_set(t.M, beta, 0, r_t, {.starts = 4, .seed = 2}),
                 stability::max_norm_on_level_set(t.M, beta, r_t, r_t, {.starts = 4, .seed = 3}),
                 stability::max_norm_on_level_set(t.M, beta, 2 * r_t, t.M.rows() - 2 * r_t, {.starts = 4, .seed = 4})};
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
  return {options.scenario,
          options.R.has_value(),
          n1,
          n2,
          W_star,
          V_star,
          mu_max,
          alphas,
          in,
          t,
          t_ipopt,
          y_M_lower,
          y_M_upper,
          radius,
          worst,
          search_repaired,
          search_quadratic,
          checks_exact,
          checks_poly,
          eq22,
          alpha,
          level_set,
          direct,
          direct_terms,
          direct_at,
          sup_E,
          sup_Et,
          sup_Z,
          sup_zeta,
          sup_L,
          sup_u};
}

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-case-constants~1]
ReportDocument wing_rock_bounds_document(const WingRockBounds& w) {
  const stability::Theorem1Report& t = w.t;
  const stability::ResidualWorstCase& worst = w.worst;
  const stability::DomainRadius& radius = w.radius;
  const stability::DirectBoundResult& direct = w.direct;
  ReportDocument doc;
  ReportText heading;
  heading << "Theorem 1 for `" << fact("case", w.scenario) << "`";
  doc.blocks.emplace_back(ReportHeading{1, heading});
  ReportText design;
  design << "Design: the wing-rock benchmark of spec/benchmark.md (n1 = " << shown(w.n1) << ", n2 = " << shown(w.n2)
         << "), ideal weights known (eps_m = 0), Qtilde = I, d_m = 0, R = " << fact("R", w.in.R)
         << fact("R_given", ReportFlag{w.R_given, " (given)", " (from D, dsn~eq39-radius~1)"}) << ".\n"
         << "Constants: ||W*||_F = " << fact("constants.W_star", w.W_star)
         << ", ||V*||_F = " << fact("constants.V_star", w.V_star) << ", mu_max = " << fact("constants.mu_max", w.mu_max)
         << ", gamma1 = " << fact("constants.gamma1", w.in.gamma1)
         << ", gamma2 = " << fact("constants.gamma2", w.in.gamma2)
         << ", alpha1 = " << fact("constants.alpha1", w.in.alpha1)
         << ", alpha2 = " << fact("constants.alpha2", w.in.alpha2) << ".";
  doc.blocks.emplace_back(ReportParagraph{design});
  doc.blocks.emplace_back(ReportCode{stability::format_report(t)});
  ReportFactSet readings = readings_facts("", t);
  doc.blocks.emplace_back(ReportRecord{
      {fact("constants.p_a", t.constants.p_a), fact("constants.k_em", t.constants.k_em),
       fact("constants.kappa_a", t.constants.kappa_a), fact("constants.lambda_min_Q", t.constants.lambda_min_Q),
       fact("constants.lambda_min_Q_tilde", t.constants.lambda_min_Q_tilde), fact("constants.c1", t.chi.c1),
       fact("constants.c2", t.chi.c2)}});

  doc.blocks.emplace_back(ReportHeading{2, "R of eq39 (dsn~eq39-radius~1)"});
  ReportText r;
  r << "D: |phi| <= 1 rad, |p| <= 2 rad/s; reference states of the run in phi "
    << fact("radius.y_M_lower.0", w.y_M_lower(0)) << " .. " << fact("radius.y_M_upper.0", w.y_M_upper(0)) << " rad, p "
    << fact("radius.y_M_lower.1", w.y_M_lower(1)) << " .. " << fact("radius.y_M_upper.1", w.y_M_upper(1))
    << " rad/s; room " << fact("radius.room", radius.room)
    << ". Largest level c = " << fact("radius.level", radius.level) << " (closed form "
    << fact("radius.level_closed_form", radius.level_closed_form) << ", set by state " << shown(radius.limiting_axis)
    << "; " << fact("radius.converged", radius.converged) << " of " << fact("radius.runs", radius.runs)
    << " Ipopt runs converged), R = sqrt(c / lambda_max(M)) = " << fact("radius.R", radius.R) << " (closed form "
    << fact("radius.R_closed_form", radius.R_closed_form) << "). The run's sup ||zeta|| over the second half is "
    << fact("simulated.sup_zeta", w.sup_zeta)
    << shown(ReportFlag{w.sup_zeta > w.in.R,
                        ": the trajectory is not in B_R, so the theorem's semiglobal statement does not cover it",
                        ": inside B_R"})
    << ".";
  doc.blocks.emplace_back(ReportParagraph{r});
  doc.blocks.emplace_back(ReportRecord{{fact("radius.exists", radius.exists)}});

  doc.blocks.emplace_back(
      ReportHeading{2, "gamma1, gamma2 (eq16) and alpha2, W* (eq18) over D and ||Ztilde||_F <= R (Ipopt)"});
  const std::string wc = "worst_case_constants.";
  const auto search = [&wc](const std::string& value_key, const std::string& k, const stability::MultiStart& m,
                            double value) {
    ReportText cell(fact(wc + value_key, value));
    cell << " (" << fact(wc + k + "_status", m.best.status_name) << ", " << fact(wc + k + "_converged", m.converged)
         << " of " << shown(m.runs.size()) << ")";
    return cell;
  };
  ReportText alpha2_closed(shown(w.in.alpha2));
  alpha2_closed << " (tight " << shown(w.alphas.alpha2_tight) << ")";
  ReportText W_norm("||W||_F = ");
  W_norm << fact(wc + "W_norm", worst.W_norm);
  doc.blocks.emplace_back(
      ReportTable{{"constant", "Ipopt", "sampled (lower bound)", "closed form"},
                  {{"gamma1", search("gamma1", "gamma", worst.gamma_search, worst.gamma1),
                    fact(wc + "gamma1_sampled", worst.gamma1_sampled), shown(w.in.gamma1)},
                   {"gamma2", fact(wc + "gamma2", worst.gamma2), "-", shown(w.in.gamma2)},
                   {"alpha2", search("alpha2", "alpha", worst.alpha_search, worst.alpha2),
                    fact(wc + "alpha2_sampled", worst.alpha2_sampled), alpha2_closed},
                   {"W* that eq18 needs", fact(wc + "W_star_eq18", worst.W_star_eq18), "-", W_norm}}});
  nlohmann::json gamma_runs = statuses(worst.gamma_search), alpha_runs = statuses(worst.alpha_search);
  const stability::Theorem1Report& ti = w.t_ipopt;
  doc.blocks.emplace_back(ReportRecord{
      {fact(wc + "rho", worst.rho), fact(wc + "alpha1", worst.alpha1), fact(wc + "gamma_runs", gamma_runs),
       fact(wc + "alpha_runs", alpha_runs), fact(wc + "theorem.repaired_Lambda_sq.0", ti.repaired.Lambda1_sq),
       fact(wc + "theorem.repaired_Lambda_sq.1", ti.repaired.Lambda2_sq),
       fact(wc + "theorem.repaired_Lambda_sq.2", ti.repaired.Lambda3_sq),
       fact(wc + "theorem.quadratic_h", ti.quadratic.h),
       fact(wc + "theorem.repaired_bound_exists", stability::outcome_name(ti.repaired_bound.bound_exists.outcome)),
       fact(wc + "theorem.quadratic_bound_exists", stability::outcome_name(ti.quadratic_bound.bound_exists.outcome))}});
  doc.blocks.emplace_back(
      ReportParagraph{"Theorem 1 with the Ipopt constants (estimates: local optima bound the suprema from below):"});
  doc.blocks.emplace_back(ReportCode{stability::format_report(w.t_ipopt)});

  doc.blocks.emplace_back(ReportHeading{2, "Design search (dsn~thm1-design-search~1)"});
  doc.blocks.emplace_back(ReportList{{w.search_repaired.summary, w.search_quadratic.summary}});
  doc.blocks.emplace_back(ReportRecord{
      {fact("design_search", nlohmann::json{search_json(w.search_repaired), search_json(w.search_quadratic)})}});

  doc.blocks.emplace_back(ReportHeading{2, "Worst cases (Ipopt)"});
  const IpoptFacts alpha = ipopt_facts("alpha.", w.alpha.search, w.alpha.ipopt, w.alpha.closed_form);
  ReportText alpha_text;
  alpha_text << "alpha (eq40) = min of L on ||zeta|| = R: Ipopt " << alpha.ipopt << " ("
             << shown(w.alpha.search.best.status_name) << ", " << shown(w.alpha.search.converged) << " of "
             << shown(w.alpha.search.runs.size()) << " starts converged), closed form " << alpha.closed_form << ".";
  doc.blocks.emplace_back(ReportParagraph{alpha_text});
  doc.blocks.emplace_back(ReportRecord{alpha.detail});
  if (w.level_set) {
    const LevelSetWorstCases& l = *w.level_set;
    ReportText over("over Omega_beta (beta = ");
    over << fact("level_set.beta", l.beta) << ")";
    ReportTable table{{over, "Ipopt", "closed form", "simulated sup, second half"}, {}};
    ReportRecord detail;
    const auto row = [&](const std::string& label, const std::string& key, const stability::LevelSetExtreme& x,
                         const ReportFact& sup) {
      IpoptFacts f = ipopt_facts("level_set." + key + ".", x.search, x.ipopt, x.closed_form);
      table.rows.push_back({label, f.ipopt, f.closed_form, sup});
      detail.facts.insert(detail.facts.end(), f.detail.begin(), f.detail.end());
    };
    row("max norm E", "max_E", l.E, shown(w.sup_E));  // keyed in the simulation's table below
    row("max norm Etilde", "max_Etilde", l.E_tilde, shown(w.sup_Et));
    row("max norm Ztilde", "max_Ztilde", l.Z_tilde, shown(w.sup_Z));
    doc.blocks.emplace_back(table);
    doc.blocks.emplace_back(detail);
  } else {
    doc.blocks.emplace_back(ReportParagraph{
        "no beta: the theorem gives no Omega_beta for this design, so there is no worst case over it to compute."});
    doc.blocks.emplace_back(ReportRecord{{fact("level_set", nlohmann::json(nullptr))}});
  }

  ReportText checks("Assumptions 1-4, eq6 (on ");
  checks << shown(kCheckSamples + 1) << " points of D x |u| <= " << shown(kControlBound)
         << " rad/s^2; the run's max |u| = " << fact("simulated.sup_u", w.sup_u) << ") and eq22";
  doc.blocks.emplace_back(ReportHeading{2, checks});
  add_plant_checks(doc, "assumptions.0.", w.checks_exact);
  add_plant_checks(doc, "assumptions.1.", w.checks_poly);
  ReportText eq22("eq22 (`req~eq22~1`), d = Delta_seen - Delta along the run: ");
  eq22 << fact("eq22", ReportVerdict{w.eq22, VerdictText::outcome_margin_detail}) << ".";
  doc.blocks.emplace_back(ReportParagraph{eq22});

  doc.blocks.emplace_back(ReportHeading{2, "What the simulation reaches (second half of the run)"});
  doc.blocks.emplace_back(ReportTable{{"quantity", "simulated sup"},
                                      {{"norm E", fact("simulated.sup_E", w.sup_E)},
                                       {"norm Etilde", fact("simulated.sup_Etilde", w.sup_Et)},
                                       {"norm Ztilde (Frobenius)", fact("simulated.sup_Ztilde", w.sup_Z)},
                                       {"L (eq38)", fact("simulated.sup_L", w.sup_L)}}});
  ReportText ultimate;
  ultimate << "Ultimate bound chi1^-1(chi2(lambda)): printed " << readings.take("printed.ultimate_bound")
           << ", repaired " << readings.take("repaired.ultimate_bound") << ", quadratic form "
           << readings.take("quadratic_form.ultimate_bound")
           << "; the simulated norm of zeta stays below sqrt(L / lambda_min(M)) = "
           << shown(std::sqrt(w.sup_L / t.chi.c1)) << ".";
  doc.blocks.emplace_back(ReportParagraph{ultimate});
  doc.blocks.emplace_back(readings.rest());

  // The direct bound (dsn~direct-ultimate-bound~1).
  doc.blocks.emplace_back(ReportHeading{2, "The direct bound (dsn~direct-ultimate-bound~1)"});
  ReportFactSet terms;
  const stability::LyapunovDerivative& dt = w.direct_terms;
  for (const auto& [name, value] :
       std::initializer_list<std::pair<const char*, double>>{{"reference", dt.reference},
                                                             {"observer", dt.observer},
                                                             {"weight_cross", dt.weight_cross},
                                                             {"residual", dt.residual},
                                                             {"feedback", dt.feedback},
                                                             {"sigma_mod_w", dt.sigma_mod_w},
                                                             {"sigma_mod_v", dt.sigma_mod_v}})
    terms.add(fact(std::string("direct.argmax_terms.") + name, value));
  terms.add(fact("direct.zeta_bound", direct.zeta_bound()));
  ReportText d;
  d << "c* = max L where the exact dL/dt (eqA3, eps = d = 0 here) is >= 0, over D and B_R: "
    << fact("direct.exists", ReportVerdict{direct.exists}) << " (rays " << fact("direct.c_sampled", direct.c_sampled)
    << ", Ipopt " << fact("direct.c_ipopt", direct.c_ipopt) << ", " << shown(direct.ipopt_solved) << " of "
    << shown(direct.ipopt.runs.size()) << " starts solved).";
  if (direct.exists.holds()) {
    d << " limsup ||zeta|| <= " << terms.take("direct.zeta_bound") << " against the simulated " << shown(w.sup_zeta)
      << ".";
  } else {
    const stability::CompoundError& at = w.direct_at;
    d << " So L itself is not decreasing on all of B_R for this design: no argument with this Lyapunov function and "
         "this R can give a bound. Where dL/dt >= 0 at the largest L: ||E|| = "
      << shown(at.E.norm()) << ", ||Etilde|| = " << shown(at.E_tilde.norm())
      << ", ||Wtilde||_F = " << shown(at.W_tilde.norm()) << ", ||Vtilde||_F = " << shown(at.V_tilde.norm())
      << ", s = " << shown(direct.argmax.s) << "; eqA3's terms: reference "
      << terms.take("direct.argmax_terms.reference") << ", observer " << terms.take("direct.argmax_terms.observer")
      << ", weight cross " << terms.take("direct.argmax_terms.weight_cross") << ", residual "
      << terms.take("direct.argmax_terms.residual") << ", feedback " << terms.take("direct.argmax_terms.feedback")
      << ", sigma-mod W " << terms.take("direct.argmax_terms.sigma_mod_w") << ", sigma-mod V "
      << terms.take("direct.argmax_terms.sigma_mod_v") << ".";
  }
  doc.blocks.emplace_back(ReportParagraph{d});
  doc.blocks.emplace_back(terms.rest());
  doc.blocks.emplace_back(
      ReportRecord{{fact("direct.c_star", direct.c_star), fact("direct.rays_reaching_R", direct.rays_reaching_R),
                    fact("f15", "andi bounds sim1 | sim2 (dsn~bounds-f15-constants~1)")}});
  doc.blocks.emplace_back(ReportParagraph{
      "F-15 cases: `andi bounds sim1` and `andi bounds sim2`, per channel, with constants fitted to the run "
      "(dsn~bounds-f15-constants~1)."});
  return doc;
}

}  // namespace

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-case-constants~1]
BoundsReport bounds_report(const BoundsOptions& options) {
  const ReportDocument doc = wing_rock_bounds_document(wing_rock_bounds(options));
  return {report_markdown(doc), report_json(doc)};
}

}  // namespace andi::sim
