cmake_minimum_required(VERSION 3.25)
project(andi VERSION 0.1.0
  DESCRIPTION "Reference implementation of Shin, Calise and Johnson (JGCD 2008): adaptive NDI for the F-15 ACTIVE"
  LANGUAGES CXX)

option(ANDI_BUILD_TESTS "Build the tests and proof checks" ON)
option(ANDI_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ANDI_FUZZ "Also build the libFuzzer targets of tests/fuzz/ (clang; preset asan, which builds the tests too)" OFF)
option(ANDI_BENCHMARKS "Build the Google Benchmark executable tests/benchmarks/ with the tests (not run by ctest; off in the presets asan and coverage, which only run ctest)" ON)
option(ANDI_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (preset asan)" OFF)
option(ANDI_COVERAGE "GCC --coverage counters in the library and the command line (preset coverage; CI's release tree)" OFF)
option(ANDI_PYTHON "Build the Python module andi (pybind11, req~python-package~1) in the trees without instrumentation" ON)

# The C++ standard is a compile feature of each target (cxx_std_20: the library's parts and the
# umbrella andi_lib, whose consumers inherit it); no GNU extensions (-std=c++20, not gnu++20).
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/AndiDependencies.cmake)

# dsn~sanitizer-build~1: every target, the library and the tests alike, with ASan and UBSan
# (without UBSan's null, pointer-overflow, vptr and object-size checks: together about a third of
# the clang tree's compile time, and ASan or the code's shape covers what they find; the item says
# why); the first finding aborts the process (no recovery), so ctest reports it as a failure.
if(ANDI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,pointer-overflow,vptr,object-size
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# dsn~fuzz-targets~1: the libFuzzer binaries and the sanitizer tests share one tree (preset asan),
# so the library is compiled once for both. libFuzzer's edge counters are in the library (what the
# fuzz targets explore, src/CMakeLists.txt) and in the fuzz targets (tests/fuzz/), not in the tests
# or the proof checks, which no fuzzer runs: instrumenting them cost 15 % of their compile time
# (one test unit, 56.1 against 47.7 CPU-s) and nothing else. ASan's runtime gives the counters'
# hooks to the executables that do not link libFuzzer (the tests).
if(ANDI_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "andi: ANDI_FUZZ needs clang (libFuzzer): configure with the preset asan")
endif()

# dsn~coverage-build~1: GCC's --coverage on what the coverage report measures (the library and
# the command line, src/CMakeLists.txt); every executable links gcov's runtime.
if(ANDI_COVERAGE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "andi: ANDI_COVERAGE needs GCC (gcov and gcovr read its counters)")
  endif()
  add_link_options(--coverage)
endif()

# dsn~test-optimization~1: in the Release and Coverage trees the tests, the proof checks and the
# fuzz replays are compiled at -Og, in the sanitizer tree at -O0; the library and the command line
# at their tree's level (Release -O3; the coverage tree -Og with gcov's counters,
# src/CMakeLists.txt; the sanitizer tree -O1). The numbers the tests check are the library's; GCC's
# optimisation levels do not change floating-point results (no -ffast-math, SSE2 without FMA
# contraction), so the tests see the same bits, and their own units compile in about half the
# time (one test unit: 21.2 against 39.7 CPU-s). The two GCC trees compile the test units with
# the same command line, so CI's ccache builds them once (dsn~ci-shared-test-objects~1).
# The library's objects come first on the test executables' link line (whole, before the test
# units' objects): of the copies of an inline function or template (Eigen's kernels) that several
# objects hold, the linker keeps the first, so the library's code runs as the library was
# compiled, not as the test units' copies were.
add_library(andi_test_build INTERFACE)
target_compile_options(andi_test_build INTERFACE $<$<CONFIG:Release,Coverage>:-Og> $<$<CONFIG:Asan>:-O0>)
target_link_options(andi_test_build INTERFACE "-Wl,--whole-archive,$<TARGET_FILE:andi_lib>,--no-whole-archive")

# Warnings for the project's own targets only (not for the Debian headers, which come in as
# system includes through their imported targets).
add_library(andi_warnings INTERFACE)
target_compile_options(andi_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${ANDI_WERROR}>:-Werror>
  # GCC 12's -Wmaybe-uninitialized gives false positives under -fsanitize (GCC's own advice).
  $<$<AND:$<BOOL:${ANDI_SANITIZE}>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)

add_subdirectory(src)
if(NOT ANDI_BUILD_TESTS AND ANDI_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(ANDI_BUILD_TESTS)
  enable_testing()
  include(Catch)
  # RapidCheck's seed is fixed so that every run, in CI too, draws the same cases; a failing
  # property prints its seed and shrunk counterexample (README: how to explore other seeds).
  set(ANDI_RC_PARAMS "seed=20080601 max_success=300")
  add_subdirectory(tests)
  add_subdirectory(proofs_checks)
endif()
