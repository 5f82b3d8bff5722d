#include "andi/design/output_structure.hpp"

#include <string>

#include "andi/core/require.hpp"

namespace andi::design {

// eq20: the relative degree r = (r_1..r_m), r_t = sum r_i, and the channel offsets of the
// stacked vectors; sizes refused here are named with the item (dsn~eq24-dimensions~1).
// [impl->req~eq20~1]
// [impl->dsn~eq24-dimensions~1]
RelativeDegree::RelativeDegree(std::vector<Eigen::Index> orders) : orders_(std::move(orders)) {
  if (orders_.empty()) {
    throw DimensionError("relative degree (req~eq20~1): r = () has no channel; m >= 1 is required");
  }
  offsets_.reserve(orders_.size());
  for (std::size_t i = 0; i < orders_.size(); ++i) {
    if (orders_[i] < 1) {
      throw DimensionError("relative degree (req~eq20~1): r_" + std::to_string(i + 1) + " = " +
                           std::to_string(orders_[i]) + "; every r_i must be >= 1");
    }
    offsets_.push_back(total_);
    total_ += orders_[i];
  }
}

Eigen::Index RelativeDegree::order(Eigen::Index i) const {
  if (i < 0 || i >= channels()) {
    throw DimensionError("relative degree (req~eq20~1): channel index " + std::to_string(i) + " outside 0.." +
                         std::to_string(channels() - 1));
  }
  return orders_[static_cast<std::size_t>(i)];
}

Eigen::Index RelativeDegree::offset(Eigen::Index i) const {
  order(i);  // range check
  return offsets_[static_cast<std::size_t>(i)];
}

// eq20's index map: y_i^(j) sits at offset(i) + j (0-based i, j).
// [impl->req~eq20~1]
Eigen::Index RelativeDegree::index(Eigen::Index i, Eigen::Index j) const {
  if (j < 0 || j >= order(i)) {
    throw DimensionError("relative degree (req~eq20~1): derivative " + std::to_string(j) + " of channel " +
                         std::to_string(i + 1) + " outside 0.." + std::to_string(order(i) - 1));
  }
  return offset(i) + j;
}

void require_size(const Eigen::VectorXd& v, Eigen::Index expected, const char* what, const char* name) {
  if (v.size() != expected) {
    throw DimensionError(std::string(what) + ": " + name + " has " + std::to_string(v.size()) + " entries, expected " +
                         std::to_string(expected) + " (dsn~eq24-dimensions~1)");
  }
}

void require_matrix(const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const char* what,
                    const char* name) {
  andi::require_shape<DimensionError>(M, rows, cols, what, name, "dsn~eq24-dimensions~1");
}

// eq20, eq21, and C of eq31: the blocks A_i (ones on the superdiagonal), B_i = e_{r_i},
// c_i = e_1^T, stacked block-diagonally.
// [impl->req~eq20~1]
// [impl->req~eq21~1]
// [impl->req~eq31~1]
IntegratorChain integrator_chain(const RelativeDegree& r) {
  const Eigen::Index n = r.total(), m = r.channels();
  IntegratorChain chain{r, Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, m), Eigen::MatrixXd::Zero(m, n)};
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j + 1 < r.order(i); ++j) chain.A(r.index(i, j), r.index(i, j + 1)) = 1.0;
    chain.B(r.last(i), i) = 1.0;
    chain.C(i, r.offset(i)) = 1.0;
  }
  return chain;
}

// eq20: ybar = [y_1^T ... y_m^T]^T.
// [impl->req~eq20~1]
Eigen::VectorXd stack_channels(const RelativeDegree& r, const std::vector<Eigen::VectorXd>& blocks) {
  if (static_cast<Eigen::Index>(blocks.size()) != r.channels()) {
    throw DimensionError("stacking (req~eq20~1): " + std::to_string(blocks.size()) +
                         " channel vectors for m = " + std::to_string(r.channels()) + " channels");
  }
  Eigen::VectorXd stacked(r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) {
    const Eigen::VectorXd& block = blocks[static_cast<std::size_t>(i)];
    require_size(block, r.order(i), "stacking (req~eq20~1)", "a channel vector");
    stacked.segment(r.offset(i), r.order(i)) = block;
  }
  return stacked;
}

// eq20 read back: the block y_i of a stacked vector.
// [impl->req~eq20~1]
Eigen::VectorXd channel_block(const RelativeDegree& r, const Eigen::VectorXd& stacked, Eigen::Index i) {
  require_size(stacked, r.total(), "unstacking (req~eq20~1)", "the stacked vector");
  return stacked.segment(r.offset(i), r.order(i));
}

// B v of eq20 (exact: a scatter, no arithmetic).
Eigen::VectorXd apply_B(const RelativeDegree& r, const Eigen::VectorXd& v) {
  require_size(v, r.channels(), "B v (req~eq20~1)", "v");
  Eigen::VectorXd out = Eigen::VectorXd::Zero(r.total());
  for (Eigen::Index i = 0; i < r.channels(); ++i) out(r.last(i)) = v(i);
  return out;
}

// C x of eq31 (exact: a gather).
Eigen::VectorXd apply_C(const RelativeDegree& r, const Eigen::VectorXd& x) {
  require_size(x, r.total(), "C x (req~eq31~1)", "x");
  Eigen::VectorXd out(r.channels());
  for (Eigen::Index i = 0; i < r.channels(); ++i) out(i) = x(r.offset(i));
  return out;
}

// eq19: ybar_dot = A ybar + B [nu + Delta_x + d].
// [impl->req~eq19~1]
Eigen::VectorXd output_dynamics(const IntegratorChain& chain, const Eigen::VectorXd& ybar, const Eigen::VectorXd& nu,
                                const Eigen::VectorXd& Delta, const Eigen::VectorXd& d) {
  const char* what = "output dynamics (req~eq19~1)";
  require_size(ybar, chain.r.total(), what, "ybar");
  require_size(nu, chain.r.channels(), what, "nu");
  require_size(Delta, chain.r.channels(), what, "Delta");
  require_size(d, chain.r.channels(), what, "d");
  return chain.A * ybar + chain.B * (nu + Delta + d);
}

}  // namespace andi::design
