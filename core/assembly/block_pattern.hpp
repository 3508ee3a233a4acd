// Sparsity pattern of a matrix whose coordinates come in 3-vectors, built once from the
// element connectivity, with a slot map so that element blocks are added straight into the
// CSC value array (no triplets, no re-analysis: sparse factorizations can reuse their symbolic
// step when only the values change).
#pragma once

#include <Eigen/Sparse>
#include <vector>

namespace spinflate::assembly {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class BlockPattern {
 public:
  /// n_vectors: number of 3-vectors in the global coordinate list (size 3·n_vectors).
  /// element_vectors: for every element, the global 3-vector indices of its local 3-vectors
  /// (all elements the same length, vectors_per_element).
  BlockPattern(int n_vectors, int vectors_per_element, const std::vector<int>& connectivity);

  int size() const { return 3 * n_vectors_; }
  int n_elements() const { return n_elements_; }
  int nnz() const { return outer_.back(); }
  int vectors_per_element() const { return vpe_; }
  const int* element_vectors(int e) const { return &element_vectors_[static_cast<size_t>(e) * vpe_]; }

  /// A matrix with this pattern (full, both triangles) and all values zero.
  SparseMatrix make_matrix() const;

  /// CSC value slot of local entry (row, col) of element e, both in 0..3·vectors_per_element−1.
  int slot(int e, int row, int col) const {
    const int d = 3 * vpe_;
    return slots_[(static_cast<size_t>(e) * d + col) * d + row];
  }

  /// Adds a dense element matrix (column-major, 3·vpe × 3·vpe) into A's value array.
  void scatter(int e, const double* element_matrix, SparseMatrix& A) const;

  /// Greedy element colouring: elements of one colour share no 3-vector, so they can be
  /// scattered in parallel.
  const std::vector<std::vector<int>>& colours() const { return colours_; }

 private:
  int n_vectors_, vpe_, n_elements_;
  std::vector<int> element_vectors_;
  std::vector<int> outer_, inner_;  // CSC of the full scalar pattern
  std::vector<int> slots_;
  std::vector<std::vector<int>> colours_;
};

}  // namespace spinflate::assembly
