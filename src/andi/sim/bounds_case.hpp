#pragma once
// `andi bounds <case>`: Theorem 1 made computable for a benchmark case, beside the error
// norms the simulation actually reaches (req~bounds-report~1). The constants the theorem
// assumes are taken from the case's known ideal weights; the worst cases over the theorem's
// sets are solved with Ipopt beside their closed forms.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "andi/stability/nlp.hpp"

namespace andi::sim {

struct BoundsOptions {
  std::string scenario = "wingrock-exact-shl";
  double R = 3.0;  // eq39's radius (dsn~bounds-case-constants~1)
};

struct BoundsReport {
  std::string markdown;
  nlohmann::json json;
};

// An Ipopt search's value when at least one of its starts converged, none otherwise: a failed
// search is reported with its status, never as a number (req~robust-ipopt-status~1).
std::optional<double> converged_value(const stability::MultiStart& search, double value);

// Throws andi::Error for a scenario without known ideal weights.
BoundsReport bounds_report(const BoundsOptions& options);

}  // namespace andi::sim
