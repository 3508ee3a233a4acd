// The sparse LU behind statics, load paths, the reduced Newton solver and the shift-invert
// eigensolver: KLU or UMFPACK, chosen by size and by the BLAS the process has loaded.
//
// KLU (no BLAS, AMD ordering, left-looking) refactors fastest where the matrix is small or the
// BLAS is Debian's reference one; UMFPACK (multifrontal, its frontal matrices in the BLAS) factors
// the shell's matrices 1.8–5× faster and solves 1.3–1.6× faster once an optimized BLAS (OpenBLAS)
// is loaded (docs/performance.md "Linear solvers with an optimized BLAS"). `Auto` takes UMFPACK
// where OpenBLAS (or another optimized BLAS) is loaded and the matrix has at least
// kUmfpackMinRows rows, KLU otherwise; the choice is made at the first factorization and kept.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>

#include "core/linalg/klu_lu.hpp"
#include "core/linalg/lu_backend.hpp"
#include "core/linalg/umfpack_lu.hpp"

namespace spinflate::linalg {

/// The backend Auto takes for an n × n matrix in this process.
LuBackend auto_lu_backend(Eigen::Index n);

class SparseLu {
 public:
  static constexpr Eigen::Index kUmfpackMinRows = 2000;

  /// `btf`: KLU's block-triangular pre-ordering (ignored by UMFPACK).
  explicit SparseLu(LuBackend backend = LuBackend::Auto, bool btf = true) : requested_(backend), btf_(btf) {}

  bool factor(const SparseMatrix& A, std::string& why, double min_rcond = 1e3 * 2.220446049250313e-16);
  void solve_in_place(Eigen::VectorXd& b) const;
  double rcond() const;
  int analyses() const;
  int refactorizations() const;
  /// The backend in use (Klu or Umfpack once a factorization was tried; the request before).
  LuBackend backend() const { return chosen_; }

 private:
  LuBackend requested_, chosen_ = LuBackend::Auto;
  bool btf_;
  std::unique_ptr<KluLu> klu_;
  std::unique_ptr<UmfpackLu> umfpack_;
};

}  // namespace spinflate::linalg
