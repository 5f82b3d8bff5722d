#pragma once
// The F-15 run's summary (F15Summary, f15_run.hpp) as an accumulator of the frame records:
// run_f15 adds every frame, logged or not; the metrics are those of run_metrics.hpp, shared with
// the claims table.
#include <array>

#include "andi/sim/f15_log_schema.hpp"
#include "andi/sim/f15_run.hpp"
#include "andi/sim/run_metrics.hpp"

namespace andi::sim {

class F15SummaryAccumulator {
 public:
  // The windows of the options' scenario and timing; `frame_s` is the controller period, the time
  // a frame with an active effector limit adds to limited_s.
  F15SummaryAccumulator(const F15RunOptions& options, double frame_s);

  void add(const F15FrameRecord& record);
  // The metrics of the frames added; duration, trim alpha and plant substeps are the caller's.
  // Throws andi::Error before the first frame.
  F15Summary finish() const;

 private:
  bool sim1_;
  TimeWindow high_alpha_;
  double high_deg_;
  double frame_s_;
  RunningMax alpha_max_, abs_beta_max_, alpha_above_high_;
  RootMeanSquare alpha_error_, p_s_error_;
  std::array<RmsRatio, 3> nu_ad_vs_Delta_{};
  SettleTime alpha_settle_{alpha_settle_band_deg};
  std::array<double, flightcontrol::effector::count> limited_s_{};
  long long aero_excursions_ = 0;
};

}  // namespace andi::sim
