#include "andi/linalg/lyapunov.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "andi/linalg/spectra.hpp"
#include "andi/core/require.hpp"

namespace andi::linalg {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Diagonal blocks of a real Schur form T: start index and size (1 or 2) of each.
struct Block {
  Eigen::Index start;
  Eigen::Index size;
};

std::vector<Block> schur_blocks(const Eigen::MatrixXd& T) {
  std::vector<Block> blocks;
  const Eigen::Index n = T.rows();
  for (Eigen::Index i = 0; i < n;) {
    const bool pair = i + 1 < n && T(i + 1, i) != 0.0;
    blocks.push_back({i, pair ? 2 : 1});
    i += pair ? 2 : 1;
  }
  return blocks;
}

std::vector<std::complex<double>> block_eigenvalues(const Eigen::MatrixXd& T, const Block& b) {
  if (b.size == 1) return {std::complex<double>(T(b.start, b.start), 0.0)};
  const double a = T(b.start, b.start), bb = T(b.start, b.start + 1);
  const double c = T(b.start + 1, b.start), d = T(b.start + 1, b.start + 1);
  const double mean = 0.5 * (a + d);
  const double disc = 0.25 * (a - d) * (a - d) + bb * c;  // negative for a complex pair
  const std::complex<double> root = std::sqrt(std::complex<double>(disc, 0.0));
  return {mean + root, mean - root};
}

void require_finite_square(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  if (A.rows() != A.cols() || Q.rows() != A.rows() || Q.cols() != A.cols()) {
    std::ostringstream msg;
    msg << "Lyapunov equation (req~eq14~1): A is " << A.rows() << "x" << A.cols() << " and Q is " << Q.rows() << "x"
        << Q.cols() << "; both must be square of the same size";
    throw InvalidLyapunovInput(msg.str());
  }
  if (A.rows() == 0) throw InvalidLyapunovInput("Lyapunov equation (req~eq14~1): A is empty");
  if (!all_finite(A) || !all_finite(Q)) {
    throw InvalidLyapunovInput("Lyapunov equation (req~eq14~1): A or Q has a non-finite entry");
  }
}

}  // namespace

std::string format_complex(std::complex<double> z) {
  std::ostringstream out;
  out.precision(6);
  out << z.real();
  if (z.imag() != 0.0) out << (z.imag() < 0 ? " - " : " + ") << std::abs(z.imag()) << "i";
  return out.str();
}

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::RealSchur<Eigen::MatrixXd> schur(A, /*computeU=*/false);
  const Eigen::MatrixXd& T = schur.matrixT();
  std::vector<std::complex<double>> values;
  for (const auto& b : schur_blocks(T)) {
    for (const auto& v : block_eigenvalues(T, b)) values.push_back(v);
  }
  return values;
}

// [impl->req~eq14~1]
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  require_finite_square(A, Q);
  const Eigen::Index n = A.rows();
  // A = U T U^T with T quasi-upper-triangular; with P = U X U^T the equation becomes
  // T^T X + X T = C, C = -U^T Q U, solved block by block in increasing row and column order.
  const Eigen::RealSchur<Eigen::MatrixXd> schur(A);
  const Eigen::MatrixXd& T = schur.matrixT();
  const Eigen::MatrixXd& U = schur.matrixU();
  const std::vector<Block> blocks = schur_blocks(T);

  const double threshold = kSingularSumTolerance * static_cast<double>(n) * kEps * std::max(1.0, A.norm());
  std::vector<std::complex<double>> lambda;
  for (const auto& b : blocks) {
    for (const auto& v : block_eigenvalues(T, b)) lambda.push_back(v);
  }
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    for (std::size_t j = i; j < lambda.size(); ++j) {
      if (std::abs(lambda[i] + lambda[j]) <= threshold) {
        throw LyapunovSingularError("Lyapunov equation (req~eq14~1) has no unique solution: eigenvalues " +
                                        format_complex(lambda[i]) + " and " + format_complex(lambda[j]) +
                                        " of A sum to zero",
                                    lambda[i], lambda[j]);
      }
    }
  }

  const Eigen::MatrixXd C = -(U.transpose() * Q * U);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, n);
  for (const Block& bj : blocks) {
    for (const Block& bi : blocks) {
      const Eigen::Index i0 = bi.start, p = bi.size, j0 = bj.start, q = bj.size;
      // R = C_ij - sum_{k<i} (T_ki)^T X_kj - sum_{k<j} X_ik T_kj
      Eigen::MatrixXd R = C.block(i0, j0, p, q);
      if (i0 > 0) R.noalias() -= T.block(0, i0, i0, p).transpose() * X.block(0, j0, i0, q);
      if (j0 > 0) R.noalias() -= X.block(i0, 0, p, j0) * T.block(0, j0, j0, q);
      // T_ii^T Y + Y T_jj = R as a Kronecker system of size p*q <= 4 (column-major vec).
      const Eigen::MatrixXd Tii = T.block(i0, i0, p, p);
      const Eigen::MatrixXd Tjj = T.block(j0, j0, q, q);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(p * q, p * q);
      for (Eigen::Index c = 0; c < q; ++c) {
        K.block(c * p, c * p, p, p) += Tii.transpose();
        for (Eigen::Index d = 0; d < q; ++d) K.block(d * p, c * p, p, p).diagonal().array() += Tjj(c, d);
      }
      const Eigen::VectorXd y = K.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(R.data(), p * q));
      X.block(i0, j0, p, q) = Eigen::Map<const Eigen::MatrixXd>(y.data(), p, q);
    }
  }
  return U * X * U.transpose();
}

// [impl->req~eq14~1]
Eigen::MatrixXd solve_lyapunov_positive_definite(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  require_finite_square(A, Q);
  // Symmetric to rounding (as a product such as U D U^T is) counts as symmetric.
  const double asymmetry = (Q - Q.transpose()).norm();
  const double threshold = 100.0 * static_cast<double>(Q.rows()) * kEps * Q.norm();
  if (asymmetry > threshold) {
    std::ostringstream os;
    os.precision(3);
    os << "Lyapunov equation (req~eq14~1): Q is not symmetric: ||Q - Q^T||_F = " << asymmetry
       << " exceeds the rounding allowance 100 n eps ||Q||_F = " << threshold;
    throw InvalidLyapunovInput(os.str());
  }
  const Eigen::MatrixXd Q_sym = 0.5 * (Q + Q.transpose());
  if (!cholesky_succeeds(Q_sym)) {
    throw InvalidLyapunovInput("Lyapunov equation (req~eq14~1): Q is not positive definite");
  }
  std::vector<std::complex<double>> offending;
  for (const auto& v : eigenvalues(A)) {
    if (!std::isless(v.real(), 0.0)) offending.push_back(v);
  }
  if (!offending.empty()) {
    std::string list;
    for (const auto& v : offending) list += (list.empty() ? "" : ", ") + format_complex(v);
    throw NotHurwitzError(
        "Lyapunov equation (req~eq14~1): A is not Hurwitz, so no positive definite P exists; "
        "eigenvalues with non-negative real part: " +
            list,
        offending);
  }
  const Eigen::MatrixXd P = solve_lyapunov(A, Q_sym);
  return 0.5 * (P + P.transpose());
}

}  // namespace andi::linalg
