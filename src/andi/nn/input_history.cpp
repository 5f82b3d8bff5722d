#include "andi/nn/input_history.hpp"

#include <algorithm>
#include <cmath>

namespace andi::nn {
namespace {

// The entries of one signal from its samples s_0 (newest) .. s_{taps-1}: either the samples,
// or the value and backward difference quotients nabla^k s_0 / d^k, k = 1 .. taps - 1.
// `differences` is scratch of at least taps entries.
void append_entries(const InputSignal& signal, const std::vector<double>& samples, double d, bool quotients,
                    std::vector<double>& differences, Eigen::VectorXd& mu, Eigen::Index& at) {
  const auto taps = static_cast<std::size_t>(signal.taps);
  mu(at++) = samples[0] / signal.scales[0];
  if (!quotients) {
    for (std::size_t k = 1; k < taps; ++k) mu(at++) = samples[k] / signal.scales[k];
    return;
  }
  // Repeated backward differences: after step k, differences[0] = nabla^k s_0 / d^k.
  std::copy(samples.begin(), samples.begin() + signal.taps, differences.begin());
  for (std::size_t k = 1; k < taps; ++k) {
    for (std::size_t i = 0; i + k < taps; ++i) differences[i] = (differences[i] - differences[i + 1]) / d;
    mu(at++) = differences[0] / signal.scales[k];
  }
}

// Records the newest sample in a newest-first buffer of fixed length.
void shift_in(std::vector<double>& buffer, double newest) {
  if (buffer.empty()) return;
  std::copy_backward(buffer.begin(), buffer.end() - 1, buffer.end());
  buffer[0] = newest;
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
                                " taps and " + std::to_string(s.scales.size()) +
                                " scales; need taps >= 1, one scale each");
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
    throw NetworkInputError(
        "NN inputs (dsn~nn-inputs-delay-buffer~1): the delay d = " + std::to_string(layout.delay_s) +
        " s is not the controller frame T = " + std::to_string(frame_s) + " s; the history holds one sample per frame");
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
  int longest = 1;
  for (const auto* group : {&layout_.measurements, &layout_.controls}) {
    for (const auto& signal : *group) longest = std::max(longest, signal.taps);
  }
  samples_.assign(static_cast<std::size_t>(longest), 0.0);
  differences_.assign(static_cast<std::size_t>(longest), 0.0);
}

Eigen::VectorXd InputHistory::assemble(const Eigen::VectorXd& current_measurements) const {
  Eigen::VectorXd mu;
  assemble_into(current_measurements, mu);
  return mu;
}

// [impl->req~nn-inputs~1]
// [impl->dsn~nn-inputs-composition~1]
// [impl->dsn~nn-inputs-no-algebraic-loop~1]
// [impl->dsn~frame-no-heap~1]
void InputHistory::assemble_into(const Eigen::Ref<const Eigen::VectorXd>& current_measurements,
                                 Eigen::VectorXd& mu) const {
  if (current_measurements.size() != static_cast<Eigen::Index>(layout_.measurements.size())) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): " + std::to_string(current_measurements.size()) +
                            " measurements for a layout of " + std::to_string(layout_.measurements.size()));
  }
  mu.resize(layout_.input_count() + 1);
  mu(0) = 1.0;  // the bias input b_v
  Eigen::Index at = 1;
  for (std::size_t i = 0; i < layout_.measurements.size(); ++i) {
    samples_[0] = current_measurements(static_cast<Eigen::Index>(i));
    std::copy(past_measurements_[i].begin(), past_measurements_[i].end(), samples_.begin() + 1);
    append_entries(layout_.measurements[i], samples_, layout_.delay_s, layout_.difference_quotients, differences_, mu,
                   at);
  }
  for (std::size_t i = 0; i < layout_.controls.size(); ++i) {
    append_entries(layout_.controls[i], past_controls_[i], layout_.delay_s, layout_.difference_quotients, differences_,
                   mu, at);
  }
}

void InputHistory::push(const Eigen::Ref<const Eigen::VectorXd>& measurements,
                        const Eigen::Ref<const Eigen::VectorXd>& controls) {
  if (measurements.size() != static_cast<Eigen::Index>(layout_.measurements.size()) ||
      controls.size() != static_cast<Eigen::Index>(layout_.controls.size())) {
    throw NetworkInputError("NN inputs (req~nn-inputs~1): pushed samples do not match the layout's signal count");
  }
  for (std::size_t i = 0; i < past_measurements_.size(); ++i) {
    shift_in(past_measurements_[i], measurements(static_cast<Eigen::Index>(i)));
  }
  for (std::size_t i = 0; i < past_controls_.size(); ++i)
    shift_in(past_controls_[i], controls(static_cast<Eigen::Index>(i)));
}

}  // namespace andi::nn
