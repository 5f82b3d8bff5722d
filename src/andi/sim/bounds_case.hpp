#pragma once
// `andi bounds <case>`: Theorem 1 made computable for a benchmark case, beside the error
// norms the simulation actually reaches (req~bounds-report~1). The constants the theorem
// assumes are taken from the case's known ideal weights, in closed form and as Ipopt worst
// cases over the domain D and the ball of weight errors; R of eq39 from D
// (dsn~eq39-radius~1); the design search (dsn~thm1-design-search~1) beside the paper's design;
// and the checks of Assumptions 1-4, eq6 and eq22 on the benchmark plants. The F-15 cases are in
// f15_bounds.hpp.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "andi/sim/csv_log.hpp"
#include "andi/controller/output_feedback_controller.hpp"
#include "andi/sim/report_document.hpp"
#include "andi/stability/design_search.hpp"
#include "andi/stability/theorem1.hpp"
#include "andi/stability/worst_case.hpp"

#include "andi/stability/nlp.hpp"

namespace andi::sim {

struct BoundsOptions {
  std::string scenario = "wingrock-exact-shl";
  std::optional<double> R;  // eq39's radius; computed from D when not given (dsn~eq39-radius~1)
};

struct BoundsReport {
  std::string markdown;
  nlohmann::json json;
};

// dsn~bounds-case-constants~1: the domain D of the benchmark's NN inputs (1, phi / 0.5, p / 1),
// |phi| <= 1 rad, |p| <= 2 rad/s.
stability::InputBox benchmark_domain();

// The Theorem 1 inputs of the benchmark design with the closed-form constants of
// dsn~bounds-case-constants~1 (eq16, eq18 with eps_m = 0, W* = ||W||_F, V* = ||V||_F, mu_max of D,
// Qtilde = I, d_m = 0) and R = 1 (M does not depend on R; set R before using the radii).
stability::Theorem1Inputs benchmark_theorem_inputs(const design::LinearDesign& design,
                                                   const nn::AdaptiveElement& adaptive, const nn::ShlWeights& ideal);

// eq19 rearranged: the disturbance a benchmark log shows, d(t_k) = y^(r) - nu - Delta =
// Delta_seen - Delta (dsn~eq22-disturbance-bound~1), one sample per row.
struct DisturbanceSamples {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> d;
};
DisturbanceSamples logged_disturbance(const CsvLog& log);

// An Ipopt search's value when at least one of its starts converged, none otherwise: a failed
// search is reported with its status, never as a number (req~robust-ipopt-status~1).
std::optional<double> converged_value(const stability::MultiStart& search, double value);

// The design search (dsn~thm1-design-search~1) for the JSON reports: one design, and one search
// with its reading, verdict, the paper's and the best design, and every start's status.
nlohmann::json design_json(const stability::DesignPoint& p);
nlohmann::json search_json(const stability::DesignSearchResult& s);

// Throws andi::Error for a scenario without known ideal weights.
BoundsReport bounds_report(const BoundsOptions& options);

}  // namespace andi::sim
