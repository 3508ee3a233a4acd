#include "study/vis_surface.hpp"

#include <vector>

#include "core/shell/shape_functions.hpp"

namespace spinflate::study {

int vis_point_count(const model::ShellModel& tube, int k) { return tube.n_elements() * (k + 1) * (k + 1); }

int vis_point_count(const model::SystemModel& sys, int k) {
  int n = vis_point_count(sys.tube(), k);
  for (const auto& b : sys.bodies()) n += static_cast<int>(b.vertices.size());
  return n;
}

Eigen::VectorXd vis_field(const model::ShellModel& tube, int k, const Eigen::VectorXd& q) {
  const int per = (k + 1) * (k + 1);
  // The position shape functions at the (k + 1)² points depend only on the element's size (a, b):
  // evaluated once per distinct size (one for a uniform mesh), not per element and field.
  struct Table {
    double a, b;
    std::vector<Eigen::Matrix<double, 12, 1>> at;
  };
  std::vector<Table> tables;
  auto table_of = [&](double a, double b) -> const Table& {
    for (const Table& t : tables)
      if (t.a == a && t.b == b) return t;
    Table t{a, b, {}};
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k; ++j)
        t.at.push_back(shell::shape_functions(static_cast<double>(i) / k, static_cast<double>(j) / k, a, b).col(shell::kS));
    tables.push_back(std::move(t));
    return tables.back();
  };
  Eigen::VectorXd out(3 * per * tube.n_elements());
  for (int e = 0; e < tube.n_elements(); ++e) {
    const shell::ElementVector ev = tube.gather(e, q);
    const auto& ref = tube.element_reference(e);
    const Table& t = table_of(ref.a, ref.b);
    for (int p = 0; p < per; ++p) {
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      for (int v = 0; v < 12; ++v) r += t.at[static_cast<size_t>(p)](v) * ev.segment<3>(3 * v);
      out.segment<3>(3 * (e * per + p)) = r;
    }
  }
  return out;
}

Eigen::VectorXd vis_field(const model::SystemModel& sys, int k, const Eigen::VectorXd& q) {
  Eigen::VectorXd out(3 * vis_point_count(sys, k));
  const Eigen::VectorXd tube = vis_field(sys.tube(), k, q.head(sys.n_tube_coordinates()));
  out.head(tube.size()) = tube;
  Eigen::Index at = tube.size();
  for (const auto& b : sys.bodies()) {
    const body::NcfVector e = q.segment<body::kNcfCoords>(b.offset);
    for (const auto& v : b.vertices) {
      out.segment<3>(at) = body::body_point_position(body::body_point_coefficients(b.frame, v), e);
      at += 3;
    }
  }
  return out;
}

output::MeshData mesh_data(const model::ShellModel& tube, int k) {
  output::MeshData m;
  const auto& mesh = tube.mesh();
  m.nodes.resize(mesh.n_nodes, 3);
  for (int n = 0; n < mesh.n_nodes; ++n) m.nodes.row(n) = mesh.node_coords[static_cast<size_t>(n)].head<3>().transpose();
  m.quads.resize(static_cast<Eigen::Index>(mesh.elements.size()), 4);
  for (size_t e = 0; e < mesh.elements.size(); ++e)
    for (int c = 0; c < 4; ++c) m.quads(static_cast<Eigen::Index>(e), c) = mesh.elements[e][static_cast<size_t>(c)];
  m.coords_per_node = 9;
  m.circumferential = mesh.circumferential;
  m.columns = mesh.columns();
  const Eigen::VectorXd p = vis_field(tube, k, tube.reference_coordinates());
  m.vis_points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(p.data(), p.size() / 3, 3);
  const int per = (k + 1) * (k + 1);
  m.vis_quads.resize(tube.n_elements() * k * k, 4);
  int cell = 0;
  for (int e = 0; e < tube.n_elements(); ++e)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        auto id = [&](int a, int b) { return e * per + a * (k + 1) + b; };
        m.vis_quads.row(cell++) << id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1);
      }
  m.tube_vis_points = static_cast<int>(m.vis_points.rows());
  return m;
}

output::MeshData mesh_data(const model::SystemModel& sys, int k) {
  output::MeshData m = mesh_data(sys.tube(), k);
  const Eigen::VectorXd p = vis_field(sys, k, sys.reference_coordinates());
  const Eigen::Index tube_points = m.vis_points.rows();
  m.vis_points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(p.data(), p.size() / 3, 3);
  int faces = 0;
  for (const auto& b : sys.bodies()) faces += static_cast<int>(b.faces.size());
  const Eigen::Index tube_cells = m.vis_quads.rows();
  m.vis_quads.conservativeResize(tube_cells + faces, 4);
  Eigen::Index cell = tube_cells;
  int offset = static_cast<int>(tube_points);
  for (const auto& b : sys.bodies()) {
    m.body_names.push_back(b.name);
    m.body_vis_offsets.push_back(offset);
    for (const auto& f : b.faces) m.vis_quads.row(cell++) << offset + f[0], offset + f[1], offset + f[2], offset + f[3];
    offset += static_cast<int>(b.vertices.size());
  }
  // Shapes carry the body coordinates after the nodes (docs/output_format.md, /modal/shape); the writers allow that.
  return m;
}

}  // namespace spinflate::study
