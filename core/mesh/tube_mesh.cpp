#include "core/mesh/tube_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/shell/quadrature.hpp"
#include "core/shell/shape_functions.hpp"

namespace spinflate::mesh {

std::vector<double> axial_element_lengths(double length, int axial, const AxialGrading& grading) {
  if (!(grading.ratio >= 1.0) || !std::isfinite(grading.ratio))
    throw std::invalid_argument("mesh_tube: the grading ratio must be finite and >= 1");
  // Row i at d_i rows from the nearest graded end has the weight q^{d_i}, q = ratio^{1/d_max}.
  std::vector<int> d(static_cast<size_t>(axial));
  for (int i = 0; i < axial; ++i) {
    const int from_root = i, from_tip = axial - 1 - i;
    d[static_cast<size_t>(i)] = grading.toward == AxialGrading::Toward::Root  ? from_root
                                : grading.toward == AxialGrading::Toward::Tip ? from_tip
                                                                              : std::min(from_root, from_tip);
  }
  const int d_max = *std::max_element(d.begin(), d.end());
  const double q = d_max > 0 ? std::pow(grading.ratio, 1.0 / d_max) : 1.0;
  std::vector<double> a(static_cast<size_t>(axial));
  double sum = 0.0;
  for (int i = 0; i < axial; ++i) sum += (a[static_cast<size_t>(i)] = std::pow(q, d[static_cast<size_t>(i)]));
  double placed = 0.0;
  for (int i = 0; i + 1 < axial; ++i) placed += (a[static_cast<size_t>(i)] *= length / sum);
  a.back() = length - placed;
  return a;
}

ShellMesh mesh_tube(const TubeGeometry& g) {
  if (!(g.length > 0.0) || !(g.radius > 0.0)) throw std::invalid_argument("mesh_tube: length and radius must be > 0");
  if (g.axial < 1) throw std::invalid_argument("mesh_tube: axial element count must be >= 1");
  const double pi = std::acos(-1.0);
  if (!(g.arc >= 0.0 && g.arc < 2.0 * pi)) throw std::invalid_argument("mesh_tube: the arc must lie in [0, 2 pi) (0: closed)");
  const bool closed = g.arc == 0.0;
  if (g.circumferential < (closed ? 3 : 1))
    throw std::invalid_argument(closed ? "mesh_tube: circumferential element count must be >= 3"
                                       : "mesh_tube: an open section needs >= 1 element around");
  if (!(g.axis.norm() > 0.0)) throw std::invalid_argument("mesh_tube: axis must be non-zero");

  ShellMesh m;
  m.axial = g.axial;
  m.circumferential = g.circumferential;
  m.origin = g.origin;
  m.axis = g.axis.normalized();
  m.radius = g.radius;
  m.length = g.length;
  m.closed = closed;
  m.arc = closed ? 2.0 * pi : g.arc;
  // Radial reference direction e1 ⟂ axis: global Z unless the axis is close to Z.
  const Eigen::Vector3d ref = std::abs(m.axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  m.radial1 = (ref - ref.dot(m.axis) * m.axis).normalized();
  m.radial2 = m.axis.cross(m.radial1);

  const int na = g.axial, nc = g.circumferential;
  const int columns = m.columns();
  m.n_nodes = (na + 1) * columns;
  m.node_coords.resize(static_cast<size_t>(m.n_nodes));
  const double theta_e = m.arc / nc;
  // θ of column j: a closed tube starts at 0, an open section at arc/2 (symmetric about radial1).
  const double theta_0 = closed ? 0.0 : 0.5 * m.arc;
  const double tangent_scale = g.tangent_scaling == TangentScaling::ArcLength ? 1.0 : 4.0 * std::tan(theta_e / 4.0) / theta_e;
  // Uniform rows keep x_i = L i / na exactly (the same numbers as before grading existed).
  const bool uniform = g.grading.ratio == 1.0;
  const std::vector<double> rows = uniform ? std::vector<double>(static_cast<size_t>(na), g.length / na)
                                           : axial_element_lengths(g.length, na, g.grading);
  double x_graded = 0.0;
  for (int i = 0; i <= na; ++i) {
    const double x = uniform ? g.length * i / na : (i == na ? g.length : x_graded);
    if (i < na) x_graded += rows[static_cast<size_t>(i)];
    for (int j = 0; j < columns; ++j) {
      // θ decreases with j so that axis × (direction of increasing j) = outward radial.
      const double theta = closed ? -2.0 * pi * j / nc : theta_0 - theta_e * j;
      const Eigen::Vector3d er = std::cos(theta) * m.radial1 + std::sin(theta) * m.radial2;
      const Eigen::Vector3d et = -std::sin(theta) * m.radial1 + std::cos(theta) * m.radial2;  // d er/dθ
      Eigen::Matrix<double, 9, 1> q;
      q.segment<3>(0) = g.origin + x * m.axis + g.radius * er;
      q.segment<3>(3) = m.axis;
      q.segment<3>(6) = -et * tangent_scale;  // ∂r/∂s along increasing j
      m.node_coords[static_cast<size_t>(m.node(i, j))] = q;
    }
  }
  const double b = m.arc * g.radius / nc;
  for (int i = 0; i < na; ++i) {
    const double a = rows[static_cast<size_t>(i)];
    for (int j = 0; j < nc; ++j) {
      m.elements.push_back({m.node(i, j), m.node(i + 1, j), m.node(i + 1, j + 1), m.node(i, j + 1)});
      m.element_a.push_back(a);
      m.element_b.push_back(b);
    }
  }
  return m;
}

}  // namespace spinflate::mesh

namespace spinflate::mesh {

double node_angle(const ShellMesh& mesh, int node) {
  const Eigen::Vector3d d = mesh.node_coords[static_cast<size_t>(node)].head<3>() - mesh.origin;
  return std::atan2(d.dot(mesh.radial2), d.dot(mesh.radial1));
}

double end_ring_area(const ShellMesh& mesh, int ring) {
  if (ring != 0 && ring != mesh.axial) throw std::invalid_argument("end_ring_area: ring must be 0 or axial");
  if (!mesh.closed) throw std::invalid_argument("end_ring_area: an open section's end encloses no area");
  const Eigen::Vector3d centre = mesh.origin + (ring == 0 ? 0.0 : mesh.length) * mesh.axis;
  const double xi = ring == 0 ? 0.0 : 1.0;
  const GaussRule01 rule = gauss_legendre_01(4);  // integrand of degree ≤ 5 in η
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  const int row = ring == 0 ? 0 : mesh.axial - 1;
  for (int j = 0; j < mesh.circumferential; ++j) {
    const size_t e = static_cast<size_t>(row * mesh.circumferential + j);
    Eigen::Matrix<double, 3, 12> em;
    for (int k = 0; k < 4; ++k)
      for (int v = 0; v < 3; ++v) em.col(3 * k + v) = mesh.node_coords[static_cast<size_t>(mesh.elements[e][k])].segment<3>(3 * v);
    for (int g = 0; g < rule.n; ++g) {
      const shell::ShapeSet s = shell::shape_functions(xi, rule.x[static_cast<size_t>(g)], mesh.element_a[e], mesh.element_b[e]);
      const Eigen::Vector3d r = em * s.col(shell::kS) - centre, r_eta = em * s.col(shell::kSeta);
      area += 0.5 * rule.w[static_cast<size_t>(g)] * r.cross(r_eta);
    }
  }
  return std::abs(area.dot(mesh.axis));
}

}  // namespace spinflate::mesh
