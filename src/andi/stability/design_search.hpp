#pragma once
// The design search of Theorem 1 (dsn~thm1-design-search~1): the diagonal Q (eq32), Qtilde (eq36)
// and observer speed k_obs (the observer poles, dsn~eq33-observer-gain~1) that minimise the radius
// lambda (eq45) subject to the theorem's conditions, by Ipopt with a multi-start, reported beside
// the paper's choice (eq74's Q). Two phases: first the largest margin of the conditions (the
// radicands of eq46 as repaired, or lambda_min(H) of the quadratic form); only where a positive
// margin is reached, the smallest lambda with the margin kept positive. Where no design of the
// box reaches a positive margin the search says so, with the best margin it found.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>

#include "andi/design/reference_model.hpp"
#include "andi/stability/nlp.hpp"
#include "andi/stability/theorem1.hpp"

namespace andi::stability {

// The box searched: log10 of each diagonal entry of Q and Qtilde, and k_obs.
struct DesignSearchSpace {
  double log10_q_min = -3.0;
  double log10_q_max = 3.0;
  double k_obs_min = 1.5;
  double k_obs_max = 100.0;
};

// Which radius the conditions are those of.
enum class RadiusReading {
  repaired,        // Lambda_i^2 > 0 of dsn~eqA7-completion-of-squares~1 (the verdict of record)
  quadratic_form,  // lambda_min(H) > 0 of dsn~eq45-completion-of-squares~1
};
const char* reading_name(RadiusReading r);

// One design and what the theorem says of it.
struct DesignPoint {
  Eigen::VectorXd q;        // diag Q
  Eigen::VectorXd q_tilde;  // diag Qtilde
  double k_obs = 0.0;
  double margin = 0.0;  // min Lambda_i^2 (repaired) or lambda_min(H)
  std::optional<double> lambda;
  std::optional<double> ultimate_bound;
  Verdict assumption5;
};

struct DesignSearchResult {
  RadiusReading reading = RadiusReading::repaired;
  DesignPoint paper;  // the given design, evaluated as given (its Q need not be diagonal)
  DesignPoint best;   // the smallest lambda among feasible designs, else the largest margin
  bool feasible = false;
  MultiStart margin_search;                 // phase 1
  std::optional<MultiStart> radius_search;  // phase 2, only when phase 1 reached a positive margin
  std::string summary;
};

// Case (2) of dsn~thm1-readings-by-relative-degree~1: a channel of relative degree r >= 2 whose
// reference coefficients have a_1^2 + ... + a_(r-1)^2 >= 1 has H22 <= 0, so lambda_min(H) <= 0 and
// no quadratic-form bound exists for any Q, Qtilde and observer: a design search there is futile.
bool quadratic_form_obstructed(const design::ChannelModel& channel);

// `base` holds the paper's design (Q, Qtilde, A_tilde for k_obs_paper) and every constant the
// search keeps fixed (NN constants, adaptation gains, K_e, R). Throws what theorem1() throws for
// a base that does not fit, and StabilityInputError for an empty or inverted box or no start.
// Phase 1 runs from `search.starts` points: the paper's design (clamped into the box) and the rest
// drawn from `search.seed`.
DesignSearchResult search_design(const Theorem1Inputs& base, const design::ReferenceModel& reference,
                                 double k_obs_paper, RadiusReading reading, const DesignSearchSpace& space,
                                 const SeededStarts& search);

}  // namespace andi::stability
