#pragma once
// Seeded loops (Catch2) for the properties whose only random draw is one uint64_t seed that
// builds the case with nn::SeededUniform: RapidCheck's shrinking gains nothing there (a smaller
// seed is not a simpler case), while each rc::prop costs seconds of compile time. The loop runs
// as many cases as RapidCheck does (max_success=300 in ANDI_RC_PARAMS), from fixed seeds, so every
// run draws the same cases; a failing assertion prints the property and its seed. To explore
// other cases: ANDI_SEEDED_CASES=5000 ANDI_SEEDED_BASE=123 build/release/tests/andi_tests "[property]".
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <type_traits>

namespace andi::testing {

inline constexpr int kSeededCases = 300;                // as RapidCheck's max_success (ANDI_RC_PARAMS)
inline constexpr std::uint64_t kSeededBase = 20080601;  // as RapidCheck's seed (ANDI_RC_PARAMS)

// A number from the environment variable `name`, or `fallback` when it is unset.
inline std::uint64_t seeded_setting(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  return text ? std::stoull(text) : fallback;
}

// The seed of case i: SplitMix64 of base + i, so that neighbouring cases get unrelated seeds.
inline std::uint64_t seeded_case_seed(std::uint64_t base, int i) {
  std::uint64_t z = base + static_cast<std::uint64_t>(i) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Runs check(seed) on kSeededCases cases (or ANDI_SEEDED_CASES) from kSeededBase (or
// ANDI_SEEDED_BASE). A check that returns bool says with false that its case does not apply
// (RapidCheck's RC_PRE): that case is not counted and another seed is drawn, at most ten times as
// many as the cases in all (RapidCheck's default discard ratio).
template <typename Check>
void for_each_seed(const char* property, Check&& check) {
  const int cases = static_cast<int>(seeded_setting("ANDI_SEEDED_CASES", kSeededCases));
  const std::uint64_t base = seeded_setting("ANDI_SEEDED_BASE", kSeededBase);
  int passed = 0;
  for (int i = 0; passed < cases; ++i) {
    REQUIRE(i < 10 * cases);  // too many cases discarded
    const std::uint64_t seed = seeded_case_seed(base, i);
    INFO(property << ", seed " << seed);
    if constexpr (std::is_void_v<decltype(check(seed))>) {
      check(seed);
      ++passed;
    } else {
      if (check(seed)) ++passed;
    }
  }
}

}  // namespace andi::testing
