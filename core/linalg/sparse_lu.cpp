#include "core/linalg/sparse_lu.hpp"

#include <stdexcept>

#include "core/linalg/blas_info.hpp"

namespace spinflate::linalg {

LuBackend auto_lu_backend(Eigen::Index n) {
  return n >= SparseLu::kUmfpackMinRows && !optimized_blas().empty() ? LuBackend::Umfpack : LuBackend::Klu;
}

bool SparseLu::factor(const SparseMatrix& A, std::string& why, double min_rcond) {
  if (chosen_ == LuBackend::Auto) {
    chosen_ = requested_ == LuBackend::Auto ? auto_lu_backend(A.rows()) : requested_;
    if (chosen_ == LuBackend::Klu)
      klu_ = std::make_unique<KluLu>(btf_);
    else
      umfpack_ = std::make_unique<UmfpackLu>();
  }
  return klu_ ? klu_->factor(A, why, min_rcond) : umfpack_->factor(A, why, min_rcond);
}

void SparseLu::solve_in_place(Eigen::VectorXd& b) const {
  if (klu_) return klu_->solve_in_place(b);
  if (umfpack_) return umfpack_->solve_in_place(b);
  throw std::runtime_error("SparseLu::solve_in_place: no factorization");
}

double SparseLu::rcond() const { return klu_ ? klu_->rcond() : umfpack_ ? umfpack_->rcond() : 0.0; }
int SparseLu::analyses() const { return klu_ ? klu_->analyses() : umfpack_ ? umfpack_->analyses() : 0; }
int SparseLu::refactorizations() const {
  return klu_ ? klu_->refactorizations() : umfpack_ ? umfpack_->refactorizations() : 0;
}

}  // namespace spinflate::linalg
