// Sparse LU with SuiteSparse KLU, for the KKT matrices of statics and the shifted quadratic of the
// eigensolver. The symbolic analysis (ordering, block triangular form) depends only on the
// pattern, so it is kept and reused while successive matrices have the same pattern: Newton
// iterations and sweep points then pay for the numeric factorization only — and, while the
// previous pivot order stays good, only for klu_refactor.
#pragma once

#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "core/linalg/stored_pattern.hpp"

namespace spinflate::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class KluLu {
 public:
  /// `btf`: KLU's block-triangular pre-ordering (KLU's default; the reduced Newton solver turns
  /// it off, where it only adds fill).
  explicit KluLu(bool btf = true);
  KluLu(const KluLu&) = delete;
  KluLu& operator=(const KluLu&) = delete;
  ~KluLu();

  /// Factors A (square). Returns false and says why (singular, numerically singular: rcond below
  /// `min_rcond`, or a KLU failure) instead of throwing; a later factor() may succeed.
  bool factor(const SparseMatrix& A, std::string& why, double min_rcond = 1e3 * 2.220446049250313e-16);
  /// b ← A⁻¹ b for the last successful factor(). Throws std::runtime_error if there is none.
  void solve_in_place(Eigen::VectorXd& b) const;
  /// KLU's reciprocal condition estimate of the last factorization (0 if it failed).
  double rcond() const { return rcond_; }
  /// Symbolic analyses done so far (1 while the pattern stays the same).
  int analyses() const { return analyses_; }
  /// Factorizations that reused the previous pivot order (klu_refactor).
  int refactorizations() const { return refactorizations_; }

 private:
  void release_numeric();
  void release();
  bool same_pattern(const SparseMatrix& A) const;

  // KLU's types are anonymous typedefs (no forward declaration): held opaque, in klu_lu.cpp.
  struct State;
  State* s_;
  StoredPattern pattern_;  // of the analysed matrix
  double rcond_ = 0.0;
  int analyses_ = 0;
  int refactorizations_ = 0;
};

}  // namespace spinflate::linalg
