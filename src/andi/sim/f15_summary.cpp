#include "andi/sim/f15_summary.hpp"

#include <algorithm>
#include <cmath>

namespace andi::sim {

using aircraft::units::deg_from_rad;

F15SummaryAccumulator::F15SummaryAccumulator(const F15RunOptions& options, double frame_s)
    : sim1_(options.scenario == F15Case::sim1),
      high_alpha_(sim1_high_alpha_window(options.sim1)),
      high_deg_(deg_from_rad(options.sim1.alpha_high_rad)),
      frame_s_(frame_s) {}

void F15SummaryAccumulator::add(const F15FrameRecord& r) {
  const aircraft::f15::PlantOutputs& o = r.truth.outputs;
  const double alpha_deg = deg_from_rad(o.alpha_rad);
  alpha_max_.add(alpha_deg);
  abs_beta_max_.add(std::abs(deg_from_rad(o.beta_rad)));
  if (error_statistics_window.contains(r.t_s)) {
    alpha_error_.add(alpha_deg - deg_from_rad(r.y_c.alpha_rad));
    p_s_error_.add(deg_from_rad(o.p_s_rad_s - r.y_c.p_s_rad_s));
    for (Eigen::Index i = 0; i < 3; ++i) nu_ad_vs_Delta_[static_cast<std::size_t>(i)].add(r.frame.nu_ad(i), r.Delta(i));
  }
  if (sim1_ && high_alpha_.contains(r.t_s)) {
    alpha_above_high_.add(alpha_deg - high_deg_);
    alpha_settle_.add(r.t_s, alpha_deg - high_deg_);
  }
  for (std::size_t i = 0; i < limited_s_.size(); ++i) {
    if (r.frame.limited[i]) limited_s_[i] += frame_s_;
  }
  aero_excursions_ = r.aero_excursions;
}

F15Summary F15SummaryAccumulator::finish() const {
  // run_f15 always adds frame 0, so the maxima have a sample there.
  if (!alpha_max_.value()) throw Error("F-15 run summary: no frame was added");
  F15Summary s;
  s.alpha_max_deg = *alpha_max_.value();
  s.max_abs_beta_deg = *abs_beta_max_.value();
  // The summary's overshoot is never negative: 0 when alpha stays below 40 deg or the run ends
  // before the step (the claim sim1-alpha-overshoot, claims.cpp, reports the signed difference).
  s.alpha_overshoot_deg = std::max(0.0, alpha_above_high_.value().value_or(0.0));
  s.alpha_settle_s = alpha_settle_.value_s().value_or(-1.0);
  // A run of at most 1 s has no error sample, a zero Delta no ratio: the summary prints 0.
  s.rms_alpha_error_deg = alpha_error_.value().value_or(0.0);
  s.rms_p_s_error_deg_s = p_s_error_.value().value_or(0.0);
  for (std::size_t i = 0; i < 3; ++i) s.nrms_delta_minus_nu_ad[i] = nu_ad_vs_Delta_[i].value().value_or(0.0);
  s.limited_s = limited_s_;
  s.aero_excursions = aero_excursions_;
  return s;
}

}  // namespace andi::sim
