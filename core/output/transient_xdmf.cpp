#include "core/output/transient_xdmf.hpp"

#include "core/output/atomic_file.hpp"
#include "core/output/xdmf_items.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spinflate::output {

std::string surface_position_name(int k) { return "position_" + std::to_string(k); }
std::string surface_displacement_name(int k) { return "displacement_" + std::to_string(k); }

std::string transient_xdmf_text(const std::string& h5_file_name, const TransientXdmfMesh& mesh,
                                const std::vector<TransientXdmfFrame>& frames) {
  const char* in = "        ";
  std::ostringstream x;
  x.precision(17);  // times exactly as stored
  x << xdmf::header() << "    <Grid Name=\"transient\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const TransientXdmfFrame& f : frames) {
    const long long points = f.fine ? mesh.surface_points : mesh.nodes;
    const long long cells = f.fine ? mesh.surface_cells : mesh.quads;
    const std::string position = "/transient/surface/" + surface_position_name(f.index);
    x << "      <Grid Name=\"frame_" << f.index << "\" GridType=\"Uniform\">\n"
      << in << "<Time Value=\"" << f.time << "\" />\n"
      << xdmf::surface(h5_file_name, f.fine ? "/mesh/vis_quads" : "/mesh/quads", cells, position, points, 4, in);
    if (f.fine)
      x << xdmf::node_vector("displacement", h5_file_name, "/transient/surface/" + surface_displacement_name(f.index),
                             points, 4, in);
    x << xdmf::field_number("time_s", f.time, in) << xdmf::field_number("spin_rate_rad_s", f.spin_rate, in)
      << xdmf::field_number("pressure_pa", f.pressure, in)
      << xdmf::field_number("wrinkle_indicator", f.wrinkle_indicator, in)
      << xdmf::field_number("buckling_ratio", f.buckling_ratio, in)
      << xdmf::field_number("frame_angle_rad", f.frame_angle, in) << "      </Grid>\n";
  }
  x << "    </Grid>\n" << xdmf::footer();
  return x.str();
}

void write_transient_xdmf(const std::string& xmf_path, const std::string& h5_name, const TransientXdmfMesh& mesh,
                          const std::vector<TransientXdmfFrame>& frames) {
  for (size_t k = 0; k < frames.size(); ++k) {
    if (!std::isfinite(frames[k].time) || (k > 0 && !(frames[k].time > frames[k - 1].time)))
      throw std::invalid_argument("write_transient_xdmf: times must be finite and strictly increasing (frame " +
                                  std::to_string(k) + ")");
    const bool empty = frames[k].fine ? mesh.surface_points < 1 || mesh.surface_cells < 1 : mesh.nodes < 1 || mesh.quads < 1;
    if (empty) throw std::invalid_argument("write_transient_xdmf: frame " + std::to_string(k) + "'s mesh is empty");
  }
  write_text_atomically(xmf_path, transient_xdmf_text(h5_name, mesh, frames));
}

}  // namespace spinflate::output
