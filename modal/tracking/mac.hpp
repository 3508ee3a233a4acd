// Modal Assurance Criterion between two sets of (complex) mode shapes (docs/theory/tracking_and_critical_points.md §1; Allemang &
// Brown, 1st IMAC, 1982):
//
//   MAC(i, j) = |a_iᴴ M b_j|² / ((a_iᴴ M a_i)(b_jᴴ M b_j)),
//
// with M the mass matrix (mass-weighted MAC, balanced between ANCF positions and gradients) or
// the identity. It is invariant to scaling either vector by any complex number, so eigenvector
// normalization and phase do not matter; for M positive semi-definite, Cauchy–Schwarz in the M
// inner product gives 0 ≤ MAC ≤ 1, with 1 iff the shapes are parallel and 0 iff M-orthogonal.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>

namespace spinflate::modal {

/// a: [n, p], b: [n, q] shapes in columns (the coordinate part q only: no multipliers, no r·v
/// copy). M: [n, n] symmetric positive semi-definite, or nullptr for the identity.
/// Returns [p, q]. A column with zero (M-)norm has MAC 0 with everything, never NaN.
/// Throws std::invalid_argument when the sizes disagree.
Eigen::MatrixXd mac_matrix(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b,
                           const Eigen::SparseMatrix<double>* M);

}  // namespace spinflate::modal
