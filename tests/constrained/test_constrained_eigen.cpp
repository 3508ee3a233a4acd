// constrained_eigen: the constrained (gyroscopic, possibly non-symmetric) quadratic eigenproblem.
// Every reference is independent of the code under test: closed forms worked out in the comments,
// or a characteristic polynomial solved here. The three solvers are also checked against each
// other on random sparse problems, together with the invariants Φ_q v = 0 and a small residual.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <vector>

#include "modal/constrained/constrained_eigen.hpp"

namespace md = spinflate::modal;
using Complex = std::complex<double>;
using Solver = md::ConstrainedEigenOptions::Solver;

namespace {

const std::vector<Solver> kAllSolvers = {Solver::Krylov, Solver::NullSpaceDense, Solver::DenseQZ};

const char* name(Solver s) {
  switch (s) {
    case Solver::Krylov: return "Krylov";
    case Solver::NullSpaceDense: return "NullSpaceDense";
    case Solver::DenseQZ: return "DenseQZ";
  }
  return "?";
}

md::SparseMatrix sparse(const Eigen::MatrixXd& A) { return A.sparseView(); }

md::ConstrainedEigenResult solve(const md::ConstrainedProblem& p, Solver s, int modes = 10) {
  md::ConstrainedEigenOptions opt;
  opt.modes = modes;
  opt.solver = s;
  return md::constrained_eigen(p, opt);
}

// Index of the root in `r` closest to `target`.
Eigen::Index closest(const Eigen::VectorXcd& r, Complex target) {
  Eigen::Index best = 0;
  (r.array() - target).abs().minCoeff(&best);
  return best;
}

// Checks Φ_q v = 0 and that (r²M + rC + K) v lies in range(Φ_qᵀ), i.e. its component along an
// orthonormal null-space basis (from an SVD here, not the solver's QR) is small.
void expect_eigenpair(const md::ConstrainedProblem& p, Complex r, const Eigen::VectorXcd& v, double tol) {
  const Eigen::MatrixXcd M = Eigen::MatrixXd(p.M).cast<Complex>(), K = Eigen::MatrixXd(p.K).cast<Complex>();
  const Eigen::MatrixXcd C =
      p.C.size() == 0 ? Eigen::MatrixXcd::Zero(M.rows(), M.cols()) : Eigen::MatrixXd(p.C).cast<Complex>().eval();
  const Eigen::Index n = M.rows();
  const Eigen::MatrixXd Phi = p.Phi_q.size() == 0 ? Eigen::MatrixXd::Zero(1, n) : Eigen::MatrixXd(p.Phi_q);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Phi, Eigen::ComputeFullV);
  const Eigen::Index rank = svd.rank();
  const Eigen::MatrixXcd N = svd.matrixV().rightCols(n - rank).cast<Complex>();
  const Eigen::VectorXcd res = N.adjoint() * ((r * r * M + r * C + K) * v);
  const double ref = (std::norm(r) * M.norm() + std::abs(r) * C.norm() + K.norm()) * v.norm();
  EXPECT_LT(res.norm(), tol * ref) << "QEP residual, r = " << r;
  EXPECT_LE((Phi.cast<Complex>() * v).norm(), tol * Phi.norm() * v.norm()) << "Phi_q v, r = " << r;
  EXPECT_NEAR((v.adjoint() * M * v)(0).real(), 1.0, 1e-10) << "v^H M v, r = " << r;
}

// Jeffcott rotor in the rotating frame: M = I, C = 2Ω[[0,−1],[1,0]], K = diag(k1, k2) − Ω²I.
// det[[r² + a, −2Ωr], [2Ωr, r² + b]] = r⁴ + (a + b + 4Ω²) r² + ab, a = k1 − Ω², b = k2 − Ω².
md::ConstrainedProblem jeffcott(double k1, double k2, double W) {
  md::ConstrainedProblem p;
  p.M = sparse(Eigen::Matrix2d::Identity());
  Eigen::Matrix2d C;
  C << 0, -2 * W, 2 * W, 0;
  p.C = sparse(C);
  p.K = sparse(Eigen::Vector2d(k1 - W * W, k2 - W * W).asDiagonal().toDenseMatrix());
  return p;
}

// The same rotor with a third coordinate u that duplicates x (Φ = u − x = 0): the x inertia,
// gyroscopic coupling and stiffness are shared between x and u in the proportion (1 − c) : c,
// so on u = x the equations are the rotor's exactly.
md::ConstrainedProblem jeffcott_split(double k1, double k2, double W, double c) {
  md::ConstrainedProblem p;
  p.M = sparse(Eigen::Vector3d(1 - c, 1, c).asDiagonal().toDenseMatrix());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  C(0, 1) = -2 * W * (1 - c);
  C(1, 0) = 2 * W * (1 - c);
  C(1, 2) = 2 * W * c;
  C(2, 1) = -2 * W * c;
  p.C = sparse(C);
  p.K = sparse(Eigen::Vector3d((1 - c) * (k1 - W * W), k2 - W * W, c * (k1 - W * W)).asDiagonal().toDenseMatrix());
  Eigen::RowVector3d Phi(1, 0, -1);
  p.Phi_q = sparse(Phi);
  return p;
}

// The four roots of the Jeffcott quartic, from the quadratic in r².
std::vector<Complex> jeffcott_roots(double k1, double k2, double W) {
  const double a = k1 - W * W, b = k2 - W * W, pq = a + b + 4 * W * W;
  const Complex disc = std::sqrt(Complex(pq * pq - 4 * a * b, 0.0));
  std::vector<Complex> roots;
  for (Complex r2 : {(-pq + disc) / 2.0, (-pq - disc) / 2.0}) {
    const Complex r = std::sqrt(r2);
    roots.push_back(r);
    roots.push_back(-r);
  }
  return roots;
}

// Roots with Im ≥ 0 (the convention of ConstrainedEigenResult::r).
std::vector<Complex> upper(const std::vector<Complex>& all) {
  std::vector<Complex> u;
  for (Complex r : all)
    if (r.imag() >= 0) u.push_back(r.imag() == 0 ? Complex(r.real(), 0) : r);
  return u;
}

void expect_roots(const md::ConstrainedEigenResult& res, const std::vector<Complex>& expected, double tol,
                  const char* label) {
  ASSERT_EQ(res.r.size(), static_cast<Eigen::Index>(expected.size())) << label;
  for (Complex e : expected) {
    const Eigen::Index i = closest(res.r, e);
    EXPECT_LT(std::abs(res.r(i) - e), tol * std::abs(e)) << label << ": expected " << e << ", got " << res.r(i);
  }
}

}  // namespace

// (1) Masses m1, m2 on springs ground–1 (k1), 1–2 (k2), 2–ground (k3), rigidly linked x1 = x2:
// one coordinate x with (m1 + m2) ẍ + (k1 + k3) x = 0; k2 is not stretched.
TEST(ConstrainedEigen, TwoMassesRigidLink) {
  const double m1 = 1, m2 = 3, k1 = 2, k2 = 5, k3 = 7;
  md::ConstrainedProblem p;
  p.M = sparse(Eigen::Vector2d(m1, m2).asDiagonal().toDenseMatrix());
  Eigen::Matrix2d K;
  K << k1 + k2, -k2, -k2, k2 + k3;
  p.K = sparse(K);
  p.Phi_q = sparse(Eigen::RowVector2d(1, -1));
  const double omega = std::sqrt((k1 + k3) / (m1 + m2));  // 1.5 rad/s
  for (Solver s : kAllSolvers) {
    SCOPED_TRACE(name(s));
    const auto res = solve(p, s);
    ASSERT_EQ(res.r.size(), 1);
    EXPECT_EQ(res.zero_r.size(), 0);
    EXPECT_NEAR(res.r(0).imag(), omega, 1e-12 * omega);
    EXPECT_NEAR(res.r(0).real(), 0.0, 1e-12 * omega);
    EXPECT_NEAR(res.frequency_hz()(0), omega / (2 * std::acos(-1.0)), 1e-12);
    // v = (1, 1)/√(m1 + m2) up to phase.
    EXPECT_NEAR(std::abs(res.shapes(0, 0)), 1 / std::sqrt(m1 + m2), 1e-12);
    EXPECT_NEAR(std::abs(res.shapes(1, 0)), 1 / std::sqrt(m1 + m2), 1e-12);
    expect_eigenpair(p, res.r(0), res.shapes.col(0), 1e-12);
  }
}

// (2) Point mass m on a circle of radius L under gravity g: Φ = ½(x² + y² − L²), hanging at
// (0, −L). Equilibrium: 0 = −mg − Φ_yλ = −mg + Lλ, so λ = mg/L; K_T = −∂f/∂q + λ∇²Φ = (mg/L) I.
// On Φ_q δq = −L δy = 0 this leaves m δẍ + (mg/L) δx = 0: ω = √(g/L).
TEST(ConstrainedEigen, PendulumQuadraticConstraint) {
  const double m = 2, g = 9.81, L = 0.7, lambda = m * g / L;
  md::ConstrainedProblem p;
  p.M = sparse(m * Eigen::Matrix2d::Identity());
  p.K = sparse(lambda * Eigen::Matrix2d::Identity());
  p.Phi_q = sparse(Eigen::RowVector2d(0, -L));
  for (Solver s : kAllSolvers) {
    SCOPED_TRACE(name(s));
    const auto res = solve(p, s);
    ASSERT_EQ(res.r.size(), 1);
    EXPECT_NEAR(res.r(0).imag(), std::sqrt(g / L), 1e-12 * std::sqrt(g / L));
    EXPECT_NEAR(std::abs(res.shapes(1, 0)), 0.0, 1e-12);  // no radial motion
    expect_eigenpair(p, res.r(0), res.shapes.col(0), 1e-12);
  }
}

// (3) Jeffcott rotor below (Ω² < k1) and far above (Ω² > k2) its critical speeds: K is then
// negative definite but the gyroscopic coupling stabilizes it (two negative stiffnesses, an even
// number: Thomson–Tait). Plain and with the duplicate-coordinate constraint.
TEST(ConstrainedEigen, JeffcottRotorAgainstQuartic) {
  const double k1 = 4, k2 = 9;
  for (double W : {1.0, 4.0}) {
    const auto expected = upper(jeffcott_roots(k1, k2, W));
    ASSERT_EQ(expected.size(), 2u);
    for (Complex e : expected) ASSERT_NEAR(e.real(), 0.0, 1e-14);  // the reference itself: stable
    for (Solver s : kAllSolvers) {
      SCOPED_TRACE(std::string(name(s)) + ", Omega = " + std::to_string(W));
      const auto plain = jeffcott(k1, k2, W);
      const auto res = solve(plain, s);
      expect_roots(res, expected, 1e-11, "plain");
      for (Eigen::Index i = 0; i < res.r.size(); ++i) expect_eigenpair(plain, res.r(i), res.shapes.col(i), 1e-11);
      const auto split = jeffcott_split(k1, k2, W, 0.3);
      const auto res3 = solve(split, s);
      expect_roots(res3, expected, 1e-11, "with constraint");
      for (Eigen::Index i = 0; i < res3.r.size(); ++i)
        expect_eigenpair(split, res3.r(i), res3.shapes.col(i), 1e-11);
      EXPECT_LT(res3.r(0).imag(), res3.r(1).imag());  // sorted by |Im r|
    }
  }
}

namespace {

// Random sparse problem: M SPD (diagonal + weak symmetric band), K SPD band plus an optional
// non-symmetric part, C skew (gyroscopic) optional, Φ_q with 4 random entries per row.
md::ConstrainedProblem random_problem(int n, int m, unsigned seed, double gyro, double unsym) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> col(0, n - 1);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n), C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    M(i, i) = 1.5 + 0.5 * u(gen);
    K(i, i) = 4.0 + 2.0 * u(gen);
    for (int j = i + 1; j < std::min(n, i + 3); ++j) {
      M(i, j) = M(j, i) = 0.2 * u(gen);
      K(i, j) = K(j, i) = 1.0 * u(gen);
      const double c = gyro * u(gen);
      C(i, j) = c;
      C(j, i) = -c;
      K(i, j) += unsym * u(gen);
    }
  }
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero(m, n);
  for (int k = 0; k < m; ++k)
    for (int e = 0; e < 4; ++e) Phi(k, col(gen)) = u(gen);
  md::ConstrainedProblem p;
  p.M = sparse(M);
  p.K = sparse(K);
  if (gyro != 0.0) p.C = sparse(C);
  p.Phi_q = sparse(Phi);
  return p;
}

}  // namespace

// (4) Random n = 60, m = 10 problems: the three solvers agree on the lowest modes, and every
// returned pair satisfies the constraint and the QEP.
TEST(ConstrainedEigen, RandomProblemsSolversAgree) {
  struct Case {
    double gyro, unsym;
    const char* label;
  };
  const Case cases[] = {{0.0, 0.0, "symmetric, C = 0"}, {0.8, 0.0, "gyroscopic"}, {0.8, 0.3, "gyroscopic, K unsym"}};
  const int modes = 8;
  unsigned seed = 11;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    const auto p = random_problem(60, 10, seed++, c.gyro, c.unsym);
    const auto krylov = solve(p, Solver::Krylov, modes);
    const auto nulls = solve(p, Solver::NullSpaceDense, modes);
    const auto qz = solve(p, Solver::DenseQZ, modes);
    ASSERT_EQ(krylov.r.size(), modes);
    ASSERT_EQ(nulls.r.size(), modes);
    ASSERT_EQ(qz.r.size(), modes);
    EXPECT_EQ(nulls.constraint_rank, 10);
    for (int i = 0; i < modes; ++i) {
      EXPECT_LT(std::abs(krylov.r(i) - qz.r(i)), 1e-8 * std::abs(qz.r(i))) << "mode " << i;
      EXPECT_LT(std::abs(nulls.r(i) - qz.r(i)), 1e-8 * std::abs(qz.r(i))) << "mode " << i;
      expect_eigenpair(p, krylov.r(i), krylov.shapes.col(i), 1e-9);
      expect_eigenpair(p, qz.r(i), qz.shapes.col(i), 1e-9);
      expect_eigenpair(p, nulls.r(i), nulls.shapes.col(i), 1e-9);
    }
    EXPECT_EQ(krylov.zero_r.size(), 0);
    EXPECT_GT(krylov.operator_applications, 0);
  }
}

// The multiplier scaling changes the conditioning, not the eigenvalues.
TEST(ConstrainedEigen, ConstraintScaleDoesNotChangeRoots) {
  auto p = random_problem(60, 10, 5, 0.8, 0.3);
  p.K *= 1e6;
  p.C = p.C * 1e3;
  md::ConstrainedEigenOptions opt;
  opt.modes = 6;
  const auto ref = md::constrained_eigen(p, opt);
  EXPECT_NEAR(ref.scale, Eigen::MatrixXd(p.K).diagonal().cwiseAbs().mean(), 1e-9 * ref.scale);
  opt.constraint_scale = 1.0;
  const auto unit = md::constrained_eigen(p, opt);
  ASSERT_EQ(unit.r.size(), ref.r.size());
  for (Eigen::Index i = 0; i < ref.r.size(); ++i) EXPECT_LT(std::abs(unit.r(i) - ref.r(i)), 1e-8 * std::abs(ref.r(i)));
}

// (5) Dumbbell: masses m at r1, r2 in the plane, joined by a spring k along x; the centre is held
// (r1 + r2 = 0, two linear constraints). With r2 = −r1: 2m ẍ1 + 4k x1 = 0 (ω² = 2k/m), and the
// rotation (y1 = −y2) is free: a double root r = 0, which must be reported in zero_r.
TEST(ConstrainedEigen, FreeRotationIsAZeroMode) {
  const double m = 1.5, k = 6;
  md::ConstrainedProblem p;
  p.M = sparse(m * Eigen::Matrix4d::Identity());
  Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
  K(0, 0) = K(2, 2) = k;
  K(0, 2) = K(2, 0) = -k;
  p.K = sparse(K);
  Eigen::Matrix<double, 2, 4> Phi;
  Phi << 1, 0, 1, 0, 0, 1, 0, 1;
  p.Phi_q = sparse(Phi);
  const double omega = std::sqrt(2 * k / m);
  for (Solver s : kAllSolvers) {
    SCOPED_TRACE(name(s));
    const auto res = solve(p, s);
    ASSERT_EQ(res.r.size(), 1);
    EXPECT_NEAR(res.r(0).imag(), omega, 1e-10 * omega);
    ASSERT_EQ(res.zero_r.size(), 1);  // one free rotation: one zero mode, however the solver splits the root
    for (Eigen::Index i = 0; i < res.zero_r.size(); ++i) {
      EXPECT_LT(std::abs(res.zero_r(i)), 1e-6 * omega);
      EXPECT_NEAR(std::abs(res.zero_shapes(1, i)), 1 / std::sqrt(2 * m), 1e-6);  // pure rotation: y1 = −y2
      EXPECT_NEAR(std::abs(res.zero_shapes(0, i)), 0.0, 1e-6);
    }
  }
}

// (6a) Divergence. The pendulum of (2) balanced upright at (0, L): λ = −mg/L, K_T = −(mg/L) I,
// so r = ±√(g/L), both real. Also the Jeffcott rotor between its critical speeds (k1 < Ω² < k2),
// where ab < 0 gives one positive root r².
TEST(ConstrainedEigen, DivergenceIsARealRootNotZeroHz) {
  const double m = 2, g = 9.81, L = 0.7;
  md::ConstrainedProblem p;
  p.M = sparse(m * Eigen::Matrix2d::Identity());
  p.K = sparse(-(m * g / L) * Eigen::Matrix2d::Identity());
  p.Phi_q = sparse(Eigen::RowVector2d(0, L));
  const double beta = std::sqrt(g / L);
  const auto jr = upper(jeffcott_roots(4, 9, 2.5));
  for (Solver s : kAllSolvers) {
    SCOPED_TRACE(name(s));
    const auto res = solve(p, s);
    EXPECT_EQ(res.zero_r.size(), 0);
    expect_roots(res, {Complex(beta, 0), Complex(-beta, 0)}, 1e-12, "inverted pendulum");
    const Eigen::Index i = closest(res.r, beta);
    EXPECT_EQ(res.r(i).imag(), 0.0);
    EXPECT_GT(res.r(i).real(), 0.0);
    EXPECT_NEAR(res.frequency_hz()(i), -beta / (2 * std::acos(-1.0)), 1e-12);  // flagged, never 0 Hz

    const auto rotor = solve(jeffcott(4, 9, 2.5), s);
    expect_roots(rotor, jr, 1e-11, "rotor between critical speeds");
    EXPECT_EQ(rotor.zero_r.size(), 0);
    const Eigen::Index j = closest(rotor.r, jr[0]);  // the positive real root
    ASSERT_EQ(jr[0].imag(), 0.0);
    ASSERT_GT(jr[0].real(), 0.0);
    EXPECT_EQ(rotor.r(j).imag(), 0.0);
    EXPECT_GT(rotor.r(j).real(), 0.0);
  }
}

// (6b) Flutter: a circulatory (follower-type) stiffness K = [[k, c], [−c, k]] on (x, y), M = I,
// with a third coordinate clamped by Φ = z = 0. r² = −(k ± ic): one root in the upper half-plane
// has Re r > 0.
TEST(ConstrainedEigen, FlutterIsAComplexRootWithPositiveRealPart) {
  const double k = 3, c = 1.2;
  md::ConstrainedProblem p;
  p.M = sparse(Eigen::Matrix3d::Identity());
  Eigen::Matrix3d K;
  K << k, c, 0, -c, k, 0, 0, 0, k;
  p.K = sparse(K);
  p.Phi_q = sparse(Eigen::RowVector3d(0, 0, 1));
  std::vector<Complex> all;
  for (Complex r2 : {Complex(-k, -c), Complex(-k, c)}) {
    all.push_back(std::sqrt(r2));
    all.push_back(-std::sqrt(r2));
  }
  const auto expected = upper(all);
  ASSERT_EQ(expected.size(), 2u);
  for (Solver s : kAllSolvers) {
    SCOPED_TRACE(name(s));
    const auto res = solve(p, s);
    expect_roots(res, expected, 1e-12, "flutter");
    bool unstable = false;
    for (Eigen::Index i = 0; i < res.r.size(); ++i) {
      EXPECT_GT(res.r(i).imag(), 0.0);
      unstable = unstable || res.r(i).real() > 0.1;
      expect_eigenpair(p, res.r(i), res.shapes.col(i), 1e-12);
    }
    EXPECT_TRUE(unstable);
  }
}

// A redundant constraint row: the null-space path still works and reports the rank; the
// augmented paths refuse with a message instead of returning garbage.
TEST(ConstrainedEigen, RankDeficientConstraintsAreReported) {
  auto p = random_problem(60, 10, 21, 0.8, 0.0);
  const auto ref = solve(p, Solver::NullSpaceDense, 6);
  Eigen::MatrixXd Phi = Eigen::MatrixXd(p.Phi_q);
  Eigen::MatrixXd Phi2(11, 60);
  Phi2 << Phi, 2.0 * Phi.row(3);
  p.Phi_q = sparse(Phi2);
  const auto res = solve(p, Solver::NullSpaceDense, 6);
  EXPECT_EQ(res.constraint_rank, 10);
  ASSERT_EQ(res.r.size(), ref.r.size());
  for (Eigen::Index i = 0; i < ref.r.size(); ++i) EXPECT_LT(std::abs(res.r(i) - ref.r(i)), 1e-10 * std::abs(ref.r(i)));
  EXPECT_THROW(solve(p, Solver::DenseQZ, 6), std::runtime_error);
  EXPECT_THROW(solve(p, Solver::Krylov, 6), std::runtime_error);
}

TEST(ConstrainedEigen, RejectsInconsistentInput) {
  md::ConstrainedProblem p;
  p.M = sparse(Eigen::Matrix2d::Identity());
  p.K = sparse(Eigen::Matrix3d::Identity());
  EXPECT_THROW(solve(p, Solver::Krylov), std::invalid_argument);
  p.K = sparse(Eigen::Matrix2d::Identity());
  p.Phi_q = sparse(Eigen::RowVector3d(1, 0, 0));
  EXPECT_THROW(solve(p, Solver::Krylov), std::invalid_argument);
  p.Phi_q = md::SparseMatrix();
  md::ConstrainedEigenOptions opt;
  opt.modes = 0;
  EXPECT_THROW(md::constrained_eigen(p, opt), std::invalid_argument);
}
