// The counting allocator of counting_malloc.hpp: glibc lets a program define malloc and its
// relatives itself; these count each call and hand it to glibc's own allocator (__libc_malloc
// and the others, exported by glibc for this purpose), so free() stays glibc's and needs no
// replacement. realloc counts as an allocation, since it may move the block.
#include "support/counting_malloc.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* block, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
std::atomic<std::uint64_t> allocations{0};
void count_one() { allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

namespace andi::testing {
std::uint64_t heap_allocations() { return allocations.load(std::memory_order_relaxed); }
}  // namespace andi::testing

extern "C" {
void* malloc(std::size_t size) noexcept {
  count_one();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_one();
  return __libc_calloc(count, size);
}
void* realloc(void* block, std::size_t size) noexcept {
  count_one();
  return __libc_realloc(block, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** block, std::size_t alignment, std::size_t size) noexcept {
  count_one();
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  *block = __libc_memalign(alignment, size);
  return *block == nullptr && size != 0 ? ENOMEM : 0;
}
}
