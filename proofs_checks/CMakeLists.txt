# Numerical checks of the claims the proof of Theorem 1 rests on (spec/a-proof.md and the
# bounds of Sections III and IV), as property tests with a fixed seed.
add_executable(andi_proof_checks
  nn/check_approximation_bounds.cpp
  stability/check_appendix_samples.cpp
  stability/check_theorem1_hypotheses.cpp
  stability/check_closed_loop.cpp
  stability/check_benchmark_hypotheses.cpp
)
target_include_directories(andi_proof_checks PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(andi_proof_checks PRIVATE andi_catch_main andi::lib rapidcheck andi_warnings)
catch_discover_tests(andi_proof_checks
  TEST_PREFIX "proof/"
  # A test whose filter matches no test case fails instead of passing empty: catch_discover_tests
  # reads the names as a CMake list, so a ';' in a name cut it into a filter that matched nothing,
  # and 38 test cases never ran under ctest until session 8 found them.
  EXTRA_ARGS --warn NoTests
  PROPERTIES ENVIRONMENT "RC_PARAMS=${ANDI_RC_PARAMS}")
