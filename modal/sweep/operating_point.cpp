#include "modal/sweep/operating_point.hpp"

#include <chrono>
#include <stdexcept>

#include "core/model/rotating_frame.hpp"

namespace spinflate::modal {

ConstrainedProblem linearize(const model::SystemModel& sys, const Eigen::VectorXd& q, const Eigen::VectorXd& lambda,
                             const model::LoadState& load, model::Linearization linearization) {
  ConstrainedProblem p;
  p.M = sys.mass_matrix();
  const model::RotatingFrameMatrices& rf = sys.frame_matrices();
  // docs/theory/rotating_frame_and_linearization.md §3: K = F_q − Q_q − Ω²Pc + Σλ∇²Φ; the seed's Eq. (28) drops the last term.
  const bool hessian = linearization == model::Linearization::Correct;
  p.K = sys.tangent(q, lambda, load, hessian);
  if (load.spin != 0.0) p.C = (2.0 * load.spin) * rf.G;
  p.Phi_q = sys.constraint_jacobian(q);
  return p;
}

OperatingPoint analyse_operating_point(const model::SystemModel& sys, const model::LoadState& load,
                                       const OperatingPointOptions& options, const OperatingPoint* warm) {
  return analyse_operating_point(integrators::StaticSolver(sys), load, options, warm);
}

OperatingPoint analyse_operating_point(const integrators::StaticSolver& solver, const model::LoadState& load,
                                       const OperatingPointOptions& options, const OperatingPoint* warm) {
  const model::SystemModel& sys = solver.system();
  OperatingPoint out;
  out.load = load;
  integrators::StaticOptions so = options.statics;
  so.spin = load.spin;
  so.pressure = load.pressure;
  if (warm && warm->equilibrium.converged) {
    so.start_q = warm->equilibrium.q;
    so.start_lambda = warm->equilibrium.lambda;
    so.start_spin = warm->load.spin;
    so.start_pressure = warm->load.pressure;
  }
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  out.equilibrium = solver.solve(so);
  const auto t1 = Clock::now();
  out.statics_seconds = std::chrono::duration<double>(t1 - t0).count();
  if (!out.equilibrium.converged) {
    out.message = "no equilibrium: " + out.equilibrium.message;
    return out;
  }
  out.problem = linearize(sys, out.equilibrium.q, out.equilibrium.lambda, load, options.linearization);
  try {
    ConstrainedEigenOptions eo = options.eigen;
    eo.sparse_lu = sys.solver_choices().sparse_lu;
    out.eigen = constrained_eigen(out.problem, eo);
  } catch (const std::runtime_error& e) {
    out.message = std::string("eigensolve failed: ") + e.what();
    return out;
  }
  out.eigen_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
  out.ok = true;
  return out;
}

}  // namespace spinflate::modal
