#include "andi/stability/worst_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "andi/linalg/spectra.hpp"
#include "andi/nn/approximation_error.hpp"

namespace andi::stability {
namespace {

// Pack V (column-major) then W into one vector, and back.
Eigen::VectorXd pack(const nn::ShlWeights& w) {
  Eigen::VectorXd theta(w.V.size() + w.W.size());
  theta << Eigen::Map<const Eigen::VectorXd>(w.V.data(), w.V.size()),
      Eigen::Map<const Eigen::VectorXd>(w.W.data(), w.W.size());
  return theta;
}
nn::ShlWeights unpack(const Eigen::VectorXd& theta, Eigen::Index n1, Eigen::Index n2) {
  nn::ShlWeights w{Eigen::MatrixXd(n1 + 1, n2), Eigen::MatrixXd(n2 + 1, 1)};
  Eigen::Map<Eigen::VectorXd>(w.V.data(), w.V.size()) = theta.head(w.V.size());
  Eigen::Map<Eigen::VectorXd>(w.W.data(), w.W.size()) = theta.tail(w.W.size());
  return w;
}

std::vector<Eigen::VectorXd> grid(const InputBox& f, int per_axis) {
  const Eigen::Index d = f.lower.size();
  std::vector<Eigen::VectorXd> points;
  std::vector<int> index(static_cast<std::size_t>(d), 0);
  while (true) {
    Eigen::VectorXd x(d);
    for (Eigen::Index k = 0; k < d; ++k) {
      const double s = per_axis == 1 ? 0.5 : static_cast<double>(index[static_cast<std::size_t>(k)]) / (per_axis - 1);
      x(k) = f.lower(k) + s * (f.upper(k) - f.lower(k));
    }
    points.push_back(x);
    Eigen::Index k = 0;
    while (k < d && ++index[static_cast<std::size_t>(k)] == per_axis) index[static_cast<std::size_t>(k++)] = 0;
    if (k == d) break;
  }
  return points;
}

// The search's result if at least one start converged; otherwise NlpError naming the quantity and
// Ipopt's status (req~robust-ipopt-status~1).
// [impl->req~robust-ipopt-status~1]
MultiStart require_converged(MultiStart search, const std::string& quantity) {
  if (search.converged > 0) return search;
  throw NlpError(quantity + ": no Ipopt start converged (0 of " + std::to_string(search.runs.size()) +
                 ", best status " + search.best.status_name + "); not taken as a result");
}

}  // namespace

// [impl->req~worst-case-ideal-weights~1]
Eigen::VectorXd InputBox::mu(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out(x.size() + 1);
  out(0) = 1.0;
  out.tail(x.size()) = x.cwiseQuotient(input_scale);
  return out;
}

Eigen::MatrixXd InputBox::mu_jacobian() const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(lower.size() + 1, lower.size());
  J.bottomRows(lower.size()) = input_scale.cwiseInverse().asDiagonal();
  return J;
}

// [impl->req~worst-case-ideal-weights~1]
IdealWeightFit fit_ideal_weights(const ScalarOnBox& f, const Eigen::VectorXd& a, const IdealWeightSampling& sampling,
                                 const IdealWeightOptions& options) {
  const Eigen::Index n1 = f.box.lower.size(), n2 = a.size();
  const std::vector<Eigen::VectorXd> xs = grid(f.box, sampling.per_axis);
  std::vector<Eigen::VectorXd> mus;
  Eigen::VectorXd targets(static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    mus.push_back(f.box.mu(xs[i]));
    targets(static_cast<Eigen::Index>(i)) = f.value(xs[i]);
  }
  // Loss 1/2 sum (net - Delta)^2 with the gradients of the weight laws' form:
  // dL/dW = sum sigmabar e, dL/dV = sum mu (e W^T sigma').
  NlpProblem fit;
  const Eigen::Index n = (n1 + 1) * n2 + (n2 + 1);
  fit.x_lower = Eigen::VectorXd::Constant(n, -kIpoptUnbounded);
  fit.x_upper = Eigen::VectorXd::Constant(n, kIpoptUnbounded);
  const auto loss_and_gradient = [&](const Eigen::VectorXd& theta, Eigen::VectorXd* grad) {
    const nn::ShlWeights w = unpack(theta, n1, n2);
    nn::ShlWeights g{Eigen::MatrixXd::Zero(n1 + 1, n2), Eigen::MatrixXd::Zero(n2 + 1, 1)};
    double loss = 0.0;
    for (std::size_t i = 0; i < mus.size(); ++i) {
      const nn::NetworkEvaluation e = nn::evaluate(a, w, mus[i]);
      const double r = e.nu_ad(0) - targets(static_cast<Eigen::Index>(i));
      loss += 0.5 * r * r;
      if (grad) {
        g.W += e.hidden.sigma_bar * r;
        g.V += mus[i] * (r * w.W.transpose() * e.hidden.sigma_prime);
      }
    }
    if (grad) *grad = pack(g);
    return loss;
  };
  fit.f = [&](const Eigen::VectorXd& theta) { return loss_and_gradient(theta, nullptr); };
  fit.grad_f = [&](const Eigen::VectorXd& theta) {
    Eigen::VectorXd g;
    loss_and_gradient(theta, &g);
    return g;
  };
  std::vector<Eigen::VectorXd> initial;
  nn::SeededUniform draw(sampling.seed);
  for (int s = 0; s < sampling.starts; ++s) {
    nn::ShlWeights w{Eigen::MatrixXd(n1 + 1, n2), Eigen::MatrixXd::Zero(n2 + 1, 1)};
    for (Eigen::Index j = 0; j < w.V.size(); ++j) w.V.data()[j] = draw.next(-3.0, 3.0);
    // W by linear least squares at this V.
    Eigen::MatrixXd Phi(static_cast<Eigen::Index>(mus.size()), n2 + 1);
    for (std::size_t i = 0; i < mus.size(); ++i) {
      Phi.row(static_cast<Eigen::Index>(i)) = nn::hidden_layer(a, w.V.transpose() * mus[i]).sigma_bar.transpose();
    }
    w.W = Phi.colPivHouseholderQr().solve(targets);
    initial.push_back(pack(w));
  }
  IdealWeightFit out;
  out.fit = minimize(fit, initial, options.fit);  // converged or not, reported (fit_converged())
  out.weights = unpack(out.fit.best.x, n1, n2);
  out.rms_residual = std::sqrt(2.0 * out.fit.best.f / static_cast<double>(mus.size()));

  // eps_m: maximise the squared residual over D, from the worst grid points.
  const auto residual = [&](const Eigen::VectorXd& x) {
    return nn::evaluate(a, out.weights, f.box.mu(x)).nu_ad(0) - f.value(x);
  };
  std::vector<std::pair<double, Eigen::VectorXd>> ranked;
  for (const auto& x : xs) ranked.emplace_back(std::abs(residual(x)), x);
  std::sort(ranked.begin(), ranked.end(), [](const auto& l, const auto& r) { return l.first > r.first; });
  out.eps_m_grid = ranked.front().first;
  NlpProblem eps;
  eps.x_lower = f.box.lower;
  eps.x_upper = f.box.upper;
  eps.f = [&](const Eigen::VectorXd& x) {
    const double r = residual(x);
    return -r * r;
  };
  eps.grad_f = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd mu = f.box.mu(x);
    const nn::NetworkEvaluation e = nn::evaluate(a, out.weights, mu);
    const double r = e.nu_ad(0) - f.value(x);
    // d net / dx = (W^T sigma' V^T)_{mu} scaled by 1 / input_scale; d f / dx from the caller.
    const Eigen::RowVectorXd dnet_dmu = out.weights.W.transpose() * e.hidden.sigma_prime * out.weights.V.transpose();
    const Eigen::VectorXd dnet_dx = (dnet_dmu * f.box.mu_jacobian()).transpose();
    return Eigen::VectorXd(-2.0 * r * (dnet_dx - f.gradient(x)));
  };
  std::vector<Eigen::VectorXd> eps_starts;
  for (std::size_t i = 0; i < std::min<std::size_t>(8, ranked.size()); ++i) eps_starts.push_back(ranked[i].second);
  out.eps_search = require_converged(minimize(eps, eps_starts, options.eps_search),
                                     "eps_m (req~worst-case-ideal-weights~1), maximum of the residual over D");
  out.eps_m = std::max(out.eps_m_grid, std::sqrt(std::max(0.0, -out.eps_search.best.f)));
  return out;
}

// [impl->req~worst-case-level-set~1]
LevelSetExtreme max_norm_on_level_set(const Eigen::MatrixXd& M, double beta, Eigen::Index block_start,
                                      Eigen::Index block_size, const SeededStarts& search) {
  const Eigen::Index n = M.rows();
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(n, -kIpoptUnbounded);
  p.x_upper = Eigen::VectorXd::Constant(n, kIpoptUnbounded);
  p.g_lower = Eigen::VectorXd::Constant(1, -kIpoptUnbounded);
  p.g_upper = Eigen::VectorXd::Constant(1, beta);
  p.f = [&](const Eigen::VectorXd& z) { return -z.segment(block_start, block_size).squaredNorm(); };
  p.grad_f = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    g.segment(block_start, block_size) = -2.0 * z.segment(block_start, block_size);
    return g;
  };
  p.g = [&](const Eigen::VectorXd& z) { return Eigen::VectorXd::Constant(1, z.dot(M * z)); };
  p.jac_g = [&](const Eigen::VectorXd& z) { return Eigen::MatrixXd((2.0 * M * z).transpose()); };
  std::vector<Eigen::VectorXd> initial;
  nn::SeededUniform draw(search.seed);
  for (int s = 0; s < search.starts; ++s) {
    Eigen::VectorXd z(n);
    for (Eigen::Index i = 0; i < n; ++i) z(i) = draw.next(-1.0, 1.0);
    initial.push_back(z * std::sqrt(0.5 * beta / std::max(z.dot(M * z), 1e-300)));  // strictly inside
  }
  LevelSetExtreme out;
  out.search = minimize(p, initial);
  out.ipopt = std::sqrt(std::max(0.0, -out.search.best.f));
  const Eigen::MatrixXd block = M.inverse().block(block_start, block_start, block_size, block_size);
  out.closed_form = std::sqrt(beta * linalg::symmetric_eigenvalues(block).maxCoeff());
  return out;
}

// [impl->req~worst-case-level-set~1]
SphereExtreme quadratic_form_on_sphere(const Eigen::MatrixXd& M, double radius, bool maximise,
                                       const SeededStarts& search) {
  const Eigen::Index n = M.rows();
  const double sign = maximise ? -1.0 : 1.0;
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(n, -kIpoptUnbounded);
  p.x_upper = Eigen::VectorXd::Constant(n, kIpoptUnbounded);
  p.g_lower = Eigen::VectorXd::Constant(1, radius * radius);
  p.g_upper = p.g_lower;
  p.f = [&](const Eigen::VectorXd& z) { return sign * z.dot(M * z); };
  p.grad_f = [&](const Eigen::VectorXd& z) { return Eigen::VectorXd(sign * 2.0 * M * z); };
  p.g = [&](const Eigen::VectorXd& z) { return Eigen::VectorXd::Constant(1, z.squaredNorm()); };
  p.jac_g = [&](const Eigen::VectorXd& z) { return Eigen::MatrixXd(2.0 * z.transpose()); };
  std::vector<Eigen::VectorXd> initial;
  nn::SeededUniform draw(search.seed);
  for (int s = 0; s < search.starts; ++s) {
    Eigen::VectorXd z(n);
    for (Eigen::Index i = 0; i < n; ++i) z(i) = draw.next(-1.0, 1.0);
    initial.push_back(z.normalized() * radius);
  }
  SphereExtreme out;
  out.search = minimize(p, initial, NlpOptions{1e-12, 1000, 1e-8 * std::max(1.0, radius * radius)});
  out.ipopt = sign * out.search.best.f;
  const Eigen::VectorXd ev = linalg::symmetric_eigenvalues(M);
  out.closed_form = (maximise ? ev.maxCoeff() : ev.minCoeff()) * radius * radius;
  return out;
}

namespace {

// max zeta_k subject to zeta^T M zeta <= 1, posed in the Cholesky coordinates y = L^T zeta
// (M = L L^T), where the level set is the unit ball and the objective c^T y with c = L^-1 e_k: a
// linear objective on a ball, convex and perfectly conditioned (posed in zeta, with M's condition
// number of 10^4 for the benchmark, the limited-memory Hessian exhausts 500 iterations). Every
// converged run is the maximum ||c|| = sqrt((M^-1)_kk), the closed form beside it.
LevelSetExtreme max_entry_on_level_set(const Eigen::MatrixXd& M, Eigen::Index k, const SeededStarts& search) {
  const Eigen::Index n = M.rows();
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const Eigen::VectorXd c = llt.matrixL().solve(Eigen::VectorXd(Eigen::VectorXd::Unit(n, k)));
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(n, -kIpoptUnbounded);
  p.x_upper = Eigen::VectorXd::Constant(n, kIpoptUnbounded);
  p.g_lower = Eigen::VectorXd::Constant(1, -kIpoptUnbounded);
  p.g_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.f = [&c](const Eigen::VectorXd& y) { return -c.dot(y); };
  p.grad_f = [&c](const Eigen::VectorXd&) { return Eigen::VectorXd(-c); };
  p.g = [](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, y.squaredNorm()); };
  p.jac_g = [](const Eigen::VectorXd& y) { return Eigen::MatrixXd(2.0 * y.transpose()); };
  std::vector<Eigen::VectorXd> initial;
  nn::SeededUniform draw(search.seed);
  for (int s = 0; s < search.starts; ++s) {
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) y(i) = draw.next(-1.0, 1.0);
    initial.push_back(0.5 * y.normalized());  // strictly inside
  }
  LevelSetExtreme out;
  out.search = minimize(p, initial);
  out.ipopt = -out.search.best.f;
  out.closed_form = std::sqrt(M.inverse()(k, k));
  return out;
}

}  // namespace

// [impl->req~eq39~1]
// [impl->dsn~eq39-radius~1]
DomainRadius radius_from_domain(const Eigen::MatrixXd& M, const InputBox& D, const Eigen::VectorXd& y_M_lower,
                                const Eigen::VectorXd& y_M_upper, const SeededStarts& search) {
  const Eigen::Index n = D.lower.size();
  if (y_M_lower.size() != n || y_M_upper.size() != n || M.rows() < n || M.cols() != M.rows()) {
    throw NlpError("eq39 radius (dsn~eq39-radius~1): the domain, the reference box and M do not fit");
  }
  DomainRadius out;
  // ybar_k = y_M,k - E_k stays in [lower_k, upper_k] for every y_M,k of its box iff
  // -(upper_k - y_M_upper_k) <= E_k <= y_M_lower_k - lower_k; the level set is symmetric in E.
  out.room = (D.upper - y_M_upper).cwiseMin(y_M_lower - D.lower);
  const double lambda_max = linalg::symmetric_eigenvalues(M).maxCoeff();
  double level = std::numeric_limits<double>::infinity(), level_closed = level;
  for (Eigen::Index k = 0; k < n; ++k) {
    out.extremes.push_back(
        max_entry_on_level_set(M, k, {.starts = search.starts, .seed = search.seed + static_cast<std::uint64_t>(k)}));
    const LevelSetExtreme& e = out.extremes.back();
    out.converged += e.search.converged;
    if (e.search.converged == 0) {
      throw NlpError("eq39 radius (dsn~eq39-radius~1): no Ipopt run converged for the extreme of state " +
                     std::to_string(k) + " (best status " + e.search.best.status_name + ")");
    }
    out.runs += static_cast<int>(e.search.runs.size());
    const double room = std::max(0.0, out.room(k));
    const double c = room * room / (e.ipopt * e.ipopt), c_closed = room * room / (e.closed_form * e.closed_form);
    if (c < level) {
      level = c;
      out.limiting_axis = k;
    }
    level_closed = std::min(level_closed, c_closed);
  }
  out.exists = out.room.minCoeff() > 0.0;
  out.level = level;
  out.level_closed_form = level_closed;
  out.R = std::sqrt(level / lambda_max);
  out.R_closed_form = std::sqrt(level_closed / lambda_max);
  return out;
}

namespace {

// The decision vector of the eq16 / eq18 worst cases: x (a state of D), then vec Wtilde, vec Vtilde.
struct WeightErrorPoint {
  Eigen::VectorXd x;
  nn::ShlWeights estimate;
  double z = 0.0;  // ||Ztilde||_F
};
WeightErrorPoint split_point(const Eigen::VectorXd& v, const nn::ShlWeights& ideal, Eigen::Index nx) {
  WeightErrorPoint p;
  p.x = v.head(nx);
  const Eigen::VectorXd zt = v.tail(v.size() - nx);
  Eigen::MatrixXd Wt(ideal.W.rows(), ideal.W.cols()), Vt(ideal.V.rows(), ideal.V.cols());
  Eigen::Map<Eigen::VectorXd>(Wt.data(), Wt.size()) = zt.head(Wt.size());
  Eigen::Map<Eigen::VectorXd>(Vt.data(), Vt.size()) = zt.tail(Vt.size());
  p.estimate = {ideal.V - Vt, ideal.W - Wt};
  p.z = zt.norm();
  return p;
}

// The gradient with respect to v = (x, vec Wtilde, vec Vtilde) from eq15's gradient with respect to
// (mu, Wtilde, Vtilde): x enters through mu(x) only.
Eigen::VectorXd pack_gradient(const nn::TaylorGradient& g, const InputBox& D) {
  const Eigen::Index nx = D.lower.size();
  Eigen::VectorXd out(nx + g.W_tilde.size() + g.V_tilde.size());
  out << D.mu_jacobian().transpose() * g.mu, g.W_tilde.reshaped(), g.V_tilde.reshaped();
  return out;
}

}  // namespace

// [impl->req~eq16~1]
// [impl->dsn~eq45-worst-case-constants~1]
double residual_ratio(const Eigen::VectorXd& a, const nn::ShlWeights& ideal, const InputBox& D,
                      const Eigen::VectorXd& v, Eigen::VectorXd* gradient) {
  const Eigen::Index nx = D.lower.size();
  const WeightErrorPoint p = split_point(v, ideal, nx);
  const Eigen::VectorXd mu = D.mu(p.x);
  const nn::TaylorExpansion t = nn::taylor_expansion(a, ideal, p.estimate, mu);
  const double q = p.z * p.z, ratio = t.residual_w.squaredNorm() / q;
  if (gradient) {
    // d(||w||^2 / q) = (2 w / q)^T dw - (||w||^2 / q^2) dq with dq = 2 Ztilde^T dZtilde.
    *gradient = pack_gradient(nn::residual_gradient(a, ideal, p.estimate, mu, 2.0 * t.residual_w / q), D);
    gradient->tail(v.size() - nx) -= (2.0 * ratio / q) * v.tail(v.size() - nx);
  }
  return ratio;
}

// [impl->req~eq18~1]
// [impl->dsn~eq45-worst-case-constants~1]
double approximation_excess(const Eigen::VectorXd& a, const nn::ShlWeights& ideal, const InputBox& D, double alpha1,
                            const Eigen::VectorXd& v, Eigen::VectorXd* gradient) {
  const Eigen::Index nx = D.lower.size();
  const WeightErrorPoint p = split_point(v, ideal, nx);
  const Eigen::VectorXd mu = D.mu(p.x);
  const nn::TaylorExpansion t = nn::taylor_expansion(a, ideal, p.estimate, mu);
  const double norm = t.exact.norm();
  if (gradient) {
    // d||exact|| = (exact / ||exact||)^T d exact, d||Ztilde||_F = (Ztilde / ||Ztilde||_F)^T dZtilde.
    const Eigen::VectorXd direction =
        norm > 0.0 ? Eigen::VectorXd(t.exact / norm) : Eigen::VectorXd::Zero(t.exact.size());
    *gradient = pack_gradient(nn::exact_gradient(a, ideal, p.estimate, mu, direction), D);
    if (p.z > 0.0) gradient->tail(v.size() - nx) -= (alpha1 / p.z) * v.tail(v.size() - nx);
  }
  return norm - alpha1 * p.z;
}

// [impl->req~eq16~1]
// [impl->req~eq18~1]
// [impl->dsn~eq45-worst-case-constants~1]
// [impl->dsn~eq45-worst-case-scaling~1]
ResidualWorstCase residual_worst_case(const Eigen::VectorXd& a, const nn::ShlWeights& ideal, const InputBox& D,
                                      double eps_m, double rho, const WorstCaseSearch& sampling) {
  const Eigen::Index nx = D.lower.size(), nz = ideal.W.size() + ideal.V.size();
  if (ideal.V.rows() != nx + 1 || !std::isgreater(rho, 0.0) || !std::isgreaterequal(eps_m, 0.0) ||
      sampling.samples < sampling.starts || sampling.starts < 1) {
    throw NlpError("eq16/eq18 worst case (dsn~eq45-worst-case-constants~1): need V with n1 + 1 = " +
                   std::to_string(nx + 1) + " rows, rho > 0, eps_m >= 0 and samples >= starts >= 1");
  }
  ResidualWorstCase out;
  out.rho = rho;
  out.gamma2 = eps_m;
  out.alpha1 = std::sqrt(static_cast<double>(a.size()) + 1.0);
  out.W_norm = ideal.W.norm();
  const double rho_min = 1e-3 * rho;

  // ||w||^2 / ||Ztilde||^2 and ||exact|| - alpha1 ||Ztilde|| at a decision vector.
  const auto ratio_at = [&](const Eigen::VectorXd& v) { return residual_ratio(a, ideal, D, v); };
  const auto excess_at = [&](const Eigen::VectorXd& v) { return approximation_excess(a, ideal, D, out.alpha1, v); };

  // Seeded samples of D x ball: a uniform state, a uniform direction, a radius uniform in
  // [rho_min, rho]; the best ones start Ipopt.
  nn::SeededUniform draw(sampling.seed);
  std::vector<std::pair<double, Eigen::VectorXd>> by_ratio, by_excess;
  for (int s = 0; s < sampling.samples; ++s) {
    Eigen::VectorXd v(nx + nz);
    for (Eigen::Index k = 0; k < nx; ++k) v(k) = draw.next(D.lower(k), D.upper(k));
    Eigen::VectorXd dir(nz);
    for (Eigen::Index k = 0; k < nz; ++k) dir(k) = draw.next(-1.0, 1.0);
    v.tail(nz) = dir.normalized() * draw.next(rho_min, rho);
    by_ratio.emplace_back(ratio_at(v), v);
    by_excess.emplace_back(excess_at(v), v);
  }
  const auto descending = [](const auto& l, const auto& r) { return l.first > r.first; };
  std::sort(by_ratio.begin(), by_ratio.end(), descending);
  std::sort(by_excess.begin(), by_excess.end(), descending);
  out.gamma1_sampled = std::sqrt(by_ratio.front().first);
  out.alpha2_sampled = eps_m + std::max(0.0, by_excess.front().first);

  // Ipopt works in coordinates of order one (dsn~eq45-worst-case-scaling~1): v = offset + scale .* y,
  // x = the centre of D plus its half-widths .* s with s in [-1, 1] (fixed where D is flat), and
  // Ztilde = rho u with rho_min / rho <= ||u|| <= 1. The F-15's D spans inputs from 1e-3 to 1e3 and
  // its rho reaches 1e11 (R = sup ||zeta||), where the KKT tolerance of 1e-9 on unscaled variables
  // is not reachable; the objectives' gradients scale by the same factors (chain rule).
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(nx + nz), scale = Eigen::VectorXd::Constant(nx + nz, rho);
  offset.head(nx) = 0.5 * (D.lower + D.upper);
  scale.head(nx) = 0.5 * (D.upper - D.lower);
  const auto to_v = [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(offset + scale.cwiseProduct(y)); };
  const auto to_y = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (scale(i) > 0.0) y(i) = (v(i) - offset(i)) / scale(i);
    }
    return y;
  };
  NlpProblem p;
  p.x_lower = Eigen::VectorXd::Constant(nx + nz, -kIpoptUnbounded);
  p.x_upper = Eigen::VectorXd::Constant(nx + nz, kIpoptUnbounded);
  p.x_lower.head(nx) = to_y(D.lower);
  p.x_upper.head(nx) = to_y(D.upper);
  p.g_lower = Eigen::VectorXd::Constant(1, (rho_min / rho) * (rho_min / rho));
  p.g_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.g = [&](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, y.tail(nz).squaredNorm()); };
  p.jac_g = [&](const Eigen::VectorXd& y) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(1, nx + nz);
    J.rightCols(nz) = 2.0 * y.tail(nz).transpose();
    return J;
  };
  const NlpOptions options{1e-9, 400, 1e-8};  // ||u||^2 <= 1: the feasibility tolerance relative
  std::vector<Eigen::VectorXd> ratio_starts, excess_starts;
  for (int s = 0; s < sampling.starts; ++s) {
    ratio_starts.push_back(to_y(by_ratio[static_cast<std::size_t>(s)].second));
    excess_starts.push_back(to_y(by_excess[static_cast<std::size_t>(s)].second));
  }
  // The runs' points back in the coordinates v of the problem's statement.
  const auto in_v = [&](MultiStart search) {
    search.best.x = to_v(search.best.x);
    for (auto& run : search.runs) run.x = to_v(run.x);
    return search;
  };

  // Ipopt's tolerance is absolute on the gradient of the objective it minimises; each objective is
  // divided by its size at the best sample (at least 1), so that the tolerance is relative to that
  // size (dsn~eq45-worst-case-scaling~1): the F-15's ratios reach 1e10.
  p.objective_scale = 1.0 / std::max(1.0, std::abs(by_ratio.front().first));
  p.f = [&](const Eigen::VectorXd& y) { return -ratio_at(to_v(y)); };
  p.grad_f = [&](const Eigen::VectorXd& y) {
    Eigen::VectorXd g;
    residual_ratio(a, ideal, D, to_v(y), &g);
    return Eigen::VectorXd(-scale.cwiseProduct(g));
  };
  out.gamma_search = in_v(minimize(p, ratio_starts, options));
  out.gamma1 = std::max(out.gamma1_sampled, std::sqrt(std::max(0.0, -out.gamma_search.best.f)));
  const WeightErrorPoint at = split_point(out.gamma_search.best.x, ideal, nx);
  out.gamma1_state = at.x;
  out.gamma1_weight_error = at.z;

  p.objective_scale = 1.0 / std::max(1.0, std::abs(by_excess.front().first));
  p.f = [&](const Eigen::VectorXd& y) { return -excess_at(to_v(y)); };
  p.grad_f = [&](const Eigen::VectorXd& y) {
    Eigen::VectorXd g;
    approximation_excess(a, ideal, D, out.alpha1, to_v(y), &g);
    return Eigen::VectorXd(-scale.cwiseProduct(g));
  };
  out.alpha_search = in_v(minimize(p, excess_starts, options));
  out.alpha2 = std::max(out.alpha2_sampled, eps_m + std::max(0.0, -out.alpha_search.best.f));
  out.W_star_eq18 = (out.alpha2 - eps_m) / (2.0 * out.alpha1);
  return out;
}

}  // namespace andi::stability
