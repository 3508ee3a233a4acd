// The free tube's shift-invert operator (K − σM, symmetric positive definite for σ below the
// lowest eigenvalue): Eigen's simplicial LDLᵀ on the node-graph AMD ordering (what
// modal/free_vibration.cpp uses) against CHOLMOD's supernodal LLᵀ, whose dense kernels call
// the BLAS the process loads (Debian's reference BLAS, or OpenBLAS when its alternative is
// selected: `LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/openblas-serial`).
//   OMP_NUM_THREADS=1 bench_spinflate --benchmark_filter=BM_PencilCholesky
#include <benchmark/benchmark.h>
#include <cholmod.h>

#include <Eigen/SparseCholesky>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "core/linalg/node_amd_ordering.hpp"
#include "core/model/shell_model.hpp"

namespace {

namespace sh = spinflate::shell;
namespace ms = spinflate::mesh;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct Pencil {
  SparseMatrix A;  // K − σM, full symmetric pattern
  Eigen::VectorXd b;
};

Pencil pencil(int na, int nc) {
  ms::TubeGeometry g;
  g.length = 3.0;
  g.radius = 0.05;
  g.axial = na;
  g.circumferential = nc;
  const spinflate::model::ShellModel model(ms::mesh_tube(g), sh::ShellMaterial{2e8, 0.3, 1600, 1e-3}, 4);
  auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_mass(model, M);
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  const double scale = K.diagonal().cwiseAbs().mean() / M.diagonal().cwiseAbs().mean();
  Pencil p{K - (-1e-6 * scale) * M, Eigen::VectorXd::Ones(K.rows())};
  p.A.makeCompressed();
  return p;
}

// what: 0 numeric factorization, 1 solve.
void BM_PencilSimplicialLdlt(benchmark::State& state) {
  const Pencil p = pencil(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, spinflate::linalg::NodeAmdOrdering<int, 9>> ldlt;
  ldlt.analyzePattern(p.A);
  ldlt.factorize(p.A);
  Eigen::VectorXd x(p.b.size());
  for (auto _ : state) {
    if (state.range(2) == 0)
      ldlt.factorize(p.A);
    else
      x = ldlt.solve(p.b);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["coords"] = static_cast<double>(p.A.rows());
  state.counters["nnz_L"] = static_cast<double>(ldlt.matrixL().nestedExpression().nonZeros());
}

void BM_PencilCholmodSupernodal(benchmark::State& state) {
  const Pencil p = pencil(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  cholmod_common cc;
  cholmod_start(&cc);
  cc.supernodal = CHOLMOD_SUPERNODAL;
  cc.nmethods = 1;
  cc.method[0].ordering = CHOLMOD_AMD;
  const SparseMatrix lower = p.A.triangularView<Eigen::Lower>();
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<size_t>(lower.rows());
  A.nzmax = static_cast<size_t>(lower.nonZeros());
  A.p = const_cast<int*>(lower.outerIndexPtr());
  A.i = const_cast<int*>(lower.innerIndexPtr());
  A.x = const_cast<double*>(lower.valuePtr());
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  // ordering 0: CHOLMOD's AMD; 1: the node-graph AMD the simplicial solver uses.
  std::vector<int> perm;
  if (state.range(3) == 1) {
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P;
    spinflate::linalg::NodeAmdOrdering<int, 9>()(p.A, P);
    perm.assign(P.indices().data(), P.indices().data() + P.size());
    if (state.range(4) == 1) {
      std::vector<int> inv(perm.size());
      for (size_t k = 0; k < perm.size(); ++k) inv[static_cast<size_t>(perm[k])] = static_cast<int>(k);
      perm = inv;
    }
    cc.method[0].ordering = CHOLMOD_GIVEN;
  }
  const auto t0 = std::chrono::steady_clock::now();
  cholmod_factor* L = perm.empty() ? cholmod_analyze(&A, &cc) : cholmod_analyze_p(&A, perm.data(), nullptr, 0, &cc);
  state.counters["analyze_ms"] = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!L || !cholmod_factorize(&A, L, &cc) || cc.status != CHOLMOD_OK) throw std::runtime_error("cholmod failed");
  cholmod_dense b{};
  b.nrow = b.d = p.b.size();
  b.ncol = 1;
  b.nzmax = b.nrow;
  b.x = const_cast<double*>(p.b.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  for (auto _ : state) {
    if (state.range(2) == 0) {
      cholmod_factorize(&A, L, &cc);
    } else {
      cholmod_dense* x = cholmod_solve(CHOLMOD_A, L, &b, &cc);
      cholmod_free_dense(&x, &cc);
    }
    benchmark::DoNotOptimize(L);
  }
  state.counters["coords"] = static_cast<double>(p.A.rows());
  state.counters["nnz_L"] = cc.lnz;
  state.counters["gflop"] = cc.fl * 1e-9;
  cholmod_free_factor(&L, &cc);
  cholmod_finish(&cc);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int what : {0, 1}) b->Args({mesh.first, mesh.second, what});
  b->ArgNames({"axial", "circ", "what"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_PencilSimplicialLdlt)->Apply(sizes);
BENCHMARK(BM_PencilCholmodSupernodal)->Apply([](benchmark::internal::Benchmark* b) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int what : {0, 1})
      for (auto ord : {std::make_pair(0, 0), std::make_pair(1, 0), std::make_pair(1, 1)})
        b->Args({mesh.first, mesh.second, what, ord.first, ord.second});
  b->ArgNames({"axial", "circ", "what", "order", "inv"})->Unit(benchmark::kMillisecond);
});

}  // namespace
