// (a) A torque-free rigid body spinning about a principal axis through its fixed centre of mass:
// stable about the axes of largest and smallest moment, unstable about the intermediate one.
//
// One NCF body (r_i at the centroid, pinned there by NodeToGround on coordinates 0..2, plus its six
// rigidity conditions) in the frame rotating at Ω about Z. The reference placement is a relative
// equilibrium when Z is a principal axis. The linearization is docs/theory/rotating_frame_and_linearization.md §3:
//   M δq̈ + 2ΩG δq̇ + K δq + Φ_qᵀ δλ = 0,  Φ_q δq = 0,  K = −Ω²Pc + Σλ_k∇²Φ_k,
// with λ from the equilibrium Φ_qᵀλ = Ω²Pc q (least squares, residual checked). Reference: Euler's
// equations linearized about a principal axis, closed_form_spin.hpp (E1).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "core/body/ncf_body.hpp"
#include "core/constraints/constraint_set.hpp"
#include "core/model/rotating_frame.hpp"
#include "modal/constrained/constrained_eigen.hpp"
#include "spin/closed_form_spin.hpp"

namespace {

namespace md = spinflate::modal;
namespace cf = spinflate::testing::spin;
using Complex = std::complex<double>;
using Solver = md::ConstrainedEigenOptions::Solver;

struct SpinningBody {
  md::ConstrainedProblem problem;
  Eigen::VectorXd lambda;
  double equilibrium_residual = 0.0;  ///< ‖Φ_qᵀλ − Ω²Pc q‖ / ‖Ω²Pc q‖
};

// Body of mass m with central inertia diag(Ix, Iy, Iz) (global = body axes), spin Ω about Z.
// d = r_j − r_i has length L along X (L = 0.2 m as in docs/theory/rotating_frame_and_linearization.md §3.3: half the 0.4 m cube edge).
SpinningBody spinning_body(const Eigen::Vector3d& I, double spin, bool constraint_hessian, double L = 0.2) {
  using namespace spinflate;
  body::NcfBodyFrame frame;
  frame.ri = Eigen::Vector3d::Zero();
  frame.rj = Eigen::Vector3d(L, 0, 0);
  frame.u = Eigen::Vector3d::UnitY();
  frame.v = Eigen::Vector3d::UnitZ();
  body::RigidInertia inertia;
  inertia.mass = 5.0;
  inertia.centroid = Eigen::Vector3d::Zero();
  inertia.inertia_about_centroid = I.asDiagonal();
  const body::NcfMatrix M12 = body::ncf_mass_matrix(body::ncf_mass_scalar(frame, inertia));
  const Eigen::SparseMatrix<double> M = Eigen::MatrixXd(M12).sparseView();
  const model::RotatingFrameMatrices rf = model::rotating_frame_matrices(M);

  constraints::ConstraintSet cs(12);
  cs.add(constraints::BodyRigidity(0, frame), "rigidity");
  cs.add(constraints::NodeToGround(0, frame.ri), "centre of mass pinned");
  const Eigen::VectorXd q = body::reference_coordinates(frame);
  EXPECT_LT(cs.residual(q).norm(), 1e-14);

  SpinningBody out;
  md::SparseMatrix J;
  cs.jacobian(q, J);
  // Relative equilibrium: −Ω²Pc q + Φ_qᵀλ = 0 (no elastic or external force).
  const Eigen::VectorXd centrifugal = spin * spin * (rf.Pc * q);
  const Eigen::MatrixXd JT = Eigen::MatrixXd(J).transpose();
  out.lambda = JT.colPivHouseholderQr().solve(centrifugal);
  out.equilibrium_residual = (JT * out.lambda - centrifugal).norm() / centrifugal.norm();

  std::vector<Eigen::Triplet<double>> t;
  if (constraint_hessian) cs.hessian_weighted(out.lambda, t);
  md::SparseMatrix H(12, 12);
  H.setFromTriplets(t.begin(), t.end());
  out.problem.M = M;
  out.problem.C = 2.0 * spin * rf.G;
  out.problem.K = md::SparseMatrix(-spin * spin * rf.Pc) + H;
  out.problem.Phi_q = J;
  return out;
}

// 3 rotational freedoms: ±iΩ, the nutation pair (or ±σ) and the free spin angle (zero); without
// the Hessian term there are 6 non-zero roots, 4 of them kept (one per conjugate pair).
md::ConstrainedEigenResult solve(const md::ConstrainedProblem& p, Solver s, int modes = 3) {
  md::ConstrainedEigenOptions opt;
  opt.modes = modes;
  opt.solver = s;
  return md::constrained_eigen(p, opt);
}

// Index of the root closest to `target`, or −1 when there are none.
Eigen::Index closest(const Eigen::VectorXcd& r, Complex target) {
  if (r.size() == 0) return -1;
  Eigen::Index best = 0;
  (r.array() - target).abs().minCoeff(&best);
  return best;
}

double max_real_part(const Eigen::VectorXcd& r) {
  double m = -1e300;
  for (Eigen::Index i = 0; i < r.size(); ++i) m = std::max(m, r(i).real());
  return m;
}

const char* name(Solver s) { return s == Solver::Krylov ? "Krylov" : s == Solver::DenseQZ ? "DenseQZ" : "NullSpace"; }

// The worked case of docs/theory/rotating_frame_and_linearization.md §3.3: seed sub-satellite, I = diag(6.9, 6.9, 11.8), Ω = 2 rad/s.
// Closed form (E1): ±iΩ√((I3−I1)(I3−I2)/(I1I2)) = ±2·4.9/6.9 i = ±1.420290i and the tilt ±iΩ.
TEST(SpinningRigidBody, SeedSubSatelliteNutationAndTilt) {
  const Eigen::Vector3d I(6.9, 6.9, 11.8);
  const double spin = 2.0;
  const SpinningBody b = spinning_body(I, spin, true);
  EXPECT_LT(b.equilibrium_residual, 1e-12);
  // λ of Φ1 = d·d − L² and Φ2 = u·u − 1 (docs/theory/rotating_frame_and_linearization.md §3.3 quotes 295 and 11.8): from the r_j and u rows of
  // the equilibrium, 2λ1 d = Ω² J_x/L² d and 2λ2 u = Ω² J_y u, J = central second moments
  // (J_x = ½(I_y + I_z − I_x) = 5.9), so λ1 = Ω²J_x/(2L²) = 295, λ2 = Ω²J_y/2 = 11.8.
  EXPECT_NEAR(b.lambda(0), 295.0, 1e-9);
  EXPECT_NEAR(b.lambda(1), 11.8, 1e-12);
  const Complex nut = cf::euler_nutation_root(I(0), I(1), I(2), spin);
  EXPECT_NEAR(nut.imag(), 1.420290, 1e-6);  // closed form vs docs/theory/rotating_frame_and_linearization.md §3.3's quoted value
  for (Solver s : {Solver::DenseQZ, Solver::Krylov}) {
    SCOPED_TRACE(name(s));
    const md::ConstrainedEigenResult e = solve(b.problem, s);
    ASSERT_EQ(e.r.size(), 2) << "two oscillatory pairs expected";
    EXPECT_NEAR(e.r(0).imag(), nut.imag(), 1e-6 * spin);
    EXPECT_NEAR(e.r(1).imag(), spin, 1e-6 * spin);
    EXPECT_LT(std::abs(max_real_part(e.r)), 1e-6 * spin);
    EXPECT_GT(e.frequency_hz()(0), 0.0);
    EXPECT_GE(e.zero_r.size(), 1) << "the free spin angle is a zero mode";
  }
}

// Without Σλ∇²Φ (seed Eq. 28 as written) the same body shows a spurious instability. docs/theory/rotating_frame_and_linearization.md §3.3
// (an independent computation) gives ±2 (real) and ±0.704 ± 0.290i; the closed form has none of
// them. The test asserts what matters (a root with Re r > 0, and no root at the nutation
// frequency) and the quoted values loosely.
TEST(SpinningRigidBody, SeedLinearizationWithoutConstraintHessianIsWrong) {
  const Eigen::Vector3d I(6.9, 6.9, 11.8);
  const double spin = 2.0;
  const SpinningBody b = spinning_body(I, spin, false);
  const Complex nut = cf::euler_nutation_root(I(0), I(1), I(2), spin);
  for (Solver s : {Solver::DenseQZ, Solver::Krylov}) {
    SCOPED_TRACE(name(s));
    const md::ConstrainedEigenResult e = solve(b.problem, s, 6);
    ASSERT_EQ(e.r.size(), 4);
    EXPECT_GT(max_real_part(e.r), 0.1 * spin) << "spurious growth expected without the Hessian term";
    const Eigen::Index k = closest(e.r, nut);
    EXPECT_GT(std::abs(e.r(k) - nut), 0.02 * std::abs(nut)) << "the seed linearization must miss the nutation";
    // docs/theory/rotating_frame_and_linearization.md §3.3's numbers.
    const Eigen::Index kr = closest(e.r, Complex(2.0, 0.0));
    EXPECT_NEAR(e.r(kr).real(), 2.0, 0.01);
    EXPECT_LT(e.frequency_hz()(kr), 0.0) << "a real root reports a negative frequency";
    const Eigen::Index kc = closest(e.r, Complex(0.704, 0.290));
    const Eigen::Index kc2 = closest(e.r, Complex(-0.704, 0.290));
    EXPECT_LT(std::min(std::abs(e.r(kc) - Complex(0.704, 0.290)), std::abs(e.r(kc2) - Complex(-0.704, 0.290))), 0.01);
  }
}

// All three principal axes of one body, I = (5, 7, 10) (triangle inequality holds): spin about
// the largest and the smallest is stable with the nutation of (E1); about the intermediate one a
// real root of growth rate Ω√((I3−I1)(I2−I3)/(I1I2)) appears, reported with a negative frequency.
TEST(SpinningRigidBody, AllThreeAxes) {
  const double Ia = 5.0, Ib = 7.0, Ic = 10.0, spin = 1.5;
  struct Case {
    Eigen::Vector3d I;  // (x, y, z); the spin axis is z
    bool stable;
  };
  const std::vector<Case> cases = {
      {Eigen::Vector3d(Ia, Ib, Ic), true},   // about the largest
      {Eigen::Vector3d(Ib, Ic, Ia), true},   // about the smallest
      {Eigen::Vector3d(Ia, Ic, Ib), false},  // about the intermediate
  };
  for (const Case& c : cases) {
    const SpinningBody b = spinning_body(c.I, spin, true);
    EXPECT_LT(b.equilibrium_residual, 1e-12);
    const Complex ref = cf::euler_nutation_root(c.I(0), c.I(1), c.I(2), spin);
    for (Solver s : {Solver::DenseQZ, Solver::Krylov}) {
      SCOPED_TRACE(std::string(name(s)) + " I3 = " + std::to_string(c.I(2)));
      const md::ConstrainedEigenResult e = solve(b.problem, s);
      const Eigen::VectorXd f = e.frequency_hz();
      if (c.stable) {
        ASSERT_EQ(e.r.size(), 2);
        EXPECT_LT(std::abs(max_real_part(e.r)), 1e-6 * spin);
        const Eigen::Index k = closest(e.r, ref);
        EXPECT_NEAR(e.r(k).imag(), ref.imag(), 0.02 * std::abs(ref));
        EXPECT_NEAR(e.r(k).imag(), ref.imag(), 1e-6 * spin);  // it is exact; 2 % is the bound
        EXPECT_GT(f(k), 0.0);
      } else {
        ASSERT_EQ(e.r.size(), 3) << "iΩ and the real pair ±σ";
        const double sigma = spin * std::sqrt((c.I(2) - c.I(0)) * (c.I(1) - c.I(2)) / (c.I(0) * c.I(1)));
        EXPECT_NEAR(ref.real(), sigma, 1e-14);
        const Eigen::Index k = closest(e.r, Complex(sigma, 0.0));
        EXPECT_NEAR(e.r(k).real(), sigma, 0.02 * sigma);
        EXPECT_NEAR(e.r(k).real(), sigma, 1e-6 * spin);
        EXPECT_EQ(e.r(k).imag(), 0.0);
        EXPECT_LT(f(k), 0.0) << "a divergent root must not be reported as a frequency";
        EXPECT_NEAR(f(k), -sigma / (2 * cf::kPi), 1e-6 * spin);
        const Eigen::Index km = closest(e.r, Complex(-sigma, 0.0));
        EXPECT_NEAR(e.r(km).real(), -sigma, 1e-6 * spin);
        const Eigen::Index kt = closest(e.r, Complex(0.0, spin));
        EXPECT_NEAR(e.r(kt).imag(), spin, 1e-6 * spin);
      }
    }
  }
}

// Sweep the spin-axis moment I3 across [I1, I2] = [6, 8] (others fixed; triangle inequality holds
// for 2 < I3 < 14). Closed form (E1): stable for I3 < 6 and I3 > 8, unstable in between. The
// library's classification (a root with Re r > 0) is bisected to locate both critical values;
// they must be within 2 % of 6 and 8. The roots along the sweep follow (E1).
TEST(SpinningRigidBody, IntermediateAxisCriticalInertias) {
  const double I1 = 6.0, I2 = 8.0, spin = 1.0;
  auto unstable = [&](double I3, Solver s) {
    const SpinningBody b = spinning_body(Eigen::Vector3d(I1, I2, I3), spin, true);
    const md::ConstrainedEigenResult e = solve(b.problem, s);
    return max_real_part(e.r) > 1e-6 * spin;
  };
  for (Solver s : {Solver::DenseQZ, Solver::Krylov}) {
    SCOPED_TRACE(name(s));
    // Sweep, and compare every root with (E1).
    std::vector<double> grid;
    for (double I3 = 3.0; I3 <= 11.0 + 1e-9; I3 += 0.25) grid.push_back(I3);
    std::vector<bool> flag;
    for (double I3 : grid) {
      const SpinningBody b = spinning_body(Eigen::Vector3d(I1, I2, I3), spin, true);
      ASSERT_LT(b.equilibrium_residual, 1e-12);
      const md::ConstrainedEigenResult e = solve(b.problem, s);
      const Complex ref = cf::euler_nutation_root(I1, I2, I3, spin);
      const bool is_unstable = max_real_part(e.r) > 1e-6 * spin;
      flag.push_back(is_unstable);
      if (std::abs(ref) < 1e-9) continue;  // exactly at a critical value (I3 = 6 or 8): double zero
      const Eigen::Index k = closest(e.r, ref);
      ASSERT_GE(k, 0);
      EXPECT_LT(std::abs(e.r(k) - ref), 1e-5 * spin) << "I3 = " << I3;
      EXPECT_EQ(is_unstable, ref.real() > 0.0) << "I3 = " << I3;
    }
    // Bracket the first and last unstable grid points and bisect the classification.
    int first = -1, last = -1;
    for (size_t i = 0; i < flag.size(); ++i)
      if (flag[i]) {
        if (first < 0) first = static_cast<int>(i);
        last = static_cast<int>(i);
      }
    ASSERT_GT(first, 0);
    ASSERT_LT(last, static_cast<int>(grid.size()) - 1);
    double lo = grid[first - 1], hi = grid[first];  // stable, unstable
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (unstable(mid, s) ? hi : lo) = mid;
    }
    const double lower = 0.5 * (lo + hi);
    lo = grid[last];
    hi = grid[last + 1];  // unstable, stable
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (unstable(mid, s) ? lo : hi) = mid;
    }
    const double upper = 0.5 * (lo + hi);
    EXPECT_NEAR(lower, I1, 0.02 * I1);
    EXPECT_NEAR(upper, I2, 0.02 * I2);
    // In fact much closer: the growth rate near I3 = I1 is ∝ √(I3 − I1), so the 1e-6 Ω threshold
    // on Re r places the edge within ~1e-12·I of the exact value.
    EXPECT_NEAR(lower, I1, 1e-6 * I1);
    EXPECT_NEAR(upper, I2, 1e-6 * I2);
  }
}

}  // namespace
