// The one evaluation of the structure (SystemModel::residual_force, add_tangent) and the fixed
// pattern it is assembled into (core/assembly/fixed_pattern.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/assembly/fixed_pattern.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "study/build_model.hpp"
#include "support/structure_scenario.hpp"

namespace {

namespace as = spinflate::assembly;
namespace md = spinflate::model;

md::SystemModel capped_structure() {
  std::string yaml = spinflate::testing::structure_yaml("{type: revolute, axis: [0, 0, 1]}", 6, 6);
  yaml.insert(yaml.find("  ends:"), "  caps: true\n");
  return spinflate::study::build_system(spinflate::scenario::load_scenario_string(yaml, "t.yaml"));
}

// R(q) + Φ_q(q)ᵀλ, whose q-derivative add_tangent assembles (with the Hessian term).
Eigen::VectorXd generalized_residual(const md::SystemModel& sys, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& lambda, const md::LoadState& load) {
  Eigen::VectorXd r;
  sys.residual_force(q, load, r);
  return r + sys.constraint_jacobian(q).transpose() * lambda;
}

}  // namespace

// Every term of the tangent — elastic, wall and cap pressure, centrifugal, Euler, constraint
// Hessian — against central differences of the residual along generic directions. Error budget
// of the difference quotient at step h (q ~ 1 m, deflections ~1e-3 m): truncation h²|R'''|/6 with
// R''' ~ |K|/L² (L ~ the 0.05 m radius, the shortest length of the model), i.e. ~(h/L)²/6 ~ 7e-9
// relative at h = 1e-5 m, plus round-off ε|R|/h ~ 1e-16·|K|·(1 m)/h ~ 1e-11 relative; the
// check allows 1e-6 relative to |K d|.
TEST(SystemEvaluation, TangentIsTheDerivativeOfTheResidualForce) {
  const md::SystemModel sys = capped_structure();
  ASSERT_EQ(sys.caps().size(), 2u);
  const int n = sys.n_coordinates(), m = sys.constraints().n_equations();
  Eigen::VectorXd q = sys.reference_coordinates(), lambda(m);
  for (int i = 0; i < n; ++i) q(i) += 1e-3 * std::sin(0.37 * i + 1.0);
  for (int i = 0; i < m; ++i) lambda(i) = 50.0 * std::cos(0.91 * i);
  const md::LoadState load{3.0, 2.0e4, -0.7};
  const md::SparseMatrix K = sys.tangent(q, lambda, load, true);
  const double h = 1e-5;
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) d(i) = std::sin(1.3 * i * (k + 1) + 0.2 * k);
    d.normalize();
    const Eigen::VectorXd fd = (generalized_residual(sys, q + h * d, lambda, load) -
                                generalized_residual(sys, q - h * d, lambda, load)) / (2.0 * h);
    const Eigen::VectorXd Kd = K * d;
    EXPECT_LT((Kd - fd).norm(), 1e-6 * Kd.norm()) << "direction " << k;
  }
  // Each load term is really there: dropping one changes K·d by more than 10× the bound above,
  // so the difference check would have caught its absence.
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n).normalized();
  const Eigen::VectorXd Kd = K * d;
  for (const md::LoadState other : {md::LoadState{0.0, 2.0e4, -0.7}, md::LoadState{3.0, 0.0, -0.7},
                                    md::LoadState{3.0, 2.0e4, 0.0}})
    EXPECT_GT((sys.tangent(q, lambda, other, true) * d - Kd).norm(), 1e-5 * Kd.norm());
  EXPECT_GT((sys.tangent(q, lambda, load, false) * d - Kd).norm(), 1e-5 * Kd.norm());
}

// tangent() at Ω = Ω̇ = 0 is the stiffness K_T, and the model's constant K_0 is K_T(q̄).
TEST(SystemEvaluation, ReferenceStiffnessIsTheUnloadedTangent) {
  const md::SystemModel sys = capped_structure();
  const md::SparseMatrix K = sys.tangent(sys.reference_coordinates(), Eigen::VectorXd(), md::LoadState{});
  EXPECT_EQ((K - sys.reference_stiffness()).norm(), 0.0);
  EXPECT_GT(K.norm(), 0.0);
}

// Recording fixes the pattern; later assemblies give the same matrix as a fresh one, overwrite
// rather than accumulate, follow a block whose own pattern changes, and refuse entries outside
// the pattern.
TEST(FixedPatternAssembler, FillsTheFixedPatternInPlace) {
  as::SparseMatrix B(3, 3);
  B.insert(0, 0) = 1.0;
  B.insert(2, 1) = 2.0;
  B.makeCompressed();
  as::FixedPatternAssembler a(5, 5);
  as::FixedPatternAssembler::BlockSlots sb, sbt;
  as::SparseMatrix A;
  auto assemble = [&](double scale) {
    a.begin(A);
    a.add(B, 0, 0, scale, false, sb);
    a.add(B, 2, 2, 1.0, true, sbt);  // Bᵀ at (2, 2): (2,2) += 1, (3,4) += 2
    a.add_identity(0, 0, 5, 0.5);
    a.add(4, 0, 7.0);
    a.end(A);
  };
  assemble(1.0);
  ASSERT_TRUE(a.has_pattern());
  const Eigen::MatrixXd first = Eigen::MatrixXd(A);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(5, 5);
  expected(0, 0) = 1.5;
  expected(2, 1) = 2.0;
  expected(2, 2) = 1.5;
  expected(3, 4) = 2.0;
  expected(1, 1) = expected(3, 3) = expected(4, 4) = 0.5;
  expected(4, 0) = 7.0;
  EXPECT_EQ((first - expected).norm(), 0.0);
  assemble(3.0);  // fill: values overwritten, pattern kept
  expected(0, 0) = 3.5;
  expected(2, 1) = 6.0;
  EXPECT_EQ((Eigen::MatrixXd(A) - expected).norm(), 0.0);
  EXPECT_EQ(A.nonZeros(), a.pattern().nonZeros());
  // A block with fewer entries (a subset of the pattern) gets new slots.
  as::SparseMatrix C(3, 3);
  C.insert(2, 1) = 1.0;
  C.makeCompressed();
  a.begin(A);
  a.add(C, 0, 0, 1.0, false, sb);
  a.end(A);
  EXPECT_EQ(A.coeff(2, 1), 1.0);
  EXPECT_EQ(A.coeff(0, 0), 0.0);
  a.begin(A);
  EXPECT_THROW(a.add(0, 4, 1.0), std::logic_error);  // not in the pattern
  EXPECT_THROW(a.add(5, 0, 1.0), std::logic_error);  // not in the matrix
}
