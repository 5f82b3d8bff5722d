// The Catch2 v2 main of the test runner. Floating-point traps are on for every test
// (dsn~test-fp-traps~1): invalid, divide-by-zero and overflow raise SIGFPE, which Catch2's
// signal handler reports as a fatal error of the running test, so a NaN or an infinity born
// anywhere fails the test that made it. Scoped exceptions: tests/support/fp_traps.hpp.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "support/fp_traps.hpp"

// [impl->dsn~test-fp-traps~1]
int main(int argc, char* argv[]) {
  andi::testing::enable_fp_traps();
  return Catch::Session().run(argc, argv);
}
