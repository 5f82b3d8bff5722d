#include "andi/oracle/eval_items.hpp"

#include <cmath>

namespace andi::oracle {

// [impl->req~eval-registry~1]
const std::vector<EvalItem>& eval_items() {
  static const std::vector<EvalItem> items = [] {
    std::vector<EvalItem> all;
    detail::add_network_items(all);
    detail::add_design_items(all);
    detail::add_stability_items(all);
    detail::add_aircraft_items(all);
    detail::add_flightcontrol_items(all);
    return all;
  }();
  return items;
}

namespace detail {

// [impl->dsn~conform-tolerance~1]
VectorTolerance arithmetic_tolerance() {
  return {1e-9, 1e-15,
          "a few hundred flops of O(1..1e5) numbers with exp, sin, sqrt: rounding in any order of evaluation, "
          "and any libm within a few ulps, stays below 1e-13 of the field's largest entry; 1e-9 leaves four "
          "decades for that and catches a changed term, a sign or a single-precision evaluation (1e-7)"};
}

// [impl->dsn~conform-tolerance~1]
VectorTolerance linear_algebra_tolerance() {
  return {1e-9, 1e-15,
          "backward-stable solves of small dense systems: eq30's gains from companion blocks, eq68's 3 x 3 "
          "solve refused below a reciprocal condition of 1e-3 (dsn~eq68-invertibility~1): the forward error of "
          "any backward-stable method stays below about 1e3 x 1.1e-16, 1e-12 of the field's largest entry"};
}

// [impl->dsn~conform-tolerance~1]
VectorTolerance lyapunov_tolerance() {
  return {1e-9, 1e-15,
          "backward-stable solves of Lyapunov equations whose matrices the generators keep Hurwitz (eigenvalues "
          "with real part <= -0.05), entries up to 1e4, Lyapunov operator condition at most 5e6 (each vector's "
          "measured condition is its \"lyapunov_condition\"): the first-order bound on the forward error of "
          "any backward-stable method, condition x 1.1e-16, stays below 5.6e-10 of the field's largest entry, "
          "within the tolerance; measured, 4-ulp changes of every input move no field by 1e-2 of it"};
}

nlohmann::json json_vector(const Eigen::VectorXd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v(i));
  return j;
}

nlohmann::json json_matrix(const Eigen::MatrixXd& M) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) j.push_back(json_vector(M.row(i).transpose()));
  return j;
}

// Row by row, unlike SeededUniform::matrix: the committed conformance vectors were drawn in this order.
Eigen::MatrixXd uniform_matrix(nn::SeededUniform& draw, Eigen::Index rows, Eigen::Index cols, double scale) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = draw.next(-scale, scale);
  }
  return M;
}

Eigen::Index uniform_size(nn::SeededUniform& draw, Eigen::Index lo, Eigen::Index hi) {
  const auto n = lo + static_cast<Eigen::Index>(draw.next() * static_cast<double>(hi - lo + 1));
  return std::min(n, hi);
}

Eigen::MatrixXd spd_matrix(nn::SeededUniform& draw, Eigen::Index n, double scale, double floor) {
  const Eigen::MatrixXd G = uniform_matrix(draw, n, n, scale);
  Eigen::MatrixXd S = G * G.transpose() / static_cast<double>(n);
  S.diagonal().array() += floor;
  return 0.5 * (S + S.transpose());
}

Eigen::VectorXd hurwitz_channel(nn::SeededUniform& draw, Eigen::Index order, double lo, double hi) {
  // Coefficients of prod (s + p_k), highest power first: c(0) = 1.
  Eigen::VectorXd c = Eigen::VectorXd::Ones(1);
  const auto multiply = [&c](const Eigen::VectorXd& factor) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(c.size() + factor.size() - 1);
    for (Eigen::Index i = 0; i < c.size(); ++i) out.segment(i, factor.size()) += c(i) * factor;
    c = out;
  };
  Eigen::Index left = order;
  if (order >= 2 && draw.next() < 0.5) {  // a complex pair s^2 + 2 zeta w s + w^2
    const double w = draw.next(lo, hi);
    const double zeta = draw.next(0.2, 0.9);
    multiply(Eigen::Vector3d(1.0, 2.0 * zeta * w, w * w));
    left -= 2;
  }
  for (; left > 0; --left) multiply(Eigen::Vector2d(1.0, draw.next(lo, hi)));
  // eq25's a_i1..a_ir: a_i1 the constant term, a_ir the coefficient of s^(r-1).
  Eigen::VectorXd a(order);
  for (Eigen::Index k = 0; k < order; ++k) a(k) = c(order - k);
  return a;
}

nlohmann::json random_channels(nn::SeededUniform& draw, Eigen::Index m, Eigen::Index max_order) {
  nlohmann::json channels = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m; ++i) {
    channels.push_back(json_vector(hurwitz_channel(draw, uniform_size(draw, 1, max_order), 0.5, 6.0)));
  }
  return channels;
}

design::ReferenceModel reference_model_of(const nlohmann::json& channels) {
  std::vector<design::ChannelModel> models;
  for (const auto& c : channels) {
    const auto a = c.get<std::vector<double>>();
    models.push_back({Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()))});
  }
  return design::reference_model(std::move(models));
}

Eigen::Index total_order(const nlohmann::json& channels) {
  Eigen::Index r_t = 0;
  for (const auto& c : channels) r_t += static_cast<Eigen::Index>(c.size());
  return r_t;
}

}  // namespace detail
}  // namespace andi::oracle
