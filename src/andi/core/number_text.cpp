#include "andi/core/number_text.hpp"

#include <sstream>

namespace andi {

std::string six_digits(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace andi
