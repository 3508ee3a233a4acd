#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/model/shell_model.hpp"
#include "core/shell/shape_functions.hpp"
#include "shell_fixtures.hpp"

namespace sh = spinflate::shell;
namespace ms = spinflate::mesh;
namespace st = spinflate::testing;

namespace {
ms::TubeGeometry skewed_tube(int na, int nc) {
  ms::TubeGeometry g;
  g.length = 1.2;
  g.radius = 0.05;
  g.origin = Eigen::Vector3d(0.3, -0.2, 1.0);
  g.axis = Eigen::Vector3d(1.0, 2.0, -0.5);  // arbitrary, not normalized
  g.axial = na;
  g.circumferential = nc;
  return g;
}

Eigen::Vector3d position(const ms::ShellMesh& m, int e, double xi, double eta) {
  const auto s = sh::shape_functions(xi, eta, m.element_a[static_cast<size_t>(e)], m.element_b[static_cast<size_t>(e)]);
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    const auto& q = m.node_coords[static_cast<size_t>(m.elements[static_cast<size_t>(e)][static_cast<size_t>(k)])];
    r += s(3 * k, 0) * q.segment<3>(0) + s(3 * k + 1, 0) * q.segment<3>(3) + s(3 * k + 2, 0) * q.segment<3>(6);
  }
  return r;
}
}  // namespace

TEST(TubeMesh, CountsAndSharedSeam) {
  const auto m = ms::mesh_tube(skewed_tube(5, 7));
  EXPECT_EQ(m.n_nodes, 6 * 7);
  EXPECT_EQ(m.elements.size(), 35u);
  // The last element of each ring closes onto the first column of nodes.
  EXPECT_EQ(m.elements[6][2], m.node(1, 0));
  EXPECT_EQ(m.elements[6][3], m.node(0, 0));
}

TEST(TubeMesh, NodesLieOnTheCylinderWithUnitGradients) {
  auto g = skewed_tube(4, 6);
  g.tangent_scaling = ms::TangentScaling::ArcLength;
  const auto m = ms::mesh_tube(g);
  const Eigen::Vector3d a = g.axis.normalized();
  for (const auto& q : m.node_coords) {
    Eigen::Vector3d d = q.segment<3>(0) - g.origin;
    d -= d.dot(a) * a;
    EXPECT_NEAR(d.norm(), g.radius, 1e-14);
    EXPECT_NEAR((q.segment<3>(3) - a).norm(), 0.0, 1e-14);
    EXPECT_NEAR(q.segment<3>(6).norm(), 1.0, 1e-14);
    EXPECT_NEAR(q.segment<3>(6).dot(d), 0.0, 1e-14);
  }
}

TEST(TubeMesh, Tangent4ScalesTheCircumferentialGradient) {
  const auto m = ms::mesh_tube(skewed_tube(2, 6));  // default scaling
  const double theta = 2 * std::acos(-1.0) / 6;
  for (const auto& q : m.node_coords) EXPECT_NEAR(q.segment<3>(6).norm(), 4 * std::tan(theta / 4) / theta, 1e-14);
}

// Neighbouring elements agree along their common edge (C0), across the seam too.
TEST(TubeMesh, PositionsContinuousAcrossEdgesAndSeam) {
  const auto m = ms::mesh_tube(skewed_tube(3, 6));
  for (int j = 0; j < 6; ++j) {
    const int e = m.circumferential + j;           // ring i = 1
    const int en = m.circumferential + (j + 1) % 6;  // its neighbour around
    for (double xi : {0.2, 0.5, 0.9}) EXPECT_LT((position(m, e, xi, 1.0) - position(m, en, xi, 0.0)).norm(), 1e-14);
    const int ea = j + 2 * m.circumferential;  // the neighbour along the axis (ring 2)
    for (double eta : {0.1, 0.6}) EXPECT_LT((position(m, e, 1.0, eta) - position(m, ea, 0.0, eta)).norm(), 1e-14);
  }
}

// The element normal r_ξ × r_η points outward everywhere (the follower pressure relies on it),
// and the cubic edge stays close to the circle (docs/theory/shell_element.md §12.4 table: 3.1e-3 R at 6 around for
// arc-length tangents, 2.4e-5 R with the 4 tan(θ/4) scaling).
TEST(TubeMesh, OutwardNormalAndArcError) {
  for (auto scaling : {ms::TangentScaling::ArcLength, ms::TangentScaling::Tangent4}) {
    auto g = skewed_tube(2, 6);
    g.tangent_scaling = scaling;
    const auto m = ms::mesh_tube(g);
    const Eigen::Vector3d a = g.axis.normalized();
    double max_err = 0.0;
    for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
      for (double eta = 0.0; eta <= 1.0; eta += 0.05) {
        const double xi = 0.5, h = 1e-6;
        const Eigen::Vector3d r = position(m, e, xi, eta);
        const Eigen::Vector3d rxi = (position(m, e, xi + h, eta) - position(m, e, xi - h, eta)) / (2 * h);
        const Eigen::Vector3d reta = (position(m, e, xi, std::min(eta + h, 1.0)) - position(m, e, xi, std::max(eta - h, 0.0))) /
                                     (std::min(eta + h, 1.0) - std::max(eta - h, 0.0));
        Eigen::Vector3d d = r - g.origin;
        d -= d.dot(a) * a;
        EXPECT_GT(rxi.cross(reta).dot(d), 0.0);
        max_err = std::max(max_err, std::abs(d.norm() - g.radius));
      }
    }
    if (scaling == ms::TangentScaling::ArcLength) {
      EXPECT_NEAR(max_err / g.radius, 3.1e-3, 0.2e-3);
    } else {
      EXPECT_LT(max_err / g.radius, 3e-5);
    }
  }
}

// tᵀ M t = m |t|² for a uniform translation t; m against the exact 2πRcLρ.
TEST(TubeMesh, AssembledMassOfTranslation) {
  for (auto scaling : {ms::TangentScaling::ArcLength, ms::TangentScaling::Tangent4}) {
    auto g = skewed_tube(4, 6);
    g.tangent_scaling = scaling;
    const auto mat = st::seed_material();
    const spinflate::model::ShellModel model(ms::mesh_tube(g), mat, 4);
    auto M = spinflate::model::make_matrix(model);
    spinflate::model::assemble_mass(model, M);
    Eigen::VectorXd t = Eigen::VectorXd::Zero(model.n_coordinates());
    for (int n = 0; n < model.mesh().n_nodes; ++n) t.segment<3>(9 * n) = Eigen::Vector3d(0.6, 0.0, 0.8);
    const double m_exact = 2 * std::acos(-1.0) * g.radius * mat.thickness * g.length * mat.density;
    const double tol = scaling == ms::TangentScaling::ArcLength ? 3e-3 : 2e-4;
    EXPECT_NEAR(t.dot(M * t) / m_exact, 1.0, tol);
    EXPECT_NEAR(model.total_mass() / m_exact, 1.0, tol);
  }
}

// Axial grading: lengths in geometric progression that tile the tube, the shortest at the named
// end(s), longest / shortest = the ratio; ratio 1 is the uniform mesh, node for node.
TEST(TubeMesh, AxialGradingTilesTheTubeWithTheAskedRatio) {
  using Toward = spinflate::mesh::AxialGrading::Toward;
  for (const Toward toward : {Toward::Both, Toward::Root, Toward::Tip}) {
    const std::vector<double> a = spinflate::mesh::axial_element_lengths(3.0, 11, {5.0, toward});
    double sum = 0.0;
    for (double x : a) sum += x;
    EXPECT_NEAR(sum, 3.0, 1e-15 * 11);
    const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
    EXPECT_NEAR(*hi / *lo, 5.0, 1e-12);
    if (toward == Toward::Root) {
      EXPECT_EQ(lo - a.begin(), 0);
    }
    if (toward == Toward::Tip) {
      EXPECT_EQ(lo - a.begin(), 10);
    }
    if (toward == Toward::Both) {
      EXPECT_NEAR(a.front(), a.back(), 1e-15);
      EXPECT_NEAR(a[5] / a.front(), 5.0, 1e-12);  // the middle row is the longest
    }
  }
  EXPECT_THROW(spinflate::mesh::axial_element_lengths(3.0, 4, {0.5, Toward::Both}), std::invalid_argument);
  spinflate::mesh::TubeGeometry g;
  g.length = 2.0;
  g.radius = 0.1;
  g.axial = 7;
  g.circumferential = 5;
  const auto uniform = spinflate::mesh::mesh_tube(g);
  g.grading.ratio = 3.0;
  const auto graded = spinflate::mesh::mesh_tube(g);
  // The last row takes the round-off of the others (axial_element_lengths): |error| <= rows·ε·L.
  const double roundoff = 7 * 2.3e-16 * 2.0 * 4;
  EXPECT_NEAR(graded.ring_length(0) + graded.ring_length(7), graded.row_length(0), roundoff);
  double covered = 0.0;
  for (int i = 0; i <= 7; ++i) covered += graded.ring_length(i);
  EXPECT_NEAR(covered, 2.0, 2 * roundoff);
  // The last ring sits at the tube's end, the first at its origin, whatever the grading.
  EXPECT_NEAR((graded.node_coords[static_cast<size_t>(graded.node(7, 0))].head<3>() -
               uniform.node_coords[static_cast<size_t>(uniform.node(7, 0))].head<3>()).norm(), 0.0, 1e-15);
  EXPECT_GT(std::abs(graded.node_coords[static_cast<size_t>(graded.node(1, 0))](0) -
                     uniform.node_coords[static_cast<size_t>(uniform.node(1, 0))](0)), 1e-3);
}
