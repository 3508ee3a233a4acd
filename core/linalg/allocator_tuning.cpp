#include "core/linalg/allocator_tuning.hpp"

#include <climits>  // first: it brings <features.h>, which defines __GLIBC__
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace spinflate::linalg {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  const bool no_mmap = mallopt(M_MMAP_MAX, 0) == 1;
  const bool no_trim = mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
  return no_mmap && no_trim;
#else
  return false;
#endif
}

}  // namespace spinflate::linalg
