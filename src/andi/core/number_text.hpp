#pragma once
// Numbers in messages and reports: 6 significant digits, as an ostream prints a double by
// default (like printf's %g), so that 0.1 reads "0.1" and 1e-09 reads "1e-09".
#include <string>

namespace andi {

std::string six_digits(double v);

}  // namespace andi
