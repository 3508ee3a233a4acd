#include "core/assembly/fixed_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace spinflate::assembly {

void FixedPatternAssembler::begin(SparseMatrix& A) {
  recording_ = !fixed_;
  if (recording_) {
    recorded_.clear();
    values_ = nullptr;
    return;
  }
  if (A.rows() != rows_ || A.cols() != cols_ || A.nonZeros() != pattern_.nonZeros()) A = pattern_;
  std::fill(A.valuePtr(), A.valuePtr() + A.nonZeros(), 0.0);
  values_ = A.valuePtr();
}

void FixedPatternAssembler::end(SparseMatrix& A) {
  if (!recording_) return;
  A.resize(rows_, cols_);
  A.setFromTriplets(recorded_.begin(), recorded_.end());
  A.makeCompressed();
  pattern_ = A;
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + pattern_.nonZeros(), 0.0);
  fixed_ = true;
  recording_ = false;
  recorded_.clear();
  recorded_.shrink_to_fit();
}

bool FixedPatternAssembler::same_pattern(const SparseMatrix& B, const BlockSlots& s) {
  return !s.outer.empty() && s.outer.size() == static_cast<size_t>(B.outerSize() + 1) &&
         s.inner.size() == static_cast<size_t>(B.nonZeros()) &&
         std::equal(s.outer.begin(), s.outer.end(), B.outerIndexPtr()) &&
         std::equal(s.inner.begin(), s.inner.end(), B.innerIndexPtr());
}

void FixedPatternAssembler::add(const SparseMatrix& B, int r0, int c0, double scale, bool transpose,
                                BlockSlots& s) {
  if (!B.isCompressed()) throw std::logic_error("FixedPatternAssembler: blocks must be compressed");
  const int* outer = B.outerIndexPtr();
  const int* inner = B.innerIndexPtr();
  const double* v = B.valuePtr();
  if (recording_) {
    for (int c = 0; c < B.outerSize(); ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k) {
        const int r = inner[k];
        if (transpose) recorded_.emplace_back(r0 + c, c0 + r, scale * v[k]);
        else recorded_.emplace_back(r0 + r, c0 + c, scale * v[k]);
      }
    return;
  }
  if (!same_pattern(B, s)) {
    s.outer.assign(outer, outer + B.outerSize() + 1);
    s.inner.assign(inner, inner + B.nonZeros());
    s.slot.resize(static_cast<size_t>(B.nonZeros()));
    for (int c = 0; c < B.outerSize(); ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k)
        s.slot[static_cast<size_t>(k)] = transpose ? slot(r0 + c, c0 + inner[k]) : slot(r0 + inner[k], c0 + c);
  }
  for (size_t k = 0; k < s.slot.size(); ++k) values_[s.slot[k]] += scale * v[k];
}

void FixedPatternAssembler::add(const Triplets& t, int r0, int c0) {
  for (const auto& e : t) add(r0 + e.row(), c0 + e.col(), e.value());
}

void FixedPatternAssembler::add(int row, int col, double value) {
  if (recording_) recorded_.emplace_back(row, col, value);
  else values_[slot(row, col)] += value;
}

void FixedPatternAssembler::add_identity(int r0, int c0, int n, double value) {
  for (int i = 0; i < n; ++i) add(r0 + i, c0 + i, value);
}

int FixedPatternAssembler::slot(int r, int c) const {
  if (c < 0 || c >= cols_ || r < 0 || r >= rows_)
    throw std::logic_error("FixedPatternAssembler: entry outside the matrix");
  const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c];
  const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c + 1];
  const int* it = std::lower_bound(begin, end, r);
  if (it == end || *it != r) throw std::logic_error("FixedPatternAssembler: entry outside the fixed pattern");
  return static_cast<int>(it - pattern_.innerIndexPtr());
}

}  // namespace spinflate::assembly
