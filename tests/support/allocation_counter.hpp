// Counts heap allocations made by the calling process while a probe is armed, by interposing
// malloc and friends over glibc's (its __libc_* entry points do the work). Eigen allocates
// through std::malloc, not operator new, so this is the level at which "no allocation per
// evaluation" can be checked. Include in exactly one translation unit of a test executable that
// is not built with a sanitizer (they interpose malloc themselves).
#pragma once

#include <atomic>
#include <cstddef>

namespace spinflate::testing {

inline std::atomic<bool> g_count_allocations{false};
inline std::atomic<long> g_allocations{0};

/// Allocations made (in any thread) between construction and count().
class AllocationProbe {
 public:
  AllocationProbe() {
    g_allocations = 0;
    g_count_allocations = true;
  }
  ~AllocationProbe() { g_count_allocations = false; }
  long count() const { return g_allocations.load(); }
};

}  // namespace spinflate::testing

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

inline void note_allocation() {
  if (spinflate::testing::g_count_allocations.load(std::memory_order_relaxed))
    spinflate::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  note_allocation();
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note_allocation();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note_allocation();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
}
