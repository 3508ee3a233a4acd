// XDMF 3 descriptions of the modal and sweep results in an .h5 file (write_results_h5), so that
// ParaView opens the shapes directly with either of its XDMF readers (xdmf_items.hpp):
//   * modes: a temporal collection with one grid per mode (Time = mode number), each with the
//     node-centred Vector `mode_shape` (/modal/view/mode_<k>) to use with "Warp By Vector", and
//     the field data mode_number, frequency_hz, label;
//   * sweep shapes: one grid per sweep point (Time = the point's index in /sweep), the coarse
//     tube mesh with the vectors mode_1 … mode_M (/sweep/view/point_<p>_mode_<j>), and the field
//     data point, line, spin_rad_s, pressure_pa, frequency_hz_1 … _M.
// See docs/visualization.md and docs/output_format.md.
#pragma once

#include "core/output/results.hpp"

#include <string>

namespace spinflate::output {

/// The XDMF text. `h5_file_name` is how the .xmf file refers to the .h5 file: a path relative
/// to the directory of the .xmf (normally just the file name, both side by side).
/// Uses /mesh/vis_points and /mesh/vis_quads when the results carry a viewing surface, else
/// /mesh/nodes and /mesh/quads (the shapes in /modal/view follow the same choice).
std::string modal_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const ModalData& modal);

/// Writes modal_xdmf_text atomically (via "<xmf_path>.partial") to `xmf_path`.
/// Throws std::runtime_error naming the path on failure.
void write_modal_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const ModalData& modal);

/// The XDMF text of a sweep's tracked shapes (needs sweep.node_displacement).
std::string sweep_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const SweepData& sweep);

/// Writes sweep_xdmf_text atomically; std::invalid_argument when the sweep kept no shapes.
void write_sweep_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const SweepData& sweep);

}  // namespace spinflate::output
