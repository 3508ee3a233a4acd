// XDMF 3 description of the modal results in an .h5 file written by write_modal_h5, so that
// ParaView (Xdmf3 reader) opens the mode shapes directly: a temporal collection with one grid
// per mode (Time = mode number), each with the node-centred Vector `mode_shape` to use with
// "Warp By Vector". See docs/output_format.md.
#pragma once

#include "core/output/results.hpp"

#include <string>

namespace spinflate::output {

/// The XDMF text. `h5_file_name` is how the .xmf file refers to the .h5 file: a path relative
/// to the directory of the .xmf (normally just the file name, both side by side).
/// Uses /mesh/vis_points, /mesh/vis_quads and /modal/vis_displacement when the results carry
/// a viewing surface, else /mesh/nodes, /mesh/quads and /modal/node_displacement.
std::string modal_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const ModalData& modal);

/// Writes modal_xdmf_text atomically (via "<xmf_path>.partial") to `xmf_path`.
/// Throws std::runtime_error naming the path on failure.
void write_modal_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const ModalData& modal);

}  // namespace spinflate::output
