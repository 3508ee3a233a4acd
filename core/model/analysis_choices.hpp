// The choices a scenario makes for its solvers, defined once at the bottom floor so that the
// scenario spec (core/scenario) and the solvers (integrators/, modal/) speak the same type and no
// layer translates between mirrored copies.
#pragma once

#include "core/linalg/lu_backend.hpp"

namespace spinflate::model {

/// Stiffness of the linearization (docs/theory/model_facts.md §4.2): Correct = K_T with Σλ∇²Φ
/// (docs/theory/rotating_frame_and_linearization.md §3); Seed = the seed's Eq. (28) as written,
/// without the constraint-Hessian term (to compare with its figures).
enum class Linearization { Correct, Seed };

/// The DAE the transient integrates (docs/theory/dae_formulations.md §1–2).
enum class DaeFormulation { Index3, Index2 };

/// The parameter a sweep varies.
enum class SweepParameter { Spin, Pressure };

/// The scenario's `solver:` section: which sparse factorizations the solvers use. Auto picks by
/// the matrix's size and by the BLAS the process has loaded (core/linalg/sparse_lu.hpp).
struct SolverChoices {
  linalg::LuBackend sparse_lu = linalg::LuBackend::Auto;
  linalg::CholeskyBackend cholesky = linalg::CholeskyBackend::Auto;
};

}  // namespace spinflate::model
