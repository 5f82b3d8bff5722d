// Runs a fuzz target once on each file named on the command line (dsn~fuzz-targets~1): the
// seed corpus and every input that once crashed, replayed by ctest in every build (the
// sanitizer build too), without libFuzzer.
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <string>

#include "andi/core/text_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string input = andi::read_text_file(argv[i]);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  }
  std::cout << "replayed " << argc - 1 << " inputs\n";
  return 0;
}
