// The sparsity pattern a sparse LU's symbolic analysis was made for (KluLu, UmfpackLu): kept so
// that a later matrix with the same pattern reuses the analysis, and because both solvers read the
// pattern again at every numeric factorization and solve.
#pragma once

#include <Eigen/Sparse>
#include <algorithm>
#include <vector>

namespace spinflate::linalg {

struct StoredPattern {
  std::vector<int> outer, inner;  // CSC column starts and row indices
  int n = 0;

  /// A has exactly this pattern (A compressed, column-major).
  bool matches(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A) const {
    if (A.rows() != n || A.nonZeros() != static_cast<Eigen::Index>(inner.size())) return false;
    return std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
           std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
  }
  void store(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& A) {
    n = static_cast<int>(A.rows());
    outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + n + 1);
    inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }
};

}  // namespace spinflate::linalg
