// Geometric imperfections (core/mesh/imperfection.hpp) against the analytic imperfect surface:
// node positions exactly, nodal gradients against central differences of that surface.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/mesh/imperfection.hpp"
#include "core/mesh/tube_mesh.hpp"

namespace {

using spinflate::mesh::Imperfection;
using spinflate::mesh::ShellMesh;
const double kPi = std::acos(-1.0);

spinflate::mesh::TubeGeometry geometry() {
  spinflate::mesh::TubeGeometry g;
  g.length = 2.0;
  g.radius = 0.1;
  g.origin = Eigen::Vector3d(0.3, -0.2, 0.1);
  g.axis = Eigen::Vector3d(1.0, 0.5, 0.2).normalized();
  g.axial = 12;
  g.circumferential = 16;
  return g;
}

// The imperfect mid-surface at axial position x and polar angle θ (about radial1 → radial2), as
// the header defines it, written independently of the implementation.
Eigen::Vector3d surface(const ShellMesh& m, const Imperfection& imp, double x, double theta) {
  const Eigen::Vector3d er = std::cos(theta) * m.radial1 + std::sin(theta) * m.radial2;
  double s = std::sin(imp.axial_half_waves * kPi * x / m.length);
  if (imp.width > 0.0) {  // the local bump: cos² over |x − x₀| < w/2
    const double u = (x - imp.center) / imp.width;
    s = std::abs(u) < 0.5 ? 0.5 * (1.0 + std::cos(2.0 * kPi * u)) : 0.0;
  }
  Eigen::Vector3d r = m.origin + x * m.axis + m.radius * er;
  if (imp.harmonic == 1)
    r += imp.amplitude * s * (std::cos(imp.angle) * m.radial1 + std::sin(imp.angle) * m.radial2);
  else
    r += imp.amplitude * s * std::cos(imp.harmonic * (theta - imp.angle)) * er;
  return r;
}

void expect_matches_surface(const Imperfection& imp) {
  const auto g = geometry();
  const ShellMesh perfect = spinflate::mesh::mesh_tube(g);
  ShellMesh m = perfect;
  spinflate::mesh::apply_imperfection(m, imp);
  const double h = 1e-5;  // central differences: error ~h² |S'''| ≈ 1e-10 · A k³, round-off ~1e-16/h
  for (int i = 0; i <= m.axial; ++i)
    for (int j = 0; j < m.circumferential; ++j) {
      const int n = m.node(i, j);
      const Eigen::Matrix<double, 9, 1>& q0 = perfect.node_coords[static_cast<size_t>(n)];
      const Eigen::Matrix<double, 9, 1>& q = m.node_coords[static_cast<size_t>(n)];
      const double x = m.length * i / m.axial, theta = -2.0 * kPi * j / m.circumferential;
      EXPECT_LT((q.segment<3>(0) - surface(m, imp, x, theta)).norm(), 1e-14) << "node " << n;
      const Eigen::Vector3d rx = (surface(m, imp, x + h, theta) - surface(m, imp, x - h, theta)) / (2 * h);
      EXPECT_LT((q.segment<3>(3) - rx).norm(), 1e-8) << "r_x of node " << n;
      // r_y = c ∂S/∂σ with σ = −R θ the arc length along increasing j, c the mesh's tangent scaling.
      const double c = q0.segment<3>(6).norm(), dth = h / m.radius;
      const Eigen::Vector3d ry = -c * (surface(m, imp, x, theta + dth) - surface(m, imp, x, theta - dth)) / (2 * h);
      EXPECT_LT((q.segment<3>(6) - ry).norm(), 1e-7) << "r_y of node " << n;
    }
  // The end rings keep their reference coordinates' positions (the joints see no change).
  for (int j = 0; j < m.circumferential; ++j)
    for (int i : {0, m.axial}) {
      const size_t n = static_cast<size_t>(m.node(i, j));
      EXPECT_LT((m.node_coords[n].segment<3>(0) - perfect.node_coords[n].segment<3>(0)).norm(), 1e-15);
    }
}

TEST(Imperfection, BowShiftsEveryRingRigidly) { expect_matches_surface({2e-3, 1, 1, 0.4}); }
TEST(Imperfection, RingHarmonicsMoveTheWallAlongItsNormal) {
  expect_matches_surface({1e-3, 0, 2, 0.0});  // an axisymmetric bulge, two half-waves
  expect_matches_surface({1e-3, 2, 1, 0.3});  // ovalization
  expect_matches_surface({5e-4, 5, 3, -1.0});
}

TEST(Imperfection, ZeroAmplitudeChangesNothingAndBadInputIsRejected) {
  const ShellMesh perfect = spinflate::mesh::mesh_tube(geometry());
  ShellMesh m = perfect;
  spinflate::mesh::apply_imperfection(m, {0.0, 3, 2, 0.0});
  for (size_t n = 0; n < m.node_coords.size(); ++n) EXPECT_EQ(m.node_coords[n], perfect.node_coords[n]);
  EXPECT_THROW(spinflate::mesh::apply_imperfection(m, {1e-3, -1, 1, 0.0}), std::invalid_argument);
  EXPECT_THROW(spinflate::mesh::apply_imperfection(m, {1e-3, 1, 0, 0.0}), std::invalid_argument);
  EXPECT_THROW(spinflate::mesh::apply_imperfection(m, {std::nan(""), 1, 1, 0.0}), std::invalid_argument);
}

}  // namespace

// A local bump (`width`, `center`) at a third of the length, 0.5 m wide, as a ring harmonic and as
// a bow: positions exactly, gradients against differences of the surface; nothing moves outside.
// Its edges (0.45, 0.95 m) fall between the nodes (every 1/6 m), where the differences would see
// the jump of s''; a bump reaching past the tip ring is refused.
TEST(Imperfection, LocalBumpMatchesTheSurface) {
  for (int n : {1, 2, 0}) {
    Imperfection imp;
    imp.amplitude = 2e-3;
    imp.harmonic = n;
    imp.width = 0.5;
    imp.center = 0.7;
    imp.angle = 0.4;
    expect_matches_surface(imp);
  }
  Imperfection outside;
  outside.amplitude = 1e-3;
  outside.width = 0.8;
  outside.center = 1.7;  // reaches 2.1 > L = 2
  ShellMesh m = spinflate::mesh::mesh_tube(geometry());
  EXPECT_THROW(spinflate::mesh::apply_imperfection(m, outside), std::invalid_argument);
}
