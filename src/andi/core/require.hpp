#pragma once
// Preconditions that name what they guard: each throws the caller's error type (a type derived
// from andi::Error, core/error.hpp) with a message that names the quantity, its value or shape and
// the spec item, and formats nothing unless the check fails.
#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string_view>

namespace andi {

// Throws ErrorT("<context>: <name> = <value> is not finite") unless the value is finite.
template <typename ErrorT>
void require_finite(double value, std::string_view context, std::string_view name) {
  if (std::isfinite(value)) return;
  std::ostringstream os;
  os.precision(17);
  os << context << ": " << name << " = " << value << " is not finite";
  throw ErrorT(os.str());
}

// The same for hot paths whose context is "<subject> (<item>)": nothing is formatted unless the
// value is not finite; then ErrorT("<subject> (<item>): <name> = <value> is not finite").
template <typename ErrorT>
inline void require_finite(double value, std::string_view subject, std::string_view item, std::string_view name) {
  if (std::isfinite(value)) return;
  std::ostringstream os;
  os.precision(17);
  os << subject << " (" << item << "): " << name << " = " << value << " is not finite";
  throw ErrorT(os.str());
}

// Throws ErrorT("<context>: <name> = <value> [<unit>] must be positive and finite") unless the
// value is positive and finite (std::isgreater: no FE_INVALID on NaN, dsn~test-fp-traps~1).
// Nothing is formatted unless the check fails.
template <typename ErrorT>
void require_positive(double value, std::string_view context, std::string_view name, std::string_view unit = {}) {
  if (std::isgreater(value, 0.0) && std::isfinite(value)) return;
  std::ostringstream os;
  os.precision(17);
  os << context << ": " << name << " = " << value;
  if (!unit.empty()) os << " " << unit;
  os << " must be positive and finite";
  throw ErrorT(os.str());
}

// Whether every entry is finite, without raising a floating-point exception (dsn~test-fp-traps~1):
// Eigen's allFinite() computes x - x, which raises FE_INVALID on inf - inf, so under FP traps a
// check by allFinite() dies with SIGFPE before it can throw its typed error; std::isfinite raises
// nothing. Checks of ordered comparisons use std::isgreater and its kin for the same reason (`x > 0`
// raises FE_INVALID when x is NaN, `std::isgreater(x, 0.0)` does not).
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m.coeff(i, j))) return false;
    }
  }
  return true;
}

// Throws ErrorT("<context>: <name>(i, j) = <value> is not finite") for the first entry, column by
// column, that is not finite; the names are built only for the message.
template <typename ErrorT, typename Derived>
void require_finite_entries(const Eigen::DenseBase<Derived>& M, std::string_view context, std::string_view name) {
  if (all_finite(M)) return;
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      if (std::isfinite(M.coeff(i, j))) continue;
      std::ostringstream os;
      os.precision(17);
      os << context << ": " << name << "(" << i << ", " << j << ") = " << M.coeff(i, j) << " is not finite";
      throw ErrorT(os.str());
    }
  }
}

// Throws ErrorT("<context>: <name> is RxC, expected rowsxcols (<item>)") unless M has that shape.
template <typename ErrorT, typename Derived>
void require_shape(const Eigen::DenseBase<Derived>& M, Eigen::Index rows, Eigen::Index cols, std::string_view context,
                   std::string_view name, std::string_view item) {
  if (M.rows() == rows && M.cols() == cols) return;
  std::ostringstream os;
  os << context << ": " << name << " is " << M.rows() << "x" << M.cols() << ", expected " << rows << "x" << cols << " ("
     << item << ")";
  throw ErrorT(os.str());
}

}  // namespace andi
