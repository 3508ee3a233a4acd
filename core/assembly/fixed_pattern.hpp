// A sparse matrix assembled from blocks into a pattern fixed once, with the value slots of each
// block cached: the one assembly mechanism of every system-wide matrix (the statics KKT, the DAE
// Newton matrix of both formulations, the consistent-initialization KKT, the global tangent).
// Below it, the shell's element matrices go into the tube block through BlockPattern's slots
// (block_pattern.hpp); above it, nothing rebuilds a pattern per evaluation.
//
// The first assembly records triplets and fixes the pattern: the caller makes that pass with
// generic non-zero loads, so the pattern is the union over all values (a sparse factorization then
// reuses its symbolic analysis for the whole run). Later assemblies zero the values and add into
// them; an entry outside the pattern is a logic error, never a silent drop.
#pragma once

#include <Eigen/Sparse>
#include <vector>

namespace spinflate::assembly {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplets = std::vector<Eigen::Triplet<double>>;

class FixedPatternAssembler {
 public:
  /// Where a block's non-zeros land in the value array, for the block's own pattern (rebuilt only
  /// when that pattern changes). Owned by the caller: one per block position.
  struct BlockSlots {
    std::vector<int> outer, inner, slot;
  };

  FixedPatternAssembler() = default;
  FixedPatternAssembler(int rows, int cols) : rows_(rows), cols_(cols) {}

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool has_pattern() const { return fixed_; }
  /// The fixed pattern (values zero); empty before the first assembly.
  const SparseMatrix& pattern() const { return pattern_; }

  /// Starts an assembly into A: records triplets (no pattern yet) or gives A the pattern with
  /// zero values.
  void begin(SparseMatrix& A);
  /// scale · B (or its transpose) at block position (r0, c0).
  void add(const SparseMatrix& B, int r0, int c0, double scale, bool transpose, BlockSlots& slots);
  /// Small blocks given as triplets, shifted by (r0, c0): looked up entry by entry.
  void add(const Triplets& t, int r0, int c0);
  void add(int row, int col, double value);
  /// value · I (n × n) at (r0, c0).
  void add_identity(int r0, int c0, int n, double value);
  /// Ends the assembly. Recording: A is built from the triplets and its pattern is fixed.
  void end(SparseMatrix& A);

 private:
  int slot(int row, int col) const;
  static bool same_pattern(const SparseMatrix& B, const BlockSlots& s);

  int rows_ = 0, cols_ = 0;
  bool fixed_ = false, recording_ = false;
  SparseMatrix pattern_;
  double* values_ = nullptr;
  Triplets recorded_;
};

}  // namespace spinflate::assembly
