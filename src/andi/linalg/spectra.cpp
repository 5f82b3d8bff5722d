#include "andi/linalg/spectra.hpp"

#include <algorithm>
#include <complex>
#include <limits>

#include "andi/linalg/lyapunov.hpp"

namespace andi::linalg {

double spectral_norm(const Eigen::MatrixXd& M) { return M.size() == 0 ? 0.0 : singular_values(M)(0); }

Eigen::VectorXd singular_values(const Eigen::MatrixXd& M) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& S) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues();
}

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& S) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  return {eig.eigenvalues(), eig.eigenvectors()};
}

bool cholesky_succeeds(const Eigen::MatrixXd& S) { return Eigen::LLT<Eigen::MatrixXd>(S).info() == Eigen::Success; }

double spectral_abscissa(const Eigen::MatrixXd& A) {
  double largest = -std::numeric_limits<double>::infinity();
  for (const std::complex<double>& lambda : eigenvalues(A)) largest = std::max(largest, lambda.real());
  return largest;
}

double spectral_radius(const Eigen::MatrixXd& A) {
  double largest = 0.0;
  for (const std::complex<double>& lambda : eigenvalues(A)) largest = std::max(largest, std::abs(lambda));
  return largest;
}

}  // namespace andi::linalg
