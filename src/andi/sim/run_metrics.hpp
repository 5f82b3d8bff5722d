#pragma once
// The metrics of the F-15 runs, each defined once as an accumulator fed one sample at a time:
// run_f15's summary feeds them every frame (f15_summary.cpp), the claims table every logged row
// (claims.cpp, dsn~sim-claims-table~1). No accumulator allocates, so the frame loop of run_f15
// stays free of heap use. Where the two callers read a metric differently (the summary's
// overshoot is never negative, a claim's window without a frame is an error), the caller says so.
#include <limits>
#include <optional>

#include "andi/sim/f15_run.hpp"

namespace andi::sim {

// A half-open time window [t0, t1) on the frames (dsn~sim-claims-table~1).
struct TimeWindow {
  double t0_s = -std::numeric_limits<double>::infinity();
  double t1_s = std::numeric_limits<double>::infinity();
  bool contains(double t_s) const { return t_s >= t0_s && t_s < t1_s; }
};

// sim1's 40 deg step, [5, 15) s (dsn~sim1-command-timing~1): the window of the overshoot and of
// the settle time.
TimeWindow sim1_high_alpha_window(const Sim1Timing& timing);
// The error statistics (RMS errors, RMS(Delta - nu_ad)/RMS(Delta)) start after the first second.
inline constexpr TimeWindow error_statistics_window{1.0};
// The band of the settle time: abs(alpha - alpha_c) <= 1 deg (fig9 criterion 3).
inline constexpr double alpha_settle_band_deg = 1.0;

// The largest sample; none before the first.
class RunningMax {
 public:
  void add(double sample);
  std::optional<double> value() const;

 private:
  double max_ = -std::numeric_limits<double>::infinity();
  long long count_ = 0;
};

// The mean of the samples; none before the first.
class RunningMean {
 public:
  void add(double sample);
  std::optional<double> value() const;

 private:
  double sum_ = 0.0;
  long long count_ = 0;
};

// sqrt(mean(e^2)) of the samples e; none before the first.
class RootMeanSquare {
 public:
  void add(double error);
  std::optional<double> value() const;

 private:
  double sum_squares_ = 0.0;
  long long count_ = 0;
};

// RMS(estimate - reference) / RMS(reference) over paired samples (the common 1/n cancels); none
// while the reference is zero in every sample.
class RmsRatio {
 public:
  void add(double estimate, double reference);
  std::optional<double> value() const;

 private:
  double miss_squares_ = 0.0;
  double reference_squares_ = 0.0;
};

// The first time from which abs(error) <= band holds at every later sample: restarts whenever a
// sample leaves the band; none while the last sample is outside it (or before the first).
class SettleTime {
 public:
  explicit SettleTime(double band) : band_(band) {}
  void add(double t_s, double error);
  std::optional<double> value_s() const;

 private:
  double band_;
  std::optional<double> since_s_;
};

}  // namespace andi::sim
