// Supernodal and multifrontal sparse LU on the transient's Newton matrices (#11 item 2), beside
// bench_linear_solvers.cpp's KLU and UMFPACK: SuperLU 5 (serial, supernodal, left-looking) and
// MUMPS 5 (multifrontal; Debian's MPI build, run on MPI_COMM_SELF). SuperLU_MT is not packaged
// by Debian and Debian's SUNDIALS has no SUNLinSol for it; serial SuperLU is the same
// supernodal kernel on one thread, which is what a 2-core machine shared with other work gives.
//
// Per solver: the symbolic analysis once per pattern (a counter), then the numeric
// factorization ("what" 0), a refactorization with the pivot order kept (1: SuperLU's
// SamePattern_SameRowPerm; MUMPS has none beyond its analysis, so 1 is not run), and one solve
// (2). Matrices: index 3 whole ("mode" 0) and reduced (v eliminated, mode 10), index 2 whole.
// Counters: unknowns, nnz(L+U).
#include <benchmark/benchmark.h>
#include <dmumps_c.h>
#include <mpi.h>
#include <slu_ddefs.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/newton_matrix.hpp"

namespace {

using spinflate::bench::newton_matrix;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const spinflate::integrators::SparseMatrix& matrix_of(const benchmark::State& state) {
  const auto& nm = newton_matrix(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) == 3);
  return state.range(3) >= 10 ? nm.reduced : nm.A;
}

// Ordering COLAMD (SuperLU's default). Minimum degree on Aᵀ + A (MMD_AT_PLUS_A with
// SymmetricMode) was tried and filled 11× more at 60×6 (20.8 M against 1.9 M): the constraint
// block's zero diagonal defeats a diagonal pivot order.
void BM_SuperLu(benchmark::State& state) {
  const auto& M = matrix_of(state);
  const int what = static_cast<int>(state.range(4));
  const int n = static_cast<int>(M.rows()), nnz = static_cast<int>(M.nonZeros());
  // SuperLU may permute and scale its input; it gets its own copy.
  std::vector<double> a(M.valuePtr(), M.valuePtr() + nnz);
  std::vector<int> rows(M.innerIndexPtr(), M.innerIndexPtr() + nnz), cols(M.outerIndexPtr(), M.outerIndexPtr() + n + 1);
  SuperMatrix A, AC, L, U, B;
  dCreate_CompCol_Matrix(&A, n, n, nnz, a.data(), rows.data(), cols.data(), SLU_NC, SLU_D, SLU_GE);
  superlu_options_t options;
  set_default_options(&options);
  options.ColPerm = COLAMD;
  options.DiagPivotThresh = 0.1;  // threshold pivoting, preferring the diagonal (as KLU's 0.001 does)
  SuperLUStat_t stat;
  StatInit(&stat);
  std::vector<int> perm_c(n), perm_r(n), etree(n);
  const int panel_size = sp_ienv(1), relax = sp_ienv(2);
  GlobalLU_t glu;
  int info = 0;
  const auto t0 = Clock::now();
  get_perm_c(options.ColPerm, &A, perm_c.data());
  sp_preorder(&options, &A, perm_c.data(), etree.data(), &AC);
  state.counters["analyze_ms"] = 1e3 * seconds_since(t0);
  auto factor = [&](fact_t fact) {
    options.Fact = fact;
    dgstrf(&options, &AC, relax, panel_size, etree.data(), nullptr, 0, perm_c.data(), perm_r.data(), &L, &U, &glu,
           &stat, &info);
    if (info != 0) throw std::runtime_error("dgstrf failed: info " + std::to_string(info));
  };
  factor(DOFACT);
  std::vector<double> x(n);
  dCreate_Dense_Matrix(&B, n, 1, x.data(), n, SLU_DN, SLU_D, SLU_GE);
  for (auto _ : state) {
    if (what == 0) {
      Destroy_SuperNode_Matrix(&L);
      Destroy_CompCol_Matrix(&U);
      factor(DOFACT);
    } else if (what == 1) {
      factor(SamePattern_SameRowPerm);  // reuses L and U's storage and the row order
    } else {
      std::fill(x.begin(), x.end(), 1.0);
      dgstrs(NOTRANS, &L, &U, perm_c.data(), perm_r.data(), &B, &stat, &info);
    }
    benchmark::DoNotOptimize(x.data());
  }
  const auto* Ls = static_cast<SCformat*>(L.Store);
  const auto* Us = static_cast<NCformat*>(U.Store);
  state.counters["unknowns"] = n;
  state.counters["nnz_LU"] = static_cast<double>(Ls->nnz + Us->nnz);
  Destroy_SuperMatrix_Store(&B);
  Destroy_SuperNode_Matrix(&L);
  Destroy_CompCol_Matrix(&U);
  Destroy_CompCol_Permuted(&AC);
  Destroy_SuperMatrix_Store(&A);
  StatFree(&stat);
}

// ordering (ICNTL(7)) 0: AMD; 5: METIS.
void BM_Mumps(benchmark::State& state) {
  const auto& M = matrix_of(state);
  const int what = static_cast<int>(state.range(4));
  const int n = static_cast<int>(M.rows());
  std::vector<MUMPS_INT> irn, jcn;
  std::vector<double> a;
  for (int c = 0; c < M.outerSize(); ++c)
    for (spinflate::integrators::SparseMatrix::InnerIterator e(M, c); e; ++e) {
      irn.push_back(static_cast<MUMPS_INT>(e.row() + 1));  // MUMPS counts from 1
      jcn.push_back(static_cast<MUMPS_INT>(c + 1));
      a.push_back(e.value());
    }
  DMUMPS_STRUC_C id{};
  id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(MPI_COMM_SELF));
  id.par = 1;  // the host works
  id.sym = 0;  // unsymmetric
  id.job = -1;
  dmumps_c(&id);
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;  // no messages
  id.icntl[3] = 0;
  id.icntl[6] = state.range(3) % 10 == 5 ? 5 : 0;  // ICNTL(7): the ordering
  id.icntl[13] = 60;                               // ICNTL(14): working space estimate + 60 %
  id.n = n;
  id.nnz = static_cast<MUMPS_INT8>(a.size());
  id.irn = irn.data();
  id.jcn = jcn.data();
  id.a = a.data();
  auto call = [&](int job) {
    id.job = job;
    dmumps_c(&id);
    if (id.infog[0] < 0) throw std::runtime_error("MUMPS job " + std::to_string(job) + ": INFOG(1) = " + std::to_string(id.infog[0]));
  };
  const auto t0 = Clock::now();
  call(1);
  state.counters["analyze_ms"] = 1e3 * seconds_since(t0);
  call(2);
  std::vector<double> x(n);
  id.rhs = x.data();
  for (auto _ : state) {
    if (what == 0) {
      call(2);
    } else {
      std::fill(x.begin(), x.end(), 1.0);
      call(3);
    }
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["unknowns"] = n;
  // INFOG(29): entries in the factors (negative: millions).
  const double entries = id.infog[28] >= 0 ? id.infog[28] : -1e6 * id.infog[28];
  state.counters["nnz_LU"] = entries;
  id.job = -2;
  dmumps_c(&id);
}

void meshes(benchmark::internal::Benchmark* b, const std::vector<int>& modes, const std::vector<int>& whats) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int index : {3, 2})
      for (int mode : modes) {
        if (mode >= 10 && index == 2) continue;  // no reduced form at index 2
        for (int what : whats) b->Args({mesh.first, mesh.second, index, mode, what});
      }
  b->ArgNames({"axial", "circ", "index", "mode", "what"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_SuperLu)->Apply([](benchmark::internal::Benchmark* b) { meshes(b, {0, 10}, {0, 1, 2}); });
BENCHMARK(BM_Mumps)->Apply([](benchmark::internal::Benchmark* b) { meshes(b, {0, 5, 10, 15}, {0, 2}); });

}  // namespace

// MUMPS is Debian's MPI build: MPI is initialized around the benchmarks (one process).
int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
