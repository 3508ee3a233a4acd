#include "integrators/dae/reduced_newton_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>

#include <Eigen/Sparse>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/linalg/sparse_lu.hpp"

namespace spinflate::integrators {

namespace {

using SparseMatrix = linalg::SparseMatrix;

struct Reduced {
  int size = 0, n = 0;
  bool built = false;
  // Per entry k of A: its slot in the reduced matrix (−1: first block row), and whether its
  // value enters times c_j (the A22 block).
  std::vector<int> slot;
  std::vector<char> times_cj;
  // A22 as its own CSC (pattern fixed, values copied from A at each setup), for r2 + A22 r1.
  SparseMatrix a22;
  std::vector<int> a22_source;  // entry of A behind each a22 value
  SparseMatrix reduced;
  linalg::SparseLu lu;  // KLU without BTF, which only adds fill here (docs/performance.md "Fine meshes")
  explicit Reduced(linalg::LuBackend backend) : lu(backend, false) {}
  double cj = 0.0;
  Eigen::VectorXd rhs;
  sunindextype last_flag = SUNLS_SUCCESS;
};

Reduced& content(SUNLinearSolver S) { return *static_cast<Reduced*>(S->content); }

// The reduced pattern and the slots, from A's pattern (values ignored).
void build(Reduced& c, const sunindextype* Ap, const sunindextype* Ai) {
  const int n = c.n, N = c.size;
  std::vector<Eigen::Triplet<double>> red, a22;
  c.slot.assign(static_cast<size_t>(Ap[N]), -1);
  c.times_cj.assign(static_cast<size_t>(Ap[N]), 0);
  std::vector<std::pair<int, int>> target(static_cast<size_t>(Ap[N]), {-1, -1});
  for (int col = 0; col < N; ++col)
    for (sunindextype k = Ap[col]; k < Ap[col + 1]; ++k) {
      const int row = static_cast<int>(Ai[k]);
      if (row < n) {
        if (col != row && col != row + n)
          throw std::invalid_argument("reduced Newton solver: an entry (" + std::to_string(row) + ", " +
                                      std::to_string(col) + ") in the rows q' - v besides c_j I and -I");
        continue;
      }
      if (row >= 2 * n && col >= n)
        throw std::invalid_argument("reduced Newton solver: the constraint rows reach past the q columns");
      const int rc = col < n ? col : col - n;  // q columns stay, v columns fold onto them, λ shifts by −n
      target[static_cast<size_t>(k)] = {row - n, rc};
      red.emplace_back(row - n, rc, 1.0);
      if (col >= n && col < 2 * n) {
        c.times_cj[static_cast<size_t>(k)] = 1;
        a22.emplace_back(row - n, col - n, static_cast<double>(k) + 1.0);  // the entry, to recover its k
      }
    }
  const int R = N - n;
  c.reduced.resize(R, R);
  c.reduced.setFromTriplets(red.begin(), red.end());
  c.reduced.makeCompressed();
  for (size_t k = 0; k < target.size(); ++k) {
    if (target[k].first < 0) continue;
    const int r = target[k].first, col = target[k].second;
    const int* begin = c.reduced.innerIndexPtr() + c.reduced.outerIndexPtr()[col];
    const int* end = c.reduced.innerIndexPtr() + c.reduced.outerIndexPtr()[col + 1];
    c.slot[k] = static_cast<int>(std::lower_bound(begin, end, r) - c.reduced.innerIndexPtr());
  }
  c.a22.resize(n, n);
  c.a22.setFromTriplets(a22.begin(), a22.end());
  c.a22.makeCompressed();
  c.a22_source.resize(static_cast<size_t>(c.a22.nonZeros()));
  for (Eigen::Index j = 0; j < c.a22.nonZeros(); ++j)
    c.a22_source[static_cast<size_t>(j)] = static_cast<int>(c.a22.valuePtr()[j]) - 1;
  c.rhs.resize(R);
  c.built = true;
}

SUNLinearSolver_Type gettype(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID getid(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver S) {
  content(S).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver S, SUNMatrix A) {
  Reduced& c = content(S);
  const sunindextype* Ap = SUNSparseMatrix_IndexPointers(A);
  const sunindextype* Ai = SUNSparseMatrix_IndexValues(A);
  const double* Ax = SUNSparseMatrix_Data(A);
  try {
    if (!c.built) build(c, Ap, Ai);
  } catch (const std::exception&) {
    c.last_flag = SUNLS_ILL_INPUT;
    return SUNLS_ILL_INPUT;
  }
  // c_j from the (0, 0) entry; the first block row must be exactly c_j I and −I.
  c.cj = 0.0;
  for (int col = 0; col < 2 * c.n; ++col)
    for (sunindextype k = Ap[col]; k < Ap[col + 1]; ++k)
      if (Ai[k] < c.n) {
        const double expected = col < c.n ? (c.cj == 0.0 ? (c.cj = Ax[k]) : c.cj) : -1.0;
        if (Ax[k] != expected) {
          c.last_flag = SUNLS_ILL_INPUT;
          return SUNLS_ILL_INPUT;
        }
      }
  double* v = c.reduced.valuePtr();
  std::fill(v, v + c.reduced.nonZeros(), 0.0);
  for (sunindextype k = 0; k < Ap[c.size]; ++k) {
    const int s = c.slot[static_cast<size_t>(k)];
    if (s >= 0) v[s] += c.times_cj[static_cast<size_t>(k)] ? c.cj * Ax[k] : Ax[k];
  }
  for (size_t j = 0; j < c.a22_source.size(); ++j) c.a22.valuePtr()[j] = Ax[c.a22_source[j]];
  std::string why;
  // A singular or ill-conditioned reduced matrix: IDAS retries with a smaller step (as with KLU).
  c.last_flag = c.lu.factor(c.reduced, why) ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;
  return static_cast<int>(c.last_flag);
}

int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Reduced& c = content(S);
  const int n = c.n, R = c.size - n;
  const Eigen::Map<const Eigen::VectorXd> bb(N_VGetArrayPointer(b), c.size);
  Eigen::Map<Eigen::VectorXd> xx(N_VGetArrayPointer(x), c.size);
  // [r2 + A22 r1; r3]; b and x may be the same vector, so r1 is read before x is written.
  c.rhs = bb.tail(R);
  c.rhs.head(n).noalias() += c.a22 * bb.head(n);
  c.lu.solve_in_place(c.rhs);
  // Δv = c_j Δq − r1, then Δq and Δλ.
  xx.segment(n, n) = c.cj * c.rhs.head(n) - bb.head(n);
  xx.head(n) = c.rhs.head(n);
  xx.tail(R - n) = c.rhs.tail(R - n);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

sunindextype lastflag(SUNLinearSolver S) { return content(S).last_flag; }

int free_solver(SUNLinearSolver S) {
  if (S == nullptr) return SUNLS_SUCCESS;
  delete static_cast<Reduced*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_reduced_newton_solver(int size, int n, SUNContext ctx, linalg::LuBackend backend) {
  if (n <= 0 || size < 2 * n) throw std::invalid_argument("make_reduced_newton_solver: needs size >= 2n, n > 0");
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (S == nullptr) throw std::runtime_error("SUNLinSolNewEmpty failed");
  auto* c = new Reduced(backend);
  c->size = size;
  c->n = n;
  S->content = c;
  S->ops->gettype = gettype;
  S->ops->getid = getid;
  S->ops->initialize = initialize;
  S->ops->setup = setup;
  S->ops->solve = solve;
  S->ops->lastflag = lastflag;
  S->ops->free = free_solver;
  return S;
}

}  // namespace spinflate::integrators
