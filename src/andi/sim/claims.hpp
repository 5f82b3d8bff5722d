#pragma once
// The claims of Section VI.B measured on our runs (dsn~sim-claims-table~1): each claim of the
// paper's text with its words and figure, a mechanical measurement on the CSV logs of the F-15
// runs (sim1, sim1-no-adaptation, sim1-no-rss, sim1-no-tvc, sim2, sim2-no-adaptation), the
// paper's figure, ours, and a verdict by a criterion fixed in advance (the criteria of the
// figure items and dsn~sim-setup-figure-acceptance~1). Evaluation works on logs alone; flying
// the runs is a separate call.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "andi/sim/csv_log.hpp"
#include "andi/sim/f15_run.hpp"

namespace andi::sim {

enum class Verdict { agrees, differs, not_comparable };
std::string verdict_name(Verdict v);  // "agrees", "differs", "not comparable"

struct ClaimResult {
  std::string id;           // e.g. "sim1-alpha-overshoot"
  std::string figure;       // e.g. "Fig. 9"
  std::string paper_words;  // the paper's sentence, quoted
  std::string measurement;  // what is measured on which run, with the window and units
  std::string criterion;    // when the verdict is "agrees" (fixed before any run)
  std::string paper_value;  // the paper's figure, as it states it
  std::string our_value;    // ours, with units; or why there is none
  Verdict verdict = Verdict::not_comparable;
  std::map<std::string, double> values;  // the measured numbers, for --json
};

// The logs of the runs by label; a run that stopped has no log and its error in `failures`.
struct ClaimLogs {
  std::map<std::string, CsvLog> logs;
  std::map<std::string, std::string> failures;
};

// The labels of the runs the claims need, in the order they are flown.
const std::vector<std::string>& claim_run_labels();

// Flies every run of claim_run_labels() as `andi run <label>` does; a run that throws
// andi::Error is recorded in `failures`. on_run is called before each run; `configure`, when
// given, changes each run's options first (the parameters of a sweep, dsn~sweep-parameters~1).
ClaimLogs fly_claim_runs(const std::function<void(const std::string& label)>& on_run = {},
                         const std::function<void(F15RunOptions&)>& configure = {});

// Every claim, in the paper's order, measured on the logs. A claim whose run is missing is
// "not comparable" and names the failure.
std::vector<ClaimResult> evaluate_claims(const ClaimLogs& runs);

// The markdown table (one row per claim; values fixed to 2 decimals) and the JSON array.
std::string claims_markdown(const std::vector<ClaimResult>& claims);
nlohmann::json claims_json(const std::vector<ClaimResult>& claims);

// The training claims of dsn~f15-calibration-protocol~1 (sim2's); every other claim is held out.
bool training_claim(const std::string& id);
// The table of both configurations side by side (same claims, same order), with the set of each
// claim and the agreement counts per set: the README's table (dsn~f15-calibration-protocol~1).
std::string claims_comparison_markdown(const std::vector<ClaimResult>& first_choices,
                                       const std::vector<ClaimResult>& calibrated);

// The README block: the table between the two marker lines below, markers included.
inline constexpr const char* claims_begin_marker = "<!-- andi claims: begin (generated) -->";
inline constexpr const char* claims_end_marker = "<!-- andi claims: end -->";
// `text` with the block between the markers replaced by `table`; throws andi::Error when the
// markers are missing or out of order.
std::string replace_claims_block(const std::string& text, const std::string& table);
// The block between the markers of `text` (markers excluded); throws andi::Error as above.
std::string claims_block(const std::string& text);

}  // namespace andi::sim
