// Eigenvalues of a linearised constrained (index-3), possibly gyroscopic and non-symmetric system
// (docs/theory/rotating_frame_and_linearization.md §3–5, seed Eq. 27–34 with the corrections of docs/theory/corrections_to_seed.md §2.7, §2.9, §2.10):
//
//   M δq̈ + C δq̇ + K δq + Φ_qᵀ δλ = 0,   Φ_q δq = 0,
//
// with δq = v e^{rt}, δλ = s λ̂ e^{rt}; in the seed's augmented form (Eq. 29)
//
//   (r² M̄ + r C̄ + K̄) V = 0,  M̄ = diag(M, 0), C̄ = diag(C, 0), K̄ = [[K, sΦ_qᵀ], [sΦ_q, 0]], V = [v; λ̂].
//
// s scales the constraint rows and the multipliers so that the KKT blocks have comparable size
// (Yang et al. 2012; docs/theory/rotating_frame_and_linearization.md §4.2); eigenvalues do not depend on s.
//
// Solvers (all return the same thing; the dense ones are references for small models):
//  * Krylov — the seed's frequency shift: shift-invert Arnoldi (Spectra GenEigsRealShiftSolver)
//    on the 2n+m first-companion pencil A x = r B x, x = [v; r v; λ̂],
//      A = [[0, I, 0], [−K, −C, −sΦ_qᵀ], [−sΦ_q, 0, 0]],  B = diag(I, M, 0),
//    with ν = 1/(r − α). (A − αB)⁻¹B is applied with ONE sparse LU (KLU) of the shifted quadratic
//    P(α) = α²M̄ + αC̄ + K̄ (size n+m; it is the seed's K̂):
//      [w_v; w_λ̂] = P(α)⁻¹ [−(M x_r + (C + αM) x_v); 0],   w_r = x_v + α w_v   (x = [x_v; x_r; ·]).
//    Eigenvalues at infinity (from the zero blocks of M̄) map to ν = 0 and are dropped.
//  * NullSpaceDense — δq = N z with Φ_q N = 0 (dense column-pivoted QR of Φ_qᵀ), then the reduced
//    QEP NᵀMN z̈ + NᵀCN ż + NᵀKN z = 0 by dense QZ on its first-companion pencil, or by the
//    symmetric-definite solver on (NᵀKN, NᵀMN) when C = 0 and K is symmetric.
//  * DenseQZ — real QZ (Eigen::GeneralizedEigenSolver) on the full 2n+m pencil above, balanced by
//    writing r v = ω_ref ṽ; exactly 2(n − m) eigenvalues are finite, the rest (|β| ≈ 0) are dropped.
//
// What comes back: one eigenvalue of each complex-conjugate pair (the one with Im r > 0); real
// roots (divergence ±β, overdamped modes) are their own conjugates and are all kept. Roots with
// |r| < zero_tolerance · ω_ref (rigid-body / free-rotation modes; each gives a double root r = 0)
// are reported apart in zero_r. The `modes` non-zero roots of smallest |r| are returned, sorted
// by |Im r| and then by |r|, so a divergence (Im r = 0, Re r > 0) appears first with its rate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <optional>
#include <string>

#include "core/linalg/lu_backend.hpp"

namespace spinflate::modal {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The linearised constrained system about an equilibrium. n coordinates, m constraints.
struct ConstrainedProblem {
  SparseMatrix M;      ///< [n, n] symmetric PSD; positive definite on null(Φ_q)
  SparseMatrix C;      ///< [n, n] gyroscopic / damping matrix; an empty (0 × 0) matrix means zero
  SparseMatrix K;      ///< [n, n] tangent stiffness K_T, including Σ λ_k ∇²Φ_k; may be non-symmetric
  SparseMatrix Phi_q;  ///< [m, n] constraint Jacobian, full row rank; an empty matrix means m = 0
};

struct ConstrainedEigenOptions {
  int modes = 10;  ///< non-zero roots wanted (one per conjugate pair; each real root counts as one)
  /// The sparse LU of P(α) (core/linalg/sparse_lu.hpp; the model's `solver.sparse_lu`).
  linalg::LuBackend sparse_lu = linalg::LuBackend::Auto;
  /// Real shift α (rad/s). nullopt: α = 1e-3 · ω_ref, ω_ref = √(mean|diag K| / mean|diag M|); this
  /// is the shift free_vibration uses (σ = −1e-6 ω_ref² in ω² terms). For undamped modes
  /// |r − α|² = α² + ω², so any real α returns the lowest frequencies first; a small α keeps
  /// them well separated in ν = 1/(r − α), while α ≠ 0 keeps P(α) regular with zero modes present.
  /// If the lowest frequencies are far below ω_ref, passing α ≈ 0.1–0.5 × the lowest expected ω
  /// speeds up the Arnoldi iteration.
  std::optional<double> shift_alpha;
  enum class Solver { Krylov, NullSpaceDense, DenseQZ } solver = Solver::Krylov;
  double zero_tolerance = 1e-6;  ///< |r| < zero_tolerance · ω_ref counts as a zero (rigid) root
  int max_zero_modes = 6;        ///< at most this many zero modes (2 roots each) are set apart
  std::optional<double> constraint_scale;  ///< s; nullopt: mean|diag K|
  double rank_tolerance = 1e-12;  ///< relative pivot threshold for rank(Φ_q) (dense paths)
  int max_iterations = 1000;      ///< Arnoldi restarts (Krylov)
  double tolerance = 1e-12;       ///< Arnoldi convergence tolerance, relative (Krylov)
};

struct ConstrainedEigenResult {
  Eigen::VectorXcd r;            ///< [modes] roots β + iω (Im ≥ 0), sorted by |Im r| then |r|
  Eigen::MatrixXcd shapes;       ///< [n, modes] coordinate part v, vᴴ M v = 1, phase: the largest mass-weighted real part (normalize_mode)
  Eigen::VectorXcd zero_r;       ///< one root per distinct zero (rigid) mode, by |r|
  Eigen::MatrixXcd zero_shapes;  ///< [n, zero roots], normalized as shapes
  double alpha = 0.0;            ///< shift α used (Krylov)
  double scale = 0.0;            ///< constraint scaling s
  double omega_ref = 0.0;        ///< √(mean|diag K| / mean|diag M|), the reference for zero roots
  int constraint_rank = 0;       ///< rank of Φ_q found by the dense paths (m for Krylov)
  int operator_applications = 0; ///< solves with the LU of P(α) (Krylov)
  int iterations = 0;            ///< Arnoldi restarts (Krylov)
  std::string solver;            ///< "krylov", "null-space-dense" or "dense-qz"

  /// |Im r| / 2π (Hz) for oscillatory roots. A real root (Im r = 0: divergence or an overdamped
  /// mode) has no frequency; it gives −|r| / 2π, the convention of FreeVibrationResult for
  /// ω² < 0, so it is never mistaken for a 0 Hz mode. Read Re r for the growth rate.
  Eigen::VectorXd frequency_hz() const;
};

/// Throws std::invalid_argument for inconsistent sizes or options, and std::runtime_error when
/// the LU of P(α) is singular (Φ_q rank deficient, or α a root), when DenseQZ finds Φ_q rank
/// deficient, or when an eigensolver fails. NullSpaceDense accepts a rank-deficient Φ_q (the
/// null space is still right) and reports the rank in constraint_rank.
ConstrainedEigenResult constrained_eigen(const ConstrainedProblem& problem, const ConstrainedEigenOptions& options);

}  // namespace spinflate::modal
