#include "modal/free_vibration.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/linalg/blas_info.hpp"
#include "core/linalg/node_amd_ordering.hpp"
#include "core/linalg/supernodal_cholesky.hpp"

namespace spinflate::modal {

namespace {

// y = (K − σM)⁻¹ x with one sparse LDLᵀ factorization; Spectra's ShiftInvert mode. `Ordering`:
// Eigen's AMD on the scalar graph, or on the node graph (core/linalg/node_amd_ordering.hpp).
template <typename Ordering>
class ShiftInvertLdlt {
 public:
  using Scalar = double;
  ShiftInvertLdlt(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    const SparseMatrix A = K_ - sigma * M_;
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success)
      throw std::runtime_error("free_vibration: LDLT factorization of K - sigma*M failed (sigma = " +
                               std::to_string(sigma) + ")");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = ldlt_.solve(x);
    ++applications_;
  }
  int applications() const { return applications_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Ordering> ldlt_;
  mutable int applications_ = 0;
};

// The same operator with CHOLMOD's supernodal LLᵀ on the same fill-reducing ordering (the
// ordering is computed by `Ordering` on the full pattern, as the simplicial solver would).
template <typename Ordering>
class ShiftInvertSupernodal {
 public:
  using Scalar = double;
  ShiftInvertSupernodal(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  /// False where K − σM is not positive definite (the caller falls back to LDLᵀ).
  bool try_shift(double sigma, std::string& why) {
    const SparseMatrix A = K_ - sigma * M_;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P;
    Ordering()(A, P);
    const std::vector<int> perm(P.indices().data(), P.indices().data() + P.size());
    if (!llt_.factor(A, perm, why)) return false;
    factored_shift_ = sigma;
    return true;
  }
  // Spectra sets the shift once when it is constructed: the factorization try_shift made is kept.
  void set_shift(double sigma) {
    std::string why;
    if (factored_shift_ == sigma) return;
    if (!try_shift(sigma, why)) throw std::runtime_error("free_vibration: supernodal factorization failed: " + why);
  }
  void perform_op(const double* x_in, double* y_out) const {
    llt_.solve(x_in, y_out);
    ++applications_;
  }
  int applications() const { return applications_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  linalg::SupernodalCholesky llt_;
  std::optional<double> factored_shift_;
  mutable int applications_ = 0;
};

double stiffness_mass_scale(const SparseMatrix& K, const SparseMatrix& M) {
  const double kd = K.diagonal().cwiseAbs().mean();
  const double md = M.diagonal().cwiseAbs().mean();
  if (!(md > 0.0)) throw std::runtime_error("free_vibration: mass matrix has a zero diagonal");
  return kd / md;
}

// Splits ascending eigenpairs into rigid (|λ| < tol) and the first `modes` elastic ones.
void split(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& vectors, const FreeVibrationOptions& opt,
           FreeVibrationResult& r) {
  std::vector<int> order(static_cast<size_t>(lambda.size()));
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return lambda(x) < lambda(y); });
  std::vector<int> rigid, elastic;
  const double tol = opt.rigid_tolerance * r.scale;
  for (int i : order) {
    if (std::abs(lambda(i)) < tol && static_cast<int>(rigid.size()) < opt.max_rigid_modes)
      rigid.push_back(i);
    else if (static_cast<int>(elastic.size()) < opt.modes)
      elastic.push_back(i);
  }
  r.rigid_omega2.resize(static_cast<Eigen::Index>(rigid.size()));
  r.rigid_shapes.resize(vectors.rows(), static_cast<Eigen::Index>(rigid.size()));
  for (size_t k = 0; k < rigid.size(); ++k) {
    r.rigid_omega2(static_cast<Eigen::Index>(k)) = lambda(rigid[k]);
    r.rigid_shapes.col(static_cast<Eigen::Index>(k)) = vectors.col(rigid[k]);
  }
  r.omega2.resize(static_cast<Eigen::Index>(elastic.size()));
  r.shapes.resize(vectors.rows(), static_cast<Eigen::Index>(elastic.size()));
  for (size_t k = 0; k < elastic.size(); ++k) {
    r.omega2(static_cast<Eigen::Index>(k)) = lambda(elastic[k]);
    r.shapes.col(static_cast<Eigen::Index>(k)) = vectors.col(elastic[k]);
  }
}

Eigen::VectorXd to_hz(const Eigen::VectorXd& w2) {
  const double two_pi = 2.0 * std::acos(-1.0);
  return w2.unaryExpr([two_pi](double v) { return std::copysign(std::sqrt(std::abs(v)), v) / two_pi; });
}

// Negative pivots of LDLᵀ(K − τM) on `Ordering`'s fill-reducing order.
template <typename Ordering>
int negative_pivots(const SparseMatrix& K, const SparseMatrix& M, double tau) {
  const SparseMatrix A = K - tau * M;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Ordering> ldlt(A);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("free_vibration: LDLT factorization of K - tau*M failed for the eigenvalue count");
  return static_cast<int>((ldlt.vectorD().array() < 0.0).count());
}

// Shift-invert Lanczos on (K − σM)⁻¹M with `Op` as the inverse; B products with `Mb`; `ncv`
// Lanczos vectors, and on `attempt` > 0 a pseudo-random start vector of its own. Returns every
// eigenvalue it found (r gets the split).
template <typename Op>
Eigen::VectorXd krylov_solve(Op& op, const SparseMatrix& Mb, const FreeVibrationOptions& opt, int wanted, int ncv,
                             int attempt, FreeVibrationResult& r) {
  Spectra::SparseSymMatProd<double> bop(Mb);
  Spectra::SymGEigsShiftSolver<Op, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert> solver(
      op, bop, wanted, ncv, r.shift);
  if (attempt == 0) {
    solver.init();
  } else {
    std::mt19937_64 gen(static_cast<std::uint64_t>(attempt) * 0x9E3779B97F4A7C15ULL);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    Eigen::VectorXd start(op.rows());
    for (Eigen::Index i = 0; i < start.size(); ++i) start(i) = u(gen);
    solver.init(start.data());
  }
  solver.compute(Spectra::SortRule::LargestMagn, opt.max_iterations, opt.tolerance);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("free_vibration: shift-invert Lanczos did not converge (" +
                             std::to_string(solver.num_iterations()) + " restarts)");
  r.iterations += static_cast<int>(solver.num_iterations());
  r.operator_applications = op.applications();
  split(solver.eigenvalues(), solver.eigenvectors(), opt, r);
  return solver.eigenvalues();
}

// Runs the Lanczos iteration, and where the count check is on, again with more vectors while
// Sylvester's count finds eigenvalues below the highest returned that it did not return.
template <typename Ordering, typename Op>
void krylov_checked(Op& op, const SparseMatrix& K, const SparseMatrix& M, const SparseMatrix& Mb,
                    const FreeVibrationOptions& opt, int wanted, FreeVibrationResult& r) {
  using C = FreeVibrationOptions::CountCheck;
  const int n = static_cast<int>(op.rows());
  const bool check = opt.count_check == C::On || (opt.count_check == C::Auto && n < kSupernodalMinCoordinates);
  int ncv = std::min(n, std::max(2 * wanted + 1, 20));
  for (int attempt = 0;; ++attempt) {
    const Eigen::VectorXd found = krylov_solve(op, Mb, opt, wanted, ncv, attempt, r);
    if (!check || found.size() == 0 || wanted >= n) return;
    // τ just below the highest eigenvalue found: a missed partner of that one lies on the
    // boundary; any other missed eigenvalue lies below τ and is counted.
    const double top = found.maxCoeff();
    const double tau = top - 1e-7 * std::max(std::abs(top), opt.rigid_tolerance * r.scale);
    r.count_bound = tau;
    r.returned_below = static_cast<int>((found.array() < tau).count());
    r.counted_below = negative_pivots<Ordering>(K, M, tau);
    r.missed = std::max(0, r.counted_below - r.returned_below);
    if (r.missed == 0 || attempt == 2 || ncv >= n) return;
    ++r.retries;
    ncv = std::min(n, 2 * ncv);
  }
}

// Supernodal LLᵀ where asked for (or, on Auto, where an optimized BLAS is loaded) and K − σM is
// positive definite; simplicial LDLᵀ otherwise.
template <typename Ordering>
void krylov_with_ordering(const SparseMatrix& K, const SparseMatrix& M, const SparseMatrix& Mb,
                          const FreeVibrationOptions& opt, int wanted, FreeVibrationResult& r) {
  using F = linalg::CholeskyBackend;
  const std::string blas = linalg::optimized_blas();
  const bool large = K.rows() >= kSupernodalMinCoordinates;
  if (opt.factorization == F::Supernodal || (opt.factorization == F::Auto && !blas.empty() && large)) {
    ShiftInvertSupernodal<Ordering> op(K, M);
    std::string why;
    if (op.try_shift(r.shift, why)) {
      r.factorization = "supernodal LLT (" + (blas.empty() ? std::string("reference BLAS") : blas) + ")";
      krylov_checked<Ordering>(op, K, M, Mb, opt, wanted, r);
      return;
    }
  }
  ShiftInvertLdlt<Ordering> op(K, M);
  r.factorization = "simplicial LDLT";
  krylov_checked<Ordering>(op, K, M, Mb, opt, wanted, r);
}

}  // namespace

int eigenvalues_below(const SparseMatrix& K, const SparseMatrix& M, double tau) {
  if (K.rows() != K.cols() || M.rows() != K.rows() || M.cols() != K.cols())
    throw std::invalid_argument("eigenvalues_below: size mismatch");
  return negative_pivots<Eigen::AMDOrdering<int>>(K, M, tau);
}

Eigen::VectorXd FreeVibrationResult::frequency_hz() const { return to_hz(omega2); }
Eigen::VectorXd FreeVibrationResult::rigid_frequency_hz() const { return to_hz(rigid_omega2); }

FreeVibrationResult free_vibration(const SparseMatrix& K, const SparseMatrix& M, const FreeVibrationOptions& opt) {
  const int n = static_cast<int>(K.rows());
  if (K.cols() != n || M.rows() != n || M.cols() != n) throw std::invalid_argument("free_vibration: size mismatch");
  if (opt.modes < 1) throw std::invalid_argument("free_vibration: modes must be >= 1");
  FreeVibrationResult r;
  r.scale = stiffness_mass_scale(K, M);
  const int wanted = std::min(n, opt.modes + opt.max_rigid_modes);

  if (opt.solver == FreeVibrationOptions::Solver::Dense) {
    r.solver = "dense";
    const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
    const Eigen::MatrixXd Md = Eigen::MatrixXd(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kd, Md);
    if (es.info() != Eigen::Success) throw std::runtime_error("free_vibration: dense eigensolver failed");
    split(es.eigenvalues().head(wanted), es.eigenvectors().leftCols(wanted), opt, r);
    return r;
  }

  r.solver = "krylov";
  r.shift = opt.shift ? *opt.shift : -1e-6 * r.scale;
  // The B products of the Lanczos iteration (about six per solve) run over M's stored entries: an
  // assembled ANCF mass couples only equal Cartesian components, so a mass assembled into the
  // stiffness's pattern holds two explicit zeros for every entry. They are dropped once here.
  SparseMatrix Mb = M;
  Mb.prune(0.0);
  if (opt.coordinates_per_node == 9)
    krylov_with_ordering<linalg::NodeAmdOrdering<int, 9>>(K, M, Mb, opt, wanted, r);
  else
    krylov_with_ordering<Eigen::AMDOrdering<int>>(K, M, Mb, opt, wanted, r);
  return r;
}

}  // namespace spinflate::modal
