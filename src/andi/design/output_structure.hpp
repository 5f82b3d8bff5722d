#pragma once
// The output structure of Section IV.A: the relative degree r = (r_1..r_m), the channel-major
// stacking of the outputs and their derivatives (eq20), the integrator-chain matrices A, B
// (eq20, eq21), the measurement matrix C (eq31), and the matched output dynamics (eq19).
#include <Eigen/Dense>
#include <vector>

#include "andi/design/design_error.hpp"

namespace andi::design {

// The vector relative degree r = (r_1, ..., r_m), every r_i >= 1, m >= 1. Entry
// offset(i) + j of a stacked vector (ybar, y_M, E, Ehat) is the j-th derivative of channel i
// (0-based i and j, j < r_i).
class RelativeDegree {
 public:
  // Throws DimensionError when `orders` is empty or holds an order < 1.
  explicit RelativeDegree(std::vector<Eigen::Index> orders);

  Eigen::Index channels() const { return static_cast<Eigen::Index>(orders_.size()); }  // m
  Eigen::Index total() const { return total_; }                                        // r_t
  Eigen::Index order(Eigen::Index i) const;                                            // r_i
  Eigen::Index offset(Eigen::Index i) const;                                           // sum_{k<i} r_k
  Eigen::Index last(Eigen::Index i) const { return offset(i) + order(i) - 1; }         // y_i^(r_i - 1)
  Eigen::Index index(Eigen::Index i, Eigen::Index j) const;                            // y_i^(j)
  const std::vector<Eigen::Index>& orders() const { return orders_; }

  bool operator==(const RelativeDegree&) const = default;

 private:
  std::vector<Eigen::Index> orders_;
  std::vector<Eigen::Index> offsets_;
  Eigen::Index total_ = 0;
};

// eq20, eq21 and the C of eq31: A = blockdiag(A_i) (ones on the superdiagonal of each block),
// B = blockdiag(B_i) (B_i the last unit vector of R^{r_i}), C = blockdiag(c_i) (c_i the first
// unit row).
struct IntegratorChain {
  RelativeDegree r;
  Eigen::MatrixXd A;  // r_t x r_t
  Eigen::MatrixXd B;  // r_t x m
  Eigen::MatrixXd C;  // m x r_t
};
IntegratorChain integrator_chain(const RelativeDegree& r);

// eq20: stacks the channel vectors y_i (size r_i each) into ybar (size r_t), and back.
Eigen::VectorXd stack_channels(const RelativeDegree& r, const std::vector<Eigen::VectorXd>& blocks);
Eigen::VectorXd channel_block(const RelativeDegree& r, const Eigen::VectorXd& stacked, Eigen::Index i);

// B v for v in R^m without forming B: v_i placed at the highest derivative of channel i.
Eigen::VectorXd apply_B(const RelativeDegree& r, const Eigen::VectorXd& v);
// C x for x in R^{r_t}: the first entry of every channel block.
Eigen::VectorXd apply_C(const RelativeDegree& r, const Eigen::VectorXd& x);

// eq19: ybar_dot = A ybar + B (nu + Delta + d), the matched output dynamics (truth side and
// tests: the benchmark plant is written in this form).
Eigen::VectorXd output_dynamics(const IntegratorChain& chain, const Eigen::VectorXd& ybar, const Eigen::VectorXd& nu,
                                const Eigen::VectorXd& Delta, const Eigen::VectorXd& d);

// Size check shared by the design functions: throws DimensionError "<what>: <name> has n
// entries, expected k" when v.size() != expected.
void require_size(const Eigen::VectorXd& v, Eigen::Index expected, const char* what, const char* name);
// The same for a matrix: DimensionError "<what>: <name> is RxC, expected rowsxcols".
void require_matrix(const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const char* what, const char* name);

}  // namespace andi::design
