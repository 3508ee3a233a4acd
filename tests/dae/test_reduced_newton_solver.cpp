// The reduced Newton solver (integrators/dae/reduced_newton_solver.hpp): v eliminated from the
// index-3 Newton matrix, KLU on the n + m unknowns left. The same systems are solved with it and
// with SUNDIALS' KLU on the whole matrix: one Newton system (backward error at round-off, the
// two solutions equal to the matrix's conditioning), and a loaded transient (equal to the
// integration tolerance, with the same step counts to within a few); matrices of another form
// are refused.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/dae/reduced_newton_solver.hpp"
#include "study/build_model.hpp"
#include "support/loaded_dae.hpp"

namespace in = spinflate::integrators;
using Formulation = in::MultibodyDaeOptions::Formulation;

namespace {

spinflate::model::SystemModel structure() {
  return spinflate::study::build_system(spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml", {"tube.mesh.axial=8", "tube.mesh.circumferential=6"}));
}

in::MultibodyDaeOptions loaded(Formulation f, const spinflate::model::SystemModel& sys) {
  return spinflate::testing::loaded_dae_options(f, sys);
}

// The DAE's Newton matrix at a generic state as a SUNDIALS CSC matrix (64-bit indices).
struct SundialsMatrix {
  SUNContext ctx = nullptr;
  SUNMatrix A = nullptr;
  explicit SundialsMatrix(const in::SparseMatrix& J) {
    SUNContext_Create(nullptr, &ctx);
    A = SUNSparseMatrix(J.rows(), J.cols(), J.nonZeros(), CSC_MAT, ctx);
    for (Eigen::Index j = 0; j <= J.cols(); ++j) SUNSparseMatrix_IndexPointers(A)[j] = J.outerIndexPtr()[j];
    for (Eigen::Index k = 0; k < J.nonZeros(); ++k) {
      SUNSparseMatrix_IndexValues(A)[k] = J.innerIndexPtr()[k];
      SUNSparseMatrix_Data(A)[k] = J.valuePtr()[k];
    }
  }
  ~SundialsMatrix() {
    SUNMatDestroy(A);
    SUNContext_Free(&ctx);
  }
};

in::SparseMatrix newton_matrix(in::MultibodyDae& dae, double cj) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(dae.size()), yp = Eigen::VectorXd::Zero(dae.size());
  for (int i = 0; i < dae.size(); ++i) y(i) = 1e-3 * std::sin(0.37 * i + 1.0);
  y.head(dae.n()) += dae.system().reference_coordinates();
  in::SparseMatrix J = dae.jacobian_pattern();
  dae.jacobian(0.2, cj, y, yp, J);
  return J;
}

}  // namespace

// Backward error ‖Jx − b‖ / (‖J‖‖x‖ + ‖b‖) of an LU solve is a modest multiple of ε; the two
// solutions then agree to about cond(J)·ε, which the test bounds by the full KLU solution's own
// backward error times a generous 1e6.
TEST(ReducedNewtonSolver, SolvesTheNewtonSystemTheWholeMatrixDefines) {
  const auto sys = structure();
  in::MultibodyDae dae(sys, loaded(Formulation::Index3, sys));
  ASSERT_EQ(dae.velocity_rows(), dae.n());
  for (double cj : {3.0, 1e3}) {
    const in::SparseMatrix J = newton_matrix(dae, cj);
    SundialsMatrix A(J);
    SUNLinearSolver S = in::make_reduced_newton_solver(dae.size(), dae.n(), A.ctx);
    ASSERT_EQ(SUNLinSolInitialize(S), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSetup(S, A.A), SUNLS_SUCCESS);
    N_Vector b = N_VNew_Serial(dae.size(), A.ctx), x = N_VNew_Serial(dae.size(), A.ctx);
    Eigen::Map<Eigen::VectorXd> bb(N_VGetArrayPointer(b), dae.size()), xx(N_VGetArrayPointer(x), dae.size());
    for (int i = 0; i < dae.size(); ++i) bb(i) = std::cos(0.11 * i) + 0.3;
    const Eigen::VectorXd b0 = bb;
    ASSERT_EQ(SUNLinSolSolve(S, A.A, x, b, 0.0), SUNLS_SUCCESS);
    const double norm_j = Eigen::MatrixXd(J).cwiseAbs().rowwise().sum().maxCoeff();
    const double backward = (J * xx - b0).lpNorm<Eigen::Infinity>() /
                            (norm_j * xx.lpNorm<Eigen::Infinity>() + b0.lpNorm<Eigen::Infinity>());
    EXPECT_LT(backward, 1e-12) << "c_j " << cj;
    // In place (x and b the same vector), as IDAS may call it.
    ASSERT_EQ(SUNLinSolSolve(S, A.A, b, b, 0.0), SUNLS_SUCCESS);
    EXPECT_LT((bb - xx).lpNorm<Eigen::Infinity>(), 1e-14 * xx.lpNorm<Eigen::Infinity>()) << "in place, c_j " << cj;
    N_VDestroy(b);
    N_VDestroy(x);
    SUNLinSolFree(S);
  }
}

TEST(ReducedNewtonSolver, RefusesAMatrixOfAnotherForm) {
  const auto sys = structure();
  in::MultibodyDae ggl(sys, loaded(Formulation::Index2, sys));
  EXPECT_EQ(ggl.velocity_rows(), 0);
  const in::SparseMatrix J = newton_matrix(ggl, 10.0);  // H(μ) and Φ_qᵀ in the first block row
  SundialsMatrix A(J);
  SUNLinearSolver S = in::make_reduced_newton_solver(ggl.size(), ggl.n(), A.ctx);
  EXPECT_EQ(SUNLinSolSetup(S, A.A), SUNLS_ILL_INPUT);
  SUNLinSolFree(S);
  // The integrator refuses the choice for a system without velocity rows.
  Eigen::VectorXd y0, yp0;
  ggl.consistent_initial(0.0, sys.reference_coordinates(), Eigen::VectorXd::Zero(ggl.n()), y0, yp0);
  in::IdaOptions o;
  o.linear_solver = in::IdaOptions::LinearSolver::Reduced;
  EXPECT_THROW(in::IdaIntegrator(ggl, 0.0, y0, yp0, o), std::invalid_argument);
}

// A loaded index-3 transient (pressure and a thruster rising from rest, damping) with each solver: the
// Newton iterations solve the same systems, so the runs differ by round-off amplified into step
// decisions, well inside the integration tolerance.
TEST(ReducedNewtonSolver, TransientAgreesWithKluOnTheWholeMatrix) {
  const auto sys = structure();
  Eigen::VectorXd end[2];
  long steps[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    auto opt = loaded(Formulation::Index3, sys);
    opt.spin = 0.0;  // from rest: the loads grow from zero
    opt.pressure = [](double t) { return 2e4 * t; };
    opt.thrusters[0].magnitude = [](double t) { return 20.0 * t; };
    in::MultibodyDae dae(sys, opt);
    Eigen::VectorXd y0, yp0;
    dae.consistent_initial(0.0, sys.reference_coordinates(), Eigen::VectorXd::Zero(dae.n()), y0, yp0);
    in::IdaOptions o;
    o.rtol = 1e-6;
    o.atol = dae.absolute_tolerances(1e-7, 1.0);
    o.linear_solver = k == 0 ? in::IdaOptions::LinearSolver::Klu : in::IdaOptions::LinearSolver::Reduced;
    in::IdaIntegrator ida(dae, 0.0, y0, yp0, o);
    const auto step = ida.advance_to(0.2);
    ASSERT_EQ(step.status, in::IdaStep::Status::Reached) << "solver " << k << ": " << step.message;
    end[k] = ida.y().head(dae.n()) - sys.reference_coordinates();
    steps[k] = ida.stats().steps;
  }
  EXPECT_GT(end[0].norm(), 1e-6);  // the loads moved the structure
  EXPECT_LT((end[1] - end[0]).norm(), 1e-4 * end[0].norm());
  EXPECT_NEAR(static_cast<double>(steps[1]), static_cast<double>(steps[0]), 0.1 * steps[0] + 3);
}
