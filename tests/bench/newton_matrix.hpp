// The transient's own Newton matrix ∂F/∂y + c_j ∂F/∂ẏ for the linear-solver benchmarks
// (bench_linear_solvers.cpp, bench_sparse_direct.cpp): scenarios/spinup.yaml's structure at a
// given mesh, spinning at 10 rad/s, inflated to 2000 Pa, thrusting, c_j = 10 1/s as in the
// spin-up's steps of ~0.2 s; built once per (mesh, formulation) and kept.
#pragma once

#include "integrators/dae/ida_integrator.hpp"

namespace spinflate::bench {

struct NewtonMatrix {
  integrators::SparseMatrix A;
  Eigen::VectorXd b;
  /// Index 3 only: the same system with v eliminated through its row q̇ − v (block (0,1) = −I),
  /// [K + c_j(c_j M + D + 2ΩG), sΦ_qᵀ; sΦ_q, 0], n + m unknowns.
  integrators::SparseMatrix reduced;
};

/// The Newton matrix of the spin-up at `axial` × `circ` (index 3 or index 2, GGL).
const NewtonMatrix& newton_matrix(int axial, int circ, bool index3);

}  // namespace spinflate::bench
