// The choice of sparse factorizations, as a scenario's `solver:` section makes it
// (core/linalg/sparse_lu.hpp, modal/free_vibration.hpp; docs/performance.md "Linear solvers with
// an optimized BLAS").
#pragma once

namespace spinflate::linalg {

/// The sparse LU of statics, load paths, the reduced Newton matrix and the shifted quadratic.
enum class LuBackend { Auto, Klu, Umfpack };

/// The Cholesky of the free tube's K − σM.
enum class CholeskyBackend { Auto, Simplicial, Supernodal };

inline const char* lu_backend_name(LuBackend b) {
  return b == LuBackend::Klu ? "klu" : b == LuBackend::Umfpack ? "umfpack" : "auto";
}
inline const char* cholesky_backend_name(CholeskyBackend b) {
  return b == CholeskyBackend::Simplicial ? "simplicial" : b == CholeskyBackend::Supernodal ? "supernodal" : "auto";
}

}  // namespace spinflate::linalg
