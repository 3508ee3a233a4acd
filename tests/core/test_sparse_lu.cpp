// SparseLu over both backends (KLU and UMFPACK), SupernodalCholesky, and the process-level
// settings they rely on (core/linalg/blas_info.hpp, allocator_tuning.hpp): each backend solves the
// same system to round-off, reports singular matrices instead of throwing, keeps its analysis
// while the pattern stays; Auto's choice follows the documented rule.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include "core/linalg/allocator_tuning.hpp"
#include "core/linalg/blas_info.hpp"
#include "core/linalg/sparse_lu.hpp"
#include "core/linalg/supernodal_cholesky.hpp"

namespace {
using spinflate::linalg::LuBackend;
using spinflate::linalg::SparseLu;
using spinflate::linalg::SparseMatrix;

// A banded non-symmetric n × n matrix with a KKT-like zero block at the end: rows n−m… hold a
// constraint coupling two unknowns each, as the statics' [K, Φ_qᵀ; Φ_q, 0] does. Diagonally
// dominant in its K block (condition about 10): residuals at round-off are ~n·eps.
SparseMatrix kkt(int n, int m, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  const int k = n - m;
  for (int i = 0; i < k; ++i) {
    t.emplace_back(i, i, 6.0 + shift + 0.01 * (i % 7));
    for (int d : {1, 9}) {
      if (i + d < k) {
        t.emplace_back(i, i + d, -1.0);
        t.emplace_back(i + d, i, -1.0 + 0.1 * shift);  // non-symmetric
      }
    }
  }
  for (int j = 0; j < m; ++j) {
    const int a = (37 * j) % k, b = (37 * j + 11) % k;
    t.emplace_back(k + j, a, 1.0);
    t.emplace_back(a, k + j, 1.0);
    t.emplace_back(k + j, b, -0.5);
    t.emplace_back(b, k + j, -0.5);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

class EachBackend : public ::testing::TestWithParam<LuBackend> {};

TEST_P(EachBackend, SolvesAndKeepsItsAnalysisWhileThePatternStays) {
  SparseLu lu(GetParam());
  std::string why;
  const int n = 3000;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  for (int round = 0; round < 3; ++round) {
    const SparseMatrix A = kkt(n, 40, 0.5 * round);
    ASSERT_TRUE(lu.factor(A, why)) << why;
    EXPECT_EQ(lu.backend(), GetParam());
    Eigen::VectorXd x = b;
    lu.solve_in_place(x);
    // Backward error at round-off: |A x − b| ≤ c n eps |A| |x| with c of order 1 (n eps = 7e-13).
    EXPECT_LT((A * x - b).norm(), 1e-11 * (A.norm() * x.norm())) << "round " << round;
    EXPECT_GT(lu.rcond(), 0.0);
  }
  EXPECT_EQ(lu.analyses(), 1);
  EXPECT_EQ(lu.refactorizations(), 2);
}

TEST_P(EachBackend, SingularIsReportedNotThrown) {
  SparseLu lu(GetParam());
  std::string why;
  SparseMatrix A = kkt(300, 10, 0.0);
  // A zero column: structurally singular.
  for (SparseMatrix::InnerIterator it(A, 5); it; ++it) it.valueRef() = 0.0;
  EXPECT_FALSE(lu.factor(A, why));
  EXPECT_FALSE(why.empty());
  EXPECT_THROW(
      {
        Eigen::VectorXd x = Eigen::VectorXd::Ones(300);
        lu.solve_in_place(x);
      },
      std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(SparseLu, EachBackend, ::testing::Values(LuBackend::Klu, LuBackend::Umfpack),
                         [](const auto& p) { return std::string(spinflate::linalg::lu_backend_name(p.param)); });

TEST(SparseLu, BothBackendsGiveTheSameSolution) {
  const SparseMatrix A = kkt(2500, 30, 0.3);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 1.0, 3.0);
  Eigen::VectorXd x[2] = {b, b};
  int i = 0;
  for (LuBackend backend : {LuBackend::Klu, LuBackend::Umfpack}) {
    SparseLu lu(backend);
    std::string why;
    ASSERT_TRUE(lu.factor(A, why)) << why;
    lu.solve_in_place(x[i++]);
  }
  // Two backward-stable solves of a system with condition ~10 agree to ~κ n eps.
  EXPECT_LT((x[0] - x[1]).norm(), 1e-11 * x[0].norm());
}

TEST(SparseLu, AutoTakesUmfpackOnlyForLargeMatricesWithAnOptimizedBlas) {
  const bool optimized = !spinflate::linalg::optimized_blas().empty();
  EXPECT_EQ(spinflate::linalg::auto_lu_backend(SparseLu::kUmfpackMinRows - 1), LuBackend::Klu);
  EXPECT_EQ(spinflate::linalg::auto_lu_backend(SparseLu::kUmfpackMinRows),
            optimized ? LuBackend::Umfpack : LuBackend::Klu);
  SparseLu lu;
  std::string why;
  ASSERT_TRUE(lu.factor(kkt(300, 10, 0.0), why)) << why;
  EXPECT_EQ(lu.backend(), LuBackend::Klu);  // small: KLU whatever the BLAS
}

TEST(SupernodalCholesky, SolvesAnSpdSystemAndRefusesAnIndefiniteOne) {
  // A symmetric positive definite banded matrix (the non-symmetric part of kkt() dropped).
  const int n = 2000;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 4.5);
    for (int d : {1, 9})
      if (i + d < n) {
        t.emplace_back(i, i + d, -1.0);
        t.emplace_back(i + d, i, -1.0);
      }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
  spinflate::linalg::SupernodalCholesky llt;
  std::string why;
  ASSERT_TRUE(llt.factor(A, {}, why)) << why;
  Eigen::VectorXd x(n);
  llt.solve(b.data(), x.data());
  const Eigen::VectorXd ref = Eigen::SimplicialLDLT<SparseMatrix>(A).solve(b);
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());  // condition ~20: both at round-off
  // The reverse ordering as a given permutation: the same solution.
  std::vector<int> perm(n);
  for (int k = 0; k < n; ++k) perm[k] = n - 1 - k;
  ASSERT_TRUE(llt.factor(A, perm, why)) << why;
  llt.solve(b.data(), x.data());
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
  // Shifted past its lowest eigenvalue (≥ 0.5): indefinite, reported.
  SparseMatrix I(n, n);
  I.setIdentity();
  const SparseMatrix shifted = A - 3.0 * I;
  EXPECT_FALSE(llt.factor(shifted, {}, why));
  EXPECT_NE(why.find("not positive definite"), std::string::npos) << why;
}

TEST(AllocatorTuning, GlibcAcceptsTheSetting) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces malloc; its mallopt refuses every setting";
#elif defined(__GLIBC__)
  EXPECT_TRUE(spinflate::linalg::keep_freed_memory());
#else
  EXPECT_FALSE(spinflate::linalg::keep_freed_memory());
#endif
}

}  // namespace
