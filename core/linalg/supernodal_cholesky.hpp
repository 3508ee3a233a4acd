// Sparse Cholesky LLᵀ of a symmetric positive definite matrix with CHOLMOD's supernodal
// factorization, on a fill-reducing ordering given by the caller. The supernodes' dense blocks are
// factored by the BLAS the process loads: Debian's reference BLAS makes this no faster than a
// simplicial LDLᵀ, OpenBLAS makes it 1.6–1.8× faster to factor and 2–3× faster to solve on the
// free tube's shifted pencil (docs/performance.md "Free-tube modal solve").
//
// BLAS calls go through linalg::BlasCallGuard (core/linalg/blas_info.hpp).
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace spinflate::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SupernodalCholesky {
 public:
  SupernodalCholesky();
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;
  ~SupernodalCholesky();

  /// Factors A (full symmetric pattern or its lower triangle; only the lower triangle is read)
  /// with the fill-reducing permutation `perm` (perm[k] = the row of A pivoted k-th; empty:
  /// CHOLMOD's AMD). Returns false and says why when A is not positive definite or CHOLMOD fails.
  bool factor(const SparseMatrix& A, const std::vector<int>& perm, std::string& why);
  /// x = A⁻¹ b for the last successful factor().
  void solve(const double* b, double* x) const;
  Eigen::Index rows() const { return n_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Index n_ = 0;
};

}  // namespace spinflate::linalg
