#include "andi/sim/first_order_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "andi/core/integrators.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/report_document.hpp"
#include "andi/nn/approximation_error.hpp"

namespace andi::sim {
namespace {

stability::ShlLdotModel ldot_model(const benchmark::FirstOrderShlCase& c) {
  return {{c.model.A_M, c.observer.A_tilde, c.B, c.gains.K_e, c.P, c.P_tilde},
          c.adaptation,
          c.potentials,
          c.ideal,
          c.initial,
          0.0,
          0.0};
}

struct RunContext {
  const benchmark::FirstOrderShlCase& c;
  const Eigen::MatrixXd& M;
  const stability::ShlLdotModel& model;
  double R;
  double alpha;
  double level;  // the level set the run must enter and stay in
};

// [impl->req~bounds-first-order~1]
ContainmentRun fly(const RunContext& ctx, const FirstOrderBoundsOptions& o, std::uint64_t seed) {
  const benchmark::FirstOrderShlCase& c = ctx.c;
  nn::SeededUniform draw(seed);
  ContainmentRun run;
  run.seed = seed;
  run.y0 = draw.next(-o.initial_max, o.initial_max);
  Eigen::VectorXd s = benchmark::first_order_shl_state(c, run.y0, 0.0, 0.0, c.initial);
  const auto zeta_of = [&c](const Eigen::VectorXd& st) {
    const Eigen::VectorXd E = design::tracking_error(st.segment(1, 1), st.segment(0, 1));
    return stability::compound_error_vector(
        stability::compound_error(E, st.segment(2, 1), c.ideal, benchmark::first_order_shl_estimate(c, st)));
  };
  const auto blocks = [](const Eigen::VectorXd& z, double& e, double& et, double& zt) {
    e = std::abs(z(0));
    et = std::abs(z(1));
    zt = z.tail(z.size() - 2).norm();
  };
  const Eigen::VectorXd zeta0 = zeta_of(s);
  run.L0 = stability::lyapunov_function(zeta0, ctx.M);
  run.sup_L = run.L0;
  run.sup_zeta = zeta0.norm();
  const long steps = std::lround(o.duration_s / o.step_s),
             hold = std::max(1L, std::lround(o.command_hold_s / o.step_s));
  double y_c = 0.0;
  for (long k = 0; k < steps; ++k) {
    if (k % hold == 0) y_c = draw.next(-o.command_max, o.command_max);
    // The exact dL/dt against its upper bound at the step's start (eps = d = 0 here, so they agree
    // to rounding).
    const Eigen::VectorXd z = zeta_of(s);
    const Eigen::VectorXd mu_s = benchmark::first_order_shl_mu(c, s(0)).tail(1);
    const stability::ClosedLoopSample sample = stability::shl_sample_at(ctx.model, z, mu_s);
    const double ldot = stability::lyapunov_derivative(ctx.model.dynamics, ctx.model.gains, sample).total;
    const double upper = stability::shl_ldot_worst_case(ctx.model, z, mu_s).total;
    run.max_ldot_excess = std::max(run.max_ldot_excess, (ldot - upper) / (1.0 + std::abs(upper)));
    // The bound's claim itself: beyond the level, dL/dt < 0. A step with L above it and
    // dL/dt >= 0 refutes the estimate c* (it is then a point of the set with a larger L).
    if (stability::lyapunov_function(z, ctx.M) > ctx.level * (1.0 + 1e-9) && ldot >= 0.0) ++run.ldot_nonnegative_above;
    s = rk4_step([&c, y_c](const Eigen::VectorXd& x) { return benchmark::first_order_shl_derivative(c, x, y_c); }, s,
                 o.step_s);
    const Eigen::VectorXd zn = zeta_of(s);
    const double L = stability::lyapunov_function(zn, ctx.M), n = zn.norm(), t = static_cast<double>(k + 1) * o.step_s;
    run.sup_L = std::max(run.sup_L, L);
    run.sup_zeta = std::max(run.sup_zeta, n);
    if (!stability::in_omega_alpha(zn, ctx.M, ctx.R, ctx.alpha)) run.inside_omega_alpha = false;
    if (run.entered_s < 0.0 && L <= ctx.level) run.entered_s = t;
    if (run.entered_s >= 0.0) run.sup_L_after = std::max(run.sup_L_after, L);
    if (2 * (k + 1) > steps) run.sup_E_second_half = std::max(run.sup_E_second_half, std::abs(zn(0)));
    if (4 * (k + 1) > 3 * steps) {
      double e = 0.0, et = 0.0, zt = 0.0;
      blocks(zn, e, et, zt);
      run.sup_E = std::max(run.sup_E, e);
      run.sup_E_tilde = std::max(run.sup_E_tilde, et);
      run.sup_Z_tilde = std::max(run.sup_Z_tilde, zt);
      run.sup_zeta_late = std::max(run.sup_zeta_late, n);
      run.sup_L_late = std::max(run.sup_L_late, L);
    }
  }
  // RK4's local error is O(h^5); 1e-9 relative covers it at h = 1 ms on this loop (measured
  // excess 0 at the level sets, the proof check's tolerance).
  constexpr double kRel = 1e-9;
  const bool finite = std::isfinite(run.sup_L) && std::isfinite(run.sup_zeta) && std::isfinite(run.max_ldot_excess);
  run.failure = !std::isfinite(ctx.level)        ? "no bound"
                : !finite                        ? "the run is not finite (RK4 unstable?)"
                : run.max_ldot_excess > kRel     ? "dL/dt above its upper bound"
                : run.ldot_nonnegative_above > 0 ? "dL/dt >= 0 at L above the level: the estimate c* is too low"
                : !run.inside_omega_alpha || run.sup_zeta > ctx.R        ? "left Omega_alpha"
                : run.sup_L > std::max(run.L0, ctx.level) * (1.0 + kRel) ? "L rose above max(L(0), level)"
                : run.sup_L_after > ctx.level * (1.0 + kRel)             ? "left {L <= level} after entering"
                                                                         : "";
  run.contained = run.failure.empty();
  return run;
}

// simulated / bound in the Markdown ("-" without a positive bound).
ReportFact sim_over_bound(double sim, const std::optional<double>& bound) {
  return shown(ReportOptional{
      std::isgreater(bound.value_or(0.0), 0.0) ? std::optional<double>(sim / *bound) : std::nullopt, "-"});
}

// [impl->req~bounds-first-order~1]
ReportDocument first_order_bounds_document(const FirstOrderBoundsOptions& o, const FirstOrderBounds& b) {
  const stability::Theorem1Report& r = b.theorem;
  const stability::DirectBoundResult& d = b.direct;
  const benchmark::FirstOrderShlDesign& g = o.design;
  ContainmentRun late;  // the sups over every run
  bool all_contained = !b.runs.empty(), all_entered = !b.runs.empty();
  for (const ContainmentRun& run : b.runs) {
    late.sup_E = std::max(late.sup_E, run.sup_E);
    late.sup_E_tilde = std::max(late.sup_E_tilde, run.sup_E_tilde);
    late.sup_Z_tilde = std::max(late.sup_Z_tilde, run.sup_Z_tilde);
    late.sup_zeta_late = std::max(late.sup_zeta_late, run.sup_zeta_late);
    late.sup_L_late = std::max(late.sup_L_late, run.sup_L_late);
    all_contained = all_contained && run.contained;
    all_entered = all_entered && run.entered_s >= 0.0;
  }
  const std::optional<double> beta = b.theorem_blocks ? r.quadratic_bound.beta : std::optional<double>(std::nullopt);
  const std::optional<double> c_star = d.exists.holds() ? std::optional<double>(d.c_star) : std::nullopt;
  ReportDocument doc;
  doc.blocks.emplace_back(ReportHeading{1, "Theorem 1 on the first-order exact-SHL case (`req~bounds-first-order~1`)"});
  doc.blocks.emplace_back(ReportRecord{{fact("case", "first-order-exact-shl")}});

  ReportText design;
  design << "Design (`dsn~first-order-shl-case~1`): A_M = -" << fact("design.pole_1_s", g.pole_1_s)
         << " 1/s, Q = " << fact("design.q", g.q) << ", k_obs = " << fact("design.k_obs", g.k_obs)
         << ", Qtilde = " << fact("design.q_tilde", g.q_tilde) << ", n2 = " << fact("design.n2", g.n2)
         << ", Gamma_v = Gamma_w = " << fact("design.gamma", g.gamma) << " I, kappa = " << fact("design.kappa", g.kappa)
         << "; R = " << fact("R", o.R) << ", D: |y| <= " << fact("y_max", b.y_max) << " (mu = (1, y / "
         << fact("design.y_scale", g.y_scale) << ")), eps_m = 0, d_m = 0.";
  doc.blocks.emplace_back(ReportParagraph{design});

  ReportText constants;
  constants << "Constants (closed form): gamma1 = " << fact("constants.gamma1", b.inputs.gamma1)
            << ", gamma2 = " << fact("constants.gamma2", b.inputs.gamma2)
            << ", alpha1 = " << fact("constants.alpha1", b.inputs.alpha1)
            << ", alpha2 = " << fact("constants.alpha2", b.inputs.alpha2)
            << ", ||W* - W0||_F = " << shown(b.inputs.W_minus_W0_norm)
            << ", ||V* - V0||_F = " << shown(b.inputs.V_minus_V0_norm) << "; lambda_min(M) = " << shown(d.lambda_min_M)
            << ", alpha = lambda_min(M) R^2 = " << fact("alpha", r.alpha) << ".";
  doc.blocks.emplace_back(ReportParagraph{constants});

  // The three readings of Theorem 1 and the direct bound.
  ReportTable readings{{"reading", "bound exists", "radius", "level of L", "limsup ||zeta|| <="}, {}};
  ReportRecord readings_detail;
  const auto reading = [&](const std::string& name, const std::string& key, const stability::UltimateBound& u) {
    readings.rows.push_back({name, fact(key + ".exists", ReportVerdict{u.bound_exists}),
                             fact(key + ".lambda", u.lambda), fact(key + ".beta", u.beta),
                             fact(key + ".ultimate_bound", u.ultimate_bound)});
    readings_detail.facts.push_back(fact(key + ".assumption5", ReportVerdict{u.assumption5}));
  };
  reading("Theorem 1, printed eq45", "theorem1.printed", r.printed_bound);
  reading("Theorem 1, repaired (`dsn~eqA7-completion-of-squares~1`)", "theorem1.repaired", r.repaired_bound);
  reading("Theorem 1, quadratic form lambda_H (`dsn~eq45-completion-of-squares~1`)", "theorem1.quadratic_form",
          r.quadratic_bound);
  readings.rows.push_back({"direct (`dsn~direct-ultimate-bound~1`)", fact("direct.exists", ReportVerdict{d.exists}),
                           "-", fact("direct.c_star", c_star), fact("direct.zeta_bound", d.zeta_bound())});
  doc.blocks.emplace_back(readings);
  doc.blocks.emplace_back(readings_detail);

  ReportText estimates;
  estimates << "c* estimates: best of " << fact("direct.rays", o.direct.rays) << " seeded rays "
            << fact("direct.c_sampled", d.c_sampled) << ", Ipopt " << fact("direct.c_ipopt", d.c_ipopt) << " ("
            << shown(d.ipopt_solved) << " of " << shown(d.ipopt.runs.size())
            << " starts solved). Both are lower bounds of the true maximum: c* is an estimate, not a certificate.";
  doc.blocks.emplace_back(ReportParagraph{estimates});
  nlohmann::json ipopt = nlohmann::json::array();
  for (const stability::NlpRun& run : d.ipopt.runs)
    ipopt.push_back({{"status", run.status_name}, {"L", -run.f * d.alpha}});
  doc.blocks.emplace_back(
      ReportRecord{{fact("direct.rays_reaching_R", d.rays_reaching_R), fact("direct.ipopt", ipopt)}});

  // Each block of zeta: Theorem 1's bound on Omega_beta, the direct one on {L <= c*}, the runs.
  ReportTable quantities{{"quantity", "Theorem 1 (Omega_beta)", "direct ({L <= c*})",
                          "simulated sup, last quarter of " + std::to_string(b.runs.size()) + " runs",
                          "simulated / direct", "simulated / Theorem 1"},
                         {}};
  const auto row = [&](const std::string& name, const ReportFact& th, const ReportFact& di, const std::string& sim_key,
                       double sim) {
    quantities.rows.push_back({name, th, di, fact(sim_key, sim),
                               sim_over_bound(sim, std::get<std::optional<double>>(di.value)),
                               sim_over_bound(sim, std::get<std::optional<double>>(th.value))});
  };
  // A block bound, at its key when the level set has its blocks (the JSON's blocks are null otherwise).
  const auto block = [](const std::optional<stability::LevelSetBlockBounds>& bb, const std::string& key,
                        double stability::LevelSetBlockBounds::*f, const std::string& name) {
    return bb ? fact(key + "." + name, std::optional<double>((*bb).*f)) : shown(std::optional<double>());
  };
  using B = stability::LevelSetBlockBounds;
  const std::string th = "theorem1.omega_beta_blocks", di = "direct.blocks";
  row("L", shown(beta), shown(c_star), "simulated_last_quarter.L", late.sup_L_late);
  row("||E||", block(b.theorem_blocks, th, &B::E, "E"), block(b.direct_blocks, di, &B::E, "E"),
      "simulated_last_quarter.E", late.sup_E);
  row("||Etilde||", block(b.theorem_blocks, th, &B::E_tilde, "E_tilde"),
      block(b.direct_blocks, di, &B::E_tilde, "E_tilde"), "simulated_last_quarter.E_tilde", late.sup_E_tilde);
  row("||Ztilde||_F", block(b.theorem_blocks, th, &B::Z_tilde, "Z_tilde"),
      block(b.direct_blocks, di, &B::Z_tilde, "Z_tilde"), "simulated_last_quarter.Z_tilde", late.sup_Z_tilde);
  row("||zeta||", block(b.theorem_blocks, th, &B::zeta, "zeta"), block(b.direct_blocks, di, &B::zeta, "zeta"),
      "simulated_last_quarter.zeta", late.sup_zeta_late);
  doc.blocks.emplace_back(quantities);
  ReportRecord absent_blocks;
  if (!b.theorem_blocks) absent_blocks.facts.push_back(fact(th, nlohmann::json(nullptr)));
  if (!b.direct_blocks) absent_blocks.facts.push_back(fact(di, nlohmann::json(nullptr)));
  doc.blocks.emplace_back(absent_blocks);

  ReportText containment;
  containment << "Containment (each run from Omega_alpha, seeded y(0) and commands |y_c| <= " << shown(o.command_max)
              << " held " << shown(o.command_hold_s) << " s, RK4 at " << shown(o.step_s) << " s for "
              << shown(o.duration_s) << " s): "
              << fact("all_contained", ReportFlag{all_contained, "every run contained", "NOT every run contained"})
              << fact("all_entered", ReportFlag{all_entered, ", every run entered {L <= c*}",
                                                ", not every run entered {L <= c*} by its end"})
              << ".";
  doc.blocks.emplace_back(ReportParagraph{containment});
  ReportTable runs{
      {"seed", "y(0)", "L(0)", "sup L", "entered {L <= c*} at (s)", "sup L after", "sup ||zeta||", "contained"}, {}};
  ReportRecord runs_detail{{fact("runs", nlohmann::json::array())}};
  for (std::size_t i = 0; i < b.runs.size(); ++i) {
    const ContainmentRun& run = b.runs[i];
    const std::string k = "runs." + std::to_string(i) + ".";
    ReportText contained(fact(k + "contained", ReportFlag{run.contained, "yes", "NO: "}));
    contained << fact(k + "failure", run.failure);  // "" when contained
    runs.rows.push_back({fact(k + "seed", run.seed), fact(k + "y0", run.y0), fact(k + "L0", run.L0),
                         fact(k + "sup_L", run.sup_L), fact(k + "entered_s", run.entered_s),
                         fact(k + "sup_L_after", run.sup_L_after), fact(k + "sup_zeta", run.sup_zeta), contained});
    for (ReportFact f :
         {fact(k + "max_ldot_excess", run.max_ldot_excess),
          fact(k + "ldot_nonnegative_above_level", run.ldot_nonnegative_above),
          fact(k + "sup_E_last_quarter", run.sup_E), fact(k + "sup_E_second_half", run.sup_E_second_half),
          fact(k + "sup_E_tilde_last_quarter", run.sup_E_tilde), fact(k + "sup_Z_tilde_last_quarter", run.sup_Z_tilde),
          fact(k + "sup_zeta_last_quarter", run.sup_zeta_late), fact(k + "sup_L_last_quarter", run.sup_L_late)})
      runs_detail.facts.push_back(f);
  }
  doc.blocks.emplace_back(runs_detail);
  doc.blocks.emplace_back(runs);

  const stability::LyapunovDerivative at = stability::shl_ldot_worst_case(ldot_model(b.c), d.argmax.zeta, d.argmax.s);
  ReportText argmax;
  argmax << "Where the bound of dL/dt is >= 0 at the largest L: |E| = " << shown(std::abs(d.argmax.zeta(0)))
         << ", |Etilde| = " << shown(std::abs(d.argmax.zeta(1)))
         << ", ||Ztilde||_F = " << shown(d.argmax.zeta.tail(d.argmax.zeta.size() - 2).norm())
         << ", mu_2 = " << shown(d.argmax.s) << "; eqA3's terms there: reference " << shown(at.reference)
         << ", observer " << shown(at.observer) << ", weight cross " << shown(at.weight_cross) << ", residual "
         << shown(at.residual) << ", feedback " << shown(at.feedback) << ", sigma-mod W " << shown(at.sigma_mod_w)
         << ", sigma-mod V " << shown(at.sigma_mod_v) << ".";
  doc.blocks.emplace_back(ReportParagraph{argmax});
  return doc;
}

}  // namespace

// [impl->req~bounds-first-order~1]
stability::Theorem1Inputs first_order_theorem_inputs(const benchmark::FirstOrderShlCase& c, double R, double y_max) {
  const double W_star = c.ideal.W.norm(), V_star = c.ideal.V.norm();
  const double mu_max = std::sqrt(1.0 + std::pow(y_max / c.choices.y_scale, 2));
  const nn::ApproximationBoundConstants ac = nn::approximation_bound_constants(c.choices.n2, W_star, 0.0);
  const nn::ResidualBoundConstants gc =
      nn::residual_bound_constants({c.potentials.maxCoeff(), mu_max, V_star, W_star, 0.0, c.choices.n2});
  stability::Theorem1Inputs t;
  stability::set_linear_design(t, c.model, c.gains, c.observer);
  stability::set_adaptation_gains(t, c.adaptation);
  t.Q = c.Q;
  t.Q_tilde = c.Q_tilde;
  t.alpha1 = ac.alpha1;
  t.alpha2 = ac.alpha2;
  t.gamma1 = gc.gamma1;
  t.gamma2 = gc.gamma2;
  t.W_minus_W0_norm = (c.ideal.W - c.initial.W).norm();
  t.V_minus_V0_norm = (c.ideal.V - c.initial.V).norm();
  t.R = R;
  return t;
}

// [impl->req~bounds-first-order~1]
FirstOrderBounds first_order_bounds(const FirstOrderBoundsOptions& o) {
  if (!std::isgreater(o.R, 0.0) || !std::isgreaterequal(o.command_max, 0.0) ||
      !std::isgreaterequal(o.initial_max, 0.0) || o.trajectories < 0 || !std::isgreater(o.duration_s, 0.0) ||
      !std::isgreater(o.step_s, 0.0) || !std::isgreater(o.command_hold_s, 0.0)) {
    throw Error(
        "first-order bounds (req~bounds-first-order~1): R, the step and the durations must be positive, the "
        "amplitudes and the number of runs non-negative");
  }
  FirstOrderBounds out{benchmark::first_order_shl_case(o.design), {}, {}, {}, {}, {}, {}, o.R + o.command_max};
  out.inputs = first_order_theorem_inputs(out.c, o.R, out.y_max);
  out.theorem = stability::theorem1(out.inputs);
  const stability::ShlLdotModel model = ldot_model(out.c);
  const double s_max = out.y_max / out.c.choices.y_scale;
  const Eigen::VectorXd s_lower = Eigen::VectorXd::Constant(1, -s_max), s_upper = Eigen::VectorXd::Constant(1, s_max);
  const stability::DirectBoundProblem problem{out.theorem.M,
                                              o.R,
                                              s_lower,
                                              s_upper,
                                              stability::shl_ldot_upper_bound(model),
                                              stability::shl_structural_starts(model, s_lower, s_upper)};
  out.direct = stability::direct_ultimate_bound(problem, o.direct);
  const stability::LyapunovWeights w =
      stability::lyapunov_weights(out.c.P, out.c.P_tilde, out.c.adaptation.Gamma_w, out.c.adaptation.Gamma_v);
  if (out.theorem.quadratic_bound.beta && out.theorem.quadratic_bound.assumption5.holds())
    out.theorem_blocks = stability::level_set_block_bounds(w, *out.theorem.quadratic_bound.beta);
  if (out.direct.exists.holds()) out.direct_blocks = stability::level_set_block_bounds(w, out.direct.c_star);
  const double level = out.direct.exists.holds() ? out.direct.c_star
                       : out.theorem_blocks      ? *out.theorem.quadratic_bound.beta
                                                 : std::numeric_limits<double>::infinity();
  const RunContext ctx{out.c, out.theorem.M, model, o.R, out.theorem.alpha, level};
  for (int i = 0; i < o.trajectories; ++i) out.runs.push_back(fly(ctx, o, o.seed + static_cast<std::uint64_t>(i)));
  return out;
}

// [impl->req~bounds-first-order~1]
BoundsReport first_order_bounds_report(const FirstOrderBoundsOptions& o) {
  const ReportDocument doc = first_order_bounds_document(o, first_order_bounds(o));
  return {report_markdown(doc), report_json(doc)};
}

// [impl->dsn~thm1-gain-scan~1]
std::vector<GainScanCell> first_order_gain_scan(const FirstOrderBoundsOptions& options,
                                                const std::vector<double>& kappas, const std::vector<double>& gammas) {
  std::vector<GainScanCell> out;
  for (const double kappa : kappas) {
    for (const double gamma : gammas) {
      FirstOrderBoundsOptions o = options;
      o.design.kappa = kappa;
      o.design.gamma = gamma;
      o.trajectories = 1;
      const FirstOrderBounds b = first_order_bounds(o);
      GainScanCell cell{kappa,
                        gamma,
                        b.theorem.quadratic.h,
                        std::nullopt,
                        b.direct.zeta_bound(),
                        b.runs.front().sup_E_second_half,
                        b.runs.front().contained,
                        b.runs.front().entered_s >= 0.0,
                        b.runs.front().failure};
      if (b.theorem_blocks) cell.theorem_zeta = b.theorem_blocks->zeta;
      out.push_back(cell);
    }
  }
  return out;
}

std::string gain_scan_csv(const std::vector<GainScanCell>& cells) {
  const auto value = [](const std::optional<double>& v) { return v ? shortest_number(*v) : std::string("nan"); };
  std::string csv =
      "case,status,kappa,gamma,lambda_min_H,theorem_zeta_bound,direct_zeta_bound,sup_E_late,contained,"
      "departed,error\n";
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const GainScanCell& c = cells[i];
    csv.append(std::to_string(i))
        .append(",ok,")
        .append(shortest_number(c.kappa))
        .append(",")
        .append(shortest_number(c.gamma))
        .append(",")
        .append(shortest_number(c.lambda_min_H))
        .append(",")
        .append(value(c.theorem_zeta))
        .append(",")
        .append(value(c.direct_zeta))
        .append(",")
        .append(shortest_number(c.sup_E_late))
        .append(",")
        .append(c.contained ? "1" : "0")
        .append(",0,\n");
  }
  return csv;
}

std::string gain_scan_markdown(const std::vector<GainScanCell>& cells) {
  std::vector<double> kappas, gammas;
  for (const GainScanCell& c : cells) {
    if (std::find(kappas.begin(), kappas.end(), c.kappa) == kappas.end()) kappas.push_back(c.kappa);
    if (std::find(gammas.begin(), gammas.end(), c.gamma) == gammas.end()) gammas.push_back(c.gamma);
  }
  ReportDocument doc;
  const auto table = [&](const std::string& title, const auto& field) {
    doc.blocks.emplace_back(ReportParagraph{title});
    ReportTable t{{"kappa \\ gamma"}, {}};
    for (const double g : gammas) t.header.emplace_back(shown(g));
    for (const double k : kappas) {
      std::vector<ReportText> row{shown(k)};
      for (const double g : gammas) {
        for (const GainScanCell& c : cells)
          if (c.kappa == k && c.gamma == g) row.push_back(field(c));
      }
      t.rows.push_back(row);
    }
    doc.blocks.emplace_back(t);
  };
  table("lambda_min(H), the quadratic form's margin (Theorem 1's lambda_H exists where it is > 0):",
        [](const GainScanCell& c) { return ReportText(shown(c.lambda_min_H)); });
  table("limsup ||zeta|| by Theorem 1 (lambda_H, on Omega_beta) / by the direct bound (none: no bound):",
        [](const GainScanCell& c) {
          ReportText cell(shown(c.theorem_zeta));
          cell << " / " << shown(c.direct_zeta);
          return cell;
        });
  table("simulated sup |E| over the second half of one seeded run; contained (no invariant of the bound violated):",
        [](const GainScanCell& c) {
          ReportText cell(shown(c.sup_E_late));
          cell << (!c.contained ? " NO: " + c.failure : c.entered ? " yes" : " yes, not yet in {L <= c*} at the end");
          return cell;
        });
  return "\n" + report_markdown(doc);
}

}  // namespace andi::sim
