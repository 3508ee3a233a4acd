#include "integrators/dae/ida_integrator.hpp"

#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>

#include "integrators/dae/reduced_newton_solver.hpp"
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace spinflate::integrators {

namespace {

/// Throws std::runtime_error naming the SUNDIALS function and its return code.
void check_flag(int flag, const char* function) {
  if (flag < 0) {
    std::ostringstream os;
    os << function << " failed with code " << flag;
    throw std::runtime_error(os.str());
  }
}

template <class T>
T* check_ptr(T* ptr, const char* function) {
  if (ptr == nullptr) throw std::runtime_error(std::string(function) + " returned NULL");
  return ptr;
}

/// IDAGetReturnFlagName's name (it mallocs the string; freed here).
std::string flag_name(int flag) {
  char* name = IDAGetReturnFlagName(flag);
  std::string s = name != nullptr ? name : "IDA_UNKNOWN";
  std::free(name);
  return s;
}

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// "<text><t>" with t to 10 digits: the callbacks' messages name the time they failed at.
std::string at_time(const std::string& text, double t) {
  std::ostringstream os;
  os.precision(10);
  os << text << t;
  return os.str();
}

// Runs the body of an IDAS callback (`what`: residual, jacobian, roots). An exception cannot
// cross IDAS's C frames: it becomes `error` ("<what>() threw at t = …: …") and -1, which stops
// the integration with that message.
template <class Body>
int guarded(std::string& error, const char* what, double t, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    error = at_time(std::string(what) + "() threw at t = ", t) + ": " + e.what();
  } catch (...) {
    error = at_time(std::string(what) + "() threw a non-standard exception at t = ", t);
  }
  return -1;
}

using Clock = std::chrono::steady_clock;

/// Adds the wall time since construction to `total` (s) on destruction.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total), start_(Clock::now()) {}
  ~ScopedTimer() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  Clock::time_point start_;
};

/// Content of the timing SUNLinearSolver: a thin generic solver (SUNLinSolNewEmpty) whose ops
/// forward to the KLU solver `inner` and time its setup (numeric factorization/refactorization)
/// and solve. KLU's own content is left alone; the timer's content lives in IdaIntegrator::Impl,
/// so the wrapper holds no memory of its own besides the ops table (freed by SUNLinSolFreeEmpty).
struct TimedLinearSolver {
  SUNLinearSolver inner = nullptr;
  double setup_seconds = 0.0;
  double solve_seconds = 0.0;
};

TimedLinearSolver& timed(SUNLinearSolver S) { return *static_cast<TimedLinearSolver*>(S->content); }

SUNLinearSolver_Type timed_gettype(SUNLinearSolver S) { return SUNLinSolGetType(timed(S).inner); }
SUNLinearSolver_ID timed_getid(SUNLinearSolver S) { return SUNLinSolGetID(timed(S).inner); }
int timed_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(timed(S).inner); }
int timed_setup(SUNLinearSolver S, SUNMatrix A) {
  TimedLinearSolver& c = timed(S);
  ScopedTimer timer(c.setup_seconds);
  return SUNLinSolSetup(c.inner, A);
}
int timed_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol) {
  TimedLinearSolver& c = timed(S);
  ScopedTimer timer(c.solve_seconds);
  return SUNLinSolSolve(c.inner, A, x, b, tol);
}
sunindextype timed_lastflag(SUNLinearSolver S) { return SUNLinSolLastFlag(timed(S).inner); }
int timed_space(SUNLinearSolver S, long int* lenrw, long int* leniw) {
  return SUNLinSolSpace(timed(S).inner, lenrw, leniw);
}
// Frees the wrapper only; the inner KLU solver is freed by its owner (IdaIntegrator::Impl).
int timed_free(SUNLinearSolver S) {
  if (S != nullptr) SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

/// The timing wrapper around `inner` (a direct, matrix-based solver such as KLU). Only the ops
/// the inner solver has are installed: IDAS tests for the presence of setatimes,
/// setpreconditioner etc. KLU has none of the iterative ones, and neither does the wrapper.
SUNLinearSolver make_timed_linear_solver(SUNLinearSolver inner, TimedLinearSolver& content, SUNContext ctx) {
  const SUNLinearSolver_Ops in = inner->ops;
  if (in->gettype == nullptr || in->solve == nullptr || in->setatimes != nullptr || in->setpreconditioner != nullptr ||
      in->setscalingvectors != nullptr || in->setzeroguess != nullptr || in->numiters != nullptr ||
      in->resnorm != nullptr || in->resid != nullptr)
    throw std::runtime_error("timing linear solver: the inner solver is not a plain direct solver");
  SUNLinearSolver S = check_ptr(SUNLinSolNewEmpty(ctx), "SUNLinSolNewEmpty");
  content.inner = inner;
  S->content = &content;
  S->ops->gettype = timed_gettype;
  if (in->getid != nullptr) S->ops->getid = timed_getid;
  if (in->initialize != nullptr) S->ops->initialize = timed_initialize;
  if (in->setup != nullptr) S->ops->setup = timed_setup;
  S->ops->solve = timed_solve;
  if (in->lastflag != nullptr) S->ops->lastflag = timed_lastflag;
  if (in->space != nullptr) S->ops->space = timed_space;
  S->ops->free = timed_free;
  return S;
}

}  // namespace

struct IdaIntegrator::Impl {
  DaeSystem& system;
  IdaIntegrator& owner;
  int n = 0;
  int n_roots = 0;

  // SUNDIALS objects, freed in reverse order of creation by ~Impl (also after a partial setup).
  SUNContext ctx = nullptr;
  N_Vector nv_y = nullptr, nv_yp = nullptr, nv_id = nullptr, nv_atol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS_klu = nullptr;  // the KLU solver
  SUNLinearSolver LS = nullptr;      // the timing wrapper around LS_klu, given to IDAS
  void* mem = nullptr;
  TimedLinearSolver ls_timing;       // LS's content: LS_klu and the KLU setup/solve times

  // Wall time (s) in the residual and Jacobian callbacks.
  double residual_seconds = 0.0, jacobian_seconds = 0.0;

  // The returned state and work buffers for the callbacks (no allocation per call).
  Eigen::VectorXd y, yp;
  double t = 0.0;
  Eigen::VectorXd wy, wyp, wr;
  SparseMatrix J;
  std::vector<sunindextype> pattern_outer, pattern_inner;

  long max_steps = 0;
  long reported_steps = 0;  // IDAS steps already passed to on_step

  // A root found in a step that passed the requested tout: delivered by a later advance_to.
  bool pending_root = false;
  double pending_t = 0.0;
  Eigen::VectorXd pending_y, pending_yp;
  std::vector<int> pending_info;
  // After IDA_ROOT_RETURN the rest of that step must be searched for further roots (the next
  // IDASolve call does so without stepping) before interpolating inside it.
  bool resume = false;
  bool stepped = false;  // at least one internal step taken (t_n > t0)
  bool failed = false;
  std::string failure;

  std::string callback_error;  // the last callback failure, for the failure message
  std::string ida_error;       // the last IDAS error text (error handler)
  std::vector<std::string> warnings;

  Impl(DaeSystem& sys, IdaIntegrator& own) : system(sys), owner(own) {}
  ~Impl() {
    if (mem != nullptr) IDAFree(&mem);
    if (LS != nullptr) SUNLinSolFree(LS);
    if (LS_klu != nullptr) SUNLinSolFree(LS_klu);
    if (A != nullptr) SUNMatDestroy(A);
    for (N_Vector v : {nv_atol, nv_id, nv_yp, nv_y})
      if (v != nullptr) N_VDestroy(v);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  Eigen::Map<Eigen::VectorXd> map(N_Vector v) const { return {N_VGetArrayPointer(v), n}; }

  std::string describe_time() const {
    double tcur = 0.0, hcur = 0.0, hlast = 0.0;
    IDAGetCurrentTime(mem, &tcur);
    IDAGetCurrentStep(mem, &hcur);
    IDAGetLastStep(mem, &hlast);
    std::ostringstream os;
    os.precision(10);
    os << "t_n = " << tcur << ", last step h = " << hlast << ", next step h = " << hcur;
    return os.str();
  }

  /// Passes a new internal step to on_step; false if IDASolve returned without stepping.
  bool report_steps() {
    long nst = 0;
    IDAGetNumSteps(mem, &nst);
    if (nst == reported_steps) return false;
    reported_steps = nst;
    stepped = true;
    if (owner.on_step) {
      double tn = 0.0, h = 0.0;
      int order = 0;
      IDAGetCurrentTime(mem, &tn);
      IDAGetLastStep(mem, &h);
      IDAGetLastOrder(mem, &order);
      owner.on_step(tn, h, order);
    }
    return true;
  }

  // IDAS keeps stepping when t + h = t (it only warns): after kMaxTinySteps such steps in a row
  // (e.g. a residual that fails, recoverably, for every t beyond some time) the run has stalled.
  static constexpr int kMaxTinySteps = 10;
  int tiny_steps = 0;
  bool step_underflow() {
    double tn = 0.0, h = 0.0;
    IDAGetCurrentTime(mem, &tn);
    IDAGetLastStep(mem, &h);
    tiny_steps = std::abs(h) <= 10.0 * 2.220446049250313e-16 * std::abs(tn) ? tiny_steps + 1 : 0;
    return tiny_steps >= kMaxTinySteps;
  }

  // y, y' at tout from the last step's interpolant (IDAGetDky, orders 0 and 1).
  bool interpolate(double tout, std::string& why) {
    int f0 = IDAGetDky(mem, tout, 0, nv_y);
    int f1 = f0 == IDA_SUCCESS ? IDAGetDky(mem, tout, 1, nv_yp) : f0;
    if (f1 != IDA_SUCCESS) {
      why = "IDAGetDky(t = " + std::to_string(tout) + ") failed: " + flag_name(f1);
      return false;
    }
    y = map(nv_y);
    yp = map(nv_yp);
    t = tout;
    return true;
  }

  // C callbacks (IDAS → DaeSystem); exceptions never cross them.
  static int residual_fn(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user_data);
  static int jacobian_fn(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix Jac,
                         void* user_data, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);
  static int root_fn(sunrealtype t, N_Vector yy, N_Vector yp, sunrealtype* gout, void* user_data);
  static void error_handler(int error_code, const char* module, const char* function, char* msg, void* user_data);

  IdaStep fail(std::string message) {
    failed = true;
    failure = std::move(message);
    IdaStep step;
    step.status = IdaStep::Status::Failed;
    step.t = t;
    step.message = failure;
    return step;
  }
};

int IdaIntegrator::Impl::residual_fn(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user_data) {
  auto* d = static_cast<Impl*>(user_data);
  ScopedTimer timer(d->residual_seconds);
  return guarded(d->callback_error, "residual", t, [&] {
    d->wy = d->map(yy);
    d->wyp = d->map(yp);
    d->wr.setZero();
    d->system.residual(t, d->wy, d->wyp, d->wr);
    if (d->wr.size() != d->n) {
      d->callback_error = "residual() resized r to " + std::to_string(d->wr.size()) + " entries (expected " +
                          std::to_string(d->n) + ")";
      d->wr.resize(d->n);
      return -1;
    }
    if (!all_finite(d->wr)) {
      d->callback_error = at_time("residual() returned a non-finite value at t = ", t);
      return 1;  // recoverable: IDAS retries with a smaller step
    }
    d->map(rr) = d->wr;
    return 0;
  });
}

int IdaIntegrator::Impl::jacobian_fn(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector /*rr*/, SUNMatrix Jac,
                void* user_data, N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  auto* d = static_cast<Impl*>(user_data);
  ScopedTimer timer(d->jacobian_seconds);
  return guarded(d->callback_error, "jacobian", t, [&] {
    d->wy = d->map(yy);
    d->wyp = d->map(yp);
    d->system.jacobian(t, cj, d->wy, d->wyp, d->J);
    const SparseMatrix& J = d->J;
    const auto nnz = static_cast<sunindextype>(d->pattern_inner.size());
    bool same = J.isCompressed() && J.rows() == d->n && J.cols() == d->n && J.nonZeros() == nnz;
    for (int j = 0; same && j <= d->n; ++j) same = J.outerIndexPtr()[j] == d->pattern_outer[j];
    for (sunindextype k = 0; same && k < nnz; ++k) same = J.innerIndexPtr()[k] == d->pattern_inner[k];
    if (!same) {
      d->callback_error = "jacobian() changed the pattern of jacobian_pattern() (or left J uncompressed)";
      return -1;
    }
    // SUNMatZero (called by IDAS before this function) clears the index arrays too: refill them.
    std::copy(d->pattern_outer.begin(), d->pattern_outer.end(), SUNSparseMatrix_IndexPointers(Jac));
    std::copy(d->pattern_inner.begin(), d->pattern_inner.end(), SUNSparseMatrix_IndexValues(Jac));
    sunrealtype* data = SUNSparseMatrix_Data(Jac);
    const double* values = J.valuePtr();
    bool finite = true;
    for (sunindextype k = 0; k < nnz; ++k) {
      data[k] = values[k];
      finite = finite && std::isfinite(values[k]);
    }
    if (!finite) {
      d->callback_error = at_time("jacobian() returned a non-finite value at t = ", t);
      return 1;
    }
    return 0;
  });
}

int IdaIntegrator::Impl::root_fn(sunrealtype t, N_Vector yy, N_Vector yp, sunrealtype* gout, void* user_data) {
  auto* d = static_cast<Impl*>(user_data);
  return guarded(d->callback_error, "roots", t, [&] {
    d->wy = d->map(yy);
    d->wyp = d->map(yp);
    Eigen::Map<Eigen::VectorXd> g(gout, d->n_roots);
    d->system.roots(t, d->wy, d->wyp, g);
    return 0;
  });
}

void IdaIntegrator::Impl::error_handler(int error_code, const char* module, const char* function, char* msg, void* user_data) {
  auto* d = static_cast<Impl*>(user_data);
  std::string text = std::string(module ? module : "") + "/" + (function ? function : "") + ": " + (msg ? msg : "");
  if (error_code < 0) {
    d->ida_error = std::move(text);
  } else if (d->warnings.size() < 100) {
    d->warnings.push_back(std::move(text));
  }
}

IdaIntegrator::IdaIntegrator(DaeSystem& system, double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0,
                             const IdaOptions& options)
    : impl_(std::make_unique<Impl>(system, *this)) {
  Impl& d = *impl_;
  d.n = system.size();
  const int n = d.n;
  auto bad = [](const std::string& what) { throw std::invalid_argument("IdaIntegrator: " + what); };
  if (n <= 0) bad("system size " + std::to_string(n) + " (must be positive)");
  if (y0.size() != n || yp0.size() != n)
    bad("y0 has " + std::to_string(y0.size()) + " and yp0 " + std::to_string(yp0.size()) +
        " entries; the system has " + std::to_string(n));
  if (!y0.allFinite() || !yp0.allFinite()) bad("y0 or yp0 is not finite");
  if (!(options.rtol > 0.0)) bad("rtol = " + std::to_string(options.rtol) + " (must be > 0)");
  if (options.atol.size() != 0 && options.atol.size() != n)
    bad("atol has " + std::to_string(options.atol.size()) + " entries (0 or " + std::to_string(n) + " allowed)");
  if (options.atol.size() == n && !(options.atol.array() > 0.0).all()) bad("atol must be positive everywhere");
  if (options.max_order < 1 || options.max_order > 5)
    bad("max_order = " + std::to_string(options.max_order) + " (allowed 1..5)");
  if (!(options.max_step >= 0.0)) bad("max_step = " + std::to_string(options.max_step) + " (must be >= 0)");
  if (!(options.min_step >= 0.0)) bad("min_step = " + std::to_string(options.min_step) + " (must be >= 0)");
  if (!(options.initial_step >= 0.0)) bad("initial_step = " + std::to_string(options.initial_step) + " (must be >= 0)");
  if (options.max_steps < 1) bad("max_steps = " + std::to_string(options.max_steps) + " (must be >= 1)");
  const Eigen::VectorXd mask = system.differential_mask();
  if (mask.size() != n) bad("differential_mask() has " + std::to_string(mask.size()) + " entries");
  for (int i = 0; i < n; ++i)
    if (mask[i] != 0.0 && mask[i] != 1.0) bad("differential_mask()[" + std::to_string(i) + "] is neither 0 nor 1");
  const SparseMatrix& pattern = system.jacobian_pattern();
  if (pattern.rows() != n || pattern.cols() != n || !pattern.isCompressed())
    bad("jacobian_pattern() must be a compressed " + std::to_string(n) + " x " + std::to_string(n) + " matrix");
  d.n_roots = system.n_roots();
  if (d.n_roots < 0) bad("n_roots() = " + std::to_string(d.n_roots));

  d.y = y0;
  d.yp = yp0;
  d.t = t0;
  d.wy.resize(n);
  d.wyp.resize(n);
  d.wr.resize(n);
  d.J = pattern;
  d.pattern_outer.assign(pattern.outerIndexPtr(), pattern.outerIndexPtr() + n + 1);
  d.pattern_inner.assign(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros());
  d.max_steps = options.max_steps;

  check_flag(SUNContext_Create(nullptr, &d.ctx), "SUNContext_Create");
  d.nv_y = check_ptr(N_VNew_Serial(n, d.ctx), "N_VNew_Serial");
  d.nv_yp = check_ptr(N_VNew_Serial(n, d.ctx), "N_VNew_Serial");
  d.nv_id = check_ptr(N_VNew_Serial(n, d.ctx), "N_VNew_Serial");
  d.nv_atol = check_ptr(N_VNew_Serial(n, d.ctx), "N_VNew_Serial");
  d.map(d.nv_y) = y0;
  d.map(d.nv_yp) = yp0;
  d.map(d.nv_id) = mask;
  if (options.atol.size() == n)
    d.map(d.nv_atol) = options.atol;
  else
    d.map(d.nv_atol).setConstant(1e-8);

  // KLU needs at least one stored entry; an empty pattern is a singular Newton matrix anyway.
  const auto nnz = std::max<sunindextype>(1, static_cast<sunindextype>(pattern.nonZeros()));
  d.A = check_ptr(SUNSparseMatrix(n, n, nnz, CSC_MAT, d.ctx), "SUNSparseMatrix");
  std::copy(d.pattern_outer.begin(), d.pattern_outer.end(), SUNSparseMatrix_IndexPointers(d.A));
  std::copy(d.pattern_inner.begin(), d.pattern_inner.end(), SUNSparseMatrix_IndexValues(d.A));
  if (options.linear_solver == IdaOptions::LinearSolver::Reduced) {
    const int nv = system.velocity_rows();
    if (nv <= 0) throw std::invalid_argument("IdaIntegrator: the reduced linear solver needs a system with velocity rows");
    d.LS_klu = make_reduced_newton_solver(n, nv, d.ctx, options.sparse_lu);
  } else {
    d.LS_klu = check_ptr(SUNLinSol_KLU(d.nv_y, d.A, d.ctx), "SUNLinSol_KLU");
    SUNLinSol_KLUGetCommon(d.LS_klu)->btf = options.klu_btf ? 1 : 0;  // read by the first klu_analyze
  }
  // IDAS sees a thin wrapper that times KLU's setup (factorization) and solves (IdaStats).
  d.LS = make_timed_linear_solver(d.LS_klu, d.ls_timing, d.ctx);

  d.mem = check_ptr(IDACreate(d.ctx), "IDACreate");
  check_flag(IDASetErrHandlerFn(d.mem, Impl::error_handler, &d), "IDASetErrHandlerFn");
  check_flag(IDAInit(d.mem, Impl::residual_fn, t0, d.nv_y, d.nv_yp), "IDAInit");
  check_flag(IDASVtolerances(d.mem, options.rtol, d.nv_atol), "IDASVtolerances");
  check_flag(IDASetUserData(d.mem, &d), "IDASetUserData");
  check_flag(IDASetLinearSolver(d.mem, d.LS, d.A), "IDASetLinearSolver");
  check_flag(IDASetJacFn(d.mem, Impl::jacobian_fn), "IDASetJacFn");
  check_flag(IDASetId(d.mem, d.nv_id), "IDASetId");
  check_flag(IDASetSuppressAlg(d.mem, options.suppress_algebraic ? SUNTRUE : SUNFALSE), "IDASetSuppressAlg");
  check_flag(IDASetMaxOrd(d.mem, options.max_order), "IDASetMaxOrd");
  if (options.max_step > 0.0) check_flag(IDASetMaxStep(d.mem, options.max_step), "IDASetMaxStep");
  if (options.min_step > 0.0) check_flag(IDASetMinStep(d.mem, options.min_step), "IDASetMinStep");
  if (options.initial_step > 0.0) check_flag(IDASetInitStep(d.mem, options.initial_step), "IDASetInitStep");
  check_flag(IDASetMaxNumSteps(d.mem, options.max_steps), "IDASetMaxNumSteps");
  check_flag(IDASetDeltaCjLSetup(d.mem, options.jacobian_refresh), "IDASetDeltaCjLSetup");
  check_flag(IDASetMaxNonlinIters(d.mem, options.max_newton_iterations), "IDASetMaxNonlinIters");
  if (d.n_roots > 0) {
    check_flag(IDARootInit(d.mem, d.n_roots, Impl::root_fn), "IDARootInit");
    d.pending_info.resize(d.n_roots);
  }
}

IdaIntegrator::~IdaIntegrator() = default;

void IdaIntegrator::set_stop_time(double tstop) {
  if (!(tstop > impl_->t)) throw std::invalid_argument("IdaIntegrator::set_stop_time: tstop must lie after t");
  if (IDASetStopTime(impl_->mem, tstop) != IDA_SUCCESS)
    throw std::runtime_error("IdaIntegrator::set_stop_time: IDASetStopTime failed");
}

IdaStep IdaIntegrator::advance_to(double tout) {
  Impl& d = *impl_;
  if (d.failed) {
    IdaStep step;
    step.status = IdaStep::Status::Failed;
    step.t = d.t;
    step.message = "an earlier advance_to failed: " + d.failure;
    return step;
  }
  if (!std::isfinite(tout) || tout < d.t) {
    std::ostringstream os;
    os.precision(17);
    os << "IdaIntegrator::advance_to: tout = " << tout << " lies before t = " << d.t;
    throw std::invalid_argument(os.str());
  }
  if (tout == d.t && !d.pending_root) {
    IdaStep step;
    step.t = d.t;
    return step;
  }

  const long steps_at_start = d.reported_steps;
  d.callback_error.clear();  // the message names the last callback failure of this call
  for (;;) {
    if (d.pending_root) {
      if (d.pending_t <= tout) {
        d.pending_root = false;
        d.t = d.pending_t;
        d.y = d.pending_y;
        d.yp = d.pending_yp;
        IdaStep step;
        step.status = IdaStep::Status::Root;
        step.t = d.t;
        step.roots_found = d.pending_info;
        return step;
      }
      // The root lies beyond tout inside the last step: tout is inside it too.
      std::string why;
      if (!d.interpolate(tout, why)) return d.fail(why);
      IdaStep step;
      step.t = tout;
      return step;
    }
    if (d.stepped && !d.resume) {
      double tn = 0.0;
      IDAGetCurrentTime(d.mem, &tn);
      if (tn >= tout) {
        std::string why;
        if (!d.interpolate(tout, why)) return d.fail(why);
        IdaStep step;
        step.t = tout;
        return step;
      }
    }
    if (d.reported_steps - steps_at_start >= d.max_steps) {
      std::ostringstream os;
      os.precision(10);
      os << "IDA_TOO_MUCH_WORK: " << d.max_steps << " internal steps taken before reaching t = " << tout;
      if (!d.callback_error.empty()) os << "; last callback failure: " << d.callback_error;
      os << "; " << d.describe_time();
      return d.fail(os.str());
    }

    d.ida_error.clear();
    double tret = d.t;
    const int flag = IDASolve(d.mem, tout, &tret, d.nv_y, d.nv_yp, IDA_ONE_STEP);
    d.resume = false;
    if (flag < 0) {
      std::ostringstream os;
      os.precision(10);
      os << flag_name(flag) << " (" << flag << ")";
      if (!d.ida_error.empty()) os << ": " << d.ida_error;
      if (!d.callback_error.empty()) os << "; last callback failure: " << d.callback_error;
      os << "; " << d.describe_time();
      // IDASolve leaves the solution at its last successful step t_n in yret.
      if (d.map(d.nv_y).allFinite() && d.map(d.nv_yp).allFinite() && tret >= d.t) {
        d.t = tret;
        d.y = d.map(d.nv_y);
        d.yp = d.map(d.nv_yp);
      }
      return d.fail(os.str());
    }
    // An exception from on_step propagates (it is not a solver failure).
    if (d.report_steps() && d.step_underflow()) {
      std::ostringstream os;
      os << "step size underflow: " << Impl::kMaxTinySteps << " steps in a row with h <= 10 eps |t| (t + h = t)";
      if (!d.callback_error.empty()) os << "; last callback failure: " << d.callback_error;
      os << "; " << d.describe_time();
      d.t = tret;
      d.y = d.map(d.nv_y);
      d.yp = d.map(d.nv_yp);
      return d.fail(os.str());
    }
    if (flag == IDA_ROOT_RETURN) {
      d.resume = true;
      IDAGetRootInfo(d.mem, d.pending_info.data());
      if (tret <= tout) {
        d.t = tret;
        d.y = d.map(d.nv_y);
        d.yp = d.map(d.nv_yp);
        IdaStep step;
        step.status = IdaStep::Status::Root;
        step.t = tret;
        step.roots_found = d.pending_info;
        return step;
      }
      d.pending_root = true;
      d.pending_t = tret;
      d.pending_y = d.map(d.nv_y);
      d.pending_yp = d.map(d.nv_yp);
    }
  }
}

const Eigen::VectorXd& IdaIntegrator::y() const { return impl_->y; }
const Eigen::VectorXd& IdaIntegrator::yp() const { return impl_->yp; }
double IdaIntegrator::t() const { return impl_->t; }
const std::vector<std::string>& IdaIntegrator::warnings() const { return impl_->warnings; }

IdaStats IdaIntegrator::stats() const {
  const Impl& d = *impl_;
  IdaStats s;
  IDAGetNumSteps(d.mem, &s.steps);
  IDAGetNumResEvals(d.mem, &s.residual_evals);
  IDAGetNumJacEvals(d.mem, &s.jacobian_evals);
  IDAGetNumNonlinSolvIters(d.mem, &s.nonlinear_iterations);
  IDAGetNumNonlinSolvConvFails(d.mem, &s.nonlinear_failures);
  IDAGetNumErrTestFails(d.mem, &s.error_test_failures);
  if (d.n_roots > 0) IDAGetNumGEvals(d.mem, &s.root_evals);
  IDAGetLastOrder(d.mem, &s.last_order);
  IDAGetLastStep(d.mem, &s.last_step);
  IDAGetCurrentTime(d.mem, &s.current_time);
  s.residual_seconds = d.residual_seconds;
  s.jacobian_seconds = d.jacobian_seconds;
  s.factorization_seconds = d.ls_timing.setup_seconds;
  s.solve_seconds = d.ls_timing.solve_seconds;
  return s;
}

double jacobian_check(DaeSystem& system, double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                      JacobianCheckWorst* worst) {
  const int n = system.size();
  if (y.size() != n || yp.size() != n)
    throw std::invalid_argument("jacobian_check: y and yp must have size() = " + std::to_string(n) + " entries");
  SparseMatrix J = system.jacobian_pattern();
  system.jacobian(t, cj, y, yp, J);
  if (J.rows() != n || J.cols() != n) throw std::invalid_argument("jacobian_check: jacobian() is not n x n");

  Eigen::VectorXd row_scale = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < J.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(J, j); it; ++it)
      row_scale[it.row()] = std::max(row_scale[it.row()], std::abs(it.value()));

  Eigen::VectorXd yw = y, ypw = yp, rp(n), rm(n), d(n), col(n);
  JacobianCheckWorst w;
  for (int j = 0; j < n; ++j) {
    // ∂F/∂y_j + c_j ∂F/∂ẏ_j by central differences, perturbing y_j, then ẏ_j.
    auto derivative = [&](Eigen::VectorXd& x, double h, bool of_yp) {
      const double x0 = x[j];
      rp.setZero();
      rm.setZero();
      x[j] = x0 + h;
      system.residual(t, of_yp ? y : yw, of_yp ? ypw : yp, rp);
      x[j] = x0 - h;
      system.residual(t, of_yp ? y : yw, of_yp ? ypw : yp, rm);
      x[j] = x0;
      return Eigen::VectorXd((rp - rm) / (2.0 * h));
    };
    d = derivative(yw, 6e-6 * std::max(1.0, std::abs(y[j])), false);
    d += cj * derivative(ypw, 6e-6 * std::max(1.0, std::abs(yp[j])), true);

    col.setZero();
    for (SparseMatrix::InnerIterator it(J, j); it; ++it) col[it.row()] = it.value();
    for (int i = 0; i < n; ++i) {
      const double diff = std::abs(col[i] - d[i]);
      const double scale =
          std::max({std::abs(col[i]), std::abs(d[i]), 1e-3 * row_scale[i], 1e-300});
      const double rel = diff / scale;
      if (!(rel <= w.relative)) {  // also catches NaN
        w = {i, j, col[i], d[i], std::isnan(rel) ? INFINITY : rel};
      }
    }
  }
  if (worst != nullptr) *worst = w;
  return w.relative;
}

}  // namespace spinflate::integrators
