#include "andi/sim/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "andi/aircraft/f15_actuators.hpp"
#include "andi/aircraft/units.hpp"
#include "andi/core/error.hpp"
#include "andi/sim/run_metrics.hpp"
#include "andi/sim/scenarios.hpp"

namespace andi::sim {
namespace {

using aircraft::units::deg_from_rad;
constexpr double inf = std::numeric_limits<double>::infinity();

// The scenario timing the claims' windows refer to (dsn~sim1-command-timing~1,
// dsn~sim2-command-timing~1).
const Sim1Timing sim1_timing{};
const Sim2Timing sim2_timing{};

std::string fixed(double v, const std::string& unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  if (s == "-0.00") s = "0.00";
  return unit.empty() ? s : s + " " + unit;
}

// A log with its time column, and the window statistics of the claims (the accumulators of
// run_metrics.hpp, which run_f15's summary uses too). Windows are half-open, [t0, t1), on the
// logged frames.
class Log {
 public:
  explicit Log(const CsvLog& log) : log_(log), t_(log.column("t_s")) {}
  std::size_t rows() const { return log_.rows(); }
  double t(std::size_t r) const { return log_.at(r, t_); }
  double at(std::size_t r, const std::string& column) const { return log_.at(r, log_.column(column)); }
  double end_s() const { return t(rows() - 1); }

  // Both throw andi::Error for a window without a frame (a log shorter than the scenario).
  template <class F>
  double max_over(double t0, double t1, F f) const {
    return over_window<RunningMax>(t0, t1, f);
  }
  template <class F>
  double mean_over(double t0, double t1, F f) const {
    return over_window<RunningMean>(t0, t1, f);
  }
  // The last frame before t.
  std::size_t row_before(double t_s) const {
    std::size_t found = 0;
    for (std::size_t r = 0; r < rows() && t(r) < t_s; ++r) found = r;
    return found;
  }
  auto abs_difference(const std::string& a, const std::string& b) const {
    const std::size_t ca = log_.column(a), cb = log_.column(b);
    return [this, ca, cb](std::size_t r) { return std::abs(log_.at(r, ca) - log_.at(r, cb)); };
  }
  auto abs_value(const std::string& a) const {
    const std::size_t ca = log_.column(a);
    return [this, ca](std::size_t r) { return std::abs(log_.at(r, ca)); };
  }

 private:
  // The accumulator over the frames of [t0, t1); a claim's window without a frame is an error.
  template <class Accumulator, class F>
  double over_window(double t0, double t1, F f) const {
    const TimeWindow window{t0, t1};
    Accumulator a;
    for (std::size_t r = 0; r < rows(); ++r) {
      if (window.contains(t(r))) a.add(f(r));
    }
    if (!a.value()) throw Error("no logged frame in [" + fixed(t0, "") + ", " + fixed(t1, "") + ") s");
    return *a.value();
  }
  const CsvLog& log_;
  std::size_t t_;
};

// A hedge counts as present above this size; it is zero to rounding, about 1e-12 rad/s^2, when the
// estimate equals the allocation.
constexpr double hedge_active_rad_s2 = 1e-6;
// An effector limit is active in the controller's estimator at a frame: some effector's
// "<name>_limited" flag of the log is set (a position, rate or disc limit acted; the estimator's
// lag alone does not count).
bool limit_active(const Log& log, std::size_t r) {
  for (const auto& n : flightcontrol::effector_names) {
    if (log.at(r, std::string(n) + "_limited") != 0.0) return true;
  }
  return false;
}

// A TVC pitch actuator of the truth at its disc (within 0.01 deg) or at its rate limit (within
// 1 %, the rate over one frame) at frame r.
bool tvc_pitch_limited(const Log& log, std::size_t r) {
  const double radius_deg = deg_from_rad(aircraft::f15::nozzle_limit.position_rad);
  const double rate_deg_s = deg_from_rad(aircraft::f15::nozzle_limit.rate_rad_s);
  for (const auto& [pitch, yaw] :
       {std::pair{"delta_p1_deg", "delta_y1_deg"}, std::pair{"delta_p2_deg", "delta_y2_deg"}}) {
    if (std::hypot(log.at(r, pitch), log.at(r, yaw)) >= radius_deg - 0.01) return true;
    if (r > 0 && std::abs(log.at(r, pitch) - log.at(r - 1, pitch)) / (log.t(r) - log.t(r - 1)) >= 0.99 * rate_deg_s) {
      return true;
    }
  }
  return false;
}

// The longest run of consecutive increases of the half-wave peaks of e = y - y_c (the maximum of
// abs(e) between two sign changes of e) over [t0, end].
int longest_growing_peaks(const Log& log, const std::string& y, const std::string& y_c, double t0) {
  std::vector<double> peaks;
  double peak = 0.0;
  int sign = 0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (log.t(r) < t0) continue;
    const double e = log.at(r, y) - log.at(r, y_c);
    const int s = e > 0 ? 1 : (e < 0 ? -1 : 0);
    if (s != 0 && s != sign) {
      if (sign != 0) peaks.push_back(peak);
      sign = s;
      peak = 0.0;
    }
    peak = std::max(peak, std::abs(e));
  }
  if (sign != 0) peaks.push_back(peak);
  int longest = 0, run = 0;
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    run = peaks[i] > peaks[i - 1] ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

// First time in the window from which abs(alpha - target) <= 1 deg holds to its end; -1 if never.
double settle_time(const Log& log, double target_deg, const TimeWindow& window) {
  SettleTime settle(alpha_settle_band_deg);
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (window.contains(log.t(r))) settle.add(log.t(r), log.at(r, "alpha_deg") - target_deg);
  }
  return settle.value_s().value_or(-1.0);
}

// RMS(nu_ad - Delta) / RMS(Delta) of one channel over t >= 1 s, over all frames or over the
// frames with an active limit only; none when there is no such frame or Delta is zero there.
std::optional<double> tracking_ratio(const Log& log, const std::string& channel, bool limited_only) {
  RmsRatio ratio;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (!error_statistics_window.contains(log.t(r)) || (limited_only && !limit_active(log, r))) continue;
    ratio.add(log.at(r, "nu_ad_" + channel + "_rad_s2"), log.at(r, "Delta_" + channel + "_rad_s2"));
  }
  return ratio.value();
}

// One claim: its text, the runs it reads, and the measurement that fills in the figures.
struct ClaimText {
  std::string id, figure, paper_words, measurement, criterion, paper_value;
};
struct ClaimDefinition {
  ClaimText text;
  std::vector<std::string> runs;
  std::function<void(ClaimResult&, const std::vector<Log>&)> measure;
};

Verdict verdict_of(bool agrees) { return agrees ? Verdict::agrees : Verdict::differs; }

// A claim measured by one number in deg (its "max_deg" value) and decided by `agrees`.
void record_max_deg(ClaimResult& c, double max_deg, bool agrees) {
  c.values["max_deg"] = max_deg;
  c.our_value = fixed(max_deg, "deg");
  c.verdict = verdict_of(agrees);
}

// The Fig. 13/18 claim on one adaptive run: not comparable when no frame has an active limit
// (the claim is about tracking while saturated).
void measure_nu_ad_tracks_delta(ClaimResult& c, const std::vector<Log>& l) {
  bool all = true, comparable = true;
  std::string ours;
  auto shown = [](const std::optional<double>& v) { return v ? fixed(*v, "") : std::string("none"); };
  for (const char* ch : {"alpha", "p_s", "beta"}) {
    const std::optional<double> whole = tracking_ratio(l[0], ch, false), limited = tracking_ratio(l[0], ch, true);
    if (whole) c.values[std::string(ch) + "_all"] = *whole;
    if (limited) c.values[std::string(ch) + "_limited"] = *limited;
    comparable = comparable && whole && limited;
    all = all && whole && limited && *whole <= 0.25 && *limited <= 0.25;
    ours += (ours.empty() ? "" : "; ") + std::string(ch) + " " + shown(whole) + " / " + shown(limited);
  }
  c.our_value = ours;
  c.verdict = comparable ? verdict_of(all) : Verdict::not_comparable;
}

const std::vector<ClaimDefinition>& claim_definitions() {
  const double T_r = sim1_timing.alpha_return_s, t_step = sim1_timing.alpha_step_s;
  const double high_deg = deg_from_rad(sim1_timing.alpha_high_rad);
  const double sim2_alpha_deg = deg_from_rad(sim2_timing.alpha_rad);
  const double sim2_p_deg_s = deg_from_rad(sim2_timing.p_s_rad_s);
  const double sim2_end = sim2_timing.duration_s, sim2_last = sim2_end - 5.0;
  static const std::vector<ClaimDefinition> all = {
      {{"sim1-trim-alpha", "Fig. 9", "\"alpha begins from its trim value of 11.5 deg\"",
        "alpha at t = 0 of sim1 (deg); our mass is chosen to trim there (dsn~plant-mass~1)",
        "within 0.05 deg (the printed precision)", "11.5 deg"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double a = l[0].at(0, "alpha_deg");
         c.values["alpha_0_deg"] = a;
         c.our_value = fixed(a, "deg");
         c.verdict = verdict_of(std::abs(a - 11.5) <= 0.05);
       }},
      {{"sim1-alpha-overshoot", "Fig. 9", "\"a response with about 5 deg overshoot in alpha\" (with adaptation)",
        "max alpha - 40 deg over [5, 15) s, sim1 (deg)", "in [2.5, 7.5] deg (about X: X +- 50 %; fig9 criterion 2)",
        "about 5 deg"},
       {"sim1"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         // Signed: negative when alpha stays below 40 deg (run_f15's summary floors its overshoot at 0).
         const double o = l[0].max_over(t_step, T_r, [&](std::size_t r) { return l[0].at(r, "alpha_deg"); }) - high_deg;
         c.values["overshoot_deg"] = o;
         c.our_value = fixed(o, "deg");
         c.verdict = verdict_of(o >= 2.5 && o <= 7.5);
       }},
      {{"sim1-alpha-tracking-time", "Fig. 9", "\"excellent tracking is achieved by about 7-8 s\" (with adaptation)",
        "first time after 5 s from which abs(alpha - 40 deg) <= 1 deg holds until the return at 15 s, sim1 (s)",
        "<= 8 s (fig9 criterion 3)", "7-8 s"},
       {"sim1"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double s = settle_time(l[0], high_deg, sim1_high_alpha_window(sim1_timing));
         c.values["settle_s"] = s;
         c.our_value = s < 0 ? "never" : fixed(s, "s");
         c.verdict = verdict_of(s >= 0 && s <= 8.0);
       }},
      {{"sim1-hedged-reference", "Fig. 9",
        "\"The hedged reference command in Fig. 9 cannot be distinguished from the response at this scale\"",
        "max abs(alpha - alpha_M) over the whole of sim1 (deg)", "<= 1 deg (fig9 criterion 4)", "indistinguishable"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double m = l[0].max_over(-inf, inf, l[0].abs_difference("alpha_deg", "alpha_M_deg"));
         record_max_deg(c, m, m <= 1.0);
       }},
      {{"sim1-no-adaptation-low-alpha", "Fig. 9",
        "\"alpha without adaptation does not follow the command when the commanded alpha is zero\"",
        "abs(alpha) at the last frame before 5 s, sim1-no-adaptation vs sim1 (deg)",
        ">= 1 deg and >= 3 x the adaptive run's (fig9 criterion 6)", "does not follow 0 deg"},
       {"sim1-no-adaptation", "sim1"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double n = std::abs(l[0].at(l[0].row_before(t_step), "alpha_deg"));
         const double a = std::abs(l[1].at(l[1].row_before(t_step), "alpha_deg"));
         c.values["no_adaptation_deg"] = n;
         c.values["adaptive_deg"] = a;
         c.our_value = fixed(n, "deg") + " vs " + fixed(a, "deg");
         c.verdict = verdict_of(n >= 1.0 && n >= 3.0 * a);
       }},
      {{"sim1-no-adaptation-return", "Fig. 9", "\"has difficulty returning to alpha = 0\" (without adaptation)",
        "abs(alpha) at the last frame, sim1-no-adaptation vs sim1 (deg)",
        ">= 1 deg and >= 3 x the adaptive run's (fig9 criterion 6)", "difficulty returning"},
       {"sim1-no-adaptation", "sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double n = std::abs(l[0].at(l[0].rows() - 1, "alpha_deg"));
         const double a = std::abs(l[1].at(l[1].rows() - 1, "alpha_deg"));
         c.values["no_adaptation_deg"] = n;
         c.values["adaptive_deg"] = a;
         c.our_value = fixed(n, "deg") + " vs " + fixed(a, "deg");
         c.verdict = verdict_of(n >= 1.0 && n >= 3.0 * a);
       }},
      {{"sim1-no-adaptation-high-alpha", "Fig. 9",
        "\"The transient response without adaptation during the 40-deg alpha time interval seems not much "
        "different from that with adaptation\"",
        "max alpha over [5, 15) s, sim1-no-adaptation minus sim1 (deg)", "abs <= 3 deg (fig9 criterion 6)",
        "not much different"},
       {"sim1-no-adaptation", "sim1"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         auto peak = [&](const Log& g) {
           return g.max_over(t_step, T_r, [&](std::size_t r) { return g.at(r, "alpha_deg"); });
         };
         const double d = peak(l[0]) - peak(l[1]);
         c.values["peak_difference_deg"] = d;
         c.our_value = fixed(d, "deg");
         c.verdict = verdict_of(std::abs(d) <= 3.0);
       }},
      {{"sim1-low-alpha-improved", "Fig. 9",
        "\"With adaptation, tracking performance at both low and high alpha is improved\"",
        "max abs(alpha - alpha_c) over [4, 5) s and over the last second, sim1 vs sim1-no-adaptation (deg)",
        "adaptive smaller in both windows (fig9 criterion 9)", "improved"},
       {"sim1", "sim1-no-adaptation"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         auto worst = [&](const Log& g, double t0, double t1) {
           return g.max_over(t0, t1, g.abs_difference("alpha_deg", "alpha_c_deg"));
         };
         const double a1 = worst(l[0], t_step - 1.0, t_step), n1 = worst(l[1], t_step - 1.0, t_step);
         const double a2 = worst(l[0], l[0].end_s() - 1.0, inf), n2 = worst(l[1], l[1].end_s() - 1.0, inf);
         c.values["before_step_adaptive_deg"] = a1;
         c.values["before_step_no_adaptation_deg"] = n1;
         c.values["last_second_adaptive_deg"] = a2;
         c.values["last_second_no_adaptation_deg"] = n2;
         c.our_value = "before 5 s: " + fixed(a1, "") + " vs " + fixed(n1, "deg") + "; last second: " + fixed(a2, "") +
                       " vs " + fixed(n2, "deg");
         c.verdict = verdict_of(a1 < n1 && a2 < n2);
       }},
      {{"sim1-no-rss", "Fig. 9",
        "\"the aircraft does not have enough control authority to reach high alpha without this relaxation\" (RSS)",
        "max alpha of sim1-no-rss (deg)", "<= 35 deg (fig9 criterion 7)", "does not reach 40 deg"},
       {"sim1-no-rss"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double m = l[0].max_over(-inf, inf, [&](std::size_t r) { return l[0].at(r, "alpha_deg"); });
         c.values["alpha_max_deg"] = m;
         c.our_value = fixed(m, "deg");
         c.verdict = verdict_of(m <= 35.0);
       }},
      {{"sim1-no-tvc", "Fig. 9",
        "\"without TVC, the aircraft does not return from 40 to 0 deg due to lack of control power\"",
        "alpha at the last frame of sim1-no-tvc (deg)", ">= 20 deg (fig9 criterion 8)", "stays near 40 deg"},
       {"sim1-no-tvc"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double a = l[0].at(l[0].rows() - 1, "alpha_deg");
         c.values["alpha_end_deg"] = a;
         c.our_value = fixed(a, "deg");
         c.verdict = verdict_of(a >= 20.0);
       }},
      {{"sim1-tvc-return", "Fig. 9", "\"... but does so nicely with TVC\"",
        "max abs(alpha - alpha_c) over the last second of sim1 (deg)",
        "<= 1 deg (\"excellent tracking\" of dsn~sim-setup-figure-acceptance~1)", "returns to 0 deg"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double m = l[0].max_over(l[0].end_s() - 1.0, inf, l[0].abs_difference("alpha_deg", "alpha_c_deg"));
         record_max_deg(c, m, m <= 1.0);
       }},
      {{"sim1-no-adaptation-p_s-divergence", "Fig. 10",
        "\"The p_s response in Fig. 10 exhibits an oscillatory divergence without adaptation\"",
        "longest run of consecutive increases of the half-wave peaks of abs(p_s - p_s,c) from 1 s, sim1-no-adaptation",
        ">= 3 (dsn~sim-setup-figure-acceptance~1: grows over three consecutive oscillations)",
        "diverges in oscillation"},
       {"sim1-no-adaptation"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const int n = longest_growing_peaks(l[0], "p_s_deg_s", "p_s_c_deg_s", 1.0);
         c.values["growing_peaks"] = n;
         c.our_value = std::to_string(n) + " growing peaks";
         c.verdict = verdict_of(n >= 3);
       }},
      {{"sim1-lateral-tracking", "Fig. 10",
        "\"with adaptation the response is stable and accurately follows the hedged reference command in both p_s and beta\"",
        "max abs(p_s - p_M) (deg/s) and max abs(beta - beta_M) (deg) over sim1", "both <= 1 (fig10 criterion 1)",
        "follows"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double p = l[0].max_over(-inf, inf, l[0].abs_difference("p_s_deg_s", "p_M_deg_s"));
         const double b = l[0].max_over(-inf, inf, l[0].abs_difference("beta_deg", "beta_M_deg"));
         c.values["p_s_deg_s"] = p;
         c.values["beta_deg"] = b;
         c.our_value = fixed(p, "deg/s") + ", " + fixed(b, "deg");
         c.verdict = verdict_of(p <= 1.0 && b <= 1.0);
       }},
      {{"sim1-no-adaptation-beta", "Fig. 10", "\"there are large errors in beta when no adaptation is present\"",
        "max abs(beta - beta_c), sim1-no-adaptation vs sim1 (deg)", ">= 3 x the adaptive run's (fig10 criterion 5)",
        "large"},
       {"sim1-no-adaptation", "sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double n = l[0].max_over(-inf, inf, l[0].abs_difference("beta_deg", "beta_c_deg"));
         const double a = l[1].max_over(-inf, inf, l[1].abs_difference("beta_deg", "beta_c_deg"));
         c.values["no_adaptation_deg"] = n;
         c.values["adaptive_deg"] = a;
         c.our_value = fixed(n, "deg") + " vs " + fixed(a, "deg");
         c.verdict = verdict_of(n >= 3.0 * a);
       }},
      {{"sim1-roll-hedging", "Fig. 10",
        "\"The oscillation and hedging that appears in the roll channel around 6-10 s is due to the rate and position "
        "limiting that is occurring in the TVC pitch control\"",
        "max abs(nu_h,p) (rad/s^2) and the time a TVC pitch actuator is at its disc or rate limit (s), over [5, 11) s of sim1",
        "both > 0 (fig10 criterion 2, fig12 criterion 2)", "hedging and TVC pitch limiting"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double h = l[0].max_over(5.0, 11.0, l[0].abs_value("nu_h_p_s_rad_s2"));
         double limited_s = 0.0;
         for (std::size_t r = 1; r < l[0].rows(); ++r) {
           if (l[0].t(r) >= 5.0 && l[0].t(r) < 11.0 && tvc_pitch_limited(l[0], r))
             limited_s += l[0].t(r) - l[0].t(r - 1);
         }
         c.values["nu_h_p_max_rad_s2"] = h;
         c.values["tvc_pitch_limited_s"] = limited_s;
         c.our_value = fixed(h, "rad/s^2") + ", " + fixed(limited_s, "s");
         c.verdict = verdict_of(h > hedge_active_rad_s2 && limited_s > 0.0);
       }},
      {{"sim1-no-adaptation-aileron", "Fig. 11",
        "\"without adaptation, differential elevator deflection is used when the aileron is saturated\"",
        "max abs(delta_a) (deg) and the frames with abs(delta_DT) > 10 deg while abs(delta_a) < 19.99 deg, "
        "sim1-no-adaptation positions",
        "aileron reaches 19.99 deg and no such frame (fig11 criterion 2)", "delta_DT only at aileron saturation"},
       {"sim1-no-adaptation"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double a = l[0].max_over(-inf, inf, l[0].abs_value("delta_a_deg"));
         int outside = 0;
         for (std::size_t r = 0; r < l[0].rows(); ++r) {
           if (std::abs(l[0].at(r, "delta_DT_deg")) > 10.0 && std::abs(l[0].at(r, "delta_a_deg")) < 19.99) ++outside;
         }
         c.values["aileron_max_deg"] = a;
         c.values["frames_outside"] = outside;
         c.our_value = fixed(a, "deg") + ", " + std::to_string(outside) + " frames";
         c.verdict = verdict_of(a >= 19.99 && outside == 0);
       }},
      {{"sim1-lateral-deflections", "Fig. 11",
        "\"lateral deflections ... play a significant role in the case with adaptation\"",
        "max abs(delta_a) and max abs(delta_r) of sim1 positions (deg)",
        ">= 25 % of the limits, 5 and 7.5 deg (fig11 criterion 4)", "significant"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double a = l[0].max_over(-inf, inf, l[0].abs_value("delta_a_deg"));
         const double r_ = l[0].max_over(-inf, inf, l[0].abs_value("delta_r_deg"));
         c.values["aileron_max_deg"] = a;
         c.values["rudder_max_deg"] = r_;
         c.our_value = fixed(a, "deg") + ", " + fixed(r_, "deg");
         c.verdict = verdict_of(a >= 5.0 && r_ >= 7.5);
       }},
      {{"sim1-nozzle-pairs-equal", "Fig. 12",
        "\"with adaptation the pairs delta_p1, delta_p2 and delta_y1, delta_y2 are equal except for small differences "
        "in the time interval between 16 and 18 s\"",
        "max abs(delta_p1 - delta_p2) and abs(delta_y1 - delta_y2) outside [15, 19] s, sim1 positions (deg)",
        "both <= 0.5 deg (fig12 criterion 3)", "equal"},
       {"sim1"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         auto outside = [&](const char* a, const char* b) {
           return std::max(l[0].max_over(-inf, 15.0, l[0].abs_difference(a, b)),
                           l[0].max_over(19.0 + 1e-9, inf, l[0].abs_difference(a, b)));
         };
         const double p = outside("delta_p1_deg", "delta_p2_deg"), y = outside("delta_y1_deg", "delta_y2_deg");
         c.values["pitch_pair_deg"] = p;
         c.values["yaw_pair_deg"] = y;
         c.our_value = fixed(p, "deg") + ", " + fixed(y, "deg");
         c.verdict = verdict_of(p <= 0.5 && y <= 0.5);
       }},
      {{"sim1-no-adaptation-differential-pitch", "Fig. 12",
        "\"without adaptation, Fig. 12b shows a large demand for differential thrust vectoring (delta_p1 - delta_p2) "
        "in the pitch plane due to saturation\"",
        "max abs(delta_p1,cmd - delta_p2,cmd) of sim1-no-adaptation (deg)", ">= 5 deg (fig12 criterion 4)", "large"},
       {"sim1-no-adaptation"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double d = l[0].max_over(-inf, inf, l[0].abs_difference("delta_p1_cmd_deg", "delta_p2_cmd_deg"));
         record_max_deg(c, d, d >= 5.0);
       }},
      {{"sim1-no-adaptation-yaw-nozzles", "Fig. 12", "\"and both delta_y1 and delta_y2 are zero\" (without adaptation)",
        "max abs(delta_y1), abs(delta_y2) of sim1-no-adaptation positions (deg)", "<= 0.1 deg (fig12 criterion 4)",
        "zero"},
       {"sim1-no-adaptation"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double y = std::max(l[0].max_over(-inf, inf, l[0].abs_value("delta_y1_deg")),
                                   l[0].max_over(-inf, inf, l[0].abs_value("delta_y2_deg")));
         record_max_deg(c, y, y <= 0.1);
       }},
      {{"sim1-nu_ad-tracks-Delta", "Fig. 13",
        "\"during periods of control saturation, nu_ad(t) accurately tracks Delta(t) even though the control is saturated\"",
        "RMS(nu_ad - Delta) / RMS(Delta) per channel over t >= 1 s, all frames / frames with an active limit "
        "(an estimator limit flag set), sim1",
        "every ratio <= 0.25 (fig13)", "accurately tracks"},
       {"sim1"},
       measure_nu_ad_tracks_delta},
      {{"sim2-alpha-tracking", "Fig. 14", "\"with adaptation, good tracking is maintained\"",
        "max abs(alpha - alpha_M) over sim2 and max abs(alpha - 30 deg) over the last 5 s (deg)",
        "both <= 1 deg (fig14 criterion 1)", "good tracking"},
       {"sim2"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double m = l[0].max_over(-inf, inf, l[0].abs_difference("alpha_deg", "alpha_M_deg"));
         const double e = l[0].max_over(
             sim2_last, inf, [&](std::size_t r) { return std::abs(l[0].at(r, "alpha_deg") - sim2_alpha_deg); });
         c.values["reference_deg"] = m;
         c.values["command_last_5s_deg"] = e;
         c.our_value = fixed(m, "deg") + ", " + fixed(e, "deg");
         c.verdict = verdict_of(m <= 1.0 && e <= 1.0);
       }},
      {{"sim2-no-adaptation-alpha-error", "Fig. 14",
        "\"Without adaptation, there are large tracking errors, with nearly 10-deg steady-state error in alpha\"",
        "mean abs(alpha - 30 deg) over the last 5 s of sim2-no-adaptation (deg)",
        "in [5, 15] deg (nearly X: X +- 50 %; fig14 criterion 2)", "nearly 10 deg"},
       {"sim2-no-adaptation"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double e = l[0].mean_over(
             sim2_last, inf, [&](std::size_t r) { return std::abs(l[0].at(r, "alpha_deg") - sim2_alpha_deg); });
         c.values["mean_error_deg"] = e;
         c.our_value = fixed(e, "deg");
         c.verdict = verdict_of(e >= 5.0 && e <= 15.0);
       }},
      {{"sim2-roll-overshoot", "Fig. 15",
        "\"good tracking is maintained, except for the oscillation in roll response\"; \"unstable lateral/directional "
        "aerodynamic characteristics at high alpha induce the overshoot in the roll axis\"",
        "max p_s after 5 s (deg/s), max abs(p_s - p_M) over the last 5 s (deg/s), max abs(beta - beta_M) (deg), sim2",
        "max p_s > 25 deg/s, the other two <= 1 (fig15 criterion 1)", "overshoot, then tracking"},
       {"sim2"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double p =
             l[0].max_over(sim2_timing.start_s, inf, [&](std::size_t r) { return l[0].at(r, "p_s_deg_s"); });
         const double e = l[0].max_over(sim2_last, inf, l[0].abs_difference("p_s_deg_s", "p_M_deg_s"));
         const double b = l[0].max_over(-inf, inf, l[0].abs_difference("beta_deg", "beta_M_deg"));
         c.values["p_s_max_deg_s"] = p;
         c.values["p_s_reference_last_5s_deg_s"] = e;
         c.values["beta_reference_deg"] = b;
         c.our_value = fixed(p, "deg/s") + ", " + fixed(e, "deg/s") + ", " + fixed(b, "deg");
         c.verdict = verdict_of(p > sim2_p_deg_s && e <= 1.0 && b <= 1.0);
       }},
      {{"sim2-no-adaptation-beta", "Fig. 15", "\"a large error in beta response\" (without adaptation)",
        "max abs(beta), sim2-no-adaptation vs sim2 (deg)", ">= 3 x the adaptive run's (fig15 criterion 2)", "large"},
       {"sim2-no-adaptation", "sim2"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double n = l[0].max_over(-inf, inf, l[0].abs_value("beta_deg"));
         const double a = l[1].max_over(-inf, inf, l[1].abs_value("beta_deg"));
         c.values["no_adaptation_deg"] = n;
         c.values["adaptive_deg"] = a;
         c.our_value = fixed(n, "deg") + " vs " + fixed(a, "deg");
         c.verdict = verdict_of(n >= 3.0 * a);
       }},
      {{"sim2-no-adaptation-p_s", "Fig. 15",
        "\"there is a total lack of command following in the p_s channel\" (without adaptation)",
        "mean p_s over the last 5 s (deg/s); max abs(p_s - p_s,c) after 5 s, sim2-no-adaptation vs sim2 (deg/s)",
        "mean < 6.25 deg/s (25 % of the command) or max error >= 3 x the adaptive run's (fig15 criterion 3)",
        "no command following"},
       {"sim2-no-adaptation", "sim2"},
       [=](ClaimResult& c, const std::vector<Log>& l) {
         const double mean = l[0].mean_over(sim2_last, inf, [&](std::size_t r) { return l[0].at(r, "p_s_deg_s"); });
         auto worst = [&](const Log& g) {
           return g.max_over(sim2_timing.start_s, inf, g.abs_difference("p_s_deg_s", "p_s_c_deg_s"));
         };
         const double n = worst(l[0]), a = worst(l[1]);
         c.values["mean_p_s_deg_s"] = mean;
         c.values["no_adaptation_max_error_deg_s"] = n;
         c.values["adaptive_max_error_deg_s"] = a;
         c.our_value = fixed(mean, "deg/s") + "; " + fixed(n, "") + " vs " + fixed(a, "deg/s");
         c.verdict = verdict_of(mean < 0.25 * sim2_p_deg_s || n >= 3.0 * a);
       }},
      {{"sim2-limiting-window", "Fig. 16",
        "\"Actuator limiting is most apparent in the time period between 6 and 8 s\"",
        "fraction of frames with an active limit (an estimator limit flag set) in [5, 9) s, and the largest fraction of "
        "any 4 s window starting in [9, 16] s, sim2",
        "some limit in [5, 9) s and the first fraction larger (fig16)", "most in 6-8 s"},
       {"sim2"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         // Prefix sums of the active-limit frames, so each window is one difference.
         const Log& g = l[0];
         std::vector<double> active_before(g.rows() + 1, 0.0);
         for (std::size_t r = 0; r < g.rows(); ++r)
           active_before[r + 1] = active_before[r] + (limit_active(g, r) ? 1.0 : 0.0);
         auto fraction = [&](double t0) {
           std::size_t from = g.rows(), to = g.rows();
           for (std::size_t r = 0; r < g.rows(); ++r) {
             if (from == g.rows() && g.t(r) >= t0) from = r;
             if (to == g.rows() && g.t(r) >= t0 + 4.0) to = r;
           }
           return to > from ? (active_before[to] - active_before[from]) / static_cast<double>(to - from) : 0.0;
         };
         const double in = fraction(5.0);
         double other = 0.0;
         for (std::size_t r = 0; r < g.rows(); ++r) {
           if (g.t(r) >= 9.0 && g.t(r) <= 16.0 + 1e-9) other = std::max(other, fraction(g.t(r)));
         }
         c.values["fraction_5_9"] = in;
         c.values["fraction_other_max"] = other;
         c.our_value = fixed(in, "") + " vs " + fixed(other, "");
         c.verdict = verdict_of(in > 0.0 && in > other);
       }},
      {{"sim2-no-adaptation-nozzles", "Fig. 17",
        "\"The results shown in Fig. 17 are analogous to that observed in Fig. 12\" (without adaptation)",
        "max abs(delta_p1,cmd - delta_p2,cmd) (deg) and max abs(delta_y1), abs(delta_y2) positions (deg), sim2-no-adaptation",
        ">= 5 deg and <= 0.1 deg (fig17)", "as Fig. 12b"},
       {"sim2-no-adaptation"},
       [](ClaimResult& c, const std::vector<Log>& l) {
         const double d = l[0].max_over(-inf, inf, l[0].abs_difference("delta_p1_cmd_deg", "delta_p2_cmd_deg"));
         const double y = std::max(l[0].max_over(-inf, inf, l[0].abs_value("delta_y1_deg")),
                                   l[0].max_over(-inf, inf, l[0].abs_value("delta_y2_deg")));
         c.values["differential_pitch_deg"] = d;
         c.values["yaw_max_deg"] = y;
         c.our_value = fixed(d, "deg") + ", " + fixed(y, "deg");
         c.verdict = verdict_of(d >= 5.0 && y <= 0.1);
       }},
      {{"sim2-nu_ad-tracks-Delta", "Fig. 18", "\"In all cases, nu_ad(t) accurately tracks Delta(t)\"",
        "RMS(nu_ad - Delta) / RMS(Delta) per channel over t >= 1 s, all frames / frames with an active limit, sim2",
        "every ratio <= 0.25 (fig18)", "accurately tracks"},
       {"sim2"},
       measure_nu_ad_tracks_delta},
  };
  return all;
}

}  // namespace

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::agrees: return "agrees";
    case Verdict::differs: return "differs";
    case Verdict::not_comparable: return "not comparable";
  }
  return "not comparable";
}

const std::vector<std::string>& claim_run_labels() {
  static const std::vector<std::string> labels{"sim1", "sim1-no-adaptation", "sim1-no-rss", "sim1-no-tvc",
                                               "sim2", "sim2-no-adaptation"};
  return labels;
}

ClaimLogs fly_claim_runs(const std::function<void(const std::string&)>& on_run,
                         const std::function<void(F15RunOptions&)>& configure) {
  ClaimLogs runs;
  for (const std::string& label : claim_run_labels()) {
    if (on_run) on_run(label);
    try {
      ScenarioOptions options = scenario(label).options;
      if (configure) configure(std::get<F15RunOptions>(options));
      runs.logs.emplace(label, run_scenario(options).log);
    } catch (const Error& e) {
      runs.failures[label] = e.what();
    }
  }
  return runs;
}

// [impl->dsn~sim-claims-table~1]
std::vector<ClaimResult> evaluate_claims(const ClaimLogs& runs) {
  std::vector<ClaimResult> out;
  for (const ClaimDefinition& d : claim_definitions()) {
    ClaimResult c;
    c.id = d.text.id;
    c.figure = d.text.figure;
    c.paper_words = d.text.paper_words;
    c.measurement = d.text.measurement;
    c.criterion = d.text.criterion;
    c.paper_value = d.text.paper_value;
    std::vector<Log> logs;
    std::string missing;
    for (const std::string& label : d.runs) {
      if (auto it = runs.logs.find(label); it != runs.logs.end() && it->second.rows() > 0) {
        logs.emplace_back(it->second);
      } else {
        auto f = runs.failures.find(label);
        missing += (missing.empty() ? "" : "; ") + label +
                   (f != runs.failures.end() ? " stopped: " + f->second : " not flown");
      }
    }
    if (missing.empty()) {
      try {
        d.measure(c, logs);
      } catch (const Error& e) {
        c.values.clear();
        c.our_value = std::string("none (") + e.what() + ")";
        c.verdict = Verdict::not_comparable;
      }
    } else {
      c.our_value = "none (" + missing + ")";
      c.verdict = Verdict::not_comparable;
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::string claims_markdown(const std::vector<ClaimResult>& claims) {
  std::ostringstream s;
  s << "| # | Claim (figure: the paper's words) | Measurement | Verdict criterion | Paper | Ours | Verdict |\n";
  s << "|---|---|---|---|---|---|---|\n";
  int n = 0;
  for (const ClaimResult& c : claims) {
    s << "| " << ++n << " | " << c.figure << ": " << c.paper_words << " | " << c.measurement << " | " << c.criterion
      << " | " << c.paper_value << " | " << c.our_value << " | " << verdict_name(c.verdict) << " |\n";
  }
  int agrees = 0, differs = 0;
  for (const ClaimResult& c : claims) {
    agrees += c.verdict == Verdict::agrees;
    differs += c.verdict == Verdict::differs;
  }
  s << "\n"
    << claims.size() << " claims: " << agrees << " agree, " << differs << " differ, "
    << claims.size() - static_cast<std::size_t>(agrees + differs) << " not comparable.\n";
  return s.str();
}

bool training_claim(const std::string& id) { return id.rfind("sim2-", 0) == 0; }

// [impl->dsn~f15-calibration-protocol~1]
std::string claims_comparison_markdown(const std::vector<ClaimResult>& first,
                                       const std::vector<ClaimResult>& calibrated) {
  if (first.size() != calibrated.size()) throw Error("claims comparison: the two tables have different claims");
  std::ostringstream s;
  s << "| # | Claim (figure: the paper's words) | Set | Measurement | Verdict criterion | Paper | Ours, first choices | "
       "Verdict | Ours, calibrated | Verdict |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|\n";
  struct Count {
    int all = 0, training = 0, held_out = 0;
  } f, c;
  int training = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const ClaimResult& a = first[i];
    const ClaimResult& b = calibrated[i];
    if (a.id != b.id) throw Error("claims comparison: claim " + a.id + " against " + b.id);
    const bool train = training_claim(a.id);
    training += train;
    for (auto [r, n] : {std::pair{&a, &f}, std::pair{&b, &c}}) {
      if (r->verdict != Verdict::agrees) continue;
      ++n->all;
      ++(train ? n->training : n->held_out);
    }
    s << "| " << i + 1 << " | " << a.figure << ": " << a.paper_words << " | " << (train ? "training" : "held out")
      << " | " << a.measurement << " | " << a.criterion << " | " << a.paper_value << " | " << a.our_value << " | "
      << verdict_name(a.verdict) << " | " << b.our_value << " | " << verdict_name(b.verdict) << " |\n";
  }
  const int held_out = static_cast<int>(first.size()) - training;
  s << "\n"
    << first.size() << " claims (" << training << " training, " << held_out << " held out). First choices: " << f.all
    << " agree (training " << f.training << ", held out " << f.held_out << "). Calibrated: " << c.all
    << " agree (training " << c.training << ", held out " << c.held_out << ").\n";
  return s.str();
}

nlohmann::json claims_json(const std::vector<ClaimResult>& claims) {
  nlohmann::json a = nlohmann::json::array();
  for (const ClaimResult& c : claims) {
    a.push_back({{"id", c.id},
                 {"figure", c.figure},
                 {"paper_words", c.paper_words},
                 {"measurement", c.measurement},
                 {"criterion", c.criterion},
                 {"paper_value", c.paper_value},
                 {"our_value", c.our_value},
                 {"verdict", verdict_name(c.verdict)},
                 {"values", c.values}});
  }
  return a;
}

namespace {
std::pair<std::size_t, std::size_t> block_bounds(const std::string& text) {
  const std::size_t begin = text.find(claims_begin_marker);
  const std::size_t end = text.find(claims_end_marker);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    throw Error(std::string("claims block: the markers '") + claims_begin_marker + "' and '" + claims_end_marker +
                "' are missing or out of order");
  }
  const std::size_t first = text.find('\n', begin);
  return {first == std::string::npos ? end : first + 1, end};
}
}  // namespace

std::string claims_block(const std::string& text) {
  const auto [from, to] = block_bounds(text);
  return from < to ? text.substr(from, to - from) : std::string();
}

std::string replace_claims_block(const std::string& text, const std::string& table) {
  const auto [from, to] = block_bounds(text);
  return text.substr(0, from) + table + text.substr(to);
}

}  // namespace andi::sim
