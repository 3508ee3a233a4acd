#include "modal/constrained/constrained_eigen.hpp"
#include "modal/constrained/mode_normalization.hpp"

#include "core/linalg/sparse_lu.hpp"

#include <Eigen/Dense>
#include <Spectra/GenEigsRealShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace spinflate::modal {

namespace {

using Complex = std::complex<double>;

// ---------------------------------------------------------------------------------------------
// Problem data shared by the three solvers.

struct Prepared {
  int n = 0, m = 0;
  SparseMatrix C;  // n × n, zero if the problem's C is empty; its explicit zeros dropped
  // M without its explicit zeros, for the products of the shift-invert operator: an assembled
  // ANCF mass couples only equal Cartesian components, and a mass assembled into the stiffness's
  // pattern stores two zeros for every entry (modal/free_vibration.cpp).
  SparseMatrix M_products;
  double omega_ref = 0.0, s = 0.0;
  bool has_damping = false;
};

Prepared prepare(const ConstrainedProblem& p, const ConstrainedEigenOptions& opt) {
  Prepared d;
  d.n = static_cast<int>(p.M.rows());
  const int n = d.n;
  if (n < 1 || p.M.cols() != n || p.K.rows() != n || p.K.cols() != n)
    throw std::invalid_argument("constrained_eigen: M and K must be n x n with the same n (M " +
                                std::to_string(p.M.rows()) + "x" + std::to_string(p.M.cols()) + ", K " +
                                std::to_string(p.K.rows()) + "x" + std::to_string(p.K.cols()) + ")");
  if (p.C.size() == 0) {
    d.C.resize(n, n);
  } else if (p.C.rows() != n || p.C.cols() != n) {
    throw std::invalid_argument("constrained_eigen: C must be empty or n x n (n = " + std::to_string(n) + ")");
  } else {
    d.C = p.C;
    d.C.prune(0.0);
  }
  d.M_products = p.M;
  d.M_products.prune(0.0);
  d.has_damping = d.C.nonZeros() > 0 && d.C.cwiseAbs().sum() > 0.0;
  d.m = p.Phi_q.rows() == 0 ? 0 : static_cast<int>(p.Phi_q.rows());
  if (d.m > 0 && p.Phi_q.cols() != n)
    throw std::invalid_argument("constrained_eigen: Phi_q must have n = " + std::to_string(n) + " columns, has " +
                                std::to_string(p.Phi_q.cols()));
  if (d.m >= n)
    throw std::invalid_argument("constrained_eigen: " + std::to_string(d.m) + " constraints leave no freedom in " +
                                std::to_string(n) + " coordinates");
  if (opt.modes < 1) throw std::invalid_argument("constrained_eigen: modes must be >= 1");
  if (opt.max_zero_modes < 0) throw std::invalid_argument("constrained_eigen: max_zero_modes must be >= 0");
  if (!(opt.zero_tolerance >= 0.0)) throw std::invalid_argument("constrained_eigen: zero_tolerance must be >= 0");

  const double kd = p.K.diagonal().cwiseAbs().mean();
  const double md = p.M.diagonal().cwiseAbs().mean();
  if (!(md > 0.0)) throw std::invalid_argument("constrained_eigen: M has a zero diagonal");
  if (!(kd > 0.0)) throw std::invalid_argument("constrained_eigen: K has a zero diagonal; no stiffness scale");
  d.omega_ref = std::sqrt(kd / md);
  d.s = opt.constraint_scale ? *opt.constraint_scale : kd;
  if (!(d.s > 0.0) || !std::isfinite(d.s))
    throw std::invalid_argument("constrained_eigen: constraint_scale must be positive, is " + std::to_string(d.s));
  return d;
}

// Rank of Φ_q and an orthonormal basis of its null space, from a column-pivoted QR of Φ_qᵀ.
struct NullSpace {
  int rank = 0;
  Eigen::MatrixXd N;  // n × (n − rank)
};

NullSpace null_space(const ConstrainedProblem& p, const Prepared& d, double rank_tolerance) {
  NullSpace ns;
  if (d.m == 0) {
    ns.N = Eigen::MatrixXd::Identity(d.n, d.n);
    return ns;
  }
  const Eigen::MatrixXd PhiT = Eigen::MatrixXd(p.Phi_q).transpose();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(PhiT);
  qr.setThreshold(rank_tolerance);
  ns.rank = static_cast<int>(qr.rank());
  const Eigen::MatrixXd Q = qr.householderQ();
  ns.N = Q.rightCols(d.n - ns.rank);
  return ns;
}

// ---------------------------------------------------------------------------------------------
// Post-processing common to all solvers: one root per conjugate pair, zero roots apart,
// normalization vᴴMv = 1, sorting.

struct Root {
  Complex r;
  Eigen::VectorXcd v;  // coordinate part, n
};

// A real root, up to what the eigensolver's round-off leaves. A *double* real root (the two
// bending planes of an axisymmetric tube diverging together) is returned by the real QR/Schur
// step as a complex pair β ± iδ with δ ~ √ε · |β| (a defective-looking 2×2 block splits by the
// square root of the perturbation); at 1e-12 such a pair counted as complex with frequency δ/2π
// > 0, the sign test of the divergence bisection read it as stable, and the critical pressure of
// the open tube held at both ends came out 0.7 % late on some sweep grids (15 743 instead of
// 15 637 Pa; tests/onset). Physically a root with |Im| ≤ 1e-6 |r| is a real pair.
bool is_real(Complex r) { return std::abs(r.imag()) <= 1e-6 * std::abs(r); }

// Keeps Im ≥ 0 members. A root with Im < 0 is kept (conjugated) only if its partner is absent
// (a real eigensolver returns partners as conjugates to rounding).
std::vector<Root> one_per_pair(std::vector<Root> all) {
  std::vector<Root> kept;
  for (size_t i = 0; i < all.size(); ++i) {
    Root& x = all[i];
    if (is_real(x.r)) {
      x.r = Complex(x.r.real(), 0.0);
      kept.push_back(std::move(x));
    } else if (x.r.imag() > 0.0) {
      kept.push_back(std::move(x));
    } else {
      bool partner = false;
      for (size_t j = 0; j < all.size() && !partner; ++j)
        partner = j != i && all[j].r.imag() > 0.0 && std::abs(all[j].r - std::conj(x.r)) <= 1e-12 * std::abs(x.r);
      if (!partner) kept.push_back({std::conj(x.r), x.v.conjugate()});
    }
  }
  return kept;
}

// A zero mode can come back as one root or as a tiny pair ±ε with the same shape. Keeps, in
// order, the shapes that are not M-linear combinations of those kept before (modified
// Gram–Schmidt, a shape counts as new when > 30 % of its M-norm is new), compacts them to the
// front of `shapes` (and their roots in `r`): one entry per distinct zero mode.
void keep_distinct(Eigen::VectorXcd& r, Eigen::MatrixXcd& shapes, const SparseMatrix& M) {
  std::vector<Eigen::VectorXcd> basis;
  Eigen::Index kept = 0;
  for (Eigen::Index k = 0; k < shapes.cols(); ++k) {
    Eigen::VectorXcd w = shapes.col(k);
    const double norm0 = std::sqrt(std::abs((w.adjoint() * (M * w)).value()));
    for (const auto& b : basis) w -= b * (b.adjoint() * (M * w)).value();
    const double norm = std::sqrt(std::abs((w.adjoint() * (M * w)).value()));
    if (norm0 > 0.0 && norm > 0.3 * norm0) {
      basis.push_back(w / norm);
      r(kept) = r(k);
      shapes.col(kept++) = shapes.col(k);
    }
  }
  r.conservativeResize(kept);
  shapes.conservativeResize(Eigen::NoChange, kept);
}

void finish(std::vector<Root> roots, const ConstrainedProblem& p, const ConstrainedEigenOptions& opt,
            const Prepared& d, ConstrainedEigenResult& res) {
  roots = one_per_pair(std::move(roots));
  std::sort(roots.begin(), roots.end(), [](const Root& a, const Root& b) { return std::abs(a.r) < std::abs(b.r); });
  std::vector<const Root*> zero, modes;
  const double ztol = opt.zero_tolerance * d.omega_ref;
  for (const Root& x : roots) {
    if (std::abs(x.r) < ztol && static_cast<int>(zero.size()) < 2 * opt.max_zero_modes)
      zero.push_back(&x);
    else if (static_cast<int>(modes.size()) < opt.modes)
      modes.push_back(&x);
  }
  std::stable_sort(modes.begin(), modes.end(), [](const Root* a, const Root* b) {
    const double ia = std::abs(a->r.imag()), ib = std::abs(b->r.imag());
    return ia != ib ? ia < ib : std::abs(a->r) < std::abs(b->r);
  });
  auto store = [&](const std::vector<const Root*>& list, Eigen::VectorXcd& r, Eigen::MatrixXcd& shapes) {
    r.resize(static_cast<Eigen::Index>(list.size()));
    shapes.resize(d.n, static_cast<Eigen::Index>(list.size()));
    for (size_t k = 0; k < list.size(); ++k) {
      Eigen::VectorXcd v = list[k]->v;
      normalize_mode(v, p.M);
      r(static_cast<Eigen::Index>(k)) = list[k]->r;
      shapes.col(static_cast<Eigen::Index>(k)) = v;
    }
  };
  store(modes, res.r, res.shapes);
  store(zero, res.zero_r, res.zero_shapes);
  keep_distinct(res.zero_r, res.zero_shapes, p.M);
}

// ---------------------------------------------------------------------------------------------
// Krylov: one KLU factorization of P(α), shift-invert Arnoldi on the 2n+m companion pencil.

// P(α) = α²M̄ + αC̄ + K̄ with K̄ = [[K, sΦ_qᵀ], [sΦ_q, 0]] (size n+m).
SparseMatrix shifted_quadratic(const ConstrainedProblem& p, const Prepared& d, double alpha) {
  const int n = d.n, m = d.m;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(p.K.nonZeros() + p.M.nonZeros() + d.C.nonZeros() + 2 * p.Phi_q.nonZeros()));
  auto add = [&t](const SparseMatrix& A, double c) {
    for (int k = 0; k < A.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(A, k); it; ++it)
        t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), c * it.value());
  };
  add(p.K, 1.0);
  add(p.M, alpha * alpha);
  add(d.C, alpha);
  if (m > 0)
    for (int k = 0; k < p.Phi_q.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(p.Phi_q, k); it; ++it) {
        t.emplace_back(n + static_cast<int>(it.row()), static_cast<int>(it.col()), d.s * it.value());
        t.emplace_back(static_cast<int>(it.col()), n + static_cast<int>(it.row()), d.s * it.value());
      }
  SparseMatrix P(n + m, n + m);
  P.setFromTriplets(t.begin(), t.end());
  P.makeCompressed();
  return P;
}

// y = (A − αB)⁻¹ B x on x = [x_v; x_r; x_λ̂; pad]. B x = [x_v; M x_r; 0], so (derivation in the header)
//   P(α) [w_v; w_λ̂] = −[M x_r + (C + αM) x_v; 0],   w_r = x_v + α w_v,   y = [w_v; w_r; w_λ̂; 0].
// x_λ̂ is never read: the λ̂ block (and the zero padding that keeps Spectra's nev ≤ size − 2 from
// cutting off the last pair of a tiny model) only adds eigenvalues ν = 0.
class CompanionShiftInvert {
 public:
  using Scalar = double;
  CompanionShiftInvert(const ConstrainedProblem& p, const Prepared& d, linalg::LuBackend lu)
      : p_(p), d_(d), size_(2 * d.n + std::max(d.m, 2)), rhs_(d.n + d.m), lu_(lu) {}
  Eigen::Index rows() const { return size_; }
  Eigen::Index cols() const { return size_; }
  void set_shift(double alpha) {
    alpha_ = alpha;
    SparseMatrix A = shifted_quadratic(p_, d_, alpha);
    A.makeCompressed();
    std::string why;
    if (!lu_.factor(A, why))
      throw std::runtime_error("constrained_eigen: the LU of P(alpha) failed: " + why +
                               "; Phi_q rank deficient, a coordinate without mass, stiffness and constraint, or "
                               "alpha too close to a root");
  }
  void perform_op(const double* x_in, double* y_out) const {
    const int n = d_.n, m = d_.m;
    Eigen::Map<const Eigen::VectorXd> xv(x_in, n), xr(x_in + n, n);
    Eigen::Map<Eigen::VectorXd> y(y_out, size_);
    rhs_.head(n) = -(d_.M_products * (xr + alpha_ * xv) + d_.C * xv);
    rhs_.tail(m).setZero();
    lu_.solve_in_place(rhs_);
    y.head(n) = rhs_.head(n);
    y.segment(n, n) = xv + alpha_ * rhs_.head(n);
    y.segment(2 * n, m) = rhs_.tail(m);
    y.tail(size_ - 2 * n - m).setZero();
    ++applications_;
  }
  int applications() const { return applications_; }

 private:
  const ConstrainedProblem& p_;
  const Prepared& d_;
  Eigen::Index size_;
  double alpha_ = 0.0;
  linalg::SparseLu lu_;
  mutable Eigen::VectorXd rhs_;
  mutable int applications_ = 0;
};

void solve_krylov(const ConstrainedProblem& p, const ConstrainedEigenOptions& opt, const Prepared& d,
                  ConstrainedEigenResult& res) {
  res.solver = "krylov";
  res.constraint_rank = d.m;
  res.alpha = opt.shift_alpha ? *opt.shift_alpha : 1e-3 * d.omega_ref;
  if (!std::isfinite(res.alpha) || res.alpha == 0.0)
    throw std::invalid_argument("constrained_eigen: shift_alpha must be finite and non-zero");

  CompanionShiftInvert op(p, d, opt.sparse_lu);
  const int size = static_cast<int>(op.rows());
  const int finite = 2 * (d.n - d.m);  // finite roots when M is definite on null(Φ_q)
  const int nev = std::min(finite, 2 * (opt.modes + opt.max_zero_modes));
  const int ncv = std::min(size, std::max(2 * nev + 1, nev + 20));
  Spectra::GenEigsRealShiftSolver<CompanionShiftInvert> solver(op, nev, ncv, res.alpha);

  // Start in the range of the operator: two applications remove the components along the
  // eigenvalue-at-infinity chains (index 3 → Jordan blocks of ν = 0 of length ≤ 2 in (v, r v)).
  Eigen::VectorXd x0 = Eigen::VectorXd::Ones(size), x1(size);
  for (int i = 0; i < size; ++i) x0(i) += 0.5 * std::sin(1.0 + 7.0 * i);  // deterministic, no pairs of equal entries
  op.perform_op(x0.data(), x1.data());
  op.perform_op(x1.data(), x0.data());
  solver.init(x0.data());
  solver.compute(Spectra::SortRule::LargestMagn, opt.max_iterations, opt.tolerance);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("constrained_eigen: shift-invert Arnoldi did not converge (" +
                             std::to_string(solver.num_iterations()) + " restarts, alpha = " +
                             std::to_string(res.alpha) + ")");
  res.iterations = static_cast<int>(solver.num_iterations());
  res.operator_applications = op.applications();

  const Eigen::VectorXcd r = solver.eigenvalues();
  const Eigen::MatrixXcd V = solver.eigenvectors();
  double nu_max = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) nu_max = std::max(nu_max, 1.0 / std::abs(r(i) - res.alpha));
  std::vector<Root> roots;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double nu = 1.0 / std::abs(r(i) - res.alpha);
    if (!std::isfinite(std::abs(r(i))) || !(nu > 1e-10 * nu_max)) continue;  // ν ≈ 0: infinite root
    roots.push_back({r(i), V.col(i).head(d.n)});
  }
  finish(std::move(roots), p, opt, d, res);
}

// ---------------------------------------------------------------------------------------------
// Dense references.

// Null vector of r²M + rC + K (dense), the right singular vector of the smallest singular value.
// Used where Eigen's QZ back-substitution returns no usable vector (it divides by zero for exactly
// zero or defective roots, e.g. a free rotation).
Eigen::VectorXcd qep_null_vector(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K,
                                 Complex r) {
  const Eigen::MatrixXcd P = r * r * M.cast<Complex>() + r * C.cast<Complex>() + K.cast<Complex>();
  Eigen::BDCSVD<Eigen::MatrixXcd> svd(P, Eigen::ComputeFullV);
  return svd.matrixV().col(P.cols() - 1);
}

bool usable(const Eigen::VectorXcd& v) { return v.allFinite() && v.norm() > 0.0; }

// Real QZ of the pencil (A, B). Eigen's default of 400 sweeps per root is not always enough for
// the companion pencils here, whose singular B puts many roots at infinity (seen with -O2 builds);
// allow 40 sweeps per row before giving up.
Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> real_qz(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz;
  qz.setMaxIterations(std::max<Eigen::Index>(400, 40 * A.rows()));
  qz.compute(A, B, true);
  if (qz.info() != Eigen::Success)
    throw std::runtime_error("constrained_eigen: dense QZ did not converge (pencil of size " + std::to_string(A.rows()) + ")");
  return qz;
}

// Roots of the first-companion pencil of M z̈ + C ż + K z = 0 (all dense, M definite), balanced
// by r z = w ṽ: A = [[0, wI], [−K/w, −C]], B = diag(I, M).
std::vector<Root> dense_quadratic(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K,
                                  double w, const Eigen::MatrixXd& lift) {
  const Eigen::Index k = M.rows();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * k, 2 * k), B = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  A.topRightCorner(k, k) = w * Eigen::MatrixXd::Identity(k, k);
  A.bottomLeftCorner(k, k) = -K / w;
  A.bottomRightCorner(k, k) = -C;
  B.topLeftCorner(k, k).setIdentity();
  B.bottomRightCorner(k, k) = M;
  const Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz = real_qz(A, B);
  const Eigen::VectorXcd alphas = qz.alphas();
  const Eigen::VectorXd betas = qz.betas();
  const Eigen::MatrixXcd X = qz.eigenvectors();
  std::vector<Root> roots;
  for (Eigen::Index i = 0; i < 2 * k; ++i) {
    if (betas(i) == 0.0) throw std::runtime_error("constrained_eigen: reduced mass matrix N^T M N is singular");
    const Complex r = alphas(i) / betas(i);
    Eigen::VectorXcd z = X.col(i).head(k);
    if (!usable(z)) z = qep_null_vector(M, C, K, r);
    roots.push_back({r, lift * z});
  }
  return roots;
}

void solve_null_space(const ConstrainedProblem& p, const ConstrainedEigenOptions& opt, const Prepared& d,
                      ConstrainedEigenResult& res) {
  res.solver = "null-space-dense";
  const NullSpace ns = null_space(p, d, opt.rank_tolerance);
  res.constraint_rank = ns.rank;
  const Eigen::MatrixXd& N = ns.N;
  const Eigen::MatrixXd Mr = N.transpose() * (p.M * N);
  const Eigen::MatrixXd Kr = N.transpose() * (p.K * N);
  const Eigen::MatrixXd Kd = Eigen::MatrixXd(p.K);
  const bool symmetric = (Kd - Kd.transpose()).norm() <= 1e-13 * Kd.norm();
  std::vector<Root> roots;
  if (!d.has_damping && symmetric) {
    // r² = −ω²: ω² ≥ 0 gives r = iω, ω² < 0 gives the real pair ±√(−ω²).
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Kr + Kr.transpose()),
                                                                 0.5 * (Mr + Mr.transpose()));
    if (es.info() != Eigen::Success)
      throw std::runtime_error("constrained_eigen: symmetric-definite solver failed (N^T M N not definite?)");
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
      const double w2 = es.eigenvalues()(i);
      const Eigen::VectorXcd v = (N * es.eigenvectors().col(i)).cast<Complex>();
      if (w2 >= 0.0) {
        roots.push_back({Complex(0.0, std::sqrt(w2)), v});
      } else {
        roots.push_back({Complex(std::sqrt(-w2), 0.0), v});
        roots.push_back({Complex(-std::sqrt(-w2), 0.0), v});
      }
    }
  } else {
    const Eigen::MatrixXd Cr = N.transpose() * (d.C * N);
    roots = dense_quadratic(Mr, Cr, Kr, d.omega_ref, N);
  }
  finish(std::move(roots), p, opt, d, res);
}

void solve_dense_qz(const ConstrainedProblem& p, const ConstrainedEigenOptions& opt, const Prepared& d,
                    ConstrainedEigenResult& res) {
  res.solver = "dense-qz";
  const int n = d.n, m = d.m;
  const NullSpace ns = null_space(p, d, opt.rank_tolerance);
  res.constraint_rank = ns.rank;
  if (ns.rank < m)
    throw std::runtime_error("constrained_eigen: Phi_q has rank " + std::to_string(ns.rank) + " < m = " +
                             std::to_string(m) + "; the augmented pencil is singular (use NullSpaceDense)");
  // x = [v; ṽ; λ̂] with r v = w ṽ, w = ω_ref; rows 2 and 3 divided by w:
  //   A = [[0, wI, 0], [−K/w, −C, −(s/w)Φ_qᵀ], [−(s/w)Φ_q, 0, 0]],  B = diag(I, M, 0).
  const double w = d.omega_ref, c = d.s / w;
  const int size = 2 * n + m;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size), B = Eigen::MatrixXd::Zero(size, size);
  A.block(0, n, n, n) = w * Eigen::MatrixXd::Identity(n, n);
  A.block(n, 0, n, n) = -Eigen::MatrixXd(p.K) / w;
  A.block(n, n, n, n) = -Eigen::MatrixXd(d.C);
  if (m > 0) {
    const Eigen::MatrixXd Phi = Eigen::MatrixXd(p.Phi_q);
    A.block(n, 2 * n, n, m) = -c * Phi.transpose();
    A.block(2 * n, 0, m, n) = -c * Phi;
  }
  B.block(0, 0, n, n).setIdentity();
  B.block(n, n, n, n) = Eigen::MatrixXd(p.M);
  const Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> qz = real_qz(A, B);
  const Eigen::VectorXcd alphas = qz.alphas();
  const Eigen::VectorXd betas = qz.betas();
  const Eigen::MatrixXcd X = qz.eigenvectors();
  // Exactly 2(n − m) roots are finite; the others have β ≈ 0 (perturbed index-3 blocks can come
  // out as large but finite numbers, so keep the 2(n − m) of largest |β|/|α| rather than test β).
  std::vector<std::pair<double, Eigen::Index>> order;
  for (Eigen::Index i = 0; i < size; ++i) order.emplace_back(std::abs(alphas(i)) / std::abs(betas(i)), i);
  std::sort(order.begin(), order.end());
  std::vector<Root> roots;
  for (int k = 0; k < 2 * (n - m); ++k) {
    const Eigen::Index i = order[static_cast<size_t>(k)].second;
    if (!std::isfinite(order[static_cast<size_t>(k)].first))
      throw std::runtime_error("constrained_eigen: fewer finite roots than 2(n - m); M singular on null(Phi_q)?");
    const Complex r = alphas(i) / betas(i);
    Eigen::VectorXcd v = X.col(i).head(n);
    if (!usable(v)) {  // null vector of the augmented P(r) (size n + m), coordinate part
      Eigen::MatrixXd Mb = Eigen::MatrixXd::Zero(n + m, n + m), Cb = Mb, Kb = Mb;
      Mb.topLeftCorner(n, n) = Eigen::MatrixXd(p.M);
      Cb.topLeftCorner(n, n) = Eigen::MatrixXd(d.C);
      Kb.topLeftCorner(n, n) = Eigen::MatrixXd(p.K);
      if (m > 0) {
        Kb.topRightCorner(n, m) = d.s * Eigen::MatrixXd(p.Phi_q).transpose();
        Kb.bottomLeftCorner(m, n) = d.s * Eigen::MatrixXd(p.Phi_q);
      }
      v = qep_null_vector(Mb, Cb, Kb, r).head(n);
    }
    roots.push_back({r, v});
  }
  finish(std::move(roots), p, opt, d, res);
}

}  // namespace

Eigen::VectorXd ConstrainedEigenResult::frequency_hz() const {
  const double two_pi = 2.0 * std::acos(-1.0);
  Eigen::VectorXd f(r.size());
  for (Eigen::Index i = 0; i < r.size(); ++i)
    f(i) = is_real(r(i)) ? -std::abs(r(i)) / two_pi : std::abs(r(i).imag()) / two_pi;
  return f;
}

ConstrainedEigenResult constrained_eigen(const ConstrainedProblem& problem, const ConstrainedEigenOptions& options) {
  const Prepared d = prepare(problem, options);
  ConstrainedEigenResult res;
  res.scale = d.s;
  res.omega_ref = d.omega_ref;
  switch (options.solver) {
    case ConstrainedEigenOptions::Solver::Krylov:
      solve_krylov(problem, options, d, res);
      break;
    case ConstrainedEigenOptions::Solver::NullSpaceDense:
      solve_null_space(problem, options, d, res);
      break;
    case ConstrainedEigenOptions::Solver::DenseQZ:
      solve_dense_qz(problem, options, d, res);
      break;
  }
  return res;
}

}  // namespace spinflate::modal
