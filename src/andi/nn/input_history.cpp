#include "andi/nn/input_history.hpp"

#include <cmath>

namespace andi::nn {
namespace {

// The entries of one signal from its samples s_0 (newest) .. s_{taps-1}: either the samples,
// or the value and backward difference quotients nabla^k s_0 / d^k, k = 1 .. taps - 1.
void append_entries(const InputSignal& signal, const std::vector<double>& samples, double d, bool quotients,
                    Eigen::VectorXd& mu, Eigen::Index& at) {
  std::vector<double> entries = samples;
  if (quotients) {
    // Repeated backward differences: after step k, entries[k] = nabla^k s_0 / d^k.
    std::vector<double> diff = samples;
    for (int k = 1; k < signal.taps; ++k) {
      for (int i = 0; i + k < signal.taps; ++i) diff[static_cast<std::size_t>(i)] =
          (diff[static_cast<std::size_t>(i)] - diff[static_cast<std::size_t>(i + 1)]) / d;
      entries[static_cast<std::size_t>(k)] = diff[0];
    }
  }
  for (int k = 0; k < signal.taps; ++k) {
    mu(at++) = entries[static_cast<std::size_t>(k)] / signal.scales[static_cast<std::size_t>(k)];
  }
}

}  // namespace

Eigen::Index InputLayout::input_count() const {
  Eigen::Index n = 0;
  for (const auto& s : measurements) n += s.taps;
  for (const auto& s : controls) n += s.taps;
  return n;
}

// [impl->req~nn-inputs~1]
void validate(const InputLayout& layout, Eigen::Index expected_n1) {
  if (!std::isgreater(layout.delay_s, 0.0) || !std::isfinite(layout.delay_s)) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): the delay d = " + std::to_string(layout.delay_s) +
                            " s must be positive");
  }
  for (const auto* group : {&layout.measurements, &layout.controls}) {
    for (const auto& s : *group) {
      if (s.taps < 1 || static_cast<int>(s.scales.size()) != s.taps) {
        throw NetworkInputError("NN inputs (req~nn-inputs~1): signal '" + s.name + "' has " + std::to_string(s.taps) +
                                " taps and " + std::to_string(s.scales.size()) + " scales; need taps >= 1, one scale each");
      }
      for (const double scale : s.scales) {
        if (!std::isgreater(scale, 0.0) || !std::isfinite(scale)) {
          throw NetworkInputError("NN inputs (req~nn-inputs~1): signal '" + s.name + "' has a scale " +
                                  std::to_string(scale) + "; scales must be positive");
        }
      }
    }
  }
  if (expected_n1 >= 0 && layout.input_count() != expected_n1) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): the layout has " + std::to_string(layout.input_count()) +
                            " inputs, the network n1 = " + std::to_string(expected_n1));
  }
}

// [impl->dsn~nn-inputs-delay-buffer~1]
void require_frame_delay(const InputLayout& layout, double frame_s) {
  if (std::abs(layout.delay_s - frame_s) > 1e-12 * frame_s) {
    throw NetworkInputError("NN inputs (dsn~nn-inputs-delay-buffer~1): the delay d = " + std::to_string(layout.delay_s) +
                            " s is not the controller frame T = " + std::to_string(frame_s) +
                            " s; the history holds one sample per frame");
  }
}

// [impl->dsn~nn-inputs-delay-buffer~1]
InputHistory::InputHistory(InputLayout layout, const Eigen::VectorXd& first_measurements,
                           const Eigen::VectorXd& first_controls)
    : layout_(std::move(layout)) {
  validate(layout_);
  if (first_measurements.size() != static_cast<Eigen::Index>(layout_.measurements.size()) ||
      first_controls.size() != static_cast<Eigen::Index>(layout_.controls.size())) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): first samples do not match the layout's signal count");
  }
  for (std::size_t i = 0; i < layout_.measurements.size(); ++i) {
    past_measurements_.emplace_back(static_cast<std::size_t>(layout_.measurements[i].taps - 1),
                                    first_measurements(static_cast<Eigen::Index>(i)));
  }
  for (std::size_t i = 0; i < layout_.controls.size(); ++i) {
    past_controls_.emplace_back(static_cast<std::size_t>(layout_.controls[i].taps),
                                first_controls(static_cast<Eigen::Index>(i)));
  }
}

// [impl->req~nn-inputs~1]
// [impl->dsn~nn-inputs-composition~1]
// [impl->dsn~nn-inputs-no-algebraic-loop~1]
Eigen::VectorXd InputHistory::assemble(const Eigen::VectorXd& current_measurements) const {
  if (current_measurements.size() != static_cast<Eigen::Index>(layout_.measurements.size())) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): " + std::to_string(current_measurements.size()) +
                            " measurements for a layout of " + std::to_string(layout_.measurements.size()));
  }
  Eigen::VectorXd mu(layout_.input_count() + 1);
  mu(0) = 1.0;  // the bias input b_v
  Eigen::Index at = 1;
  for (std::size_t i = 0; i < layout_.measurements.size(); ++i) {
    std::vector<double> samples{current_measurements(static_cast<Eigen::Index>(i))};
    samples.insert(samples.end(), past_measurements_[i].begin(), past_measurements_[i].end());
    append_entries(layout_.measurements[i], samples, layout_.delay_s, layout_.difference_quotients, mu, at);
  }
  for (std::size_t i = 0; i < layout_.controls.size(); ++i) {
    const std::vector<double> samples(past_controls_[i].begin(), past_controls_[i].end());
    append_entries(layout_.controls[i], samples, layout_.delay_s, layout_.difference_quotients, mu, at);
  }
  return mu;
}

void InputHistory::push(const Eigen::VectorXd& measurements, const Eigen::VectorXd& controls) {
  if (measurements.size() != static_cast<Eigen::Index>(layout_.measurements.size()) ||
      controls.size() != static_cast<Eigen::Index>(layout_.controls.size())) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): pushed samples do not match the layout's signal count");
  }
  for (std::size_t i = 0; i < past_measurements_.size(); ++i) {
    auto& buffer = past_measurements_[i];
    if (buffer.empty()) continue;
    buffer.push_front(measurements(static_cast<Eigen::Index>(i)));
    buffer.pop_back();
  }
  for (std::size_t i = 0; i < past_controls_.size(); ++i) {
    auto& buffer = past_controls_[i];
    buffer.push_front(controls(static_cast<Eigen::Index>(i)));
    buffer.pop_back();
  }
}

}  // namespace andi::nn
