#include <catch2/catch.hpp>

#include <cfenv>

#include "support/fp_traps.hpp"

using andi::testing::FpTrapsOff;
using andi::testing::kTrappedFpExceptions;

// [utest->dsn~test-fp-traps~1]
TEST_CASE("the test runner traps invalid, divide-by-zero and overflow", "[robustness][fp-traps]") {
  CHECK((fegetexcept() & kTrappedFpExceptions) == kTrappedFpExceptions);
}

// [utest->dsn~test-fp-traps~1]
TEST_CASE("FpTrapsOff turns the traps off inside its scope and restores them, with clean flags",
          "[robustness][fp-traps]") {
  {
    const FpTrapsOff off;
    CHECK(fegetexcept() == 0);
    volatile double zero = 0.0;
    const double nan = zero / zero;  // raises FE_INVALID without a trap here
    CHECK(nan != nan);
    CHECK(std::fetestexcept(FE_INVALID) != 0);
  }
  CHECK((fegetexcept() & kTrappedFpExceptions) == kTrappedFpExceptions);
  CHECK(std::fetestexcept(FE_ALL_EXCEPT & ~FE_INEXACT) == 0);
}

// Hidden (not run by the suite): makes a NaN with the traps on. ctest runs it on its own and
// expects the runner to die of SIGFPE, which proves the trap end to end (tests/CMakeLists.txt).
TEST_CASE("a NaN born in a test kills it (run only by the ctest that expects the failure)", "[.fp-trap-demo]") {
  volatile double zero = 0.0;
  const double nan = zero / zero;
  CHECK(nan != nan);  // not reached
}
