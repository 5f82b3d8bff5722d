#pragma once
// Eigenvalues, singular values and definiteness of dense matrices, by Eigen's decompositions,
// behind plain functions. Each decomposition template costs 5 to 18 CPU-seconds of instantiation
// at -O3 (GCC 12: SelfAdjointEigenSolver 9, JacobiSVD 12, EigenSolver 18, measured alone); here
// each is instantiated once, in spectra.cpp, rather than in every file that needs it. The
// general eigenvalues are linalg::eigenvalues (lyapunov.hpp), from the real Schur form that the
// Lyapunov solver computes anyway.
#include <Eigen/Dense>

namespace andi::linalg {

// The largest singular value ||M||_2 (JacobiSVD); 0 for an empty matrix.
double spectral_norm(const Eigen::MatrixXd& M);

// The singular values of M in decreasing order (JacobiSVD).
Eigen::VectorXd singular_values(const Eigen::MatrixXd& M);

// The eigenvalues of the symmetric matrix S in increasing order (SelfAdjointEigenSolver, which
// reads the lower triangle only).
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& S);

// The eigenvalues (increasing) and orthonormal eigenvectors (the columns, in the same order) of
// the symmetric matrix S.
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& S);

// Whether the Cholesky factorisation of the symmetric matrix S succeeds (LLT, lower triangle):
// S positive definite to rounding.
bool cholesky_succeeds(const Eigen::MatrixXd& S);

// The largest real part of the eigenvalues of the square matrix A (A is Hurwitz iff it is < 0).
double spectral_abscissa(const Eigen::MatrixXd& A);

// The largest modulus of the eigenvalues of the square matrix A (A is Schur stable iff it is < 1).
double spectral_radius(const Eigen::MatrixXd& A);

}  // namespace andi::linalg
