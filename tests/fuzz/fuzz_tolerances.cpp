// Fuzz target of the tolerances JSON of `andi compare --tolerances` and of the golden metadata
// (dsn~fuzz-targets~1): any bytes either give tolerances that are finite and >= 0 or raise
// andi::Error; nothing else (no other exception, no crash, no sanitizer finding). A number past
// a double's range is one of those errors (finding F2, fixed; regressions/tolerances/).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "andi/oracle/trajectory_compare.hpp"

namespace {

bool usable(const andi::oracle::Tolerance& t) {
  return std::isfinite(t.atol) && std::isfinite(t.rtol) && t.atol >= 0.0 && t.rtol >= 0.0;
}

}  // namespace

// [impl->dsn~fuzz-targets~1]
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  andi::oracle::Tolerances tolerances;
  try {
    tolerances = andi::oracle::parse_tolerances(text, "fuzz input");
  } catch (const andi::Error&) {
    return 0;  // the documented rejection
  }
  if (!usable(tolerances.fallback)) std::abort();
  for (const auto& [name, t] : tolerances.columns) {
    if (!usable(t)) std::abort();
  }
  return 0;
}
