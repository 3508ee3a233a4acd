// Time integration of a DAE F(t, y, y') = 0 with SUNDIALS IDAS (variable-order, variable-step BDF)
// and the sparse direct solver KLU (docs/theory/dae_formulations.md). The physics talks to the integrator through one
// interface, DaeSystem: the residual, a fixed CSC Jacobian pattern and the Newton matrix
// J = ∂F/∂y + cj ∂F/∂y' (IDA's α = cj; docs/theory/dae_formulations.md §4: with SUNMATRIX_SPARSE the Jacobian must be
// supplied, IDAS computes no difference quotients). The integrator never computes initial
// conditions: y0, y'0 must be consistent (docs/theory/dae_formulations.md §3; IDACalcIC is never called, which is what
// makes it legitimate to mark index-2 variables algebraic, §1.2).
//
// Multibody formulations (docs/theory/dae_formulations.md §1, §2), y = [q; v; λ] or [q; v; λ; μ]; what the pendulum
// tests (tests/dae/test_ida_integrator.cpp) showed:
//  - stabilized index 2 (GGL): differential_mask 1 for q, v and 0 for λ, μ; suppress_algebraic =
//    true; atol in physical units for every component. Period error 9e-7 (θ0 = 0.01) and 5e-7
//    (θ0 = 2) at rtol 1e-8, energy drift ≤ 3e-6 m g L, |Φ|, |Φ_q v| at the tolerance level.
//  - index 3: mask 1 for q, v and 0 for λ; suppress_algebraic = true takes λ out of the error
//    test. v is an index-2 variable and must be kept out of it too: give v a loose atol (docs/theory/dae_formulations.md
//    §1.2; 1e3 × its scale works; an atol at the tolerance level ends in IDA_CONV_FAIL with h →
//    1e-13 within a period). Marking v algebraic (mask 0) gives the same results, and is
//    legitimate here since IDACalcIC is never called. Costs: v and hence the energy are not error
//    controlled (energy drift ~2e5 rtol), Φ_q v drifts (~1e4 rtol), and twice the steps of GGL
//    at a 100× tighter rtol for the same period accuracy. Prefer GGL.
//  - Newton round-off floor: the algebraic components still enter the Newton convergence test,
//    and their corrections carry round-off amplified by cj = α/h (μ: ~ε cj, λ at index 3: ~ε cj²
//    in units set by the constraint scaling). Their atol must stay above that floor: λ at index 3
//    needs ~1e-6 of its scale, not rtol × scale.
//  - Initial step: IDAS's own first step, scaled by ‖y'0‖ in the error weights, can be ~1e-9 when
//    the accelerations are large and the atol on v tight; at such h the noise above makes Newton
//    fail at t0 (IDA_CONV_FAIL, h → 1e-14). Pass initial_step (the tests use 1e-5 s for a 1.8 s
//    pendulum).
// Scaling of the constraint rows and multipliers (docs/theory/rotating_frame_and_linearization.md §4.2) is the DaeSystem's business.
//
// Not thread-safe: one IdaIntegrator per thread; it holds its own SUNContext, no global state.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/linalg/lu_backend.hpp"

namespace spinflate::integrators {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A DAE F(t, y, y') = 0 for IDAS. Implementations own their state; no global state.
/// Callbacks may throw: the integrator catches the exception at the C boundary and reports it
/// (IdaStep::Status::Failed with the exception's text).
class DaeSystem {
 public:
  virtual ~DaeSystem() = default;
  virtual int size() const = 0;
  /// r = F(t, y, yp); r has size() entries on entry. A non-finite entry in r counts as a
  /// recoverable failure (IDAS retries with a smaller step).
  virtual void residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) = 0;
  /// The CSC pattern of J = ∂F/∂y + cj ∂F/∂y' (values ignored), size() × size(), compressed; it
  /// must not change during a run.
  virtual const SparseMatrix& jacobian_pattern() const = 0;
  /// J (with exactly jacobian_pattern()'s pattern, compressed) filled with ∂F/∂y + cj ∂F/∂y'.
  /// J arrives as it was left by the previous call (the first time: a copy of the pattern), so
  /// writing through J.coeffRef() or J.valuePtr() keeps the pattern.
  virtual void jacobian(double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, SparseMatrix& J) = 0;
  /// 1 for a differential component, 0 for an algebraic one (IDASetId).
  virtual Eigen::VectorXd differential_mask() const = 0;
  /// n where the first n rows of the Newton matrix are q̇ − v ([c_j I, −I, 0]) and the rows past
  /// 2n touch only the first n columns: the form whose v IdaOptions::LinearSolver::Reduced
  /// eliminates. 0 (the default): not of that form.
  virtual int velocity_rows() const { return 0; }
  /// Root functions g(t, y, y') for events (IDARootInit); default none.
  virtual int n_roots() const { return 0; }
  virtual void roots(double /*t*/, const Eigen::VectorXd& /*y*/, const Eigen::VectorXd& /*yp*/,
                     Eigen::Ref<Eigen::VectorXd> /*g*/) {}
};

struct IdaOptions {
  double rtol = 1e-6;
  Eigen::VectorXd atol;           ///< per component (size()); empty: 1e-8 everywhere
  int max_order = 2;              ///< BDF order limit (1..5)
  double max_step = 0.0;          ///< 0: none
  double min_step = 0.0;          ///< 0: none (IDASetMinStep; a step below it fails the run)
  double initial_step = 0.0;      ///< 0: IDAS's choice (see the note on the initial step above)
  bool suppress_algebraic = true; ///< exclude algebraic components from the error test (IDASetSuppressAlg)
  long max_steps = 500000;        ///< internal steps per advance_to call
  /// The Newton matrix's linear solver (docs/performance.md "Fine meshes"). Klu: SUNDIALS'
  /// KLU on the whole matrix, with KLU's block-triangular pre-ordering (BTF) where klu_btf.
  /// Reduced: v eliminated first and KLU on the remaining n + m unknowns
  /// (reduced_newton_solver.hpp), for a system whose velocity_rows() > 0.
  enum class LinearSolver { Klu, Reduced };
  LinearSolver linear_solver = LinearSolver::Klu;
  bool klu_btf = true;
  /// Reduced: the sparse LU of the reduced matrix (core/linalg/sparse_lu.hpp).
  linalg::LuBackend sparse_lu = linalg::LuBackend::Auto;
  /// The modified-Newton policy (docs/performance.md "The Newton policy"). IDAS re-forms and
  /// refactors the Newton matrix when c_j = α/h has changed by more than this fraction since the
  /// last factorization (IDASetDeltaCjLSetup; SUNDIALS' default 0.25), besides after a failed
  /// Newton iteration.
  double jacobian_refresh = 0.25;
  /// Newton iterations per step before the step counts as a convergence failure
  /// (IDASetMaxNonlinIters; SUNDIALS' default 4).
  int max_newton_iterations = 4;
};

struct IdaStats {
  long steps = 0, residual_evals = 0, jacobian_evals = 0, nonlinear_iterations = 0, nonlinear_failures = 0,
       error_test_failures = 0, root_evals = 0;
  int last_order = 0;
  double last_step = 0.0;
  double current_time = 0.0;  ///< IDAS's internal time t_n (may lie beyond the last returned t)
  /// Wall time (s) spent in the residual, the Jacobian, the KLU factorization (linear solver
  /// setup) and the KLU solves since the start; the rest of a run is IDAS's own work.
  double residual_seconds = 0.0, jacobian_seconds = 0.0, factorization_seconds = 0.0, solve_seconds = 0.0;

  /// Adds the counters and times of another run (an integrator before a restart); the last
  /// order, step and time are this run's and stay.
  void add_counts(const IdaStats& o) {
    steps += o.steps;
    residual_evals += o.residual_evals;
    jacobian_evals += o.jacobian_evals;
    nonlinear_iterations += o.nonlinear_iterations;
    nonlinear_failures += o.nonlinear_failures;
    error_test_failures += o.error_test_failures;
    root_evals += o.root_evals;
    residual_seconds += o.residual_seconds;
    jacobian_seconds += o.jacobian_seconds;
    factorization_seconds += o.factorization_seconds;
    solve_seconds += o.solve_seconds;
  }
};

struct IdaStep {
  enum class Status { Reached, Root, Failed } status = Status::Reached;
  double t = 0.0;
  std::vector<int> roots_found;  ///< for Status::Root: per root function, ±1 if it crossed (sign: direction), else 0 (IDAGetRootInfo)
  std::string message;           ///< for Failed: IDAS's flag name and text, time and step size
};

class IdaIntegrator {
 public:
  /// y0, yp0 must be consistent (F(t0, y0, yp0) ≈ 0); the caller computes them (docs/theory/dae_formulations.md §3).
  /// Throws std::invalid_argument for sizes or options out of range, std::runtime_error (naming
  /// the SUNDIALS function and its return code) if SUNDIALS cannot be set up. `system` must
  /// outlive the integrator.
  IdaIntegrator(DaeSystem& system, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                const IdaOptions& options);
  ~IdaIntegrator();  // frees all SUNDIALS memory (also when the constructor throws)
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  /// Integrates to tout, stopping early at a root or on failure, with the semantics of IDASolve's
  /// IDA_NORMAL task: the internal steps do not depend on the output times (no stop time is set),
  /// y, y' at tout are interpolated from the step that passed tout, and roots are reported in
  /// time order, each once, including those found in a step that passed an earlier tout.
  /// Implemented as a loop over IDA_ONE_STEP calls so that on_step sees every internal step.
  /// Never throws for a solver failure: returns Status::Failed with the message; y()/yp() are then
  /// the last good state (IDAS's last successful step) and t() its time; later calls fail at once.
  /// Throws std::invalid_argument if tout lies before t().
  IdaStep advance_to(double tout);
  /// The integrator will not step past `tstop` (IDASetStopTime): a load kink or jump there is not
  /// stepped over. Cleared by IDAS once reached.
  void set_stop_time(double tstop);

  const Eigen::VectorXd& y() const;
  const Eigen::VectorXd& yp() const;
  double t() const;
  IdaStats stats() const;
  /// IDAS warnings (e.g. "t + h = t on the next step") collected so far, the first 100; library
  /// code does not print them.
  const std::vector<std::string>& warnings() const;

  /// Called after each internal step with (t_n, h used, order used), e.g. for a progress line.
  /// May be set or cleared at any time; it does not change the computation.
  std::function<void(double t, double h, int order)> on_step;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Where jacobian_check found its largest discrepancy.
struct JacobianCheckWorst {
  int row = -1, col = -1;
  double analytic = 0.0, finite_difference = 0.0, relative = 0.0;
};

/// Compares system.jacobian() at (t, cj, y, yp) with central differences of system.residual():
/// column j of ∂F/∂y + cj ∂F/∂y' by perturbing y_j and yp_j separately with steps
/// δ = 6e-6 · max(1, |value|) (≈ ∛ε, balancing truncation against round-off). Every entry of the
/// dense n × n comparison counts, so a difference quotient outside jacobian_pattern() is caught.
/// The relative difference of entry (i, j) is |J_ij − D_ij| / max(|J_ij|, |D_ij|, 1e-3 · max_k |J_ik|,
/// 1e-300): entries far below their row's scale are compared against that scale. Returns the
/// maximum over all entries (and where, in *worst). Costs 4 · size() residual evaluations.
double jacobian_check(DaeSystem& system, double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                      JacobianCheckWorst* worst = nullptr);

}  // namespace spinflate::integrators
