#pragma once
// Tolerances for comparing with values printed in source section 5 of the aerodynamic model
// (spec/aircraft.md: its source and section numbers; docs/conventions.md: the half-unit rule).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace andi::testing {

// The number of significant digits of a printed mantissa (leading zeros excluded).
inline int significant_digits(const std::string& mantissa) {
  int digits = 0;
  bool leading = true;
  for (const char ch : mantissa) {
    if (ch < '0' || ch > '9') continue;
    if (leading && ch == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

// Half a unit in the last significant digit the model source's table carries. The tables print
// plain decimals with %g at a fixed number of significant digits, trailing zeros dropped
// ("1.252756" is 1.2527560; source section 5.1: 8 digits, source section 5.2: 7 digits), and numbers in
// e-notation with all their digits printed ("-9.851180e-05"). "0" is an exact zero. To that
// half unit is added the rounding difference of two double-precision evaluations of the same
// sums (64 eps |value|).
inline double printed_tolerance(const std::string& printed, int plain_significant_digits) {
  const double value = std::strtod(printed.c_str(), nullptr);
  if (value == 0.0) return 0.0;
  const auto e = printed.find_first_of("eE");
  int digits = plain_significant_digits;
  if (e != std::string::npos) {
    digits = significant_digits(printed.substr(0, e));
  } else {
    REQUIRE(significant_digits(printed) <= plain_significant_digits);
  }
  const double exponent = std::floor(std::log10(std::abs(value)));
  const double unit = std::pow(10.0, exponent - (digits - 1));
  return 0.5 * unit + 64.0 * std::numeric_limits<double>::epsilon() * std::abs(value);
}

}  // namespace andi::testing
