#include "andi/design/control_law.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "andi/linalg/spectra.hpp"
#include "andi/core/require.hpp"

namespace andi::design {
namespace {

void require_gains(const MatchingGains& g, const char* what) {
  if (g.K_e.rows() != g.K_r.rows() || g.K_r.rows() != g.K_r.cols() || g.K_r.rows() == 0) {
    throw DimensionError(std::string(what) + ": K_e is " + std::to_string(g.K_e.rows()) + "x" +
                         std::to_string(g.K_e.cols()) + " and K_r " + std::to_string(g.K_r.rows()) + "x" +
                         std::to_string(g.K_r.cols()) + "; expected m x r_t and m x m");
  }
}

double two_norm(const Eigen::MatrixXd& M) { return linalg::spectral_norm(M); }

}  // namespace

// eq30 solved row by row (dsn~eq30-gain-solution~1): B selects the rows last(i) of
// B K_e and B K_r, so K_e row i = (A - A_M) row last(i) and K_r row i = B_M row last(i); every
// other row of A - A_M and of B_M must be zero, else eq30 has no solution.
// [impl->req~eq30~1]
// [impl->dsn~eq30-gain-solution~1]
// [impl->req~eq71~1]
MatchingGains matching_gains(const RelativeDegree& r, const Eigen::MatrixXd& A_M, const Eigen::MatrixXd& B_M) {
  const char* what = "gains (req~eq30~1)";
  const Eigen::Index n = r.total(), m = r.channels();
  require_matrix(A_M, n, n, what, "A_M");
  require_matrix(B_M, n, m, what, "B_M");
  if (!all_finite(A_M) || !all_finite(B_M)) throw DesignError("gains (req~eq30~1): A_M or B_M has a non-finite entry");
  const IntegratorChain chain = integrator_chain(r);
  const Eigen::MatrixXd A_minus_A_M = chain.A - A_M;
  MatchingGains g{Eigen::MatrixXd::Zero(m, n), Eigen::MatrixXd::Zero(m, m)};
  std::vector<bool> is_last(static_cast<std::size_t>(n), false);
  for (Eigen::Index i = 0; i < m; ++i) {
    is_last[static_cast<std::size_t>(r.last(i))] = true;
    g.K_e.row(i) = A_minus_A_M.row(r.last(i));
    g.K_r.row(i) = B_M.row(r.last(i));
  }
  for (Eigen::Index row = 0; row < n; ++row) {
    if (is_last[static_cast<std::size_t>(row)]) continue;
    if (!(A_minus_A_M.row(row).array() == 0.0).all() || !(B_M.row(row).array() == 0.0).all()) {
      throw NoMatchingGainsError("gains (dsn~eq30-gain-solution~1): row " + std::to_string(row + 1) +
                                 " of A_M or B_M differs from A or B although it is not the highest derivative of "
                                 "a channel; A_M, B_M are not of the eq25 form and A - B K_e = A_M, B K_r = B_M "
                                 "has no solution");
    }
  }
  // The residuals of eq30 are exactly zero: B K_e and B K_r only copy rows (products with the
  // 0/1 entries of B), and the subtraction A - (A - A_M) is exact where A is 0 or the row is
  // copied back. So the throw below cannot fire for the finite A_M, B_M checked above: at a row
  // last(i) A is 0 and the row is 0 - (0 - A_M) = A_M, exactly; at every other row A - A_M and
  // B_M were required to be zero, so the row is A = A_M; the products add only 1 * x and 0 * x = +-0.
  const double residual_e = (chain.A - chain.B * g.K_e - A_M).cwiseAbs().maxCoeff();
  const double residual_r = (chain.B * g.K_r - B_M).cwiseAbs().maxCoeff();
  if (residual_e != 0.0 || residual_r != 0.0) {
    std::ostringstream msg;  // GCOVR_EXCL_START: unreachable for finite A_M, B_M (the exact rows, comment above)
    msg << "gains (dsn~eq30-gain-solution~1): residuals max|A - B K_e - A_M| = " << residual_e
        << ", max|B K_r - B_M| = " << residual_r << " are not zero";
    throw NoMatchingGainsError(msg.str());
  }  // GCOVR_EXCL_STOP: the end of the unreachable throw above
  return g;
}

// eq30 for a reference model built by reference_model() (eq25 form).
// [impl->req~eq30~1]
MatchingGains matching_gains(const ReferenceModel& model) { return matching_gains(model.r, model.A_M, model.B_M); }

// eq28 with the induced 2-norm (dsn~eq28-gain-norm-bounds~1).
// [impl->req~eq28~1]
// [impl->dsn~eq28-gain-norm-bounds~1]
GainNormBounds gain_norm_bounds(const MatchingGains& gains, std::optional<double> k_em, std::optional<double> k_rm) {
  require_gains(gains, "gain norm bounds (req~eq28~1)");
  GainNormBounds b;
  b.norm_K_e = two_norm(gains.K_e);
  b.norm_K_r = two_norm(gains.K_r);
  const auto bound = [](const char* name, const char* gain, double norm, std::optional<double> given) {
    if (!given) return norm;
    if (!std::isgreaterequal(*given, norm) || !std::isfinite(*given)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "gain norm bounds (dsn~eq28-gain-norm-bounds~1): " << name << " = " << *given << " is below ||" << gain
          << "||_2 = " << norm << " (or not finite)";
      throw DesignError(msg.str());
    }
    return *given;
  };
  b.k_em = bound("k_em", "K_e", b.norm_K_e, k_em);
  b.k_rm = bound("k_rm", "K_r", b.norm_K_r, k_rm);
  return b;
}

// eq26: E = y_M - ybar.
// [impl->req~eq26~1]
Eigen::VectorXd tracking_error(const Eigen::VectorXd& y_M, const Eigen::VectorXd& ybar) {
  require_size(ybar, y_M.size(), "tracking error (req~eq26~1)", "ybar");
  return y_M - ybar;
}

// eq27: nu_dc = K_e Ehat, nu_rm = K_r y_c - K_e y_M, nu = nu_dc + nu_rm - nu_ad.
// [impl->req~eq27~1]
// [impl->dsn~eq27-error-estimate~1]
// [impl->dsn~eq23-hedge-input~1]
// [impl->req~eq71~1]
// [impl->dsn~eq71-observer-estimate~1]
// [impl->req~fig8~1]
Pseudocontrol pseudocontrol(const MatchingGains& gains, const Eigen::VectorXd& E_hat, const Eigen::VectorXd& y_M,
                            const Eigen::VectorXd& y_c, const Eigen::VectorXd& nu_ad) {
  const char* what = "pseudocontrol (req~eq27~1)";
  require_gains(gains, what);
  require_size(E_hat, gains.K_e.cols(), what, "Ehat");
  require_size(y_M, gains.K_e.cols(), what, "y_M");
  require_size(y_c, gains.K_r.cols(), what, "y_c");
  require_size(nu_ad, gains.K_r.rows(), what, "nu_ad");
  Pseudocontrol p;
  p.nu_dc = gains.K_e * E_hat;
  p.nu_rm = gains.K_r * y_c - gains.K_e * y_M;
  p.nu_ad = nu_ad;
  p.nu = p.nu_dc + p.nu_rm - p.nu_ad;
  return p;
}

// Delta - nu_ad + d - K_e Etilde, the matched term of eq29, eq31, eq35.
// [impl->req~eq29~1]
Eigen::VectorXd matched_term(const MatchingGains& gains, const MatchedTerms& t) {
  const char* what = "matched term (req~eq29~1)";
  require_gains(gains, what);
  const Eigen::Index m = gains.K_r.rows();
  require_size(t.Delta, m, what, "Delta");
  require_size(t.nu_ad, m, what, "nu_ad");
  require_size(t.d, m, what, "d");
  require_size(t.E_tilde, gains.K_e.cols(), what, "Etilde");
  return t.Delta - t.nu_ad + t.d - gains.K_e * t.E_tilde;
}

// eq29: (A - B K_e) ybar + B K_r y_c + B (Delta - nu_ad + d - K_e Etilde).
// [impl->req~eq29~1]
Eigen::VectorXd closed_loop_output_derivative(const IntegratorChain& chain, const MatchingGains& gains,
                                              const Eigen::VectorXd& ybar, const Eigen::VectorXd& y_c,
                                              const MatchedTerms& terms) {
  const char* what = "closed-loop output dynamics (req~eq29~1)";
  require_matrix(gains.K_e, chain.r.channels(), chain.r.total(), what, "K_e");
  require_size(ybar, chain.r.total(), what, "ybar");
  require_size(y_c, chain.r.channels(), what, "y_c");
  const Eigen::VectorXd w = matched_term(gains, terms);
  return (chain.A - chain.B * gains.K_e) * ybar + chain.B * (gains.K_r * y_c) + chain.B * w;
}

// eq31: A_M E - B (Delta - nu_ad + d - K_e Etilde); eq72 is its second-order block.
// [impl->req~eq31~1]
// [impl->req~eq72~1]
Eigen::VectorXd tracking_error_derivative(const ReferenceModel& model, const MatchingGains& gains,
                                          const Eigen::VectorXd& E, const MatchedTerms& terms) {
  const char* what = "tracking-error dynamics (req~eq31~1)";
  require_matrix(gains.K_e, model.r.channels(), model.r.total(), what, "K_e");
  require_size(E, model.r.total(), what, "E");
  return model.A_M * E - apply_B(model.r, matched_term(gains, terms));
}

}  // namespace andi::design
