#pragma once
// A count of the heap allocations the process makes (dsn~frame-no-heap~1). The counter lives in
// counting_malloc.cpp, which replaces malloc, calloc, realloc and the aligned allocators for the
// whole process (operator new and Eigen both allocate through them), so it is linked only into a
// test binary of its own (tests/sim/CMakeLists.txt), never into andi_tests.
#include <cstdint>

namespace andi::testing {

// The number of allocations made since the process started.
std::uint64_t heap_allocations();

// The allocations made between construction and count().
class HeapAllocationCount {
 public:
  HeapAllocationCount() : start_(heap_allocations()) {}
  std::uint64_t count() const { return heap_allocations() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace andi::testing
