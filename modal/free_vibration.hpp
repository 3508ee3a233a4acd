// Undamped free vibration K φ = ω² M φ of an unconstrained (or linearly supported) structure.
//
// Krylov: shift-invert Lanczos (Spectra SymGEigsShiftSolver) with one sparse Cholesky (LDLᵀ)
// factorization of K − σM. With σ < 0 and K ⪰ 0, ordering by |λ − σ| is ordering by λ, so the
// lowest modes come first and the six rigid-body modes of a free body (λ ≈ 0) make K − σM no
// harder to factor. Dense: Eigen's generalized self-adjoint solver, a cross-check for small models.
// Rigid-body modes (|λ| below a tolerance relative to the model's stiffness/mass scale) are
// reported apart and are not counted among the numbered elastic modes.
//
// Nothing missed: a restarted Lanczos iteration can converge on one member of a close pair and
// never see the other (seen on an axisymmetric tube's degenerate ring modes). Sylvester's law of
// inertia counts the eigenvalues below τ without solving for them — the negative pivots of the
// LDLᵀ factorization of K − τM — so with τ just below the highest eigenvalue returned, the count
// must equal the number returned below τ. Where it is larger, the iteration is run again with twice
// the Lanczos vectors and another start vector (at most twice more); what is still missing is
// reported (FreeVibrationResult::missed).
#pragma once

#include "core/linalg/lu_backend.hpp"

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <optional>
#include <string>

namespace spinflate::modal {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Auto takes the supernodal Cholesky from this many coordinates (60×6 has 3 294: there the
/// simplicial one is as fast; docs/performance.md "Free-tube modal solve").
inline constexpr int kSupernodalMinCoordinates = 5000;

struct FreeVibrationOptions {
  int modes = 10;                 ///< elastic modes wanted
  int max_rigid_modes = 6;        ///< at most this many rigid-body modes expected (6 for a free body)
  enum class Solver { Krylov, Dense } solver = Solver::Krylov;
  std::optional<double> shift;    ///< σ in rad²/s²; nullopt: −1e-6 × (mean diag K / mean diag M)
  double rigid_tolerance = 1e-9;  ///< |λ| < tol × (mean diag K / mean diag M) counts as rigid
  int max_iterations = 1000;
  double tolerance = 1e-10;       ///< Lanczos convergence tolerance (relative)
  /// 9: the coordinates come 9 per node (a lone shell tube), and the factorization's ordering is
  /// computed on the node graph (core/linalg/node_amd_ordering.hpp; same fill, a fraction of the
  /// time); 1: scalar AMD, for any matrix.
  int coordinates_per_node = 1;
  /// The factorization of K − σM: Eigen's simplicial LDLᵀ, or CHOLMOD's supernodal LLᵀ (its
  /// dense blocks in the BLAS; core/linalg/supernodal_cholesky.hpp). Auto: supernodal where an
  /// optimized BLAS (OpenBLAS) is loaded, simplicial otherwise. A supernodal factorization that
  /// finds K − σM not positive definite (a shift above the lowest eigenvalue) falls back to LDLᵀ.
  linalg::CholeskyBackend factorization = linalg::CholeskyBackend::Auto;
  /// The eigenvalue count check (Krylov only; one more LDLᵀ factorization, of K − τM). Auto: below
  /// kSupernodalMinCoordinates, where it costs little next to the solve (60×6: 0.043 → 0.06 s; at
  /// 60×24 it would double the eigen stage, 0.35 → 0.68 s); On / Off: always, never.
  enum class CountCheck { Auto, On, Off } count_check = CountCheck::Auto;
};

/// The number of eigenvalues of K φ = λ M φ (K, M symmetric, M positive definite) below τ: the
/// negative pivots of the LDLᵀ factorization of K − τM (Sylvester's law of inertia). Throws
/// std::runtime_error if the factorization fails (τ an eigenvalue, to round-off).
int eigenvalues_below(const SparseMatrix& K, const SparseMatrix& M, double tau);

struct FreeVibrationResult {
  Eigen::VectorXd omega2;          ///< [modes] elastic eigenvalues ω² (rad²/s²), ascending
  Eigen::MatrixXd shapes;          ///< [coordinates, modes], M-orthonormal
  Eigen::VectorXd rigid_omega2;    ///< eigenvalues classified as rigid-body
  Eigen::MatrixXd rigid_shapes;    ///< [coordinates, rigid modes]
  double shift = 0.0;              ///< σ used (Krylov)
  double scale = 0.0;              ///< mean diag K / mean diag M
  int iterations = 0;              ///< Lanczos restarts (Krylov)
  int operator_applications = 0;   ///< solves with the factor (Krylov)
  std::string solver;              ///< "krylov" or "dense"
  /// Krylov: "simplicial LDLT" or "supernodal LLT (<BLAS>)", what factored K − σM.
  std::string factorization;
  /// The count check (Krylov): eigenvalues below τ by Sylvester's count and among those returned
  /// (−1: not checked), the iterations run again, and how many the last one still missed.
  int counted_below = -1, returned_below = -1, retries = 0, missed = 0;
  double count_bound = 0.0;  ///< τ (rad²/s²)

  Eigen::VectorXd frequency_hz() const;        ///< √ω² / 2π (negative ω² gives −√|ω²|/2π)
  Eigen::VectorXd rigid_frequency_hz() const;
};

/// Throws std::runtime_error if the factorization or the Krylov iteration fails.
FreeVibrationResult free_vibration(const SparseMatrix& K, const SparseMatrix& M, const FreeVibrationOptions& options);

}  // namespace spinflate::modal
