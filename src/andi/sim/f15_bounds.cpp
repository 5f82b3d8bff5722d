#include "andi/sim/f15_bounds.hpp"

#include <cmath>

#include "andi/design/f15_channels.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/report_document.hpp"
#include "andi/flightcontrol/f15_adaptation.hpp"
#include "andi/nn/approximation_error.hpp"
#include "andi/nn/input_history.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/core/require.hpp"

namespace andi::sim {
namespace {

namespace fc = flightcontrol;

constexpr const char* kChannelNames[3] = {"p_s", "alpha", "beta"};

// The window of the sim1 samples: up to the doublet's reversal at 8 s, after which the adaptive
// run departs laterally (dsn~sim1-lateral-margin~1) and its samples would stretch D over the
// departure (dsn~bounds-f15-constants~1).
constexpr double kSim1WindowEnd_s = 8.0;

// The replay runs the controller's own functions on the same inputs in the same order, so it
// reproduces nu_ad to rounding; anything above a few ulps of |nu_ad| means a different mu or
// different weights.
constexpr double kReplayTolerance = 1e-12;

// Worst-case sampling for the Ipopt starts (residual_worst_case).
constexpr int kWorstCaseSamples = 200;

// The design search's starts per channel and reading: the paper's design and 5 seeded points of
// the box, as for the benchmark (bounds_case.cpp).
constexpr int kDesignSearchStarts = 6;

// The controller's per-channel linear design: the channel's reference model, the channel's block
// of the Q of eq32 (eq74 and the roll weight), the same observer speed and stepping
// (dsn~eq37-per-channel~1; the block-diagonal design of f15_controller.cpp, one block at a time).
std::vector<design::LinearDesign> channel_designs(const fc::F15ControllerConfig& c) {
  const auto& p = c.reference;
  const Eigen::MatrixXd Q = design::f15_lyapunov_weight(c.roll_lyapunov_weight, p);
  const design::ChannelModel models[3] = {design::ChannelModel::first_order(p.roll_time_constant),
                                          design::ChannelModel::second_order(p.omega_n, p.zeta),
                                          design::ChannelModel::second_order(p.omega_n, p.zeta)};
  std::vector<design::LinearDesign> out;
  Eigen::Index offset = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Index r = models[i].order();
    out.push_back(design::linear_design({models[i]}, Q.block(offset, offset, r, r), c.observer_speed, c.frame_s,
                                        design::ObserverStepping::zero_order_hold));
    offset += r;
  }
  return out;
}

struct Extent {
  Eigen::VectorXd lower, upper;
  void add(const Eigen::VectorXd& v) {
    if (lower.size() == 0) {
      lower = upper = v;
      return;
    }
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
};

// eq45's readings with their constants as facts under `prefix` (the JSON's "theorem" object); a
// verdict reads "holds (margin)" in the F-15 tables.
void completion_facts(ReportFactSet& s, const std::string& prefix, const stability::CompletionOfSquares& c,
                      const stability::UltimateBound& b) {
  s.add(fact(prefix + "Lambda_sq.0", c.Lambda1_sq));
  s.add(fact(prefix + "Lambda_sq.1", c.Lambda2_sq));
  s.add(fact(prefix + "Lambda_sq.2", c.Lambda3_sq));
  s.add(fact(prefix + "c0", c.c0));
  s.add(fact(prefix + "lambda", b.lambda));
  s.add(fact(prefix + "ultimate_bound", b.ultimate_bound));
  s.add(fact(prefix + "bound_exists", ReportVerdict{b.bound_exists, VerdictText::outcome_margin}));
  s.add(fact(prefix + "assumption5", ReportVerdict{b.assumption5, VerdictText::outcome_margin}));
}

ReportFactSet theorem_facts(const std::string& prefix, const stability::Theorem1Report& t) {
  ReportFactSet s;
  s.add(fact(prefix + "p_a", t.constants.p_a));
  s.add(fact(prefix + "k_em", t.constants.k_em));
  s.add(fact(prefix + "kappa_a", t.constants.kappa_a));
  s.add(fact(prefix + "lambda_min_Q", t.constants.lambda_min_Q));
  s.add(fact(prefix + "lambda_min_Q_tilde", t.constants.lambda_min_Q_tilde));
  s.add(fact(prefix + "K0", t.constants.K0));
  s.add(fact(prefix + "c1", t.chi.c1));
  s.add(fact(prefix + "c2", t.chi.c2));
  s.add(fact(prefix + "alpha_eq40", t.alpha));
  completion_facts(s, prefix + "printed.", t.printed, t.printed_bound);
  completion_facts(s, prefix + "repaired.", t.repaired, t.repaired_bound);
  s.add(fact(prefix + "quadratic_form.h", t.quadratic.h));
  s.add(fact(prefix + "quadratic_form.lambda", t.quadratic_bound.lambda));
  s.add(fact(prefix + "quadratic_form.ultimate_bound", t.quadratic_bound.ultimate_bound));
  s.add(fact(prefix + "quadratic_form.bound_exists",
             ReportVerdict{t.quadratic_bound.bound_exists, VerdictText::outcome_margin}));
  s.add(fact(prefix + "observer_error_stable", ReportVerdict{t.observer_error_stable, VerdictText::outcome_margin}));
  return s;
}

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-f15-constants~1]
ReportDocument f15_bounds_document(const F15BoundsOptions& options, const std::string& name,
                                   const F15RunSamples& samples, const std::array<F15ChannelBounds, 3>& channels) {
  ReportDocument doc;
  ReportText heading;
  heading << "Theorem 1 for `" << fact("case", name) << "`, per channel (dsn~eq37-per-channel~1)";
  doc.blocks.emplace_back(ReportHeading{1, heading});
  ReportText intro;
  intro
      << "The F-15 has no known ideal weights; the constants come from the run (dsn~bounds-f15-constants~1): samples "
         "t = 0 .. "
      << fact("window_end_s", samples.window_end_s) << " s (" << fact("channels.0.samples", channels[0].samples)
      << " frames; max |beta| " << fact("max_abs_beta_deg", samples.max_abs_beta_deg) << " deg in the window"
      << (options.scenario == F15Case::sim1 && options.until_s < 0.0
              ? "; sim1 is cut at the doublet's reversal, before the lateral departure of dsn~sim1-lateral-margin~1"
              : "")
      << "). Per channel: W* fitted by least squares to the logged Delta with V* = V0 (the controller's), eps_m = the "
         "fit's largest residual over the samples (a LOWER bound on the true eps_m over D), D = the box of the run's "
         "23 NN inputs, Qtilde = I, d_m = 0. Networks replayed beside the controller: nu_ad reproduced to "
      << fact("replay_gap", samples.replay_gap) << " (relative).";
  doc.blocks.emplace_back(ReportParagraph{intro});

  std::vector<ReportFactSet> theorems, theorems_ipopt;
  ReportRecord detail;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const F15ChannelBounds& b = channels[i];
    const std::string c = "channels." + std::to_string(i) + ".";
    theorems.push_back(theorem_facts(c + "theorem.", b.theorem));
    // The theorem with Ipopt's constants: none without them, null in the JSON when not evaluated.
    theorems_ipopt.push_back(b.theorem_ipopt ? theorem_facts(c + "worst_case_constants.theorem.", *b.theorem_ipopt)
                                             : ReportFactSet{});
    if (b.worst && !b.theorem_ipopt)
      detail.facts.push_back(fact(c + "worst_case_constants.theorem", nlohmann::json(nullptr)));
    if (i > 0) detail.facts.push_back(fact(c + "samples", b.samples));
    for (ReportFact f :
         {fact(c + "domain.lower", b.domain.lower), fact(c + "domain.upper", b.domain.upper),
          fact(c + "constants.alpha1", b.inputs.alpha1), fact(c + "constants.d_m", b.inputs.d_m),
          fact(c + "radius.exists", b.radius.exists), fact(c + "radius.R", b.radius.R),
          fact(c + "radius.room", b.radius.room), fact(c + "quadratic_form_obstructed", b.quadratic_form_obstructed)})
      detail.facts.push_back(f);
    if (b.design_search) detail.facts.push_back(fact(c + "design_search", search_json(*b.design_search)));
  }

  ReportTable fits{{"channel", "r", "fit: eps_m (max residual)", "RMS residual / RMS Delta", "rank", "||W*||_F",
                    "||V*||_F", "mu_max", "gamma1", "gamma2", "alpha2", "R"},
                   {}};
  ReportTable readings{{"channel", "repaired Lambda1^2, Lambda2^2, Lambda3^2", "repaired bound", "printed bound",
                        "quadratic form h", "quadratic-form bound", "Assumption 5 (repaired)"},
                       {}};
  ReportTable errors{{"channel", "ultimate bound (repaired / quadratic form)", "sim sup ||E||", "sim sup ||Etilde||",
                      "sim sup ||Ztilde||_F", "sim sup ||zeta||"},
                     {}};
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const F15ChannelBounds& b = channels[i];
    const std::string c = "channels." + std::to_string(i) + ".", th = c + "theorem.";
    ReportFactSet& t = theorems[i];
    ReportText rms(fact(c + "fit.rms_residual", b.fit.rms_residual));
    rms << " / " << fact(c + "fit.rms_Delta", b.fit.rms_target);
    ReportText R(fact(c + "R", b.theorem.R));
    R << fact(c + "R_from_domain", ReportFlag{b.R_from_domain, " (eq39 from D)", " (sup ||zeta||: no ball in D)"});
    fits.rows.push_back({fact(c + "channel", b.channel), fact(c + "relative_degree", b.order),
                         fact(c + "fit.eps_m_lower_bound", b.fit.max_residual), rms, fact(c + "fit.rank", b.fit.rank),
                         fact(c + "constants.W_star", b.W_star), fact(c + "constants.V_star", b.V_star),
                         fact(c + "constants.mu_max", b.mu_max), fact(c + "constants.gamma1", b.inputs.gamma1),
                         fact(c + "constants.gamma2", b.inputs.gamma2), fact(c + "constants.alpha2", b.inputs.alpha2),
                         R});
    ReportText lambdas(t.take(th + "repaired.Lambda_sq.0"));
    lambdas << ", " << t.take(th + "repaired.Lambda_sq.1") << ", " << t.take(th + "repaired.Lambda_sq.2");
    readings.rows.push_back({shown(b.channel), lambdas, t.take(th + "repaired.bound_exists"),
                             t.take(th + "printed.bound_exists"), t.take(th + "quadratic_form.h"),
                             t.take(th + "quadratic_form.bound_exists"), t.take(th + "repaired.assumption5")});
    ReportText ultimate(t.take(th + "repaired.ultimate_bound"));
    ultimate << " / " << t.take(th + "quadratic_form.ultimate_bound");
    errors.rows.push_back({shown(b.channel), ultimate, fact(c + "simulated.sup_E", b.sup_E),
                           fact(c + "simulated.sup_Etilde", b.sup_E_tilde),
                           fact(c + "simulated.sup_Ztilde", b.sup_Z_tilde),
                           fact(c + "simulated.sup_zeta", b.sup_zeta)});
  }
  doc.blocks.emplace_back(fits);
  doc.blocks.emplace_back(readings);
  doc.blocks.emplace_back(errors);

  if (options.ipopt_starts > 0) {
    doc.blocks.emplace_back(ReportHeading{
        2, "gamma1, gamma2, alpha2 by Ipopt over D and ||Ztilde||_F <= R (dsn~eq45-worst-case-constants~1)"});
    ReportTable worst{
        {"channel", "gamma1 Ipopt (status, converged)", "sampled", "gamma2", "alpha2 Ipopt (status, converged)",
         "sampled", "repaired bound with them", "quadratic-form bound with them"},
        {}};
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const F15ChannelBounds& b = channels[i];
      const auto& w = *b.worst;
      const std::string c = "channels." + std::to_string(i) + ".worst_case_constants.", th = c + "theorem.";
      const auto search = [&c](const std::string& name, const stability::MultiStart& m, double value) {
        ReportText cell(fact(c + name, converged_value(m, value)));
        const std::string k = name == "gamma1" ? "gamma_" : "alpha_";
        cell << " (" << fact(c + k + "status", m.best.status_name) << ", " << fact(c + k + "converged", m.converged)
             << " of " << shown(m.runs.size()) << ")";
        return cell;
      };
      ReportFactSet& t = theorems_ipopt[i];
      worst.rows.push_back(
          {shown(b.channel), search("gamma1", w.gamma_search, w.gamma1), fact(c + "gamma1_sampled", w.gamma1_sampled),
           fact(c + "gamma2", w.gamma2), search("alpha2", w.alpha_search, w.alpha2),
           fact(c + "alpha2_sampled", w.alpha2_sampled),
           b.theorem_ipopt ? ReportText(t.take(th + "repaired.bound_exists")) : ReportText("not evaluated"),
           b.theorem_ipopt ? ReportText(t.take(th + "quadratic_form.bound_exists")) : ReportText("not evaluated")});
    }
    doc.blocks.emplace_back(worst);
    doc.blocks.emplace_back(ReportParagraph{
        "Ipopt's maxima are local: they bound the suprema from below (not a certificate), and are shown only for runs "
        "that converged."});
    doc.blocks.emplace_back(
        ReportHeading{2, "Design search per channel (dsn~thm1-design-search~1, dsn~bounds-f15-design-search~1)"});
    doc.blocks.emplace_back(ReportParagraph{
        "The quadratic form's radius, searched over each channel's diagonal Q, Qtilde and k_obs with the closed-form "
        "constants of the first table held fixed. Those constants were fitted to the run of the controller's own "
        "design, so a design found here is one the theorem bounds for these constants, not one that has flown. The "
        "printed and repaired readings are not searched: Lambda_1^2 <= 0 for every design of this form "
        "(dsn~thm1-readings-by-relative-degree~1, (1))."});
    ReportList searches;
    for (const auto& b : channels) {
      ReportText item(b.channel + ": ");
      if (b.design_search) {
        item << b.design_search->summary;
      } else {
        item << "not searched: relative degree " << shown(b.order)
             << " with a_1^2 + .. + a_(r-1)^2 >= 1, so H22 <= 0 for every design "
                "(dsn~thm1-readings-by-relative-degree~1, (2))";
      }
      searches.items.push_back(item);
    }
    doc.blocks.emplace_back(searches);
  }
  for (ReportFactSet& t : theorems) doc.blocks.emplace_back(t.rest());
  for (ReportFactSet& t : theorems_ipopt) doc.blocks.emplace_back(t.rest());
  doc.blocks.emplace_back(detail);

  doc.blocks.emplace_back(ReportHeading{2, "Every quantity, per channel (closed-form constants)"});
  for (const auto& b : channels) {
    doc.blocks.emplace_back(ReportHeading{3, b.channel});
    doc.blocks.emplace_back(ReportCode{stability::format_report(b.theorem)});
  }
  doc.trailing_blank_line = true;
  return doc;
}

}  // namespace

// [impl->dsn~bounds-f15-constants~1]
OutputLayerFit fit_output_layer(const Eigen::VectorXd& activation_potentials, const Eigen::MatrixXd& V,
                                const std::vector<Eigen::VectorXd>& mu, const std::vector<double>& target) {
  if (mu.empty() || mu.size() != target.size()) {
    throw Error(
        "bounds (dsn~bounds-f15-constants~1): the fit needs as many targets as NN inputs and at least one, got " +
        std::to_string(mu.size()) + " inputs and " + std::to_string(target.size()) + " targets");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(mu.size()), n2 = V.cols();
  Eigen::MatrixXd S(n, n2 + 1);  // row k: sigmabar(V^T mu_k)^T (eq11)
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    S.row(k) = nn::hidden_layer(activation_potentials, V.transpose() * mu[ks]).sigma_bar.transpose();
    require_finite<Error>(target[ks], "bounds (dsn~bounds-f15-constants~1)", "fit target");
    y(k) = target[ks];
  }
  // The rank is decided against rounding of the whole matrix: a pivot counts when it exceeds
  // eps * max(rows, cols) times the largest (LAPACK's and NumPy's least-squares default). Eigen's
  // default, eps * min(rows, cols), is below the rounding of a Householder sweep over thousands
  // of rows: with V0 = 0 (rank 1 exactly) it counted a pivot of rounding and gave ||W|| ~ 1e11.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(S.rows(), S.cols());
  cod.setThreshold(Eigen::NumTraits<double>::epsilon() * static_cast<double>(std::max(S.rows(), S.cols())));
  cod.compute(S);
  OutputLayerFit fit;
  fit.weights.V = V;
  fit.weights.W = cod.solve(y);
  fit.rank = cod.rank();
  const Eigen::VectorXd residual = y - S * fit.weights.W;
  fit.max_residual = residual.cwiseAbs().maxCoeff();
  fit.rms_residual = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  fit.rms_target = std::sqrt(y.squaredNorm() / static_cast<double>(n));
  return fit;
}

// [impl->dsn~bounds-f15-constants~1]
F15RunSamples f15_run_samples(const F15RunOptions& options, double until_s) {
  if (!options.adaptation) {
    throw Error("bounds (req~bounds-report~1): " + scenario_label(options) +
                " flies without the networks; Theorem 1 is about the adaptive loop");
  }
  F15RunSamples out;
  out.options = options;
  std::optional<nn::InputHistory> history;
  std::array<nn::ShlWeights, 3> weights;
  std::array<Eigen::Index, 3> offset{};
  F15RunOptions run_options = options;
  run_options.on_frame = [&](const F15FrameSignals& s) {
    const fc::F15ControllerConfig& c = s.controller.config();
    const double g = c.onboard.gravity_m_s2;
    const Eigen::VectorXd nn_now = fc::nn_measurements(s.measurements, fc::stage_states(s.measurements, g)).vector();
    if (!history) {
      // The controller's networks (seeds of its constructor), at rest at the trim.
      for (std::size_t i = 0; i < 3; ++i) {
        const int ch = static_cast<int>(i);
        out.networks[i] = fc::channel_network(c.table1, ch, c.seed + i, c.seed + 1000 + i, c.v0_scale);
        weights[i] = out.networks[i].initial;
      }
      out.designs = channel_designs(c);
      out.observer_speed = c.observer_speed;
      offset = {0, out.designs[0].reference.r.total(),
                out.designs[0].reference.r.total() + out.designs[1].reference.r.total()};
      const Eigen::Vector3d trim_controls(s.trim_effectors[fc::effector::aileron],
                                          s.trim_effectors[fc::effector::stabilator],
                                          s.trim_effectors[fc::effector::rudder]);
      history.emplace(fc::f15_input_layout(c.table1.delay_s), nn_now, trim_controls);
    }
    const Eigen::VectorXd mu = history->assemble(nn_now);
    const Eigen::RowVectorXd r = nn::training_signal(s.frame.E_hat, s.controller.design().P, s.controller.design().B);
    const bool recorded = until_s <= 0.0 || s.t_s <= until_s;
    const Eigen::VectorXd E_tilde = s.E - s.frame.E_hat;
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Index ii = static_cast<Eigen::Index>(i);
      const nn::NetworkEvaluation at = nn::evaluate(out.networks[i].activation_potentials, weights[i], mu);
      const double logged = s.frame.nu_ad(ii);
      out.replay_gap = std::max(out.replay_gap, std::abs(at.nu_ad(0) - logged) / (1.0 + std::abs(logged)));
      if (recorded) {
        F15ChannelSamples& ch = out.channels[i];
        const Eigen::Index r_i = out.designs[i].reference.r.total();
        ch.mu.push_back(mu);
        ch.Delta.push_back(s.Delta(ii));
        ch.E.push_back(s.E.segment(offset[i], r_i));
        ch.E_tilde.push_back(E_tilde.segment(offset[i], r_i));
        ch.estimate.push_back(weights[i]);
        ch.y_M.push_back(s.frame.y_M.segment(offset[i], r_i));
        ch.ybar.push_back(ch.y_M.back() - ch.E.back());
      }
      // eq13 per channel, as the controller steps it.
      weights[i] = nn::euler_step(
          weights[i],
          nn::weight_rates(mu, at, r.segment(ii, 1), weights[i], out.networks[i].initial, out.networks[i].gains),
          c.frame_s);
    }
    if (recorded) {
      out.window_end_s = s.t_s;
      out.max_abs_beta_deg =
          std::max(out.max_abs_beta_deg, std::abs(aircraft::units::deg_from_rad(s.measurements.beta_rad)));
    }
    history->push(nn_now, s.frame.u_e);
  };
  run_f15(run_options);
  if (!std::islessequal(out.replay_gap, kReplayTolerance)) {
    throw Error("bounds (dsn~bounds-f15-constants~1): the replayed networks depart from the controller's nu_ad by " +
                report_number(out.replay_gap) + " (relative)");
  }
  return out;
}

// [impl->dsn~bounds-f15-constants~1]
// [impl->dsn~eq37-per-channel~1]
F15ChannelBounds f15_channel_bounds(const F15RunSamples& samples, std::size_t channel,
                                    const F15ChannelAnalysis& analysis) {
  if (channel >= samples.channels.size()) {
    throw Error("bounds (dsn~eq37-per-channel~1): channel " + std::to_string(channel) +
                " does not exist (the F-15 has " + std::to_string(samples.channels.size()) + ": p_s, alpha, beta)");
  }
  const F15ChannelSamples& ch = samples.channels[channel];
  const nn::AdaptiveElement& net = samples.networks[channel];
  const design::LinearDesign& d = samples.designs[channel];
  F15ChannelBounds b;
  b.channel = kChannelNames[channel];
  b.order = d.reference.r.total();
  b.samples = ch.mu.size();
  b.fit = fit_output_layer(net.activation_potentials, net.initial.V, ch.mu, ch.Delta);
  const double eps_m = b.fit.max_residual;

  // D: the box of the run's NN inputs, in mu's own units (input scale 1).
  Extent inputs, outputs, references;
  for (std::size_t k = 0; k < ch.mu.size(); ++k) {
    inputs.add(ch.mu[k].tail(ch.mu[k].size() - 1));
    outputs.add(ch.ybar[k]);
    references.add(ch.y_M[k]);
  }
  b.domain = {inputs.lower, inputs.upper, Eigen::VectorXd::Ones(inputs.lower.size())};
  b.mu_max = std::sqrt(1.0 + inputs.lower.cwiseAbs().cwiseMax(inputs.upper.cwiseAbs()).squaredNorm());
  b.W_star = b.fit.weights.W.norm();
  b.V_star = b.fit.weights.V.norm();
  const Eigen::Index n2 = net.initial.V.cols();

  // The closed forms of eq16 and eq18 (nn/approximation_error) with the fitted W*, V* = V0, eps_m.
  stability::Theorem1Inputs& in = b.inputs;
  stability::set_linear_design(in, d.reference, d.gains, d.observer);
  stability::set_adaptation_gains(in, net.gains);
  in.Q = -(d.reference.A_M.transpose() * d.P + d.P * d.reference.A_M);
  in.Q = 0.5 * (in.Q + in.Q.transpose());
  in.Q_tilde = Eigen::MatrixXd::Identity(b.order, b.order);
  const nn::ResidualBoundConstants gammas =
      nn::residual_bound_constants({net.activation_potentials.maxCoeff(), b.mu_max, b.V_star, b.W_star, eps_m, n2});
  const nn::ApproximationBoundConstants alphas = nn::approximation_bound_constants(n2, b.W_star, eps_m);
  in.gamma1 = gammas.gamma1;
  in.gamma2 = gammas.gamma2;
  in.alpha1 = alphas.alpha1;
  in.alpha2 = alphas.alpha2;
  in.d_m = 0.0;
  in.W_minus_W0_norm = (b.fit.weights.W - net.initial.W).norm();
  in.V_minus_V0_norm = 0.0;  // V* = V0 by the fit's construction
  in.R = 1.0;                // M does not depend on R

  // The simulated norms of zeta's blocks with the fitted ideal weights.
  for (std::size_t k = 0; k < ch.mu.size(); ++k) {
    const double z = nn::weight_error_norm(b.fit.weights.W - ch.estimate[k].W, b.fit.weights.V - ch.estimate[k].V);
    b.sup_E = std::max(b.sup_E, ch.E[k].norm());
    b.sup_E_tilde = std::max(b.sup_E_tilde, ch.E_tilde[k].norm());
    b.sup_Z_tilde = std::max(b.sup_Z_tilde, z);
    b.sup_zeta = std::max(b.sup_zeta, std::sqrt(ch.E[k].squaredNorm() + ch.E_tilde[k].squaredNorm() + z * z));
  }

  // eq39 from the box of the channel's outputs over the run (dsn~eq39-radius~1); when the
  // reference reaches that box's edge there is no ball, and R is the run's sup ||zeta||.
  const stability::InputBox output_box{outputs.lower, outputs.upper, Eigen::VectorXd::Ones(outputs.lower.size())};
  const std::uint64_t seed = 100 + channel;
  b.radius = stability::radius_from_domain(stability::theorem1(in).M, output_box, references.lower, references.upper,
                                           {.starts = 4, .seed = seed});
  b.R_from_domain = b.radius.exists && b.radius.R > 0.0;
  in.R = b.R_from_domain ? b.radius.R : b.sup_zeta;
  b.theorem = stability::theorem1(in);

  if (analysis.ipopt_starts > 0) {
    b.worst = stability::residual_worst_case(
        net.activation_potentials, b.fit.weights, b.domain, eps_m, in.R,
        {.samples = kWorstCaseSamples, .starts = analysis.ipopt_starts, .seed = seed + 10});
    // The theorem again only with converged constants (req~robust-ipopt-status~1).
    const std::optional<double> gamma1 = converged_value(b.worst->gamma_search, b.worst->gamma1);
    const std::optional<double> alpha2 = converged_value(b.worst->alpha_search, b.worst->alpha2);
    if (gamma1 && alpha2) {
      stability::Theorem1Inputs in_ipopt = in;
      in_ipopt.gamma1 = *gamma1;
      in_ipopt.gamma2 = b.worst->gamma2;
      in_ipopt.alpha2 = *alpha2;
      b.theorem_ipopt = stability::theorem1(in_ipopt);
    }
  }
  // The design search where a bound can exist (dsn~bounds-f15-design-search~1): the quadratic form
  // on a channel that case (2) of dsn~thm1-readings-by-relative-degree~1 does not obstruct.
  b.quadratic_form_obstructed = stability::quadratic_form_obstructed(d.reference.channels.front());
  if (analysis.design_search && !b.quadratic_form_obstructed) {
    b.design_search =
        stability::search_design(in, d.reference, samples.observer_speed, stability::RadiusReading::quadratic_form,
                                 stability::DesignSearchSpace{}, {.starts = kDesignSearchStarts, .seed = seed + 20});
  }
  return b;
}

// [impl->req~bounds-report~1]
// [impl->dsn~bounds-f15-constants~1]
BoundsReport f15_bounds_report(const F15BoundsOptions& options) {
  F15RunOptions run;
  run.scenario = options.scenario;
  const double until = options.until_s >= 0.0              ? options.until_s
                       : options.scenario == F15Case::sim1 ? kSim1WindowEnd_s
                                                           : 0.0;
  const F15RunSamples samples = f15_run_samples(run, until);
  std::array<F15ChannelBounds, 3> channels;
  // --ipopt-starts 0 is the closed forms only: no design search either (it is Ipopt too).
  const F15ChannelAnalysis analysis{options.ipopt_starts, options.ipopt_starts > 0};
  for (std::size_t i = 0; i < 3; ++i) channels[i] = f15_channel_bounds(samples, i, analysis);

  const ReportDocument doc = f15_bounds_document(options, scenario_label(run), samples, channels);
  return {report_markdown(doc), report_json(doc)};
}

}  // namespace andi::sim
