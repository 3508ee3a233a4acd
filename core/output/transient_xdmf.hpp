// XDMF 3 description of a transient result file (core/output/transient_writer.hpp), so that
// ParaView animates the run with either XDMF reader (xdmf_items.hpp): a temporal collection with
// one grid per frame (Time = the frame's time in s). Each grid is the frame's surface in the
// inertial frame, a dataset of its own (/transient/surface/position_<k>): the smooth viewing
// surface of the tube with the faces of the rigid bodies over /mesh/vis_quads when the run wrote
// it, else the coarse node mesh over /mesh/quads. With it:
//   * node Vector `displacement` (/transient/surface/displacement_<k>, with the viewing surface):
//     the motion relative to the main satellite, i.e. what the structure does once its rigid
//     rotation is taken out (transient_writer.hpp);
//   * field data time_s, spin_rate_rad_s, pressure_pa, wrinkle_indicator, buckling_ratio,
//     frame_angle_rad (inline numbers).
// The writer rewrites the .xmf as frames are flushed (TransientWriter::write_xdmf_on_flush), so a
// running or killed run has one for all but at most a tenth of the frames its .h5 holds.
#pragma once

#include <string>
#include <vector>

namespace spinflate::output {

/// What the grid of one frame shows.
struct TransientXdmfFrame {
  int index = 0;  ///< the frame's row in /transient (names its surface datasets)
  double time = 0.0, spin_rate = 0.0, pressure = 0.0, wrinkle_indicator = 0.0, buckling_ratio = 0.0, frame_angle = 0.0;
  bool fine = false;  ///< the viewing surface with bodies (and a displacement); else the coarse node mesh
};

/// Sizes of the two meshes a frame may use.
struct TransientXdmfMesh {
  long long surface_points = 0, surface_cells = 0;  ///< /mesh/vis_points, /mesh/vis_quads rows
  long long nodes = 0, quads = 0;                   ///< /mesh/nodes, /mesh/quads rows
};

/// Names of frame k's datasets in /transient/surface.
std::string surface_position_name(int k);
std::string surface_displacement_name(int k);

/// The XDMF text. `h5_file_name` is the .h5 as seen from the .xmf's folder (normally the bare
/// file name). Frames in the order given (strictly increasing times); none gives an empty
/// collection, which both readers open as an empty data set.
std::string transient_xdmf_text(const std::string& h5_file_name, const TransientXdmfMesh& mesh,
                                const std::vector<TransientXdmfFrame>& frames);

/// Writes transient_xdmf_text atomically (via "<xmf_path>.partial") to `xmf_path`. Throws
/// std::invalid_argument for times that are not finite and strictly increasing or a frame whose
/// mesh is empty, std::runtime_error naming the path on I/O failure.
void write_transient_xdmf(const std::string& xmf_path, const std::string& h5_name, const TransientXdmfMesh& mesh,
                          const std::vector<TransientXdmfFrame>& frames);

}  // namespace spinflate::output
