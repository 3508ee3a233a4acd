// KluLu: solves against a dense LU, reuses the symbolic analysis and the pivot order while the
// pattern stays, pivots afresh when the old order goes bad, and reports singular matrices instead
// of throwing.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/linalg/klu_lu.hpp"

namespace {
using spinflate::linalg::KluLu;
using spinflate::linalg::SparseMatrix;

// A sparse non-symmetric matrix with a zero diagonal block (a KKT-like shape): [[K, Jᵀ], [J, 0]].
SparseMatrix kkt(double k_scale, double coupling) {
  const int n = 6, m = 2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + m, n + m);
  for (int i = 0; i < n; ++i) {
    A(i, i) = k_scale * (2.0 + 0.1 * i);
    if (i + 1 < n) {
      A(i, i + 1) = -k_scale;
      A(i + 1, i) = -k_scale + coupling;  // non-symmetric
    }
  }
  A(n, 0) = A(0, n) = 1.0;
  A(n + 1, 3) = A(3, n + 1) = 1.0;
  A(n + 1, 4) = A(4, n + 1) = 0.5;
  SparseMatrix S = A.sparseView();
  S.makeCompressed();
  return S;
}
}  // namespace

TEST(KluLu, SolvesAndReusesAnalysisAndPivotOrder) {
  KluLu lu;
  std::string why;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(8, 1.0, 2.0);
  for (int round = 0; round < 3; ++round) {
    const SparseMatrix A = kkt(1.0 + 0.1 * round, 0.05 * round);
    ASSERT_TRUE(lu.factor(A, why)) << why;
    Eigen::VectorXd x = b;
    lu.solve_in_place(x);
    const Eigen::VectorXd ref = Eigen::MatrixXd(A).partialPivLu().solve(b);
    EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
    EXPECT_GT(lu.rcond(), 0.0);
  }
  EXPECT_EQ(lu.analyses(), 1);          // one pattern, analysed once
  EXPECT_EQ(lu.refactorizations(), 2);  // the second and third reused the pivot order
}

TEST(KluLu, NewPatternIsAnalysedAgain) {
  KluLu lu;
  std::string why;
  ASSERT_TRUE(lu.factor(kkt(1.0, 0.0), why));
  SparseMatrix I(8, 8);
  I.setIdentity();
  I.makeCompressed();
  ASSERT_TRUE(lu.factor(I, why));
  EXPECT_EQ(lu.analyses(), 2);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(8);
  lu.solve_in_place(x);
  EXPECT_EQ(x, Eigen::VectorXd::Ones(8));
}

TEST(KluLu, SingularIsReportedNotThrown) {
  KluLu lu;
  std::string why;
  SparseMatrix A = kkt(1.0, 0.0);
  // Make the two constraint rows dependent: row n+1 = row n.
  Eigen::MatrixXd D(A);
  D.row(7) = D.row(6);
  D.col(7) = D.col(6);
  D(7, 7) = 0.0;
  SparseMatrix S = D.sparseView();
  S.makeCompressed();
  EXPECT_FALSE(lu.factor(S, why));
  EXPECT_FALSE(why.empty());
  Eigen::VectorXd x = Eigen::VectorXd::Ones(8);
  EXPECT_THROW(lu.solve_in_place(x), std::runtime_error);
  // A good matrix afterwards factors again.
  EXPECT_TRUE(lu.factor(kkt(1.0, 0.0), why)) << why;
}

TEST(KluLu, BadOldPivotOrderFallsBackToAFreshFactorization) {
  KluLu lu;
  std::string why;
  // Diagonally dominant first, then values whose old pivot order would divide by ~0.
  Eigen::MatrixXd A(2, 2), B(2, 2);
  A << 4.0, 1.0, 1.0, 3.0;
  B << 1e-30, 1.0, 1.0, 1e-30;
  SparseMatrix SA = A.sparseView(), SB = B.sparseView();
  SA.makeCompressed();
  SB.makeCompressed();
  ASSERT_TRUE(lu.factor(SA, why));
  ASSERT_TRUE(lu.factor(SB, why)) << why;
  Eigen::VectorXd x(2);
  x << 1.0, 2.0;
  lu.solve_in_place(x);
  EXPECT_NEAR(x(0), 2.0, 1e-12);
  EXPECT_NEAR(x(1), 1.0, 1e-12);
}
