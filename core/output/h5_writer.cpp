#include "core/output/h5_writer.hpp"
#include "core/output/utc_time.hpp"

#include "core/output/atomic_file.hpp"
#include "core/output/h5_arrays.hpp"
#include "core/output/h5_file.hpp"
#include "core/output/sweep_writer.hpp"

#include <Eigen/Core>
#include <stdexcept>

namespace spinflate::output {
namespace {

using h5::dims2;
using h5::row_major;
using h5::write_index_matrix;
using h5::write_matrix;
using h5::write_vector;

}  // namespace

void write_mesh(const h5::File& file, const MeshData& mesh) {
  h5::Group g = h5::Group::create(file, "mesh");
  h5::write_attribute(g, "coords_per_node", mesh.coords_per_node);
  h5::write_attribute(g, "tube_vis_points",
                      mesh.tube_vis_points < 0 ? static_cast<int>(mesh.vis_points.rows()) : mesh.tube_vis_points);
  if (!mesh.body_names.empty()) {
    std::string names;
    for (size_t b = 0; b < mesh.body_names.size(); ++b)
      names += (b ? "," : "") + mesh.body_names[b] + ":" + std::to_string(mesh.body_vis_offsets[b]);
    h5::write_attribute(g, "bodies", names);
  }
  write_matrix(g, "nodes", mesh.nodes, "m");
  write_index_matrix(g, "quads", mesh.quads);
  if (mesh.circumferential > 0) h5::write_attribute(g, "circumferential", mesh.circumferential);
  if (mesh.columns > 0) h5::write_attribute(g, "columns", mesh.columns);
  if (mesh.vis_points.rows() > 0) {
    write_matrix(g, "vis_points", mesh.vis_points, "m");
    write_index_matrix(g, "vis_quads", mesh.vis_quads);
  }
  g.close();
}

namespace {

// [modes, points, 3] from a [modes, 3 * points] matrix whose columns are point-major: in C
// order the two shapes have the same element sequence, so only the declared dims differ.
void write_point_displacement(const h5::Object& group, const std::string& name, const Eigen::MatrixXd& m) {
  const auto rm = row_major(m);
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols() / 3), 3};
  h5::Dataset d = h5::write_doubles(group, name, dims, rm.data());
  h5::write_attribute(d, "units", std::string("kg^-1/2 (mass-normalized)"));  // parts of mass-normalized shapes
  d.close();
}

// /modal/view/mode_<k>: mode k's [points, 3] displacement as a dataset of its own (the slab k − 1
// of /modal/vis_displacement, or of node_displacement without a viewing surface), because the
// Xdmf3 readers of ParaView and VTK skip HyperSlab data items: the .xmf points at these.
void write_mode_views(const h5::Object& modal_group, const Eigen::MatrixXd& displacement) {
  h5::Group view = h5::Group::create(modal_group, "view");
  for (Eigen::Index k = 0; k < displacement.rows(); ++k) {
    const Eigen::VectorXd row = displacement.row(k).transpose();
    h5::Dataset d = h5::write_doubles(view, mode_view_name(static_cast<int>(k) + 1),
                                      {static_cast<hsize_t>(row.size() / 3), 3}, row.data());
    h5::write_attribute(d, "units", std::string("kg^-1/2 (mass-normalized)"));
    d.close();
  }
  view.close();
}

void write_modal(const h5::File& file, const MeshData& mesh, const ModalData& modal) {
  h5::Group g = h5::Group::create(file, "modal");
  h5::write_attribute(g, "solver", modal.solver);
  if (!modal.solver_settings.empty()) h5::write_attribute(g, "solver_settings", modal.solver_settings);
  const Eigen::Index modes = modal.frequency_hz.size();
  write_vector(g, "frequency_hz", modal.frequency_hz, "Hz");
  write_matrix(g, "eigenvalue", modal.eigenvalue, "1/s");
  {
    std::vector<std::string> labels = modal.label;
    if (labels.empty()) labels.assign(static_cast<std::size_t>(modes), "");
    h5::Dataset d = h5::write_strings(g, "label", labels);
    h5::write_attribute(d, "units", std::string("1"));
    d.close();
  }
  if (modal.label_fraction.size() > 0) write_vector(g, "label_fraction", modal.label_fraction, "1");
  write_matrix(g, "shape", modal.shape, "kg^-1/2 (mass-normalized)");
  if (modal.shape_imag.size() > 0) write_matrix(g, "shape_imaginary", modal.shape_imag, "kg^-1/2 (mass-normalized)");

  // The position part r of every node's [r, r_x, r_y]: what a viewer of the coarse mesh moves.
  const Eigen::Index nodes = mesh.nodes.rows();
  Eigen::MatrixXd node_displacement(modes, 3 * nodes);
  for (Eigen::Index n = 0; n < nodes; ++n) {
    node_displacement.middleCols(3 * n, 3) = modal.shape.middleCols(mesh.coords_per_node * n, 3);
  }
  write_point_displacement(g, "node_displacement", node_displacement);
  if (modal.vis_displacement.size() > 0) write_point_displacement(g, "vis_displacement", modal.vis_displacement);
  write_mode_views(g, has_vis_data(mesh, modal) ? modal.vis_displacement : node_displacement);

  write_vector(g, "rigid_frequency_hz", modal.rigid_frequency_hz, "Hz");
  write_matrix(g, "rigid_shape", modal.rigid_shape, "kg^-1/2 (mass-normalized)");
  g.close();
}

void mismatch(const std::string& what) { throw std::invalid_argument("modal results: " + what); }

std::string n(Eigen::Index i) { return std::to_string(static_cast<long long>(i)); }

}  // namespace

bool has_vis_data(const MeshData& mesh, const ModalData& modal) {
  return mesh.vis_points.rows() > 0 && mesh.vis_quads.rows() > 0 &&
         (modal.frequency_hz.size() == 0 || modal.vis_displacement.size() > 0);
}

void check_consistent(const MeshData& mesh, const ModalData& modal) {
  const Eigen::Index modes = modal.frequency_hz.size();
  const Eigen::Index node_coords = static_cast<Eigen::Index>(mesh.coords_per_node) * mesh.nodes.rows();
  if (mesh.coords_per_node < 3) mismatch("coords_per_node is " + std::to_string(mesh.coords_per_node) + ", need >= 3");
  if (modal.eigenvalue.rows() != modes) mismatch("eigenvalue has " + n(modal.eigenvalue.rows()) + " rows for " + n(modes) + " modes");
  if (!modal.label.empty() && static_cast<Eigen::Index>(modal.label.size()) != modes) {
    mismatch(std::to_string(modal.label.size()) + " labels for " + n(modes) + " modes");
  }
  if (modal.shape.rows() != modes) mismatch("shape has " + n(modal.shape.rows()) + " rows for " + n(modes) + " modes");
  if (modes > 0 && modal.shape.cols() < node_coords) {
    mismatch("shape has " + n(modal.shape.cols()) + " columns, fewer than the " + n(node_coords) + " node coordinates");
  }
  if (modal.shape_imag.size() > 0 && (modal.shape_imag.rows() != modal.shape.rows() ||
                                      modal.shape_imag.cols() != modal.shape.cols())) {
    mismatch("shape_imag is " + n(modal.shape_imag.rows()) + " x " + n(modal.shape_imag.cols()) + ", shape " +
             n(modal.shape.rows()) + " x " + n(modal.shape.cols()));
  }
  if (modal.rigid_shape.rows() != modal.rigid_frequency_hz.size()) {
    mismatch("rigid_shape has " + n(modal.rigid_shape.rows()) + " rows for " + n(modal.rigid_frequency_hz.size()) +
             " rigid modes");
  }
  if (modal.rigid_shape.rows() > 0 && modes > 0 && modal.rigid_shape.cols() != modal.shape.cols()) {
    mismatch("rigid_shape has " + n(modal.rigid_shape.cols()) + " columns, shape has " + n(modal.shape.cols()));
  }
  if ((mesh.quads.array() < 0).any() || (mesh.quads.array() >= mesh.nodes.rows()).any()) {
    mismatch("quads refer to nodes outside [0, " + n(mesh.nodes.rows()) + ")");
  }
  if ((mesh.vis_quads.array() < 0).any() || (mesh.vis_quads.array() >= mesh.vis_points.rows()).any()) {
    mismatch("vis_quads refer to points outside [0, " + n(mesh.vis_points.rows()) + ")");
  }
  if (modal.vis_displacement.size() > 0) {
    if (modal.vis_displacement.rows() != modes) {
      mismatch("vis_displacement has " + n(modal.vis_displacement.rows()) + " rows for " + n(modes) + " modes");
    }
    if (modal.vis_displacement.cols() != 3 * mesh.vis_points.rows()) {
      mismatch("vis_displacement has " + n(modal.vis_displacement.cols()) + " columns for " +
               n(mesh.vis_points.rows()) + " vis points (need 3 per point)");
    }
  }
}

void write_run_header(const h5::File& file, const RunInfo& run, const MeshData& mesh, bool finished) {
  h5::write_attribute(file, "scenario_yaml", run.scenario_yaml);
  h5::write_attribute(file, "version", run.version);
  h5::write_attribute(file, "command", run.command);
  h5::write_attribute(file, "git_revision", run.git_revision);
  h5::write_attribute(file, "build", run.build);
  h5::write_attribute(file, "dependencies", run.dependencies);
  h5::write_attribute(file, "linear_algebra", run.linear_algebra);
  h5::write_attribute(file, "started_utc", run.started_utc);
  if (finished) h5::write_attribute(file, "finished_utc", utc_now());
  write_mesh(file, mesh);
}

void write_results_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const ModalData* modal,
                      const SweepData* sweep) {
  if (modal) check_consistent(mesh, *modal);
  if (sweep) check_consistent(mesh, *sweep);
  write_atomically(path, [&](const std::string& partial) {
    h5::File file = h5::File::create(partial);
    write_run_header(file, run, mesh, true);
    if (modal) write_modal(file, mesh, *modal);
    if (sweep) write_sweep(file, *sweep);
    file.close();
  });
}

void write_modal_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const ModalData& modal) {
  write_results_h5(path, run, mesh, &modal, nullptr);
}

}  // namespace spinflate::output
