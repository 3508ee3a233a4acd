#include "core/output/xdmf_writer.hpp"

#include "core/output/atomic_file.hpp"
#include "core/output/h5_writer.hpp"
#include "core/output/sweep_writer.hpp"
#include "core/output/xdmf_items.hpp"

#include <sstream>
#include <stdexcept>

namespace spinflate::output {

std::string modal_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const ModalData& modal) {
  const bool vis = has_vis_data(mesh, modal);
  const std::string points_path = vis ? "/mesh/vis_points" : "/mesh/nodes";
  const std::string cells_path = vis ? "/mesh/vis_quads" : "/mesh/quads";
  const long long points = vis ? mesh.vis_points.rows() : mesh.nodes.rows();
  const long long cells = vis ? mesh.vis_quads.rows() : mesh.quads.rows();
  const long long modes = modal.frequency_hz.size();
  const char* in = "        ";

  std::ostringstream x;
  x << xdmf::header() << "    <Grid Name=\"modes\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (long long k = 0; k < modes; ++k) {
    const std::string label = k < static_cast<long long>(modal.label.size()) ? modal.label[k] : "";
    x << "      <Grid Name=\"mode_" << k + 1 << "\" GridType=\"Uniform\">\n"
      << in << "<Time Value=\"" << k + 1 << "\" />\n"
      << xdmf::surface(h5_file_name, cells_path, cells, points_path, points, 8, in)
      << xdmf::node_vector("mode_shape", h5_file_name, "/modal/view/" + mode_view_name(static_cast<int>(k) + 1),
                           points, 8, in)
      << xdmf::field_number("mode_number", static_cast<double>(k + 1), in)
      << xdmf::field_number("frequency_hz", modal.frequency_hz[k], in) << xdmf::field_text("label", label, in)
      << "      </Grid>\n";
  }
  x << "    </Grid>\n" << xdmf::footer();
  return x.str();
}

void write_modal_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const ModalData& modal) {
  check_consistent(mesh, modal);
  write_text_atomically(xmf_path, modal_xdmf_text(h5_file_name_relative, mesh, modal));
}

std::string sweep_xdmf_text(const std::string& h5_file_name, const MeshData& mesh, const SweepData& sweep) {
  const long long points = sweep.spin_rad_s.size();
  const long long nodes = mesh.nodes.rows(), cells = mesh.quads.rows();
  const char* in = "        ";
  std::ostringstream x;
  x << xdmf::header() << "    <Grid Name=\"sweep\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (long long p = 0; p < points; ++p) {
    x << "      <Grid Name=\"point_" << p << "\" GridType=\"Uniform\">\n"
      << in << "<Time Value=\"" << p << "\" />\n"
      << xdmf::surface(h5_file_name, "/mesh/quads", cells, "/mesh/nodes", nodes, 8, in);
    for (int j = 0; j < sweep.modes; ++j)
      x << xdmf::node_vector("mode_" + std::to_string(j + 1), h5_file_name,
                             "/sweep/view/" + sweep_view_name(static_cast<int>(p), j), nodes, 4, in);
    x << xdmf::field_number("point", static_cast<double>(p), in)
      << xdmf::field_number("line", static_cast<double>(sweep.line[p]), in)
      << xdmf::field_number("spin_rad_s", sweep.spin_rad_s[p], in)
      << xdmf::field_number("pressure_pa", sweep.pressure_pa[p], in);
    for (int j = 0; j < sweep.modes; ++j)
      x << xdmf::field_number("frequency_hz_" + std::to_string(j + 1), sweep.frequency_hz(p, j), in);
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n" << xdmf::footer();
  return x.str();
}

void write_sweep_xdmf(const std::string& xmf_path, const std::string& h5_file_name_relative, const MeshData& mesh,
                      const SweepData& sweep) {
  if (sweep.node_displacement.size() == 0)
    throw std::invalid_argument("write_sweep_xdmf: the sweep kept no shapes (node_displacement is empty)");
  check_consistent(mesh, sweep);
  write_text_atomically(xmf_path, sweep_xdmf_text(h5_file_name_relative, mesh, sweep));
}

}  // namespace spinflate::output
