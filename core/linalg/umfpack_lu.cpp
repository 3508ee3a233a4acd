#include "core/linalg/umfpack_lu.hpp"

#include "core/linalg/rcond_check.hpp"

#include <umfpack.h>

#include <algorithm>
#include <stdexcept>

#include "core/linalg/blas_info.hpp"

namespace spinflate::linalg {

UmfpackLu::UmfpackLu() : control_(UMFPACK_CONTROL) {
  umfpack_di_defaults(control_.data());
  control_[UMFPACK_IRSTEP] = 0;  // no iterative refinement (see the header)
  control_[UMFPACK_PRL] = 0;
}

UmfpackLu::~UmfpackLu() { release(); }

void UmfpackLu::release_numeric() {
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
  rcond_ = 0.0;
}

void UmfpackLu::release() {
  release_numeric();
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

bool UmfpackLu::same_pattern(const SparseMatrix& A) const { return symbolic_ && pattern_.matches(A); }

bool UmfpackLu::factor(const SparseMatrix& A, std::string& why, double min_rcond) {
  if (A.rows() != A.cols()) throw std::invalid_argument("UmfpackLu::factor: the matrix is not square");
  if (!A.isCompressed()) throw std::invalid_argument("UmfpackLu::factor: the matrix must be compressed");
  use_one_blas_thread();
  double info[UMFPACK_INFO];
  release_numeric();
  if (!same_pattern(A)) {
    release();
    pattern_.store(A);
    const int status = umfpack_di_symbolic(pattern_.n, pattern_.n, pattern_.outer.data(), pattern_.inner.data(),
                                           A.valuePtr(), &symbolic_, control_.data(), info);
    ++analyses_;
    if (status != UMFPACK_OK) {
      why = "umfpack_di_symbolic failed (status " + std::to_string(status) + ")";
      release();
      return false;
    }
  } else {
    ++refactorizations_;
  }
  int status = 0;
  {
    BlasCallGuard guard;
    status = umfpack_di_numeric(pattern_.outer.data(), pattern_.inner.data(), A.valuePtr(), symbolic_, &numeric_,
                                control_.data(), info);
  }
  if (status == UMFPACK_WARNING_singular_matrix) {
    why = "the matrix is singular (UMFPACK found a zero pivot)";
    release_numeric();
    return false;
  }
  if (status != UMFPACK_OK) {
    why = "umfpack_di_numeric failed (status " + std::to_string(status) + ")";
    release_numeric();
    return false;
  }
  const double rc = info[UMFPACK_RCOND];
  if (!rcond_acceptable(rc, min_rcond, "UMFPACK", why)) {
    release_numeric();
    rcond_ = rc;
    return false;
  }
  rcond_ = rc;
  return true;
}

void UmfpackLu::solve_in_place(Eigen::VectorXd& b) const {
  if (!numeric_) throw std::runtime_error("UmfpackLu::solve_in_place: no factorization");
  if (b.size() != pattern_.n) throw std::invalid_argument("UmfpackLu::solve_in_place: wrong right-hand side size");
  x_.resize(static_cast<size_t>(pattern_.n));
  work_.resize(static_cast<size_t>(pattern_.n));  // wsolve needs n doubles without refinement
  iwork_.resize(static_cast<size_t>(pattern_.n));
  double info[UMFPACK_INFO];
  int status = 0;
  {
    BlasCallGuard guard;
    status = umfpack_di_wsolve(UMFPACK_A, pattern_.outer.data(), pattern_.inner.data(), nullptr, x_.data(), b.data(), numeric_,
                               control_.data(), info, iwork_.data(), work_.data());
  }
  if (status != UMFPACK_OK && status != UMFPACK_WARNING_singular_matrix)
    throw std::runtime_error("UmfpackLu::solve_in_place: umfpack_di_wsolve failed (status " + std::to_string(status) + ")");
  std::copy(x_.begin(), x_.end(), b.data());
}

}  // namespace spinflate::linalg
