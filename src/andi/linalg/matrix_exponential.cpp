#include "andi/linalg/matrix_exponential.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace andi::linalg {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& A) { return A.exp(); }

}  // namespace andi::linalg
