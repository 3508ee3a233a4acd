#include "core/assembly/block_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace spinflate::assembly {

BlockPattern::BlockPattern(int n_vectors, int vectors_per_element, const std::vector<int>& connectivity)
    : n_vectors_(n_vectors), vpe_(vectors_per_element), element_vectors_(connectivity) {
  if (vpe_ <= 0 || element_vectors_.size() % static_cast<size_t>(vpe_) != 0)
    throw std::invalid_argument("BlockPattern: connectivity length is not a multiple of vectors_per_element");
  n_elements_ = static_cast<int>(element_vectors_.size() / static_cast<size_t>(vpe_));
  for (int v : element_vectors_)
    if (v < 0 || v >= n_vectors_) throw std::invalid_argument("BlockPattern: 3-vector index out of range");

  // Block pattern: for each 3-vector column, the sorted 3-vector rows it couples to.
  std::vector<std::vector<int>> rows_of(static_cast<size_t>(n_vectors_));
  for (int e = 0; e < n_elements_; ++e) {
    const int* ev = element_vectors(e);
    for (int k = 0; k < vpe_; ++k)
      for (int j = 0; j < vpe_; ++j) rows_of[static_cast<size_t>(ev[k])].push_back(ev[j]);
  }
  for (auto& r : rows_of) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  // Scalar CSC: column 3K+l holds rows 3J+i for J in rows_of[K], i = 0..2.
  outer_.assign(static_cast<size_t>(3 * n_vectors_ + 1), 0);
  for (int K = 0; K < n_vectors_; ++K)
    for (int l = 0; l < 3; ++l)
      outer_[static_cast<size_t>(3 * K + l + 1)] = outer_[static_cast<size_t>(3 * K + l)] +
                                                   3 * static_cast<int>(rows_of[static_cast<size_t>(K)].size());
  inner_.resize(static_cast<size_t>(outer_.back()));
  for (int K = 0; K < n_vectors_; ++K)
    for (int l = 0; l < 3; ++l) {
      int p = outer_[static_cast<size_t>(3 * K + l)];
      for (int J : rows_of[static_cast<size_t>(K)])
        for (int i = 0; i < 3; ++i) inner_[static_cast<size_t>(p++)] = 3 * J + i;
    }

  const int d = 3 * vpe_;
  slots_.resize(static_cast<size_t>(n_elements_) * d * d);
  for (int e = 0; e < n_elements_; ++e) {
    const int* ev = element_vectors(e);
    for (int k = 0; k < vpe_; ++k) {
      const auto& rows = rows_of[static_cast<size_t>(ev[k])];
      for (int j = 0; j < vpe_; ++j) {
        const int pos = static_cast<int>(std::lower_bound(rows.begin(), rows.end(), ev[j]) - rows.begin());
        for (int l = 0; l < 3; ++l)
          for (int i = 0; i < 3; ++i)
            slots_[(static_cast<size_t>(e) * d + 3 * k + l) * d + 3 * j + i] =
                outer_[static_cast<size_t>(3 * ev[k] + l)] + 3 * pos + i;
      }
    }
  }

  // Greedy colouring on shared 3-vectors.
  std::vector<std::vector<int>> colours_of_vector(static_cast<size_t>(n_vectors_));
  for (int e = 0; e < n_elements_; ++e) {
    const int* ev = element_vectors(e);
    int c = 0;
    for (;; ++c) {
      bool clash = false;
      for (int j = 0; j < vpe_ && !clash; ++j) {
        const auto& used = colours_of_vector[static_cast<size_t>(ev[j])];
        clash = std::find(used.begin(), used.end(), c) != used.end();
      }
      if (!clash) break;
    }
    if (static_cast<size_t>(c) >= colours_.size()) colours_.resize(static_cast<size_t>(c) + 1);
    colours_[static_cast<size_t>(c)].push_back(e);
    for (int j = 0; j < vpe_; ++j) colours_of_vector[static_cast<size_t>(ev[j])].push_back(c);
  }
}

SparseMatrix BlockPattern::make_matrix() const {
  const int n = size();
  const int nnz = outer_.back();
  SparseMatrix A(n, n);
  A.resizeNonZeros(nnz);
  std::copy(outer_.begin(), outer_.end(), A.outerIndexPtr());
  std::copy(inner_.begin(), inner_.end(), A.innerIndexPtr());
  std::fill(A.valuePtr(), A.valuePtr() + nnz, 0.0);
  return A;
}

void BlockPattern::scatter(int e, const double* element_matrix, SparseMatrix& A) const {
  const int d = 3 * vpe_;
  const int* s = &slots_[static_cast<size_t>(e) * d * d];
  double* values = A.valuePtr();
  for (int idx = 0; idx < d * d; ++idx) values[s[idx]] += element_matrix[idx];
}

}  // namespace spinflate::assembly
