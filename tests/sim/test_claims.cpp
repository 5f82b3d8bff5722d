#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "andi/core/text_file.hpp"
#include "andi/sim/claims.hpp"
#include "andi/sim/f15_run.hpp"
#include "andi/sim/f15_log_schema.hpp"

using namespace andi;

namespace {

constexpr double pi = 3.14159265358979323846;

using Signals = std::map<std::string, std::function<double(double t_s)>>;

// A synthetic F-15 log at 100 Hz over [0, duration]: every column zero but those given.
sim::CsvLog synthetic_log(double duration_s, const Signals& signals) {
  const std::vector<std::string> columns = sim::f15_log_schema().names();
  sim::CsvLog log(columns);
  const long long frames = std::llround(duration_s / 0.01);
  for (long long k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    std::vector<double> row(columns.size(), 0.0);
    row[0] = t;
    for (const auto& [name, f] : signals) row[log.column(name)] = f(t);
    log.add_row(row);
  }
  return log;
}

// sim1's alpha command (dsn~sim1-command-timing~1) and a response that peaks at 40 deg +
// overshoot_deg at 6 s, is 2 deg short of 40 deg from 6.5 s, and within 1 deg from settle_s to
// the return at 15 s.
Signals sim1_alpha(double overshoot_deg, double settle_s) {
  auto command = [](double t) { return t >= 5.0 && t < 15.0 ? 40.0 : 0.0; };
  auto alpha = [=](double t) {
    if (t < 5.0 || t >= 15.0) return 0.2;
    if (t < 6.5) return 40.0 + overshoot_deg * std::exp(-std::pow((t - 6.0) / 0.3, 2));
    return t < settle_s ? 38.0 : 40.3;
  };
  return {{"alpha_c_deg", command}, {"alpha_deg", alpha}, {"alpha_M_deg", alpha}};
}

const sim::ClaimResult& claim(const std::vector<sim::ClaimResult>& claims, const std::string& id) {
  for (const auto& c : claims) {
    if (c.id == id) return c;
  }
  FAIL("no claim " << id);
  return claims.front();
}

}  // namespace

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: the alpha overshoot and the tracking time are measured as defined, verdict by the stated band",
          "[sim][claims]") {
  sim::ClaimLogs runs;
  runs.logs.emplace("sim1", synthetic_log(30.0, sim1_alpha(5.0, 7.495)));
  auto claims = sim::evaluate_claims(runs);
  const auto& overshoot = claim(claims, "sim1-alpha-overshoot");
  CHECK(overshoot.values.at("overshoot_deg") == Approx(5.0).margin(1e-9));
  CHECK(overshoot.verdict == sim::Verdict::agrees);
  const auto& settle = claim(claims, "sim1-alpha-tracking-time");
  CHECK(settle.values.at("settle_s") == Approx(7.5).margin(1e-9));
  CHECK(settle.verdict == sim::Verdict::agrees);
  CHECK(claim(claims, "sim1-hedged-reference").verdict == sim::Verdict::agrees);

  // Outside the bands: 10 deg is not "about 5 deg", 9 s is not "by 7-8 s".
  runs.logs.erase("sim1");
  runs.logs.emplace("sim1", synthetic_log(30.0, sim1_alpha(10.0, 8.995)));
  claims = sim::evaluate_claims(runs);
  CHECK(claim(claims, "sim1-alpha-overshoot").verdict == sim::Verdict::differs);
  CHECK(claim(claims, "sim1-alpha-tracking-time").verdict == sim::Verdict::differs);
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: a growing oscillation of p_s is an oscillatory divergence, a decaying one is not", "[sim][claims]") {
  for (const double rate : {0.2, -0.2}) {
    sim::ClaimLogs runs;
    runs.logs.emplace(
        "sim1-no-adaptation",
        synthetic_log(30.0, {{"p_s_deg_s", [=](double t) { return std::exp(rate * t) * std::sin(pi * t + 0.1); }}}));
    const auto c = claim(sim::evaluate_claims(runs), "sim1-no-adaptation-p_s-divergence");
    INFO("growth rate " << rate << ": " << c.our_value);
    CHECK(c.verdict == (rate > 0 ? sim::Verdict::agrees : sim::Verdict::differs));
    if (rate > 0) CHECK(c.values.at("growing_peaks") >= 25);  // every half-wave from 1 s to 30 s grows
  }
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: nu_ad tracking Delta is the normalised RMS per channel, over all frames and the limited ones",
          "[sim][claims]") {
  for (const double miss : {0.1, 0.5}) {
    Signals s;
    for (const char* ch : {"p_s", "alpha", "beta"}) {
      s[std::string("Delta_") + ch + "_rad_s2"] = [](double t) { return std::sin(t); };
      s[std::string("nu_ad_") + ch + "_rad_s2"] = [=](double t) { return (1.0 - miss) * std::sin(t); };
    }
    s["delta_e_limited"] = [](double t) { return t > 10.0 && t < 12.0 ? 1.0 : 0.0; };  // a limit active 10-12 s
    sim::ClaimLogs runs;
    runs.logs.emplace("sim2", synthetic_log(20.0, s));
    const auto c = claim(sim::evaluate_claims(runs), "sim2-nu_ad-tracks-Delta");
    // nu_ad - Delta = -miss Delta exactly, so every ratio is `miss`.
    for (const char* key : {"p_s_all", "alpha_all", "beta_all", "p_s_limited", "alpha_limited", "beta_limited"}) {
      CHECK(c.values.at(key) == Approx(miss).epsilon(1e-12));
    }
    CHECK(c.verdict == (miss <= 0.25 ? sim::Verdict::agrees : sim::Verdict::differs));
  }
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: a run that stopped or was not flown makes its claims not comparable and names why",
          "[sim][claims]") {
  sim::ClaimLogs runs;
  runs.failures["sim1-no-tvc"] = "sim1-no-tvc stopped at t = 7 s: singular inversion";
  const auto claims = sim::evaluate_claims(runs);
  const auto& no_tvc = claim(claims, "sim1-no-tvc");
  CHECK(no_tvc.verdict == sim::Verdict::not_comparable);
  CHECK(no_tvc.our_value.find("singular inversion") != std::string::npos);
  CHECK(claim(claims, "sim2-alpha-tracking").our_value.find("sim2 not flown") != std::string::npos);
  for (const auto& c : claims) CHECK(c.verdict == sim::Verdict::not_comparable);
  // Every claim has its words, figure, measurement and criterion, and one table row.
  const std::string table = sim::claims_markdown(claims);
  std::size_t rows = 0;
  for (std::size_t p = table.find("\n| "); p != std::string::npos; p = table.find("\n| ", p + 1)) ++rows;
  CHECK(rows == claims.size());  // the header is the first line, not counted
  for (const auto& c : claims) {
    CHECK(!c.paper_words.empty());
    CHECK(c.figure.rfind("Fig. ", 0) == 0);
    CHECK(!c.measurement.empty());
    CHECK(!c.criterion.empty());
  }
  CHECK(sim::claims_json(claims).size() == claims.size());
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: the README block between the markers is found and replaced, and missing markers are refused",
          "[sim][claims]") {
  const std::string readme = std::string("# t\n\nbefore\n") + sim::claims_begin_marker + "\nold table\n" +
                             sim::claims_end_marker + "\nafter\n";
  CHECK(sim::claims_block(readme) == "old table\n");
  const std::string updated = sim::replace_claims_block(readme, "| new |\n");
  CHECK(sim::claims_block(updated) == "| new |\n");
  CHECK(updated.rfind("# t\n\nbefore\n", 0) == 0);
  CHECK(updated.find("\nafter\n") != std::string::npos);
  CHECK_THROWS_AS(sim::claims_block("no markers"), Error);
  CHECK_THROWS_AS(sim::replace_claims_block(std::string(sim::claims_end_marker) + sim::claims_begin_marker, "x"),
                  Error);
}

// The measurements on the log against the run's own summary: the same accumulators
// (run_metrics.hpp) over the same frames in the same order, so the numbers are equal, not close.
// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: on a real sim1 log the overshoot, tracking time and nu_ad ratios equal run_f15's summary",
          "[sim][claims][f15]") {
  sim::F15RunOptions o;
  sim::F15Run run = sim::run_f15(o);
  const sim::F15Summary s = run.summary;
  sim::ClaimLogs runs;
  runs.logs.emplace("sim1", std::move(run.log));
  const auto claims = sim::evaluate_claims(runs);
  // The summary clips the overshoot at zero; the claim reports the signed value. max(alpha) - 40
  // deg and max(alpha - 40 deg) are the same double: rounded subtraction of a constant is monotone.
  CHECK(std::max(0.0, claim(claims, "sim1-alpha-overshoot").values.at("overshoot_deg")) == s.alpha_overshoot_deg);
  CHECK(claim(claims, "sim1-alpha-tracking-time").values.at("settle_s") == s.alpha_settle_s);
  const auto& tracks = claim(claims, "sim1-nu_ad-tracks-Delta");
  CHECK(tracks.values.at("p_s_all") == s.nrms_delta_minus_nu_ad[0]);
  CHECK(tracks.values.at("alpha_all") == s.nrms_delta_minus_nu_ad[1]);
  CHECK(tracks.values.at("beta_all") == s.nrms_delta_minus_nu_ad[2]);
}

// [utest->dsn~f15-calibration-protocol~1]
TEST_CASE("claims: the comparison table marks training and held-out claims and counts each set", "[sim][claims]") {
  std::vector<sim::ClaimResult> first = sim::evaluate_claims({}), calibrated = sim::evaluate_claims({});
  REQUIRE(first.size() == 29);
  int training = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    training += sim::training_claim(first[i].id);
    first[i].verdict = sim::Verdict::differs;
    calibrated[i].verdict = sim::training_claim(first[i].id) ? sim::Verdict::agrees : sim::Verdict::differs;
  }
  CHECK(training == 8);
  const std::string table = sim::claims_comparison_markdown(first, calibrated);
  CHECK_THAT(table, Catch::Contains("| Set |") && Catch::Contains("| training |") && Catch::Contains("| held out |"));
  CHECK_THAT(table,
             Catch::Contains("29 claims (8 training, 21 held out). First choices: 0 agree (training 0, held out 0). "
                             "Calibrated: 8 agree (training 8, held out 0)."));
  calibrated.pop_back();
  CHECK_THROWS_WITH(sim::claims_comparison_markdown(first, calibrated), Catch::Contains("different claims"));
}

namespace {

// Every claim run flown as an all-zero log of its scenario's length (sim1 runs 30 s, sim2 runs 20 s).
sim::ClaimLogs claims_zero_runs(const Signals& sim1_signals = {}, const Signals& sim2_signals = {}) {
  sim::ClaimLogs runs;
  for (const std::string& label : sim::claim_run_labels()) {
    const bool sim2 = label.rfind("sim2", 0) == 0;
    runs.logs.emplace(label, synthetic_log(sim2 ? 20.0 : 30.0, sim2 ? sim2_signals : sim1_signals));
  }
  return runs;
}

}  // namespace

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: on flat zero logs each claim is measured and decided by its stated criterion", "[sim][claims]") {
  const auto claims = sim::evaluate_claims(claims_zero_runs());
  REQUIRE(claims.size() == 29);
  auto verdict = [&](const std::string& id) { return claim(claims, id).verdict; };
  using V = sim::Verdict;
  CHECK(verdict("sim1-trim-alpha") == V::differs);
  CHECK(claim(claims, "sim1-trim-alpha").our_value == "0.00 deg");
  CHECK(claim(claims, "sim1-alpha-overshoot").values.at("overshoot_deg") == -40.0);
  CHECK(verdict("sim1-alpha-overshoot") == V::differs);
  CHECK(claim(claims, "sim1-alpha-tracking-time").our_value == "never");
  CHECK(verdict("sim1-alpha-tracking-time") == V::differs);
  CHECK(verdict("sim1-hedged-reference") == V::agrees);
  CHECK(verdict("sim1-no-adaptation-low-alpha") == V::differs);
  CHECK(verdict("sim1-no-adaptation-return") == V::differs);
  CHECK(verdict("sim1-no-adaptation-high-alpha") == V::agrees);
  CHECK(verdict("sim1-low-alpha-improved") == V::differs);  // equal errors are not smaller
  CHECK(verdict("sim1-no-rss") == V::agrees);
  CHECK(verdict("sim1-no-tvc") == V::differs);
  CHECK(verdict("sim1-tvc-return") == V::agrees);
  CHECK(claim(claims, "sim1-no-adaptation-p_s-divergence").our_value == "0 growing peaks");
  CHECK(verdict("sim1-no-adaptation-p_s-divergence") == V::differs);
  CHECK(verdict("sim1-lateral-tracking") == V::agrees);
  CHECK(verdict("sim1-no-adaptation-beta") == V::agrees);
  CHECK(claim(claims, "sim1-roll-hedging").values.at("tvc_pitch_limited_s") == 0.0);
  CHECK(verdict("sim1-roll-hedging") == V::differs);
  CHECK(verdict("sim1-no-adaptation-aileron") == V::differs);
  CHECK(verdict("sim1-lateral-deflections") == V::differs);
  CHECK(verdict("sim1-nozzle-pairs-equal") == V::agrees);
  CHECK(verdict("sim1-no-adaptation-differential-pitch") == V::differs);
  CHECK(verdict("sim1-no-adaptation-yaw-nozzles") == V::agrees);
  // Delta is zero: no ratio, so the claim cannot be compared.
  CHECK(claim(claims, "sim1-nu_ad-tracks-Delta").our_value == "alpha none / none; p_s none / none; beta none / none");
  CHECK(verdict("sim1-nu_ad-tracks-Delta") == V::not_comparable);
  CHECK(claim(claims, "sim2-alpha-tracking").values.at("command_last_5s_deg") == Approx(30.0).epsilon(1e-12));
  CHECK(verdict("sim2-alpha-tracking") == V::differs);
  CHECK(verdict("sim2-no-adaptation-alpha-error") == V::differs);
  CHECK(verdict("sim2-roll-overshoot") == V::differs);
  CHECK(verdict("sim2-no-adaptation-beta") == V::agrees);
  CHECK(verdict("sim2-no-adaptation-p_s") == V::agrees);  // the mean p_s 0 is below 25 % of the command
  CHECK(claim(claims, "sim2-limiting-window").values.at("fraction_5_9") == 0.0);
  CHECK(verdict("sim2-limiting-window") == V::differs);
  CHECK(verdict("sim2-no-adaptation-nozzles") == V::differs);
  CHECK(verdict("sim2-nu_ad-tracks-Delta") == V::not_comparable);
  CHECK_THAT(sim::claims_markdown(claims), Catch::EndsWith("\n29 claims: 10 agree, 17 differ, 2 not comparable.\n"));
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE(
    "claims: TVC pitch limiting counts frames at the disc and at the rate limit, the limiting window counts the "
    "estimator's limit flags, and the aileron claim counts differential elevator away from saturation",
    "[sim][claims]") {
  Signals sim1;
  sim1["nu_h_p_s_rad_s2"] = [](double t) { return t >= 6.0 && t < 8.0 ? 1e-3 : 0.0; };
  sim1["delta_p1_deg"] = [](double t) { return t >= 6.0 && t < 6.5 ? 20.0 : 0.0; };              // at the 20 deg disc
  sim1["delta_p2_deg"] = [](double t) { return t >= 9.0 && t < 9.1 ? 80.0 * (t - 9.0) : 0.0; };  // at 80 deg/s, inside
  sim1["delta_a_deg"] = [](double t) { return t < 2.5 ? 20.0 : 0.0; };
  sim1["delta_DT_deg"] = [](double t) { return t >= 1.0 && t < 3.0 ? 15.0 : 0.0; };
  Signals sim2;
  sim2["delta_r_limited"] = [](double t) { return t >= 6.0 && t < 8.0 ? 1.0 : 0.0; };
  const auto claims = sim::evaluate_claims(claims_zero_runs(sim1, sim2));
  const auto& hedging = claim(claims, "sim1-roll-hedging");
  INFO(hedging.our_value);
  // 0.5 s at the disc, plus the frames of the ramp (rate 80 deg/s) and its return to zero, inside [5, 11).
  CHECK(hedging.values.at("tvc_pitch_limited_s") > 0.5);
  CHECK(hedging.values.at("tvc_pitch_limited_s") < 0.5 + 0.15);
  CHECK(hedging.values.at("nu_h_p_max_rad_s2") == 1e-3);
  CHECK(hedging.verdict == sim::Verdict::agrees);
  const auto& aileron = claim(claims, "sim1-no-adaptation-aileron");
  CHECK(aileron.values.at("aileron_max_deg") == 20.0);
  CHECK(aileron.values.at("frames_outside") == 50.0);  // delta_DT 15 deg over [2.5, 3) s, the aileron at 0
  CHECK(aileron.verdict == sim::Verdict::differs);
  const auto& window = claim(claims, "sim2-limiting-window");
  CHECK(window.values.at("fraction_5_9") == Approx(0.5).margin(0.01));
  CHECK(window.values.at("fraction_other_max") == 0.0);
  CHECK(window.verdict == sim::Verdict::agrees);
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE(
    "claims: a log that ends before a claim's window makes that claim not comparable, naming the empty window, "
    "a log without rows is a run not flown",
    "[sim][claims]") {
  sim::ClaimLogs runs;
  for (const std::string& label : sim::claim_run_labels()) runs.logs.emplace(label, synthetic_log(4.5, {}));
  runs.logs.erase("sim1-no-tvc");
  runs.logs.emplace("sim1-no-tvc", sim::CsvLog(sim::f15_log_schema().names()));
  const auto claims = sim::evaluate_claims(runs);
  const auto& overshoot = claim(claims, "sim1-alpha-overshoot");
  CHECK(overshoot.verdict == sim::Verdict::not_comparable);
  CHECK(overshoot.values.empty());
  CHECK(overshoot.our_value == "none (no logged frame in [5.00, 15.00) s)");
  CHECK(claim(claims, "sim2-no-adaptation-alpha-error").our_value == "none (no logged frame in [15.00, inf) s)");
  CHECK(claim(claims, "sim1-no-tvc").our_value == "none (sim1-no-tvc not flown)");
  // The claims that read the first or last frame only are still measured.
  CHECK(claim(claims, "sim1-trim-alpha").verdict == sim::Verdict::differs);
  CHECK(claim(claims, "sim1-no-adaptation-return").verdict == sim::Verdict::differs);
  // No frame in [5, 9) s: the limiting fraction is 0.
  CHECK(claim(claims, "sim2-limiting-window").values.at("fraction_5_9") == 0.0);
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE(
    "claims: each run is announced, and a run refused by its options is a failure of that label, not a lost "
    "table",
    "[sim][claims]") {
  std::vector<std::string> announced;
  const sim::ClaimLogs runs = sim::fly_claim_runs([&](const std::string& label) { announced.push_back(label); },
                                                  [](sim::F15RunOptions& o) { o.plant_substeps = 0; });
  CHECK(announced == sim::claim_run_labels());
  CHECK(runs.logs.empty());
  REQUIRE(runs.failures.size() == 6);
  for (const std::string& label : sim::claim_run_labels()) {
    CHECK_THAT(runs.failures.at(label), Catch::Contains("substeps 0"));
  }
  const auto claims = sim::evaluate_claims(runs);
  CHECK_THAT(claim(claims, "sim1-trim-alpha").our_value,
             Catch::StartsWith("none (sim1 stopped: F-15 run (req~sim-setup~1)"));
  CHECK(sim::verdict_name(sim::Verdict::agrees) == "agrees");
  CHECK(sim::verdict_name(sim::Verdict::differs) == "differs");
  CHECK(sim::verdict_name(sim::Verdict::not_comparable) == "not comparable");
}

// [utest->dsn~f15-calibration-protocol~1]
TEST_CASE("claims: the comparison table refuses two tables whose claims differ in order, naming both",
          "[sim][claims]") {
  std::vector<sim::ClaimResult> first = sim::evaluate_claims({}), calibrated = sim::evaluate_claims({});
  std::swap(calibrated[3], calibrated[4]);
  CHECK_THROWS_AS(sim::claims_comparison_markdown(first, calibrated), Error);
  CHECK_THROWS_WITH(sim::claims_comparison_markdown(first, calibrated),
                    Catch::Contains("claims comparison: claim " + first[3].id + " against " + first[4].id));
  first[0].verdict = sim::Verdict::agrees;                 // a held-out claim
  first[first.size() - 1].verdict = sim::Verdict::agrees;  // a training claim (sim2-)
  const std::string table = sim::claims_comparison_markdown(first, sim::evaluate_claims({}));
  CHECK_THAT(table, Catch::Contains("First choices: 2 agree (training 1, held out 1). Calibrated: 0 agree (training 0, "
                                    "held out 0)."));
}

// [utest->dsn~sim-claims-table~1]
TEST_CASE("claims: each part of a two-part criterion decides on its own (one part met, the other not)",
          "[sim][claims]") {
  Signals sim1;
  sim1["alpha_deg"] = [](double) { return 2.0; };  // the same in the adaptive run and without adaptation
  sim1["alpha_M_deg"] = [](double) { return 2.0; };
  sim1["beta_deg"] = [](double) { return 2.0; };
  sim1["beta_M_deg"] = [](double) { return 0.0; };
  sim1["nu_h_p_s_rad_s2"] = [](double) { return 1.0; };  // hedging without TVC limiting
  sim1["delta_a_deg"] = [](double) { return 20.0; };
  sim1["delta_y1_deg"] = [](double) { return 1.0; };
  sim1["Delta_alpha_rad_s2"] = [](double t) { return std::sin(t); };  // Delta tracked, but no frame is limited
  sim1["nu_ad_alpha_rad_s2"] = [](double t) { return std::sin(t); };
  Signals sim2;
  sim2["alpha_deg"] = [](double) { return 40.0; };
  sim2["alpha_M_deg"] = [](double) { return 40.0; };
  sim2["p_s_deg_s"] = [](double) { return 30.0; };
  sim2["p_M_deg_s"] = [](double) { return 30.0; };
  sim2["delta_p1_cmd_deg"] = [](double) { return 6.0; };
  sim2["delta_a_limited"] = [](double t) { return (t >= 6.0 && t < 7.0) || (t >= 10.0 && t < 13.0) ? 1.0 : 0.0; };
  const auto claims = sim::evaluate_claims(claims_zero_runs(sim1, sim2));
  using V = sim::Verdict;
  auto verdict = [&](const std::string& id) { return claim(claims, id).verdict; };
  CHECK(verdict("sim1-no-adaptation-low-alpha") == V::differs);  // 2 deg >= 1 deg, but not 3 x the adaptive 2 deg
  CHECK(verdict("sim1-no-adaptation-return") == V::differs);
  CHECK(verdict("sim1-lateral-tracking") == V::differs);  // p_s follows, beta is 2 deg off
  CHECK(claim(claims, "sim1-roll-hedging").values.at("tvc_pitch_limited_s") == 0.0);
  CHECK(verdict("sim1-roll-hedging") == V::differs);          // hedging without TVC limiting
  CHECK(verdict("sim1-no-adaptation-aileron") == V::agrees);  // saturated, no differential elevator
  CHECK(verdict("sim1-nozzle-pairs-equal") == V::differs);    // the yaw pair 1 deg apart
  const auto& tracks = claim(claims, "sim1-nu_ad-tracks-Delta");
  CHECK(tracks.values.at("alpha_all") == 0.0);
  CHECK(tracks.values.count("alpha_limited") == 0);
  CHECK_THAT(tracks.our_value, Catch::StartsWith("alpha 0.00 / none; "));
  CHECK(tracks.verdict == V::not_comparable);
  CHECK(verdict("sim2-alpha-tracking") == V::differs);            // on the reference, 10 deg from the command
  CHECK(verdict("sim2-no-adaptation-alpha-error") == V::agrees);  // mean error 10 deg
  CHECK(verdict("sim2-roll-overshoot") == V::agrees);             // 30 > 25 deg/s, on the reference, beta 0
  CHECK(verdict("sim2-no-adaptation-p_s") == V::differs);         // mean 30 deg/s, errors equal
  CHECK(verdict("sim2-no-adaptation-nozzles") == V::agrees);      // 6 deg differential pitch, yaw at 0
  const auto& window = claim(claims, "sim2-limiting-window");
  CHECK(window.values.at("fraction_5_9") == Approx(0.25).margin(0.01));
  CHECK(window.values.at("fraction_other_max") == Approx(0.75).margin(0.01));
  CHECK(window.verdict == V::differs);  // limiting, but more of it later
}
