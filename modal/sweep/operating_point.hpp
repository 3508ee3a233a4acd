// One operating point of the spinning, inflated structure: relative equilibrium at (Ω, P), the
// linearization about it and its eigenvalues (seed Eqs. 26–34; docs/theory/rotating_frame_and_linearization.md §2–5):
//   M δq̈ + 2ΩG δq̇ + K δq + Φ_qᵀ δλ = 0,  Φ_q δq = 0,
//   K = F_q − Q_q − Ω²Pc + Σλ∇²Φ  (Linearization::Correct)  or without Σλ∇²Φ (Linearization::Seed).
#pragma once

#include <string>

#include "core/model/system_model.hpp"
#include "integrators/static_equilibrium.hpp"
#include "modal/constrained/constrained_eigen.hpp"

namespace spinflate::modal {

struct OperatingPointOptions {
  model::Linearization linearization = model::Linearization::Correct;
  integrators::StaticOptions statics;  ///< tolerances; spin/pressure/start are set by the caller
  ConstrainedEigenOptions eigen;       ///< modes, solver, shift
};

struct OperatingPoint {
  model::LoadState load;
  integrators::StaticResult equilibrium;
  ConstrainedProblem problem;  ///< the linearization (empty when the equilibrium failed)
  ConstrainedEigenResult eigen;
  bool ok = false;             ///< equilibrium converged and the eigensolve succeeded
  double statics_seconds = 0.0, eigen_seconds = 0.0;  ///< wall time of the two stages
  std::string message;         ///< why not, when !ok
};

/// Linearization about a converged equilibrium (q, λ) at `load`.
ConstrainedProblem linearize(const model::SystemModel& system, const Eigen::VectorXd& q, const Eigen::VectorXd& lambda,
                             const model::LoadState& load, model::Linearization linearization);

/// Equilibrium (warm-started from `warm` when given: its q, λ and load), linearization, eigen.
/// Never throws for a physical failure (no equilibrium, singular P(α)): returns ok = false with the
/// reason; throws std::invalid_argument for inconsistent options.
OperatingPoint analyse_operating_point(const model::SystemModel& system, const model::LoadState& load,
                                       const OperatingPointOptions& options, const OperatingPoint* warm = nullptr);
/// The same with a solver kept between points (its setup and KLU analysis are reused).
OperatingPoint analyse_operating_point(const integrators::StaticSolver& solver, const model::LoadState& load,
                                       const OperatingPointOptions& options, const OperatingPoint* warm = nullptr);

}  // namespace spinflate::modal
