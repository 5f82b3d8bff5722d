#pragma once
// Floating-point traps of the test runner (dsn~test-fp-traps~1): tests/main.cpp turns on
// invalid, divide-by-zero and overflow as SIGFPE, so that a NaN or an infinity born anywhere
// fails the test that made it. Code that must make one on purpose (a test of a bad-input or
// fault path, a library that computes with infinities internally) scopes the traps off with
// FpTrapsOff and says why beside it.
#include <cfenv>

namespace andi::testing {

// The exceptions the runner traps.
inline constexpr int kTrappedFpExceptions = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;

// Turns the traps on (glibc's feenableexcept) after clearing the sticky flags.
inline void enable_fp_traps() {
  std::feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(kTrappedFpExceptions);
}

// While alive, no floating-point exception traps; on leaving, the flags raised inside are
// cleared (so they cannot fire later) and the traps that were on are on again.
class FpTrapsOff {
 public:
  FpTrapsOff() : saved_(fegetexcept()) { fedisableexcept(FE_ALL_EXCEPT); }
  ~FpTrapsOff() {
    std::feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(saved_);
  }
  FpTrapsOff(const FpTrapsOff&) = delete;
  FpTrapsOff& operator=(const FpTrapsOff&) = delete;

 private:
  int saved_;
};

}  // namespace andi::testing
