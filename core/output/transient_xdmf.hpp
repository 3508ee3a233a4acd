// XDMF 3 description of a transient result file (core/output/transient_writer.hpp), so that
// ParaView (Xdmf3 reader) animates the run: a temporal collection with one grid per frame
// (Time = the frame's time in s). Each grid is the coarse shell mesh /mesh/quads over the
// frame's node positions (/transient/node_position[k], a HyperSlab), with
//   * node Vector `displacement` = node_position[k] − /mesh/nodes (a Function "$0 - $1"),
//   * grid Scalars `spin_rate_rad_s`, `pressure_pa`, `wrinkle_indicator` (HyperSlabs of the
//     1-D datasets, element k).
// Nothing is copied out of the .h5; the .xmf only points into it.
#pragma once

#include "core/output/results.hpp"

#include <string>
#include <vector>

namespace spinflate::output {

/// The XDMF text for a transient file whose /transient holds exactly `times.size()` frames
/// (the HDF DataItems declare that many rows). `h5_file_name` is the .h5 as seen from the
/// .xmf's folder (normally the bare file name). Uses mesh.nodes.rows() and mesh.quads.rows().
std::string transient_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const std::vector<double>& times);

/// Writes transient_xdmf_text atomically (via "<xmf_path>.partial") to `xmf_path`. Call it
/// with the times of all frames in the file (e.g. after TransientWriter::finish, or again
/// after every flush to watch a running simulation). Throws std::invalid_argument for an empty
/// mesh or times that are not strictly increasing, std::runtime_error naming the path on I/O
/// failure.
void write_transient_xdmf(const std::string& xmf_path, const std::string& h5_name, const MeshData& mesh,
                          const std::vector<double>& times);

}  // namespace spinflate::output
