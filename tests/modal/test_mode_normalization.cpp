// normalize_mode (modal/constrained/mode_normalization.hpp): the phase of a complex mode that
// puts the most mass-weighted motion into the stored real part. References are the closed-form
// properties of that optimum, not outputs of the code: vᴴMv = 1; the real and imaginary parts
// M-orthogonal with ‖Re‖_M ≥ ‖Im‖_M; no other phase gives a larger real part; a real mode given
// any phase comes back real; the real part's largest entry positive.
#include "modal/constrained/mode_normalization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace {

using Eigen::VectorXcd;
using Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;

// A symmetric positive definite, diagonally dominant sparse "mass matrix" of size n.
SparseMatrix spd_matrix(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + u(rng));
    if (i + 1 < n) {
      const double c = 0.4 * u(rng);
      t.emplace_back(i, i + 1, c);
      t.emplace_back(i + 1, i, c);
    }
  }
  SparseMatrix M(n, n);
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

double m_dot(const VectorXd& a, const SparseMatrix& M, const VectorXd& b) { return a.dot(M * b); }

TEST(ModeNormalization, RealPartIsTheLargestPossibleAndOrthogonalToTheImaginary) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial;
    const SparseMatrix M = spd_matrix(n, rng);
    VectorXcd v(n);
    for (int i = 0; i < n; ++i) v(i) = {g(rng), g(rng)};
    v *= 37.0;  // any scale
    spinflate::modal::normalize_mode(v, M);
    const VectorXd a = v.real(), b = v.imag();
    const double A = m_dot(a, M, a), B = m_dot(b, M, b), C = m_dot(a, M, b);
    EXPECT_NEAR(A + B, 1.0, 1e-13) << trial;
    EXPECT_NEAR(C, 0.0, 1e-13) << trial;
    EXPECT_GE(A, B - 1e-15) << trial;
    for (int k = 0; k < 64; ++k) {  // no phase does better
      const std::complex<double> turn = std::polar(1.0, 2.0 * M_PI * k / 64.0);
      const VectorXd re = (turn * v).real();
      EXPECT_LE(m_dot(re, M, re), A + 1e-13) << trial << ", phase " << k;
    }
    Eigen::Index imax = 0;
    a.cwiseAbs().maxCoeff(&imax);
    EXPECT_GT(a(imax), 0.0);
  }
}

TEST(ModeNormalization, ARealModeWithAnyPhaseComesBackReal) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const int n = 40;
  const SparseMatrix M = spd_matrix(n, rng);
  VectorXd u(n);
  for (int i = 0; i < n; ++i) u(i) = g(rng);
  u /= std::sqrt(m_dot(u, M, u));
  Eigen::Index imax = 0;
  u.cwiseAbs().maxCoeff(&imax);
  if (u(imax) < 0.0) u = -u;
  for (double phi : {0.0, 0.3, 1.2, M_PI / 2, 2.5, M_PI, -0.7}) {
    VectorXcd v = std::polar(3.0, phi) * u.cast<std::complex<double>>();
    spinflate::modal::normalize_mode(v, M);
    EXPECT_LT((v.real() - u).cwiseAbs().maxCoeff(), 1e-14) << phi;
    EXPECT_LT(v.imag().cwiseAbs().maxCoeff(), 1e-14) << phi;
  }
}

// A circularly polarized pair (equal real and imaginary parts, M-orthogonal): every phase is
// optimal; the result is still normalized, orthogonal and deterministic in sign.
TEST(ModeNormalization, CircularModeStaysNormalizedAndOrthogonal) {
  const int n = 12;
  SparseMatrix I(n, n);
  I.setIdentity();
  VectorXcd v = VectorXcd::Zero(n);
  v(0) = {1.0, 0.0};
  v(1) = {0.0, 1.0};
  spinflate::modal::normalize_mode(v, I);
  EXPECT_NEAR(v.squaredNorm(), 1.0, 1e-15);
  EXPECT_NEAR(v.real().dot(v.imag()), 0.0, 1e-15);
  EXPECT_NEAR(v.real().squaredNorm(), 0.5, 1e-15);
}

}  // namespace
