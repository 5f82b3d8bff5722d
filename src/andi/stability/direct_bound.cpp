#include "andi/stability/direct_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "andi/linalg/spectra.hpp"
#include "andi/core/require.hpp"

namespace andi::stability {
namespace {

double lambda_min_symmetric(const Eigen::MatrixXd& A) { return linalg::symmetric_eigenvalues(A).minCoeff(); }

// A direction uniformly distributed on the unit sphere (normalised Gaussian draws, Box-Muller).
Eigen::VectorXd random_direction(nn::SeededUniform& u, Eigen::Index n) {
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double r = std::sqrt(-2.0 * std::log(1.0 - u.next()));
    v(i) = r * std::cos(2.0 * std::numbers::pi * u.next());
  }
  const double norm = v.norm();
  return norm > 0.0 ? Eigen::VectorXd(v / norm) : Eigen::VectorXd(Eigen::VectorXd::Unit(n, 0));
}

Eigen::VectorXd random_in_box(nn::SeededUniform& u, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  Eigen::VectorXd s(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) s(i) = u.next(lo(i), hi(i));
  return s;
}

void validate_direct_problem(const DirectBoundProblem& p) {
  // Trap-safe (dsn~test-fp-traps~1): all_finite and the quiet comparisons raise no FE_INVALID on
  // NaN or infinite input, as Eigen's allFinite() (inf - inf) and `!(x > 0)` do.
  if (p.M.rows() == 0 || p.M.rows() != p.M.cols() || !all_finite(p.M) ||
      (p.M - p.M.transpose()).norm() > 1e-12 * (1.0 + p.M.norm()) || !std::isgreater(lambda_min_symmetric(p.M), 0.0)) {
    throw StabilityInputError(
        "direct ultimate bound (dsn~direct-ultimate-bound~1): M must be symmetric positive definite");
  }
  if (!std::isgreater(p.R, 0.0) || !std::isfinite(p.R)) {
    throw StabilityInputError("direct ultimate bound (dsn~direct-ultimate-bound~1): R = " + std::to_string(p.R) +
                              " must be positive and finite");
  }
  if (p.s_lower.size() != p.s_upper.size() || !all_finite(p.s_lower) || !all_finite(p.s_upper) ||
      (p.s_upper.array() < p.s_lower.array()).any()) {
    throw StabilityInputError(
        "direct ultimate bound (dsn~direct-ultimate-bound~1): the box D of the signals is "
        "inverted, not finite, or its bounds differ in size");
  }
  // Half-widths cannot overflow; a width past double's range would overflow in the midpoint and in
  // every draw inside the box (lo + (hi - lo) u).
  if ((0.5 * p.s_upper.array() - 0.5 * p.s_lower.array() > 0.5 * std::numeric_limits<double>::max()).any()) {
    throw StabilityInputError(
        "direct ultimate bound (dsn~direct-ultimate-bound~1): the box D of the signals is "
        "wider than double's range");
  }
  if (!p.ldot_upper) {
    throw StabilityInputError("direct ultimate bound (dsn~direct-ultimate-bound~1): no bound of dL/dt given");
  }
}

}  // namespace

std::optional<double> DirectBoundResult::zeta_bound() const {
  if (!exists.holds()) return std::nullopt;
  return std::sqrt(c_star / lambda_min_M);
}

// [impl->dsn~direct-ultimate-bound~1]
DirectBoundResult direct_ultimate_bound(const DirectBoundProblem& problem, const DirectBoundOptions& options) {
  validate_direct_problem(problem);
  const Eigen::Index nz = problem.M.rows(), ns = problem.s_lower.size();
  DirectBoundResult out;
  out.lambda_min_M = lambda_min_symmetric(problem.M);
  out.alpha = out.lambda_min_M * problem.R * problem.R;
  out.argmax = {Eigen::VectorXd::Zero(nz),
                ns > 0 ? Eigen::VectorXd(0.5 * problem.s_lower + 0.5 * problem.s_upper) : Eigen::VectorXd(0), 0.0, 0.0};
  out.argmax.ldot_upper = problem.ldot_upper(out.argmax.zeta, out.argmax.s);

  // Rays: on each, the outermost radius of a geometric grid from R down to R * min_radius_ratio
  // where the bound is >= 0 (the set may be small against R), refined by bisection against the
  // next grid radius outwards (where it is < 0).
  nn::SeededUniform draw(options.seed);
  std::vector<DirectBoundPoint> crossings;
  const int steps = std::max(options.ray_steps, 1);
  const auto radius = [&](int k) { return problem.R * std::pow(options.min_radius_ratio, 1.0 - double(k) / steps); };
  for (int ray = 0; ray < options.rays; ++ray) {
    const Eigen::VectorXd dir = random_direction(draw, nz);
    const Eigen::VectorXd s = ns > 0 ? random_in_box(draw, problem.s_lower, problem.s_upper) : Eigen::VectorXd(0);
    const double quad = dir.dot(problem.M * dir);
    for (int k = steps; k >= 0; --k) {
      const double t = radius(k);
      const double u = problem.ldot_upper(t * dir, s);
      if (!std::isgreaterequal(u, 0.0)) continue;
      double inside = t, value = u;
      if (k == steps) {
        ++out.rays_reaching_R;
      } else {
        double outside = radius(k + 1);
        for (int i = 0; i < 60 && outside - inside > 1e-14 * outside; ++i) {
          const double mid = 0.5 * (inside + outside);
          const double um = problem.ldot_upper(mid * dir, s);
          if (um >= 0.0) {
            inside = mid;
            value = um;
          } else {
            outside = mid;
          }
        }
      }
      crossings.push_back({inside * dir, s, inside * inside * quad, value});
      break;
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const DirectBoundPoint& a, const DirectBoundPoint& b) { return a.L > b.L; });
  if (!crossings.empty() && crossings.front().L > out.argmax.L) out.argmax = crossings.front();
  out.c_sampled = out.argmax.L;

  // Ipopt: maximise L / alpha over (zeta, s) subject to the bound >= 0 and ||zeta||^2 / R^2 <= 1.
  // The given starts, each pulled in along its ray to the outermost point of the set.
  std::vector<DirectBoundPoint> given;
  for (const auto& [z0, s0] : problem.starts) {
    if (z0.size() != nz || s0.size() != ns) {
      throw StabilityInputError("direct ultimate bound (dsn~direct-ultimate-bound~1): a start has the wrong size");
    }
    double inside = 1.0, outside = 1.0;
    const double n0 = z0.norm();
    if (!(n0 > 0.0)) continue;
    const Eigen::VectorXd z = std::min(1.0, problem.R / n0) * z0;
    while (!(problem.ldot_upper(inside * z, s0) >= 0.0) && inside > 1e-12) {
      outside = inside;
      inside *= 0.5;
    }
    if (!(problem.ldot_upper(inside * z, s0) >= 0.0)) continue;
    for (int i = 0; i < 60 && outside - inside > 1e-15; ++i) {
      const double mid = 0.5 * (inside + outside);
      (problem.ldot_upper(mid * z, s0) >= 0.0 ? inside : outside) = mid;
    }
    const Eigen::VectorXd p = inside * z;
    given.push_back({p, s0, p.dot(problem.M * p), problem.ldot_upper(p, s0)});
  }
  for (const DirectBoundPoint& g : given)
    if (g.L > out.argmax.L) out.argmax = g;
  // When a ray reaches the sphere, c* >= alpha already and no maximisation can change the
  // verdict (no bound for this R): Ipopt is not run (ipopt.runs stays empty).
  const bool verdict_known = out.rays_reaching_R > 0;
  const int from_rays = verdict_known ? 0 : std::min<int>(options.ipopt_starts, static_cast<int>(crossings.size()));
  const int starts = verdict_known ? 0 : from_rays + static_cast<int>(given.size());
  if (starts > 0) {
    const double R2 = problem.R * problem.R;
    NlpProblem nlp;
    nlp.x_lower = Eigen::VectorXd::Constant(nz + ns, -problem.R);
    nlp.x_upper = Eigen::VectorXd::Constant(nz + ns, problem.R);
    if (ns > 0) {
      nlp.x_lower.tail(ns) = problem.s_lower;
      nlp.x_upper.tail(ns) = problem.s_upper;
    }
    nlp.g_lower = Eigen::Vector2d(0.0, -kIpoptUnbounded);
    nlp.g_upper = Eigen::Vector2d(kIpoptUnbounded, 1.0);
    const Eigen::MatrixXd& M = problem.M;
    const double alpha = out.alpha;
    nlp.f = [&M, nz, alpha](const Eigen::VectorXd& x) {
      const Eigen::VectorXd z = x.head(nz);
      return -z.dot(M * z) / alpha;
    };
    nlp.grad_f = [&M, nz, ns, alpha](const Eigen::VectorXd& x) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(nz + ns);
      g.head(nz) = -2.0 * (M * x.head(nz)) / alpha;
      return g;
    };
    const LdotUpperBound& U = problem.ldot_upper;
    auto bound_of = [&U, nz, ns](const Eigen::VectorXd& x) { return U(x.head(nz), x.tail(ns)); };
    nlp.g = [bound_of, nz, R2](const Eigen::VectorXd& x) {
      return Eigen::Vector2d(bound_of(x), x.head(nz).squaredNorm() / R2);
    };
    nlp.jac_g = [bound_of, nz, ns, R2](const Eigen::VectorXd& x) {
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, nz + ns);
      J.row(0) = central_difference_gradient(bound_of, x).transpose();
      J.row(1).head(nz) = 2.0 * x.head(nz).transpose() / R2;
      return J;
    };
    std::vector<Eigen::VectorXd> x0;
    const auto add_start = [&x0, nz, ns](const DirectBoundPoint& p) {
      Eigen::VectorXd x(nz + ns);
      x.head(nz) = p.zeta;
      x.tail(ns) = p.s;
      x0.push_back(std::move(x));
    };
    for (int i = 0; i < from_rays; ++i) add_start(crossings[static_cast<std::size_t>(i)]);
    for (const DirectBoundPoint& g : given) add_start(g);
    out.ipopt = minimize(nlp, x0, options.nlp);
    // Ipopt may end slightly outside the set (its bound_relax_factor and constraint tolerance):
    // pull each converged point in along its ray to the outermost t <= 1 with U(t zeta) >= 0,
    // so that every reported c is attained by a point of the set.
    for (const NlpRun& run : out.ipopt.runs) {
      if (run.status_name != "Solve_Succeeded" && run.status_name != "Solved_To_Acceptable_Level") continue;
      const Eigen::VectorXd z = run.x.head(nz), s = run.x.tail(ns);
      double inside = 1.0, outside = 1.0, gap = 1e-13;
      while (!(problem.ldot_upper(inside * z, s) >= 0.0) && inside > 0.0) {
        outside = inside;
        inside = std::max(0.0, 1.0 - gap);
        gap *= 10.0;
      }
      if (!(problem.ldot_upper(inside * z, s) >= 0.0)) continue;
      for (int i = 0; i < 60 && outside - inside > 1e-15; ++i) {
        const double mid = 0.5 * (inside + outside);
        (problem.ldot_upper(mid * z, s) >= 0.0 ? inside : outside) = mid;
      }
      const Eigen::VectorXd feasible = inside * std::min(1.0, problem.R / std::max(z.norm(), 1e-300)) * z;
      const double L = feasible.dot(M * feasible), u = problem.ldot_upper(feasible, s);
      if (!std::isgreaterequal(u, 0.0)) continue;
      ++out.ipopt_solved;
      if (!out.c_ipopt || L > *out.c_ipopt) out.c_ipopt = L;
      if (L > out.argmax.L) out.argmax = {feasible, s, L, u};
    }
  }
  out.c_star = out.argmax.L;
  const std::string where = out.rays_reaching_R > 0 ? "; the bound of dL/dt is >= 0 on the sphere |zeta| = R on " +
                                                          std::to_string(out.rays_reaching_R) + " of " +
                                                          std::to_string(options.rays) + " rays"
                                                    : std::string();
  out.exists = verdict_from_margin(out.alpha - out.c_star,
                                   "c* = " + std::to_string(out.c_star) +
                                       " against alpha = lambda_min(M) R^2 = " + std::to_string(out.alpha) + where);
  return out;
}

LevelSetBlockBounds level_set_block_bounds(const LyapunovWeights& w, double c) {
  const double p = lambda_min_symmetric(w.P), pt = lambda_min_symmetric(w.P_tilde);
  const double z = std::min(lambda_min_symmetric(w.Gamma_w_inv), lambda_min_symmetric(w.Gamma_v_inv));
  const double c0 = std::max(c, 0.0);
  return {std::sqrt(c0 / p), std::sqrt(c0 / pt), std::sqrt(c0 / z), std::sqrt(c0 / std::min({p, pt, z}))};
}

ClosedLoopSample shl_sample_at(const ShlLdotModel& m, const Eigen::VectorXd& zeta, const Eigen::VectorXd& s) {
  const Eigen::Index r = m.dynamics.A_M.rows(), n1 = m.ideal.V.rows() - 1, n2 = m.ideal.V.cols(), n3 = m.ideal.W.cols();
  if (s.size() != n1) {
    throw StabilityInputError("direct ultimate bound (dsn~direct-ultimate-bound~1): " + std::to_string(s.size()) +
                              " NN inputs given, the network has " + std::to_string(n1));
  }
  const CompoundError c = split_compound_error(zeta, r, n1, n2, n3);
  Eigen::VectorXd mu(n1 + 1);
  mu << 1.0, s;
  return {c.E,
          c.E - c.E_tilde,
          std::move(mu),
          Eigen::VectorXd::Zero(n3),
          Eigen::VectorXd::Zero(n3),
          m.potentials,
          m.ideal,
          {m.ideal.V - c.V_tilde, m.ideal.W - c.W_tilde},
          m.initial};
}

// [impl->dsn~direct-ultimate-bound~1]
LyapunovDerivative shl_ldot_worst_case(const ShlLdotModel& m, const Eigen::VectorXd& zeta, const Eigen::VectorXd& s) {
  const ClosedLoopSample sample = shl_sample_at(m, zeta, s);
  LyapunovDerivative d = lyapunov_derivative(m.dynamics, m.gains, sample);
  const Eigen::VectorXd E_tilde = sample.E - sample.E_hat;
  const double row = (m.dynamics.B.transpose() * (m.dynamics.P * sample.E + m.dynamics.P_tilde * E_tilde)).norm();
  const double worst = 2.0 * row * (m.eps_m + m.d_m);
  d.residual += worst;
  d.total += worst;
  return d;
}

std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> shl_structural_starts(const ShlLdotModel& m,
                                                                               const Eigen::VectorXd& s_lower,
                                                                               const Eigen::VectorXd& s_upper) {
  const Eigen::Index r = m.dynamics.A_M.rows();
  const Eigen::VectorXd W = (m.ideal.W - m.initial.W).reshaped(), V = (m.ideal.V - m.initial.V).reshaped();
  std::vector<Eigen::VectorXd> s_points{0.5 * (s_lower + s_upper)};
  if (s_lower.size() > 0) {
    s_points.push_back(s_lower);
    s_points.push_back(s_upper);
  }
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> out;
  for (const double t : {0.5, 1.0}) {
    Eigen::VectorXd zeta = Eigen::VectorXd::Zero(2 * r + W.size() + V.size());
    zeta.segment(2 * r, W.size()) = t * W;
    zeta.segment(2 * r + W.size(), V.size()) = t * V;
    for (const Eigen::VectorXd& s : s_points) out.emplace_back(zeta, s);
  }
  return out;
}

LdotUpperBound shl_ldot_upper_bound(const ShlLdotModel& m) {
  return [m](const Eigen::VectorXd& zeta, const Eigen::VectorXd& s) { return shl_ldot_worst_case(m, zeta, s).total; };
}

}  // namespace andi::stability
