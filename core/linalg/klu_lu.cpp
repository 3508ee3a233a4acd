#include "core/linalg/klu_lu.hpp"

#include "core/linalg/rcond_check.hpp"

#include <klu.h>

#include <algorithm>
#include <stdexcept>

namespace spinflate::linalg {

struct KluLu::State {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
};

KluLu::KluLu(bool btf) : s_(new State) {
  klu_defaults(&s_->common);
  s_->common.btf = btf ? 1 : 0;
}

KluLu::~KluLu() {
  release();
  delete s_;
}

void KluLu::release_numeric() {
  if (s_->numeric) klu_free_numeric(&s_->numeric, &s_->common);
  s_->numeric = nullptr;
  rcond_ = 0.0;
}

void KluLu::release() {
  release_numeric();
  if (s_->symbolic) klu_free_symbolic(&s_->symbolic, &s_->common);
  s_->symbolic = nullptr;
}

bool KluLu::same_pattern(const SparseMatrix& A) const { return s_->symbolic && pattern_.matches(A); }

bool KluLu::factor(const SparseMatrix& A, std::string& why, double min_rcond) {
  if (A.rows() != A.cols()) throw std::invalid_argument("KluLu::factor: the matrix is not square");
  if (!A.isCompressed()) throw std::invalid_argument("KluLu::factor: the matrix must be compressed");
  klu_common& c = s_->common;
  // Same pattern as the last successful factorization: klu_refactor keeps its pivot order and only
  // redoes the arithmetic (several times faster). If that order has gone bad for the new values
  // (a tiny pivot, a poor condition estimate) the full factorization below pivots afresh.
  if (s_->numeric && same_pattern(A)) {
    if (klu_refactor(pattern_.outer.data(), pattern_.inner.data(), const_cast<double*>(A.valuePtr()), s_->symbolic,
                     s_->numeric, &c) &&
        c.status == KLU_OK && klu_rcond(s_->symbolic, s_->numeric, &c) && c.rcond > min_rcond) {
      rcond_ = c.rcond;
      ++refactorizations_;
      return true;
    }
  }
  release_numeric();
  if (!same_pattern(A)) {
    release();
    pattern_.store(A);
    s_->symbolic = klu_analyze(pattern_.n, pattern_.outer.data(), pattern_.inner.data(), &c);
    ++analyses_;
    if (!s_->symbolic) {
      why = "klu_analyze failed (status " + std::to_string(c.status) + ")";
      return false;
    }
  }
  s_->numeric =
      klu_factor(pattern_.outer.data(), pattern_.inner.data(), const_cast<double*>(A.valuePtr()), s_->symbolic, &c);
  if (!s_->numeric || c.status != KLU_OK) {
    why = c.status == KLU_SINGULAR ? "the matrix is singular (KLU found a zero pivot)"
                                   : "klu_factor failed (status " + std::to_string(c.status) + ")";
    release_numeric();
    return false;
  }
  if (!klu_rcond(s_->symbolic, s_->numeric, &c)) {
    why = "klu_rcond failed (status " + std::to_string(c.status) + ")";
    release_numeric();
    return false;
  }
  const double rc = c.rcond;
  if (!rcond_acceptable(rc, min_rcond, "KLU", why)) {
    release_numeric();
    rcond_ = rc;
    return false;
  }
  rcond_ = rc;
  return true;
}

void KluLu::solve_in_place(Eigen::VectorXd& b) const {
  if (!s_->numeric) throw std::runtime_error("KluLu::solve_in_place: no factorization");
  if (b.size() != pattern_.n) throw std::invalid_argument("KluLu::solve_in_place: wrong right-hand side size");
  if (!klu_solve(s_->symbolic, s_->numeric, pattern_.n, 1, b.data(), &s_->common))
    throw std::runtime_error("KluLu::solve_in_place: klu_solve failed (status " + std::to_string(s_->common.status) + ")");
}

}  // namespace spinflate::linalg
