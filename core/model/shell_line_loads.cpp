#include "core/model/shell_line_loads.hpp"

#include <stdexcept>
#include <string>

#include "core/shell/quadrature.hpp"
#include "core/shell/shape_functions.hpp"

namespace spinflate::model {

namespace {

// Element e's reference coordinates as the 3 × 12 matrix of its nodal 3-vectors (r, r_x, r_y per node).
Eigen::Matrix<double, 3, 12> element_matrix(const mesh::ShellMesh& m, size_t e) {
  Eigen::Matrix<double, 3, 12> em;
  for (int k = 0; k < 4; ++k)
    for (int v = 0; v < 3; ++v) em.col(3 * k + v) = m.node_coords[static_cast<size_t>(m.elements[e][static_cast<size_t>(k)])].segment<3>(3 * v);
  return em;
}

// Adds ∫ Sᵀ f ds along one edge of element e: the edge at ξ = `fixed` (along η) when `along_eta`,
// else at η = `fixed` (along ξ); f(point) gives the load per unit length at a reference point.
template <class Force>
void add_edge(const mesh::ShellMesh& m, size_t e, bool along_eta, double fixed, const Force& f, Eigen::VectorXd& Q) {
  const Eigen::Matrix<double, 3, 12> em = element_matrix(m, e);
  const GaussRule01 rule = gauss_legendre_01(4);
  for (int g = 0; g < rule.n; ++g) {
    const double t = rule.x[static_cast<size_t>(g)];
    const shell::ShapeSet s = along_eta ? shell::shape_functions(fixed, t, m.element_a[e], m.element_b[e])
                                        : shell::shape_functions(t, fixed, m.element_a[e], m.element_b[e]);
    const Eigen::Vector3d r = em * s.col(shell::kS);
    const double ds = (em * s.col(along_eta ? shell::kSeta : shell::kSxi)).norm();
    const Eigen::Vector3d load = rule.w[static_cast<size_t>(g)] * ds * f(r);
    for (int k = 0; k < 4; ++k) {
      const int node = m.elements[e][static_cast<size_t>(k)];
      for (int v = 0; v < 3; ++v) Q.segment<3>(9 * node + 3 * v) += s(3 * k + v, shell::kS) * load;
    }
  }
}

}  // namespace

Eigen::VectorXd ring_line_load(const mesh::ShellMesh& m, int ring, const Eigen::Vector3d& force, double radial) {
  if (ring < 0 || ring > m.axial)
    throw std::invalid_argument("ring_line_load: no ring " + std::to_string(ring) + "; the rings are 0 ... " + std::to_string(m.axial));
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(9 * m.n_nodes);
  auto f = [&](const Eigen::Vector3d& r) -> Eigen::Vector3d {
    Eigen::Vector3d d = r - m.origin;
    d -= d.dot(m.axis) * m.axis;
    return force + radial * d.normalized();
  };
  // The ring is the ξ = 0 edge of row `ring` or the ξ = 1 edge of the row below (the tip ring).
  const int row = ring < m.axial ? ring : m.axial - 1;
  const double xi = ring < m.axial ? 0.0 : 1.0;
  for (int j = 0; j < m.circumferential; ++j) add_edge(m, static_cast<size_t>(row * m.circumferential + j), true, xi, f, Q);
  return Q;
}

Eigen::VectorXd axial_line_load(const mesh::ShellMesh& m, int column, const Eigen::Vector3d& force) {
  if (column < 0 || column >= m.columns())
    throw std::invalid_argument("axial_line_load: no node column " + std::to_string(column) + "; the columns are 0 ... " +
                                std::to_string(m.columns() - 1));
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(9 * m.n_nodes);
  auto f = [&](const Eigen::Vector3d&) { return force; };
  // The column is the η = 0 edge of the elements at j = column, or the η = 1 edge of those at
  // j = column − 1 on an open section's last column.
  const bool last = !m.closed && column == m.circumferential;
  const int j = last ? column - 1 : column;
  for (int i = 0; i < m.axial; ++i) add_edge(m, static_cast<size_t>(i * m.circumferential + j), false, last ? 1.0 : 0.0, f, Q);
  return Q;
}

}  // namespace spinflate::model
