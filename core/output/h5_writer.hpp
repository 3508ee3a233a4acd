// Writes analysis results into the HDF5 layout of docs/output_format.md.
//
// Files are written atomically: everything goes to "<path>.partial", which is closed and then
// renamed to <path>. A failed run leaves no file that looks complete (the partial is removed).
#pragma once

#include "core/output/results.hpp"
#include "core/output/h5_file.hpp"

#include <string>

namespace spinflate::output {

/// Writes root attributes (scenario_yaml, version, command), /mesh and /modal to `path`.
/// The first `mesh.coords_per_node * nodes` columns of `modal.shape` must be the shell nodes'
/// coordinates, node by node, [r, r_x, r_y]; further columns (bodies, ...) are allowed.
/// `modal.vis_displacement` columns are ordered point-major: 3 * point + component.
/// Throws std::invalid_argument for inconsistent sizes (before touching the disk) and
/// std::runtime_error naming the HDF5 function and path for any I/O failure.
void write_modal_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const ModalData& modal);

/// Root attributes, /mesh, and /modal and /sweep where given (nullptr: not written); atomic.
void write_results_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const ModalData* modal,
                      const SweepData* sweep);

namespace h5 {
class File;
}
/// Writes /mesh (nodes, quads, viewing surface) into an open file.
void write_mesh(const h5::File& file, const MeshData& mesh);

/// What every result file starts with: the root attributes of `run` (scenario_yaml, version,
/// command, git_revision, build, dependencies, started_utc), with `finished` also finished_utc =
/// now (files written when the run is over; a transient journal gets it from finish()), and /mesh.
void write_run_header(const h5::File& file, const RunInfo& run, const MeshData& mesh, bool finished);

/// Checks that the sizes of `mesh` and `modal` agree with each other (see write_modal_h5).
/// Throws std::invalid_argument naming the first mismatch.
void check_consistent(const MeshData& mesh, const ModalData& modal);

/// True when both the mesh and the modes carry the smooth viewing surface (vis_*).
bool has_vis_data(const MeshData& mesh, const ModalData& modal);

/// Name of mode k's dataset (k from 1) in /modal/view: "mode_<k>", what the modal .xmf reads.
inline std::string mode_view_name(int k) { return "mode_" + std::to_string(k); }

/// Name of track j's shape at sweep point p (both from 0) in /sweep/view: "point_<p>_mode_<j+1>".
inline std::string sweep_view_name(int p, int j) {
  return "point_" + std::to_string(p) + "_mode_" + std::to_string(j + 1);
}

}  // namespace spinflate::output
