#include "core/linalg/blas_info.hpp"
#include "core/linalg/sparse_lu.hpp"
#include "study/solver_settings.hpp"

#include <sstream>

namespace spinflate::study {
namespace {

const char* name(modal::ConstrainedEigenOptions::Solver s) {
  using S = modal::ConstrainedEigenOptions::Solver;
  return s == S::Krylov ? "krylov (shift-invert Arnoldi)" : s == S::NullSpaceDense ? "null_space (dense)" : "dense (QZ)";
}

}  // namespace

std::string describe(const modal::FreeVibrationOptions& o) {
  std::ostringstream s;
  s.precision(6);
  s << (o.solver == modal::FreeVibrationOptions::Solver::Krylov ? "krylov (shift-invert Lanczos)" : "dense (symmetric)")
    << ": modes " << o.modes << ", Lanczos tolerance " << o.tolerance << ", at most " << o.max_iterations
    << " restarts, shift sigma ";
  if (o.shift) s << *o.shift << " rad^2/s^2";
  else s << "auto (-1e-6 mean diag K / mean diag M)";
  s << ", rigid tolerance " << o.rigid_tolerance << ", at most " << o.max_rigid_modes << " rigid modes";
  if (o.solver == modal::FreeVibrationOptions::Solver::Krylov) {
    using C = modal::FreeVibrationOptions::CountCheck;
    s << ", eigenvalue count check "
      << (o.count_check == C::On ? "on" : o.count_check == C::Off ? "off" : "auto (below 5000 coordinates)");
  }
  return s.str();
}

std::string describe_linear_algebra(const model::SolverChoices& c) {
  const std::string blas = linalg::optimized_blas();
  std::ostringstream s;
  s << "BLAS " << (blas.empty() ? std::string("reference (not optimized)") : blas) << "; sparse_lu "
    << linalg::lu_backend_name(c.sparse_lu);
  if (c.sparse_lu == linalg::LuBackend::Auto)
    s << (blas.empty() ? " (KLU: no optimized BLAS)"
                       : " (UMFPACK from " + std::to_string(linalg::SparseLu::kUmfpackMinRows) + " rows, KLU below)");
  s << "; cholesky " << linalg::cholesky_backend_name(c.cholesky);
  if (c.cholesky == linalg::CholeskyBackend::Auto)
    s << (blas.empty() ? " (simplicial: no optimized BLAS)" : " (supernodal from " + std::to_string(modal::kSupernodalMinCoordinates) + " coordinates, simplicial below)");
  return s.str();
}

std::string describe(const modal::OperatingPointOptions& o) {
  std::ostringstream s;
  s.precision(6);
  const auto& st = o.statics;
  const auto& e = o.eigen;
  s << "statics: Newton tolerance " << st.tolerance << ", at most " << st.max_iterations << " iterations per step, "
    << st.initial_steps << " initial continuation steps in spin^2, at most " << st.max_halvings << " halvings; eigen: "
    << name(e.solver) << ", roots " << e.modes << ", Arnoldi tolerance " << e.tolerance << ", at most "
    << e.max_iterations << " restarts, shift alpha ";
  if (e.shift_alpha) s << *e.shift_alpha << " 1/s";
  else s << "auto (1e-3 omega_ref)";
  s << ", zero tolerance " << e.zero_tolerance << ", at most " << e.max_zero_modes << " zero modes, rank tolerance "
    << e.rank_tolerance << ", constraint scale ";
  if (e.constraint_scale) s << *e.constraint_scale;
  else s << "mean|diag K|";
  return s.str();
}

}  // namespace spinflate::study
