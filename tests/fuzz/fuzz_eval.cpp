// Fuzz target of the JSON input of `andi eval` (dsn~fuzz-targets~1): the first line of the bytes
// names the registry item, the rest is its input, as `andi eval <item> --input FILE` reads it. Any
// bytes either evaluate to a JSON object of the item's outputs or raise EvalInputError; nothing
// else (no other exception, no crash, no sanitizer finding). The seed corpus holds the first two
// conformance vectors of every item (golden/vectors), so the fuzzer starts from valid inputs of
// each and mutates sizes, numbers and structure.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "andi/oracle/eval_registry.hpp"

// [impl->dsn~fuzz-targets~1]
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto newline = text.find('\n');
  if (newline == std::string::npos) return 0;  // no item line
  std::string output;
  try {
    output = andi::oracle::evaluate_json(text.substr(0, newline), text.substr(newline + 1));
  } catch (const andi::oracle::EvalInputError&) {
    return 0;  // the documented rejection
  }
  // What comes back is a JSON object (the outputs, checked finite by the registry).
  if (!nlohmann::json::parse(output).is_object()) std::abort();
  return 0;
}
