#include "andi/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace andi::sim {

TimeWindow sim1_high_alpha_window(const Sim1Timing& timing) { return {timing.alpha_step_s, timing.alpha_return_s}; }

// [impl->dsn~sim-claims-table~1]
void RunningMax::add(double sample) {
  max_ = std::max(max_, sample);
  ++count_;
}

std::optional<double> RunningMax::value() const {
  if (count_ == 0) return std::nullopt;
  return max_;
}

// [impl->dsn~sim-claims-table~1]
void RunningMean::add(double sample) {
  sum_ += sample;
  ++count_;
}

std::optional<double> RunningMean::value() const {
  if (count_ == 0) return std::nullopt;
  return sum_ / static_cast<double>(count_);
}

void RootMeanSquare::add(double error) {
  sum_squares_ += std::pow(error, 2);
  ++count_;
}

std::optional<double> RootMeanSquare::value() const {
  if (count_ == 0) return std::nullopt;
  return std::sqrt(sum_squares_ / static_cast<double>(count_));
}

// [impl->dsn~sim-claims-table~1]
void RmsRatio::add(double estimate, double reference) {
  miss_squares_ += std::pow(estimate - reference, 2);
  reference_squares_ += reference * reference;
}

std::optional<double> RmsRatio::value() const {
  if (!std::isgreater(reference_squares_, 0.0)) return std::nullopt;
  return std::sqrt(miss_squares_ / reference_squares_);
}

// [impl->dsn~sim-claims-table~1]
void SettleTime::add(double t_s, double error) {
  if (std::abs(error) > band_) {
    since_s_.reset();
  } else if (!since_s_) {
    since_s_ = t_s;
  }
}

std::optional<double> SettleTime::value_s() const { return since_s_; }

}  // namespace andi::sim
