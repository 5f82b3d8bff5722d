#include "andi/stability/assumptions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "andi/core/number_text.hpp"
#include "andi/linalg/lyapunov.hpp"
#include "andi/linalg/spectra.hpp"
#include "andi/nn/shl_network.hpp"
#include "andi/stability/nlp.hpp"

namespace andi::stability {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string point(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  std::ostringstream out;
  out.precision(6);
  out << "x = (" << x.transpose() << "), u = (" << u.transpose() << ")";
  return out.str();
}

double singular_ratio(const Eigen::MatrixXd& J) {
  const Eigen::VectorXd s = linalg::singular_values(J);
  return s(0) > 0.0 ? s(s.size() - 1) / s(0) : 0.0;
}

// Over the sample, channel by channel: the smallest |J_ii|, and whether J_ii changes sign.
struct ChannelScan {
  double min_abs = kInf;
  double max_abs = 0.0;
  double min_value = kInf, max_value = -kInf;
  std::size_t at_min = 0, at_neg = 0, at_pos = 0;
};
void scan(ChannelScan& c, double v, std::size_t k) {
  if (std::abs(v) < c.min_abs) {
    c.min_abs = std::abs(v);
    c.at_min = k;
  }
  c.max_abs = std::max(c.max_abs, std::abs(v));
  if (v < c.min_value) {
    c.min_value = v;
    c.at_neg = k;
  }
  if (v > c.max_value) {
    c.max_value = v;
    c.at_pos = k;
  }
}

// A nonvanishing effectiveness: no sign change over the sample (a change proves a zero between
// the two points, the derivative being continuous on a connected box) and no numerical zero.
AssumptionCheck nonvanishing(const std::string& item, const char* symbol, const std::vector<ChannelScan>& channels,
                             const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& pts) {
  AssumptionCheck c;
  c.item = item;
  c.points = static_cast<int>(pts.size());
  double margin = kInf;
  std::string detail;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelScan& s = channels[i];
    const std::string name = std::string(symbol) + "_" + std::to_string(i + 1) + std::to_string(i + 1);
    double m = s.min_abs;
    std::string d =
        "min |" + name + "| = " + six_digits(s.min_abs) + " at " + point(pts[s.at_min].first, pts[s.at_min].second);
    if (s.min_value < 0.0 && s.max_value > 0.0) {
      m = -std::min(-s.min_value, s.max_value);
      d = name + " changes sign: " + six_digits(s.min_value) + " at " +
          point(pts[s.at_neg].first, pts[s.at_neg].second) + " and " + six_digits(s.max_value) + " at " +
          point(pts[s.at_pos].first, pts[s.at_pos].second) + ", so it vanishes between them";
    } else if (s.min_abs <= kStructuralZero * (1.0 + s.max_abs)) {
      m = -s.min_abs;
      d = name + " is numerically zero (" + six_digits(s.min_abs) + ") at " +
          point(pts[s.at_min].first, pts[s.at_min].second);
    }
    if (m < margin) {
      margin = m;
      worst = s.at_min;
    }
    detail += (detail.empty() ? "" : "; ") + d;
  }
  c.verdict = verdict_from_margin(margin, detail);
  c.worst_x = pts[worst].first;
  c.worst_u = pts[worst].second;
  return c;
}

}  // namespace

// [impl->dsn~asm3-check-domain~1]
std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> sample_domain(const CheckDomain& d, const ndi::Plant& plant) {
  const Eigen::Index n = plant.state_size(), m = plant.control_size();
  if (d.x_lower.size() != n || d.x_upper.size() != n || d.u_lower.size() != m || d.u_upper.size() != m ||
      d.samples < 0 || d.x_lower.hasNaN() || d.x_upper.hasNaN() || d.u_lower.hasNaN() || d.u_upper.hasNaN() ||
      !(d.x_lower.array() <= d.x_upper.array()).all() || !(d.u_lower.array() <= d.u_upper.array()).all()) {
    throw StabilityInputError("assumption checks (dsn~asm3-check-domain~1): the box must have " + std::to_string(n) +
                              " states and " + std::to_string(m) + " controls with lower <= upper");
  }
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> pts;
  pts.emplace_back(0.5 * (d.x_lower + d.x_upper), 0.5 * (d.u_lower + d.u_upper));
  nn::SeededUniform draw(d.seed);
  for (int k = 0; k < d.samples; ++k) {
    Eigen::VectorXd x(n), u(m);
    for (Eigen::Index i = 0; i < n; ++i) x(i) = draw.next(d.x_lower(i), d.x_upper(i));
    for (Eigen::Index i = 0; i < m; ++i) u(i) = draw.next(d.u_lower(i), d.u_upper(i));
    pts.emplace_back(x, u);
  }
  return pts;
}

// [impl->req~asm1~1]
// [impl->dsn~asm1-relative-degree-check~1]
AssumptionCheck relative_degree_check(const ndi::Plant& plant, const CheckDomain& domain) {
  const std::vector<int> r = plant.relative_degree();
  const int r_t = ndi::total_relative_degree(plant);
  const auto pts = sample_domain(domain, plant);
  AssumptionCheck c;
  c.item = "req~asm1~1";
  c.points = static_cast<int>(pts.size());
  double rank_margin = kInf, structure_gap = 0.0;
  std::string structure;
  std::size_t worst = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::VectorXd& x =
        pts[k].first;  // named references: lambdas capture them (clang 14 cannot capture bindings)
    const Eigen::VectorXd& u = pts[k].second;
    const Eigen::MatrixXd D =
        central_difference_jacobian([&](const Eigen::VectorXd& z) { return plant.output_chain(z); }, x);
    const Eigen::MatrixXd Fu =
        central_difference_jacobian([&](const Eigen::VectorXd& v) { return plant.derivative(x, v); }, u);
    const Eigen::VectorXd chain = plant.output_chain(x), chain_rate = D * plant.derivative(x, u);
    const Eigen::MatrixXd dependence = D * Fu;  // d (chain entries' time derivatives) / du
    const double scale = 1.0 + D.norm() * Fu.norm();
    Eigen::Index offset = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      for (int j = 0; j + 1 < r[i]; ++j) {  // entry y_i^(j), whose derivative is y_i^(j+1), j + 1 < r_i
        const Eigen::Index row = offset + j;
        const double dep = dependence.row(row).norm() / scale;
        const double mismatch =
            std::abs(chain_rate(row) - chain(row + 1)) / (1.0 + std::abs(chain_rate(row)) + std::abs(chain(row + 1)));
        const double gap = std::max(dep, mismatch);
        if (gap > kStructuralZero && gap > structure_gap) {
          structure_gap = gap;
          worst = k;
          structure =
              "channel " + std::to_string(i + 1) + ": the derivative of y^(" + std::to_string(j) + ") " +
              (dep > kStructuralZero ? "depends on u (relative " + six_digits(dep) + ")"
                                     : "is not the next chain entry (relative gap " + six_digits(mismatch) + ")") +
              " at " + point(x, u) + ", so r_" + std::to_string(i + 1) + " = " + std::to_string(r[i]) +
              " is not the relative degree";
        }
      }
      offset += r[i];
    }
    const Eigen::MatrixXd J =
        central_difference_jacobian([&](const Eigen::VectorXd& v) { return plant.highest_derivative(x, v); }, u);
    const double ratio = singular_ratio(J);
    if (structure_gap == 0.0 && ratio < rank_margin) {
      rank_margin = ratio;
      worst = k;
    }
  }
  if (structure_gap > 0.0) {
    c.verdict = {Outcome::fails, -structure_gap, structure};
  } else {
    c.verdict = verdict_from_margin(rank_margin - kStructuralZero,
                                    "no output derivative below r_i depends on u (r_t = " + std::to_string(r_t) +
                                        "); smallest sigma_min(J) / sigma_max(J) = " + six_digits(rank_margin) +
                                        " at " + point(pts[worst].first, pts[worst].second));
  }
  c.worst_x = pts[worst].first;
  c.worst_u = pts[worst].second;
  return c;
}

// [impl->req~asm2~1]
// [impl->dsn~asm2-numerical-check~1]
AssumptionCheck internal_dynamics_check(const ndi::Plant& plant,
                                        const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& points) {
  const Eigen::Index n = plant.state_size();
  const int r_t = ndi::total_relative_degree(plant);
  AssumptionCheck c;
  c.item = "req~asm2~1";
  c.points = static_cast<int>(points.size());
  if (n == r_t) {
    c.verdict = {Outcome::holds, kInf,
                 "vacuous: n = r_t = " + std::to_string(r_t) + ", the plant has no internal state"};
    return c;
  }
  if (points.empty()) throw StabilityInputError("Assumption 2 check (dsn~asm2-numerical-check~1): no points given");
  double rightmost = -kInf;
  for (const auto& point_xu : points) {
    const Eigen::VectorXd& x =
        point_xu.first;  // named references: lambdas capture them (clang 14 cannot capture bindings)
    const Eigen::VectorXd& u = point_xu.second;
    const Eigen::MatrixXd Dxi =
        central_difference_jacobian([&](const Eigen::VectorXd& z) { return plant.output_chain(z); }, x);
    const Eigen::MatrixXd Dphi =
        central_difference_jacobian([&](const Eigen::VectorXd& z) { return plant.internal_state(z); }, x);
    Eigen::MatrixXd T(n, n);
    T << Dxi, Dphi;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(T);
    if (!lu.isInvertible()) {
      throw StabilityInputError("Assumption 2 check (dsn~asm2-numerical-check~1): (xi, phi) do not determine x at " +
                                point(x, u));
    }
    const Eigen::MatrixXd T_phi = lu.inverse().rightCols(n - r_t);
    const Eigen::MatrixXd Fx =
        central_difference_jacobian([&](const Eigen::VectorXd& z) { return plant.derivative(z, u); }, x);
    for (const auto& ev : linalg::eigenvalues(Eigen::MatrixXd(Dphi * Fx * T_phi))) {
      if (ev.real() > rightmost) {
        rightmost = ev.real();
        c.worst_x = x;
        c.worst_u = u;
      }
    }
  }
  c.verdict = verdict_from_margin(
      -rightmost, "max Re eig(d f_o / d phi) = " + six_digits(rightmost) + " at " + point(c.worst_x, c.worst_u));
  return c;
}

// [impl->req~asm3~1]
// [impl->req~asm4~1]
// [impl->req~eq6~1]
// [impl->dsn~eq6-mimo-sign-condition~1]
EffectivenessChecks effectiveness_checks(const ndi::Plant& plant, const ndi::OnboardModel& model,
                                         const CheckDomain& domain) {
  const auto pts = sample_domain(domain, plant);
  const Eigen::Index m = plant.control_size();
  std::vector<ChannelScan> truth(static_cast<std::size_t>(m)), onboard(static_cast<std::size_t>(m)),
      product(static_cast<std::size_t>(m));
  EffectivenessChecks out;
  out.min_mimo_real_part = kInf;
  double min_model_rank = kInf;
  std::size_t at_model_rank = 0, at_mimo = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::VectorXd& x =
        pts[k].first;  // named references: lambdas capture them (clang 14 cannot capture bindings)
    const Eigen::VectorXd& u = pts[k].second;
    const Eigen::VectorXd meas = plant.measurement(x);
    const Eigen::MatrixXd J =
        central_difference_jacobian([&](const Eigen::VectorXd& v) { return plant.highest_derivative(x, v); }, u);
    const Eigen::MatrixXd Jhat =
        central_difference_jacobian([&](const Eigen::VectorXd& v) { return model.pseudocontrol(meas, v); }, u);
    for (Eigen::Index i = 0; i < m; ++i) {
      scan(truth[static_cast<std::size_t>(i)], J(i, i), k);
      scan(onboard[static_cast<std::size_t>(i)], Jhat(i, i), k);
      scan(product[static_cast<std::size_t>(i)], J(i, i) * Jhat(i, i), k);
    }
    const double rank = singular_ratio(Jhat);
    if (rank < min_model_rank) {
      min_model_rank = rank;
      at_model_rank = k;
    }
    if (rank > kStructuralZero) {
      for (const auto& ev : linalg::eigenvalues(Eigen::MatrixXd(J * Jhat.inverse()))) {
        if (ev.real() < out.min_mimo_real_part) {
          out.min_mimo_real_part = ev.real();
          at_mimo = k;
        }
      }
    }
  }
  out.true_effectiveness = nonvanishing("req~asm3~1", "J", truth, pts);
  out.model_effectiveness = nonvanishing("req~asm4~1", "Jhat", onboard, pts);
  if (out.model_effectiveness.verdict.holds() && !std::isgreater(min_model_rank, kStructuralZero)) {
    out.model_effectiveness.verdict = {Outcome::fails, -min_model_rank,
                                       "Jhat is singular (sigma_min / sigma_max = " + six_digits(min_model_rank) +
                                           ") at " + point(pts[at_model_rank].first, pts[at_model_rank].second)};
  }
  out.mimo_flag = !std::isgreater(out.min_mimo_real_part, 0.0);

  AssumptionCheck& s = out.sign_condition;
  s.item = "req~eq6~1";
  s.points = static_cast<int>(pts.size());
  double margin = kInf;
  std::size_t worst = 0, channel = 0;
  for (std::size_t i = 0; i < product.size(); ++i) {
    if (product[i].min_value < margin) {
      margin = product[i].min_value;
      worst = product[i].at_neg;
      channel = i;
    }
  }
  s.worst_x = pts[worst].first;
  s.worst_u = pts[worst].second;
  s.verdict = verdict_from_margin(
      margin, "smallest Jhat_ii J_ii = " + six_digits(margin) + " (channel " + std::to_string(channel + 1) + ") at " +
                  point(s.worst_x, s.worst_u) +
                  "; MIMO diagnostic: min Re eig(J Jhat^-1) = " + six_digits(out.min_mimo_real_part) + " at " +
                  point(pts[at_mimo].first, pts[at_mimo].second) + (out.mimo_flag ? " (flagged)" : ""));
  return out;
}

// [impl->req~eq22~1]
// [impl->dsn~eq22-disturbance-bound~1]
Verdict disturbance_bound_check(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& d, double d_m) {
  if (!std::isgreaterequal(d_m, 0.0) || !std::isfinite(d_m) || t.size() != d.size() || d.empty()) {
    throw StabilityInputError("eq22 check (dsn~eq22-disturbance-bound~1): d_m = " + six_digits(d_m) +
                              " must be finite and >= 0, with one time per disturbance sample");
  }
  double largest = -1.0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d[k].norm() > largest) {
      largest = d[k].norm();
      at = k;
    }
  }
  // ||d|| <= d_m: a margin of zero holds (d = 0 with d_m = 0 is exact, not a failure).
  Verdict v{
      largest <= d_m ? Outcome::holds : Outcome::fails, d_m - largest,
      "max ||d|| = " + six_digits(largest) + " at t = " + six_digits(t[at]) + " s against d_m = " + six_digits(d_m)};
  return v;
}

}  // namespace andi::stability
