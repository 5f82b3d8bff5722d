#pragma once
// The validators of the real-number options of `andi` (dsn~cli-finite-options~1), one place for
// every subcommand that takes one.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace andi::cli {

// CLI11's Range and PositiveNumber let "nan" through (every comparison with NaN is false), and
// PositiveNumber's message prints DBL_MAX in full, so options that take a real number use these
// (dsn~cli-finite-options~1): finite, and for kPositiveNumber also > 0.
// [impl->dsn~cli-finite-options~1]
inline const CLI::Validator kFiniteNumber(
    [](std::string& input) {
      double value = 0.0;
      if (CLI::detail::lexical_cast(input, value) && std::isfinite(value)) return std::string();
      return "Value " + input + " is not a finite number";
    },
    "FINITE", "FINITE");
inline const CLI::Validator kPositiveNumber(
    [](std::string& input) {
      double value = 0.0;
      if (CLI::detail::lexical_cast(input, value) && std::isfinite(value) && value > 0.0) return std::string();
      return "Value " + input + " is not a finite number > 0";
    },
    "POSITIVE", "POSITIVE");

// A real option that must be finite and lie in [low, high] ((low, high] with low_open): the
// message gives the interval `range_text` and why the limits are there (dsn~cli-finite-options~1).
// [impl->dsn~cli-finite-options~1]
inline CLI::Validator finite_in(double low, double high, bool low_open, const std::string& range_text,
                                const std::string& why) {
  return CLI::Validator(
      [=](std::string& input) {
        double value = 0.0;
        const bool read = CLI::detail::lexical_cast(input, value) && std::isfinite(value);
        if (read && (low_open ? std::isgreater(value, low) : std::isgreaterequal(value, low)) &&
            std::islessequal(value, high)) {
          return std::string();
        }
        return "Value " + input + " is not a finite number in " + range_text + ": " + why;
      },
      range_text, "FINITE_IN");
}

}  // namespace andi::cli
