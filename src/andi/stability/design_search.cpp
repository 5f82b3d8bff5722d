#include "andi/stability/design_search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "andi/core/number_text.hpp"
#include "andi/design/observer.hpp"
#include "andi/nn/shl_network.hpp"

namespace andi::stability {
namespace {

std::string vec(const Eigen::VectorXd& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + six_digits(v(i));
  return s + ")";
}

// theta = (log10 diag Q, log10 diag Qtilde, log10 k_obs).
struct Design {
  Eigen::VectorXd q, q_tilde;
  double k_obs = 0.0;
};
Design design_at(const Eigen::VectorXd& theta, Eigen::Index r_t) {
  const auto pow10 = [](const Eigen::VectorXd& v) {
    return Eigen::VectorXd(v.unaryExpr([](double x) { return std::pow(10.0, x); }));
  };
  return {pow10(theta.head(r_t)), pow10(theta.segment(r_t, r_t)), std::pow(10.0, theta(2 * r_t))};
}

Theorem1Inputs inputs_at(const Theorem1Inputs& base, const design::ReferenceModel& reference, const Design& d) {
  Theorem1Inputs in = base;
  in.Q = d.q.asDiagonal();
  in.Q_tilde = d.q_tilde.asDiagonal();
  in.A_tilde = design::observer_design(reference, d.k_obs).A_tilde;
  return in;
}

// The conditions as smooth pieces whose minimum is the margin: lambda_min of the diagonal Q is the
// smallest q_j and every radicand (and lambda_min(H)) increases with it, so the margin is the
// minimum over j of the piece with lambda_min(Q) = q_j; likewise for Qtilde, and p_a = max(b, b~)
// with radicands that decrease in p_a.
Eigen::VectorXd condition_pieces(const TheoremConstants& k, const Design& d, RadiusReading reading) {
  std::vector<double> pieces;
  if (reading == RadiusReading::repaired) {
    for (const double p_a : {k.b, k.b_tilde}) {
      TheoremConstants c = k;
      c.p_a = p_a;
      pieces.push_back(completion_of_squares(c, CompletionVariant::repaired).Lambda3_sq);
      for (Eigen::Index j = 0; j < d.q.size(); ++j) {
        c.lambda_min_Q = d.q(j);
        pieces.push_back(completion_of_squares(c, CompletionVariant::repaired).Lambda1_sq);
        c.lambda_min_Q_tilde = d.q_tilde(j);
        pieces.push_back(completion_of_squares(c, CompletionVariant::repaired).Lambda2_sq);
      }
    }
  } else {
    for (Eigen::Index i = 0; i < d.q.size(); ++i) {
      for (Eigen::Index j = 0; j < d.q_tilde.size(); ++j) {
        TheoremConstants c = k;
        c.lambda_min_Q = d.q(i);
        c.lambda_min_Q_tilde = d.q_tilde(j);
        pieces.push_back(quadratic_form_bound(c).h);
      }
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(pieces.data(), static_cast<Eigen::Index>(pieces.size()));
}

const UltimateBound& bound_of(const Theorem1Report& r, RadiusReading reading) {
  return reading == RadiusReading::repaired ? r.repaired_bound : r.quadratic_bound;
}

DesignPoint evaluate_design(const Theorem1Inputs& in, const Design& d, RadiusReading reading) {
  const Theorem1Report r = theorem1(in);
  const UltimateBound& u = bound_of(r, reading);
  return {d.q, d.q_tilde, d.k_obs, u.bound_exists.margin, u.lambda, u.ultimate_bound, u.assumption5};
}

// lambda from the constants with the margin t in place of min Lambda_i^2 (or lambda_min(H)).
double radius_for_margin(const TheoremConstants& k, double t, RadiusReading reading) {
  if (reading == RadiusReading::repaired) {
    return std::sqrt(completion_of_squares(k, CompletionVariant::repaired).c0 / t);
  }
  const QuadraticFormBound q = quadratic_form_bound(k);
  const double gn = q.g.norm();
  return (gn + std::sqrt(gn * gn + 4.0 * t * q.K0)) / (2.0 * t);
}

}  // namespace

// [impl->dsn~bounds-f15-design-search~1]
bool quadratic_form_obstructed(const design::ChannelModel& channel) {
  return channel.order() >= 2 && channel.a.head(channel.order() - 1).squaredNorm() >= 1.0;
}

const char* reading_name(RadiusReading r) { return r == RadiusReading::repaired ? "repaired" : "quadratic form"; }

// [impl->dsn~thm1-design-search~1]
DesignSearchResult search_design(const Theorem1Inputs& base, const design::ReferenceModel& reference,
                                 double k_obs_paper, RadiusReading reading, const DesignSearchSpace& space,
                                 const SeededStarts& search) {
  const Eigen::Index r_t = base.A_M.rows(), n = 2 * r_t + 1;
  if (!std::isless(space.log10_q_min, space.log10_q_max) || !std::isgreater(space.k_obs_min, 1.0) ||
      !std::isless(space.k_obs_min, space.k_obs_max) || search.starts < 1) {
    throw StabilityInputError(
        "design search (dsn~thm1-design-search~1): the box needs log10_q_min < log10_q_max, "
        "1 < k_obs_min < k_obs_max, and at least one start");
  }
  DesignSearchResult out;
  out.reading = reading;
  out.paper = evaluate_design(base, {base.Q.diagonal(), base.Q_tilde.diagonal(), k_obs_paper}, reading);

  const auto constants_at = [&](const Eigen::VectorXd& theta) {
    return theorem_constants(inputs_at(base, reference, design_at(theta, r_t))).constants;
  };
  const auto pieces_at = [&](const Eigen::VectorXd& theta) {
    return condition_pieces(constants_at(theta), design_at(theta, r_t), reading);
  };

  // The box, and the starts: the paper's design (its diagonal, clamped into the box) and seeded points.
  Eigen::VectorXd lo(n + 1), hi(n + 1);
  lo.head(2 * r_t).setConstant(space.log10_q_min);
  hi.head(2 * r_t).setConstant(space.log10_q_max);
  lo(2 * r_t) = std::log10(space.k_obs_min);
  hi(2 * r_t) = std::log10(space.k_obs_max);
  lo(n) = -kIpoptUnbounded;
  hi(n) = kIpoptUnbounded;
  std::vector<Eigen::VectorXd> thetas;
  Eigen::VectorXd paper_theta(n);
  paper_theta << base.Q.diagonal().array().log10().matrix(), base.Q_tilde.diagonal().array().log10().matrix(),
      std::log10(k_obs_paper);
  thetas.push_back(paper_theta.cwiseMax(lo.head(n)).cwiseMin(hi.head(n)));
  nn::SeededUniform draw(search.seed);
  while (static_cast<int>(thetas.size()) < search.starts) {
    Eigen::VectorXd theta(n);
    for (Eigen::Index i = 0; i < n; ++i) theta(i) = draw.next(lo(i), hi(i));
    thetas.push_back(theta);
  }

  // Phase 1: maximise t subject to every piece >= t.
  const Eigen::Index m = pieces_at(thetas.front()).size();
  NlpProblem margin;
  margin.x_lower = lo;
  margin.x_upper = hi;
  margin.g_lower = Eigen::VectorXd::Zero(m);
  margin.g_upper = Eigen::VectorXd::Constant(m, kIpoptUnbounded);
  margin.f = [n](const Eigen::VectorXd& v) { return -v(n); };
  margin.grad_f = [n](const Eigen::VectorXd& v) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(v.size());
    g(n) = -1.0;
    return g;
  };
  margin.g = [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(pieces_at(v.head(n)).array() - v(n)); };
  margin.jac_g = [&](const Eigen::VectorXd& v) {
    Eigen::MatrixXd J(m, n + 1);
    J.leftCols(n) = central_difference_jacobian(pieces_at, Eigen::VectorXd(v.head(n)));
    J.col(n).setConstant(-1.0);
    return J;
  };
  std::vector<Eigen::VectorXd> margin_starts;
  for (const auto& theta : thetas) {
    Eigen::VectorXd v(n + 1);
    v << theta, pieces_at(theta).minCoeff();
    margin_starts.push_back(v);
  }
  const NlpOptions options{1e-8, 300, 1e-7};
  out.margin_search = minimize(margin, margin_starts, options);
  Eigen::VectorXd best_theta = out.margin_search.best.x.head(n);
  out.best =
      evaluate_design(inputs_at(base, reference, design_at(best_theta, r_t)), design_at(best_theta, r_t), reading);

  if (out.best.margin > 0.0) {
    // Phase 2: minimise lambda(theta, t) subject to every piece >= t >= a small positive floor,
    // from the designs of phase 1 that reached a positive margin.
    out.feasible = true;
    NlpProblem radius = margin;
    radius.x_lower(n) = 1e-6 * out.best.margin;
    radius.f = [&](const Eigen::VectorXd& v) { return radius_for_margin(constants_at(v.head(n)), v(n), reading); };
    radius.grad_f = [&](const Eigen::VectorXd& v) { return central_difference_gradient(radius.f, v); };
    std::vector<Eigen::VectorXd> radius_starts;
    if (margin_starts.front()(n) > radius.x_lower(n)) radius_starts.push_back(margin_starts.front());  // the paper's
    for (const auto& run : out.margin_search.runs) {
      if (run.converged && -run.f > radius.x_lower(n)) radius_starts.push_back(run.x);
    }
    if (radius_starts.empty()) radius_starts.push_back(out.margin_search.best.x);
    out.radius_search = minimize(radius, radius_starts, options);
    const Eigen::VectorXd theta = out.radius_search->best.x.head(n);
    const DesignPoint p =
        evaluate_design(inputs_at(base, reference, design_at(theta, r_t)), design_at(theta, r_t), reading);
    if (p.lambda && (!out.best.lambda || *p.lambda < *out.best.lambda)) out.best = p;
  }

  std::ostringstream s;
  s << "design search (" << reading_name(reading) << " radius, diagonal Q and Qtilde in 10^[" << space.log10_q_min
    << ", " << space.log10_q_max << "], k_obs in [" << space.k_obs_min << ", " << space.k_obs_max << "], "
    << out.margin_search.runs.size() << " starts, " << out.margin_search.converged << " converged): ";
  if (out.feasible) {
    s << "lambda = " << six_digits(*out.best.lambda) << " at diag Q = " << vec(out.best.q)
      << ", diag Qtilde = " << vec(out.best.q_tilde) << ", k_obs = " << six_digits(out.best.k_obs) << " (margin "
      << six_digits(out.best.margin) << "); Assumption 5 " << outcome_name(out.best.assumption5.outcome)
      << "; the paper's design: "
      << (out.paper.lambda ? "lambda = " + six_digits(*out.paper.lambda)
                           : "no lambda (margin " + six_digits(out.paper.margin) + ")");
  } else {
    s << "no design in the box satisfies the conditions; the largest margin reached is " << six_digits(out.best.margin)
      << " at diag Q = " << vec(out.best.q) << ", diag Qtilde = " << vec(out.best.q_tilde)
      << ", k_obs = " << six_digits(out.best.k_obs) << ", against " << six_digits(out.paper.margin)
      << " for the paper's design";
    const Eigen::VectorXd theta = out.margin_search.best.x.head(n);
    const double edge = 1e-6 * (space.log10_q_max - space.log10_q_min);
    if (((theta.array() - lo.head(n).array()).abs() < edge).any() ||
        ((theta.array() - hi.head(n).array()).abs() < edge).any()) {
      s << " (on the edge of the box: a wider box may give a margin closer to zero, not necessarily a positive one)";
    }
  }
  out.summary = s.str();
  return out;
}

}  // namespace andi::stability
