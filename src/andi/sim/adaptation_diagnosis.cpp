#include "andi/sim/adaptation_diagnosis.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "andi/core/error.hpp"
#include "andi/sim/run_metrics.hpp"

namespace andi::sim {

// [impl->dsn~f15-adaptation-diagnosis~1]
Eigen::VectorXd steady_error_gains(const design::LinearDesign& d) {
  const Eigen::MatrixXd C = d.B.transpose() * d.P * d.reference.A_M.fullPivLu().solve(d.B);
  return -C.diagonal();
}

// [impl->dsn~f15-adaptation-diagnosis~1]
double sigma_modification_share(double basis_gain, double error_gain, double kappa) {
  if (!(std::isgreater(kappa, 0.0) && std::isfinite(kappa))) {
    throw Error("sigma-modification share (dsn~f15-adaptation-diagnosis~1): kappa = " + std::to_string(kappa) +
                " must be positive");
  }
  return 1.0 / (1.0 + basis_gain * error_gain / kappa);
}

// [impl->dsn~f15-adaptation-diagnosis~1]
double frame_oscillation_index(const std::vector<double>& x) {
  if (x.size() < 3) return 0.0;
  double residual_sq = 0.0, total_sq = 0.0;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    const double r = x[k] - (x[k - 1] + x[k] + x[k + 1]) / 3.0;
    residual_sq += r * r;
    total_sq += x[k] * x[k];
  }
  return total_sq > 0.0 ? std::sqrt(residual_sq / total_sq) : 0.0;
}

// [impl->dsn~f15-adaptation-diagnosis~1]
AdaptationDiagnosis diagnose_adaptation(F15RunOptions options, double window_start_s, double window_end_s) {
  if (!std::isgreater(window_end_s, window_start_s) || !std::isfinite(window_start_s) || !std::isfinite(window_end_s)) {
    throw Error("adaptation diagnosis (dsn~f15-adaptation-diagnosis~1): the window [" + std::to_string(window_start_s) +
                ", " + std::to_string(window_end_s) + "] s is empty");
  }
  struct Sums {
    double Delta = 0, nu_ad = 0, s = 0, Wt = 0, Wl = 0, Vt = 0, Vl = 0;
    RmsRatio nu_ad_vs_Delta;  // as the run summary's (run_metrics.hpp), over the window
    std::vector<double> nu_ad_series;
  };
  std::array<Sums, 3> sums;
  AdaptationDiagnosis out;
  out.label = scenario_label(options);
  out.window_start_s = window_start_s;
  out.window_end_s = window_end_s;
  long long n = 0;
  // The controller's design and gains, read at the first frame (the controller lives inside run_f15).
  Eigen::VectorXd c;
  flightcontrol::F15ControllerConfig config;
  options.on_frame = [&](const F15FrameSignals& f) {
    if (c.size() == 0) {
      c = steady_error_gains(f.controller.design());
      config = f.controller.config();
    }
    if (f.t_s < window_start_s - 1e-9 || f.t_s > window_end_s + 1e-9) return;
    ++n;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      const double D = f.Delta(c), a = f.frame.nu_ad(c);
      const flightcontrol::AdaptationTerms& t = f.frame.terms[i];
      Sums& s = sums[i];
      s.Delta += D;
      s.nu_ad += a;
      s.nu_ad_vs_Delta.add(a, D);
      s.s += t.basis_gain;
      s.Wt += t.W_training;
      s.Wl += t.W_leakage;
      s.Vt += t.V_training;
      s.Vl += t.V_leakage;
      s.nu_ad_series.push_back(a);
      out.channels[i].W_change_end = t.W_change;
      out.channels[i].V_change_end = t.V_change;
    }
  };
  run_f15(options);
  if (n == 0) {
    throw Error("adaptation diagnosis (dsn~f15-adaptation-diagnosis~1): no frame of " + out.label + " lies in [" +
                std::to_string(window_start_s) + ", " + std::to_string(window_end_s) + "] s");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    ChannelDiagnosis& d = out.channels[i];
    const Sums& s = sums[i];
    const double N = static_cast<double>(n);
    d.mean_Delta = s.Delta / N;
    d.mean_nu_ad = s.nu_ad / N;
    d.measured_share = d.mean_Delta != 0.0 ? (d.mean_Delta - d.mean_nu_ad) / d.mean_Delta : 0.0;
    d.rms_ratio = s.nu_ad_vs_Delta.value().value_or(0.0);
    d.basis_gain = s.s / N;
    d.error_gain = config.diagnostics.training_scale[i] * c(static_cast<Eigen::Index>(i));
    d.kappa = config.table1.channels[i].kappa;
    d.predicted_share = config.diagnostics.e_modification
                            ? std::numeric_limits<double>::quiet_NaN()
                            : sigma_modification_share(d.basis_gain, d.error_gain, d.kappa);
    d.W_training = s.Wt / N;
    d.W_leakage = s.Wl / N;
    d.V_training = s.Vt / N;
    d.V_leakage = s.Vl / N;
    d.frame_oscillation = frame_oscillation_index(s.nu_ad_series);
  }
  return out;
}

std::string format_adaptation_diagnosis(const AdaptationDiagnosis& a) {
  std::ostringstream out;
  out << std::setprecision(3);
  out << "adaptation diagnosis of " << a.label << " over [" << a.window_start_s << ", " << a.window_end_s
      << "] s (dsn~f15-adaptation-diagnosis~1)\n\n";
  out << "| channel | mean Delta (rad/s^2) | mean nu_ad (rad/s^2) | uncancelled share, measured | predicted by "
         "eq13's equilibrium | RMS(Delta - nu_ad)/RMS(Delta) | basis gain s | c | kappa | frame-rate share of "
         "nu_ad |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const char* names[3] = {"p_s", "alpha", "beta"};
  for (std::size_t i = 0; i < 3; ++i) {
    const ChannelDiagnosis& d = a.channels[i];
    out << "| " << names[i] << " | " << d.mean_Delta << " | " << d.mean_nu_ad << " | " << d.measured_share << " | ";
    if (std::isnan(d.predicted_share))
      out << "n/a (e-modification)";
    else
      out << d.predicted_share;
    out << " | " << d.rms_ratio << " | " << d.basis_gain << " | " << d.error_gain << " | " << d.kappa << " | "
        << d.frame_oscillation << " |\n";
  }
  out << "\neq13's terms (means over the window, before Gamma; ||.|| Frobenius):\n\n"
         "| channel | W: training | W: leakage | V: training | V: leakage | ||W - W0|| at end | ||V - V0|| at end |\n"
         "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < 3; ++i) {
    const ChannelDiagnosis& d = a.channels[i];
    out << "| " << names[i] << " | " << d.W_training << " | " << d.W_leakage << " | " << d.V_training << " | "
        << d.V_leakage << " | " << d.W_change_end << " | " << d.V_change_end << " |\n";
  }
  return out.str();
}

}  // namespace andi::sim
