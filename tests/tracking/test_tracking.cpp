// Mode tracking (docs/theory/tracking_and_critical_points.md): MAC, the Hungarian assignment, one tracking step, z-parity and the
// crossing / veering / switch classifier. References are independent of the code under test:
// brute force over all assignments, hand-computed MACs, and a 2-DOF model whose eigenvalues are
// known in closed form (K = [[1 + p, c], [c, 3 − p]], M = I: λ = 2 ± √((p − 1)² + c²)).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "modal/tracking/assignment.hpp"
#include "modal/tracking/curve_events.hpp"
#include "modal/tracking/mac.hpp"
#include "modal/tracking/mode_tracker.hpp"
#include "modal/tracking/parity.hpp"

namespace md = spinflate::modal;
using Complex = std::complex<double>;
using Kind = md::CurveEvent::Kind;

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// ---------------------------------------------------------------------------------------------
// Assignment

double total(const Eigen::MatrixXd& w, const std::vector<int>& assignment) {
  double s = 0.0;
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] >= 0) s += w(static_cast<Eigen::Index>(i), assignment[i]);
  return s;
}

// Best total over every injective map of the smaller side into the larger, by enumerating
// permutations of the larger side's indices and using the first entries.
double brute_force_best(const Eigen::MatrixXd& w) {
  const bool by_rows = w.rows() <= w.cols();
  const int small = static_cast<int>(std::min(w.rows(), w.cols()));
  const int large = static_cast<int>(std::max(w.rows(), w.cols()));
  std::vector<int> perm(large);
  std::iota(perm.begin(), perm.end(), 0);
  double best = -std::numeric_limits<double>::infinity();
  do {
    double s = 0.0;
    for (int i = 0; i < small; ++i) s += by_rows ? w(i, perm[i]) : w(perm[i], i);
    best = std::max(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

Eigen::MatrixXd random_matrix(int rows, int cols, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  Eigen::MatrixXd w(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) w(i, j) = u(gen);
  return w;
}

// Each row has a valid column or -1, no column twice, and exactly min(rows, cols) assigned.
void expect_valid(const Eigen::MatrixXd& w, const std::vector<int>& assignment) {
  ASSERT_EQ(assignment.size(), static_cast<std::size_t>(w.rows()));
  std::vector<int> used(w.cols(), 0);
  int assigned = 0;
  for (int j : assignment) {
    if (j < 0) continue;
    ASSERT_LT(j, w.cols());
    ++used[j];
    ++assigned;
  }
  for (int u : used) EXPECT_LE(u, 1);
  EXPECT_EQ(assigned, std::min(w.rows(), w.cols()));
}

TEST(Assignment, MatchesBruteForceSquare) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    SCOPED_TRACE(seed);
    const Eigen::MatrixXd w = random_matrix(5, 5, seed);
    const std::vector<int> a = md::max_weight_assignment(w);
    expect_valid(w, a);
    EXPECT_NEAR(total(w, a), brute_force_best(w), 1e-12);
  }
}

TEST(Assignment, MatchesBruteForceWide) {
  for (unsigned seed : {11u, 12u, 13u, 14u, 15u}) {
    SCOPED_TRACE(seed);
    const Eigen::MatrixXd w = random_matrix(4, 6, seed);
    const std::vector<int> a = md::max_weight_assignment(w);
    expect_valid(w, a);
    for (int j : a) EXPECT_GE(j, 0);
    EXPECT_NEAR(total(w, a), brute_force_best(w), 1e-12);
  }
}

TEST(Assignment, MatchesBruteForceTall) {
  for (unsigned seed : {21u, 22u, 23u}) {
    SCOPED_TRACE(seed);
    const Eigen::MatrixXd w = random_matrix(6, 4, seed);
    const std::vector<int> a = md::max_weight_assignment(w);
    expect_valid(w, a);
    EXPECT_EQ(std::count(a.begin(), a.end(), -1), 2);
    EXPECT_NEAR(total(w, a), brute_force_best(w), 1e-12);
  }
}

TEST(Assignment, BeatsGreedy) {
  // Greedy takes 0.9 then 0.1 (total 1.0); the optimum is 0.8 + 0.8.
  Eigen::MatrixXd w(2, 2);
  w << 0.9, 0.8, 0.8, 0.1;
  const std::vector<int> a = md::max_weight_assignment(w);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(a[1], 0);
  EXPECT_DOUBLE_EQ(total(w, a), 1.6);
}

TEST(Assignment, EmptyAndInvalid) {
  EXPECT_TRUE(md::max_weight_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(md::max_weight_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd w = Eigen::MatrixXd::Ones(2, 2);
  w(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(md::max_weight_assignment(w), std::invalid_argument);
  w(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(md::max_weight_assignment(w), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// MAC

TEST(Mac, OneForScaledAndPhaseRotatedCopies) {
  std::mt19937 gen(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXcd a(6);
  for (int i = 0; i < 6; ++i) a(i) = Complex(n(gen), n(gen));
  Eigen::MatrixXcd b(6, 1);
  b.col(0) = Complex(-3.5 * std::cos(0.7), 3.5 * std::sin(0.7)) * a;
  Eigen::SparseMatrix<double> M(6, 6);
  for (int i = 0; i < 6; ++i) M.insert(i, i) = 1.0 + i;
  M.insert(0, 1) = 0.3;
  M.insert(1, 0) = 0.3;
  EXPECT_NEAR(md::mac_matrix(a, b, nullptr)(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(md::mac_matrix(a, b, &M)(0, 0), 1.0, 1e-14);
}

TEST(Mac, ZeroForMassOrthogonalVectors) {
  // M = [[2, 1], [1, 2]]: aᵀ M b = (1, 0)·(2 − 2, 1 − 4) = 0 for a = (1, 0), b = (1, −2).
  Eigen::SparseMatrix<double> M(2, 2);
  M.insert(0, 0) = 2.0;
  M.insert(0, 1) = 1.0;
  M.insert(1, 0) = 1.0;
  M.insert(1, 1) = 2.0;
  Eigen::MatrixXcd a(2, 1), b(2, 1);
  a << 1.0, 0.0;
  b << 1.0, -2.0;
  EXPECT_NEAR(md::mac_matrix(a, b, &M)(0, 0), 0.0, 1e-15);
}

TEST(Mac, MassWeightingChangesTheValue) {
  // a = (1, 0), b = (0, 1) are orthogonal (MAC 0), but with M = [[2, 1], [1, 2]]:
  // aᵀMb = 1, aᵀMa = 2, bᵀMb = 2, so MAC = 1 / 4.
  Eigen::SparseMatrix<double> M(2, 2);
  M.insert(0, 0) = 2.0;
  M.insert(0, 1) = 1.0;
  M.insert(1, 0) = 1.0;
  M.insert(1, 1) = 2.0;
  Eigen::MatrixXcd a(2, 1), b(2, 1);
  a << 1.0, 0.0;
  b << 0.0, 1.0;
  EXPECT_NEAR(md::mac_matrix(a, b, nullptr)(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(md::mac_matrix(a, b, &M)(0, 0), 0.25, 1e-15);
}

TEST(Mac, HandComputedComplexPair) {
  // a = (1, i), b = (1, 1): aᴴb = 1 − i, |aᴴb|² = 2, aᴴa = bᴴb = 2, so MAC = 1/2.
  Eigen::MatrixXcd a(2, 1), b(2, 1);
  a << Complex(1, 0), Complex(0, 1);
  b << Complex(1, 0), Complex(1, 0);
  EXPECT_NEAR(md::mac_matrix(a, b, nullptr)(0, 0), 0.5, 1e-15);
}

TEST(Mac, ShapeAndZeroVectorGuard) {
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(3, 2), b = Eigen::MatrixXcd::Zero(3, 3);
  a(0, 0) = 1.0;
  b(0, 1) = 2.0;
  const Eigen::MatrixXd mac = md::mac_matrix(a, b, nullptr);
  ASSERT_EQ(mac.rows(), 2);
  ASSERT_EQ(mac.cols(), 3);
  EXPECT_TRUE(mac.allFinite());
  EXPECT_DOUBLE_EQ(mac(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(mac(0, 0), 0.0);  // b column 0 is zero
  EXPECT_DOUBLE_EQ(mac(1, 1), 0.0);  // a column 1 is zero
  EXPECT_THROW(md::mac_matrix(a, Eigen::MatrixXcd::Zero(4, 1), nullptr), std::invalid_argument);
  Eigen::SparseMatrix<double> M(4, 4);
  EXPECT_THROW(md::mac_matrix(a, b, &M), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Parity

Eigen::VectorXcd vec(std::initializer_list<Complex> x) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (const Complex& c : x) v(i++) = c;
  return v;
}

TEST(Parity, EvenOddMixed) {
  EXPECT_EQ(md::z_parity(vec({1.0, 2.0, 0.0, 0.5, -1.0, 0.0})), +1);
  EXPECT_EQ(md::z_parity(vec({0.0, 0.0, 1.0, 0.0, 0.0, -2.0})), -1);
  EXPECT_EQ(md::z_parity(vec({1.0, 0.0, 1.0})), 0);
  EXPECT_EQ(md::z_parity(vec({0.0, 0.0, 0.0})), 0);
}

TEST(Parity, ToleranceAndPhase) {
  // ‖Pφ − φ‖ = 2‖φ_z‖ = 0.2, ‖φ‖ = √5.01 ≈ 2.24: even within 0.2, not within 0.05.
  const Eigen::VectorXcd phi = Complex(0.3, -0.8) * vec({1.0, 2.0, 0.1});
  EXPECT_EQ(md::z_parity(phi), +1);
  EXPECT_EQ(md::z_parity(phi, 0.05), 0);
  const Eigen::VectorXcd odd = Complex(0.0, 1.0) * vec({0.05, 0.0, 1.0, 0.0, 0.0, 1.0});
  EXPECT_EQ(md::z_parity(odd), -1);
}

TEST(Parity, RejectsBadInput) {
  EXPECT_THROW(md::z_parity(Eigen::VectorXcd::Ones(4)), std::invalid_argument);
  EXPECT_THROW(md::z_parity(Eigen::VectorXcd::Ones(3), -0.1), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Tracking step

TEST(TrackStep, FollowsShapesAndIsClear) {
  Eigen::MatrixXd mac(2, 3);
  mac << 0.02, 0.97, 0.01, 0.95, 0.03, 0.02;
  const md::TrackStep s = md::track_step(mac, Eigen::Vector2d(1.0, 2.0), Eigen::Vector3d(1.9, 1.1, 3.0));
  EXPECT_EQ(s.assignment, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(s.mac(0), 0.97);
  EXPECT_DOUBLE_EQ(s.mac(1), 0.95);
  EXPECT_FALSE(s.ambiguous);
  EXPECT_TRUE(s.reason.empty());
}

TEST(TrackStep, FrequencyPenaltyBreaksTies) {
  Eigen::MatrixXd mac(1, 2);
  mac << 0.9, 0.9;
  const md::TrackStep s = md::track_step(mac, Eigen::VectorXd::Constant(1, 10.0), Eigen::Vector2d(20.0, 10.5));
  EXPECT_EQ(s.assignment, (std::vector<int>{1}));
}

TEST(TrackStep, MixedShapesAtNearlyEqualFrequenciesAreAmbiguous) {
  Eigen::MatrixXd mac(2, 2);
  mac << 0.5, 0.5, 0.5, 0.5;
  const md::TrackStep s =
      md::track_step(mac, Eigen::Vector2d(1.0, 1.0001), Eigen::Vector2d(1.00002, 1.00008));
  EXPECT_TRUE(s.ambiguous);
  EXPECT_FALSE(s.reason.empty());
}

TEST(TrackStep, TwoSimilarCandidatesAreAmbiguous) {
  // Assigned MACs 0.9 and 0.95 are high, but track 0 sees 0.9 and 0.85.
  Eigen::MatrixXd mac(2, 2);
  mac << 0.9, 0.85, 0.1, 0.95;
  const md::TrackStep s = md::track_step(mac, Eigen::Vector2d(1.0, 1.2), Eigen::Vector2d(1.0, 1.2));
  EXPECT_EQ(s.assignment, (std::vector<int>{0, 1}));
  EXPECT_TRUE(s.ambiguous);
}

TEST(TrackStep, MoreTracksThanCandidates) {
  Eigen::MatrixXd mac(2, 1);
  mac << 0.1, 0.99;
  const md::TrackStep s = md::track_step(mac, Eigen::Vector2d(1.0, 2.0), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(s.assignment, (std::vector<int>{-1, 0}));
  EXPECT_DOUBLE_EQ(s.mac(0), 0.0);
  EXPECT_TRUE(s.ambiguous);
}

TEST(TrackStep, RejectsBadInput) {
  EXPECT_THROW(md::track_step(Eigen::MatrixXd::Ones(2, 2), Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(2)),
               std::invalid_argument);
  md::ModeTrackerOptions o;
  o.f_floor_hz = 0.0;
  EXPECT_THROW(md::track_step(Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1), o),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Curve events on hand-made curves: three points, d = f_a − f_b = −0.8, −0.1, +0.8, so the order
// changes in interval 1 at t = 0.1 / 0.9 of the step.

struct Curves {
  std::vector<double> parameter{0.0, 1.0, 2.0};
  Eigen::MatrixXd f{3, 2};
  std::vector<Eigen::VectorXi> parity;
  std::vector<Eigen::MatrixXd> step_mac;
};

Curves two_curves(int parity_a, int parity_b, double cross_mac) {
  Curves c;
  c.f << 1.0, 1.8, 1.5, 1.6, 2.0, 1.2;
  c.parity.assign(3, Eigen::Vector2i(parity_a, parity_b));
  Eigen::MatrixXd m(2, 2);
  m << 1.0 - cross_mac, cross_mac, cross_mac, 1.0 - cross_mac;
  c.step_mac.assign(2, Eigen::Matrix2d::Identity());
  c.step_mac[1] = m;
  return c;
}

TEST(CurveEvents, SignChangeKinds) {
  struct Case {
    int pa, pb;
    double cross;
    Kind kind;
  };
  for (const Case& k : {Case{+1, -1, 0.5, Kind::Crossing}, Case{+1, +1, 0.05, Kind::Crossing},
                        Case{+1, +1, 0.5, Kind::Switch}, Case{0, -1, 0.5, Kind::Switch}}) {
    SCOPED_TRACE(std::to_string(k.pa) + " " + std::to_string(k.pb) + " " + std::to_string(k.cross));
    const Curves c = two_curves(k.pa, k.pb, k.cross);
    const auto events = md::classify_curve_events(c.parameter, c.f, c.parity, c.step_mac);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].kind, k.kind);
    EXPECT_EQ(events[0].a, 0);
    EXPECT_EQ(events[0].b, 1);
    EXPECT_EQ(events[0].interval, 1);
    EXPECT_NEAR(events[0].parameter, 1.0 + 0.1 / 0.9, 1e-14);
    EXPECT_NEAR(events[0].frequency_hz, 1.5 + 0.5 * 0.1 / 0.9, 1e-14);
  }
}

TEST(CurveEvents, RealRootsAreNotOrdered) {
  // Track 1 is a real root (negative) at the second point; f_a − f_b changes sign but there is
  // no crossing of frequencies.
  Curves c = two_curves(+1, +1, 0.0);
  c.f << 1.0, 1.8, 1.5, -1.6, 2.0, -1.2;
  EXPECT_TRUE(md::classify_curve_events(c.parameter, c.f, c.parity, c.step_mac).empty());
}

TEST(CurveEvents, RejectsInconsistentSizes) {
  Curves c = two_curves(+1, +1, 0.0);
  c.step_mac.pop_back();
  EXPECT_THROW(md::classify_curve_events(c.parameter, c.f, c.parity, c.step_mac), std::invalid_argument);
  c = two_curves(+1, +1, 0.0);
  c.parity[2] = Eigen::VectorXi::Zero(3);
  EXPECT_THROW(md::classify_curve_events(c.parameter, c.f, c.parity, c.step_mac), std::invalid_argument);
}

TEST(CurveEvents, KindNames) {
  EXPECT_STREQ(md::to_string(Kind::Crossing), "crossing");
  EXPECT_STREQ(md::to_string(Kind::Veering), "veering");
  EXPECT_STREQ(md::to_string(Kind::Switch), "switch");
}

// ---------------------------------------------------------------------------------------------
// Synthetic two-mode model, tracked the way the sweep driver does it: K(p) = [[1 + p, c],
// [c, 3 − p]], M = I, p ∈ [0, 2]. Each DOF is embedded as a 3-vector (e1 for DOF 1, e2 for DOF 2)
// so that z_parity applies. Eigenvalues λ = 2 ± √((p − 1)² + c²); f = √λ / 2π. At p = 1 the gap
// in λ is 2c and in frequency (√(2 + c) − √(2 − c)) / 2π.

struct Sweep {
  std::vector<double> parameter;
  Eigen::MatrixXd frequency_hz;  // [points, 2], tracked
  std::vector<Eigen::VectorXi> parity;
  std::vector<Eigen::MatrixXd> step_mac;
  std::vector<md::TrackStep> steps;
};

Sweep two_mode_sweep(double c, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, int points) {
  Eigen::Matrix<double, 3, 2> embed;
  embed << e1, e2;
  Eigen::SparseMatrix<double> M(3, 3);  // identity: the embedding is orthonormal
  M.setIdentity();

  Sweep s;
  s.frequency_hz.resize(points, 2);
  Eigen::MatrixXcd tracked(3, 2);
  Eigen::VectorXd tracked_hz(2);
  for (int k = 0; k < points; ++k) {
    const double p = 2.0 * k / (points - 1);
    Eigen::Matrix2d K;
    K << 1.0 + p, c, c, 3.0 - p;
    // Candidates come ordered by frequency (ascending eigenvalues).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(K);
    const Eigen::MatrixXcd candidates = (embed * eig.eigenvectors()).cast<Complex>();
    const Eigen::VectorXd candidate_hz = eig.eigenvalues().cwiseSqrt() / kTwoPi;

    Eigen::MatrixXcd current(3, 2);
    Eigen::VectorXd current_hz(2);
    if (k == 0) {
      current = candidates;
      current_hz = candidate_hz;
    } else {
      const md::TrackStep step = md::track_step(md::mac_matrix(tracked, candidates, &M), tracked_hz, candidate_hz);
      for (int t = 0; t < 2; ++t) {
        current.col(t) = candidates.col(step.assignment[t]);
        current_hz(t) = candidate_hz(step.assignment[t]);
      }
      s.step_mac.push_back(md::mac_matrix(tracked, current, &M));
      s.steps.push_back(step);
    }
    Eigen::VectorXi parity(2);
    for (int t = 0; t < 2; ++t) parity(t) = md::z_parity(current.col(t));
    s.parameter.push_back(p);
    s.frequency_hz.row(k) = current_hz.transpose();
    s.parity.push_back(parity);
    tracked = current;
    tracked_hz = current_hz;
  }
  return s;
}

const Eigen::Vector3d kX(1.0, 0.0, 0.0), kY(0.0, 1.0, 0.0), kZ(0.0, 0.0, 1.0);

void expect_one_crossing_at_one(const Sweep& s) {
  const double half_step = 0.5 * (s.parameter[1] - s.parameter[0]);
  for (const md::TrackStep& step : s.steps) {
    EXPECT_FALSE(step.ambiguous) << step.reason;
    EXPECT_NEAR(step.mac(0), 1.0, 1e-12);
    EXPECT_NEAR(step.mac(1), 1.0, 1e-12);
  }
  const auto events = md::classify_curve_events(s.parameter, s.frequency_hz, s.parity, s.step_mac);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::Crossing);
  EXPECT_NEAR(events[0].parameter, 1.0, half_step);
  EXPECT_NEAR(events[0].frequency_hz, std::sqrt(2.0) / kTwoPi, 0.01 * std::sqrt(2.0) / kTwoPi);
  EXPECT_EQ(events[0].gap_hz, 0.0);
}

TEST(TwoModeSweep, OppositeParityCrosses) {
  // 21 points put p = 1 on the grid (an exact double root, d = 0 there); 20 points do not.
  for (int points : {21, 20}) {
    SCOPED_TRACE(points);
    const Sweep s = two_mode_sweep(0.0, kX, kZ, points);
    for (const Eigen::VectorXi& p : s.parity) {
      EXPECT_EQ(p(0), +1);
      EXPECT_EQ(p(1), -1);
    }
    // Track 0 stays DOF 1 (1 + p rising), track 1 stays DOF 2 (3 − p falling).
    EXPECT_LT(s.frequency_hz(0, 0), s.frequency_hz(0, 1));
    EXPECT_GT(s.frequency_hz(points - 1, 0), s.frequency_hz(points - 1, 1));
    expect_one_crossing_at_one(s);
  }
}

TEST(TwoModeSweep, UncoupledSameParityCrosses) {
  // c = 0 with both DOFs even: nothing couples them, the tracks keep their shapes, and the
  // classifier calls it a crossing from the cross-MAC ≈ 0 alone.
  for (int points : {21, 20}) {
    SCOPED_TRACE(points);
    const Sweep s = two_mode_sweep(0.0, kX, kY, points);
    for (const Eigen::VectorXi& p : s.parity) {
      EXPECT_EQ(p(0), +1);
      EXPECT_EQ(p(1), +1);
    }
    for (const Eigen::MatrixXd& m : s.step_mac) {
      EXPECT_LT(m(0, 1), 1e-12);
      EXPECT_LT(m(1, 0), 1e-12);
    }
    expect_one_crossing_at_one(s);
  }
}

TEST(TwoModeSweep, CoupledSameParityVeers) {
  const double c = 0.1;
  const Sweep s = two_mode_sweep(c, kX, kY, 21);
  // The tracks never change order: track 0 is always the lower frequency.
  for (Eigen::Index k = 0; k < s.frequency_hz.rows(); ++k) EXPECT_LT(s.frequency_hz(k, 0), s.frequency_hz(k, 1));
  // Per step the shapes turn by at most 22.5° (at p = 0.9 → 1 → 1.1), so each cross-MAC stays
  // ≤ sin² 22.5° ≈ 0.146: the exchange shows only over the window.
  double largest_cross = 0.0;
  for (const Eigen::MatrixXd& m : s.step_mac) largest_cross = std::max({largest_cross, m(0, 1), m(1, 0)});
  EXPECT_NEAR(largest_cross, std::pow(std::sin(kTwoPi / 16.0), 2), 1e-9);

  const auto events = md::classify_curve_events(s.parameter, s.frequency_hz, s.parity, s.step_mac);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, Kind::Veering);
  EXPECT_EQ(events[0].a, 0);
  EXPECT_EQ(events[0].b, 1);
  EXPECT_NEAR(events[0].parameter, 1.0, 0.05);
  const double gap = (std::sqrt(2.0 + c) - std::sqrt(2.0 - c)) / kTwoPi;
  EXPECT_NEAR(events[0].gap_hz, gap, 1e-12 * gap);
  EXPECT_NEAR(events[0].frequency_hz, 0.5 * (std::sqrt(2.0 + c) + std::sqrt(2.0 - c)) / kTwoPi, 1e-12);
}

TEST(TwoModeSweep, VeeringNeedsTheShapeExchange) {
  // The same curves without the exchange (cross-MACs zeroed) are two modes approaching and
  // separating: no event.
  Sweep s = two_mode_sweep(0.1, kX, kY, 21);
  for (Eigen::MatrixXd& m : s.step_mac) m = Eigen::Matrix2d::Identity();
  EXPECT_TRUE(md::classify_curve_events(s.parameter, s.frequency_hz, s.parity, s.step_mac).empty());
}

}  // namespace
