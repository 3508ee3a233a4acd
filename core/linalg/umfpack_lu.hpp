// Sparse LU with SuiteSparse UMFPACK (multifrontal: dense frontal matrices factored by the BLAS),
// with the interface of KluLu. The symbolic analysis is kept while successive matrices have the
// same pattern; every factorization is a numeric one with fresh pivoting (UMFPACK has no
// refactorization that keeps the pivot order). Solves skip UMFPACK's iterative refinement: the
// Newton iterations and the Krylov solver that call this already correct their own residuals,
// and the refinement costs 5–6× the solve (docs/performance.md).
#pragma once

#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "core/linalg/stored_pattern.hpp"

namespace spinflate::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class UmfpackLu {
 public:
  UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;
  ~UmfpackLu();

  /// The contract of KluLu::factor (core/linalg/klu_lu.hpp).
  bool factor(const SparseMatrix& A, std::string& why, double min_rcond = 1e3 * 2.220446049250313e-16);
  void solve_in_place(Eigen::VectorXd& b) const;
  double rcond() const { return rcond_; }
  int analyses() const { return analyses_; }
  /// Numeric factorizations that reused the symbolic analysis (UMFPACK keeps no pivot order).
  int refactorizations() const { return refactorizations_; }

 private:
  void release_numeric();
  void release();
  bool same_pattern(const SparseMatrix& A) const;

  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  std::vector<double> control_;
  StoredPattern pattern_;  // of the analysed matrix
  mutable std::vector<double> x_, work_;  // the solution and umfpack_di_wsolve's workspace
  mutable std::vector<int> iwork_;
  double rcond_ = 0.0;
  int analyses_ = 0;
  int refactorizations_ = 0;
};

}  // namespace spinflate::linalg
