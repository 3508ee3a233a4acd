// A SUNDIALS linear solver for Newton matrices whose first n rows are q̇ − v (index-3 DAEs of
// second-order systems, y = [q, v, λ̂]):
//
//   [c_j I   −I    0  ] [Δq]   [r1]
//   [A21     A22   A23] [Δv] = [r2]        A21 = K_T + …, A22 = c_j M + D + 2ΩG, A23 = sΦ_qᵀ
//   [A31     0     0  ] [Δλ]   [r3]        A31 = sΦ_q
//
// It eliminates Δv = c_j Δq − r1 (exact algebra, no approximation) and factors the reduced
// system of n + m unknowns
//
//   [A21 + c_j A22   A23] [Δq]   [r2 + A22 r1]
//   [A31             0  ] [Δλ] = [r3         ]
//
// with KLU: half the unknowns of the full Newton matrix, and at wrinkle-resolving meshes about
// half its factorization and solve time (docs/performance.md "Fine meshes"). The reduced
// pattern and the slot of every entry of A in it are built at the first setup; later setups
// only add values. A matrix of another structure (an entry in the first block row other than
// c_j I and −I, or in the last block row outside A31) is refused at the first setup.
#pragma once

#include <sundials/sundials_linearsolver.h>

#include "core/linalg/lu_backend.hpp"

namespace spinflate::integrators {

/// A new solver for Newton matrices of `size` unknowns whose first `n` rows are q̇ − v (see
/// above), factoring the reduced matrix with `backend`. Freed with SUNLinSolFree.
SUNLinearSolver make_reduced_newton_solver(int size, int n, SUNContext ctx,
                                           linalg::LuBackend backend = linalg::LuBackend::Auto);

}  // namespace spinflate::integrators
