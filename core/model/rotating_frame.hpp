// Constant matrices of the frame that spins about Z at Ω (seed Eqs. 19–25, docs/theory/rotating_frame_and_linearization.md §1).
//
// With q = A q_r, A = I ⊗ A0(Ωt), and a mass matrix M = m̂ ⊗ I3 in 3-vector order (true for the
// ANCF shell and for NCF bodies), AᵀMA = M and
//   C̃ = 2AᵀMȦ = 2Ω (m̂ ⊗ E) = 2Ω G     (gyroscopic, skew),      E = skew(e_z)
//   K̃c = AᵀMÄ = −Ω² (m̂ ⊗ P) = −Ω² Pc  (spin softening),          P = diag(1, 1, 0) = −E²
// for constant Ω. So the rotating-frame equations read
//   M q̈ + 2Ω G q̇ − Ω² Pc q + F(q) − Q(q) + Φ_qᵀλ = 0,
// and Ω² Pc q is the exact centrifugal generalized force.
#pragma once

#include <Eigen/Sparse>

namespace spinflate::model {

struct RotatingFrameMatrices {
  Eigen::SparseMatrix<double> G;   ///< m̂ ⊗ E, skew-symmetric
  Eigen::SparseMatrix<double> Pc;  ///< m̂ ⊗ P, symmetric positive semi-definite
};

/// G and Pc from M. Throws std::invalid_argument if M is not of the form m̂ ⊗ I3 (a coupling
/// between different Cartesian components, or unequal diagonal entries within a 3×3 block).
RotatingFrameMatrices rotating_frame_matrices(const Eigen::SparseMatrix<double>& M);

}  // namespace spinflate::model
