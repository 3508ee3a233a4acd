// Which BLAS the process runs on, and how spinflate uses it. The supernodal and multifrontal
// factorizations (CHOLMOD, UMFPACK) spend their time in dense BLAS kernels: with Debian's
// reference BLAS they do not beat the simplicial ones (KLU, Eigen's LDLᵀ), with OpenBLAS they do
// (docs/performance.md "Linear solvers with an optimized BLAS"). spinflate parallelizes over
// sweep points and element loops, so BLAS calls run on one thread each: a BLAS team of its own
// on 2 cores only contends with them.
#pragma once

#include <mutex>
#include <optional>
#include <string>

namespace spinflate::linalg {

/// The optimized BLAS this process takes dgemm_ from ("OpenBLAS 0.3.21 …"), or "" for the
/// reference BLAS (found by symbol; nothing is linked for it).
std::string optimized_blas();

/// Once per process: where the BLAS is OpenBLAS built with threads and OPENBLAS_NUM_THREADS is
/// not set, one BLAS thread (openblas_set_num_threads(1)). Called before the first
/// factorization that uses the BLAS.
void use_one_blas_thread();

/// Holds a process-wide lock while it lives where the loaded BLAS is a single-threaded OpenBLAS
/// build: such builds are not safe for concurrent callers (sweep points factor in parallel). Other
/// BLAS builds are, and the guard does nothing.
class BlasCallGuard {
 public:
  BlasCallGuard();

 private:
  std::optional<std::lock_guard<std::mutex>> lock_;
};

}  // namespace spinflate::linalg
