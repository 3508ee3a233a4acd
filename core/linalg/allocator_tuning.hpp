// Keeps the memory that the sparse factorizations free in the process, for the next one.
//
// UMFPACK (and KLU's full factorizations) allocate the numeric factor afresh at every Newton
// matrix: tens of MB at wrinkle-resolving meshes. glibc serves blocks that large by mmap and
// returns them at free, so every factorization page-faults its whole factor in again and the
// kernel zeroes it: at 60×24 a UMFPACK factorization took 256 ms that way against 94 ms from
// reused memory (docs/performance.md "Linear solvers with an optimized BLAS"). This tells glibc to
// take every block from the heap and not to trim it (mallopt M_MMAP_MAX = 0, M_TRIM_THRESHOLD at
// its maximum): the process keeps its peak memory until it exits.
//
// A process-wide setting, so the library never makes it by itself: the spinflate executables
// call it first thing, and library or Python users may (spinflate.keep_freed_memory()). Elsewhere
// than glibc it does nothing. The same is reached without code by
// GLIBC_TUNABLES=glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=4294967295.
#pragma once

namespace spinflate::linalg {

/// Returns false where the C library has no such setting (not glibc) or refused it.
bool keep_freed_memory();

}  // namespace spinflate::linalg
