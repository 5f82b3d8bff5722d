#pragma once
// The matrix exponential e^A, by Eigen's MatrixFunctions (Pade approximant with scaling and
// squaring). One function, so that Eigen's template is instantiated in one translation unit
// (about 4 CPU-seconds of compilation each time) rather than in every file that needs e^A.
#include <Eigen/Dense>

namespace andi::linalg {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& A);

}  // namespace andi::linalg
