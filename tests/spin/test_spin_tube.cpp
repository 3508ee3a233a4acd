// Spinning / inflated tube against closed-form theory and published rotating-beam results:
//  (b) rotating cantilever, flapwise and chordwise first frequencies (Wright et al. 1982);
//  (e) closed pressurized tube: membrane strains, and the symmetry of the closed-volume
//      pressure stiffness on the constraint null space (docs/theory/follower_pressure_and_caps.md §3);
//  (f) ring ovalization (n = 2) frequency rising with pressure (pressurized ring, (R1)–(R2)).
// All references: closed_form_spin.hpp (checked against published numbers in
// test_spin_references.cpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "integrators/static_equilibrium.hpp"
#include "modal/sweep/operating_point.hpp"
#include "spin/closed_form_spin.hpp"
#include "spin/spin_models.hpp"

namespace {

namespace cf = spinflate::testing::spin;
namespace md = spinflate::modal;
using spinflate::model::LoadState;
using spinflate::model::SystemModel;

md::OperatingPointOptions point_options(int modes) {
  md::OperatingPointOptions o;
  // The default 1e-10 is at the round-off floor of the spinning 30×6 tube: Newton stalls at a
  // relative residual of 2.1e-10 and the operating point fails (reported to the lead).
  o.statics.tolerance = 1e-9;
  o.eigen.modes = modes;
  o.eigen.solver = md::ConstrainedEigenOptions::Solver::Krylov;
  return o;
}

// ---------------------------------------------------------------------------------------------
// (b) Rotating cantilever, root on the spin axis (zero hub radius), tube along X, spin about Z.
//
// The root ring is pinned to a body held fixed in the rotating frame (a driven hub), the tip is
// free. Flapwise = out of the plane of rotation (Z), chordwise = in the plane (Y). References:
// (B1) by shooting — reproduces Wright, Smith, Thresher & Wang, J. Appl. Mech. 49:197–202 (1982)
// Table 1 (3.5160, 3.6816, 4.1373, 4.7973 at γ = 0..3) — and (B2) ω_c² = ω_f² − Ω².
// The ratio ω(Ω)/ω(0) is compared, with γ = Ω√(ρAL⁴/EI_eff) and EI_eff from the model's own
// non-rotating frequency (EI_eff = (ω0/3.5160)² ρA L⁴), so that the shell's small offsets from
// Euler–Bernoulli (shear, section discretization) cancel; ω0 itself is checked against the
// Euler–Bernoulli cantilever within 2 %.
TEST(SpinTube, RotatingCantileverFlapwiseAndChordwise) {
  cf::TubeCase tc;  // 3 m, R = 0.05, t = 1 mm, as scenarios/coupled_tube.yaml
  tc.axial = 30;
  const SystemModel sys = tc.build();
  const md::OperatingPointOptions opt = point_options(6);

  const md::OperatingPoint p0 = md::analyse_operating_point(sys, LoadState{0.0, 0.0}, opt);
  ASSERT_TRUE(p0.ok) << p0.message;
  const double w0 = p0.eigen.r(0).imag();
  const double w0_eb = 3.5160 * tc.bending_scale();
  std::printf("[rotating cantilever] omega0 = %.5f rad/s, Euler-Bernoulli %.5f\n", w0, w0_eb);
  EXPECT_NEAR(w0, w0_eb, 0.02 * w0_eb);
  EXPECT_NEAR(p0.eigen.r(1).imag(), w0, 1e-6 * w0);  // the axisymmetric pair
  const double scale_eff = w0 / 3.5160;              // √(EI_eff/(ρAL⁴))

  const md::OperatingPoint* warm = &p0;
  std::vector<md::OperatingPoint> points;
  points.reserve(3);
  for (double gamma_nominal : {1.0, 2.0, 3.0}) {
    const double spin = gamma_nominal * tc.bending_scale();
    points.push_back(md::analyse_operating_point(sys, LoadState{spin, 0.0}, opt, warm));
    const md::OperatingPoint& p = points.back();
    ASSERT_TRUE(p.ok) << p.message;
    warm = &p;
    const double gamma = spin / scale_eff;
    const double mu_f = cf::rotating_cantilever_flapwise(gamma)[0];
    const double ratio_f = mu_f / 3.5160, ratio_c = std::sqrt(mu_f * mu_f - gamma * gamma) / 3.5160;
    // Identify the modes by the direction of the tube's translations.
    double wf = -1, wc = -1;
    for (Eigen::Index k = 0; k < p.eigen.r.size(); ++k) {
      if (std::abs(p.eigen.r(k).imag()) < 1e-9) continue;
      const Eigen::Vector3d fr = cf::translation_fractions(sys, p.eigen.shapes.col(k));
      if (wf < 0 && fr(2) > 0.9) wf = p.eigen.r(k).imag();
      if (wc < 0 && fr(1) > 0.6) wc = p.eigen.r(k).imag();
      EXPECT_LT(std::abs(p.eigen.r(k).real()), 1e-6 * std::abs(p.eigen.r(k))) << "stable, undamped";
    }
    ASSERT_GT(wf, 0) << "no flapwise mode at gamma " << gamma;
    ASSERT_GT(wc, 0) << "no chordwise mode at gamma " << gamma;
    std::printf("[rotating cantilever] gamma %.4f: flap %.5f (ref %.5f), chord %.5f (ref %.5f)\n", gamma, wf / w0,
                ratio_f, wc / w0, ratio_c);
    EXPECT_NEAR(wf / w0, ratio_f, 0.02 * ratio_f) << "gamma " << gamma;
    EXPECT_NEAR(wc / w0, ratio_c, 0.02 * ratio_c) << "gamma " << gamma;
    // The stiffening must be there at all (guards against a test that passes with Ω ignored):
    EXPECT_GT(wf / w0 - 1.0, 0.5 * (ratio_f - 1.0));
  }
}

// ---------------------------------------------------------------------------------------------
// (e) Closed pressurized tube: root ring on a fixed body, tip ring on a free body, caps on.
// Far from the ends the wall is in the membrane state of closed_form_spin.hpp (P1):
//   ε_θ = PR/(Et)(1 − ν/2),  ε_x = PR/(2Et)(1 − 2ν).
// Measured at mid-length: ε_θ from the mean radius of the middle ring; ε_x from the change of
// the axial distance between the rings at L/4 and 3L/4 (the pinned end rings cannot expand, which
// disturbs the strains within a bending boundary layer of length ~√(Rt) ≈ 7 mm — smeared over
// about one element by the mesh — so the tip displacement / L is only checked loosely).
// P = 400 Pa keeps the strains ~1e-4, where the geometric nonlinearity is ~1e-4 relative.
TEST(SpinTube, ClosedTubeMembraneStrains) {
  cf::TubeCase tc;
  tc.axial = 24;
  tc.tip_body = true;
  tc.tip_mass = 1.0;
  const SystemModel sys = tc.build();
  const double P = 400.0;
  spinflate::integrators::StaticOptions so;
  so.pressure = P;
  const auto eq = spinflate::integrators::static_equilibrium(sys, so);
  ASSERT_TRUE(eq.converged) << eq.message;
  const auto& mesh = sys.tube().mesh();
  const Eigen::Vector3d a = mesh.axis;
  auto ring_mean = [&](int i, bool radial) {
    double s = 0;
    for (int j = 0; j < mesh.circumferential; ++j) {
      const int n = mesh.node(i, j);
      const Eigen::Vector3d r = eq.q.segment<3>(9 * n) - mesh.origin;
      s += radial ? (r - r.dot(a) * a).norm() : r.dot(a);
    }
    return s / mesh.circumferential;
  };
  const int mid = mesh.axial / 2, i1 = mesh.axial / 4, i3 = 3 * mesh.axial / 4;
  const double eps_theta = ring_mean(mid, true) / tc.radius - 1.0;
  const double x1 = i1 * tc.length / mesh.axial, x3 = i3 * tc.length / mesh.axial;
  const double eps_x = (ring_mean(i3, false) - ring_mean(i1, false)) / (x3 - x1) - 1.0;
  const double ref_theta = cf::closed_cylinder_hoop_strain(P, tc.radius, tc.thickness, tc.E, tc.nu);
  const double ref_x = cf::closed_cylinder_axial_strain(P, tc.radius, tc.thickness, tc.E, tc.nu);
  const auto& tip = sys.bodies()[1];
  const double tip_x = (eq.q.segment<3>(tip.offset) - sys.reference_coordinates().segment<3>(tip.offset)).dot(a);
  std::printf("[closed tube] eps_theta %.6e (ref %.6e), eps_x %.6e (ref %.6e), tip/L %.6e\n", eps_theta, ref_theta,
              eps_x, ref_x, tip_x / tc.length);
  EXPECT_NEAR(eps_theta, ref_theta, 0.01 * ref_theta);
  EXPECT_NEAR(eps_x, ref_x, 0.02 * ref_x);
  // Tip displacement / L: the membrane value plus the end zones, where the restrained hoop strain
  // raises ε_x towards σ_x(1 − ν²)/E = 2.3 ε_x; over two end elements of 24 that is ≲ +15 %.
  EXPECT_GT(tip_x / tc.length, 0.98 * ref_x);
  EXPECT_LT(tip_x / tc.length, 1.15 * ref_x);
  // Symmetric: no lateral tip motion.
  EXPECT_LT((eq.q.segment<3>(tip.offset) - sys.reference_coordinates().segment<3>(tip.offset) - tip_x * a).norm(),
            1e-6 * std::abs(tip_x));
}

// Q = P ∂V/∂q and K_p = −∂Q/∂q symmetric on the tangent space of the constraints, for the closed
// volume (tube wall + the two caps). Derivation (tangent vector fields X, Y on the constraint
// manifold, where Q·Y = P Y(V)): X(Q·Y) − Y(Q·X) = P[X,Y]V = Q·[X,Y], and the left side is
// Yᵀ(∂Q/∂q)X − Xᵀ(∂Q/∂q)Y + Q·[X,Y], so Nᵀ K_p N is symmetric at every point of the manifold.
// This needs Q·t = P dV(t) for every tangent t, i.e. a watertight surface. The end rings are
// pinned in position only (docs/theory/model_facts.md §3), so the nodal gradients of the end-ring nodes are free; the
// cubic edge between two pinned nodes then moves off the cap's boundary and the surface leaks.
// Checked below on two families of tangents: all of them, and those that hold the end-ring
// gradients fixed and the tip body's attitude (it may only translate, so the pinned ring nodes,
// their fixed gradients and the cap all translate together: watertight). Holding the gradients
// alone is not enough: a fixed r_y does not keep the edge on a cap that turns with the tip body.
//
// Q·t is compared with P dV(t), dV(t) = d/ds V(q + s t) at s = 0 by finite differences. The
// comparison must not depend on the host: the tangents are drawn by projecting random vectors
// onto the null space (the orthogonal projector is unique, unlike a null-space basis, whose
// columns a pivoted QR picks by round-off), and the finite-difference error is estimated, not
// assumed. With D(h) the central difference, D(h) = dV + c h² + O(h⁴) + δ/h (δ the round-off
// of V), Richardson's D_R = (4 D(h/2) − D(h))/3 removes the h² term, and
//   |D_R − dV| ≲ |D_R − D(h/2)| (the h² term of D(h/2), which bounds D_R's O(h⁴) remainder)
//              + 3 δ/h,   δ = 64 ε V (a few ε per term of a sum over ~10³ quadrature points,
//                                      √N accumulation, with margin).
// The "fd bound" is that estimate relative to |Q·t|: where the surface is watertight the mismatch
// must lie below it; where it leaks, far above it.
enum class Held { Nothing, RingGradientsAndTipAttitude };

struct PressureSymmetry {
  double skew = 0.0;      ///< ‖R − Rᵀ‖/‖R‖, R = NᵀK_pN on the chosen tangent space
  double mismatch = 0.0;  ///< max over random tangents t of |Q·t − P D_R(t)| / |Q·t|
  double fd_bound = 0.0;  ///< max over the same t of the finite-difference error estimate, relative
};

const char* name_of(Held held) {
  switch (held) {
    case Held::Nothing: return "nothing held      ";
    case Held::RingGradientsAndTipAttitude: return "gradients+attitude";
  }
  return "";
}

PressureSymmetry pressure_symmetry(bool caps, Held held, bool rigid_ring = false, bool at_reference = false) {
  cf::TubeCase tc;
  tc.axial = 6;
  tc.tip_body = true;
  tc.caps = caps;
  tc.rigid_ring = rigid_ring;
  const SystemModel sys = tc.build();
  const double P = 2000.0;
  spinflate::integrators::StaticOptions so;
  so.pressure = P;
  so.tolerance = 1e-9;
  auto eq = spinflate::integrators::static_equilibrium(sys, so);
  EXPECT_TRUE(eq.converged) << eq.message;
  if (at_reference) eq.q = sys.reference_coordinates();  // K_p below does not involve λ
  const Eigen::MatrixXd Kp = Eigen::MatrixXd(sys.tangent_stiffness(eq.q, eq.lambda, P, false)) -
                             Eigen::MatrixXd(sys.tangent_stiffness(eq.q, eq.lambda, 0.0, false));
  const int n = sys.n_coordinates();
  // Linear conditions on t: the constraint Jacobian, plus t_c = 0 for every held coordinate c
  // (the end-ring gradients r_x, r_y), plus, for a held attitude, δ(r_j − r_i) = δu = δv = 0 of
  // the tip body (NCF e = [r_i, r_j, u, v]).
  std::vector<Eigen::VectorXd> extra;
  auto unit_row = [n](int c) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    r(c) = 1.0;
    return r;
  };
  if (held == Held::RingGradientsAndTipAttitude) {
    for (int ring : {0, tc.axial})
      for (int j = 0; j < tc.circumferential; ++j)
        for (int c = 3; c < 9; ++c) extra.push_back(unit_row(9 * sys.tube().mesh().node(ring, j) + c));
    const int o = sys.bodies()[1].offset;
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd d = unit_row(o + 3 + c);
      d(o + c) = -1.0;
      extra.push_back(d);
    }
    for (int c = 6; c < 12; ++c) extra.push_back(unit_row(o + c));
  }
  const Eigen::MatrixXd J = Eigen::MatrixXd(sys.constraint_jacobian(eq.q));
  Eigen::MatrixXd A(n, J.rows() + static_cast<Eigen::Index>(extra.size()));  // conditions as columns
  A.leftCols(J.rows()) = J.transpose();
  for (size_t k = 0; k < extra.size(); ++k) A.col(J.rows() + static_cast<Eigen::Index>(k)) = extra[k];
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::MatrixXd Q = qr.householderQ();
  const Eigen::MatrixXd range = Q.leftCols(qr.rank()), N = Q.rightCols(n - qr.rank());
  const Eigen::MatrixXd R = N.transpose() * Kp * N;  // its skew norm is basis-invariant (N orthonormal)
  PressureSymmetry out;
  out.skew = (R - R.transpose()).norm() / R.norm();
  std::mt19937 gen(7);
  std::normal_distribution<double> g;
  const Eigen::VectorXd load = sys.pressure_load(eq.q, P);
  const double V = std::abs(sys.enclosed_volume(eq.q)), eps = std::numeric_limits<double>::epsilon();
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd w(n);
    for (Eigen::Index i = 0; i < n; ++i) w(i) = g(gen);
    const Eigen::VectorXd t = w - range * (range.transpose() * w);  // projected onto the null space
    const double h = 1e-4 / t.cwiseAbs().maxCoeff();                  // 0.1 mm at the largest entry
    auto central = [&](double step) {
      return (sys.enclosed_volume(eq.q + step * t) - sys.enclosed_volume(eq.q - step * t)) / (2 * step);
    };
    const double d_h = central(h), d_h2 = central(h / 2), d_r = (4 * d_h2 - d_h) / 3;
    const double qt = std::abs(load.dot(t));
    out.mismatch = std::max(out.mismatch, std::abs(load.dot(t) - P * d_r) / qt);
    out.fd_bound = std::max(out.fd_bound, P * (std::abs(d_r - d_h2) + 3 * 64 * eps * V / h) / qt);
  }
  std::printf("[pressure stiffness] caps %d, rings %s, %s, %s: |skew|/|K| %.3e, |Q.t - P dV.t| rel %.3e (fd bound %.1e)\n",
              caps ? 1 : 0, rigid_ring ? "rigid " : "pinned", name_of(held), at_reference ? "at q_ref" : "at q_eq ",
              out.skew, out.mismatch, out.fd_bound);
  return out;
}

// Pinned rings (the seed's model). In the reference state the cubic edges between the end-ring
// nodes lie in the cap planes and bound exactly the cap areas (mesh::end_ring_area integrates the
// edge curve), so with the caps on and the ring gradients and the tip attitude held, the surface
// stays closed along t and Q·t = P dV(t) within the finite-difference error (measured 2e-10 against
// a bound of 3e-7); without the caps the missing cap work leaves O(1) on the same tangents. At the
// inflated equilibrium the pinned rings' gradients have tilted out of the cap planes: the surface
// leaks at the rings even before t moves it (measured 3e-5 on the held tangents, 100× the bound),
// and with free ring gradients the leak is percent-sized. The caps still reduce the skew part of
// NᵀK_pN on the whole null space by an order of magnitude (2.4e-4 vs 2.5e-3, a property of the
// matrices, not of a sampled tangent).
TEST(SpinTube, ClosedVolumePressureLoadIsTheVolumeGradientWhereTheSurfaceIsClosed) {
  const PressureSymmetry closed = pressure_symmetry(true, Held::RingGradientsAndTipAttitude, false, true);
  EXPECT_LE(closed.mismatch, closed.fd_bound);
  const PressureSymmetry inflated = pressure_symmetry(true, Held::RingGradientsAndTipAttitude);
  EXPECT_GT(inflated.mismatch, 10 * inflated.fd_bound);  // the leak of the tilted ring gradients
  EXPECT_LT(closed.skew, 1e-8);  // round-off scale: the pressure is conservative on this subspace
  const PressureSymmetry open = pressure_symmetry(false, Held::RingGradientsAndTipAttitude, false, true);
  EXPECT_GT(open.mismatch, 1e3 * open.fd_bound);
  const PressureSymmetry full_closed = pressure_symmetry(true, Held::Nothing);
  const PressureSymmetry full_open = pressure_symmetry(false, Held::Nothing);
  EXPECT_GT(full_closed.mismatch, 1e3 * full_closed.fd_bound);
  EXPECT_LT(full_closed.skew, 0.2 * full_open.skew);
}

// The statement on the whole constraint null space. With pinned rings (the seed's model,
// docs/theory/model_facts.md §3) it does not hold (above). With `tube.ends.ring: rigid` the ring
// tangents turn with the bodies, the end rings keep their shape, wall and caps enclose the gas
// exactly, and the pressure is conservative: Q = P ∇V and NᵀK_pN symmetric on the whole null space.
TEST(SpinTube, ClosedVolumePressureStiffnessIsSymmetricWithRigidEndRings) {
  const PressureSymmetry full = pressure_symmetry(true, Held::Nothing, true);
  EXPECT_LT(full.skew, 1e-8);
  EXPECT_LE(full.mismatch, full.fd_bound);
  const PressureSymmetry pinned = pressure_symmetry(true, Held::Nothing, false);
  EXPECT_GT(pinned.skew, 1e-5);  // the leak the rigid rings remove
}

// ---------------------------------------------------------------------------------------------
// (f) Ring ovalization n = 2 of the closed tube of (e), 16 elements around. Rayleigh for the
// inextensional ring under hoop tension N = PR and follower pressure, closed_form_spin.hpp (R1):
//   ω² = n²(n²−1)[D(n²−1)/R³ + P]/(ρtR(n²+1)),  so  ω²(P) − ω²(0) = P n²(n²−1)/(ρtR(n²+1))  (R2)
// (P = 0: Love's ring formula, Soedel; ω → 0 at P = −3D/R³: Lévy's ring buckling pressure,
// Timoshenko & Gere §7.5). The lowest n = 2 tube mode has one axial half-wave (end rings pinned);
// in the Rayleigh quotient the pressure term and the kinetic energy carry the same ∫w² along the
// axis, so (R2) holds for any axial amplitude profile. What (R2) leaves out — the axial
// tension PR/2 acting on the axial slope (relative size R²k²/(2(n²−1)) ≈ 5e-4 here, k = π/L, a
// few times more in the end zones) and the expansion of the section (~PR/(Et) ≈ 1e-4) — is far
// below the 5 % allowed, which covers the mesh (16 around) and the mode's end zones.
TEST(SpinTube, RingOvalizationStiffensWithPressure) {
  cf::TubeCase tc;
  tc.circumferential = 16;
  tc.axial = 16;
  tc.tip_body = true;
  tc.tip_mass = 1.0;
  const SystemModel sys = tc.build();
  const auto& mesh = sys.tube().mesh();
  const int mid = mesh.axial / 2;
  // Share of the n = 2 Fourier component in the radial motion of the middle ring.
  auto n2_share = [&](const Eigen::VectorXcd& v) {
    std::complex<double> cp = 0.0, cm = 0.0;  // Fourier coefficients k = +2 and −2
    double total = 0;
    for (int j = 0; j < mesh.circumferential; ++j) {
      const int n = mesh.node(mid, j);
      const Eigen::Vector3d r0 = sys.reference_coordinates().segment<3>(9 * n) - mesh.origin;
      const Eigen::Vector3d er = (r0 - r0.dot(mesh.axis) * mesh.axis).normalized();
      std::complex<double> w = 0.0;
      for (int c = 0; c < 3; ++c) w += v(9 * n + c) * er(c);
      const double th = std::atan2(er.dot(mesh.radial2), er.dot(mesh.radial1));
      cp += w * std::exp(std::complex<double>(0, -2.0 * th));
      cm += w * std::exp(std::complex<double>(0, 2.0 * th));
      total += std::norm(w);
    }
    // Parseval over the ring: Σ_j |w_j|² = (1/N) Σ_k |c_k|² (k over one period).
    return total > 0 ? (std::norm(cp) + std::norm(cm)) / (mesh.circumferential * total) : 0.0;
  };
  // Fraction of the mode's motion that is the middle ring's radial motion is not needed: beam
  // modes have n = 1 rings, torsion n = 0; the n = 2 share separates the ring modes cleanly.
  auto lowest_ring_mode = [&](const md::OperatingPoint& p) {
    for (Eigen::Index k = 0; k < p.eigen.r.size(); ++k)
      if (p.eigen.r(k).imag() > 0 && n2_share(p.eigen.shapes.col(k)) > 0.8) return p.eigen.r(k).imag();
    return -1.0;
  };
  const md::OperatingPointOptions opt = point_options(24);
  const md::OperatingPoint p0 = md::analyse_operating_point(sys, LoadState{0.0, 0.0}, opt);
  ASSERT_TRUE(p0.ok) << p0.message;
  const double w0 = lowest_ring_mode(p0);
  ASSERT_GT(w0, 0) << "no n = 2 mode among the lowest 24";
  const double ring0 = std::sqrt(cf::ring_mode_omega2(tc.E, tc.nu, tc.rho, tc.thickness, tc.radius, 2, 0.0));
  std::printf("[ring n=2] P = 0: %.4f Hz (plane-strain ring %.4f Hz)\n", w0 / (2 * cf::kPi), ring0 / (2 * cf::kPi));
  EXPECT_NEAR(w0, ring0, 0.05 * ring0);
  const md::OperatingPoint* warm = &p0;
  std::vector<md::OperatingPoint> pts;
  pts.reserve(2);
  for (double P : {250.0, 500.0}) {
    pts.push_back(md::analyse_operating_point(sys, LoadState{0.0, P}, opt, warm));
    const md::OperatingPoint& p = pts.back();
    ASSERT_TRUE(p.ok) << p.message;
    warm = &p;
    const double w = lowest_ring_mode(p);
    ASSERT_GT(w, 0) << "no n = 2 mode at P = " << P;
    const double increase = w * w - w0 * w0;
    const double ref = 12.0 * P / (5.0 * tc.rho * tc.thickness * tc.radius);  // (R2), n = 2
    EXPECT_NEAR(ref, cf::ring_mode_omega2(tc.E, tc.nu, tc.rho, tc.thickness, tc.radius, 2, P) - ring0 * ring0,
                1e-9 * ref);
    std::printf("[ring n=2] P = %.0f Pa: %.4f Hz, increase of omega^2 %.4f (ref %.4f)\n", P, w / (2 * cf::kPi), increase,
                ref);
    EXPECT_NEAR(increase, ref, 0.05 * ref);
  }
}

}  // namespace

// Issue #15: a spinning structure's modes are complex, and the stored shape is the real part.
// Rotating cantilever at γ = 12 (30×8): every mode's stored real part carries at least half of
// its mass norm and is M-orthogonal to the imaginary part (the optimum of normalize_mode; the old
// phase rule, the largest coefficient made real, kept 0.3 % of one mode's motion here).
TEST(SpinTube, GyroscopicModesKeepTheirMotionInTheStoredRealPart) {
  cf::TubeCase tc;
  tc.axial = 30;
  tc.circumferential = 8;
  const SystemModel sys = tc.build();
  const md::OperatingPointOptions opt = point_options(8);
  const md::OperatingPoint* warm = nullptr;
  std::vector<md::OperatingPoint> steps;
  steps.reserve(3);
  for (double gamma : {4.0, 8.0, 12.0}) {  // continuation in spin for the centrifugal statics
    steps.push_back(md::analyse_operating_point(sys, LoadState{gamma * tc.bending_scale(), 0.0}, opt, warm));
    ASSERT_TRUE(steps.back().ok) << steps.back().message;
    warm = &steps.back();
  }
  const auto& shapes = steps.back().eigen.shapes;
  const auto& M = sys.mass_matrix();
  double worst_old = 1.0;
  for (Eigen::Index i = 0; i < shapes.cols(); ++i) {
    const Eigen::VectorXd a = shapes.col(i).real(), b = shapes.col(i).imag();
    const double A = a.dot(M * a), B = b.dot(M * b), C = a.dot(M * b);
    EXPECT_NEAR(A + B, 1.0, 1e-10) << "mode " << i;
    EXPECT_NEAR(C, 0.0, 1e-10) << "mode " << i;
    EXPECT_GE(A, B) << "mode " << i;
    // The former rule, for comparison: the largest coefficient made real.
    Eigen::Index imax = 0;
    shapes.col(i).cwiseAbs().maxCoeff(&imax);
    const Eigen::VectorXd a_old = (shapes.col(i) * (std::conj(shapes(imax, i)) / std::abs(shapes(imax, i)))).real();
    const double A_old = a_old.dot(M * a_old);
    EXPECT_GE(A, A_old - 1e-12) << "mode " << i;
    worst_old = std::min(worst_old, A_old);
    std::printf("[gyroscopic modes] gamma 12, mode %ld: %.4f Hz, real part %.4f (largest-entry-real rule: %.4f) of "
                "the mass norm\n",
                static_cast<long>(i), steps.back().eigen.r(i).imag() / (2 * M_PI), A, A_old);
  }
  // Measured: mode 5 (17.16 Hz) kept 0.3 % of its motion under the former rule, 99.7 % now.
  EXPECT_LT(worst_old, 0.5) << "no mode the former rule got wrong: the case no longer shows the defect";
}
