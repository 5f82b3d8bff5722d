#pragma once
// What the golden files say about a comparison with them (req~golden-files~1): a log
// golden/<case>.approved.csv has its case's metadata golden/<case>.json beside it, whose
// "tolerances" entry is what the case's comparisons apply.
#include <string>

#include "andi/oracle/trajectory_compare.hpp"

namespace andi::oracle {

// The tolerances of a comparison with `ref_path`, and a sentence naming where they came from.
struct AppliedTolerances {
  Tolerances tolerances;
  std::string applied;
  bool golden = false;  // the golden case's own
};

// The tolerances `andi compare` and andi.compare apply when none are given (req~cli-compare~1):
// for a golden file golden/<case>.approved.csv its case's own from golden/<case>.json; for any
// other file none, an exact comparison. Throws andi::Error naming the metadata file when it is
// there but has no usable "tolerances" entry.
AppliedTolerances default_compare_tolerances(const std::string& ref_path);

}  // namespace andi::oracle
