#pragma once
// The project's error type: every failure that reaches a user names what went wrong and
// where. Subsystems throw andi::Error (or a type derived from it); the CLI prints what()
// and exits non-zero.
#include <stdexcept>
#include <string>

namespace andi {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace andi
