#pragma once
// The NN input vector of the output-feedback design (nn-inputs): a bias input, measured
// signals with their recent history, and control signals delayed by at least one frame,
// each scaled to order one. The delay d is one controller frame (dsn~nn-inputs-delay-buffer~1).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "andi/nn/shl_network.hpp"

namespace andi::nn {

// One signal of mu. `taps` samples enter: for a measurement the current one and taps - 1
// earlier ones, for a control the taps samples before the current frame. With
// `difference_quotients` the samples enter as the value and its backward difference
// quotients of order 1 .. taps - 1 over d (an invertible linear recombination of the same
// samples, dsn~nn-inputs-composition~1); otherwise as the samples themselves. Each entry is
// divided by its scale (units of the signal, or of the signal per s^k for the k-th quotient).
struct InputSignal {
  std::string name;
  int taps = 1;
  std::vector<double> scales;  // one per entry (taps entries)
};

struct InputLayout {
  std::vector<InputSignal> measurements;
  std::vector<InputSignal> controls;
  double delay_s = 0.01;  // d of Table 1
  bool difference_quotients = true;

  // n1: the number of entries without the bias input.
  Eigen::Index input_count() const;
};

// Checks the layout (positive taps and scales, a scale per tap, a positive delay) and, when
// expected_n1 >= 0, that it has exactly expected_n1 inputs; throws NetworkInputError naming
// req~nn-inputs~1 and the signal.
void validate(const InputLayout& layout, Eigen::Index expected_n1 = -1);

// The buffers hold one sample per controller frame, so the layout's delay must be the frame
// length T (Table 1's d = 0.01 s = T, dsn~nn-inputs-delay-buffer~1); throws NetworkInputError
// otherwise.
void require_frame_delay(const InputLayout& layout, double frame_s);

// The per-signal sample buffers. One push per controller frame (of length d), in frame order.
class InputHistory {
 public:
  // The history starts at rest: every buffer filled with the first sample
  // (dsn~nn-inputs-delay-buffer~1).
  InputHistory(InputLayout layout, const Eigen::VectorXd& first_measurements, const Eigen::VectorXd& first_controls);

  // mu at the current frame: (1, measurement entries, control entries), n1 + 1 values. The
  // control entries are those of earlier frames only (dsn~nn-inputs-no-algebraic-loop~1).
  Eigen::VectorXd assemble(const Eigen::VectorXd& current_measurements) const;
  // The same into `mu`: no heap once mu has its n1 + 1 entries (dsn~frame-no-heap~1).
  void assemble_into(const Eigen::Ref<const Eigen::VectorXd>& current_measurements, Eigen::VectorXd& mu) const;

  // Ends the frame: records this frame's measurements and the controls it applied.
  void push(const Eigen::Ref<const Eigen::VectorXd>& measurements, const Eigen::Ref<const Eigen::VectorXd>& controls);

  const InputLayout& layout() const { return layout_; }

 private:
  InputLayout layout_;
  std::vector<std::vector<double>> past_measurements_;  // newest first; taps - 1 kept
  std::vector<std::vector<double>> past_controls_;      // newest first; taps kept
  // Scratch of assemble_into(), sized at construction for the longest signal so that a frame
  // needs no heap (dsn~frame-no-heap~1); it carries nothing from one call to the next.
  mutable std::vector<double> samples_, differences_;
};

}  // namespace andi::nn
