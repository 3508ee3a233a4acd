// Sparse direct solvers side by side on the transient's own Newton matrix ∂F/∂y + c_j ∂F/∂ẏ
// (scenarios/spinup.yaml's structure, both formulations, c_j = 10 1/s as in the spin-up's steps of
// ~0.2 s), at meshes from 60×6 to 120×24 (#11 item 2): KLU with its default AMD ordering and BTF,
// with COLAMD, and without BTF; UMFPACK (multifrontal, BLAS-3 fronts). Symbolic analysis once per
// pattern (reported as a counter), then the numeric factorization (KLU: also klu_refactor, the
// pivot order kept), and one solve. Counters: unknowns, nnz(A), nnz(L+U).
#include <benchmark/benchmark.h>
#include <klu.h>
#include <umfpack.h>
#include <cholmod.h>

#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>

#include "bench/newton_matrix.hpp"

namespace {

namespace in = spinflate::integrators;
using Clock = std::chrono::steady_clock;
using spinflate::bench::newton_matrix;
using spinflate::bench::NewtonMatrix;

// KLU's user ordering (common.ordering = 3): METIS nested dissection of the pattern of A + Aᵀ,
// through CHOLMOD (Debian's CHOLMOD is built with METIS).
int metis_order(int n, int* Ap, int* Ai, int* Perm, klu_common*) {
  cholmod_common cc;
  cholmod_start(&cc);
  cholmod_sparse* A = cholmod_allocate_sparse(n, n, Ap[n], 1, 1, 0, CHOLMOD_PATTERN, &cc);
  std::copy(Ap, Ap + n + 1, static_cast<int*>(A->p));
  std::copy(Ai, Ai + Ap[n], static_cast<int*>(A->i));
  cholmod_sparse* At = cholmod_transpose(A, 0, &cc);
  cholmod_sparse* S = cholmod_add(A, At, nullptr, nullptr, 0, 1, &cc);
  S->stype = 1;
  const int ok = cholmod_metis(S, nullptr, 0, 1, Perm, &cc);
  cholmod_free_sparse(&S, &cc);
  cholmod_free_sparse(&At, &cc);
  cholmod_free_sparse(&A, &cc);
  cholmod_finish(&cc);
  return ok ? 1 : 0;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// mode 0: KLU defaults (AMD, BTF); 1: COLAMD; 2: AMD without BTF; 3: METIS without BTF.
void BM_Klu(benchmark::State& state) {
  const NewtonMatrix& nm = newton_matrix(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) == 3);
  const int mode = static_cast<int>(state.range(3)) % 10, what = static_cast<int>(state.range(4));
  // mode + 10: the reduced system (index 3).
  struct View {
    const in::SparseMatrix& A;
    const Eigen::VectorXd b;
  } m{state.range(3) >= 10 ? nm.reduced : nm.A, Eigen::VectorXd::Ones(state.range(3) >= 10 ? nm.reduced.rows() : nm.A.rows())};
  klu_common common;
  klu_defaults(&common);
  if (mode == 1) common.ordering = 1;
  if (mode >= 2) common.btf = 0;
  if (mode == 3) {
    common.ordering = 3;
    common.user_order = metis_order;
  }
  const int n = static_cast<int>(m.A.rows());
  auto* Ap = const_cast<int*>(m.A.outerIndexPtr());
  auto* Ai = const_cast<int*>(m.A.innerIndexPtr());
  auto* Ax = const_cast<double*>(m.A.valuePtr());
  const auto t0 = Clock::now();
  klu_symbolic* sym = klu_analyze(n, Ap, Ai, &common);
  state.counters["analyze_ms"] = 1e3 * seconds_since(t0);
  klu_numeric* num = klu_factor(Ap, Ai, Ax, sym, &common);
  if (num == nullptr) throw std::runtime_error("klu_factor failed");
  Eigen::VectorXd x = m.b;
  for (auto _ : state) {
    if (what == 0) {
      klu_free_numeric(&num, &common);
      num = klu_factor(Ap, Ai, Ax, sym, &common);
    } else if (what == 1) {
      klu_refactor(Ap, Ai, Ax, sym, num, &common);
    } else {
      x = m.b;
      klu_solve(sym, num, n, 1, x.data(), &common);
    }
    benchmark::DoNotOptimize(num);
  }
  state.counters["unknowns"] = n;
  state.counters["nnz_A"] = static_cast<double>(m.A.nonZeros());
  state.counters["nnz_LU"] = static_cast<double>(num->lnz + num->unz);
  klu_free_numeric(&num, &common);
  klu_free_symbolic(&sym, &common);
}

// what 0: numeric factorization; 2: solve. mode 0: UMFPACK's defaults (up to two steps of
// iterative refinement per solve); 1: no refinement; mode + 10: the reduced system (index 3).
void BM_Umfpack(benchmark::State& state) {
  const NewtonMatrix& nm = newton_matrix(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), state.range(2) == 3);
  const int what = static_cast<int>(state.range(4));
  struct View {
    const in::SparseMatrix& A;
    const Eigen::VectorXd b;
  } m{state.range(3) >= 10 ? nm.reduced : nm.A, Eigen::VectorXd::Ones(state.range(3) >= 10 ? nm.reduced.rows() : nm.A.rows())};
  const int n = static_cast<int>(m.A.rows());
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  if (state.range(3) % 10 == 1) control[UMFPACK_IRSTEP] = 0;
  void *sym = nullptr, *num = nullptr;
  const auto t0 = Clock::now();
  if (umfpack_di_symbolic(n, n, m.A.outerIndexPtr(), m.A.innerIndexPtr(), m.A.valuePtr(), &sym, control, info) != UMFPACK_OK)
    throw std::runtime_error("umfpack_di_symbolic failed");
  state.counters["analyze_ms"] = 1e3 * seconds_since(t0);
  if (umfpack_di_numeric(m.A.outerIndexPtr(), m.A.innerIndexPtr(), m.A.valuePtr(), sym, &num, control, info) != UMFPACK_OK)
    throw std::runtime_error("umfpack_di_numeric failed");
  state.counters["nnz_LU"] = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
  Eigen::VectorXd x(n);
  for (auto _ : state) {
    if (what == 0) {
      umfpack_di_free_numeric(&num);
      umfpack_di_numeric(m.A.outerIndexPtr(), m.A.innerIndexPtr(), m.A.valuePtr(), sym, &num, control, info);
    } else {
      umfpack_di_solve(UMFPACK_A, m.A.outerIndexPtr(), m.A.innerIndexPtr(), m.A.valuePtr(), x.data(), m.b.data(), num,
                       control, info);
    }
    benchmark::DoNotOptimize(num);
  }
  state.counters["unknowns"] = n;
  umfpack_di_free_numeric(&num);
  umfpack_di_free_symbolic(&sym);
}

void meshes(benchmark::internal::Benchmark* b, bool klu) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int index : {3, 2})
      for (int mode : klu ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{0, 1})
        for (int what : klu ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2})
          b->Args({mesh.first, mesh.second, index, mode, what});
  b->ArgNames({"axial", "circ", "index", "mode", "what"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Klu)->Apply([](benchmark::internal::Benchmark* b) { meshes(b, true); });
BENCHMARK(BM_Klu)->Apply([](benchmark::internal::Benchmark* b) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int mode : {10, 12})
      for (int what : {0, 1, 2}) b->Args({mesh.first, mesh.second, 3, mode, what});
  b->ArgNames({"axial", "circ", "index", "mode", "what"})->Unit(benchmark::kMillisecond);
});
BENCHMARK(BM_Umfpack)->Apply([](benchmark::internal::Benchmark* b) { meshes(b, false); });
BENCHMARK(BM_Umfpack)->Apply([](benchmark::internal::Benchmark* b) {
  for (auto mesh : {std::make_pair(60, 6), std::make_pair(60, 16), std::make_pair(60, 24), std::make_pair(120, 24)})
    for (int what : {0, 2}) b->Args({mesh.first, mesh.second, 3, 11, what});
  b->ArgNames({"axial", "circ", "index", "mode", "what"})->Unit(benchmark::kMillisecond);
});

}  // namespace
