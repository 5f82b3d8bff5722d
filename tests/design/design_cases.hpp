#pragma once
// Generated linear designs for the tests of src/andi/design/: a relative degree (m = 1..4
// channels, r_i = 1..4) drawn by RapidCheck, and per channel stable poles (real, or complex
// pairs) drawn from an explicit seed, with the eq25 coefficients of their polynomial.
#include <rapidcheck.h>

#include <Eigen/Dense>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

#include "andi/design/reference_model.hpp"
#include "andi/nn/shl_network.hpp"
#include "support/random.hpp"
#include "support/numeric.hpp"

namespace andi::testing {

// The coefficients a_1..a_r (eq25: s^r + a_r s^(r-1) + ... + a_1) of prod_j (s - lambda_j), for
// a list closed under conjugation; multiplied out in real arithmetic by real linear and
// quadratic factors.
inline design::ChannelModel channel_from_poles(const std::vector<std::complex<double>>& poles) {
  std::vector<double> c{1.0};  // ascending powers of s
  auto multiply = [&c](const std::vector<double>& factor) {
    std::vector<double> out(c.size() + factor.size() - 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      for (std::size_t j = 0; j < factor.size(); ++j) out[i + j] += c[i] * factor[j];
    }
    c = out;
  };
  for (const auto& p : poles) {
    if (p.imag() == 0.0) {
      multiply({-p.real(), 1.0});
    } else if (p.imag() > 0.0) {  // the pair p, conj(p): s^2 - 2 Re(p) s + |p|^2
      multiply({std::norm(p), -2.0 * p.real(), 1.0});
    }
  }
  const auto r = static_cast<Eigen::Index>(c.size()) - 1;
  design::ChannelModel model{Eigen::VectorXd(r)};
  for (Eigen::Index j = 0; j < r; ++j) model.a(j) = c[static_cast<std::size_t>(j)];
  return model;
}

// r stable poles: each slot, while two remain, is a complex pair with probability 1/2
// (real part in [-6, -0.2], imaginary part in [0.1, 6]); otherwise a real pole in [-8, -0.1].
// At T = 0.01 s these reference poles satisfy |1 + T lambda| < 1 (|lambda|^2 <= 72 < 200 |Re|).
inline std::vector<std::complex<double>> draw_stable_poles(Eigen::Index r, nn::SeededUniform& draw) {
  std::vector<std::complex<double>> poles;
  while (static_cast<Eigen::Index>(poles.size()) < r) {
    const bool pair = r - static_cast<Eigen::Index>(poles.size()) >= 2 && draw.next() < 0.5;
    if (pair) {
      const std::complex<double> p(draw.next(-6.0, -0.2), draw.next(0.1, 6.0));
      poles.push_back(p);
      poles.push_back(std::conj(p));
    } else {
      poles.emplace_back(draw.next(-8.0, -0.1), 0.0);
    }
  }
  return poles;
}

struct GeneratedDesign {
  std::vector<std::vector<std::complex<double>>> poles;  // per channel
  design::ReferenceModel model;
  std::uint64_t seed = 0;
};

// A relative degree with m = 1..4 and r_i = 1..4 (RapidCheck, shrinking towards small sizes)
// and seeded poles.
inline GeneratedDesign generate_design() {
  const auto m = *rc::gen::inRange<Eigen::Index>(1, 5);
  const auto orders =
      *rc::gen::container<std::vector<Eigen::Index>>(static_cast<std::size_t>(m), rc::gen::inRange<Eigen::Index>(1, 5));
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  nn::SeededUniform draw(seed);
  std::vector<std::vector<std::complex<double>>> poles;
  std::vector<design::ChannelModel> channels;
  for (const Eigen::Index r : orders) {
    poles.push_back(draw_stable_poles(r, draw));
    channels.push_back(channel_from_poles(poles.back()));
  }
  return {poles, design::reference_model(channels), seed};
}

// Cayley-Hamilton check of a spectrum: prod_j (M - mu_j I) for the r eigenvalues mu_j that a
// non-derogatory r x r matrix M is claimed to have. Zero in exact arithmetic exactly when the
// characteristic polynomial of M is prod_j (s - mu_j); returned with the scale
// prod_j (||M|| + |mu_j|) that bounds the rounding of the product.
struct SpectrumResidual {
  double residual = 0.0;
  double scale = 0.0;
};
inline SpectrumResidual spectrum_residual(const Eigen::MatrixXd& M, const std::vector<std::complex<double>>& mu) {
  const Eigen::Index n = M.rows();
  const Eigen::MatrixXcd Mc = M.cast<std::complex<double>>();
  Eigen::MatrixXcd product = Eigen::MatrixXcd::Identity(n, n);
  double scale = 1.0;
  for (const auto& m : mu) {
    product = product * (Mc - m * Eigen::MatrixXcd::Identity(n, n));
    scale *= M.norm() + std::abs(m);
  }
  return {product.norm(), scale};
}

// Entries uniform in [-scale, scale] as a vector.
inline Eigen::VectorXd random_vector(Eigen::Index n, std::uint64_t seed, double scale = 1.0) {
  return random_matrix(n, 1, seed, scale);
}

}  // namespace andi::testing
