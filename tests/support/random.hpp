#pragma once
// Random test data from an explicit seed (RapidCheck draws the seed and the sizes, so a
// failing case shrinks to small sizes and prints the seed that reproduces it).
#include <Eigen/Dense>
#include <cstdint>

#include "andi/linalg/lyapunov.hpp"
#include "andi/nn/shl_network.hpp"

namespace andi::testing {

// Entries uniform in [-scale, scale].
inline Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed, double scale = 1.0) {
  return nn::SeededUniform(seed).matrix(rows, cols, -scale, scale);
}

// A Hurwitz matrix: a random matrix (generally non-normal, with complex pairs) shifted left
// so that its rightmost eigenvalue sits at -margin.
inline Eigen::MatrixXd random_hurwitz(Eigen::Index n, std::uint64_t seed, double margin) {
  Eigen::MatrixXd M = random_matrix(n, n, seed);
  double rightmost = -1e300;
  for (const auto& v : linalg::eigenvalues(M)) rightmost = std::max(rightmost, v.real());
  M.diagonal().array() -= rightmost + margin;
  return M;
}

// A symmetric positive definite matrix with eigenvalues in [1, 1 + spread].
inline Eigen::MatrixXd random_spd(Eigen::Index n, std::uint64_t seed, double spread = 10.0) {
  const Eigen::MatrixXd M = random_matrix(n, n, seed);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  const Eigen::MatrixXd Qm = qr.householderQ();
  nn::SeededUniform draw(seed ^ 0x5bd1e995ull);
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) d(i) = 1.0 + spread * draw.next();
  return Qm * d.asDiagonal() * Qm.transpose();
}

}  // namespace andi::testing
