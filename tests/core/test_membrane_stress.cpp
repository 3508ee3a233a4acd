// Membrane-stress / local-buckling criterion (core/model/membrane_stress.hpp).
//
// Reference values are closed-form. Every state below is an affine map x → o + F(x − o) of the
// reference tube, applied to the nodal positions, with gradients g → F g. The element interpolation
// is linear in the nodal data and reproduces affine maps, so r_ξ = F R_ξ and r_η = F R_η hold
// exactly at every point. The Green–Lagrange strain in the reference tangent frame (t1, t2) is then
//   ε_ij = t_iᵀ ½(FᵀF − I) t_j,
// with t1 = the axis (R_ξ = a·axis exactly for the tube mesh) and t2 ⟂ axis in the tangent plane.
// Plane stress gives S = E/(1−ν²)[ε11 + νε22, νε11 + ε22, (1−ν)ε12].

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "core/mesh/tube_mesh.hpp"
#include "core/model/membrane_stress.hpp"
#include "core/model/shell_model.hpp"
#include "shell_fixtures.hpp"

namespace md = spinflate::model;
namespace ms = spinflate::mesh;
namespace sh = spinflate::shell;
namespace st = spinflate::testing;

namespace {

constexpr double kE = 2.0e8, kNu = 0.3, kT = 1.0e-3, kR = 0.05;  // seed wall (docs/theory/corrections_to_seed.md §2.12, docs/theory/wrinkling_criteria.md §2)
constexpr double kPlane = kE / (1.0 - kNu * kNu);                  // E/(1−ν²)

ms::TubeGeometry tube_geometry(ms::TangentScaling scaling = ms::TangentScaling::Tangent4) {
  ms::TubeGeometry g;
  g.length = 0.4;
  g.radius = kR;
  g.origin = Eigen::Vector3d(0.1, -0.3, 0.7);
  g.axis = Eigen::Vector3d(1.0, 0.5, -0.25).normalized();  // a skewed axis: frame bugs cannot hide
  g.axial = 3;
  g.circumferential = 6;
  g.tangent_scaling = scaling;
  return g;
}

md::ShellModel tube_model(ms::TangentScaling scaling = ms::TangentScaling::Tangent4) {
  return md::ShellModel(ms::mesh_tube(tube_geometry(scaling)), st::seed_material(kT), 3);
}

/// Positions → o + F(x − o), gradients → F g, node by node.
Eigen::VectorXd affine(const md::ShellModel& m, const Eigen::Matrix3d& F, const Eigen::Vector3d& o) {
  Eigen::VectorXd q = m.reference_coordinates();
  for (int n = 0; n < m.mesh().n_nodes; ++n) {
    q.segment<3>(9 * n) = o + F * (q.segment<3>(9 * n) - o);
    q.segment<3>(9 * n + 3) = F * q.segment<3>(9 * n + 3);
    q.segment<3>(9 * n + 6) = F * q.segment<3>(9 * n + 6);
  }
  return q;
}

/// Green–Lagrange stretch measure γ = ½(λ² − 1) for a stretch λ.
double green(double lambda) { return 0.5 * (lambda * lambda - 1.0); }

/// Closed form σ_cl = E t/(R sqrt(3(1−ν²))).
double classical() { return kE * kT / (kR * std::sqrt(3.0 * (1.0 - kNu * kNu))); }

double radial_distance(const ms::ShellMesh& m, const Eigen::Vector3d& x) {
  Eigen::Vector3d d = x - m.origin;
  d -= d.dot(m.axis) * m.axis;
  return d.norm();
}

}  // namespace

TEST(MembraneStress, UndeformedTubeIsStressFree) {
  const auto m = tube_model();
  const auto x = md::most_compressive_membrane_stress(m, m.reference_coordinates(), 2000.0, 1.0);
  EXPECT_NEAR(x.sigma_min, 0.0, 1e-6);  // Pa; E·(round-off) ≈ 1e-8
  EXPECT_LE(x.ratio, 1e-12);
  EXPECT_GE(x.ratio, 0.0);
  EXPECT_NEAR(x.sigma_buckling, classical(), 1e-9 * classical());
  EXPECT_GE(x.element, 0);
  EXPECT_LT(x.element, m.n_elements());
}

// x → (1+ε)x along the axis: ε11 = γ = ε + ε²/2, ε22 = ε12 = 0 exactly (both tangent scalings).
TEST(MembraneStress, AxialStretchIsUniaxialStrain) {
  const double eps = 0.01;
  const double gamma = green(1.0 + eps);  // 0.01005; the linear ε would be off by 0.5 %
  for (auto scaling : {ms::TangentScaling::Tangent4, ms::TangentScaling::ArcLength}) {
    const auto m = tube_model(scaling);
    const Eigen::Vector3d a = m.mesh().axis;
    const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + eps * a * a.transpose();
    const Eigen::VectorXd q = affine(m, F, m.mesh().origin);
    // Every point: S = [E γ/(1−ν²), ν E γ/(1−ν²), 0].
    for (int e = 0; e < m.n_elements(); ++e) {
      for (int g = 0; g < 9; ++g) {
        const auto p = md::membrane_point_stress(m.element_reference(e), m.gather(e, q), g);
        EXPECT_NEAR(p.stress(0), kPlane * gamma, 1e-6 * kPlane * gamma);
        EXPECT_NEAR(p.stress(1), kNu * kPlane * gamma, 1e-6 * kPlane * gamma);
        EXPECT_NEAR(p.stress(2), 0.0, 1e-6 * kPlane * gamma);
        EXPECT_NEAR(p.sigma_max, kPlane * gamma, 1e-6 * kPlane * gamma);
      }
    }
    const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
    EXPECT_NEAR(x.sigma_min, kNu * kPlane * gamma, 1e-6 * kNu * kPlane * gamma);
    EXPECT_EQ(x.ratio, 0.0);  // in tension everywhere
  }
}

// x → (1−ε)x: σ_min = E γ/(1−ν²), γ = −ε + ε²/2 (axial, the larger magnitude), and
// ratio = −σ_min/σ_buckling.
TEST(MembraneStress, AxialCompressionRatio) {
  const double eps = 0.01;
  const double gamma = green(1.0 - eps);  // −0.00995
  const double sigma = kPlane * gamma;    // −2.18681e6 Pa
  const auto m = tube_model();
  const Eigen::Vector3d a = m.mesh().axis;
  const Eigen::VectorXd q = affine(m, Eigen::Matrix3d::Identity() - eps * a * a.transpose(), m.mesh().origin);
  const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
  EXPECT_NEAR(x.sigma_min, sigma, 1e-6 * std::abs(sigma));
  EXPECT_NEAR(x.sigma_buckling, classical(), 1e-9 * classical());
  EXPECT_NEAR(x.ratio, -sigma / classical(), 1e-6);  // 0.90330: not yet buckled
  EXPECT_LT(x.ratio, 1.0);
  // The reported point is a real point of the compressed wall: on the cylinder of radius R
  // (interpolation error of the 6-around mesh ≤ 2.4e-5 R) and inside the tube's length.
  EXPECT_NEAR(radial_distance(m.mesh(), x.position), kR, 1e-4 * kR);
  const double s = (x.position - m.mesh().origin).dot(a);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, (1.0 - eps) * m.mesh().length);
  EXPECT_GT(x.xi, 0.0);
  EXPECT_LT(x.xi, 1.0);
  EXPECT_GT(x.eta, 0.0);
  EXPECT_LT(x.eta, 1.0);
  // A knock-down of ½ halves the buckling stress: the same state is now buckled.
  const auto k = md::most_compressive_membrane_stress(m, q, 0.0, 0.5);
  EXPECT_NEAR(k.sigma_buckling, 0.5 * classical(), 1e-9 * classical());
  EXPECT_NEAR(k.ratio, -2.0 * sigma / classical(), 1e-6);
  EXPECT_GT(k.ratio, 1.0);
}

// Radius → (1+ε)R: F = I + ε(I − aaᵀ), ε22 = γ, ε11 = ε12 = 0.
TEST(MembraneStress, HoopStretchAndHoopCompression) {
  const auto m = tube_model();
  const Eigen::Vector3d a = m.mesh().axis;
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
  {
    const double gamma = green(1.01);
    const Eigen::VectorXd q = affine(m, Eigen::Matrix3d::Identity() + 0.01 * P, m.mesh().origin);
    for (int e = 0; e < m.n_elements(); e += 5) {
      for (int g = 0; g < 9; ++g) {
        const auto p = md::membrane_point_stress(m.element_reference(e), m.gather(e, q), g);
        EXPECT_NEAR(p.stress(0), kNu * kPlane * gamma, 1e-6 * kPlane * gamma);
        EXPECT_NEAR(p.stress(1), kPlane * gamma, 1e-6 * kPlane * gamma);
        EXPECT_NEAR(p.stress(2), 0.0, 1e-6 * kPlane * gamma);
      }
    }
    const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
    EXPECT_NEAR(x.sigma_min, kNu * kPlane * gamma, 1e-6 * kNu * kPlane * gamma);
    EXPECT_EQ(x.ratio, 0.0);
  }
  {
    const double gamma = green(0.98);
    const Eigen::VectorXd q = affine(m, Eigen::Matrix3d::Identity() - 0.02 * P, m.mesh().origin);
    const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
    EXPECT_NEAR(x.sigma_min, kPlane * gamma, 1e-6 * kPlane * std::abs(gamma));
    EXPECT_NEAR(x.ratio, -kPlane * gamma / classical(), 1e-6);  // 1.7975: buckled
  }
}

// Squash across the tube along d: F = I − ε d dᵀ. The strain is γ' v vᵀ, v the tangential part of d,
// so σ_min = E γ' |v|²/(1−ν²) and is most compressive where the wall is parallel to d. Take d as
// the tangent at the middle of element column j0: by the mirror symmetry of that element, the
// middle Gauss point η = ½ has tangent exactly ∥ d, so σ_min = E γ'/(1−ν²) exactly there, and
// the extreme must be found in column j0 or the opposite column, at η = ½, at a point that d leaves
// in place (the position lies in the plane through the axis normal to d).
TEST(MembraneStress, TransverseSquashIsFoundWhereTheWallIsParallel) {
  const auto m = tube_model();
  const auto& mesh = m.mesh();
  const int nc = mesh.circumferential, j0 = 1;
  const double theta = -2.0 * std::acos(-1.0) * (j0 + 0.5) / nc;  // mesh_tube: θ_j = −2πj/nc
  const Eigen::Vector3d d = -std::sin(theta) * mesh.radial1 + std::cos(theta) * mesh.radial2;
  const double eps = 0.005, gamma = green(1.0 - eps);
  const Eigen::VectorXd q = affine(m, Eigen::Matrix3d::Identity() - eps * d * d.transpose(), mesh.origin);
  const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
  EXPECT_NEAR(x.sigma_min, kPlane * gamma, 1e-6 * kPlane * std::abs(gamma));
  const int column = x.element % nc;
  EXPECT_TRUE(column == j0 || column == (j0 + nc / 2) % nc) << "column " << column;
  EXPECT_NEAR(x.eta, 0.5, 1e-12);
  EXPECT_NEAR((x.position - mesh.origin).dot(d), 0.0, 1e-12);
  EXPECT_NEAR(radial_distance(mesh, x.position), kR, 1e-4 * kR);
}

// Simple shear of a flat a × b element, x' = x + s y: E = ½[[0, s], [s, s²]] exactly, so
// S = E/(1−ν²)[ν s²/2, s²/2, (1−ν) s/2]. The principal values come from Eigen's eigen-solver.
TEST(MembraneStress, SimpleShearPrincipalValues) {
  const double a = 0.03, b = 0.02, s = 0.02;
  const auto ref = sh::make_shell_reference(st::flat_element(a, b), a, b, st::seed_material(kT), 3);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = s;
  const sh::ElementVector e = st::rigid_motion(st::flat_element(a, b), F, Eigen::Vector3d::Zero());
  const double s11 = kPlane * kNu * s * s / 2, s22 = kPlane * s * s / 2, s12 = kPlane * (1 - kNu) * s / 2;
  Eigen::Matrix2d S;
  S << s11, s12, s12, s22;
  const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(S).eigenvalues();  // ascending
  for (int g = 0; g < 9; ++g) {
    const auto p = md::membrane_point_stress(ref, e, g);
    EXPECT_NEAR(p.stress(0), s11, 1e-9 * kPlane * s);
    EXPECT_NEAR(p.stress(1), s22, 1e-9 * kPlane * s);
    EXPECT_NEAR(p.stress(2), s12, 1e-9 * kPlane * s);
    EXPECT_NEAR(p.sigma_min, ev(0), 1e-9 * kPlane * s);
    EXPECT_NEAR(p.sigma_max, ev(1), 1e-9 * kPlane * s);
    EXPECT_LT(p.sigma_min, 0.0);  // shear always has a compressive direction
    const double xi = ref.gp[static_cast<size_t>(g)].xi, eta = ref.gp[static_cast<size_t>(g)].eta;
    EXPECT_NEAR((p.position - Eigen::Vector3d(a * xi + s * b * eta, b * eta, 0.0)).norm(), 0.0, 1e-15);
  }
  const Eigen::Vector2d pr = md::principal_membrane_stresses(Eigen::Vector3d(3.0, -1.0, 2.0));
  EXPECT_NEAR(pr(0), 1.0 - std::sqrt(8.0), 1e-14);  // centre 1, radius sqrt(2² + 2²)
  EXPECT_NEAR(pr(1), 1.0 + std::sqrt(8.0), 1e-14);
}

// Objectivity: a rigid rotation of a compressed tube leaves σ_min unchanged and moves the point.
TEST(MembraneStress, RigidRotationLeavesTheStressUnchanged) {
  const auto m = tube_model();
  const Eigen::Vector3d a = m.mesh().axis;
  const Eigen::Matrix3d F =
      Eigen::Matrix3d::Identity() - 0.01 * a * a.transpose() + 0.003 * a.unitOrthogonal() * a.transpose();
  const Eigen::VectorXd q = affine(m, F, m.mesh().origin);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.2, -1.0, 0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(1.0, 2.0, -3.0);
  const Eigen::VectorXd qr = affine(m, Q * F, m.mesh().origin) + [&] {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(q.size());
    for (int n = 0; n < m.mesh().n_nodes; ++n) t.segment<3>(9 * n) = shift;
    return t;
  }();
  const auto x = md::most_compressive_membrane_stress(m, q, 0.0, 1.0);
  const auto y = md::most_compressive_membrane_stress(m, qr, 0.0, 1.0);
  EXPECT_LT(x.sigma_min, 0.0);
  EXPECT_NEAR(y.sigma_min, x.sigma_min, 1e-9 * std::abs(x.sigma_min));
  EXPECT_NEAR(y.ratio, x.ratio, 1e-9);
  // y's point, evaluated in the unrotated state, has the same stress and maps onto y.position.
  const auto& ref = m.element_reference(y.element);
  int g = -1;
  for (int k = 0; k < static_cast<int>(ref.gp.size()); ++k)
    if (ref.gp[static_cast<size_t>(k)].xi == y.xi && ref.gp[static_cast<size_t>(k)].eta == y.eta) g = k;
  ASSERT_GE(g, 0);
  const auto p = md::membrane_point_stress(ref, m.gather(y.element, q), g);
  EXPECT_NEAR(p.sigma_min, y.sigma_min, 1e-9 * std::abs(x.sigma_min));
  EXPECT_LT((y.position - (m.mesh().origin + Q * (p.position - m.mesh().origin) + shift)).norm(), 1e-12);
}

// docs/theory/wrinkling_criteria.md §2: σ_cl ≈ 0.605 E t/R = 2.42 MPa for the seed's wall.
TEST(LocalBucklingStress, SeedWall) {
  const double s = md::local_buckling_stress(kE, kNu, kT, kR, 2000.0, 1.0);
  EXPECT_NEAR(s, 2.42e6, 0.01 * 2.42e6);
  EXPECT_NEAR(s, 2.4209101e6, 1.0);  // 4e6/sqrt(2.73) (Python, independently)
  EXPECT_NEAR(md::local_buckling_stress(kE, kNu, kT, kR, 2000.0, 0.678), 0.678 * s, 1e-9 * s);
  // Pressure adds no term (its pre-stress is already in σ_min; header, "Internal pressure").
  EXPECT_EQ(md::local_buckling_stress(kE, kNu, kT, kR, 0.0, 1.0), s);
  // Doubling t doubles it, doubling R halves it.
  EXPECT_NEAR(md::local_buckling_stress(kE, kNu, 2 * kT, kR, 0.0, 1.0), 2 * s, 1e-9 * s);
  EXPECT_NEAR(md::local_buckling_stress(kE, kNu, kT, 2 * kR, 0.0, 1.0), 0.5 * s, 1e-9 * s);
  EXPECT_THROW(md::local_buckling_stress(kE, kNu, kT, kR, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(kE, kNu, kT, kR, 0.0, 1.5), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(kE, kNu, 0.0, kR, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(kE, kNu, kT, -kR, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(-kE, kNu, kT, kR, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(kE, 0.6, kT, kR, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(md::local_buckling_stress(kE, kNu, kT, kR, std::nan(""), 1.0), std::invalid_argument);
}

// SP-8007 γ = 1 − 0.901(1 − e^{−φ}), φ = sqrt(R/t)/16. At R/t = 50: φ = 0.441942,
// e^{−φ} = 0.642787, γ = 0.678151 (Python, independently); γ → 1 as R/t → 0 and → 0.099 as R/t → ∞.
TEST(LocalBucklingStress, Sp8007Knockdown) {
  EXPECT_NEAR(md::sp8007_knockdown(kR, kT), 0.678151, 2e-6);
  EXPECT_NEAR(md::sp8007_knockdown(1e-12, 1.0), 1.0, 1e-6);
  EXPECT_NEAR(md::sp8007_knockdown(1e12, 1.0), 0.099, 1e-6);
  EXPECT_THROW(md::sp8007_knockdown(0.0, kT), std::invalid_argument);
  EXPECT_THROW(md::sp8007_knockdown(kR, -kT), std::invalid_argument);
}

TEST(MembraneStress, RejectsAWrongStateSize) {
  const auto m = tube_model();
  EXPECT_THROW(md::most_compressive_membrane_stress(m, Eigen::VectorXd::Zero(m.n_coordinates() - 1), 0.0, 1.0),
               std::invalid_argument);
  EXPECT_THROW(md::most_compressive_membrane_stress(m, m.reference_coordinates(), 0.0, 2.0), std::invalid_argument);
}
