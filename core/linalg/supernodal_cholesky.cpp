#include "core/linalg/supernodal_cholesky.hpp"

#include "core/linalg/blas_info.hpp"

#include <cholmod.h>

#include <algorithm>
#include <stdexcept>

namespace spinflate::linalg {

struct SupernodalCholesky::Impl {
  cholmod_common cc{};
  cholmod_factor* L = nullptr;
  SparseMatrix lower;
  // cholmod_solve2's solution and workspaces, kept between solves (no allocation per solve).
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
  Impl() {
    cholmod_start(&cc);
    cc.supernodal = CHOLMOD_SUPERNODAL;
    cc.quick_return_if_not_posdef = 1;
    cc.print = 0;
  }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &cc);
    cholmod_free_dense(&X, &cc);
    cholmod_free_dense(&Y, &cc);
    cholmod_free_dense(&E, &cc);
    cholmod_finish(&cc);
  }
  cholmod_sparse view() {
    cholmod_sparse A{};
    A.nrow = A.ncol = static_cast<size_t>(lower.rows());
    A.nzmax = static_cast<size_t>(lower.nonZeros());
    A.p = lower.outerIndexPtr();
    A.i = lower.innerIndexPtr();
    A.x = lower.valuePtr();
    A.stype = -1;  // symmetric, lower triangle stored
    A.itype = CHOLMOD_INT;
    A.xtype = CHOLMOD_REAL;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 1;
    A.packed = 1;
    return A;
  }
};

SupernodalCholesky::SupernodalCholesky() : impl_(std::make_unique<Impl>()) {}
SupernodalCholesky::~SupernodalCholesky() = default;

bool SupernodalCholesky::factor(const SparseMatrix& A, const std::vector<int>& perm, std::string& why) {
  if (A.rows() != A.cols()) throw std::invalid_argument("SupernodalCholesky: matrix is not square");
  if (!perm.empty() && static_cast<Eigen::Index>(perm.size()) != A.rows())
    throw std::invalid_argument("SupernodalCholesky: permutation size mismatch");
  Impl& m = *impl_;
  if (m.L) cholmod_free_factor(&m.L, &m.cc);
  m.lower = A.triangularView<Eigen::Lower>();
  m.lower.makeCompressed();
  n_ = A.rows();
  cholmod_sparse a = m.view();
  m.cc.nmethods = 1;
  m.cc.method[0].ordering = perm.empty() ? CHOLMOD_AMD : CHOLMOD_GIVEN;
  m.L = perm.empty() ? cholmod_analyze(&a, &m.cc)
                     : cholmod_analyze_p(&a, const_cast<int*>(perm.data()), nullptr, 0, &m.cc);
  if (!m.L) {
    why = "CHOLMOD analysis failed (status " + std::to_string(m.cc.status) + ")";
    return false;
  }
  use_one_blas_thread();
  {
    BlasCallGuard guard;
    cholmod_factorize(&a, m.L, &m.cc);
  }
  if (m.cc.status == CHOLMOD_NOT_POSDEF || m.L->minor < m.L->n) {
    why = "not positive definite (pivot " + std::to_string(m.L->minor) + " of " + std::to_string(m.L->n) + ")";
    cholmod_free_factor(&m.L, &m.cc);
    return false;
  }
  if (m.cc.status != CHOLMOD_OK) {
    why = "CHOLMOD factorization failed (status " + std::to_string(m.cc.status) + ")";
    cholmod_free_factor(&m.L, &m.cc);
    return false;
  }
  return true;
}

void SupernodalCholesky::solve(const double* b, double* x) const {
  Impl& m = *impl_;
  if (!m.L) throw std::runtime_error("SupernodalCholesky::solve without a factorization");
  cholmod_dense B{};
  B.nrow = B.d = static_cast<size_t>(n_);
  B.ncol = 1;
  B.nzmax = B.nrow;
  B.x = const_cast<double*>(b);
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  int ok = 0;
  {
    BlasCallGuard guard;
    ok = cholmod_solve2(CHOLMOD_A, m.L, &B, nullptr, &m.X, nullptr, &m.Y, &m.E, &m.cc);
  }
  if (!ok || !m.X) throw std::runtime_error("SupernodalCholesky::solve: CHOLMOD solve failed");
  const double* xs = static_cast<const double*>(m.X->x);
  std::copy(xs, xs + n_, x);
}

}  // namespace spinflate::linalg
